"""Tuning the gyro/actuator loop over a set of flight conditions, and gain schedules.

:func:`tune` chooses |A|, phi and (for the series actuator) k_s, c_s to maximise the
worst damping ratio over every mode of every flight condition of a set (or, with
``objective="real_part"``, to minimise the largest real part), within stated bounds
(:class:`TuningBounds`): the gain |A|, the series spring and damper ranges, and the
actuator's moment authority per unit gyro error, |A| k_s (N m/rad).  The search is
global then local: a coarse grid over the bounds (vectorised eigen-solves of every
grid point at every condition), then Nelder-Mead (``scipy.optimize.minimize``, with
bounds) from the best grid point.  Nelder-Mead keeps its best vertex, and the
starting point is a vertex, so the tuned worst case is never below the grid's best.

Roots counted: every closed-loop root except the exact zeros of ignorable states
(the free lateral position).  The flight-path root of the model (real, near
-N g / u, an artefact of holding the speed fixed) is kept: it is real and stable,
so it never sets the worst damping ratio (1 for a stable real root), but with
``objective="real_part"`` it bounds what can be reached at about -N g / u.

:func:`tune_schedule` tunes at several scheduling points and interpolates;
:func:`compare_schedule` sets a schedule against one fixed gain set.
"""

import dataclasses
import math

import numpy as np
from scipy.optimize import minimize

from rotornet_ctrl import _validate as v
from rotornet_ctrl.augmentation.loop import (
    ACTUATORS,
    AugmentationGains,
    closed_loop_eigenvalues,
    damping_ratio,
)
from rotornet_ctrl.augmentation.maps import LoopMargins, loop_margins
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.stability import verdict as _verdict

__all__ = [
    "OBJECTIVES",
    "TuningBounds",
    "TuneResult",
    "GainSchedule",
    "ScheduleComparison",
    "evaluate",
    "tune",
    "tune_schedule",
    "compare_schedule",
]

#: Objectives of :func:`tune`.
OBJECTIVES = ("damping", "real_part")


@dataclasses.dataclass(frozen=True)
class TuningBounds:
    """Bounds of the tuning search.

    Attributes
    ----------
    gain_max : float
        Largest |A| (rad of hub tilt per rad of gyro error).
    ks_range : tuple of float
        (min, max) series spring (N m/rad), both > 0.
    cs_range : tuple of float
        (min, max) series damper (N m s/rad), both > 0 (searched in log).
    moment_authority : float
        Largest actuator moment per unit gyro error, |A| k_s (N m/rad); ``inf``
        for none.
    gyro_lag : float
        Gyro lag time constant (s), fixed during tuning.
    """

    gain_max: float
    ks_range: tuple
    cs_range: tuple
    moment_authority: float = math.inf
    gyro_lag: float = 0.0

    def __post_init__(self):
        v.check_positive("gain_max", self.gain_max, "rad/rad")
        for name, rng, unit in (("ks_range", self.ks_range, "N m/rad"),
                                ("cs_range", self.cs_range, "N m s/rad")):
            if len(rng) != 2:
                raise ValueError(f"{name} = {rng!r} must be (min, max) in {unit}")
            v.check_positive(name, rng, unit)
            if not rng[0] < rng[1]:
                raise ValueError(f"{name} = {rng!r}: min must be below max ({unit})")
        if not self.moment_authority > 0:
            raise ValueError(f"moment_authority = {self.moment_authority!r} N m/rad must be > 0")
        v.check_nonnegative("gyro_lag", self.gyro_lag, "s")

    @classmethod
    def around(cls, k_ref, c_ref, gain_max=5.0, decades=2.0, moment_authority=math.inf,
               gyro_lag=0.0):
        """Bounds spanning ``decades`` either side of a reference spring and damper.

        Parameters
        ----------
        k_ref : float
            Reference spring (N m/rad), e.g. the vehicle's hub spring.
        c_ref : float
            Reference damper (N m s/rad).
        gain_max : float
            Largest |A| (rad/rad).
        decades : float
            Half-width of the k_s and c_s ranges (decades).
        moment_authority : float
            |A| k_s limit (N m/rad).
        gyro_lag : float
            Gyro lag (s).
        """
        k_ref = v.check_positive("k_ref", k_ref, "N m/rad")
        c_ref = v.check_positive("c_ref", c_ref, "N m s/rad")
        f = 10.0 ** v.check_positive("decades", decades)
        return cls(gain_max, (k_ref / f, k_ref * f), (c_ref / f, c_ref * f), moment_authority,
                   gyro_lag)


