"""Closed-form performance relations: idealized trajectory and rotor sizing (CR-247 VII).

Table 2 (eqs 29-34) is the Allen-Eggers ballistic entry: exponential atmosphere
rho = rho_0 exp(-h/h_s), constant drag coefficient and flight-path angle, no gravity
or planet curvature, so that u = u_i exp(-rho h_s C_D A / (2 m sin theta)).  With
the rim heating q = K sqrt(rho/R) u^3 (eq 27) and NW = D (eq 28):

* maximum temperature (maximum q) at rho = m sin theta / (3 h_s C_D A), u = e^(-1/6) u_i,
  N = (e^(2/3)/3) N_N, and q^2 = (1/k) 2 K^2 u_i^4 N_N W / (C_D pi R^3) with k = 3;
* maximum deceleration at rho = m sin theta / (h_s C_D A), u = e^(-1/2) u_i,
  N_N = u_i^2 sin theta / (2 g e h_s), k = e^2 (erratum E4 of cr247.toml: the report's
  row 33 prints these the other way round).

The sizing (eqs 35-61) equates the radius the heating allows (eq 35) with the radius
the hub equilibrium and rotor weight give (eq 38): R = (2/pi) (lambda sin beta / N)
(W_R/W_P), lambda = s_w / (rho_f g) (eq 39).  Three programs:

* ``"constant-margin"`` (eqs 41-45): evaluated at maximum temperature with
  beta_tau = 25 deg (the report's value for which the peak coning is about 30-33 deg);
* ``"constant-stress"`` (eqs 50-53): hub stress fixed at the maximum-temperature
  working stress, beta_N = 30 deg at maximum deceleration, so
  sin beta_tau = (N_tau/N_N) sin beta_N (19 deg) and the weight penalty is
  sin 25 / (0.65 sin 30) = 1.30; eq (52) gives W_R/W_P (erratum E2);
* ``"glide"`` (eqs 54-58): equilibrium glide at u = sqrt(n) U with
  L/D = (1 - n)/N, R^3 = (2K^2/(pi C_D)) W u^4 N / (sigma eps VF tau^4)^2.

The denominators of eqs 41-45 are (sigma eps(VF) tau^4)^(2/3) (erratum E1).  The
weight W in the heating relations is the vehicle's and W_P in the hub equilibrium
the payload's; like the report we use one value for both, which is exact to the
order of the rotor weight fraction (a few percent).  The report's rounded factors
(0.65, 0.85, 0.61, 0.89) are kept only in the tests; the code uses the exact
e^(2/3)/3 etc.

All quantities SI (N, m, m/s, rad, K, Pa, W/m^2), vectorised over numpy arrays;
heating coefficients in the report's English units as printed (see
:func:`rotornet_ctrl.aerothermal.rim_heating_rate`).

Examples
--------
>>> from rotornet_ctrl.units import LBF, FT, DEG, K_to_degF
>>> r = idealized_ballistic(2000 * LBF, 2000 * FT**2, 1.75, 26000 * FT, 5 * DEG, 18000 * FT)
>>> round(K_to_degF(r.max_temperature)), round(r.max_deceleration_g, 1)
(1306, 18.7)
"""

import dataclasses
import math

import numpy as np

from rotornet_ctrl import _validate as v
from rotornet_ctrl import constants as c
from rotornet_ctrl import units as _u
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.materials import Material, get_material

__all__ = [
    "DRAG_COEFFICIENT_IDEALIZED",
    "LOAD_FACTOR_RATIO_MAX_TEMPERATURE",
    "VELOCITY_RATIO_MAX_TEMPERATURE",
    "VELOCITY_RATIO_MAX_DECELERATION",
    "TEMPERATURE_RATIO_MAX_DECELERATION",
    "K_MAX_TEMPERATURE",
    "K_MAX_DECELERATION",
    "BETA_TAU_CONSTANT_MARGIN",
    "BETA_N_CONSTANT_STRESS",
    "PROGRAMS",
    "IdealizedTrajectory",
    "RotorSize",
    "ballistic_velocity",
    "idealized_ballistic",
    "idealized_summary",
    "max_load_factor",
    "exponential_altitude",
    "heating_parameter",
    "max_temperature_from_heating_parameter",
    "temperature_from_load_density",
    "weight_fraction_constant",
    "radius_constant",
    "constant_stress_coning_at_max_temperature",
    "constant_stress_penalty",
    "glide_lift_to_drag",
    "thickness_square_packing",
    "effective_thickness",
    "rope_length",
    "size_rotor",
]

#: Constant drag coefficient of the idealized solutions (Table 1, Fig 18).
DRAG_COEFFICIENT_IDEALIZED = 1.75
#: N at maximum temperature over N_N, e^(2/3)/3 (eq 32; the report's 0.65).
LOAD_FACTOR_RATIO_MAX_TEMPERATURE = math.exp(2.0 / 3.0) / 3.0
#: u at maximum temperature over u_i, e^(-1/6) (eq 31; 0.85).
VELOCITY_RATIO_MAX_TEMPERATURE = math.exp(-1.0 / 6.0)
#: u at maximum deceleration over u_i, e^(-1/2) (eq 31; 0.61).
VELOCITY_RATIO_MAX_DECELERATION = math.exp(-0.5)
#: tau at maximum deceleration over the maximum, (3/e^2)^(1/8) (eq 34; 0.89).
TEMPERATURE_RATIO_MAX_DECELERATION = (3.0 / math.e**2) ** 0.125
#: k of eq 33 at maximum temperature (erratum E4).
K_MAX_TEMPERATURE = 3.0
#: k of eq 33 at maximum deceleration (erratum E4).
K_MAX_DECELERATION = math.e**2
#: Hub coning at maximum temperature for the constant-margin program (rad), Section VII.B.
BETA_TAU_CONSTANT_MARGIN = 25.0 * math.pi / 180.0
#: Hub coning at maximum deceleration for the constant-stress program (rad), eq 53.
BETA_N_CONSTANT_STRESS = 30.0 * math.pi / 180.0
#: The sizing programs of :func:`size_rotor`.
PROGRAMS = ("constant-margin", "constant-stress", "glide")


