"""The flight condition of the 8-DOF linear model: vehicle, hub, net and steady state (SI).

Coordinates, frames and signs are those of ``derivations/README.md``: Z points
along the flight direction (upstream, toward the oncoming air); the hub and net
spin at ``spin_rate`` about +Z; the payload cg lies ``cg_height`` *aft* of the
hub plane (toward the payload, away from the flow), so a positive ``cg_height``
is the destabilising "column" arrangement of CR-247 Section IX.
"""

import contextlib
import contextvars
import dataclasses
import functools
import math
import warnings

import numpy as np

from rotornet_ctrl import _validate as v
from rotornet_ctrl import units as un
from rotornet_ctrl.constants import G0
from rotornet_ctrl.errors import ComputationError, OffEquilibriumWarning
from rotornet_ctrl.net import STANDARD_NET, NetDesign

from . import _generated as gen

__all__ = ["FlightCondition", "net_generator_moments", "net_inboard", "REPORT_VEHICLE",
           "NET_TILT_CHOICES", "VEHICLE_FIELDS", "EQUILIBRIUM_TOLERANCE"]

#: Kinematics of the net tilt mode: generators flapping only, or the (nearly) rigid
#: tilt of the cone (CR-247 Section IX); see ``derivations/README.md``.
NET_TILT_CHOICES = ("flap", "rigid")


def net_generator_moments(design, net_mass, net_radius, hub_radius):
    """Return the net's mass moments along the generator, measured from the hub ring.

    The exactly conical net keeps the flat net's radial mass distribution along
    its generators: the material at flat radius r sits at generator distance
    s = r - b from the hinge.  ``Mn_k = integral_b^R (r - b)^k dm`` follows from
    the net model's radial moments by the binomial theorem.

    Parameters
    ----------
    design : NetDesign
        The net (mass distribution of net and tip tabs).
    net_mass : float or array_like
        Net mass m_R, net plus tabs, over the whole disk (kg).
    net_radius : float or array_like
        Effective radius R (m).
    hub_radius : float or array_like
        Hub ring radius b (m), 0 <= b < R.

    Returns
    -------
    tuple of numpy.ndarray
        ``(Mn0, Mn1, Mn2)`` in kg, kg m, kg m^2 (broadcast shape).

    Examples
    --------
    >>> from rotornet_ctrl.net import NetDesign
    >>> flat = NetDesign(gamma_tip=math.pi / 2, tab_radius_increase=0.0, hub_radius_over_R=0.0)
    >>> [round(float(x), 5) for x in net_generator_moments(flat, 1.0, 1.0, 0.0)]
    [1.0, 0.63662, 0.5]
    """
    mR, R, b = np.broadcast_arrays(*(np.asarray(x, dtype=float)
                                     for x in (net_mass, net_radius, hub_radius)))
    x = b / R
    mom = _moments_table(design, x)
    r0, r1, r2 = mom[..., 0], mom[..., 1], mom[..., 2]
    m0 = mR * r0
    m1 = mR * R * (r1 - x * r0)
    m2 = mR * R**2 * (r2 - 2 * x * r1 + x**2 * r0)
    return m0, m1, m2


@functools.lru_cache(maxsize=65536)
def _radial_moments(design, b_over_R):
    """(k = 0, 1, 2) radial moments of the net outboard of b/R (cached: sweeps repeat b)."""
    return tuple(design.radial_moment(k, b_over_R) for k in range(3))


def net_inboard(design, net_mass, net_radius, hub_radius):
    """Return the mass and polar inertia of the net inside the hub ring (r < b).

    That part of the disk is clamped in the hub, so it moves with the hub: a flat
    disk in the hub plane, centred on the axis, spinning with the hub.  Its mass adds
    to the hub mass, its polar moment integral_0^b r^2 dm to the hub's polar inertia
    and half of it (perpendicular-axis theorem, a flat body) to the hub's transverse
    inertia about the hub centre.

    Parameters
    ----------
    design : NetDesign
        The net (mass distribution of net and tip tabs).
    net_mass : float or array_like
        Net mass m_R, net plus tabs, over the whole disk (kg).
    net_radius : float or array_like
        Effective radius R (m).
    hub_radius : float or array_like
        Hub ring radius b (m), 0 <= b < R.

    Returns
    -------
    tuple of numpy.ndarray
        ``(mass, polar_inertia)`` in kg and kg m^2 (broadcast shape); both 0 for b = 0.

    Examples
    --------
    >>> from rotornet_ctrl.net import NetDesign
    >>> flat = NetDesign(gamma_tip=math.pi / 2, tab_radius_increase=0.0, hub_radius_over_R=0.0)
    >>> [round(float(x), 6) for x in net_inboard(flat, 1.0, 1.0, 0.0)]
    [0.0, 0.0]
    """
    mR, R, b = np.broadcast_arrays(*(np.asarray(x, dtype=float)
                                     for x in (net_mass, net_radius, hub_radius)))
    mom = _moments_table(design, b / R)
    whole = _radial_moments(design, 0.0)
    mass = mR * (whole[0] - mom[..., 0])
    polar = mR * R**2 * (whole[2] - mom[..., 2])
    return mass, polar


