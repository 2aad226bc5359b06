"""The one case service: a case becomes the flight conditions every command analyses.

DESIGN.md: "One service turns a case into flight conditions and trajectories for
every command".  ``rotornet stability``, ``boundary``, ``augment``, ``augment-map``,
``tune``, the report's stability and augmentation sections and the Python API all
call :func:`case_condition` or :func:`case_condition_set`, so one case gives one
answer whichever command asks.

What a case becomes
-------------------
``"default"``
    ``FlightCondition.report_default(net_tilt=...)`` (25 deg coning, the report's
    manned vehicle at its temperature peak); no trajectory.
a built-in case name (``cr247-fig17`` ...) or a ``.toml`` case file
    *Vehicle*: the case's own total mass (weight / g0), net mass and net radius;
    what a case does not carry (payload pitch inertia, cg height, hub mass,
    radius, inertias, spring and damper) is ``report_default``'s assumption scaled
    to the case (:func:`case_vehicle`): lengths with the net radius R, masses with
    the total mass m, inertias, hub spring and damper with m R^2 (so the hub's
    natural frequency and damping time are kept).  For ``cr247-fig17`` the length
    scale is 1 and the mass scale 0.97 (the case's 2000 lb include the rotor;
    report_default's 2000 lb exclude it).
    *Program*: the case's own ``[program]`` unless ``program=`` names another
    (:data:`rotornet_ctrl.entry.programs.PROGRAM_KINDS`).
    *Trajectory*: :func:`rotornet_ctrl.entry.simulate` of the case and program,
    flown once per process (:func:`case_trajectory`).
    *Point*: ``"peak-deceleration"`` (the largest column load on the payload, the
    cause of the Fig 37 divergence), ``"spiral"`` (the point of a 16-point window
    where the hub-locked vehicle is unstable through the spiral alone,
    :func:`rotornet_ctrl.augmentation.plant.spiral_point`), or a time (s): the
    sample nearest it.  A window (:func:`trajectory_window`) of evenly spaced
    points gives a condition set (:func:`case_condition_set`).

At a trajectory point the coning angle, spin rate and speed are the trajectory's;
the linear model then solves its *own* equilibrium for the dynamic pressure and
deceleration (``FlightCondition.from_trajectory_point``: the exactly conical
rigid-generator cone, not the trajectory's membrane net), so the analysed
deceleration differs from the trajectory's (32.7 g analysed against 19.4 g flown
at the cr247-fig17 peak, b/R = 0.15; the membrane model, :func:`membrane_point`,
analyses the trajectory's own 19.4 g).  :class:`CaseSource` carries both, and the
commands print both (``trajectory_deceleration_g`` beside ``deceleration_g``).

Vehicle changes (``cg_height``, ``hub_radius``, ``hub_stiffness`` ..., SI) are
applied to the case's vehicle after the scaling, by ``FlightCondition.rebalanced``
(a new hub radius scales the hub inertias as b^2).

A payload that spins with the rotor
-----------------------------------
A case with ``[spin_control] payload_spins_with_rotor = true`` (``cr247-mars``: CR-247
Section XI, "the payload on this vehicle spins with the rotor") gets a vehicle whose
payload spins: ``payload_spin_inertia`` = its polar inertia C_P (:func:`case_vehicle`,
:data:`PAYLOAD_SPIN_KEY`), which the membrane model carries as the payload's
gyroscopic term (``dynamics.membrane.vehicle_arguments``), so every command that
builds the membrane model of the case analyses the spinning payload and says so
("payload spinning with the rotor" in the vehicle description).  The rigid-net 8-DOF
model's payload is despun by construction: :func:`case_condition` refuses such a
case with ``net_model="rigid"``, and the 8-DOF model itself refuses any condition
with C_P > 0 (``dynamics.matrices``).  The gyro/actuator augmentation loop is
modelled on a despun payload (its gyro and servo lags act in the non-rotating
frame; the hub-tilt actuator sits on the bearing), so :func:`check_loop_case`
refuses such a case for ``augment``, ``augment-map``, ``tune`` and
``stability --gains``; the hub-motor spin actuator is refused by
``guidance.spin`` for the same reason.
"""

import dataclasses
import functools
from pathlib import Path

import numpy as np

from rotornet_ctrl import _validate as v
from rotornet_ctrl.constants import G0
from rotornet_ctrl.errors import ComputationError