def _out(x):
    if x is None:
        return None
    return float(x) if np.ndim(x) == 0 else np.asarray(x, dtype=float)


def _k_si(heating_coeff):
    return c.lees_coefficient_si(v.check_positive("heating_coeff", heating_coeff))


def _angle(name, value):
    return v.check_range(name, value, 0.0, math.pi / 2, "rad", lo_open=True)


def _entry_speed(entry_velocity):
    """Positive speeds (m/s) no faster than any Earth entry of a Sun-bound body."""
    from rotornet_ctrl.entry.case import max_entry_speed
    from rotornet_ctrl.entry.dynamics import EARTH

    uu = np.asarray(v.check_positive("entry_velocity", entry_velocity, "m/s"))
    v_max = max_entry_speed("earth", EARTH)
    if np.any(uu > v_max):
        raise ValueError(f"entry_velocity = {float(np.max(uu)):.6g} m/s is above any Earth entry "
                         f"of a body bound to the Sun ({v_max / 1e3:.1f} km/s)")
    return uu


def _design_coning(name, value):
    # CR-247 Section IV: the heating estimate "requires that the shock be detached", and
    # on a sphere-capped cone that needs beta below about 33 deg (its Ref 14); the closed
    # forms built on that heating do not describe a design coned further.
    b = _angle(name, value)
    if b > c.SHOCK_DETACHMENT_MAX_CONING:
        raise ValueError(f"{name} = {math.degrees(b):.6g} deg is above the shock-detachment "
                         f"limit ({math.degrees(c.SHOCK_DETACHMENT_MAX_CONING):.0f} deg, CR-247 "
                         "Section IV): the heating relations need a detached shock")
    return b


@dataclasses.dataclass(frozen=True)
class IdealizedTrajectory:
    """Table 2: the idealized ballistic entry at maximum temperature and deceleration.

    Attributes
    ----------
    max_temperature : float
        Maximum rim temperature tau_T (K).
    max_heating_rate : float
        Rim heating rate there (W/m^2).
    velocity_at_max_temperature : float
        u = e^(-1/6) u_i (m/s), eq 31.
    density_at_max_temperature : float
        rho = m sin theta / (3 h_s C_D A) (kg/m^3), eq 29.
    deceleration_at_max_temperature : float
        (m/s^2); (e^(2/3)/3) of the maximum, eq 32.
    max_deceleration : float
        N_N g (m/s^2), eq 32.
    velocity_at_max_deceleration : float
        u = e^(-1/2) u_i (m/s), eq 31.
    density_at_max_deceleration : float
        rho = m sin theta / (h_s C_D A) (kg/m^3), eq 29.
    temperature_at_max_deceleration : float
        (3/e^2)^(1/8) tau_T (K), eq 34.
    heating_rate_at_max_deceleration : float
        (W/m^2), eq 33 with k = e^2.
    heating_parameter : float
        pi R^3 C_D / (W sin theta_i) (m^3/N), the abscissa of Fig 18.
    radius : float
        Radius used for the heating (m).
    altitude_at_max_temperature, altitude_at_max_deceleration : float or None
        h_s ln(rho_0 / rho) (m) when the surface density rho_0 was given, else None.
    """

    max_temperature: object
    max_heating_rate: object
    velocity_at_max_temperature: object
    density_at_max_temperature: object
    deceleration_at_max_temperature: object
    max_deceleration: object
    velocity_at_max_deceleration: object
    density_at_max_deceleration: object
    temperature_at_max_deceleration: object
    heating_rate_at_max_deceleration: object
    heating_parameter: object
    radius: object
    altitude_at_max_temperature: object = None
    altitude_at_max_deceleration: object = None

    @property
    def deceleration_at_max_temperature_g(self):
        """Deceleration at maximum temperature in units of g0 (-)."""
        return self.deceleration_at_max_temperature / c.G0

    @property
    def max_deceleration_g(self):
        """Maximum deceleration N_N in units of g0 (-)."""
        return self.max_deceleration / c.G0


def ballistic_velocity(density, weight, area, drag_coefficient, entry_velocity, entry_angle,
                       scale_height):
    """Speed along the idealized ballistic path at a density (Allen & Eggers).

    u = u_i exp(-rho h_s C_D A g / (2 W sin theta)).

    Parameters
    ----------
    density : float or array_like
        Atmospheric density (kg/m^3), >= 0.
    weight : float
        Vehicle weight W = m g0 (N).
    area : float
        Reference (flat-disk) area A (m^2).
    drag_coefficient : float
        C_D (-).
    entry_velocity : float
        u_i (m/s).
    entry_angle : float
        theta_i below the horizontal (rad), in (0, pi/2].
    scale_height : float
        h_s (m).

    Returns
    -------
    float or numpy.ndarray
        Speed (m/s).
    """
    rho = v.check_nonnegative("density", density, "kg/m^3")
    m = v.check_positive("weight", weight, "N") / c.G0
    a = v.check_positive("area", area, "m^2")
    cd = v.check_positive("drag_coefficient", drag_coefficient)
    ui = v.check_positive("entry_velocity", entry_velocity, "m/s")
    th = _angle("entry_angle", entry_angle)
    hs = v.check_positive("scale_height", scale_height, "m")
    return _out(ui * np.exp(-np.asarray(rho) * hs * cd * a / (2.0 * m * np.sin(th))))


