"""Equilibrium-glide guidance for the lifting Rotornet (CR-247 Section VII.D, eqs 54-58).

Reference
---------
Holding the flight path (dtheta/dt = 0) needs, from the trajectory equation
(eq 14 with lift), the vertical lift-to-drag ratio of eqs 54-55 generalised::

    (L/D)_eq = cos(theta) (g - u^2/r) / (D/m)

negative above orbital speed (the report's example: L/D = -0.2 at 45,000 ft/s,
N = 10).  The drag reference D_ref is the smaller of

* the rim-temperature limit: eq (12) gives tau^4 ~ sqrt(rho) u^3, so at the
  current point the density that puts the rim at ``max_temperature`` is
  rho (tau_max/tau)^8 and the drag there D/m (tau_max/tau)^8
  (phase ``temperature-limit``);
* the load limit N_max g_0 (phase ``glide``: the equilibrium glide at the design
  load factor, eq 55).

Feedback
--------
In the exponential-atmosphere approximation (local scale height H = -1/(dln rho/dh))
an altitude error is e_h = -H ln((D/m)/D_ref) and h'' ~ ((L/D) - (L/D)_eq) D/m,
so the cascade::

    h'_c = h'_ref + clip(w/(2 zeta) H ln((D/m)/D_ref), +-max_rate_error)
    L/D  = (L/D)_eq + 2 zeta w (h'_c - h') / (D/m)

makes e_h a second-order system of natural frequency w and damping zeta where
the clip is inactive (e'' + 2 zeta w e' + w^2 e = 0), and flies a capture from
far off the reference at a bounded altitude-rate error: the drag and
altitude-rate errors enter normalised by D/m.  h'_ref follows D_ref's
density profile: rho ~ u^-6 at constant temperature, rho ~ u^-2 at constant
drag, so h'_ref = k H u'/u with k = 6 or 2; k eases from 6 to 2 (smoothstep)
over the last 0.3 in ln(D) before the corner where the two limits meet.

Predictive limiter: the altitude-rate command is floored by
:meth:`EquilibriumGlide.sink_rate_floor`, the fastest sink from which full lift up
(the equilibrium-glide relation with the lift at its limit) still stops the
descent, after the attitude lag, before the drag reaches the nearer of the two
limits; past a limit the floor is a climb.  While the floor binds its own rate along
the flight is fed forward to the lift command (:meth:`EquilibriumGlide.floor_and_slope`):
tracked only through the cascade's rate loop (gain 2 zeta w, 0.05-0.2 1/s with the lag
schedule) the floor lagged by hundreds of m/s, and from the case's entry state at +0.5
deg (at the temperature limit, sinking 240 m/s) the load overshot by 8.5 % with the lift
near zero; fed forward, +3.8 %.  The pull-up is capped at what the lift down can still
arrest after it (:meth:`EquilibriumGlide.skip_ceiling`): above orbital speed the lift
down has little authority, and a full pull-up through the 10 s attitude response left
the vehicle climbing into air where the attitude answers ever more slowly: it skipped
out.  The lag counted is the response time while the air thickens (or thins) at the
present sink rate (tau ~ 1/(rho u)).  Robustness (:func:`robustness_table`): from the
case's entry state the load is held across density x 0.7-1.0 to +3.8 %; at x 1.3 that
state (chosen on the nominal atmosphere) is over both limits at t = 0.  From the
400,000 ft interface (:func:`interface_entry_state`) the corridor is narrower than
+-0.5 deg: at +0.5 deg even full lift up without lag exceeds the load by 46 %.

Limits
------
|L/D| is limited to what the aerodynamics give at the allowed incidence and the
current coning (:class:`~rotornet_ctrl.aero.table.AeroTable`), the command is
turned into a signed angle of attack, and the incidence follows it through the
attitude response (time constant, rate limit) of
:class:`~rotornet_ctrl.entry.lifting.LiftingSystem`.  Phase ``load-limit``: the
deceleration is above N_max g_0 (the loop is then pulling up as hard as the
lift allows).  ``lift-limited`` is appended while the command saturates.

Time scales: the loop's natural period 2 pi/w must be long against the attitude
time constant (a first-order lag tau costs phase atan(tau w_c) at the crossover).
The lag flown is the linear model's at each point (``GlideSpec.attitude_schedule``:
tau ~ 1/(rho u), 9.7 s at cr247-glide's entry state, 1.7 s at its end speed), and w
is scaled by tau_design/tau so that w tau, and with it the phase margin, is the
design's (the loop below depends on w tau only);
:func:`altitude_loop` is the linearised loop as a python-control transfer
function and :func:`loop_margins` its phase margin; :meth:`EquilibriumGlide.describe`
states the period ratio and the margin.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import tomllib
import types

from rotornet_ctrl import _validate as v
from rotornet_ctrl import constants as c
from rotornet_ctrl import units as un

__all__ = ["GlideSpec", "EquilibriumGlide", "load_glide_spec", "glide_entry_state", "fly_case",
           "altitude_loop", "loop_margins",
           "guided_summary", "robustness_table", "entry_corridor", "ScaledAtmosphere",
           "full_lift_up_peak", "fly_case_with_spin_control", "lifting_flyer",
           "attitude_reference", "interface_entry_state", "INTERFACE_ALTITUDE",
           "INTERFACE_VELOCITY", "GUIDANCE_KINDS"]

#: Width (in ln D) of the blend of the reference sink rate before the temperature-limit /
#: load-limit corner: 0.3 in ln D is 7 % in speed at constant temperature (D ~ u^-4),
#: about 10 s at 10 g and 45,000 ft/s, twice the attitude response's lift reversal time
#: (40 deg at the 5 deg/s rate limit plus the lag).
_BLEND = 0.3

#: Fraction of the rate-limited incidence swing counted as dead time by the predictive
#: limiter: during the swing the lift grows about linearly, which delays the vertical
#: acceleration by half the ramp (tested on the robustness grid: 1.0 holds the load with
#: 2-6 % to spare in nominal density, 0 lets it through by 0.5 %).
_SWING = 0.5

#: Guidance choices of ``rotornet simulate --guidance``.
GUIDANCE_KINDS = ("none", "equilibrium-glide")


@dataclasses.dataclass(frozen=True)
class GlideSpec:
    """Guidance and aerodynamic parameters (SI), from a case's [guidance]/[aerodynamics].

    Attributes
    ----------
    kind : str
        ``"none"`` or ``"equilibrium-glide"``.
    max_load_factor : float
        N_max: drag deceleration limit over g_0 (-).
    max_temperature : float
        Rim temperature limit (K).
    design_speed : float
        Speed at which the glide altitude is reported (m/s).
    natural_frequency : float
        w of the altitude loop (rad/s).
    damping_ratio : float
        zeta of the altitude loop (-).
    max_angle_of_attack : float
        Allowed incidence (rad), within the aerodynamic table.
    alpha_rate_limit : float
        Largest |dalpha/dt| (rad/s).
    attitude_time_constant : float
        First-order attitude time constant the gains are designed for (s)
        (:func:`loop_margins`); the lag flown is this value only with
        ``attitude_schedule`` off.
    attitude_schedule : bool
        Fly the attitude lag of the linear model at each point (tau ~ 1/(rho u),
        calibrated at the entry state, :func:`attitude_reference`) and scale the loop
        frequency by attitude_time_constant/tau (w tau held: the same phase margin),
        within a factor 4 down and 2.5 up.  Off when the case file sets
        ``guidance.attitude_time_constant`` (that constant lag is then flown).
    max_rate_error : float
        Largest altitude-rate correction the altitude error may command (m/s):
        the capture from a dive is flown at a bounded sink rate.
    lift_to_drag : float
        Constant L/D of an unguided lifting run (``kind = "none"``) (-); its sign
        the lift's direction (up +).
    aerodynamics : bool
        Use the coned net's Newtonian table for C_D and L/D (True) or the
        program's constant values (False).
    cg_lateral_offset : float
        Fixed lateral cg offset e over R (-), toward the upstream rim: an unguided run
        flies its trim (:class:`rotornet_ctrl.aero.trim.FixedOffsetAttitude`); 0: none.
    cg_offset_azimuth : float
        Azimuth of the offset about the velocity, the bank flown (rad); 0: lift up.
    """

    kind: str = "none"
    max_load_factor: float = 10.0
    max_temperature: float = 1172.0
    design_speed: float = 0.0
    natural_frequency: float = 0.1
    damping_ratio: float = 1.0
    max_angle_of_attack: float = math.radians(20.0)
    alpha_rate_limit: float = math.radians(5.0)
    attitude_time_constant: float = 4.24
    lift_to_drag: float = 0.0
    aerodynamics: bool = True
    max_rate_error: float = 100.0
    attitude_schedule: bool = True
    cg_lateral_offset: float = 0.0
    cg_offset_azimuth: float = 0.0

    def __post_init__(self):
        v.check_choice("guidance kind", self.kind, GUIDANCE_KINDS)
        v.check_range("max_load_factor", self.max_load_factor, 0.0, 100.0, lo_open=True)
        v.check_positive("max_temperature", self.max_temperature, "K")
        v.check_nonnegative("design_speed", self.design_speed, "m/s")
        v.check_range("natural_frequency", self.natural_frequency, 0.0, 10.0, "rad/s",
                      lo_open=True)
        v.check_range("damping_ratio", self.damping_ratio, 0.0, 5.0, lo_open=True)
        v.check_range("max_angle_of_attack", self.max_angle_of_attack, 0.0,
                      math.radians(40.0), "rad", lo_open=True)
        v.check_positive("alpha_rate_limit", self.alpha_rate_limit, "rad/s")
        v.check_positive("attitude_time_constant", self.attitude_time_constant, "s")
        v.check_range("lift_to_drag", self.lift_to_drag, -1.0, 1.0)
        v.check_positive("max_rate_error", self.max_rate_error, "m/s")
        v.check_range("cg_lateral_offset", self.cg_lateral_offset, -1.0, 1.0, "R",
                      lo_open=True, hi_open=True)
        v.check_finite("cg_offset_azimuth", self.cg_offset_azimuth, "rad")


_KEYS = {
    "guidance": {"kind": None, "max_load_factor": float, "max_temperature": ("degF", "K"),
                 "design_speed": ("ft/s", "m/s"), "natural_frequency": ("rad/s", "rad/s"),
                 "damping_ratio": float, "max_angle_of_attack": ("deg", "rad"),
                 "alpha_rate_limit": ("deg/s", "rad/s"),
                 "attitude_time_constant": ("s", "s"), "lift_to_drag": float,
                 "max_rate_error": ("ft/s", "m/s")},
    "aerodynamics": {"model": None, "cg_lateral_offset": "over-R",
                     "cg_offset_azimuth": ("deg", "rad")},
}


def load_glide_spec(case, kind=None):
    """Read the [guidance] and [aerodynamics] tables of a case's file.

    Schema (bare numbers in the report's units)::

        [guidance]      kind = "none" | "equilibrium-glide", max_load_factor [g] = 10,
                        max_temperature [degF] (default the case rotor's limit),
                        design_speed [ft/s] (default the entry speed),
                        natural_frequency [rad/s] = 0.1, damping_ratio = 1.0,
                        max_angle_of_attack [deg] = 20, alpha_rate_limit [deg/s] = 5,
                        attitude_time_constant [s] = 4.24, lift_to_drag = 0
        [aerodynamics]  model = "newtonian" (the coned net's table) | "program"
                        (the program's C_D and L/D),
                        cg_lateral_offset = 0 (bare: over R; or a length, "0.3 ft",
                        over the case's radius), cg_offset_azimuth [deg] = 0

    Parameters
    ----------
    case : EntryCase
        The case (its ``source`` file is read).
    kind : str, optional
        Override of ``guidance.kind`` (``rotornet simulate --guidance``).

    Returns
    -------
    GlideSpec

    Raises
    ------
    ValueError
        Naming the file, the key and what is allowed.
    """
    if kind is not None:
        v.check_choice("guidance", kind, GUIDANCE_KINDS)
    # memoised on the file's bytes and the case values the spec reads: a guided flight
    # parsed the file and its units each time (0.46 ms, 1 % of a guided entry; the
    # robustness tables fly the same case 15 times)
    try:
        with open(case.source, "rb") as fh:
            raw = fh.read()
        key = (case.source, raw, kind, case.rotor, case.entry.velocity, case.radius)
        spec = _SPEC_MEMO.get(key)
    except (OSError, TypeError):  # no file, or an unhashable case part: read as it is
        return _read_glide_spec(case, kind)
    if spec is None:
        spec = _read_glide_spec(case, kind)
        if len(_SPEC_MEMO) >= 64:
            _SPEC_MEMO.pop(next(iter(_SPEC_MEMO)))
        _SPEC_MEMO[key] = spec
    return spec


_SPEC_MEMO = {}  # load_glide_spec's memo: (file, its bytes, kind, case values) -> GlideSpec


def _read_glide_spec(case, kind):
    """:func:`load_glide_spec` without the memo (the file read and checked)."""
    try:
        with open(case.source, "rb") as fh:
            data = tomllib.load(fh)
    except (OSError, tomllib.TOMLDecodeError):
        data = {}
    path = case.source
    vals = {}
    for sec, keys in _KEYS.items():
        table = data.get(sec, {})
        if not isinstance(table, dict):
            raise ValueError(f"{path}: [{sec}]: expected a table")
        for k, val in table.items():
            if k not in keys:
                raise ValueError(f"{path}: {sec}.{k}: unknown key; expected one of "
                                 + ", ".join(keys))
            spec = keys[k]
            full = f"{sec}.{k}"
            if spec is None:
                if not isinstance(val, str):
                    raise ValueError(f"{path}: {full}: expected a string, got {val!r}")
                vals[full] = val
            elif spec is float:
                if isinstance(val, bool) or not isinstance(val, (int, float)) or \
                        not math.isfinite(val):
                    raise ValueError(f"{path}: {full}: expected a finite number, got {val!r}")
                vals[full] = float(val)
            elif spec == "over-R":  # bare: over R; a string with a length unit: over radius
                if isinstance(val, bool) or not isinstance(val, (int, float, str)):
                    raise ValueError(f"{path}: {full}: expected a number (over R) or a length "
                                     f"such as \"0.3 ft\", got {val!r}")
                if isinstance(val, str):
                    try:
                        x = float(val)
                    except ValueError:
                        try:
                            x = un.parse_quantity(val, "m", "m", full) / case.radius
                        except ValueError as exc:
                            raise ValueError(f"{path}: {full}: {exc}") from None
                else:
                    x = float(val)
                if not math.isfinite(x):
                    raise ValueError(f"{path}: {full}: expected a finite number, got {val!r}")
                vals[full] = x
            else:
                try:
                    vals[full] = un.parse_quantity(val, spec[0], spec[1], full)
                except ValueError as exc:
                    raise ValueError(f"{path}: {full}: {exc}") from None
    model = vals.get("aerodynamics.model", "newtonian")
    if model not in ("newtonian", "program"):
        raise ValueError(f"{path}: aerodynamics.model: {model!r} is not one of newtonian, "
                         "program")
    from rotornet_ctrl.entry.rotor import RotorModel

    t_lim = vals.get("guidance.max_temperature") or case.rotor.max_temperature or \
        RotorModel(case.rotor).temperature_limit
    kw = {"kind": kind or vals.get("guidance.kind", "none"),
          "max_temperature": t_lim,
          "design_speed": vals.get("guidance.design_speed", case.entry.velocity),
          "aerodynamics": model == "newtonian",
          "attitude_schedule": "guidance.attitude_time_constant" not in vals}
    for k in ("cg_lateral_offset", "cg_offset_azimuth"):
        if f"aerodynamics.{k}" in vals:
            kw[k] = vals[f"aerodynamics.{k}"]
    for k in ("max_load_factor", "natural_frequency", "damping_ratio", "max_angle_of_attack",
              "alpha_rate_limit", "attitude_time_constant", "lift_to_drag", "max_rate_error"):
        if f"guidance.{k}" in vals:
            kw[k] = vals[f"guidance.{k}"]
    try:
        return GlideSpec(**kw)
    except ValueError as exc:
        raise ValueError(f"{path}: [guidance]/[aerodynamics]: {exc}") from None


def case_has_cg_offset(case):
    """Whether the case file sets a nonzero ``[aerodynamics] cg_lateral_offset`` (only that
    key read: cheap enough for every planar run, which refuses it)."""
    try:
        with open(case.source, "rb") as fh:
            val = tomllib.load(fh).get("aerodynamics", {}).get("cg_lateral_offset", 0)
    except (OSError, tomllib.TOMLDecodeError, AttributeError, TypeError):
        return False
    if isinstance(val, str):
        try:
            return un.parse_quantity(val, "m", "m", "cg_lateral_offset") != 0.0
        except ValueError:
            return True  # the 3-DOF run's parser says what is wrong with it
    return val != 0


def with_cg_offset(spec, cg_offset):
    """``spec`` with ``cg_offset = (e over R, azimuth (rad))`` in place of its own (None: as is)."""
    if cg_offset is None:
        return spec
    e, az = cg_offset
    return dataclasses.replace(spec, cg_lateral_offset=float(e), cg_offset_azimuth=float(az))


def check_cg_offset(case, spec, where="aerodynamics.cg_lateral_offset"):
    """Refuse (ValueError) a lateral cg offset the run could not fly as its only lift source.

    Called for a nonzero ``spec.cg_lateral_offset``: refused with equilibrium-glide
    guidance (it commands its own incidence), with a nonzero ``guidance.lift_to_drag``
    (two lift sources), without the Newtonian table (no moment to trim) and when the
    case's payload spins with the rotor (``[spin_control] payload_spins_with_rotor``:
    the offset turns with the spin and its lift averages out over each turn).
    """
    e = spec.cg_lateral_offset
    pre = f"{case.source}: {where} = {e:.6g} R"
    if spec.kind == "equilibrium-glide":
        raise ValueError(f"{pre}: not with equilibrium-glide guidance (it commands its own "
                         "incidence); fly it with guidance none")
    if spec.lift_to_drag != 0.0:
        raise ValueError(f"{pre}: not with guidance.lift_to_drag = {spec.lift_to_drag:g} "
                         "(two lift sources); set one of them")
    if not spec.aerodynamics:
        raise ValueError(f"{pre}: needs aerodynamics.model = newtonian (the trim comes from "
                         "the net's moment table)")
    if dict(case.spin_control).get("payload_spins_with_rotor"):
        raise ValueError(f"{pre}: the payload spins with the rotor "
                         "([spin_control] payload_spins_with_rotor): the offset turns with "
                         "the spin and its lift averages out over each turn")


def altitude_loop(spec):
    """The linearised altitude loop as a python-control transfer function.

    Small errors about the reference: the altitude error e obeys e'' = (D/m) d(L/D),
    the commanded d(L/D) reaches the vehicle through the first-order attitude
    response 1/(tau s + 1), and the cascade is the PD law w^2 + 2 zeta w s on e (the
    rate clip inactive).  Loop transfer function::

        L(s) = (2 zeta w s + w^2) / (s^2 (tau s + 1))

    Parameters
    ----------
    spec : GlideSpec
        Gains (w, zeta) and the attitude time constant tau (s).

    Returns
    -------
    control.TransferFunction
    """
    import control

    w, z, tau = spec.natural_frequency, spec.damping_ratio, spec.attitude_time_constant
    return control.tf([2 * z * w, w * w], [tau, 1.0, 0.0, 0.0])


def loop_margins(spec):
    """Phase margin (deg), crossover (rad/s) and closed-loop poles of :func:`altitude_loop`.

    The attitude lag costs phase atan(tau w_c) at the crossover; the default gains
    (w = 0.1 rad/s, zeta = 1) with tau = 4.24 s (the precession decay of the report's
    vehicle at b/R = 0.15, cg 0.9 m) keep 38 deg (33 deg with the 5.25 s of the former
    b/R = 0.075; zeta = 0.7 keeps 32 deg, w = 0.3 rad/s only 11 deg).  The rate limit on the
    incidence is not in this linear model.

    Returns
    -------
    (float, float, numpy.ndarray)
    """
    import control

    loop = altitude_loop(spec)
    _, pm, _, wc = control.margin(loop)
    return float(pm), float(wc), control.feedback(loop, 1).poles()


@functools.lru_cache(maxsize=64)
def _phase_margin(natural_frequency, damping_ratio, attitude_time_constant):
    """Phase margin (deg) of :func:`altitude_loop` for its three parameters (memoised)."""
    return loop_margins(GlideSpec(natural_frequency=natural_frequency,
                                  damping_ratio=damping_ratio,
                                  attitude_time_constant=attitude_time_constant))[0]


#: Width (m/s) over which the limiter's floor takes over from the loop's rate command: a
#: smooth maximum (softplus) instead of a kink, which the 8th-order integrator would meet
#: with rejected steps (the guided run's cost).
_SMOOTH_RATE = 5.0
#: Width (in L/D) of the smooth lift limit (same reason).
_SMOOTH_LD = 0.01
#: Width (m/s^2) of the smooth cap of the limiter's pull-up at the skip ceiling (same reason).
_SMOOTH_ACC = 0.5
#: ln of the bounds of the loop-frequency scaling tau_design/tau (x0.25 and x2.5).
_LN_W_LO, _LN_W_HI = math.log(0.25), math.log(2.5)


#: A phase's name while the lift command saturates (" (lift-limited)" appended).
_LIFT_LIMITED = {p: p + " (lift-limited)" for p in ("temperature-limit", "glide", "load-limit")}


def _smooth_max(a, b, width):
    """max(a, b) rounded over ``width`` (softplus; within width ln 2 of it).

    The guidance's per-evaluation path (:meth:`EquilibriumGlide._law`,
    :meth:`~EquilibriumGlide._loop_frequency`, :meth:`~EquilibriumGlide.control`)
    writes this out where it is used (``d = (b - a)/width``, then b, a or
    a + width log1p(exp(d))): the call cost more than the arithmetic, at six uses per
    evaluation (the same operations, so the same numbers to the bit).
    """
    d = (b - a) / width
    if d > 30.0:
        return b
    if d < -30.0:
        return a
    return a + width * math.log1p(math.exp(d))


class EquilibriumGlide:
    """The equilibrium-glide guidance law (module docstring).

    Parameters
    ----------
    spec : GlideSpec
        Limits and gains.
    aero : AeroTable
        The coned net's aerodynamic table (lift limit and incidence).
    """

    def __init__(self, spec, aero):
        if spec.max_angle_of_attack > aero.alpha_max:
            raise ValueError(f"max_angle_of_attack = {math.degrees(spec.max_angle_of_attack):.6g}"
                             f" deg exceeds the aerodynamic table's "
                             f"{math.degrees(aero.alpha_max):.4g} deg")
        self._spec = spec  # read-only (a property): _a_n is derived from it
        self.aero = aero
        self._a_n = spec.max_load_factor * c.G0  # the load limit's drag (m/s^2)
        self._ld_max = (None, None, None)  # (coning, lift limit, aero slice) last flown
        self._margin = None

    @property
    def spec(self):
        """The :class:`GlideSpec` flown (limits and gains)."""
        return self._spec

    def initial_state(self, flight):
        """No integrator states."""
        return []

    def initial_alpha(self, flight, system):
        """Start trimmed at the first command (three fixed-point passes through C_D(alpha))."""
        if not flight.rho > 0:
            return 0.0
        prog = system.rotor_program  # its own initial state (a spin controller has some)
        cmd = prog.command(flight, list(prog.initial_state(flight)))
        alpha = 0.0
        for _ in range(3):
            cd, ld = system.aero_at(cmd, alpha)
            a = 0.5 * flight.rho * flight.u**2 * system.vehicle.area * cd / system.vehicle.mass
            alpha = self.control(flight, [], cmd, cd, ld, a, alpha, system)[1]
        return alpha

    def reference(self, flight, a_drag):
        """Return (D_ref (m/s^2), k for h'_ref, phase name) at a flight point."""
        return self._reference(a_drag, a_drag * (self._spec.max_temperature
                                                 / flight.temperature) ** 8)

    def _reference(self, a_drag, a_t):
        """:meth:`reference` given the temperature limit's drag a_t = D (tau_max/tau)^8."""
        a_n = self._a_n
        if a_t < a_n:
            # the sink rate of the temperature limit (k = 6) eases to the glide's (k = 2)
            # over the last BLEND of drag before the corner, so the vehicle does not dive
            # into the corner of min(D_T, D_N) at the temperature-limit sink rate
            x = min(math.log(a_n / a_t) / _BLEND, 1.0)
            return a_t, 2.0 + 4.0 * x * x * (3.0 - 2.0 * x), "temperature-limit"
        return a_n, 2.0, "glide"

    def lift_to_drag_command(self, flight, a_drag, system, alpha=0.0, ld_max=None):
        """Unlimited vertical L/D command and the phase (module docstring).

        ``alpha`` (rad) is the present signed incidence and ``ld_max`` the lift
        limit at the present coning (-), for the predictive limiter; without
        ``ld_max`` the limiter is off.
        """
        return self._law(flight, a_drag, system, alpha, ld_max)[:2]

    def _law(self, flight, a_drag, system, alpha, ld_max, cutoff=None):
        """Evaluate the law at a point: ``(L/D command, phase, floor, slope, ceiling)``.

        The unlimited vertical L/D command and phase of :meth:`lift_to_drag_command`,
        and the predictive limiter's sink-rate floor and its slope
        (:meth:`floor_and_slope`) and skip ceiling (:meth:`skip_ceiling`); the last
        three are None without ``ld_max`` (limiter off).  One function: the guidance
        runs at every right-hand side and history row, so every quantity the reference,
        the loop and the limiter share is computed once, and the limiter's formulas are
        written here, not in helpers of their own (their calls were a fifth of the
        guidance's cost).

        With ``cutoff`` (-) the caller needs the command only where it is below it (the
        lift limit's saturation, :meth:`control`): when the command before the limiter
        already bounds it above ``cutoff`` (below), the limiter is not evaluated and that
        bound is returned as the command, with floor, slope and ceiling None.  Sinking
        (h' <= 0) the limiter can only raise the command: the floor's smooth maximum
        never lowers the rate command, and its feed-forward (weight >= 0, slope <= 0,
        times h' <= 0) is >= 0, capped by the ceiling (>= 0) to no less than
        -_SMOOTH_ACC ln 2 (none below orbital speed, where there is no ceiling).
        """
        s = self._spec
        g = flight.gravity
        r = system.vehicle.planet.radius + flight.h
        u = flight.u
        st, ct = math.sin(flight.theta), math.cos(flight.theta)
        ld_eq = ct * (g - u * u / r) / a_drag
        a_t = a_drag * (s.max_temperature / flight.temperature) ** 8
        d_ref, k, phase = self._reference(a_drag, a_t)
        dl = flight.dlogrho_dh
        H = -1.0 / dl
        du = g * st - a_drag
        hdot = -u * st
        hdot_ref = k * H * du / u
        tau = system.attitude_tau(flight)
        w, z = self._loop_frequency(tau), s.damping_ratio
        # cascade: sink-rate command from the altitude error (limited), then h'' from the
        # rate error; unsaturated it is e'' + 2 zeta w e' + w^2 e = 0
        climb = w / (2 * z) * H * math.log(a_drag / d_ref)
        # bounded smoothly (a hard clip is a kink the 8th-order step control rejects)
        rate_max = s.max_rate_error
        climb = rate_max * math.tanh(climb / rate_max)
        hdot_c = hdot_ref + climb
        a_n = self._a_n
        cen = ct * (u * u / r - g)  # cos(theta)(u^2/r - g)
        if cutoff is not None and hdot <= 0.0:
            # the command the limiter can at least leave (docstring): above the cutoff,
            # the limiter cannot bring it below
            low = ld_eq + ((0.0 if cen <= 0.0 else -_SMOOTH_ACC) + 2 * z * w * (hdot_c - hdot)) \
                / a_drag
            if low > cutoff:
                return low, ("load-limit" if a_drag > a_n else phase), None, None, None
        if ld_max is None:
            floor = slope = ceiling = None
            acc = 0.0
        else:
            # the time for the attitude to respond while the vehicle sinks into denser
            # air: with tau ~ 1/(rho u) (the schedule) and the present sink rate s in an
            # exponential atmosphere of scale height H, tau(t) = tau_0 exp(-s t/H) over the
            # response; the first-order response has run one time constant when the
            # integral of dt/tau reaches 1: T = (H/s) ln(1 + s tau_0/H), tau_0 itself when
            # s = 0 or tau is held constant.  (Using tau_0 alone made the limiter pull up
            # far too early high up, where tau_0 is minutes but the vehicle reaches air in
            # which the attitude answers in seconds: shallow entries then skipped out.)
            if system.mass_flux is None or not math.isfinite(tau):  # constant tau
                t_resp = tau
            else:
                x = hdot * dl * tau  # s tau_0 / H
                # climbing (x < 0) the air thins and tau grows: the same law, T -> inf as
                # x -> -1 (the response never completes); x is floored smoothly at -0.5
                # (T = 1.39 tau_0; beyond 10 widths the smooth floor is x itself to 1e-6)
                if x < -0.3:
                    x = _smooth_max(x, -0.5, 0.02)
                t_resp = tau * (math.log1p(x) / x if abs(x) > 1e-6 else 1.0 - 0.5 * x)
            a_max, a_rate = s.max_angle_of_attack, s.alpha_rate_limit
            # -- the sink-rate floor (floor_and_slope's docstring) --
            # the authority is floored at that of L/D = 0.05: where there is (almost) none
            # the floor would jump from "level flight" to "no floor" as it crosses zero,
            # and the command would chatter; with the floor the lift merely saturates
            # upward there (a smooth maximum, over 0.01 D/m: the hard one's kink cost
            # rejected steps)
            # (_smooth_max(ld_max D + cen, 0.05 D, 0.01 D), written out as the others below)
            acc_up, width = ld_max * a_drag + cen, 0.01 * a_drag
            d = (0.05 * a_drag - acc_up) / width
            if d > 30.0:
                acc_up = 0.05 * a_drag
            elif d >= -30.0:
                acc_up += width * math.log1p(math.exp(d))
            d_lim = a_t if a_t < a_n else a_n  # min(D_T, N_max g_0)
            dh = math.log(a_drag / d_lim) / dl  # H ln(D_lim/D), H = -1/dln(rho)/dh
            swing = a_max - alpha  # to +alpha_max (none when there)
            t_lag = t_resp + (_SWING * swing / a_rate if swing > 0.0 else 0.0)
            if dh <= 0.0:  # past a limit: climb out of the excess within one lag time, at
                # most at the capture's bounded rate (a faster climb skips out above
                # orbital speed, where the lift down cannot bring the vehicle back)
                # (bounded smoothly, R tanh(x/R): the slope at the limit is the branch's
                # above)
                th = math.tanh(-dh / (t_lag * rate_max))
                floor, slope = rate_max * th, -(1.0 - th * th) / t_lag
            else:
                root = math.sqrt(t_lag * t_lag + 2.0 * dh / acc_up)
                floor, slope = -acc_up * (root - t_lag), -1.0 / root
            # -- the skip ceiling (skip_ceiling's docstring); none below orbital speed --
            if cen <= 0.0:
                ceiling = math.inf
            else:
                swing = a_max + alpha  # to -alpha_max
                t_lag = t_resp + (_SWING * swing / a_rate if swing > 0.0 else 0.0)
                dh = math.log(ld_max * a_drag / cen) / -dl  # H ln(D/D_s)
                if dh <= 0.0:
                    ceiling = 0.0
                else:
                    acc_dn = _smooth_max(H * (ld_max * a_drag - cen) / dh - cen, 0.05 * a_drag,
                                         0.01 * a_drag)
                    ceiling = acc_dn * (math.sqrt(t_lag * t_lag + 2.0 * dh / acc_dn)
                                        - t_lag) / t_lag
            # the floor's own rate along the flight, fed forward with the weight the
            # smooth maximum gives the floor (its derivative: a logistic in the gap)
            x = (floor - hdot_c) / _SMOOTH_RATE
            weight = 1.0 if x > 30.0 else (0.0 if x < -30.0 else 1.0 / (1.0 + math.exp(-x)))
            acc = weight * slope * hdot
            # pull up no harder than a climb the lift down can still arrest: the release
            # after the pull-up takes the attitude response, during which the vehicle goes
            # on accelerating upward (above orbital speed the lift down has little
            # authority, and a climb skips out); the ceiling is >= 0, so a push-down
            # passes
            # (-_smooth_max(-acc, -ceiling, _SMOOTH_ACC), written out)
            d = (acc - ceiling) / _SMOOTH_ACC
            if d > 30.0:
                acc = ceiling
            elif d >= -30.0:
                acc = -(-acc + _SMOOTH_ACC * math.log1p(math.exp(d)))
            # (_smooth_max(hdot_c, floor, _SMOOTH_RATE), written out; d is x above)
            if x > 30.0:
                hdot_c = floor
            elif x >= -30.0:
                hdot_c += _SMOOTH_RATE * math.log1p(math.exp(x))
        ld = ld_eq + (acc + 2 * z * w * (hdot_c - hdot)) / a_drag
        if a_drag > a_n:
            phase = "load-limit"
        return ld, phase, floor, slope, ceiling

    def loop_frequency(self, flight, system):
        """Altitude-loop natural frequency w (rad/s) at a point (``GlideSpec.attitude_schedule``)."""
        return self._loop_frequency(system.attitude_tau(flight))

    def _loop_frequency(self, tau):
        """:meth:`loop_frequency` at the attitude time constant tau (s)."""
        s = self._spec
        if not s.attitude_schedule:
            return s.natural_frequency
        ratio = s.attitude_time_constant / tau
        # clamped to x0.25-2.5, smoothly in ln(ratio) (within 0.05 of it: no kink)
        # (-_smooth_max(-_smooth_max(ln ratio, LO, 0.05), -HI, 0.05), written out)
        x = math.log(ratio)
        d = (_LN_W_LO - x) / 0.05
        if d > 30.0:
            x = _LN_W_LO
        elif d >= -30.0:
            x += 0.05 * math.log1p(math.exp(d))
        x = -x
        d = (-_LN_W_HI - x) / 0.05
        if d > 30.0:
            x = -_LN_W_HI
        elif d >= -30.0:
            x += 0.05 * math.log1p(math.exp(d))
        return s.natural_frequency * math.exp(-x)

    def sink_rate_floor(self, flight, a_drag, system, alpha, ld_max):
        """Predictive limiter: the least altitude rate (m/s) from which the limits still hold.

        See :meth:`floor_and_slope` (this is its first value).
        """
        return self.floor_and_slope(flight, a_drag, system, alpha, ld_max)[0]

    def floor_and_slope(self, flight, a_drag, system, alpha, ld_max):
        """Predictive limiter: the least altitude rate (m/s), and its slope in the altitude left.

        Returns ``(floor, dfloor/d(dh))`` (m/s, 1/s): the guidance feeds the floor's
        rate of change along the flight, ``-h' dfloor/d(dh)`` (the altitude left before
        a limit falls at the sink rate), forward to the lift command while the floor
        binds, so that tracking the floor asks for the deceleration its derivation
        assumes (the cascade's low-gain rate loop alone lagged the floor by hundreds of
        m/s in a steep capture from the entry interface, and the load overshot).

        The limit in drag is D_lim = min(D_T, N_max g_0) (the rim temperature's drag,
        D (tau_max/tau)^8, and the load limit's), so the altitude still available
        before a limit is dh = H ln(D_lim/D) (exponential atmosphere, speed held:
        the speed lost on the way only lowers D, so this errs safe).  At full lift
        up the vertical acceleration is ``A = L/D_max D/m + cos(theta)(u^2/r - g)``
        (the equilibrium-glide relation with the lift at its limit), reached after
        the attitude response: the lag ``tau`` plus the swing from the present
        incidence to +alpha_max at the rate limit.  A sink s is arrested within dh if
        ``s t_lag + s^2/(2 A) <= dh``, so the floor is
        ``-A (sqrt(t_lag^2 + 2 dh/A) - t_lag)``; at or past a limit it is level
        flight (0: the altitude error's climb term then does the rest).  Without
        lift authority (A <= 0) it is -inf (nothing to hold: the cascade alone).
        """
        return self._law(flight, a_drag, system, alpha, ld_max)[2:4]

    def skip_ceiling(self, flight, a_drag, system, alpha, ld_max):
        """Largest upward acceleration (m/s^2) whose release the lift down still arrests.

        Above orbital speed the lift must hold the vehicle down: at full lift down the
        downward acceleration is ``ld_max D/m - C``, ``C = cos(theta)(u^2/r - g)``, which
        vanishes where the drag has fallen to the skip line D_s = C/ld_max; above it
        nothing brings the vehicle back before the speed has decayed.  The altitude left
        below that line is dh = H ln(D/D_s); over it the mean downward acceleration is
        ``A = H (ld_max D/m - C)/dh - C`` (the exponential drag integrated), reached after
        the attitude's response t_lag (lag plus half the swing to -alpha_max).  A climb c
        is arrested in time if ``c t_lag + c^2/(2 A) <= dh``, giving the largest c; an
        upward acceleration a held through the release (t_lag) adds a t_lag of climb, so
        the ceiling is c/t_lag.  Below orbital speed (C <= 0) there is none (+inf).
        """
        return self._law(flight, a_drag, system, alpha, ld_max)[4]

    def alpha_for(self, beta, ld):
        """Signed incidence (rad) giving vertical L/D ``ld`` at coning beta (rad).

        The inverse of the aerodynamic slice's L/D (increasing in alpha,
        :meth:`~rotornet_ctrl.aero.table.AeroSlice.alpha_for_lift_to_drag`), the same
        interpolant the trajectory flies; clipped to [0, max_angle_of_attack].
        """
        return self._alpha_on(self.aero.at_coning(beta), ld)

    def _alpha_on(self, table_slice, ld):
        """:meth:`alpha_for` on the aerodynamic slice of the coning."""
        target = abs(ld)
        if target == 0.0:
            return 0.0
        a = min(table_slice.alpha_for_lift_to_drag(target), self._spec.max_angle_of_attack)
        return math.copysign(a, ld)

    def control(self, flight, z, cmd, cd, ld, a_drag, alpha, system):
        """Return (bank, alpha command, state rates, phase) for the lifting system."""
        if not a_drag > 0.0:
            return 0.0, alpha, [], "exo-atmospheric"
        beta = cmd.beta
        memo = self._ld_max
        if beta != memo[0]:  # the lift limit at this coning (memo: often constant)
            sl = self.aero.at_coning(beta)
            memo = self._ld_max = (beta, sl.lift_to_drag(self._spec.max_angle_of_attack), sl)
        ld_max = memo[1]
        # (beyond 30 widths above the limit the command is the limit itself: the law
        # need not be finished there, _law's cutoff; 1e-9 above it for the rounding of
        # the bound)
        ld_cmd, phase, _, _, _ = self._law(flight, a_drag, system, alpha, ld_max,
                                           ld_max + 30.0 * _SMOOTH_LD + 1e-9)
        if abs(ld_cmd) >= ld_max:
            phase = _LIFT_LIMITED[phase]
        # the lift limit as a smooth minimum (within _SMOOTH_LD ln 2 of |L/D| or the
        # limit): a kink here costs the integrator rejected steps at every saturation
        # (-_smooth_max(-|L/D|, -ld_max, _SMOOTH_LD), written out)
        target = -abs(ld_cmd)
        d = (target + ld_max) / -_SMOOTH_LD
        if d > 30.0:  # beyond 30 widths: the limit itself
            return 0.0, math.copysign(self._spec.max_angle_of_attack, ld_cmd), [], phase
        if d >= -30.0:
            target += _SMOOTH_LD * math.log1p(math.exp(d))
        target = -target
        if target >= ld_max:
            return 0.0, math.copysign(self._spec.max_angle_of_attack, ld_cmd), [], phase
        return 0.0, self._alpha_on(memo[2], math.copysign(target, ld_cmd)), [], phase

    def describe(self):
        """One line: the law, its limits and the time-scale ratio."""
        s = self._spec
        ratio = (2 * math.pi / s.natural_frequency) / s.attitude_time_constant
        if self._margin is None:  # (python-control's margins: 1.5 ms, once per design)
            self._margin = _phase_margin(s.natural_frequency, s.damping_ratio,
                                         s.attitude_time_constant)
        sched = ("attitude tau of the linear model ~ 1/(rho u), w tau held: "
                 if s.attitude_schedule else "")
        return (f"equilibrium-glide guidance (N_max = {s.max_load_factor:g}, tau_max = "
                f"{un.K_to_degF(s.max_temperature):.0f} degF, alpha <= "
                f"{math.degrees(s.max_angle_of_attack):.0f} deg at "
                f"{math.degrees(s.alpha_rate_limit):.0f} deg/s, {sched}loop period / "
                f"attitude tau = {ratio:.1f}, phase margin {self._margin:.0f} deg)")


def glide_entry_state(case, spec, aero, speed):
    """The point of the guidance reference at a speed: altitude and flight-path angle.

    At ``speed`` the reference is the temperature limit or the load limit,
    whichever is lower in drag (:meth:`EquilibriumGlide.reference`); the
    altitude is where the case's atmosphere puts the vehicle on it (brentq,
    1e-3 m), with C_D at the incidence that gives (L/D)_eq there (three
    fixed-point passes per altitude), and the flight-path angle is the reference
    sink rate's (with the guidance's blend), sin(theta) = -h'_ref/u.

    Parameters
    ----------
    case : EntryCase
        The case.
    spec : GlideSpec
        Guidance parameters.
    aero : AeroTable
        The aerodynamic table.
    speed : float
        Speed (m/s).

    Returns
    -------
    (float, float)
        (altitude (m), flight-path angle below horizontal (rad)).
    """
    from scipy.optimize import brentq

    from rotornet_ctrl.entry.rotor import RotorModel

    u = v.check_positive("speed", speed, "m/s")
    rotor = RotorModel(case.rotor)
    beta = rotor.beta_from_drag_coefficient(case.program.drag_coefficient)
    atm = case.atmosphere
    rp, g0 = case.planet.radius, case.planet.surface_gravity
    law = EquilibriumGlide(spec, aero)

    def drag_acc(h):
        g = g0 * (rp / (rp + h)) ** 2
        a = 0.5 * atm.density(h) * u * u * case.area * case.program.drag_coefficient / case.mass
        for _ in range(3):
            ld = min(abs(math.cos(0.0) * (g - u * u / (rp + h)) / a),
                     aero.lift_to_drag(beta, spec.max_angle_of_attack))
            cd = aero.value("drag", beta, abs(law.alpha_for(beta, ld)))
            a = 0.5 * atm.density(h) * u * u * case.area * cd / case.mass
        return a

    def mismatch(h):
        a = drag_acc(h)
        temp = rotor.rim_temperature(atm.density(h), u)
        a_t = a * (spec.max_temperature / temp) ** 8
        return math.log(a / min(a_t, spec.max_load_factor * c.G0))

    h = brentq(mismatch, 40e3, min(atm.h_max, 200e3) - 1.0, xtol=1e-3)
    a = drag_acc(h)
    temp = rotor.rim_temperature(atm.density(h), u)
    _, k, _ = law.reference(types.SimpleNamespace(temperature=temp), a)
    H = -1.0 / atm.dlogrho_dh(h)
    hdot_ref = k * H * (-a) / u
    return h, math.asin(-hdot_ref / u)


class ScaledAtmosphere:
    """An atmosphere with its density multiplied by a constant (robustness runs).

    Parameters
    ----------
    base : AtmosphereModel
        The atmosphere.
    scale : float
        Density factor (-), > 0.
    """

    def __init__(self, base, scale):
        self.base = base
        self.scale = v.check_positive("density_scale", scale)
        self.h_min, self.h_max = base.h_min, base.h_max
        self.name = f"{base.name} x {self.scale:g}"

    def density(self, h):
        """Density (kg/m^3) at h (m): the base's times the scale."""
        return self.scale * self.base.density(h)

    def dlogrho_dh(self, h):
        """d ln(rho)/dh (1/m): the base's (a constant factor drops out)."""
        return self.base.dlogrho_dh(h)

    def temperature(self, h):
        """Temperature (K): the base's."""
        return self.base.temperature(h)

    def density_and_dlogrho_dh(self, h):
        """(density (kg/m^3), d ln(rho)/dh (1/m)) at h (m), in one look-up where the base has it."""
        fused = getattr(self.base, "density_and_dlogrho_dh", None)
        if fused is None:
            return self.scale * self.base.density(h), self.base.dlogrho_dh(h)
        rho, dl = fused(h)
        return self.scale * rho, dl

    @property
    def breakpoints(self):
        """The base's layer boundaries (m): the scale does not move the kinks."""
        return getattr(self.base, "breakpoints", ())


def attitude_reference(case, rotor=None):
    """The attitude time constant of the linear model at the entry state, and its rho u.

    The case's vehicle (:func:`rotornet_ctrl.flight_cases.case_vehicle`) at the
    coning and spin the case's rotor program commands at the entry point, speed
    the entry speed (``FlightCondition.from_equilibrium``), and
    :func:`rotornet_ctrl.aero.trim.attitude_time_constant` there; with the entry
    point's rho u it calibrates the schedule tau ~ 1/(rho u) of
    :class:`~rotornet_ctrl.entry.lifting.LiftingSystem`.

    Parameters
    ----------
    case : EntryCase
        The case.
    rotor : RotorModel, optional
        Unused (kept for callers that pass one): the value is cached per case.

    Returns
    -------
    (float, float)
        (tau (s), rho u (kg/(m^2 s))) at the entry point.
    """
    return _attitude_reference(case)


@functools.lru_cache(maxsize=256)
def _attitude_reference(case):
    """:func:`attitude_reference`, cached per case value (the case's file is read and the
    8-DOF model solved: ~6 ms, a tenth of a guided entry; robustness and Monte Carlo
    runs fly one case many times)."""
    from rotornet_ctrl.aero.trim import attitude_time_constant
    from rotornet_ctrl.dynamics import FlightCondition
    from rotornet_ctrl.entry import runner
    from rotornet_ctrl.flight_cases import case_vehicle

    system = runner.build_system(case, None, None)
    e = case.entry
    fp = system.flight_point(0.0, [e.velocity, e.angle, e.altitude, 0.0])
    cmd = system.program.command(fp, list(system.program.initial_state(fp)))
    veh, _ = case_vehicle(str(case.source))
    cond = FlightCondition.from_equilibrium(cmd.beta, cmd.omega, speed=fp.u, **veh.vehicle())
    return attitude_time_constant(cond)[0], fp.rho * fp.u


def _dispersed(case, density_scale, entry_angle_offset):
    """Return the case with its density scaled and its entry angle offset (rad)."""
    import dataclasses as dc

    off = v.check_range("entry_angle_offset", entry_angle_offset, -math.radians(10.0),
                        math.radians(10.0), "rad")
    if density_scale == 1.0 and off == 0.0:
        return case
    return dc.replace(case, atmosphere=ScaledAtmosphere(case.atmosphere, density_scale)
                      if density_scale != 1.0 else case.atmosphere,
                      entry=dc.replace(case.entry, angle=case.entry.angle + off))


class _FullLiftUp:
    """Guidance stand-in: +alpha_max commanded from t = 0, through the attitude response.

    It starts at the incidence the glide law would start at (its trim at the first
    command, :meth:`EquilibriumGlide.initial_alpha`) and asks for full lift up at once.
    """

    def __init__(self, law):
        self.law = law

    def initial_state(self, flight):
        """No integrator states."""
        return []

    def initial_alpha(self, flight, system):
        """The glide law's starting incidence (rad)."""
        return self.law.initial_alpha(flight, system)

    def control(self, flight, z, cmd, cd, ld, a_drag, alpha, system):
        """(bank, alpha command, rates, phase): full lift up."""
        return 0.0, self.law.spec.max_angle_of_attack, [], "full lift up"

    def describe(self):
        """One line."""
        return "full lift up from t = 0 through the attitude response"


def full_lift_up_peak(case, spec, aero, *, density_scale=1.0, entry_angle_offset=0.0,
                      attitude=False):
    """Peak deceleration (g) with full lift up from the entry state: what the lift allows.

    ``attitude=False``: the case flown at constant incidence +``spec.max_angle_of_attack``
    from t = 0 (no attitude lag, the largest upward lift the allowed incidence gives
    at every point).  ``attitude=True``: full lift up commanded from t = 0, but
    reached through the attitude response (time constant and rate limit, as the
    guidance flies it) from the incidence the guidance starts at: what the allowed
    incidence *and* the vehicle's attitude response can do.  From an entry state
    already descending into a limit, no guidance with that incidence limit (and that
    response) holds the load lower (to the extent that the most upward acceleration
    gives the lowest peak density, which holds while the peak comes before the speed
    has fallen much: the cases here peak in the first tens of seconds).

    Parameters
    ----------
    case : EntryCase
        The case.
    spec : GlideSpec
        Its guidance parameters (the incidence limit).
    aero : AeroTable
        The aerodynamic table.
    density_scale : float, optional
        Factor on the atmosphere's density (-).
    entry_angle_offset : float, optional
        Added to the entry angle (rad).
    attitude : bool, optional
        Reach the incidence through the attitude response (True) or hold it from t = 0.

    Returns
    -------
    float
        Peak drag deceleration over g_0 (-).
    """
    return _full_lift_up(case, spec, aero, density_scale, entry_angle_offset, attitude)[0]


def _full_lift_up(case, spec, aero, density_scale, entry_angle_offset, attitude):
    """(peak deceleration over g_0, termination) of :func:`full_lift_up_peak`'s run."""
    from rotornet_ctrl.entry.lifting import simulate_lifting

    case = _dispersed(case, density_scale, entry_angle_offset)
    opts = _lifting_options(case, spec, aero)
    law = opts.pop("guidance", None)
    opts.pop("alpha0", None)
    if attitude:
        if law is None:
            law = EquilibriumGlide(spec, aero)
        res = simulate_lifting(case, guidance=_FullLiftUp(law), **opts)
    else:
        res = simulate_lifting(case, alpha0=spec.max_angle_of_attack, **opts)
    return float(res.entry.max_deceleration.value / c.G0), res.entry.termination


def fly_case(case, guidance=None, *, density_scale=1.0, entry_angle_offset=0.0, aero=None,
             progress=None, cg_offset=None):
    """Fly a case in 3-DOF with its [guidance] and [aerodynamics] (or the override).

    Parameters
    ----------
    case : EntryCase
        The case.
    guidance : str, optional
        ``"none"`` (constant incidence for the spec's L/D) or
        ``"equilibrium-glide"``; default the case's [guidance] kind.
    density_scale : float, optional
        Factor on the atmosphere's density (-), for robustness runs.
    entry_angle_offset : float, optional
        Added to the entry angle (rad).
    aero : AeroTable, optional
        Aerodynamic table (default: the case net's, cached).
    progress : callable, optional
        Progress callback (fraction of speed lost).
    cg_offset : tuple, optional
        ``(e over R, azimuth (rad))``: the lateral cg offset flown instead of the
        case's ``[aerodynamics]`` one (the returned spec carries it).

    Returns
    -------
    (LiftingResult, GlideSpec)
    """
    from rotornet_ctrl.entry.lifting import simulate_lifting

    spec = with_cg_offset(load_glide_spec(case, guidance), cg_offset)
    case = _dispersed(case, density_scale, entry_angle_offset)
    return simulate_lifting(case, progress=progress, **_lifting_options(case, spec, aero)), spec


def _lifting_options(case, spec, aero):
    """Return the :class:`~rotornet_ctrl.entry.lifting.LiftingSystem` options of a spec."""
    import dataclasses as dc

    from rotornet_ctrl.aero.table import aero_table
    from rotornet_ctrl.entry.rotor import RotorModel

    rotor = RotorModel(case.rotor)  # one per run (each costs ~30 ms)
    opts = {"attitude_time_constant": spec.attitude_time_constant,
            "alpha_rate_limit": spec.alpha_rate_limit, "rotor": rotor}
    if spec.cg_lateral_offset != 0.0:  # refused with another lift source or a spinning payload
        check_cg_offset(case, spec)
    if spec.attitude_schedule and dict(case.spin_control).get("payload_spins_with_rotor"):
        # the attitude response is the 8-DOF model's precession, whose payload is despun:
        # not for this payload; without a lift source the run flies at zero incidence
        # throughout and the attitude lag has nothing to follow, so none is needed
        if spec.kind == "equilibrium-glide" or spec.lift_to_drag != 0.0:
            raise ValueError(f"{case.source}: the payload spins with the rotor ([spin_control] "
                             "payload_spins_with_rotor): the lifting run's attitude response "
                             "(the 8-DOF model's precession, a despun payload) is not modelled "
                             "for it; fly it without lift")
    elif spec.attitude_schedule:
        opts["attitude_time_constant"], opts["attitude_mass_flux"] = \
            attitude_reference(case, rotor)
    if spec.aerodynamics:
        if aero is None:
            aero = aero_table(rotor.table.design)
        opts["aero"] = aero
    if spec.kind == "equilibrium-glide":
        if aero is None:
            raise ValueError("guidance equilibrium-glide needs aerodynamics.model = newtonian "
                             "(the lift limit comes from the net's table)")
        opts["guidance"] = EquilibriumGlide(spec, aero)
    elif spec.cg_lateral_offset != 0.0:
        from rotornet_ctrl.aero.trim import FixedOffsetAttitude

        opts["guidance"] = FixedOffsetAttitude(aero, spec.cg_lateral_offset,
                                               spec.cg_offset_azimuth)
    elif spec.lift_to_drag != 0.0:
        if aero is None:
            raise ValueError("an unguided lifting run with aerodynamics.model = program sets "
                             "the program's lift_to_drag instead of guidance.lift_to_drag")
        beta = rotor.beta_from_drag_coefficient(case.program.drag_coefficient)
        law = EquilibriumGlide(dc.replace(spec, max_angle_of_attack=aero.alpha_max), aero)
        opts["alpha0"] = law.alpha_for(beta, spec.lift_to_drag)
    return opts


def fly_case_with_spin_control(case, actuator, guidance=None, *, mode="constraint",
                               omega0=None, friction=None, aero=None, progress=None,
                               cg_offset=None, **controller_options):
    """Fly a case in 3-DOF with its guidance and the spin controller alongside.

    The lifting entry of :func:`fly_case` with the rotor program replaced by the
    spin-control issue's controller (:class:`rotornet_ctrl.guidance.spin.SpinController`
    driving ``actuator``), flown and costed by
    :func:`rotornet_ctrl.guidance.spin.run_closed_loop` with this vehicle model:
    the coning (so C_D and the lift limit) follows the controlled spin, and the
    controller sees the lifting trajectory's rates.

    Parameters
    ----------
    case : EntryCase
        The case.
    actuator : Actuator
        The spin actuator (``rotornet_ctrl.actuators``).
    guidance : str, optional
        ``"none"`` or ``"equilibrium-glide"``; default the case's [guidance] kind.
    mode : str, optional
        Spin-control mode, ``"constraint"`` or ``"program"``.
    omega0 : float, optional
        Initial spin rate (rad/s); default as ``run_closed_loop`` chooses it.
    friction : bool, optional
        Friction torque on (default the case's).
    aero : AeroTable, optional
        Aerodynamic table (default: the case net's, cached).
    progress : callable, optional
        Progress callback (fraction of speed lost).
    **controller_options
        ``coning_backoff`` (rad), ``min_margin`` (-), ``crossover`` (rad/s).

    Returns
    -------
    (LiftingResult, GlideSpec, ClosedLoopResult)
        The closed-loop result's ``entry`` is the lifting result's.
    """
    from rotornet_ctrl.guidance.spin import run_closed_loop

    spec, fly, out = lifting_flyer(case, guidance, aero, cg_offset)
    cl = run_closed_loop(case, actuator, mode=mode, omega0=omega0, friction=friction,
                         progress=progress, fly=fly, **controller_options)
    return out["lift"], spec, cl


def lifting_flyer(case, guidance=None, aero=None, cg_offset=None):
    """The 3-DOF lifting vehicle as ``run_closed_loop``'s ``fly`` hook.

    Parameters
    ----------
    case : EntryCase
        The case (its [guidance] and [aerodynamics]).
    guidance : str, optional
        Guidance kind override.
    aero : AeroTable, optional
        Aerodynamic table (default: the case net's, cached).

    Returns
    -------
    (GlideSpec, callable, dict)
        The spec, ``fly(case, controller, rotor, progress)`` (see
        :func:`rotornet_ctrl.guidance.spin.run_closed_loop`), and a dict that holds the
        flown :class:`~rotornet_ctrl.entry.lifting.LiftingResult` under ``"lift"``
        once it has run.
    """
    from rotornet_ctrl.entry.lifting import ROTOR_STATE_INDEX, LiftingSystem, fly_system

    spec = with_cg_offset(load_glide_spec(case, guidance), cg_offset)
    opts = _lifting_options(case, spec, aero)
    out = {}

    def fly(c_, controller, rotor, prog):
        system = LiftingSystem(c_, controller, **{**opts, "rotor": rotor})
        lift, sol, kind = fly_system(c_, system, prog)
        out["lift"] = lift
        return system, lift.entry, sol, kind, ROTOR_STATE_INDEX

    return spec, fly, out


def guided_summary(result, spec):
    """The ``rotornet simulate --guidance`` JSON object.

    Keys: ``max_deceleration_g``, ``max_temperature_degF``, ``glide_altitude_ft``
    (altitude where the speed passes ``spec.design_speed``; None if it never
    does), ``lift_to_drag_min``, ``lift_to_drag_max`` (vertical L/D),
    ``max_angle_of_attack_deg``, ``downrange_km``, ``crossrange_km``, plus
    ``guidance``, ``termination``.
    """
    import numpy as np

    e = result.entry
    u = e.u
    glide_alt = None
    below = np.flatnonzero(u <= spec.design_speed)
    if below.size and below[0] == 0:
        glide_alt = float(e.h[0]) / un.FT
    elif below.size:
        i = below[0]
        f = (u[i - 1] - spec.design_speed) / (u[i - 1] - u[i])
        glide_alt = float(e.h[i - 1] + f * (e.h[i] - e.h[i - 1])) / un.FT
    return {
        "guidance": spec.kind,
        "max_deceleration_g": float(e.max_deceleration.value / c.G0),
        "max_temperature_degF": float(un.K_to_degF(e.max_temperature.value)),
        "glide_altitude_ft": glide_alt,
        "lift_to_drag_min": float(np.min(result.lift_to_drag)),
        "lift_to_drag_max": float(np.max(result.lift_to_drag)),
        "max_angle_of_attack_deg": float(np.degrees(np.max(np.abs(result.alpha)))),
        "downrange_km": float(e.range[-1] / 1e3),
        "crossrange_km": float(result.crossrange[-1] / 1e3),
        "termination": e.termination,
    }


#: Tolerances of "limit held" in :func:`robustness_table`: 1 % in load (the guidance
#: flies the load limit as a reference, and the smooth lift limit and the attitude lag's
#: integration leave a fraction of a percent) and 2 degF (the temperature limit is a
#: reference too: 1650 degF is met to 0.01 degF nominally).
HELD_LOAD_TOLERANCE = 0.01
HELD_TEMPERATURE_TOLERANCE = 2.0

#: The entry interface of the robustness runs (the altitude the package's other cases
#: enter at) and the speed there: 48,000 ft/s is our choice, 3000 ft/s above the design
#: speed, the fastest (in steps of 1000 ft/s) from which the guided glide does not skip
#: out over the corridor's centre (49,000 and 50,000 ft/s skip out from 4.6-5.1 deg).
INTERFACE_ALTITUDE = 400000.0 * un.FT
INTERFACE_VELOCITY = 48000.0 * un.FT


def _at_interface(case, velocity, altitude, angle):
    """The case entering at (velocity (m/s), altitude (m), angle (rad)); exit above it."""
    import dataclasses as dc

    return dc.replace(case, entry=dc.replace(case.entry, velocity=velocity, altitude=altitude,
                                             angle=angle),
                      end=dc.replace(case.end,
                                     exit_altitude=max(case.end.exit_altitude, altitude)))


def interface_entry_state(case, velocity=INTERFACE_VELOCITY, altitude=INTERFACE_ALTITUDE,
                          angles_deg=(4.5, 5.5), guidance=None, aero=None):
    """The entry angle at an interface from which the guided glide is on the reference at
    the design speed.

    "On the equilibrium glide when it passes the design speed" is read as: the
    altitude at which the nominal guided vehicle passes ``design_speed`` equals the
    reference's altitude there (:func:`glide_entry_state`, the point of the
    temperature/load-limit reference at that speed).  That altitude falls
    monotonically with the entry angle (a steeper entry is captured lower), so the
    angle is the root (brentq, 1e-4 deg) inside ``angles_deg``.

    Parameters
    ----------
    case : EntryCase
        The case (its vehicle, rotor, [guidance]).
    velocity : float, optional
        Speed at the interface (m/s).
    altitude : float, optional
        Interface altitude (m).
    angles_deg : (float, float), optional
        Bracket of entry angles below horizontal (deg).
    guidance : str, optional
        Guidance kind (default the case's; must be ``equilibrium-glide``).
    aero : AeroTable, optional
        The aerodynamic table (default the case net's).

    Returns
    -------
    dict
        ``velocity`` (m/s), ``altitude`` (m), ``angle`` (rad), ``reference_altitude``
        (m, the reference at the design speed) and ``glide_altitude`` (m, where the
        flown nominal passes it).

    Raises
    ------
    ComputationError
        If the bracket does not hold the root.
    """
    from scipy.optimize import brentq

    from rotornet_ctrl.aero.table import aero_table
    from rotornet_ctrl.entry.rotor import RotorModel
    from rotornet_ctrl.errors import ComputationError

    u = v.check_positive("velocity", velocity, "m/s")
    h = v.check_positive("altitude", altitude, "m")
    spec = load_glide_spec(case, guidance)
    if spec.kind != "equilibrium-glide":
        raise ValueError(f"guidance = {spec.kind!r}: the interface state is chosen for "
                         "equilibrium-glide guidance")
    if aero is None:
        aero = aero_table(RotorModel(case.rotor).table.design)
    h_ref = glide_entry_state(case, spec, aero, spec.design_speed)[0]

    def miss(a_deg):
        res, sp = fly_case(_at_interface(case, u, h, math.radians(a_deg)), guidance, aero=aero)
        alt = guided_summary(res, sp)["glide_altitude_ft"]
        if alt is None:
            raise ComputationError(f"entry angle {a_deg:.6g} deg from {h / un.FT:.0f} ft at "
                                   f"{u / un.FT:.0f} ft/s never passes the design speed")
        return alt * un.FT - h_ref

    lo, hi = (float(x) for x in angles_deg)
    f_lo, f_hi = miss(lo), miss(hi)
    if f_lo * f_hi > 0.0:
        raise ComputationError(f"the glide altitude at the design speed misses the reference "
                               f"by {f_lo:.0f} m and {f_hi:.0f} m at {lo:g} and {hi:g} deg: "
                               "no root in the bracket")
    a = brentq(miss, lo, hi, xtol=1e-4)
    res, sp = fly_case(_at_interface(case, u, h, math.radians(a)), guidance, aero=aero)
    return {"velocity": u, "altitude": h, "angle": math.radians(a), "reference_altitude": h_ref,
            "glide_altitude": guided_summary(res, sp)["glide_altitude_ft"] * un.FT}


def robustness_table(case, density_scales=(0.7, 1.0, 1.3), angle_offsets_deg=(-0.5, 0.0, 0.5),
                     guidance=None, interface=None):
    """Fly the case over density scales and entry-angle errors with the same gains.

    Parameters
    ----------
    case : EntryCase
        The case.
    density_scales : sequence of float
        Density factors (-).
    angle_offsets_deg : sequence of float
        Entry-angle errors (deg).
    guidance : str, optional
        Guidance kind (default the case's).
    interface : dict, optional
        Fly every run from this entry interface (``velocity``, ``altitude``, ``angle``
        in SI, e.g. :func:`interface_entry_state`'s) instead of the case's entry state:
        a dispersed atmosphere then acts over the whole descent, as it would, instead
        of moving the vehicle off its reference at t = 0.

    Returns
    -------
    list of dict
        One row per run: ``density_scale``, ``entry_angle_offset_deg``, the
        :func:`guided_summary` keys, ``load_excess`` / ``temperature_excess_degF``
        (how far past the limits, <= 0 if held), the same at t = 0
        (``initial_load_excess``, ``initial_temperature_excess_degF``: a dispersed
        density moves the entry state off the reference, and what is over a limit at
        t = 0 no guidance undoes), and, where the load is not held,
        ``full_lift_up_load_excess``: the excess of :func:`full_lift_up_peak`, the
        physics limit of the allowed incidence (None where the load is held), the
        same reached through the attitude response from the guidance's starting
        incidence (``attitude_full_lift_up_load_excess``) and whether that run skips
        out (``full_lift_up_skips_out``: holding the load by full lift up may cost the
        vehicle the atmosphere above orbital speed);
        ``skipped_out`` (the run climbed out above the exit altitude) and
        ``limits_held`` (load and temperature within :data:`HELD_LOAD_TOLERANCE` and
        :data:`HELD_TEMPERATURE_TOLERANCE` of the limits, 1 % and 2 degF, and no
        skip-out).
    """
    from rotornet_ctrl.aero.table import aero_table
    from rotornet_ctrl.entry.rotor import RotorModel

    aero = aero_table(RotorModel(case.rotor).table.design)
    if interface is not None:
        case = _at_interface(case, interface["velocity"], interface["altitude"],
                             interface["angle"])
    rows = []
    for k in density_scales:
        for d in angle_offsets_deg:
            res, spec = fly_case(case, guidance, density_scale=k,
                                 entry_angle_offset=math.radians(d), aero=aero)
            s = guided_summary(res, spec)
            t_lim = un.K_to_degF(spec.max_temperature)
            s = {"density_scale": float(k), "entry_angle_offset_deg": float(d), **s,
                 "load_excess": s["max_deceleration_g"] / spec.max_load_factor - 1.0,
                 "temperature_excess_degF": s["max_temperature_degF"] - t_lim,
                 "initial_load_excess": float(res.entry.deceleration[0] / c.G0)
                 / spec.max_load_factor - 1.0,
                 "initial_temperature_excess_degF":
                     float(un.K_to_degF(res.entry.temperature[0])) - t_lim,
                 "full_lift_up_load_excess": None}
            s["attitude_full_lift_up_load_excess"] = None
            s["full_lift_up_skips_out"] = None
            if s["load_excess"] > 0.0 and spec.kind == "equilibrium-glide":
                for key, att in (("full_lift_up_load_excess", False),
                                 ("attitude_full_lift_up_load_excess", True)):
                    peak, term = _full_lift_up(case, spec, aero, k, math.radians(d), att)
                    s[key] = peak / spec.max_load_factor - 1.0
                s["full_lift_up_skips_out"] = term.startswith("skip-out")
            s["skipped_out"] = res.entry.termination.startswith("skip-out")
            s["limits_held"] = bool(s["load_excess"] <= HELD_LOAD_TOLERANCE
                                    and s["temperature_excess_degF"] <= HELD_TEMPERATURE_TOLERANCE
                                    and not s["skipped_out"])
            rows.append(s)
    return rows


def entry_corridor(case, velocity, altitude, angles_deg, guidance=None):
    """Fly the case's guidance from an entry interface over a range of entry angles.

    Parameters
    ----------
    case : EntryCase
        The case (its vehicle, rotor and guidance).
    velocity : float
        Entry speed at the interface (m/s).
    altitude : float
        Interface altitude (m).
    angles_deg : sequence of float
        Entry angles below horizontal (deg).
    guidance : str, optional
        Guidance kind (default the case's).

    Returns
    -------
    list of dict
        Per angle: ``entry_angle_deg`` and the :func:`guided_summary` keys; a run
        inside the corridor ends at the end speed with both limits held.
    """
    import dataclasses as dc

    from rotornet_ctrl.aero.table import aero_table
    from rotornet_ctrl.entry.rotor import RotorModel

    u = v.check_positive("velocity", velocity, "m/s")
    h = v.check_positive("altitude", altitude, "m")
    aero = aero_table(RotorModel(case.rotor).table.design)
    out = []
    for a in angles_deg:
        cc = dc.replace(case, entry=dc.replace(case.entry, velocity=u, altitude=h,
                                               angle=math.radians(float(a))),
                        end=dc.replace(case.end, exit_altitude=max(case.end.exit_altitude, h)))
        out.append({"entry_angle_deg": float(a), **guided_summary(*fly_case(cc, guidance,
                                                                            aero=aero))})
    return out
