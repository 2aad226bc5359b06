"""Planar point-mass entry over a round, non-rotating planet (CR-247 eqs 13-15, plus lift).

State ``x = [u, theta, h, s]``: speed (m/s), flight-path angle below the local
horizontal (rad, positive descending), altitude (m), ground range (m).
Input ``u_in = [C_D, L/D]``: drag coefficient on the reference area and lift-to-drag
ratio (lift positive away from the planet).  The right-hand side follows the
python-control ``nlsys`` convention ``f(t, x, u, params)``; it knows nothing of the
rotor or of the program that sets C_D and L/D.

    du/dt     = g sin(theta) - D/m                      (eq 13)
    dtheta/dt = cos(theta) (g/u - u/r) - (L/D)(D/m)/u   (eq 14 plus lift)
    dh/dt     = -u sin(theta)                           (eq 15)
    ds/dt     = u cos(theta) r_p / r

with D = 1/2 rho u^2 A C_D, r = r_p + h and inverse-square gravity
g = g_0 (r_p/r)^2.  Switches turn gravity off (g = 0) and curvature off (the
u/r term dropped, flat-planet range) for the idealized comparisons.
"""

import dataclasses
import math

import numpy as np

from rotornet_ctrl import _validate as v

__all__ = ["Planet", "EARTH", "MARS", "VehicleParams", "entry_rhs", "entry_nlsys",
           "STATE_NAMES", "INPUT_NAMES"]

STATE_NAMES = ("u", "theta", "h", "s")
INPUT_NAMES = ("drag_coefficient", "lift_to_drag")


@dataclasses.dataclass(frozen=True)
class Planet:
    """A round, non-rotating planet.

    Attributes
    ----------
    name : str
        Name.
    radius : float
        Reference radius r_p (m).
    surface_gravity : float
        g_0 at r_p (m/s^2).
    """

    name: str
    radius: float
    surface_gravity: float

    def __post_init__(self):
        v.check_positive("planet radius", self.radius, "m")
        v.check_positive("surface gravity", self.surface_gravity, "m/s^2")


#: Earth: mean radius 6371.0 km (``constants.EARTH_RADIUS``) and standard gravity; the
#: report's orbit speed U = sqrt(r g) = 26,000 ft/s implies about 6.4e6 m.
EARTH = Planet("Earth", 6.371e6, 9.80665)
#: Mars: volumetric mean radius 3389.5 km and surface gravity 3.71 m/s^2 (NASA Mars
#: Fact Sheet).
MARS = Planet("Mars", 3.3895e6, 3.71)


@dataclasses.dataclass(frozen=True)
class VehicleParams:
    """Parameters of the point-mass vehicle and its planet.

    Attributes
    ----------
    mass : float
        Total mass m (kg): payload plus rotor.
    area : float
        Reference area A = pi R^2 of the flat disk (m^2).
    planet : Planet
        The planet.
    atmosphere : AtmosphereModel
        Density model rho(h).
    gravity : bool
        Include gravity (False: g = 0, the idealized solution).
    curvature : bool
        Include planet curvature (False: the u/r term is dropped, flat range).
    """

    mass: float
    area: float
    planet: Planet
    atmosphere: object
    gravity: bool = True
    curvature: bool = True

    def __post_init__(self):
        v.check_positive("mass", self.mass, "kg")
        v.check_positive("area", self.area, "m^2")

    def gravity_at(self, h):
        """Gravitational acceleration (m/s^2) at altitude ``h`` (m); 0 if switched off."""
        if not self.gravity:
            return 0.0
        r = self.planet.radius
        return self.planet.surface_gravity * (r / (r + h)) ** 2


def _vehicle(params):
    if isinstance(params, VehicleParams):
        return params
    if isinstance(params, dict) and isinstance(params.get("vehicle"), VehicleParams):
        return params["vehicle"]
    raise ValueError(f"params = {params!r}: expected VehicleParams or {{'vehicle': VehicleParams}}")


def entry_rhs(t, x, u, params):
    """Right-hand side of the planar entry equations (module docstring).

    Parameters
    ----------
    t : float
        Time (s); the equations are autonomous.
    x : array_like
        State [u (m/s), theta (rad), h (m), s (m)].
    u : array_like
        Input [C_D (-), L/D (-)].
    params : VehicleParams or dict
        The vehicle (or ``{"vehicle": VehicleParams}``, as python-control passes it).

    Returns
    -------
    numpy.ndarray
        dx/dt [m/s^2, rad/s, m/s, m/s].

    Examples
    --------
    >>> from rotornet_ctrl.atmosphere import US1962
    >>> p = VehicleParams(907.0, 185.8, EARTH, US1962)
    >>> r = EARTH.radius + 200e3
    >>> u_orbit = (EARTH.surface_gravity * EARTH.radius**2 / r) ** 0.5
    >>> xd = entry_rhs(0.0, [u_orbit, 0.0, 200e3, 0.0], [0.0, 0.0], p)
    >>> bool(abs(xd[1]) < 1e-15)   # at orbit speed gravity and curvature balance (eq 14)
    True
    """
    p = _vehicle(params)
    speed, theta, h = float(x[0]), float(x[1]), float(x[2])
    cd, ld = float(u[0]), float(u[1])
    rho = p.atmosphere.density(h)
    a_drag = 0.5 * rho * speed * speed * p.area * cd / p.mass
    return np.array(_rates(p, speed, theta, h, a_drag, ld))


def _rates(p, speed, theta, h, a_drag, lift_to_drag):
    """Vehicle rates for a given drag acceleration D/m (m/s^2); scalar fast path."""
    g = p.gravity_at(h)
    st, ct = math.sin(theta), math.cos(theta)
    if p.curvature:
        r = p.planet.radius + h
        du = g * st - a_drag
        dth = ct * (g / speed - speed / r) - lift_to_drag * a_drag / speed
        ds = speed * ct * p.planet.radius / r
    else:
        du = g * st - a_drag
        dth = ct * g / speed - lift_to_drag * a_drag / speed
        ds = speed * ct
    return du, dth, -speed * st, ds


def entry_nlsys(vehicle, name="entry"):
    """Wrap :func:`entry_rhs` as a python-control ``NonlinearIOSystem``.

    Parameters
    ----------
    vehicle : VehicleParams
        The vehicle.
    name : str, optional
        System name.

    Returns
    -------
    control.NonlinearIOSystem
        States u, theta, h, s; inputs drag_coefficient, lift_to_drag; outputs the
        states.  Usable with ``control.linearize`` and ``control.input_output_response``.
    """
    import control

    return control.nlsys(entry_rhs, None, states=list(STATE_NAMES), inputs=list(INPUT_NAMES),
                         outputs=list(STATE_NAMES), params={"vehicle": vehicle}, name=name)