def max_load_factor(entry_velocity, entry_angle, scale_height):
    """Maximum load factor of the idealized ballistic entry, eq (32).

    Parameters
    ----------
    entry_velocity : float or array_like
        u_i (m/s).
    entry_angle : float or array_like
        theta_i (rad), in (0, pi/2].
    scale_height : float or array_like
        h_s (m).

    Returns
    -------
    float or numpy.ndarray
        N_N = u_i^2 sin theta_i / (2 g e h_s) (-).
    """
    ui = v.check_positive("entry_velocity", entry_velocity, "m/s")
    th = _angle("entry_angle", entry_angle)
    hs = v.check_positive("scale_height", scale_height, "m")
    return _out(np.asarray(ui) ** 2 * np.sin(th) / (2.0 * c.G0 * math.e * np.asarray(hs)))


def exponential_altitude(density, surface_density, scale_height):
    """Altitude of a density in the exponential atmosphere rho_0 exp(-h/h_s).

    Parameters
    ----------
    density : float or array_like
        Density (kg/m^3), > 0.
    surface_density : float
        rho_0 (kg/m^3), > 0.
    scale_height : float
        h_s (m), > 0.

    Returns
    -------
    float or numpy.ndarray
        h = h_s ln(rho_0 / rho) (m).

    Raises
    ------
    ComputationError
        If the density exceeds the surface density (the point lies underground).
    """
    rho = np.asarray(v.check_positive("density", density, "kg/m^3"))
    r0 = v.check_positive("surface_density", surface_density, "kg/m^3")
    hs = v.check_positive("scale_height", scale_height, "m")
    if np.any(rho > r0):
        raise ComputationError(
            f"density {float(np.max(rho)):.6g} kg/m^3 exceeds the surface density "
            f"{r0:.6g} kg/m^3: the point would lie below the surface"
        )
    return _out(hs * np.log(r0 / rho))


def idealized_ballistic(weight, area, drag_coefficient, entry_velocity, entry_angle,
                        scale_height, radius=None, heating_coeff=c.RIM_HEATING_COEFF_ENGLISH,
                        eps_vf=c.EPS_VF_REPORT, surface_density=None):
    """Table 2: conditions at maximum temperature and maximum deceleration.

    Parameters
    ----------
    weight : float or array_like
        Vehicle weight W (N), > 0.
    area : float or array_like
        Flat-disk area A (m^2), > 0.
    drag_coefficient : float or array_like
        Constant C_D (-), > 0.
    entry_velocity : float or array_like
        u_i (m/s), > 0.
    entry_angle : float or array_like
        theta_i below the horizontal (rad), in (0, pi/2].
    scale_height : float or array_like
        h_s (m), > 0.
    radius : float or array_like, optional
        Radius in the heating law (m); default sqrt(A/pi).
    heating_coeff : float, optional
        K of eq 27 in English units (default 18e-9, eq 12).
    eps_vf : float, optional
        Emissivity times view factor (-), default 1.4.
    surface_density : float, optional
        rho_0 of the exponential atmosphere (kg/m^3), for the altitudes.

    Returns
    -------
    IdealizedTrajectory
        Both columns of Table 2.
    """
    w = np.asarray(v.check_positive("weight", weight, "N"))
    a = np.asarray(v.check_positive("area", area, "m^2"))
    cd = np.asarray(v.check_positive("drag_coefficient", drag_coefficient))
    ui = _entry_speed(entry_velocity)
    th = np.asarray(_angle("entry_angle", entry_angle))
    hs = np.asarray(v.check_positive("scale_height", scale_height, "m"))
    r = np.sqrt(a / math.pi) if radius is None else np.asarray(
        v.check_positive("radius", radius, "m"))
    k = _k_si(heating_coeff)
    e = v.check_positive("eps_vf", eps_vf)
    m = w / c.G0
    rho_n = m * np.sin(th) / (hs * cd * a)
    rho_t = rho_n / 3.0
    u_t = ui * VELOCITY_RATIO_MAX_TEMPERATURE
    u_n = ui * VELOCITY_RATIO_MAX_DECELERATION
    q_t = k * np.sqrt(rho_t / r) * u_t**3
    q_n = k * np.sqrt(rho_n / r) * u_n**3
    tau_t = (q_t / (c.STEFAN_BOLTZMANN * e)) ** 0.25
    tau_n = (q_n / (c.STEFAN_BOLTZMANN * e)) ** 0.25
    dec_t = 0.5 * rho_t * u_t**2 * cd * a / m
    dec_n = 0.5 * rho_n * u_n**2 * cd * a / m
    alt_t = alt_n = None
    if surface_density is not None:
        alt_t = exponential_altitude(rho_t, surface_density, hs)
        alt_n = exponential_altitude(rho_n, surface_density, hs)
    return IdealizedTrajectory(
        max_temperature=_out(tau_t),
        max_heating_rate=_out(q_t),
        velocity_at_max_temperature=_out(u_t),
        density_at_max_temperature=_out(rho_t),
        deceleration_at_max_temperature=_out(dec_t),
        max_deceleration=_out(dec_n),
        velocity_at_max_deceleration=_out(u_n),
        density_at_max_deceleration=_out(rho_n),
        temperature_at_max_deceleration=_out(tau_n),
        heating_rate_at_max_deceleration=_out(q_n),
        heating_parameter=_out(math.pi * r**3 * cd / (w * np.sin(th))),
        radius=_out(r),
        altitude_at_max_temperature=_out(alt_t),
        altitude_at_max_deceleration=_out(alt_n),
    )


