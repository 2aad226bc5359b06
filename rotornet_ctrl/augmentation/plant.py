"""The 8-DOF Rotornet model as the augmentation loop's plant; flight-condition sets.

Connects :mod:`rotornet_ctrl.dynamics` (the linear model; the actuator input is the
generalised moment on the hub tilt relative to the payload, gamma, in the two
planes; the gyro output is the payload attitude alpha) and
:mod:`rotornet_ctrl.stability` (mode naming by shape) to the loop of
:mod:`rotornet_ctrl.augmentation.loop`:

* :func:`loop_plant` - the complex form with the hub restraint split off.
* :func:`real_loop` - the real python-control plant and its signal names.
* :func:`condition_set` - the case service's conditions along an entry trajectory
  (:mod:`rotornet_ctrl.flight_cases`) with their loop plants.
* :func:`default_bounds` - the tuning bounds, stated.
* :func:`closed_loop_modes` - closed-loop roots named after the open-loop mode
  each one grows from.
"""

import dataclasses
import math

import numpy as np

from rotornet_ctrl import _validate as v
from rotornet_ctrl.augmentation import DEFAULT_NET_MODEL, NET_MODELS, resolve_net_model
from rotornet_ctrl.augmentation.loop import (
    LoopPlant,
    RealLoopSpec,
    closed_loop_eigenvalues,
    damping_ratio,
    open_loop_matrix,
)
from rotornet_ctrl.augmentation.tuning import TuningBounds
from rotornet_ctrl.constants import G0
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.stability import naming as _naming
from rotornet_ctrl.stability import verdict as _verdict
from rotornet_ctrl.stability.tracking import track_roots

__all__ = [
    "loop_plant",
    "real_loop",
    "ConditionSet",
    "condition_set",
    "default_bounds",
    "ClosedLoopMode",
    "ClosedLoopModes",
    "closed_loop_modes",
    "PATH_WHIRL",
    "open_loop_names",
    "rn_modes",
    "spiral_point",
    "augmented_state_space",
    "NET_MODELS",
    "DEFAULT_NET_MODEL",
    "resolve_net_model",
    "OpenLoop",
    "open_loop",
    "model_matrices",
    "plant_from_second_order",
]


def _dyn():
    from rotornet_ctrl import dynamics

    return dynamics


def _coordinate_index(names, prefix):
    hits = [i for i, n in enumerate(names) if str(n).lower().startswith(prefix)]
    if not hits:
        raise ComputationError(f"no coordinate starting with {prefix!r} among {list(names)}")
    return hits[0]


def _hub_restraint(cond):
    return (np.asarray(cond.hub_stiffness, dtype=float),
            np.asarray(cond.hub_damping, dtype=float))


# The net models and the package's default (decided once, in the package):
# rotornet_ctrl.augmentation.NET_MODELS, DEFAULT_NET_MODEL, resolve_net_model.


def model_matrices(cond, net_model=None):
    """Return the real two-plane second-order model of a condition in either net model.

    The interface the loop closes on (:func:`plant_from_second_order`): ``M q'' +
    (D + G) q' + (K + Kc) q = B u`` over coordinates plane x then plane y, ``u`` the
    two hub moments on the hub tilt relative to the payload (``gamma``), the gyro
    reading the payload attitude (``alpha``).

    Parameters
    ----------
    cond : FlightCondition
        Condition, scalar or 1-D batch (SI).
    net_model : {"rigid", "membrane"} or None
        None (default): :data:`DEFAULT_NET_MODEL`, the membrane net.
        ``"rigid"``: :func:`rotornet_ctrl.dynamics.matrices` (the 8-DOF model at the
        condition's own equilibrium); ``"membrane"``:
        :func:`rotornet_ctrl.dynamics.membrane.condition_model` (the membrane net at
        the coned membrane equilibrium: the trajectory's q and deceleration).

    Returns
    -------
    LinearMatrices
    """
    if resolve_net_model(net_model) == "rigid":
        return _dyn().matrices(cond)
    from rotornet_ctrl.dynamics import membrane

    return membrane.condition_model(cond)[0]