def evaluate(plant, gains):
    """Worst damping ratio and largest real part of each condition of a batch.

    Parameters
    ----------
    plant : LoopPlant
        Plants (batch shape (n_cond,) or ()).
    gains : AugmentationGains
        Loop gains.

    Returns
    -------
    zeta : numpy.ndarray
        Smallest damping ratio at each condition.
    growth : numpy.ndarray
        Largest real part at each condition (1/s).
    """
    w, _ = closed_loop_eigenvalues(plant, gains.gain, gains.phase, gains.ks, gains.cs,
                                   gains.gyro_lag)
    # the one verdict's growth measure (stability.verdict): the closed loop's complex
    # form has no ignorable state, so every root counts
    return damping_ratio(w).min(axis=-1), _verdict.max_growth_rate(w, 0)


@dataclasses.dataclass(frozen=True)
class TuneResult:
    """Result of :func:`tune`.

    Attributes
    ----------
    gains : AugmentationGains
        The tuned gains.
    worst_damping_ratio : float
        Smallest damping ratio over all modes and conditions with ``gains``.
    worst_condition : int
        Index of the condition where it occurs.
    damping_ratio : numpy.ndarray
        Smallest damping ratio at each condition.
    growth_rate : numpy.ndarray
        Largest real part at each condition (1/s).
    all_stable : bool
        Every condition's roots in the open left half plane.
    coarse_gains : AugmentationGains
        Best point of the coarse grid.
    coarse_worst_damping_ratio : float
        Its worst damping ratio.
    margins : LoopMargins or None
        Margins of the tuned loop (None if it is not stable everywhere).
    objective : str
        ``"damping"`` or ``"real_part"``.
    bounds : TuningBounds
        The bounds used.
    n_evaluations : int
        Objective evaluations of the local search.
    score : float
        The maximised (robust) score: worst damping ratio (or minus the largest
        real part, 1/s) over conditions and the gain/phase perturbations.
    coarse_score : float
        The same at the best coarse-grid point (``score >= coarse_score``).
    gain_tolerance, phase_tolerance : float
        Robustness asked for (factor; rad).
    """

    gains: AugmentationGains
    worst_damping_ratio: float
    worst_condition: int
    damping_ratio: np.ndarray
    growth_rate: np.ndarray
    all_stable: bool
    coarse_gains: AugmentationGains
    coarse_worst_damping_ratio: float
    margins: LoopMargins | None
    objective: str
    bounds: TuningBounds
    n_evaluations: int
    score: float
    coarse_score: float
    gain_tolerance: float
    phase_tolerance: float


def _score(w, objective):
    """Score to maximise over the last axis (roots) then the conditions axis."""
    if objective == "damping":
        return damping_ratio(w).min(axis=-1)
    return -w.real.max(axis=-1)