__all__ = ["DEFAULT_CASE", "POINTS", "CaseSource", "CaseConditionSet", "check_case",
           "case_vehicle", "case_trajectory", "trajectory_window", "case_condition",
           "case_condition_set", "MembranePoint", "membrane_point", "case_flight",
           "PAYLOAD_SPIN_KEY", "payload_spins", "check_loop_case"]

#: The case name of ``FlightCondition.report_default``.
DEFAULT_CASE = "default"
#: The named trajectory points (besides a time in s).
POINTS = ("peak-deceleration", "spiral")


#: The case key of a payload that spins with the rotor (``[spin_control]`` table).
PAYLOAD_SPIN_KEY = "payload_spins_with_rotor"
#: Polar over pitch inertia of the payload, C_P / I_P, when a case gives neither: the
#: uniform cylinder of ``FlightCondition.report_default`` (radius r = 0.9 m, length
#: L = 3 m, I_P = m (3 r^2 + L^2) / 12, whose pitch inertia every case vehicle scales),
#: C_P = m r^2 / 2, so C_P / I_P = 6 r^2 / (3 r^2 + L^2) = 0.4252.  Our assumption:
#: CR-247 gives no inertias of the Mars probe (Figs 45-46 show its layout only), and
#: the case schema has no payload inertia.
PAYLOAD_POLAR_OVER_PITCH = 6 * 0.9**2 / (3 * 0.9**2 + 3.0**2)


def _dyn():
    from rotornet_ctrl import dynamics

    return dynamics


def check_case(case):
    """Return ``case`` if it is ``"default"``, a built-in case or a ``.toml`` file.

    Raises
    ------
    ValueError
        Naming the case and what is allowed.
    """
    from rotornet_ctrl.entry import list_cases

    case = str(case)
    if case == DEFAULT_CASE:
        return case
    known = [n for n, _ in list_cases()]
    if case not in known and not case.endswith(".toml"):
        raise ValueError(f"case = {case!r} is not 'default', a built-in entry case "
                         f"({', '.join(known)}) or a .toml case file")
    return case


def _cache_key(case):
    s = str(case)
    return str(Path(s).resolve()) if s.endswith(".toml") else s


@functools.lru_cache(maxsize=16)
def _fly(key, program):
    from rotornet_ctrl import entry

    c = entry.load_case(key)
    return entry.simulate(c, program)


def case_trajectory(case, program=None):
    """Fly a case's entry once per process (the result is immutable).

    Parameters
    ----------
    case : str
        Built-in case name or TOML path.
    program : str, optional
        Program kind (``PROGRAM_KINDS``); default the case's own.

    Returns
    -------
    rotornet_ctrl.entry.EntryResult
    """
    from rotornet_ctrl.entry.programs import PROGRAM_KINDS

    if program is not None:
        v.check_choice("program", program, PROGRAM_KINDS)
    if check_case(case) == DEFAULT_CASE:
        raise ValueError("case = 'default' has no trajectory; give an entry case")
    return _fly(_cache_key(case), program)


def payload_spins(case):
    """Return True if ``case``'s payload spins with the rotor (``[spin_control]`` key).

    ``"default"`` (the manned vehicle on its bearing) does not.

    Parameters
    ----------
    case : str
        ``"default"``, a built-in case or a TOML path.
    """
    if check_case(case) == DEFAULT_CASE:
        return False
    from rotornet_ctrl import entry

    return bool(dict(entry.load_case(case).spin_control).get(PAYLOAD_SPIN_KEY, False))


def check_loop_case(case):
    """Refuse (ValueError) the augmentation loop on a case whose payload spins.

    The loop (``rotornet_ctrl.augmentation``) is modelled on a despun payload: its
    gyro reads the payload attitude in the non-rotating frame and the gyro and
    servo lags act there, and the hub-tilt actuator sits between the hub and the
    payload's bearing.  On a payload that spins with the rotor the same hardware
    turns at Omega (every lag would act at the spin-shifted frequency), which the
    model does not have.  Returns ``case`` otherwise.
    """
    if payload_spins(case):
        raise ValueError(f"case {case!r}: [spin_control] {PAYLOAD_SPIN_KEY} = true; the "
                         "augmentation loop (gyro and hub-tilt actuator on a despun payload) "
                         "is not modelled for a payload that spins with the rotor")
    return case