def plant_from_second_order(M, V, K, b, coordinates, k_hub, c_hub, net_model=None):
    """Return the loop plant of a complex second-order two-plane model (the one place).

    Any model ``M X'' + V X' + K X = b U`` (complex, X = x + i y over
    ``coordinates``, U the hub moment on the hub tilt relative to the payload)
    becomes the loop's :class:`LoopPlant`: the first-order form
    (``dynamics.model._first_order_form``) with the hub spring ``k_hub`` and damper
    ``c_hub`` split off.  The payload attitude ``A`` (the gyro's) and the hub tilt
    ``Gamma`` are found by name.

    Parameters
    ----------
    M, V, K : numpy.ndarray
        Complex mass (kg, kg m^2 ...), velocity (damping + gyroscopic) and
        displacement matrices (..., n, n) (SI).
    b : numpy.ndarray
        Complex generalised force of a unit hub moment (..., n, 1).
    coordinates : sequence of str
        Complex coordinate names, containing ``"A"`` and ``"Gamma"``.
    k_hub, c_hub : float or array_like
        The model's own hub spring (N m/rad) and damper (N m s/rad), batch shape.
    net_model : {"rigid", "membrane"} or None
        None (default): :data:`DEFAULT_NET_MODEL`, the membrane net.
        The model M, V, K come from, recorded on the plant (it names the plant's
        open-loop modes, :func:`rn_modes`).

    Returns
    -------
    LoopPlant
    """
    from rotornet_ctrl.dynamics.model import _first_order_form

    A, B = _first_order_form(M, V, K, b)
    A = np.asarray(A, dtype=complex)
    bcol = np.asarray(B, dtype=complex)[..., :, 0]
    n = A.shape[-1]
    nq = n // 2
    coords = tuple(coordinates)
    names = coords + tuple(c + "_dot" for c in coords)
    for need in ("A", "Gamma"):
        if need not in coords:
            raise ComputationError(f"no coordinate {need!r} among {coords}")
    i_att = coords.index("A")
    i_hub = coords.index("Gamma")
    k_h = np.broadcast_to(np.asarray(k_hub, dtype=float), A.shape[:-2])
    c_h = np.broadcast_to(np.asarray(c_hub, dtype=float), A.shape[:-2])
    row = np.zeros(A.shape[:-2] + (n,))
    row[..., i_hub] = k_h
    row[..., nq + i_hub] = c_h
    F0 = A + bcol[..., :, None] * row[..., None, :]
    zero_cols = [j for j in range(n) if np.all(F0[..., :, j] == 0)]
    mdiag = np.diagonal(np.asarray(M), axis1=-2, axis2=-1).real
    return LoopPlant(F0=F0, b=bcol, k_hub=k_h, c_hub=c_h, i_att=i_att, i_rate=nq + i_att,
                     i_hub=i_hub, i_hub_rate=nq + i_hub, state_names=names,
                     ignorable=tuple(zero_cols), net_model=resolve_net_model(net_model),
                     mass_diag=mdiag)


def loop_plant(cond, net_model=None):
    """Return the complex-form plant of a flight condition (batched like ``cond``).

    Parameters
    ----------
    cond : rotornet_ctrl.dynamics.FlightCondition
        Flight condition (fields scalars or arrays; the membrane model: scalar or
        1-D batch).
    net_model : {"rigid", "membrane"} or None
        None (default): :data:`DEFAULT_NET_MODEL`, the membrane net.
        Net model (:func:`model_matrices`).

    Returns
    -------
    LoopPlant
        States: the complex coordinates (rigid: X_p, A, Gamma, H; membrane: X_p, A,
        Gamma, H_1..H_N) and their rates: payload lateral position, payload
        attitude, hub tilt relative to the payload, net (tilt relative to the hub, or
        the retained n = 1 shapes).  ``b`` is the input column of the complex form
        (a unit generalised moment on Gamma); ``F0`` the state matrix with the hub
        spring and damper removed; the lateral position, on which nothing depends,
        is ignorable.
    """
    net_model = resolve_net_model(net_model)
    k_h, c_h = _hub_restraint(cond)
    if net_model == "rigid":
        dyn = _dyn()
        cm = dyn.complex_form(cond)
        return plant_from_second_order(cm.M, cm.D, cm.K, cm.b, dyn.COMPLEX_COORDINATES, k_h, c_h,
                                       "rigid")
    from rotornet_ctrl.dynamics import membrane

    lm = model_matrices(cond, net_model)
    Mc, Vc, Kc, bc, _ = membrane.complex_matrices(lm)
    return plant_from_second_order(Mc, Vc, Kc, bc, membrane.complex_coordinates(lm.coordinates),
                                   k_h, c_h, net_model)