def _moments_table(design, x):
    """Radial moments (..., 3) outboard of each b/R in ``x`` (evaluated once per value)."""
    ux, inv = np.unique(np.ravel(x), return_inverse=True)
    mom = np.array([_radial_moments(design, float(xi)) for xi in ux])
    return mom[inv].reshape(np.shape(x) + (3,))


#: Largest relative equilibrium residual (:meth:`FlightCondition.equilibrium_residuals`)
#: a directly constructed rigid-tilt condition may have without a warning.  A steady
#: state written out to 6 significant digits and read back stays below it (rounding
#: of 5e-7 per field, a few fields in each residual); anything larger is another state.
EQUILIBRIUM_TOLERANCE = 1e-5

# set while the equilibrium constructors build conditions (their probes are off
# equilibrium on purpose, their results are on it): no check, no warning
_BUILDING_EQUILIBRIUM = contextvars.ContextVar("building_equilibrium", default=False)


@contextlib.contextmanager
def _equilibrium_build():
    token = _BUILDING_EQUILIBRIUM.set(True)
    try:
        yield
    finally:
        _BUILDING_EQUILIBRIUM.reset(token)


#: The report's manned ballistic vehicle (Fig 17 trajectory, Fig 19 rotor), SI.
#: Each entry: value and where it comes from.
REPORT_VEHICLE = {
    # Fig 17 / Table 1: a 2000-lb vehicle; Fig 19: the rotor weighs 60 lb, "three
    # percent of the payload weight", so the payload is 2000 lb (minus our hub).
    "vehicle_weight_lb": 2000.0,
    "net_weight_lb": 60.0,
    # Fig 17 / Table 1: W/A = 1 lb/ft^2, A = 2000 ft^2 = pi R^2.
    "disk_area_ft2": 2000.0,
    # Section II: clamp ring diameter "perhaps fifteen percent" of the disk diameter, Section X
    # "about fifteen percent of the rotor diameter": the radius ratio is the diameter ratio.
    "hub_radius_over_R": STANDARD_NET.hub_radius_over_R,  # 0.15
    # Section VII (cr247.toml performance): constant-margin coning at peak heating.
    "coning_deg": 25.0,
    # Table 1 (computer column): speed and deceleration at the temperature peak.
    "speed_ft_s": 21500.0,
    "deceleration_g": 11.9,
}