def _refuse_rigid(case, net_model):
    """ValueError for the rigid-net model on a case whose payload spins (see module doc)."""
    if net_model == "rigid" and payload_spins(case):
        raise ValueError(f"case {case!r}: [spin_control] {PAYLOAD_SPIN_KEY} = true, and the "
                         "rigid-net 8-DOF model's payload is despun by construction; analyse "
                         "it with --net-model membrane (net_model='membrane')")


def case_vehicle(case, net_tilt="rigid", **vehicle_changes):
    """Return the case's vehicle as a condition at report_default's flight state.

    Parameters
    ----------
    case : str
        ``"default"``, a built-in case or a TOML path.
    net_tilt : {"rigid", "flap"}
        Net-tilt kinematics.
    **vehicle_changes
        ``FlightCondition`` vehicle fields (SI) set after the scaling.

    Returns
    -------
    (FlightCondition, str)
        The vehicle (use ``.vehicle()`` for its fields) and a description of it,
        stating the scale factors.  A case whose payload spins with the rotor
        (:func:`payload_spins`) gets ``payload_spin_inertia`` = C_P =
        :data:`PAYLOAD_POLAR_OVER_PITCH` times its (scaled) pitch inertia, unless
        ``vehicle_changes`` gives ``payload_spin_inertia`` (kg m^2); the description
        then says "payload spinning with the rotor" and gives C_P.
    """
    dyn = _dyn()
    base = dyn.FlightCondition.report_default(net_tilt=net_tilt)
    if check_case(case) == DEFAULT_CASE:
        veh, what = base, "report_default vehicle"
    else:
        from rotornet_ctrl import entry

        c = entry.load_case(case)
        m = float(c.weight) / G0
        m_net = float(c.rotor.mass)
        R = float(c.rotor.radius)
        m0 = float(base.payload_mass + base.hub_mass + base.net_mass)
        lam = R / float(base.net_radius)
        mu = m / m0
        mr2 = mu * lam**2
        m_hub = float(base.hub_mass) * mu
        if not m - m_net - m_hub > 0:
            raise ComputationError(f"case {case!r}: no payload mass left after the net "
                                   f"({m_net:.3g} kg) and hub ({m_hub:.3g} kg) of {m:.3g} kg")
        veh = base.rebalanced(
            payload_mass=m - m_net - m_hub, payload_inertia=base.payload_inertia * mr2,
            cg_height=base.cg_height * lam, hub_radius=base.hub_radius * lam,
            hub_stiffness=base.hub_stiffness * mr2, hub_damping=base.hub_damping * mr2,
            hub_polar_inertia=base.hub_polar_inertia * mr2,
            hub_transverse_inertia=base.hub_transverse_inertia * mr2, hub_mass=m_hub,
            net_mass=m_net, net_radius=R)
        what = (f"case vehicle ({m:.4g} kg, net {m_net:.4g} kg, R {R:.4g} m; report_default's "
                f"assumptions scaled x{lam:.4g} in length, x{mu:.4g} in mass)")
    changes = {k: x for k, x in vehicle_changes.items() if x is not None}
    if changes:
        veh = veh.rebalanced(**changes)
        what += " with " + ", ".join(f"{k} = {float(x):.4g}" for k, x in sorted(changes.items()))
    if payload_spins(case) and "payload_spin_inertia" not in changes:
        # the steady state does not depend on the payload's spin: replace, not rebalance
        veh = veh.replace(payload_spin_inertia=PAYLOAD_POLAR_OVER_PITCH
                          * float(veh.payload_inertia))
        what += (f", payload spinning with the rotor ([spin_control] {PAYLOAD_SPIN_KEY}; "
                 f"C_P {float(veh.payload_spin_inertia):.4g} kg m^2 = "
                 f"{PAYLOAD_POLAR_OVER_PITCH:.4f} I_P, the report_default cylinder's ratio)")
    elif np.any(np.asarray(veh.payload_spin_inertia) > 0):
        what += ", payload spinning with the rotor"
    return veh, what + f", net tilt {net_tilt}"