def real_loop(cond, net_model=None):
    """Return the real python-control plant and its :class:`RealLoopSpec`.

    Parameters
    ----------
    cond : rotornet_ctrl.dynamics.FlightCondition
        One flight condition (scalar fields).
    net_model : {"rigid", "membrane"} or None
        None (default): :data:`DEFAULT_NET_MODEL`, the membrane net.
        Net model (:func:`model_matrices`).

    Returns
    -------
    (control.StateSpace, RealLoopSpec)
        States: the model's coordinates and their rates (``_dot``); inputs the hub
        moments ``dynamics.INPUTS`` (N m).
    """
    import control

    dyn = _dyn()
    if resolve_net_model(net_model) == "rigid":
        ss = dyn.state_space(cond)
    else:
        if cond.shape != ():
            raise ValueError(f"cond has batch shape {cond.shape}; one condition is required")
        lm = model_matrices(cond, net_model)
        A, B = lm.first_order()
        states = list(lm.coordinates) + [c + "_dot" for c in lm.coordinates]
        ss = control.ss(A, B, np.eye(len(states)), np.zeros((len(states), B.shape[-1])),
                        states=states, inputs=list(dyn.INPUTS), outputs=states,
                        name="rotornet_membrane")
    states = set(ss.state_labels)
    spec = RealLoopSpec(
        actuator_inputs=tuple(dyn.INPUTS), moment_per_input=1.0,
        attitude_states=("alpha_x", "alpha_y"), rate_states=("alpha_x_dot", "alpha_y_dot"),
        hub_states=("gamma_x", "gamma_y"), hub_rate_states=("gamma_x_dot", "gamma_y_dot"),
    )
    for nm in (spec.attitude_states + spec.rate_states + spec.hub_states + spec.hub_rate_states):
        if nm not in states:
            raise ComputationError(f"state {nm!r} is not among the model's states {sorted(states)}")
    return ss, spec


def augmented_state_space(cond, gains, net_model=None):
    """Return the augmented vehicle as a python-control ``StateSpace`` (for simulators).

    The model of ``cond`` (``net_model``) with the loop ``gains`` closed (for the
    series actuator the model's hub restraint is replaced by the series k_s, c_s),
    built by :func:`~rotornet_ctrl.augmentation.loop.closed_loop_system`.

    Parameters
    ----------
    cond : FlightCondition
        One flight condition.
    gains : AugmentationGains
        The loop, e.g. from :func:`~rotornet_ctrl.augmentation.gains_file.read_gains`.
    net_model : {"rigid", "membrane"} or None
        None (default): :data:`DEFAULT_NET_MODEL`, the membrane net.
        Net model (:func:`model_matrices`).

    Returns
    -------
    control.StateSpace
        Named states (the model's, less the hub tilt for the stiff actuator, plus
        gyro-lag states), inputs ``d_1``, ``d_2`` (hub-moment disturbances, N m) and
        all states as outputs.
    """
    from rotornet_ctrl.augmentation.loop import closed_loop_system

    if gains.ks is not None:
        cond = cond.replace(hub_stiffness=gains.ks, hub_damping=gains.cs)
    ss, spec = real_loop(cond, net_model)
    return closed_loop_system(ss, spec, gains)