def heating_parameter(radius, drag_coefficient, weight, entry_angle):
    """The heating parameter pi R^3 C_D / (W sin theta) of Fig 18.

    Parameters
    ----------
    radius : float or array_like
        R (m).
    drag_coefficient : float or array_like
        C_D (-).
    weight : float or array_like
        W (N).
    entry_angle : float or array_like
        theta_i (rad), in (0, pi/2].

    Returns
    -------
    float or numpy.ndarray
        Parameter (m^3/N).
    """
    r = np.asarray(v.check_positive("radius", radius, "m"))
    cd = v.check_positive("drag_coefficient", drag_coefficient)
    w = v.check_positive("weight", weight, "N")
    th = _angle("entry_angle", entry_angle)
    return _out(math.pi * r**3 * cd / (w * np.sin(th)))


def max_temperature_from_heating_parameter(parameter, entry_velocity, scale_height,
                                           heating_coeff=c.RIM_HEATING_COEFF_ENGLISH,
                                           eps_vf=c.EPS_VF_REPORT):
    """Maximum temperature of the idealized ballistic entry against Fig 18's parameter.

    From eqs 32-33 with k = 3: q_max^2 = K^2 u_i^6 / (3 e g h_s P), where
    P = pi R^3 C_D / (W sin theta_i).

    Parameters
    ----------
    parameter : float or array_like
        P (m^3/N), > 0.
    entry_velocity : float or array_like
        u_i (m/s).
    scale_height : float or array_like
        h_s (m).
    heating_coeff : float, optional
        K in English units (default 18e-9).
    eps_vf : float, optional
        Emissivity times view factor (-).

    Returns
    -------
    float or numpy.ndarray
        Maximum temperature (K).
    """
    p = np.asarray(v.check_positive("parameter", parameter, "m^3/N"))
    ui = np.asarray(v.check_positive("entry_velocity", entry_velocity, "m/s"))
    hs = np.asarray(v.check_positive("scale_height", scale_height, "m"))
    e = v.check_positive("eps_vf", eps_vf)
    k = _k_si(heating_coeff)
    q = k * ui**3 / np.sqrt(K_MAX_TEMPERATURE * math.e * c.G0 * hs * p)
    return _out((q / (c.STEFAN_BOLTZMANN * e)) ** 0.25)


def temperature_from_load_density(load_density, velocity,
                                  heating_coeff=c.RIM_HEATING_COEFF_ENGLISH,
                                  eps_vf=c.EPS_VF_REPORT):
    """Rim temperature against the load density N W / (C_D pi R^3), eq (59), Fig 30.

    Parameters
    ----------
    load_density : float or array_like
        N W / (C_D pi R^3) (N/m^3), > 0.
    velocity : float or array_like
        Local flight speed (m/s), > 0.
    heating_coeff : float, optional
        K in English units (default 18e-9).
    eps_vf : float, optional
        Emissivity times view factor (-).

    Returns
    -------
    float or numpy.ndarray
        Temperature (K) with sigma eps(VF) tau^4 = sqrt(2) K u^2 sqrt(load density).
    """
    ld = np.asarray(v.check_positive("load_density", load_density, "N/m^3"))
    uu = np.asarray(v.check_positive("velocity", velocity, "m/s"))
    e = v.check_positive("eps_vf", eps_vf)
    q = math.sqrt(2.0) * _k_si(heating_coeff) * uu**2 * np.sqrt(ld)
    return _out((q / (c.STEFAN_BOLTZMANN * e)) ** 0.25)


def weight_fraction_constant(drag_coefficient=DRAG_COEFFICIENT_IDEALIZED,
                             eps_vf=c.EPS_VF_REPORT,
                             heating_coeff=c.RIM_HEATING_COEFF_ENGLISH,
                             coning_angle=BETA_TAU_CONSTANT_MARGIN,
                             load_factor_ratio=LOAD_FACTOR_RATIO_MAX_TEMPERATURE):
    """The numerical constant of eq (42), from eq (41) with erratum E1, English units.

    W_R/W_P = C u_i^(4/3) N_N^(4/3) W^(1/3) / ((sigma tau^4)^(2/3) lambda), u in ft/s,
    W in lb, sigma tau^4 in Btu/ft^2 s, lambda in ft, with
    C = (N_tau/N_N) pi / (2 sin beta_tau) (2K^2/(3 C_D pi))^(1/3) / eps(VF)^(2/3).

    Parameters
    ----------
    drag_coefficient : float, optional
        C_D (-), default 1.75.
    eps_vf : float, optional
        eps(VF) (-), default 1.4.
    heating_coeff : float, optional
        K in English units, default 18e-9.
    coning_angle : float, optional
        beta_tau (rad), default 25 deg.
    load_factor_ratio : float, optional
        N_tau / N_N (-), default e^(2/3)/3 (the report rounds it to 0.65).

    Returns
    -------
    float
        C (report units); the report prints 6.5e-6.
    """
    b = _angle("coning_angle", coning_angle)
    return (v.check_positive("load_factor_ratio", load_factor_ratio) * math.pi
            / (2.0 * math.sin(b)) * radius_constant(drag_coefficient, eps_vf, heating_coeff))