@dataclasses.dataclass(frozen=True)
class CaseSource:
    """Where a flight condition came from (echoed by every command).

    Attributes
    ----------
    case : str
        The case as given.
    vehicle : str
        Which vehicle (report_default or the case's, with its scale factors).
    program : str or None
        The program flown, as the trajectory describes it (None for ``"default"``).
    point : str
        Which trajectory point (or ``"report_default flight state"``).
    index : int or None
        Trajectory sample index.
    t_s, altitude_m : float or None
        Time (s) and altitude (m) of the point.
    trajectory_deceleration_m_s2, trajectory_dynamic_pressure_Pa : float or None
        The trajectory's own deceleration (m/s^2) and dynamic pressure (Pa) at the
        point; the analysed ones are the linear model's equilibrium (see module doc).
    """

    case: str
    vehicle: str
    program: str | None
    point: str
    index: int | None = None
    t_s: float | None = None
    altitude_m: float | None = None
    trajectory_deceleration_m_s2: float | None = None
    trajectory_dynamic_pressure_Pa: float | None = None

    def describe(self):
        """One line: case, program, point, vehicle."""
        prog = "" if self.program is None else f", {self.program} program"
        at = self.point
        if self.t_s is not None:
            at += (f", t = {self.t_s:.1f} s, h = {self.altitude_m / 1000:.1f} km, "
                   f"{self.trajectory_deceleration_m_s2 / G0:.1f} g on the trajectory")
        return f"{self.case}{prog} at {at}; {self.vehicle}"

    def as_dict(self):
        """JSON-ready dict (SI and g / psf beside)."""
        from rotornet_ctrl.units import both_units

        out = {"case": self.case, "vehicle": self.vehicle, "program": self.program,
               "trajectory_point": self.point, "trajectory_index": self.index,
               "trajectory_t_s": self.t_s, "trajectory_altitude_m": self.altitude_m}
        if self.trajectory_deceleration_m_s2 is None:
            out["trajectory_deceleration_m_s2"] = out["trajectory_deceleration_g"] = None
            out["trajectory_dynamic_pressure_Pa"] = out["trajectory_dynamic_pressure_psf"] = None
        else:
            both_units(out, "trajectory_deceleration", self.trajectory_deceleration_m_s2,
                       "m_s2", "g")
            both_units(out, "trajectory_dynamic_pressure", self.trajectory_dynamic_pressure_Pa,
                       "Pa", "psf")
        return out


def _point_source(case, vehicle_what, res, i, what):
    return CaseSource(case, vehicle_what, res.program, what,
                      int(i), float(res.t[i]), float(res.h[i]), float(res.deceleration[i]),
                      float(res.q[i]))