@dataclasses.dataclass(frozen=True)
class ConditionSet:
    """Flight conditions for tuning.

    Attributes
    ----------
    plant : LoopPlant
        Batched plant, shape (n,).
    condition : FlightCondition
        The batched flight condition.
    points : numpy.ndarray
        Scheduling variable at each condition (time, s, for a trajectory).
    variable : str
        Its name with unit.
    description : str
        Where the conditions come from.
    details : tuple of dict
        Per condition: index, time (s), altitude (m), speed (m/s), the trajectory's
        and the analysed deceleration (g) (``flight_cases.case_condition_set``).
    indices : tuple of int
        Trajectory sample indices (empty for ``"default"``).
    source : rotornet_ctrl.flight_cases.CaseSource
        Case, vehicle and program.
    """

    plant: LoopPlant
    condition: object
    points: np.ndarray
    variable: str
    description: str
    details: tuple
    indices: tuple = ()
    source: object = None

    def label(self, i):
        """JSON-ready description of condition ``i``."""
        return dict(self.details[i])

    def subset(self, indices, note=""):
        """Return the conditions at ``indices`` (a new :class:`ConditionSet`)."""
        idx = [int(i) for i in indices]
        if not idx:
            raise ValueError("indices is empty; at least one condition is required")
        traj = tuple(self.indices[i] for i in idx) if self.indices else ()
        return ConditionSet(self.plant.take(np.array(idx)), self.condition.subset(idx),
                            self.points[idx], self.variable, self.description + note,
                            tuple(self.details[i] for i in idx), traj, self.source)

    def mild_only(self, max_growth=0.2):
        """Return the conditions whose hub-locked open loop grows slower than ``max_growth`` (1/s).

        Drops the violent divergence of CR-247 Section IX (Fig 37), which the report
        treats as a design constraint (cg height against hub radius), not as a task
        for the augmentation; 0.2 1/s is a time to double of 3.5 s.
        """
        v.check_positive("max_growth", max_growth, "1/s")
        w, _ = closed_loop_eigenvalues(self.plant, 0.0, 0.0)
        keep = np.flatnonzero(w.real.max(axis=-1) < max_growth)
        if keep.size == 0:
            raise ComputationError(f"every condition grows faster than {max_growth} 1/s")
        return self.subset(keep, f"; only the {keep.size} with hub-locked growth < "
                                 f"{max_growth:g} 1/s (the divergence excluded)")


def condition_set(case, n_points=None, start_g=1.0, end_fraction=0.5, program=None,
                  net_tilt="rigid", net_model=None, **vehicle_changes):
    """Flight conditions along a case's trajectory as loop plants (or the single default).

    The conditions are the case service's
    (:func:`rotornet_ctrl.flight_cases.case_condition_set`: the case's vehicle and
    program), with their loop plants.

    Parameters
    ----------
    case : str
        Entry case (name or TOML path), or ``"default"``.
    n_points : int, optional
        Number of conditions, evenly spaced in time over
        :func:`rotornet_ctrl.flight_cases.trajectory_window`.
    start_g, end_fraction : float
        Window limits (g, fraction of the peak).
    program : str, optional
        Program kind; default the case's own.
    net_tilt : {"rigid", "flap"}
        Net-tilt kinematics.
    net_model : {"rigid", "membrane"} or None
        None (default): :data:`DEFAULT_NET_MODEL`, the membrane net.
        Net model of the plants (:func:`loop_plant`); the membrane model analyses
        each condition at the membrane equilibrium (the trajectory's q and
        deceleration, not the rigid cone's), and ``details``' ``deceleration_g`` and
        ``dynamic_pressure_Pa`` are that equilibrium's.
    **vehicle_changes
        Vehicle fields (SI) set on the case's vehicle (``cg_height`` m ...).

    Returns
    -------
    ConditionSet
    """
    from rotornet_ctrl import flight_cases

    net_model = resolve_net_model(net_model)
    cc = flight_cases.case_condition_set(case, n_points, start_g, end_fraction, program=program,
                                         net_tilt=net_tilt, **vehicle_changes)
    desc = cc.description + ("" if net_model == "rigid" else f"; {net_model} net model")
    details = cc.details
    if net_model == "membrane":
        # what the membrane model analyses: its own equilibrium's q and deceleration,
        # not the rigid cone's the case service states
        from rotornet_ctrl.dynamics import membrane

        q, a = membrane.condition_steady_state(cc.condition)
        details = tuple({**d, "dynamic_pressure_Pa": float(qi), "deceleration_g": float(ai) / G0}
                        for d, qi, ai in zip(details, np.atleast_1d(q), np.atleast_1d(a),
                                             strict=True))
    return ConditionSet(loop_plant(cc.condition, net_model), cc.condition, cc.points,
                        cc.variable, desc, details, cc.indices, cc.source)