def radius_constant(drag_coefficient=DRAG_COEFFICIENT_IDEALIZED, eps_vf=c.EPS_VF_REPORT,
                    heating_coeff=c.RIM_HEATING_COEFF_ENGLISH):
    """The numerical constant of eq (45), from eq (44) with erratum E1, English units.

    R = C u_i^(4/3) N_N^(1/3) W^(1/3) / (sigma tau^4)^(2/3), R in ft, with
    C = (2K^2/(3 C_D pi))^(1/3) / eps(VF)^(2/3).

    Parameters
    ----------
    drag_coefficient : float, optional
        C_D (-), default 1.75.
    eps_vf : float, optional
        eps(VF) (-), default 1.4.
    heating_coeff : float, optional
        K in English units, default 18e-9.

    Returns
    -------
    float
        C (report units); the report prints 2.8e-6.
    """
    cd = v.check_positive("drag_coefficient", drag_coefficient)
    e = v.check_positive("eps_vf", eps_vf)
    k = v.check_positive("heating_coeff", heating_coeff)
    return (2.0 * k**2 / (3.0 * cd * math.pi)) ** (1.0 / 3.0) / e ** (2.0 / 3.0)


def constant_stress_coning_at_max_temperature(coning_angle_max_deceleration=BETA_N_CONSTANT_STRESS):
    """Hub coning at maximum temperature for constant hub stress, eq (53).

    Parameters
    ----------
    coning_angle_max_deceleration : float, optional
        beta_N (rad), default 30 deg.

    Returns
    -------
    float
        beta_tau = asin((N_tau/N_N) sin beta_N) (rad); 18.9 deg for 30 deg.
    """
    b = _angle("coning_angle_max_deceleration", coning_angle_max_deceleration)
    return math.asin(LOAD_FACTOR_RATIO_MAX_TEMPERATURE * math.sin(b))


def constant_stress_penalty(coning_angle_margin=BETA_TAU_CONSTANT_MARGIN,
                            coning_angle_stress=BETA_N_CONSTANT_STRESS,
                            load_factor_ratio=LOAD_FACTOR_RATIO_MAX_TEMPERATURE):
    """Weight ratio constant-stress / constant-margin (Section VII.C).

    Parameters
    ----------
    coning_angle_margin : float, optional
        beta_tau of the constant-margin program (rad), default 25 deg.
    coning_angle_stress : float, optional
        beta_N of the constant-stress program (rad), default 30 deg.
    load_factor_ratio : float, optional
        N_tau / N_N (-), default e^(2/3)/3.

    Returns
    -------
    float
        sin beta_tau / ((N_tau/N_N) sin beta_N) (-); the report's 1.30.
    """
    bm = _angle("coning_angle_margin", coning_angle_margin)
    bs = _angle("coning_angle_stress", coning_angle_stress)
    r = v.check_positive("load_factor_ratio", load_factor_ratio)
    return math.sin(bm) / (r * math.sin(bs))


def glide_lift_to_drag(velocity, load_factor, orbit_velocity=c.ORBIT_VELOCITY_REPORT):
    """Lift-to-drag ratio for an equilibrium glide, eqs (54)-(55).

    Parameters
    ----------
    velocity : float or array_like
        Flight speed u = sqrt(n) U (m/s).
    load_factor : float or array_like
        Drag load factor N along the path (-).
    orbit_velocity : float, optional
        U = sqrt(r g) (m/s), default the report's 26,000 ft/s.

    Returns
    -------
    float or numpy.ndarray
        L/D = (1 - n) / N (-); negative (downward lift) above orbital speed.
    """
    uu = np.asarray(v.check_positive("velocity", velocity, "m/s"))
    n_load = np.asarray(v.check_positive("load_factor", load_factor))
    big_u = v.check_positive("orbit_velocity", orbit_velocity, "m/s")
    return _out((1.0 - (uu / big_u) ** 2) / n_load)


def thickness_square_packing(rotor_weight, radius, density):
    """Thinnest-part thickness of the disk, square packing of round fibres, eq (48).

    Parameters
    ----------
    rotor_weight : float or array_like
        W_R (N).
    radius : float or array_like
        R (m).
    density : float
        Fibre density rho_f (kg/m^3).

    Returns
    -------
    float or numpy.ndarray
        t_sq = 8 / (pi^2 rho_f g) W_R / (pi R^2) (m).
    """
    # eq (48): square packing of round fibres, t_sq = (4/pi) t_e.
    return _out(4.0 / math.pi * np.asarray(effective_thickness(rotor_weight, radius, density)))


def effective_thickness(rotor_weight, radius, density):
    """Effective (solid) thickness of the cylindrical development, eqs (46)-(47).

    Parameters
    ----------
    rotor_weight : float or array_like
        W_R (N).
    radius : float or array_like
        R (m).
    density : float
        Fibre density rho_f (kg/m^3).

    Returns
    -------
    float or numpy.ndarray
        t_e = W_R / (rho_f g A_cyl), A_cyl = (pi/2) pi R^2 (m).
    """
    wr = np.asarray(v.check_positive("rotor_weight", rotor_weight, "N"))
    r = np.asarray(v.check_positive("radius", radius, "m"))
    rho = v.check_positive("density", density, "kg/m^3")
    return _out(wr / (rho * c.G0 * 0.5 * math.pi**2 * r**2))