def case_condition(case, at=None, program=None, net_tilt="rigid", net_model=None,
                   **vehicle_changes):
    """Return the flight condition of a case at one point, and where it came from.

    Parameters
    ----------
    case : str
        ``"default"``, a built-in case name or a TOML path.
    at : str or float, optional
        ``"peak-deceleration"`` (the default), ``"spiral"`` or a time (s).  Refused for
        ``"default"`` (one fixed condition, no trajectory), never silently ignored.
        ``"spiral"`` is a flight condition of the case, the same whichever net model
        analyses it: the report's spiral-only point, the trajectory sample where the
        report's model (the rigid cone of CR-247 Section IX) finds the hub-locked
        vehicle unstable through the spiral alone (the Figs 38-39 condition;
        :func:`rotornet_ctrl.augmentation.plant.spiral_point` on the rigid model's
        16-point condition set).
    program : str, optional
        Program kind; default the case's own.  Refused for ``"default"``.
    net_tilt : {"rigid", "flap"}
        Net-tilt kinematics.
    net_model : {"rigid", "membrane"} or None
        None (default): :data:`rotornet_ctrl.augmentation.DEFAULT_NET_MODEL`, the membrane
        net.
        The net model that will analyse the condition; it picks no point (the
        condition is the trajectory sample's vehicle, coning, spin and speed either
        way; :func:`membrane_point` makes the membrane model of it) and is named in
        the source of the ``"spiral"`` point ("analysed with the membrane net").
        ``"rigid"`` is refused (ValueError naming the case, the key and
        ``--net-model membrane``) for a case whose payload spins with the rotor
        (:func:`payload_spins`; the 8-DOF payload is despun), and so is
        ``at="spiral"`` there (the point is the rigid cone's).
    **vehicle_changes
        Vehicle fields (SI), e.g. ``cg_height`` (m), set on the case's vehicle.

    Returns
    -------
    (FlightCondition, CaseSource)
    """
    dyn = _dyn()
    _refuse_trajectory_options(case, at=at, program=program)
    _refuse_rigid(case, net_model)
    veh, vwhat = case_vehicle(case, net_tilt, **vehicle_changes)
    if case == DEFAULT_CASE:
        return veh, CaseSource(case, vwhat, None, "report_default flight state")
    res = case_trajectory(case, program)
    at = "peak-deceleration" if at is None else at
    if at == "spiral":
        from rotornet_ctrl.augmentation import plant as ap

        # a flight condition of the case, picked by the report's model whichever
        # model analyses it: one question, one answer from every command and the API
        net_model = ap.resolve_net_model(net_model)
        if payload_spins(case):
            raise ValueError(f"at = 'spiral' for case {case!r}: the spiral point is the "
                             "rigid-cone model's, and that model's payload is despun while "
                             f"[spin_control] {PAYLOAD_SPIN_KEY} = true; give "
                             "--at peak-deceleration or a time in s")
        cset = ap.condition_set(case, n_points=16, program=program, net_tilt=net_tilt,
                                net_model="rigid", **vehicle_changes)
        k, _ = ap.spiral_point(cset)
        i = cset.indices[k]
        what = "the report's spiral-only point (rigid-cone model)"
        if net_model != "rigid":
            what += f", analysed with the {net_model} net"
    elif at == "peak-deceleration":
        dec = np.asarray(res.deceleration, float)
        if dec.size == 0 or not np.all(np.isfinite(dec)):
            raise ComputationError(f"case {case!r}: the trajectory has no deceleration history")
        i = int(np.argmax(dec))
        what = "peak deceleration"
    else:
        try:
            t = float(at)
        except (TypeError, ValueError):
            raise ValueError(f"at = {at!r} is not one of 'peak-deceleration', 'spiral' "
                             "or a time in s") from None
        v.check_range("at", t, float(res.t[0]), float(res.t[-1]), "s")
        i = int(np.argmin(np.abs(np.asarray(res.t) - t)))
        what = f"the sample nearest t = {t:g} s"
    cond = dyn.FlightCondition.from_trajectory_point(res, i, **veh.vehicle())
    return cond, _point_source(case, vwhat, res, i, what)


def trajectory_window(result, start_g=1.0, end_fraction=0.5):
    """Sample indices from the rise of the deceleration to the end of the critical phase.

    Parameters
    ----------
    result : rotornet_ctrl.entry.EntryResult
        An entry run.
    start_g : float
        The window opens where the deceleration first reaches this (g): the vehicle
        has entered the sensible atmosphere.
    end_fraction : float
        It closes where, after its peak, the deceleration has fallen to this
        fraction of the peak: the critical heating (whose peak comes first) and
        deceleration are over.

    Returns
    -------
    (int, int)
        First and last index of the window.
    """
    v.check_positive("start_g", start_g, "g")
    v.check_range("end_fraction", end_fraction, 0.0, 1.0, lo_open=True, hi_open=True)
    d = np.asarray(result.deceleration) / G0
    k = int(np.argmax(d))
    if d[k] < start_g:
        raise ComputationError(f"the deceleration never reaches {start_g} g (peak {d[k]:.3g} g)")
    i0 = int(np.argmax(d >= start_g))
    after = np.flatnonzero(d[k:] <= end_fraction * d[k])
    i1 = k + int(after[0]) if after.size else len(d) - 1
    return i0, i1


@dataclasses.dataclass(frozen=True)
class CaseConditionSet:
    """Flight conditions of a case along a window of its trajectory.

    Attributes
    ----------
    condition : FlightCondition
        Batched, shape (n,).
    indices : tuple of int
        Trajectory sample indices (empty for ``"default"``).
    points : numpy.ndarray
        Scheduling variable (time, s; 0 for ``"default"``).
    variable : str
        Its name with unit.
    description : str
        Where the conditions come from (case, program, window, vehicle).
    details : tuple of dict
        Per condition: index, time (s), altitude (m, ft), speed (m/s, ft/s), the
        trajectory's deceleration (g) and dynamic pressure (Pa), and the analysed
        (linear model's) deceleration (g).
    source : CaseSource
        The case, vehicle and program (point: the window).
    """

    condition: object
    indices: tuple
    points: np.ndarray
    variable: str
    description: str
    details: tuple
    source: CaseSource