def default_bounds(cond, gain_max=None, moment_authority=None, gyro_lag=0.0, servo_lag=0.0):
    """Return the stated tuning bounds for a vehicle.

    |A| <= 3 rad/rad by default: a hub tilted three times the attitude error is
    already a large relative motion for a small-angle linear model (and the
    report's "relative motion between rotor disk and payload is small" for the
    spiral).  k_s and c_s span two decades either side of the vehicle's own hub
    spring and damper (the largest-batch value).  No moment-authority limit unless
    given.

    Parameters
    ----------
    cond : FlightCondition
        Flight condition(s).
    gain_max : float, optional
        Largest |A| (rad/rad).
    moment_authority : float, optional
        Largest |A| k_s (N m/rad).
    gyro_lag : float
        Gyro lag (s).
    servo_lag : float
        Actuator servo lag (s) of the loop tuned (``loop.lag_chain``).

    Returns
    -------
    TuningBounds
    """
    k_h, c_h = _hub_restraint(cond)
    k_ref = float(np.max(k_h))
    c_ref = float(np.max(c_h))
    if not (k_ref > 0 and c_ref > 0):
        raise ComputationError("the vehicle has no hub spring/damper to scale the k_s/c_s bounds")
    return TuningBounds.around(k_ref, c_ref, gain_max=3.0 if gain_max is None else gain_max,
                               decades=2.0,
                               moment_authority=math.inf if moment_authority is None else moment_authority,
                               gyro_lag=gyro_lag, servo_lag=servo_lag)


def rn_modes(cond, net_model=None, plant=None):
    """Return the named open-loop modes of a flight condition in either net model.

    Rigid: the stability analysis's (:func:`rotornet_ctrl.stability.rotornet.analyse`).
    Membrane: the roots of the membrane plant with its own hub restraint, their
    shapes over its complex coordinates and the one mode namer
    (:func:`rotornet_ctrl.stability.naming.name_modes`; families: X_p translation,
    A attitude, Gamma hub, the net shapes H_k net; the path root at the membrane
    equilibrium's ``-a_d / u``).  The namer has one net label ("net flapping
    progressive"); the other net-dominated roots of the retained shapes are named
    ``"net shape k <whirl>"`` in order of frequency.

    Parameters
    ----------
    cond : FlightCondition
        One flight condition.
    net_model : {"rigid", "membrane"} or None
        None (default): :data:`DEFAULT_NET_MODEL`, the membrane net.
        Net model.
    plant : LoopPlant, optional
        The membrane plant of ``cond`` (built if absent).

    Returns
    -------
    tuple of rotornet_ctrl.stability.modes.Mode
    """
    from rotornet_ctrl.stability import rotornet as rn

    if resolve_net_model(net_model) == "rigid":
        return rn.analyse(cond).modes
    from rotornet_ctrl.dynamics import membrane
    from rotornet_ctrl.stability import modes as _modes

    if cond.shape != ():
        raise ValueError(f"cond has batch shape {cond.shape}; one condition is required")
    if plant is None:
        plant = loop_plant(cond, net_model)
    w, vec = _modes.eigen(open_loop_matrix(plant))
    nq = plant.n // 2
    coords = plant.state_names[:nq]
    omega = float(cond.spin_rate)
    recs = _modes.modes_from_eigen(w, vec, coords, omega=omega, mass_diag=plant.mass_diag,
                                   complex_form=True)
    fam = {"translation": [c for c in coords if c == "X_p"],
           "attitude": [c for c in coords if c == "A"],
           "hub": [c for c in coords if c == "Gamma"],
           "net": [c for c in coords if c.startswith("H")]}
    _, _, a_d = membrane.condition_model(cond)
    named = _naming.name_modes(recs, fam, omega, path_root=-float(a_d) / float(cond.speed))
    order = {n: i for i, n in enumerate(_naming.MODE_NAMES)}
    left = sorted((i for i, m in enumerate(named) if m.name not in order),
                  key=lambda i: named[i].frequency_rad_s)
    for k, i in enumerate(left):
        named[i] = dataclasses.replace(named[i], name=f"net shape {k + 1} {named[i].whirl}")
    named.sort(key=lambda m: (order.get(m.name, len(order)), m.frequency_rad_s))
    return tuple(named)