def tune(plant, bounds, actuator="series", objective="damping", coarse=(9, 16, 7, 7),
         maxiter=400, gain_tolerance=1.0, phase_tolerance=0.0):
    """Tune the loop for the worst case over a set of flight conditions.

    Parameters
    ----------
    plant : LoopPlant
        Plants, batch shape (n_cond,) (or () for one condition).
    bounds : TuningBounds
        Search bounds (gain, k_s, c_s, moment authority, gyro lag).
    actuator : {"series", "stiff"}
        Series compliance (tunes |A|, phi, k_s, c_s) or stiff actuator (|A|, phi).
    objective : {"damping", "real_part"}
        Maximise the worst damping ratio, or minimise the largest real part (1/s).
    coarse : tuple of int
        Grid sizes (|A|, phi, k_s, c_s) of the global start; the last two are
        ignored for the stiff actuator.  |A| from gain_max/(n-1) up (0 excluded:
        the open loop needs no tuning), phi over a full turn, k_s and c_s
        log-spaced over their ranges.
    maxiter : int
        Nelder-Mead iteration limit.
    gain_tolerance : float
        Robustness in gain (>= 1): each design is scored at the worst of |A|,
        |A| x gain_tolerance and |A| / gain_tolerance, so the tuned loop keeps at
        least that gain margin.  1 for none.
    phase_tolerance : float
        Robustness in phase (rad, >= 0): scored also at phi +- phase_tolerance.

    Returns
    -------
    TuneResult
        ``worst_damping_ratio`` and the per-condition arrays are those of the
        nominal design; the robust score is what was maximised.

    Raises
    ------
    ComputationError
        If no point of the search is finite.
    """
    v.check_choice("actuator", actuator, ACTUATORS)
    v.check_choice("objective", objective, OBJECTIVES)
    if len(plant.batch_shape) > 1:
        raise ValueError(f"plant batch shape {plant.batch_shape}: a 1-D set of conditions is required")
    nb = len(plant.batch_shape)
    series = actuator == "series"
    nG, nP, nK, nC = (int(x) for x in coarse)
    if min(nG, nP) < 2 or (series and min(nK, nC) < 2):
        raise ValueError(f"coarse = {coarse!r}: every grid size must be >= 2")
    tau = bounds.gyro_lag
    gtol = float(v.check_range("gain_tolerance", gain_tolerance, 1.0, 100.0))
    ptol = float(v.check_range("phase_tolerance", phase_tolerance, 0.0, math.pi / 2, "rad"))
    # (gain factor, phase offset) of the robust score: nominal first
    perturb = [(1.0, 0.0)]
    if gtol > 1.0:
        perturb += [(gtol, 0.0), (1.0 / gtol, 0.0)]
    if ptol > 0.0:
        perturb += [(1.0, ptol), (1.0, -ptol)]
    gf = np.array([p_[0] for p_ in perturb])
    po = np.array([p_[1] for p_ in perturb])
    g = np.linspace(bounds.gain_max / nG, bounds.gain_max, nG)
    p = np.linspace(-math.pi, math.pi, nP, endpoint=False)
    if series:
        k = np.geomspace(*bounds.ks_range, nK)
        c = np.geomspace(*bounds.cs_range, nC)
        G, P, K, C = np.meshgrid(g, p, k, c, indexing="ij")
    else:
        G, P = np.meshgrid(g, p, indexing="ij")
        K = C = None
    grid_shape = G.shape

    exp = (...,) + (None,) * (nb + 1)

    def batch_eval(Gv, Pv, Kv, Cv):
        # axes: grid..., perturbation, conditions...
        kv = None if Kv is None else Kv[exp]
        cv = None if Cv is None else Cv[exp]
        gp = Gv[exp] * gf.reshape((-1,) + (1,) * nb)
        pp = Pv[exp] + po.reshape((-1,) + (1,) * nb)
        w, _ = closed_loop_eigenvalues(plant, gp, pp, kv, cv, tau)
        s = _score(w, objective)
        return s.reshape(s.shape[: Gv.ndim] + (-1,)).min(axis=-1)

    scores = batch_eval(G, P, K, C)
    if series and math.isfinite(bounds.moment_authority):
        scores = np.where(G * K <= bounds.moment_authority, scores, -np.inf)
    if not np.any(np.isfinite(scores)):
        raise ComputationError("no coarse grid point satisfies the bounds")
    i0 = np.unravel_index(np.argmax(scores), grid_shape)
    x0 = [G[i0], P[i0]] + ([math.log(K[i0]), math.log(C[i0])] if series else [])

    lo = [0.0, -2.0 * math.pi] + ([math.log(bounds.ks_range[0]), math.log(bounds.cs_range[0])]
                                  if series else [])
    hi = [bounds.gain_max, 2.0 * math.pi] + ([math.log(bounds.ks_range[1]),
                                              math.log(bounds.cs_range[1])] if series else [])

    def unpack(x):
        if series:
            return x[0], x[1], math.exp(x[2]), math.exp(x[3])
        return x[0], x[1], None, None

    n_eval = [0]

    def f(x):
        n_eval[0] += 1
        a, ph, ks, cs = unpack(x)
        if a < 0 or a > bounds.gain_max:
            return 1e6
        if a * gtol > 1e6:
            return 1e6
        gp = (a * gf).reshape((-1,) + (1,) * nb)
        pp = (ph + po).reshape((-1,) + (1,) * nb)
        w, _ = closed_loop_eigenvalues(plant, gp, pp, ks, cs, tau)
        val = float(np.min(_score(w, objective)))
        if series and a * ks > bounds.moment_authority:
            val -= 10.0 * (a * ks / bounds.moment_authority - 1.0) + 1.0
        return -val

    f0 = f(np.array(x0))
    steps = np.array([0.1 * bounds.gain_max, math.radians(15.0)] + ([0.5, 0.5] if series else []))
    simplex = [np.array(x0)]
    for j in range(len(x0)):
        xj = np.array(x0, dtype=float)
        xj[j] += steps[j] if xj[j] + steps[j] <= hi[j] else -steps[j]
        simplex.append(xj)
    res = minimize(f, x0, method="Nelder-Mead", bounds=list(zip(lo, hi, strict=True)),
                   options=dict(initial_simplex=np.array(simplex), maxiter=maxiter,
                                xatol=1e-4, fatol=1e-6))
    x = res.x if res.fun <= f0 else np.array(x0)
    score = -float(min(res.fun, f0))
    coarse_score = -float(f0)
    a, ph, ks, cs = unpack(x)
    ph = math.remainder(ph, 2.0 * math.pi)
    gains = AugmentationGains(float(a), float(ph), ks, cs, tau)
    a0, p0, k0, c0 = unpack(np.array(x0))
    coarse_gains = AugmentationGains(float(a0), float(math.remainder(p0, 2 * math.pi)), k0, c0, tau)
    zeta, growth = evaluate(plant, gains)
    zeta = np.atleast_1d(zeta)
    growth = np.atleast_1d(growth)
    worst = int(np.argmin(zeta)) if objective == "damping" else int(np.argmax(growth))
    all_stable = bool(np.all(growth < 0))  # verdict: max_growth_rate < 0 everywhere
    margins = None
    if all_stable and gains.gain > 0:
        margins = loop_margins(plant, gains.gain, gains.phase, gains.ks, gains.cs, tau)
    return TuneResult(
        gains=gains, worst_damping_ratio=float(zeta.min()), worst_condition=worst,
        damping_ratio=zeta, growth_rate=growth, all_stable=all_stable,
        coarse_gains=coarse_gains, coarse_worst_damping_ratio=float(
            np.min(evaluate(plant, coarse_gains)[0])),
        margins=margins, objective=objective, bounds=bounds, n_evaluations=n_eval[0],
        score=score, coarse_score=coarse_score, gain_tolerance=gtol, phase_tolerance=ptol,
    )