def _refuse_trajectory_options(case, **options):
    """ValueError if a trajectory option is given for ``"default"`` (it would change nothing).

    ``options``: name -> value (None: not given); the message names the option as the
    command line spells it.
    """
    if check_case(case) != DEFAULT_CASE:
        return
    given = [k for k, x in options.items() if x is not None]
    if given:
        flags = ", ".join("--" + k.replace("_", "-") for k in given)
        raise ValueError(f"{flags}: CASE 'default' is one fixed flight condition "
                         "(FlightCondition.report_default), not a trajectory; give an entry "
                         "case to use it")


def case_condition_set(case, n_points=None, start_g=1.0, end_fraction=0.5, program=None,
                       net_tilt="rigid", **vehicle_changes):
    """Flight conditions along a case's trajectory (or the single default).

    Parameters
    ----------
    case : str
        Entry case (name or TOML path), or ``"default"``.
    n_points : int, optional
        Number of conditions, evenly spaced in time over :func:`trajectory_window`
        (samples nearest those times; duplicates merged); default 12.  Refused for
        ``"default"`` (one condition), as ``program`` is.
    start_g, end_fraction : float
        Window limits (see :func:`trajectory_window`).
    program, net_tilt, **vehicle_changes
        As in :func:`case_condition`.

    Returns
    -------
    CaseConditionSet
    """
    dyn = _dyn()
    _refuse_trajectory_options(case, points=n_points, program=program)
    n_points = int(v.check_range("n_points", 12 if n_points is None else n_points, 1, 1000))
    veh, vwhat = case_vehicle(case, net_tilt, **vehicle_changes)
    if case == DEFAULT_CASE:
        src = CaseSource(case, vwhat, None, "report_default flight state")
        return CaseConditionSet(dyn.FlightCondition.stack([veh]), (), np.array([0.0]),
                                "condition", src.describe(),
                                ({"index": 0, "deceleration_g": float(veh.deceleration) / G0},),
                                src)
    res = case_trajectory(case, program)
    i0, i1 = trajectory_window(res, start_g, end_fraction)
    targets = np.linspace(res.t[i0], res.t[i1], n_points)
    idx = sorted({int(np.argmin(np.abs(res.t - tt))) for tt in targets})
    kw = veh.vehicle()
    conds = [dyn.FlightCondition.from_trajectory_point(res, i, **kw) for i in idx]
    batched = dyn.FlightCondition.stack(conds)
    details = tuple({"index": i, "t_s": float(res.t[i]), "altitude_m": float(res.h[i]),
                     "altitude_ft": float(res.h[i]) / 0.3048,
                     "speed_m_s": float(res.u[i]), "speed_ft_s": float(res.u[i]) / 0.3048,
                     "trajectory_deceleration_g": float(res.deceleration[i]) / G0,
                     "trajectory_dynamic_pressure_Pa": float(res.q[i]),
                     "deceleration_g": float(c.deceleration) / G0}
                    for i, c in zip(idx, conds, strict=True))
    prog = res.program
    what = (f"{len(idx)} points, t = {res.t[i0]:.1f}-{res.t[i1]:.1f} s (deceleration from "
            f"{start_g:g} g to {end_fraction:g} of its peak after it)")
    src = CaseSource(case, vwhat, prog, what)
    return CaseConditionSet(batched, tuple(idx), res.t[idx].astype(float), "time_s",
                            src.describe(), details, src)