@dataclasses.dataclass(frozen=True)
class OpenLoop:
    """The open loop of one condition (the plant on its own hub spring and damper).

    Attributes
    ----------
    eigenvalues_complex_form : numpy.ndarray
        Complex-form roots (1/s), sorted.
    verdict : rotornet_ctrl.stability.verdict.Verdict
        From the roots (the ignorable lateral position's zero left out).
    """

    eigenvalues_complex_form: np.ndarray
    verdict: object

    @property
    def stable(self):
        """The verdict's ``stable``."""
        return self.verdict.stable


def open_loop(cond, net_model=None):
    """Return the open loop of one flight condition in either net model (:class:`OpenLoop`).

    Rigid: :func:`rotornet_ctrl.stability.rotornet.analyse` (its verdict); membrane:
    the roots of :func:`~rotornet_ctrl.augmentation.loop.open_loop_matrix` of the
    membrane plant (``stability.verdict.verdict_of_matrix``).
    """
    if resolve_net_model(net_model) == "rigid":
        from rotornet_ctrl.stability import rotornet as rn

        res = rn.analyse(cond)
        return OpenLoop(np.asarray(res.eigenvalues_complex_form), res.verdict)
    w, ver = _verdict.verdict_of_matrix(open_loop_matrix(loop_plant(cond, net_model)))
    return OpenLoop(np.sort_complex(w), ver)


def open_loop_names(cond, plant, ks=None, cs=None, gyro_lag=0.0, servo_lag=0.0):
    """Names of the zero-gain loop's roots, after the stability analysis's modes.

    The zero-gain loop is the plant with the hub locked to the payload (stiff
    actuator) or on the series spring/damper (series actuator); its roots lie near
    the plant's own named modes (:func:`rotornet_ctrl.stability.rotornet.analyse`,
    hub on its own spring), and each takes the name of the mode it is assigned to
    by relative root distance (``scipy.optimize.linear_sum_assignment``).  The
    neutral lateral-position root is not a state here (ignorable); the hub modes
    vanish with the stiff actuator.  A gyro-lag root keeps the name
    ``"gyro lag"``.

    Parameters
    ----------
    cond : FlightCondition
        One flight condition.
    plant : LoopPlant
        Its loop plant (:func:`loop_plant`).
    ks, cs : float or None
        Series compliance (N m/rad, N m s/rad), None for the stiff actuator.
    gyro_lag : float
        Gyro lag (s).
    servo_lag : float
        Servo lag (s): its root is named "servo lag".

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, tuple of str)
        Zero-gain roots (1/s), their eigenvectors, their names.
    """
    from scipy.optimize import linear_sum_assignment

    ref = [m for m in rn_modes(cond, plant.net_model, plant) if m.name != _naming.NEUTRAL]
    w0, v0, _ = closed_loop_eigenvalues(plant, 0.0, 0.0, ks, cs, gyro_lag, vectors=True,
                                        servo_lag=servo_lag)
    zr = np.array([m.eigenvalue for m in ref])
    scale = np.maximum(np.abs(zr), 1e-3)
    names = [""] * len(w0)
    free = list(range(len(w0)))
    if gyro_lag > 0:
        # the lag's own root, near -1/tau (exactly there at zero gain, where the
        # gyro state is driven by the plant but feeds nothing back)
        j = int(np.argmin(np.abs(w0 + 1.0 / gyro_lag)))
        names[j] = "gyro lag"
        free.remove(j)
    if servo_lag > 0:
        # the servo's own root, exactly -1/tau_s at zero gain (loop.lag_chain)
        j = min(free, key=lambda k: abs(w0[k] + 1.0 / servo_lag))
        names[j] = "servo lag"
        free.remove(j)
    cost = np.abs(w0[free][:, None] - zr[None, :]) / scale[None, :]
    rows, cols = linear_sum_assignment(cost)
    for r_, c_ in zip(rows, cols, strict=True):
        names[free[r_]] = ref[c_].name
    if "" in names:
        raise ComputationError("more zero-gain roots than named modes: the naming failed")
    return w0, v0, tuple(names)