def rope_length(radius, coning_angle):
    """Length of a rope of the rotor's weight carrying its load, eq (61).

    Parameters
    ----------
    radius : float or array_like
        R (m).
    coning_angle : float or array_like
        Hub coning angle beta (rad), in (0, pi/2].

    Returns
    -------
    float or numpy.ndarray
        l = (pi/2) R / sin beta (m); pi R at 30 deg.
    """
    r = np.asarray(v.check_positive("radius", radius, "m"))
    b = _angle("coning_angle", coning_angle)
    return _out(0.5 * math.pi * r / np.sin(b))


@dataclasses.dataclass(frozen=True)
class RotorSize:
    """A Rotornet sized by :func:`size_rotor`.

    Attributes
    ----------
    program : str
        ``"constant-margin"``, ``"constant-stress"`` or ``"glide"``.
    material : str
        Material name.
    safety_factor : float
        Safety factor on the ultimate strength (-).
    temperature : float
        Design (maximum) rim temperature tau (K).
    material_temperature : float
        Temperature of the working stress (K); ``temperature`` unless given.
    radius : float
        R (m): eq 44 (ballistic) or eq 57 (glide).
    weight_fraction : float
        W_R / W_P (-): eq 41, 52 or 58.
    rotor_weight : float
        W_R (N).
    thickness : float
        t_sq, thinnest part with square packing (m), eq 48.
    effective_thickness : float
        t_e (m), eqs 46-47.
    fibre_area : float
        Total fibre cross-section at the hub a_f (m^2), eq 37.
    working_stress : float
        s_w at tau (Pa).
    specific_strength : float
        lambda = s_w / (rho_f g) (m), eq 39.
    coning_angle : float
        Hub coning at the design point used in eq 38 (rad).
    coning_angle_at_max_temperature : float
        (rad): 25 deg (margin), 19 deg (stress, eq 53), the glide's beta.
    coning_angle_at_max_deceleration : float or None
        (rad): 30 deg for constant stress; None for constant margin (not
        determined by the closed forms) and glide (steady).
    load_factor : float
        N_N of the ballistic entry or N of the glide (-), as given.
    load_factor_at_max_temperature : float
        N at the design temperature (-): (e^(2/3)/3) N_N, or N for the glide.
    heating_rate : float
        sigma eps(VF) tau^4 at the design point (W/m^2).
    density : float
        Atmospheric density at the design point (kg/m^3), eq 30 or eq 28.
    velocity_at_max_temperature : float
        (m/s): e^(-1/6) u_i, or the glide speed.
    load_density : float
        N W / (C_D pi R^3) at the design point (N/m^3), eq 59.
    rope_length : float
        Eq 61 at the design point's coning angle (m).
    lift_to_drag : float or None
        L/D = (1 - n)/N for the glide (eq 55), else None.
    velocity_ratio_squared : float or None
        n = (u/U)^2 for the glide, else None.
    entry_angle : float or None
        Ballistic entry angle from eq 32 when a scale height was given (rad).
    altitude : float or None
        Altitude of the design point (m) when a surface density and scale height
        were given.
    """

    program: str
    material: str
    safety_factor: float
    temperature: object
    material_temperature: object
    radius: object
    weight_fraction: object
    rotor_weight: object
    thickness: object
    effective_thickness: object
    fibre_area: object
    working_stress: object
    specific_strength: object
    coning_angle: object
    coning_angle_at_max_temperature: object
    coning_angle_at_max_deceleration: object
    load_factor: object
    load_factor_at_max_temperature: object
    heating_rate: object
    density: object
    velocity_at_max_temperature: object
    load_density: object
    rope_length: object
    lift_to_drag: object = None
    velocity_ratio_squared: object = None
    entry_angle: object = None
    altitude: object = None

    @property
    def outside_model(self):
        """Why the closed forms do not describe this design (one line), or None.

        The closed forms carry the whole deceleration in the hub fibres (eqs 13, 16),
        "essentially correct for small rotor weight fractions" (CR-247 Section V): a
        rotor heavier than its payload (W_R/W_P > 1, eq 38) is outside them.  The
        formulas are still evaluated (their scaling holds as algebra); ``rotornet
        size`` refuses such a result (exit 1).
        """
        f = float(np.max(self.weight_fraction))
        if f > 1.0:
            return (f"the sized rotor weighs {f:.3g} times its payload (eq 38): the closed "
                    "forms hold only for small rotor weight fractions (CR-247 Section V); "
                    "a lower speed or load factor gives a lighter rotor")
        return None