@dataclasses.dataclass(frozen=True, eq=False)
class FlightCondition:
    """One flight condition of the linear model (SI; fields may be arrays that broadcast).

    Parameters
    ----------
    payload_mass : float or array_like
        Payload mass m_P (kg), > 0.  Does not spin (bearing to the hub) unless
        ``payload_spin_inertia`` > 0.
    payload_inertia : float or array_like
        Payload transverse (pitch) inertia about its own cg (kg m^2), > 0.
    cg_height : float or array_like
        Distance h of the payload cg aft of the hub plane, along the payload axis
        (m).  Positive: the cg is behind the hub (the column-load arrangement).
    hub_radius : float or array_like
        Hub ring radius b (m), 0 <= b < ``net_radius``; the generators hinge there.
    hub_stiffness : float or array_like
        Hub tilt spring k_h between hub and payload (N m/rad), >= 0.
    hub_damping : float or array_like
        Hub tilt damper c_h (N m s/rad), >= 0.
    hub_polar_inertia : float or array_like
        Spinning hub's own polar inertia J_h (kg m^2), >= 0, without the net inside
        the ring (added by the model, see ``net_mass``).
    hub_transverse_inertia : float or array_like
        Hub's own transverse inertia about the hub centre I_h (kg m^2), >= 0, without
        the net inside the ring.
    hub_mass : float or array_like
        Hub's own mass m_h at the hub centre (kg), >= 0, without the net inside the ring.
    net_mass : float or array_like
        Net mass m_R, net plus tip tabs over the whole disk (kg), > 0.  The part
        outboard of the hub ring (``design.radial_moment(0, b/R)`` of it) forms the
        coned generators; the part inside the ring is clamped in the hub and moves
        with it (:func:`net_inboard`): its mass adds to the hub mass, its polar
        moment to the hub's polar inertia and half of that to the hub's transverse
        inertia (:attr:`hub_mass_total` ...), and it is decelerated with the rest
        (:attr:`total_mass` = payload + hub + the whole net).
    net_radius : float or array_like
        Effective net radius R (m), > 0.
    coning : float or array_like
        Coning angle beta of the (exactly conical) net (rad), in (0, pi/2).
    spin_rate : float or array_like
        Spin rate Omega of hub and net about +Z (rad/s), > 0.
    dynamic_pressure : float or array_like
        rho u^2 / 2 (Pa), >= 0.  Use :meth:`from_equilibrium` for a value
        consistent with the cone (the hinge-moment balance).
    deceleration : float or array_like
        Axial deceleration N g (m/s^2), >= 0; consistent value drag / total mass.
    speed : float or array_like
        Flight speed u (m/s), > 0 (held fixed in the linear model).
    design : NetDesign
        Mass distribution of the net (default: the standard net of Section III).
    net_tilt : {"flap", "rigid"}
        Kinematics of the net tilt mode (``derivations/README.md``).  ``"rigid"``
        (default): the generators also turn about the cone normal by
        sin(beta) (eta_x sin psi - eta_y cos psi), so that the cone tilts (nearly)
        rigidly relative to the hub -- the mode CR-247 Section IX states ("the
        Rotornet was permitted to tilt as a (nearly) rigid body with respect to the
        hub").  ``"flap"``: every generator flaps about its hinge tangent only
        (tangentially rigid generators), kept for comparison; it diverges with the
        cg on the hub plane above ~15-20 deg coning, which the report does not find.
    payload_spin_inertia : float or array_like
        Polar inertia C_P (kg m^2), >= 0, of a payload that spins with the rotor
        (no bearing: CR-247 Section XI's Mars probe, "the payload on this vehicle spins
        with the rotor"); 0 (default): the despun payload of the manned vehicle.  Only
        the membrane model (``dynamics.membrane``, ``payload_spin_inertia``) carries
        it; the 8-DOF model's payload is despun by construction and refuses a
        condition with C_P > 0 (:func:`rotornet_ctrl.dynamics.matrices`).

    Notes
    -----
    Constructed directly, ``dynamic_pressure`` and ``deceleration`` are taken as
    given; if they do not satisfy the steady balance (see
    :meth:`equilibrium_residuals`) the cone is held at ``coning`` by a constraint
    and the payload cg is the axial reference.  For ``net_tilt="rigid"`` that is not
    well defined: the stiffness then depends on the second-order form chosen for the
    lead-lag turn, which drops out only when every generator is in equilibrium
    (``derivations/derive_linear_model.py``), so such a condition warns
    (:class:`~rotornet_ctrl.errors.OffEquilibriumWarning`, naming the residual and its
    size) when a residual exceeds ``EQUILIBRIUM_TOLERANCE``.  :meth:`from_equilibrium`,
    :meth:`rebalanced`, :meth:`report_default` and :meth:`from_trajectory_point` give
    consistent states and never warn.
    """

    payload_mass: object
    payload_inertia: object
    cg_height: object
    hub_radius: object
    hub_stiffness: object
    hub_damping: object
    hub_polar_inertia: object
    hub_transverse_inertia: object
    hub_mass: object
    net_mass: object
    net_radius: object
    coning: object
    spin_rate: object
    dynamic_pressure: object
    deceleration: object
    speed: object
    design: NetDesign = STANDARD_NET
    net_tilt: str = "rigid"
    payload_spin_inertia: object = 0.0

    def __post_init__(self):
        chk = {
            "payload_mass": (v.check_positive, "kg"),
            "payload_inertia": (v.check_positive, "kg m^2"),
            "cg_height": (v.check_finite, "m"),
            "hub_radius": (v.check_nonnegative, "m"),
            "hub_stiffness": (v.check_nonnegative, "N m/rad"),
            "hub_damping": (v.check_nonnegative, "N m s/rad"),
            "hub_polar_inertia": (v.check_nonnegative, "kg m^2"),
            "hub_transverse_inertia": (v.check_nonnegative, "kg m^2"),
            "hub_mass": (v.check_nonnegative, "kg"),
            "net_mass": (v.check_positive, "kg"),
            "net_radius": (v.check_positive, "m"),
            "spin_rate": (v.check_positive, "rad/s"),
            "dynamic_pressure": (v.check_nonnegative, "Pa"),
            "deceleration": (v.check_nonnegative, "m/s^2"),
            "speed": (v.check_positive, "m/s"),
            "payload_spin_inertia": (v.check_nonnegative, "kg m^2"),
        }
        for name, (fn, unit) in chk.items():
            val = fn(name, getattr(self, name), unit)
            object.__setattr__(self, name, val)
        cone = v.check_range("coning", self.coning, 0.0, math.pi / 2, "rad",
                             lo_open=True, hi_open=True)
        object.__setattr__(self, "coning", cone)
        v.check_choice("net_tilt", self.net_tilt, NET_TILT_CHOICES)
        if not isinstance(self.design, NetDesign):
            raise ValueError(f"design = {self.design!r} must be a rotornet_ctrl.net.NetDesign")
        bR = np.asarray(self.hub_radius) / np.asarray(self.net_radius)
        if np.any(bR >= 1.0):
            bad = float(np.ravel(bR)[np.flatnonzero(np.ravel(bR) >= 1.0)[0]])
            raise ValueError(f"hub_radius = {bad:.6g} R must be smaller than net_radius "
                             "(allowed: 0 <= hub_radius < net_radius)")
        try:
            self.shape  # noqa: B018 - broadcast check
        except ValueError as exc:
            raise ValueError(f"FlightCondition fields do not broadcast together: {exc}") from None
        if self.net_tilt == "rigid" and not _BUILDING_EQUILIBRIUM.get():
            self._warn_if_off_equilibrium()

    def _warn_if_off_equilibrium(self):
        """Warn when the state is not steady: the rigid-tilt model needs the steady cone.

        With the lead-lag turn (``net_tilt="rigid"``) an unbalanced hinge moment or axial
        force multiplies the second-order part of the tilt kinematics, which is a
        modelling choice that drops out only at equilibrium, so off equilibrium the
        stiffness is not defined by the physics (the flap-only net holds the cone by a
        constraint, see the class Notes).
        """
        bad = []
        for name, res in zip(("hinge-moment", "axial-force"), self.equilibrium_residuals(),
                             strict=True):
            r = np.abs(np.asarray(res, float))
            worst = float(np.max(r)) if r.size else 0.0
            if not worst <= EQUILIBRIUM_TOLERANCE:
                at = tuple(int(i) for i in np.unravel_index(np.argmax(r), r.shape))
                where = "" if r.ndim == 0 else f" at batch index {at}"
                bad.append(f"{name} residual {worst:.3g}{where}")
        if bad:
            warnings.warn(OffEquilibriumWarning(
                f"rigid-tilt FlightCondition off equilibrium: relative {', '.join(bad)} "
                f"(tolerance {EQUILIBRIUM_TOLERANCE:g}); its second-order form is "
                "ill-defined. Build it with FlightCondition.from_equilibrium, .rebalanced(...), "
                "report_default or from_trajectory_point, or use net_tilt='flap'"), stacklevel=4)

    # -- derived quantities -------------------------------------------------
    @property
    def shape(self):
        """Broadcast shape of the array fields (() for a single condition)."""
        return np.broadcast_shapes(*(np.shape(getattr(self, f.name)) for f in _ARRAY_FIELDS))

    @property
    def load_factor(self):
        """Axial deceleration in g (dimensionless)."""
        return np.asarray(self.deceleration) / G0

    @property
    def total_mass(self):
        """Payload + hub + the whole net (kg): the mass the drag decelerates.

        The net outboard of the hub ring (``net_moments[0]``) plus the part inside it,
        which moves with the hub (:attr:`hub_mass_total`).
        """
        return self.payload_mass + self.hub_mass_total + self.net_moments[0]

    @property
    def net_inboard(self):
        """(mass, polar inertia) of the net inside the hub ring (kg, kg m^2): :func:`net_inboard`."""
        return net_inboard(self.design, self.net_mass, self.net_radius, self.hub_radius)

    @property
    def hub_mass_total(self):
        """Mass moving with the hub (kg): the hub's own plus the net inside the ring."""
        return np.asarray(self.hub_mass, float) + self.net_inboard[0]

    @property
    def hub_body(self):
        """(mass, transverse inertia, polar inertia) of all that moves with the hub.

        The hub's own plus the net inside the ring (:func:`net_inboard`: a flat disk,
        its polar moment J_in and half of it about a diameter).  Units kg, kg m^2,
        kg m^2.  The one place the linear model (:meth:`generated_arguments`) and the
        nonlinear flight model take the hub from.
        """
        m_in, J_in = self.net_inboard
        return (np.asarray(self.hub_mass, float) + m_in,
                np.asarray(self.hub_transverse_inertia, float) + 0.5 * J_in,
                np.asarray(self.hub_polar_inertia, float) + J_in)

    @property
    def hub_polar_inertia_total(self):
        """Polar inertia spinning with the hub (kg m^2): the hub's own plus the inboard net's."""
        return np.asarray(self.hub_polar_inertia, float) + self.net_inboard[1]

    @property
    def hub_transverse_inertia_total(self):
        """Transverse inertia of the hub about its centre (kg m^2), inboard net included.

        The inboard net is a flat disk in the hub plane: half its polar moment.
        """
        return np.asarray(self.hub_transverse_inertia, float) + 0.5 * self.net_inboard[1]

    @property
    def net_moments(self):
        """(Mn0, Mn1, Mn2): net mass moments along the generator from the hinge.

        Units kg, kg m, kg m^2; from the net model (:func:`net_generator_moments`).
        """
        return net_generator_moments(self.design, self.net_mass, self.net_radius, self.hub_radius)

    @property
    def area_moments(self):
        """(A0..A3): integral_0^L s^k ds along a generator of length L = R - b (m^(k+1)).

        The net surface is solid (Newtonian, as CR-247's C_D = 2 flat disk) from the
        hub ring to the tips of the tabs.
        """
        L = np.asarray(self.net_radius) - np.asarray(self.hub_radius)
        return tuple(L ** (k + 1) / (k + 1) for k in range(4))

    def generated_arguments(self):
        """Return the arguments of the generated functions, in ``_generated.ARGUMENTS`` order."""
        mn = self.net_moments
        am = self.area_moments
        m_h, I_h, J_h = self.hub_body  # the net inside the ring moves with the hub
        vals = dict(m_P=self.payload_mass, I_P=self.payload_inertia, h=self.cg_height,
                    m_h=m_h, I_h=I_h, J_h=J_h, k_h=self.hub_stiffness,
                    c_h=self.hub_damping,
                    b=self.hub_radius, beta=self.coning, Omega=self.spin_rate,
                    qbar=self.dynamic_pressure, u=self.speed, a_d=self.deceleration,
                    Mn0=mn[0], Mn1=mn[1], Mn2=mn[2], A0=am[0], A1=am[1], A2=am[2], A3=am[3],
                    kappa=gen.NET_TILT[self.net_tilt])
        return [np.asarray(vals[n], dtype=float) for n in gen.ARGUMENTS]

    def drag(self):
        """Newtonian drag of the steady cone (N): 2 pi * 2 qbar cos^3(beta) integral r_c ds."""
        args = self.generated_arguments()
        return self.dynamic_pressure * gen.equilibrium_terms(*args)[3]

    def equilibrium_residuals(self):
        """Return the relative residuals of the steady state (hinge moment, axial force).

        Returns
        -------
        tuple of numpy.ndarray
            ``(hinge, axial)``: collective hinge moment over the centrifugal hinge
            moment, and (drag - total mass * deceleration) over the drag (or over
            total mass * deceleration when the drag is 0).  Both are 0 for a state
            from :meth:`from_equilibrium`.
        """
        args = self.generated_arguments()
        cf, ha, hd, dq = gen.equilibrium_terms(*args)
        hinge = (cf + self.dynamic_pressure * ha + self.deceleration * hd) / np.abs(cf)
        D = self.dynamic_pressure * dq
        ma = self.total_mass * self.deceleration
        scale = np.where(D > 0, D, np.where(ma > 0, ma, 1.0))
        return hinge, (D - ma) / scale

    def replace(self, **changes):
        """Return a copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)

    # -- vehicle, rebalancing and batching (the one place for each) ----------
    def vehicle(self):
        """Return the vehicle of this condition: every field but the flight state.

        The keyword arguments of :meth:`from_equilibrium` and
        :meth:`from_trajectory_point` other than coning, spin rate and speed: payload,
        hub and net data (SI), the net design and the net-tilt kinematics (which goes
        with the vehicle, so a trajectory point keeps the base's model).

        Returns
        -------
        dict
            ``{field: value}`` for :data:`VEHICLE_FIELDS`.
        """
        return {f: getattr(self, f) for f in VEHICLE_FIELDS}

    def rebalanced(self, coning=None, spin_rate=None, speed=None, **vehicle_changes):
        """Return the steady state with some parameters changed, the rest kept.

        The dynamic pressure and deceleration are solved again for the new cone
        (:meth:`from_equilibrium`): at a fixed spin rate a larger coning angle needs a
        larger dynamic pressure and gives a larger deceleration.  A new
        ``hub_radius`` without new hub inertias scales the hub's polar and
        transverse inertias as ``b^2`` (the hub as a ring at the clamp radius, the
        assumption of :meth:`report_default`).  Arguments broadcast (vectorised
        builds).

        Parameters
        ----------
        coning : float or array_like, optional
            Coning angle (rad).
        spin_rate : float or array_like, optional
            Spin rate (rad/s).
        speed : float or array_like, optional
            Flight speed (m/s).
        **vehicle_changes
            Any of :data:`VEHICLE_FIELDS` (SI).

        Returns
        -------
        FlightCondition
        """
        bad = sorted(set(vehicle_changes) - set(VEHICLE_FIELDS))
        if bad:
            raise ValueError(f"rebalanced: unknown vehicle field(s) {bad}; allowed: "
                             f"{', '.join(VEHICLE_FIELDS)}")
        kw = self.vehicle()
        b_new = vehicle_changes.get("hub_radius")
        if b_new is not None and not ({"hub_polar_inertia", "hub_transverse_inertia"}
                                      & set(vehicle_changes)):
            b0 = np.asarray(self.hub_radius, float)
            b = np.asarray(b_new, float)
            ratio2 = (b / b0) ** 2 if np.all(b0 > 0) else 1.0
            kw["hub_polar_inertia"] = np.asarray(self.hub_polar_inertia) * ratio2
            kw["hub_transverse_inertia"] = np.asarray(self.hub_transverse_inertia) * ratio2
        kw.update(vehicle_changes)
        return type(self).from_equilibrium(
            self.coning if coning is None else coning,
            self.spin_rate if spin_rate is None else spin_rate,
            speed=self.speed if speed is None else speed, **kw)

    @classmethod
    def stack(cls, conditions):
        """Return one batched condition (shape (n,)) from a sequence of conditions.

        Parameters
        ----------
        conditions : sequence of FlightCondition
            Scalar conditions with one ``design`` and one ``net_tilt``.

        Returns
        -------
        FlightCondition
            Every array field stacked along a new leading axis.
        """
        conds = list(conditions)
        if not conds:
            raise ValueError("conditions is empty; at least one flight condition is required")
        first = conds[0]
        for c in conds[1:]:
            if c.design is not first.design and c.design != first.design:
                raise ValueError("stack: the conditions have different net designs")
            if c.net_tilt != first.net_tilt:
                raise ValueError(f"stack: net_tilt differs ({first.net_tilt!r}, {c.net_tilt!r})")
        fields = {f.name: np.array([np.broadcast_to(getattr(c, f.name), c.shape)
                                    for c in conds], dtype=float)
                  for f in _ARRAY_FIELDS}
        return first.replace(**fields)

    def take(self, index):
        """Return the scalar condition at ``index`` of a batched condition (shape (n,)).

        Parameters
        ----------
        index : int
            Position along the (single) batch axis.

        Returns
        -------
        FlightCondition
            Scalar fields (floats).
        """
        shape = self.shape
        if len(shape) != 1:
            raise ValueError(f"take needs a condition batched along one axis, got shape {shape}")
        i = int(index)
        if not -shape[0] <= i < shape[0]:
            raise ValueError(f"index = {index!r} must be an integer in [{-shape[0]}, {shape[0]})")
        return self.replace(**{f.name: float(np.broadcast_to(getattr(self, f.name), shape)[i])
                               for f in _ARRAY_FIELDS})

    def subset(self, indices):
        """Return the batched condition at ``indices`` (shape (len(indices),)).

        Parameters
        ----------
        indices : sequence of int
            Positions along the (single) batch axis.

        Returns
        -------
        FlightCondition
        """
        shape = self.shape
        if len(shape) != 1:
            raise ValueError(f"subset needs a condition batched along one axis, got shape {shape}")
        idx = np.asarray([int(i) for i in indices], dtype=int)
        if idx.size == 0:
            raise ValueError("indices is empty; at least one condition is required")
        return self.replace(**{f.name: np.broadcast_to(getattr(self, f.name), shape)[idx]
                               for f in _ARRAY_FIELDS})

    # -- constructors ------------------------------------------------------
    @classmethod
    def from_equilibrium(cls, coning, spin_rate, *, speed, payload_mass, payload_inertia,
                         cg_height, hub_radius, hub_stiffness, hub_damping, hub_polar_inertia,
                         hub_transverse_inertia, hub_mass, net_mass, net_radius,
                         design=STANDARD_NET, net_tilt="rigid", payload_spin_inertia=0.0):
        """Return the steady coned state of this model at a coning angle and spin rate.

        The collective hinge moment of the rigid generators (centrifugal against
        Newtonian pressure and the deceleration field) fixes the dynamic pressure,
        and drag / total mass fixes the deceleration (both linear in qbar, so the
        solution is explicit; the collective state does not depend on ``net_tilt``).
        Arguments as in the class (SI).

        Returns
        -------
        FlightCondition
            With ``dynamic_pressure`` (Pa) and ``deceleration`` (m/s^2) filled in.

        Raises
        ------
        ComputationError
            If no positive dynamic pressure balances the cone (the deceleration
            hinge moment outweighs the pressure's).
        """
        with _equilibrium_build():
            probe = cls(payload_mass=payload_mass, payload_inertia=payload_inertia,
                        cg_height=cg_height, hub_radius=hub_radius, hub_stiffness=hub_stiffness,
                        hub_damping=hub_damping, hub_polar_inertia=hub_polar_inertia,
                        hub_transverse_inertia=hub_transverse_inertia, hub_mass=hub_mass,
                        net_mass=net_mass, net_radius=net_radius, coning=coning,
                        spin_rate=spin_rate, dynamic_pressure=0.0, deceleration=0.0,
                        speed=speed, design=design, net_tilt=net_tilt,
                        payload_spin_inertia=payload_spin_inertia)
            cf, ha, hd, dq = gen.equilibrium_terms(*probe.generated_arguments())
            m = probe.total_mass
            denom = ha + hd * dq / m
            if np.any(denom <= 0):
                raise ComputationError(
                    "no steady cone: the deceleration field's hinge moment outweighs the "
                    "pressure's at this mass distribution (hinge_aero + hinge_dec D/m <= 0)")
            q = -cf / denom
            a = q * dq / m
            return probe.replace(dynamic_pressure=q, deceleration=a)

    @classmethod
    def report_default(cls, *, cg_height=0.9, hub_stiffness=2.0e6, hub_damping=2.0e3,
                       payload_inertia=None, coning=None, net_tilt="rigid"):
        """Return the report's manned vehicle (Fig 17 / Fig 19) at its temperature peak.

        From the report (see ``REPORT_VEHICLE``): 2000 lb vehicle, 60 lb rotor,
        A = 2000 ft^2 (R = 7.69 m), the hub ring b = ``REPORT_VEHICLE["hub_radius_over_R"]`` R
        (Section II), coning 25 deg
        (constant margin at peak heating, Section VII), u = 21 500 ft/s and 11.9 g
        (Table 1, computer column).  The spin rate is the one whose equilibrium
        gives that deceleration at that coning angle.

        Our assumptions (the report gives no payload or hub data): hub mass 20 kg,
        a ring at the clamp radius (J_h = m_h b^2, I_h = J_h / 2), taken out of the
        2000 lb, plus the net inside the ring, which moves with the hub (the class); payload a uniform cylinder of radius 0.9 m and length 3 m
        (I_P = m (3 r^2 + L^2) / 12 = 0.94 * m_P m^2); hub spring 2e6 N m/rad and
        damper 2e3 N m s/rad (a stiff mount); cg 0.9 m aft of the hub plane.

        The cg height is our assumption too: the report gives none.  It is chosen
        inside this model's divergence boundary (``net_tilt="rigid"``, 25 deg,
        b/R = 0.15, hub ring radius b = 1.154 m): the slow whirl of the spiral is mildly unstable from h = 0.77 m, its frequency falls through zero
        at 1.03 m and it coalesces into the violent (divergent) pair at h = 1.055 m
        (the static estimate (1/2) b cot(beta) is 1.24 m).  0.9 m lies in the middle
        of that mild-spiral band, 15 % inside the boundary: the spiral grows at
        +0.0042 1/s (doubling in 2.7 min), the report's "mild spiral instability" at
        nominal conditions; below 0.77 m the vehicle is stable.  (At the former
        b/R = 0.075 the same construction gave 0.5 m: the band scales with b.)
        With ``net_tilt="flap"`` the same vehicle diverges with the cg on the hub
        plane (``derivations/README.md``).

        Parameters
        ----------
        cg_height : float
            Payload cg aft of the hub plane (m).
        hub_stiffness, hub_damping : float
            Hub tilt spring (N m/rad) and damper (N m s/rad).
        payload_inertia : float, optional
            Payload pitch inertia about its cg (kg m^2); default the cylinder above.
        coning : float, optional
            Coning angle (rad); default 25 deg.
        net_tilt : {"rigid", "flap"}
            Kinematics of the net tilt mode (see the class); default "rigid".

        Returns
        -------
        FlightCondition
            A consistent steady state (:meth:`from_equilibrium`).

        Examples
        --------
        >>> c = FlightCondition.report_default()
        >>> round(float(c.load_factor), 6)
        11.9
        """
        rv = REPORT_VEHICLE
        R = math.sqrt(rv["disk_area_ft2"] * un.FT**2 / math.pi)
        b = rv["hub_radius_over_R"] * R
        m_h = 20.0
        m_P = rv["vehicle_weight_lb"] * un.LBM - m_h
        m_R = rv["net_weight_lb"] * un.LBM
        I_P = m_P * (3 * 0.9**2 + 3.0**2) / 12.0 if payload_inertia is None else payload_inertia
        beta = math.radians(rv["coning_deg"]) if coning is None else coning
        kw = dict(speed=rv["speed_ft_s"] * un.FT, payload_mass=m_P, payload_inertia=I_P,
                  cg_height=cg_height, hub_radius=b, hub_stiffness=hub_stiffness,
                  hub_damping=hub_damping, hub_polar_inertia=m_h * b**2,
                  hub_transverse_inertia=0.5 * m_h * b**2, hub_mass=m_h, net_mass=m_R,
                  net_radius=R, net_tilt=net_tilt)
        # deceleration is proportional to Omega^2 at fixed coning: scale to the report's
        c1 = cls.from_equilibrium(beta, 1.0, **kw)
        omega = math.sqrt(rv["deceleration_g"] * G0 / float(c1.deceleration))
        return cls.from_equilibrium(beta, omega, **kw)

    @classmethod
    def from_trajectory_point(cls, result, index, **vehicle):
        """Return the steady state of this model at one point of an entry trajectory.

        Takes the coning angle ``result.beta_b[index]``, spin rate
        ``result.omega[index]`` and speed ``result.u[index]`` of an entry result
        (:class:`rotornet_ctrl.entry.result.EntryResult` or anything with those
        arrays) and solves this model's equilibrium for the dynamic pressure and the
        deceleration (:meth:`from_equilibrium`).  They differ from the trajectory's
        ``q`` and ``deceleration`` because the two use different net models (the
        exactly conical rigid-generator cone here, the membrane solution there).

        Parameters
        ----------
        result : object
            With arrays ``beta_b`` (rad), ``omega`` (rad/s), ``u`` (m/s).
        index : int
            Index into the histories.
        **vehicle
            The remaining keyword arguments of :meth:`from_equilibrium` (payload,
            hub and net data, SI).

        Returns
        -------
        FlightCondition
        """
        n = len(np.asarray(result.u))
        if not isinstance(index, (int, np.integer)) or not -n <= index < n:
            raise ValueError(f"index = {index!r} must be an integer in [{-n}, {n})")
        return cls.from_equilibrium(float(np.asarray(result.beta_b)[index]),
                                    float(np.asarray(result.omega)[index]),
                                    speed=float(np.asarray(result.u)[index]), **vehicle)


_ARRAY_FIELDS = [f for f in dataclasses.fields(FlightCondition)
                 if f.name not in ("design", "net_tilt")]

#: Vehicle fields of a FlightCondition: everything but the flight state (coning, spin
#: rate, dynamic pressure, deceleration, speed).  :meth:`FlightCondition.vehicle`.
VEHICLE_FIELDS = ("payload_mass", "payload_inertia", "cg_height", "hub_radius", "hub_stiffness",
                  "hub_damping", "hub_polar_inertia", "hub_transverse_inertia", "hub_mass",
                  "net_mass", "net_radius", "design", "net_tilt", "payload_spin_inertia")