@dataclasses.dataclass(frozen=True)
class ClosedLoopMode:
    """One closed-loop root.

    Attributes
    ----------
    name : str
        The open-loop mode it grows from as |A| rises from 0 at the given phase.
    eigenvalue : complex
        Complex-form root (1/s); Im > 0 whirls with the spin.
    growth_rate_per_s : float
        Re (1/s).
    frequency_rad_s : float
        Im (rad/s, signed).
    frequency_per_rev : float
        Im / spin rate (cycles/rev, signed).
    damping_ratio : float
        -Re/|s|.
    """

    name: str
    eigenvalue: complex
    growth_rate_per_s: float
    frequency_rad_s: float
    frequency_per_rev: float
    damping_ratio: float

    def as_dict(self):
        """JSON-ready dict."""
        return {"name": self.name, "growth_rate_per_s": self.growth_rate_per_s,
                "frequency_rad_s": self.frequency_rad_s,
                "frequency_per_rev": self.frequency_per_rev, "damping_ratio": self.damping_ratio}


@dataclasses.dataclass(frozen=True)
class ClosedLoopModes:
    """Closed-loop modes of one flight condition.

    Attributes
    ----------
    modes : tuple of ClosedLoopMode
    eigenvalues : numpy.ndarray
        Complex-form roots (1/s).
    stable : bool
    worst_damping_ratio : float
    max_growth_rate : float
        (1/s)
    open_loop_max_growth_rate : float
        Of the plant's own open loop (hub on its own spring) (1/s), its ignorable
        lateral-position zero left out.
    verdict : rotornet_ctrl.stability.verdict.Verdict
        The verdict of ``eigenvalues`` (``stable`` is ``verdict.stable``).
    """

    modes: tuple
    eigenvalues: np.ndarray
    stable: bool
    worst_damping_ratio: float
    max_growth_rate: float
    open_loop_max_growth_rate: float
    verdict: object

    @property
    def unstable(self):
        """The modes whose roots the verdict finds growing, fastest first."""
        return tuple(self.modes[i] for i in self.verdict.unstable)


#: Closed-loop name of a root that starts at the path artefact (open loop) and is
#: oscillating at the loop's gain.
PATH_WHIRL = "whirl from the path root"


def closed_loop_modes(cond, gains, n_track=60, net_model=None):
    """Closed-loop modes with the loop ``gains``, each named by its open-loop origin.

    Parameters
    ----------
    cond : FlightCondition
        One flight condition.
    gains : AugmentationGains
        The loop.
    n_track : int
        Gain steps from 0 to |A| used to follow each root.
    net_model : {"rigid", "membrane"} or None
        None (default): :data:`DEFAULT_NET_MODEL`, the membrane net.
        Net model of the plant (:func:`loop_plant`).

    Returns
    -------
    ClosedLoopModes
    """
    plant = loop_plant(cond, net_model)
    g = gains
    w0, _, names = open_loop_names(cond, plant, g.ks, g.cs, g.gyro_lag, g.servo_lag)
    steps = np.linspace(0.0, g.gain, max(int(n_track), 2))
    w, vec, _ = closed_loop_eigenvalues(plant, steps, g.phase, g.ks, g.cs, g.gyro_lag, vectors=True,
                                        servo_lag=g.servo_lag)
    tracked, _ = track_roots(w, vec)
    # tracked[0] and w0 are the same matrix's roots; match them up
    order = [int(np.argmin(np.abs(tracked[0] - z))) for z in w0]
    if len(set(order)) != len(order):
        raise ComputationError("could not match the zero-gain roots to the tracked branches")
    final = tracked[-1, order]
    omega = float(np.asarray(cond.spin_rate))
    zeta = damping_ratio(final)
    # A root grown from the path artefact that the loop has turned into a whirl is no
    # longer the artefact (a real relaxation): say so in its name (the verdict never
    # reads names, stability.verdict).
    names = [PATH_WHIRL if nm == _naming.PATH and not _naming.non_oscillating(z) else nm
             for nm, z in zip(names, final, strict=True)]
    modes = tuple(ClosedLoopMode(nm, complex(z), float(z.real), float(z.imag),
                                 float(z.imag / omega), float(zt))
                  for nm, z, zt in zip(names, final, zeta, strict=True))
    # the one verdict (stability.verdict): the closed loop's complex form has no
    # ignorable state (the lateral position is dropped), so every root counts
    cl_verdict = _verdict.verdict(final, 0)
    _, ol_verdict = _verdict.verdict_of_matrix(open_loop_matrix(plant))
    return ClosedLoopModes(modes, final, cl_verdict.stable, float(zeta.min()),
                           cl_verdict.max_growth_rate_per_s, ol_verdict.max_growth_rate_per_s,
                           cl_verdict)