def size_rotor(weight, entry_velocity, load_factor, temperature, material, safety_factor,
               program="constant-margin", drag_coefficient=DRAG_COEFFICIENT_IDEALIZED,
               eps_vf=c.EPS_VF_REPORT, heating_coeff=c.RIM_HEATING_COEFF_ENGLISH,
               coning_angle=None, orbit_velocity=c.ORBIT_VELOCITY_REPORT,
               scale_height=None, surface_density=None, material_temperature=None):
    """Size a Rotornet for a mission: radius, weight fraction, thickness (eqs 35-61).

    Parameters
    ----------
    weight : float or array_like
        Payload (vehicle) weight W = W_P (N), > 0.
    entry_velocity : float or array_like
        Ballistic: entry speed u_i (m/s).  Glide: the glide speed u (m/s).
    load_factor : float or array_like
        Ballistic: the maximum load factor N_N (-).  Glide: N along the path (-).
    temperature : float or array_like
        Maximum (design) rim temperature tau (K), below the material's
        zero-strength temperature.
    material : str or Material
        Fibre (see :func:`rotornet_ctrl.materials.get_material`).
    safety_factor : float
        Safety factor on the ultimate strength (-), >= 1.
    program : str, optional
        ``"constant-margin"`` (default), ``"constant-stress"`` or ``"glide"``.
    drag_coefficient : float, optional
        Constant C_D (-), default 1.75.
    eps_vf : float, optional
        Emissivity times view factor (-), default 1.4.
    heating_coeff : float, optional
        K of eq 27 in English units, default 18e-9.
    coning_angle : float, optional
        Hub coning (rad) at the design point: beta_tau for constant margin
        (default 25 deg), beta_N at maximum deceleration for constant stress
        (default 30 deg), the glide's steady beta (default 30 deg, the design
        limit; the report does not state the glide example's beta).
    orbit_velocity : float, optional
        U = sqrt(r g) for the glide (m/s), default 26,000 ft/s.
    scale_height : float, optional
        h_s (m): gives the ballistic entry angle (eq 32) and, with
        ``surface_density``, the altitude.
    surface_density : float, optional
        rho_0 of the exponential atmosphere (kg/m^3), for the altitude.
    material_temperature : float or array_like, optional
        Temperature at which the working stress is taken (K), when it differs
        from the convective design temperature that sets the radius; default
        ``temperature``.  The glide example (Section VII.D) is sized for
        1650 degF convective, and radiant heating then raises the surface to
        about 1800 degF.

    Returns
    -------
    RotorSize
        The sized rotor (see its attributes).

    Raises
    ------
    ValueError
        For bad input (non-positive weight, speed, load factor, a temperature
        beyond the material, an unknown material or program, an angle outside
        (0, 90] deg or a design coning above the 33 deg shock-detachment limit, an
        entry speed above any Earth entry of a Sun-bound body, a glide with
        |L/D| > 1 where eqs 55-58 do not hold).
    ComputationError
        If the sized rotor outweighs its payload (W_R/W_P > 1), outside the small
        weight-fraction model.
    """
    v.check_choice("program", program, PROGRAMS)
    mat = material if isinstance(material, Material) else get_material(material)
    w = np.asarray(v.check_positive("weight", weight, "N"))
    uu = _entry_speed(entry_velocity)
    n_load = np.asarray(v.check_positive("load_factor", load_factor))
    tau = np.asarray(v.check_positive("temperature", temperature, "K"))
    sf = v.check_range("safety_factor", safety_factor, 1.0, math.inf)
    cd = v.check_positive("drag_coefficient", drag_coefficient)
    e = v.check_positive("eps_vf", eps_vf)
    k = _k_si(heating_coeff)
    tau_m = tau if material_temperature is None else np.asarray(
        v.check_positive("material_temperature", material_temperature, "K"))
    s_w = np.asarray(mat.working_stress(tau_m, safety_factor=sf))
    if np.any(s_w <= 0):
        raise ValueError(
            f"temperature = {float(np.max(tau_m)):.6g} K is at the zero-strength point of "
            f"{mat.name!r} ({mat.zero_strength_temperature:.6g} K): no working stress left"
        )
    lam = s_w / (mat.density * c.G0)
    q = c.STEFAN_BOLTZMANN * e * tau**4
    lift_to_drag = n_ratio = entry_angle = None
    beta_n = None
    if program == "glide":
        beta = _design_coning("coning_angle", BETA_N_CONSTANT_STRESS if coning_angle is None
                              else coning_angle)
        big_u = v.check_positive("orbit_velocity", orbit_velocity, "m/s")
        n_ratio = (uu / big_u) ** 2
        lift_to_drag = (1.0 - n_ratio) / n_load
        if np.any(np.abs(lift_to_drag) > 1.0):
            raise ValueError(
                f"load_factor = {float(np.min(n_load)):.6g} with entry_velocity = "
                f"{float(np.max(uu)):.6g} m/s needs |L/D| = "
                f"{float(np.max(np.abs(lift_to_drag))):.3g}; eqs 55-58 hold only for "
                "|L/D| << 1 (allowed: |L/D| <= 1)"
            )
        # eq 57: k = 1 (steady), R^3 = (2K^2/(pi C_D)) W u^4 N / q^2
        radius = (2.0 * k**2 / (math.pi * cd) * w * uu**4 * n_load / q**2) ** (1.0 / 3.0)
        n_design = n_load
        beta_tau = beta
        u_design = uu
        rho = 2.0 * n_load * w / (cd * math.pi * radius**2 * uu**2)  # eq 28
    else:
        # eq 44 (eq 35 with k = 3, N = N_N)
        radius = (2.0 * k**2 / (K_MAX_TEMPERATURE * cd * math.pi) * uu**4 * n_load * w
                  / q**2) ** (1.0 / 3.0)
        if program == "constant-margin":
            beta = _design_coning("coning_angle", BETA_TAU_CONSTANT_MARGIN
                                  if coning_angle is None else coning_angle)
            beta_tau = beta
            n_design = LOAD_FACTOR_RATIO_MAX_TEMPERATURE * n_load
        else:
            beta_n = _design_coning("coning_angle", BETA_N_CONSTANT_STRESS
                                    if coning_angle is None else coning_angle)
            beta = beta_n
            beta_tau = constant_stress_coning_at_max_temperature(beta_n)
            n_design = n_load  # eq 52: hub equilibrium at max deceleration, lambda_N = lambda_tau
        u_design = uu * VELOCITY_RATIO_MAX_TEMPERATURE
        rho = (2.0 * math.e * n_load * w
               / (K_MAX_TEMPERATURE * cd * math.pi * radius**2 * uu**2))  # eq 30
        if scale_height is not None:
            hs = v.check_positive("scale_height", scale_height, "m")
            sin_th = 2.0 * c.G0 * math.e * hs * n_load / uu**2  # eq 32
            if np.any(sin_th > 1.0):
                raise ValueError(
                    f"load_factor = {float(np.max(n_load)):.6g} cannot be reached at "
                    f"entry_velocity = {float(np.min(uu)):.6g} m/s with scale_height = "
                    f"{hs:.6g} m (eq 32 needs sin(theta) = {float(np.max(sin_th)):.3g} > 1)"
                )
            entry_angle = np.arcsin(sin_th)
    # eq 38 at the design point: W_R/W_P = pi R N / (2 lambda sin beta)
    fraction = math.pi * radius * n_design / (2.0 * lam * math.sin(beta))
    w_r = fraction * w
    n_tau = n_load if program == "glide" else LOAD_FACTOR_RATIO_MAX_TEMPERATURE * n_load
    altitude = None
    if surface_density is not None:
        if scale_height is None:
            raise ValueError("surface_density needs scale_height (m) for the altitude")
        altitude = exponential_altitude(rho, surface_density, scale_height)
    return RotorSize(
        program=program,
        material=mat.name,
        safety_factor=float(sf),
        temperature=_out(tau),
        material_temperature=_out(tau_m),
        radius=_out(radius),
        weight_fraction=_out(fraction),
        rotor_weight=_out(w_r),
        thickness=thickness_square_packing(w_r, radius, mat.density),
        effective_thickness=effective_thickness(w_r, radius, mat.density),
        fibre_area=_out(w_r / (mat.density * c.G0 * 0.5 * math.pi * radius)),
        working_stress=_out(s_w),
        specific_strength=_out(lam),
        coning_angle=float(beta),
        coning_angle_at_max_temperature=float(beta_tau),
        coning_angle_at_max_deceleration=None if beta_n is None else float(beta_n),
        load_factor=_out(n_load),
        load_factor_at_max_temperature=_out(n_tau),
        heating_rate=_out(q),
        density=_out(rho),
        velocity_at_max_temperature=_out(u_design),
        load_density=_out(n_tau * w / (cd * math.pi * radius**3)),
        rope_length=rope_length(radius, beta),
        lift_to_drag=_out(lift_to_drag),
        velocity_ratio_squared=_out(n_ratio),
        entry_angle=_out(entry_angle),
        altitude=_out(altitude),
    )