@dataclasses.dataclass(frozen=True, eq=False)
class MembranePoint:
    """A case condition analysed with the membrane net (``--net-model membrane``).

    Attributes
    ----------
    cond : FlightCondition
        The rigid-cone condition it came from (vehicle, coning, spin, speed, SI).
    matrices : LinearMatrices
        The membrane model (``dynamics.membrane``) over its coordinates.
    eigenvalues_complex_form : numpy.ndarray
        Roots of the complex form (1/s); the real roots are these and their conjugates.
    verdict : Verdict
        From the roots (``stability.verdict``; the lateral position's exact zero left out).
    dynamic_pressure, deceleration : float
        The membrane equilibrium's (Pa, m/s^2): the trajectory's own.
    n_shapes : int
        Retained n = 1 net shapes.
    """

    cond: object
    matrices: object
    eigenvalues_complex_form: np.ndarray
    verdict: object
    dynamic_pressure: float
    deceleration: float
    n_shapes: int

    def as_dict(self):
        """JSON-ready dict (SI and g; roots as [re, im] pairs)."""
        from rotornet_ctrl.dynamics.membrane import DEFAULT_STRUCTURAL_DAMPING

        cp = float(self.cond.payload_spin_inertia)
        return {"net_model": "membrane", "n_shapes": self.n_shapes,
                "net_structural_damping": DEFAULT_STRUCTURAL_DAMPING,
                "payload_spins_with_rotor": cp > 0, "payload_spin_inertia_kg_m2": cp,
                "coordinates": list(self.matrices.coordinates),
                "membrane_dynamic_pressure_Pa": self.dynamic_pressure,
                "membrane_deceleration_m_s2": self.deceleration,
                "membrane_deceleration_g": self.deceleration / G0,
                "eigenvalues_complex_form": [[float(z.real), float(z.imag)]
                                             for z in self.eigenvalues_complex_form],
                "stable": self.verdict.stable,
                "max_growth_rate_per_s": self.verdict.max_growth_rate_per_s}


def membrane_point(cond, **build_options):
    """Return the membrane-net model at a case condition (:class:`MembranePoint`).

    The condition's vehicle, coning angle, spin rate and speed; the dynamic pressure
    and deceleration of the coned membrane equilibrium (the trajectory's own), the
    net's hub ratio b/R that of the condition's hub radius.

    Parameters
    ----------
    cond : FlightCondition
        A single condition (e.g. from :func:`case_condition`).
    **build_options
        Passed to :func:`rotornet_ctrl.dynamics.membrane.membrane_build`.

    Returns
    -------
    MembranePoint
    """
    from rotornet_ctrl.dynamics import membrane as mb
    from rotornet_ctrl.stability.verdict import ignorable_states, verdict

    if cond.shape != ():
        raise ValueError(f"cond has batch shape {cond.shape}; a single condition is required")
    lm = mb.membrane_condition_matrices(cond, **build_options)
    Mc, Cc, Kc, _, _ = mb.complex_matrices(lm)
    n = Mc.shape[-1]
    A = np.zeros((2 * n, 2 * n), dtype=complex)
    A[:n, n:] = np.eye(n)
    A[n:, :n] = -np.linalg.solve(Mc, Kc)
    A[n:, n:] = -np.linalg.solve(Mc, Cc)
    # sorted before the verdict, so its root indices are those of the roots stored
    ev = np.sort_complex(np.linalg.eigvals(A))
    bR = float(cond.hub_radius / cond.net_radius)
    import math

    build = mb.membrane_build(math.degrees(float(cond.coning)),
                              dataclasses.replace(cond.design, hub_radius_over_R=bR),
                              **build_options)
    q, a = mb.steady_state(build, float(cond.spin_rate), float(cond.net_mass),
                           float(cond.net_radius), float(cond.total_mass))
    return MembranePoint(cond, lm, ev, verdict(ev, ignorable_states(A)),
                         float(q), float(a), build.n_shapes)


def case_flight(case, net_tilt="rigid", **vehicle_changes):
    """Return (vehicle condition, FlightPath) of ``case`` for the nonlinear flight model.

    ``"default"`` is the report vehicle at its temperature peak, frozen; an entry case
    is its own vehicle (:func:`case_vehicle`) flown along its own program's entry,
    integrated with the attitude from where the stored run reaches 1 g
    (``FlightPath.from_entry``).  ``vehicle_changes`` (SI, e.g. ``cg_height`` in m)
    replace the vehicle's fields.  Used by ``rotornet fly`` and the report.
    """
    from rotornet_ctrl import entry
    from rotornet_ctrl.flight import FlightPath

    if payload_spins(case):
        raise ValueError(f"case {case!r}: [spin_control] {PAYLOAD_SPIN_KEY} = true; the "
                         "nonlinear flight model's payload is despun (no roll freedom, the "
                         "spin torque reacted on it): it does not fly a payload that spins "
                         "with the rotor")
    veh, _ = case_vehicle(case, net_tilt, **vehicle_changes)
    if check_case(case) == DEFAULT_CASE:
        return veh, FlightPath.frozen_at(veh)
    c = entry.load_case(case)
    FlightPath.check_case(c)   # before the stored run is computed
    return veh, FlightPath.from_entry(c, case_trajectory(case), veh.vehicle())