def spiral_point(cset, slow_fraction=0.1):
    """Return the condition of a set where the vehicle is unstable through the spiral alone.

    CR-247 Section IX: besides the violent divergence at high coning, a "mild
    spiral instability" - a slowly diverging whirl of the whole vehicle.  Here a
    condition qualifies when its only root with a positive real part (hub locked to
    the payload, i.e. the stiff actuator at zero gain) is a slow whirl: |s| below
    ``slow_fraction`` of the spin rate and oscillatory (not
    :func:`rotornet_ctrl.stability.naming.non_oscillating`, which excludes the
    near-real root of the divergence) and mild, growing slower than
    :func:`rotornet_ctrl.stability.naming.divergence_threshold` (the coalesced pair
    past the boundary can keep |Im| > |Re| / 2 at high coning: at b/R = 0.15 the
    cr247-fig17 entry at 30.4 deg has its single growing root at +2.91 + 1.93i 1/s,
    the violent divergence, not a spiral); of those, the one with the
    largest spiral growth rate is returned.

    Parameters
    ----------
    cset : ConditionSet
        Flight conditions (e.g. :func:`condition_set`).
    slow_fraction : float
        Largest |s| / spin rate of the spiral root.

    Returns
    -------
    (int, int)
        Condition index in the set and the spiral's index among the zero-gain roots
        of :func:`~rotornet_ctrl.augmentation.loop.closed_loop_eigenvalues` there.

    Raises
    ------
    ComputationError
        If no condition of the set has a spiral-only instability.
    """
    v.check_range("slow_fraction", slow_fraction, 0.0, 1.0, lo_open=True)
    w, _ = closed_loop_eigenvalues(cset.plant, 0.0, 0.0)
    omega = np.broadcast_to(np.asarray(cset.condition.spin_rate, dtype=float), w.shape[:-1])
    best = None
    for i in range(w.shape[0]):
        unstable = np.flatnonzero(w[i].real > 0)
        z = w[i, unstable[0]] if unstable.size == 1 else 0j
        if (unstable.size == 1 and abs(z) < slow_fraction * omega[i]
                and not _naming.non_oscillating(z)
                and z.real < _naming.divergence_threshold(omega[i])):
            j = int(unstable[0])
            if best is None or w[i, j].real > w[best[0], best[1]].real:
                best = (i, j)
    if best is None:
        # say what the hub-locked vehicle does instead (the largest growth over the set)
        i, j = np.unravel_index(np.argmax(w.real), w.shape)
        raise ComputationError(
            "no condition of the set is unstable through a slow (spiral) root alone; the "
            f"fastest-growing hub-locked root is {w[i, j].real:.4g}{w[i, j].imag:+.4g}i 1/s "
            f"(|s| = {abs(w[i, j]) / omega[i]:.3g} of the spin) at condition {int(i)}"
            + ("" if cset.plant.net_model == "rigid" else
               f" ({cset.plant.net_model} net model)"))
    return best