def idealized_summary(result, weight, area, drag_coefficient, entry_velocity, entry_angle,
                      scale_height, eps_vf):
    """Flat dictionary of the inputs and a Table 2 result, in SI and the report's units.

    Keys are ``<quantity>_<unit>`` (``max_temperature_K`` beside
    ``max_temperature_degF``), as ``rotornet idealized --json`` prints them.

    Parameters
    ----------
    result : IdealizedTrajectory
        What :func:`idealized_ballistic` returned for these inputs.
    weight : float
        W (N).
    area : float
        A (m^2).
    drag_coefficient : float
        C_D (-).
    entry_velocity : float
        u_i (m/s).
    entry_angle : float
        theta_i (rad).
    scale_height : float
        h_s (m).
    eps_vf : float
        Emissivity times view factor (-).

    Returns
    -------
    dict
        Inputs and results, both unit systems.
    """
    r = result
    out = {}
    _u.both_units(out, "weight", weight, "N", "lb")
    _u.both_units(out, "area", area, "m2", "ft2")
    out["drag_coefficient"] = float(drag_coefficient)
    _u.both_units(out, "entry_velocity", entry_velocity, "m_s", "ft_s")
    _u.both_units(out, "entry_angle", entry_angle, "rad", "deg")
    _u.both_units(out, "scale_height", scale_height, "m", "ft")
    out["eps_vf"] = float(eps_vf)
    pairs = [
        ("radius", r.radius, "m", "ft"),
        ("max_temperature", r.max_temperature, "K", "degF"),
        ("max_heating_rate", r.max_heating_rate, "W_m2", "btu_ft2_s"),
        ("velocity_at_max_temperature", r.velocity_at_max_temperature, "m_s", "ft_s"),
        ("density_at_max_temperature", r.density_at_max_temperature, "kg_m3", "slug_ft3"),
        ("deceleration_at_max_temperature", r.deceleration_at_max_temperature, "m_s2", "g"),
        ("max_deceleration", r.max_deceleration, "m_s2", "g"),
        ("velocity_at_max_deceleration", r.velocity_at_max_deceleration, "m_s", "ft_s"),
        ("density_at_max_deceleration", r.density_at_max_deceleration, "kg_m3", "slug_ft3"),
        ("temperature_at_max_deceleration", r.temperature_at_max_deceleration, "K", "degF"),
        ("heating_rate_at_max_deceleration", r.heating_rate_at_max_deceleration, "W_m2",
         "btu_ft2_s"),
    ]
    for name, value, si, rep in pairs:
        _u.both_units(out, name, value, si, rep)
    out["heating_parameter_m3_N"] = float(r.heating_parameter)
    out["heating_parameter_ft3_lb"] = float(r.heating_parameter * _u.LBF / _u.FT**3)
    if r.altitude_at_max_temperature is not None:
        _u.both_units(out, "altitude_at_max_temperature", r.altitude_at_max_temperature, "m", "ft")
        _u.both_units(out, "altitude_at_max_deceleration", r.altitude_at_max_deceleration, "m",
                      "ft")
    return out