@dataclasses.dataclass(frozen=True)
class GainSchedule:
    """Gains tuned at scheduling points, interpolated between them.

    Attributes
    ----------
    variable : str
        Name and unit of the scheduling variable (e.g. ``"time_s"``).
    points : numpy.ndarray
        Increasing scheduling-variable values of the nodes.
    gains : tuple of AugmentationGains
        Tuned gains at each node (all the same actuator model and gyro lag).

    Notes
    -----
    Interpolation (clamped outside the nodes is not done: a value outside raises):
    |A| linear, phi linear after unwrapping, k_s and c_s linear in their logarithm
    (they are tuned in log space).
    """

    variable: str
    points: np.ndarray
    gains: tuple

    def __post_init__(self):
        pts = np.asarray(self.points, dtype=float)
        if pts.ndim != 1 or pts.size != len(self.gains) or pts.size < 1:
            raise ValueError("points and gains must be 1-D and of the same length")
        if np.any(np.diff(pts) <= 0):
            raise ValueError("schedule points must increase")
        if len({g.actuator for g in self.gains}) != 1:
            raise ValueError("every scheduled gain set must use the same actuator model")
        object.__setattr__(self, "points", pts)

    def at(self, x):
        """Interpolated :class:`AugmentationGains` at scheduling value ``x``."""
        x = v.check_range(self.variable, x, float(self.points[0]), float(self.points[-1]))
        gs = self.gains
        a = np.interp(x, self.points, [g.gain for g in gs])
        ph = np.interp(x, self.points, np.unwrap([g.phase for g in gs]))
        if gs[0].ks is None:
            ks = cs = None
        else:
            ks = float(np.exp(np.interp(x, self.points, np.log([g.ks for g in gs]))))
            cs = float(np.exp(np.interp(x, self.points, np.log([max(g.cs, 1e-300) for g in gs]))))
        return AugmentationGains(float(a), float(math.remainder(ph, 2 * math.pi)), ks, cs,
                                 gs[0].gyro_lag)


def tune_schedule(plant, points, node_indices, bounds, variable="time_s", **tune_kwargs):
    """Tune at several conditions of a set and build a :class:`GainSchedule`.

    Parameters
    ----------
    plant : LoopPlant
        Plants, batch shape (n_cond,).
    points : array_like
        Scheduling-variable value of each condition, increasing, shape (n_cond,).
    node_indices : sequence of int
        Conditions at which gains are tuned (each tuned for its neighbourhood: the
        conditions between the neighbouring nodes).
    bounds : TuningBounds
        Search bounds.
    variable : str
        Name (with unit) of the scheduling variable.
    **tune_kwargs
        Passed to :func:`tune`.

    Returns
    -------
    GainSchedule
    """
    pts = np.asarray(points, dtype=float)
    n = plant.batch_shape[0] if plant.batch_shape else 0
    if pts.shape != (n,):
        raise ValueError(f"points has shape {pts.shape}; ({n},) is required, one per condition")
    nodes = sorted(set(int(i) for i in node_indices))
    if not nodes or nodes[0] < 0 or nodes[-1] >= n:
        raise ValueError(f"node_indices = {list(node_indices)!r} must lie in 0..{n - 1}")
    gains = []
    for j, i in enumerate(nodes):
        lo = nodes[j - 1] if j > 0 else i
        hi = nodes[j + 1] if j + 1 < len(nodes) else i
        idx = np.arange(lo, hi + 1)
        gains.append(tune(plant.take(idx), bounds, **tune_kwargs).gains)
    return GainSchedule(variable, pts[nodes], tuple(gains))


@dataclasses.dataclass(frozen=True)
class ScheduleComparison:
    """A gain schedule against one fixed gain set over the same conditions.

    Attributes
    ----------
    points : numpy.ndarray
        Scheduling-variable values of the conditions.
    scheduled_damping_ratio, fixed_damping_ratio : numpy.ndarray
        Worst damping ratio at each condition.
    scheduled_growth_rate, fixed_growth_rate : numpy.ndarray
        Largest real part at each condition (1/s).
    """

    points: np.ndarray
    scheduled_damping_ratio: np.ndarray
    fixed_damping_ratio: np.ndarray
    scheduled_growth_rate: np.ndarray
    fixed_growth_rate: np.ndarray


def compare_schedule(plant, points, schedule, fixed):
    """Evaluate a :class:`GainSchedule` and a fixed gain set at each condition."""
    pts = np.asarray(points, dtype=float)
    zs, gs = [], []
    for i, x in enumerate(pts):
        z, gr = evaluate(plant.take(i), schedule.at(x))
        zs.append(float(z))
        gs.append(float(gr))
    zf, gf = evaluate(plant, fixed)
    return ScheduleComparison(pts, np.array(zs), np.atleast_1d(zf), np.array(gs),
                              np.atleast_1d(gf))
