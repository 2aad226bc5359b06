"""Tuning that holds: design along an entry, the dense check, disk margins, the answer.

:func:`design_for_entry` tunes the fixed gain set and a schedule over samples of a
case's entry window at the nominal cg height and at dispersed ones (one multi-model
minimax problem), the schedule warm-started from the fixed optimum.  The design is
then checked on a dense grid of the same window (:func:`dense_check`: at least five
times the samples, at every cg height, the one verdict
(:mod:`rotornet_ctrl.stability.verdict`) at each condition and the two-axis disk
margin at the actuator).  The dense grid's local minima where the schedule does
worse than on its samples are added to the samples and both are re-tuned (an
exchange method for the semi-infinite problem "every condition of the window").  A
step's schedule is accepted only if it dominates its fixed set on the dense grid
(:func:`dominates`: at no cg height a lower worst damping or more unstable
conditions); if no step's does, the fixed set itself is delivered.  So the delivered
design is never worse than the fixed set on its own samples and on the dense check.
The exchange looks at the dense grid and at its midpoints in time; what the design
does in between (a quarter of the way between dense times, and cg heights half-way to
the dispersed ones: conditions no step saw) is checked and reported, not enforced.

Conditions between the trajectory's output samples are the model's equilibria at the
trajectory's coning, spin and speed interpolated in time (:func:`window_set`), so the
checks are evenly spaced and as dense as asked.

:func:`entry_answer` states what the model says at a vehicle: the design
stabilises every dense-check and in-between condition with positive worst damping,
or, if not, the bound - the best worst-case damping reached at the worst condition
alone from many starts (no schedule can beat the best gains for that one condition),
which mode it is - and a sweep of the cg height for where it becomes possible.

Disk margin
-----------
The loop broken at the actuator command is one complex SISO loop in the complex
form, L(i omega) = A G(i omega) over omega of both signs
(:func:`~rotornet_ctrl.augmentation.maps.loop_transfer`; closed loop 1 - L = 0).  The
balanced disk margin (skew 0; Seiler, Packard & Gahinet, "An introduction to disk
margins", IEEE Control Systems 40 (2020)) is alpha = 1 / max_omega |S - 1/2| with
S = 1 / (1 - L), a stable nominal loop required; it guarantees stability for every
simultaneous gain in [(1 - alpha/2)/(1 + alpha/2), (1 + alpha/2)/(1 - alpha/2)] and
phase within +-2 atan(alpha/2) of the complex gain A.  On the two real actuator axes
the loop is the 2x2 T = [[L_r, -L_i], [L_i, L_r]]; the multiloop disk margin for
independent complex perturbations of the two axes is 1 / sup mu(S_real - I/2), and
the two-block mu is exact in closed form (:func:`mu_diagonal_2x2`).  For this
rotational T the optimal scaling is 1, so mu = sigma_max = max |S(+-i w) - 1/2|: the
complex form's alpha *is* the two-axis MIMO disk margin
(:func:`two_axis_disk_margin` computes it from the real loop; the tests compare
them).  python-control 0.10.2 has ``control.disk_margins``, but its MIMO case needs
slycot's ``ab13md`` (not installed), so the margin is computed here on a frequency
grid (log-spaced 1e-4 .. 1e4 rad/s, both signs, refined at the peak); the SISO
formula is checked against ``control.disk_margins`` in the tests.
"""

import dataclasses
import math

import numpy as np

from rotornet_ctrl import _validate as v
from rotornet_ctrl.augmentation import resolve_net_model
from rotornet_ctrl.augmentation.loop import stack_plants
from rotornet_ctrl.augmentation.maps import loop_transfer
from rotornet_ctrl.augmentation.tuning import (
    DEFAULT_SCHEDULE_VARIABLE,
    GainSchedule,
    evaluate_design,
    gains_at,
    schedule_values,
    tune,
    tune_schedule,
)
from rotornet_ctrl.stability import verdict as _verdict

__all__ = ["CG_DISPERSION", "DENSE_FACTOR", "disk_margin_of_loop", "disk_margin",
           "mu_diagonal_2x2", "two_axis_disk_margin", "WindowSet", "window_times", "window_set",
           "DenseCheck", "dense_check",
           "dominates", "EntryDesign", "design_for_entry", "EntryAnswer", "entry_answer"]

#: Dispersed cg heights, as factors on the nominal: +-20 % (a stated assumption;
#: CR-247 gives no cg tolerance, and Fig 37 makes the cg height the parameter the
#: divergence is most sensitive to).
CG_DISPERSION = (0.8, 1.2)
#: Dense-check conditions per tuning sample (the issue asks for at least 5).
DENSE_FACTOR = 5

_OMEGA = np.geomspace(1e-4, 1e4, 1601)


def disk_margin_of_loop(L):
    """Balanced disk margin alpha of loop-transfer samples (positive feedback, 1 - L = 0).

    Parameters
    ----------
    L : array_like
        Complex loop transfer at frequencies of both signs (the whole grid).

    Returns
    -------
    (float, float, float)
        alpha, the disk gain margin factor (1 + alpha/2)/(1 - alpha/2) (``inf`` for
        alpha >= 2) and the disk phase margin 2 atan(alpha/2) (rad).
    """
    L = np.asarray(L, dtype=complex)
    S = 1.0 / (1.0 - L)
    peak = float(np.max(np.abs(S - 0.5)))
    alpha = 1.0 / peak
    gm = math.inf if alpha >= 2.0 else (1.0 + alpha / 2.0) / (1.0 - alpha / 2.0)
    return alpha, gm, 2.0 * math.atan(alpha / 2.0)


def disk_margin(plant, gains):
    """Disk margin of the loop broken at the actuator (module docstring), one condition.

    Parameters
    ----------
    plant : LoopPlant
        One plant.
    gains : AugmentationGains
        Series-actuator gains, stable closed loop.

    Returns
    -------
    (float, float, float)
        alpha, disk gain margin factor, disk phase margin (rad); NaNs for the stiff
        actuator (its loop has no transfer at the actuator: the hub tilt is the
        command) or a zero gain.
    """
    if gains.ks is None or gains.gain == 0:
        return math.nan, math.nan, math.nan
    grid = np.concatenate([-_OMEGA[::-1], _OMEGA])
    L = loop_transfer(plant, gains, grid)
    S = np.abs(1.0 / (1.0 - L) - 0.5)
    k = int(np.argmax(S))
    # refine the peak between the neighbouring grid points (golden section on |S - 1/2|)
    from scipy.optimize import minimize_scalar

    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
    if lo < hi and lo * hi > 0:
        r = minimize_scalar(lambda w: -abs(1.0 / (1.0 - loop_transfer(plant, gains, w)[0]) - 0.5),
                            bounds=(lo, hi), method="bounded", options={"xatol": 1e-10})
        L = np.append(L, loop_transfer(plant, gains, r.x))
    return disk_margin_of_loop(L)


def mu_diagonal_2x2(M):
    """Structured singular value of 2x2 matrices for two complex scalar uncertainties.

    mu(M) for Delta = diag(delta_1, delta_2), delta_i complex, equals its D-scaled
    upper bound inf_d sigma_max(D M D^-1) when there are at most three blocks (Doyle,
    "Analysis of feedback systems with structured uncertainties", IEE Proc. D 129
    (1982); Packard & Doyle, Automatica 29 (1993)).  With D = diag(d, 1),
    ||D M D^-1||_F^2 = |a|^2 + |e|^2 + |b|^2 d^2 + |c|^2 / d^2 is least at
    d^2 = |c| / |b|, det is unchanged, and for a 2x2 matrix sigma_max^2 =
    (F + sqrt(F^2 - 4 |det|^2)) / 2 increases with F = ||.||_F^2: so
    mu = sqrt((F* + sqrt(F*^2 - 4 |det M|^2)) / 2), F* = |a|^2 + |e|^2 + 2 |b| |c|.

    Parameters
    ----------
    M : array_like
        Complex (..., 2, 2).

    Returns
    -------
    numpy.ndarray
        mu, shape (...).
    """
    M = np.asarray(M, dtype=complex)
    if M.shape[-2:] != (2, 2):
        raise ValueError(f"M has shape {M.shape}; (..., 2, 2) is required")
    a, b, c, e = M[..., 0, 0], M[..., 0, 1], M[..., 1, 0], M[..., 1, 1]
    F = np.abs(a) ** 2 + np.abs(e) ** 2 + 2.0 * np.abs(b) * np.abs(c)
    det = np.abs(a * e - b * c)
    return np.sqrt(0.5 * (F + np.sqrt(np.maximum(F**2 - 4.0 * det**2, 0.0))))


def two_axis_disk_margin(plant, gains, omega=None):
    """Disk margin of the real two-axis loop at the actuator, independent axis perturbations.

    The complex loop L(s) = A G(s) is, on the two real actuator axes (x, y; z = x +
    i y), the 2x2 real-rational T = [[L_r, -L_i], [L_i, L_r]] with L_r(i w) =
    (L(i w) + conj L(-i w)) / 2 and L_i(i w) = (L(i w) - conj L(-i w)) / 2i.  The
    balanced multiloop disk margin for a simultaneous independent complex
    perturbation of each axis (Seiler, Packard & Gahinet 2020, Section "MIMO") is
    alpha = 1 / sup_w mu(S - I/2), S = (I - T)^-1 (positive feedback), with the
    two-block mu of :func:`mu_diagonal_2x2` (exact).  For this T, S - I/2 has the
    same rotational form [[p, -q], [q, p]], whose optimal scaling is d = 1: mu is
    then sigma_max = max |S(+-i w) - 1/2|, so the result equals :func:`disk_margin`'s
    complex-form alpha: the margin the dense check reports is the exact two-axis
    MIMO disk margin (the tests compare the two).  python-control's
    ``disk_margins`` computes the MIMO case with slycot's ``ab13md``, not installed.

    Parameters
    ----------
    plant : LoopPlant
        One plant.
    gains : AugmentationGains
        Series-actuator gains, stable closed loop.
    omega : array_like, optional
        Frequencies >= 0 (rad/s); default the dense check's log grid 1e-4..1e4.

    Returns
    -------
    float
        alpha (no peak refinement: on the grid given).
    """
    w = _OMEGA if omega is None else np.asarray(omega, float)
    if np.any(w < 0):
        raise ValueError("omega must be >= 0 rad/s (the real loop is conjugate-symmetric)")
    Lp = loop_transfer(plant, gains, w)
    Lm = np.conj(loop_transfer(plant, gains, -w))
    Lr = 0.5 * (Lp + Lm)
    Li = (Lp - Lm) / 2j
    T = np.stack([np.stack([Lr, -Li], -1), np.stack([Li, Lr], -1)], -2)
    S = np.linalg.inv(np.eye(2) - T)
    return float(1.0 / np.max(mu_diagonal_2x2(S - 0.5 * np.eye(2))))


@dataclasses.dataclass(frozen=True)
class DenseCheck:
    """A design checked on a dense set of conditions of an entry window.

    Attributes
    ----------
    t_s : numpy.ndarray
        Time of each condition along the trajectory (s), shape (n,).
    cg_heights_m : tuple of float
        The cg heights checked (nominal first) (m).
    damping_ratio, growth_rate : numpy.ndarray
        Worst damping ratio and largest real part (1/s), shape (n_cg, n).
    stable : numpy.ndarray of bool
        The one verdict (:func:`rotornet_ctrl.stability.verdict.verdict`) of each
        condition's closed-loop roots, shape (n_cg, n).
    disk_alpha, disk_gain_margin, disk_phase_margin : numpy.ndarray
        Disk margin at the actuator per condition (NaN where unstable or stiff),
        shape (n_cg, n); phase in rad.
    all_stable : bool
        Every condition at every cg height stable.
    worst_damping_ratio : float
        Smallest over all.
    n_unstable : int
        Conditions the verdict finds unstable (all cg heights).
    """

    t_s: np.ndarray
    cg_heights_m: tuple
    damping_ratio: np.ndarray
    growth_rate: np.ndarray
    stable: np.ndarray
    disk_alpha: np.ndarray
    disk_gain_margin: np.ndarray
    disk_phase_margin: np.ndarray

    @property
    def all_stable(self):
        """Every condition at every cg height stable (the verdict)."""
        return bool(np.all(self.stable))

    @property
    def worst_damping_ratio(self):
        """Smallest worst damping ratio over all conditions and cg heights."""
        return float(np.min(self.damping_ratio))

    @property
    def n_unstable(self):
        """Number of unstable conditions (all cg heights)."""
        return int(np.sum(~self.stable))

    def as_dict(self):
        """JSON-ready summary and per-condition rows."""
        rows = []
        for a, h in enumerate(self.cg_heights_m):
            for i, t in enumerate(self.t_s):
                rows.append({"cg_height_m": h, "t_s": float(t),
                             "worst_damping_ratio": float(self.damping_ratio[a, i]),
                             "max_growth_rate_per_s": float(self.growth_rate[a, i]),
                             "stable": bool(self.stable[a, i]),
                             "disk_margin_alpha": _num(self.disk_alpha[a, i]),
                             "disk_gain_margin_factor": _num(self.disk_gain_margin[a, i]),
                             "disk_phase_margin_deg": _num(math.degrees(
                                 self.disk_phase_margin[a, i]))})
        finite = self.disk_alpha[np.isfinite(self.disk_alpha)]
        return {"n_conditions": int(self.t_s.size), "cg_heights_m": list(self.cg_heights_m),
                "all_stable": self.all_stable, "n_unstable": self.n_unstable,
                "worst_damping_ratio": self.worst_damping_ratio,
                "max_growth_rate_per_s": float(np.max(self.growth_rate)),
                "min_disk_margin_alpha": float(finite.min()) if finite.size else None,
                "conditions": rows}


def _num(x):
    x = float(x)
    return x if math.isfinite(x) else None


@dataclasses.dataclass(frozen=True)
class WindowSet:
    """Flight conditions of a case's entry window at given times (one cg height).

    Attributes
    ----------
    t_s : numpy.ndarray
        Times along the trajectory (s), shape (n,).
    condition : FlightCondition
        Batched (n,): the model's steady state at the trajectory's coning angle, spin
        rate and speed at each time (:meth:`FlightCondition.from_equilibrium`, as
        :meth:`~FlightCondition.from_trajectory_point` does at a sample).
    plant : LoopPlant
        Their loop plants.
    cg_height_m : float
        The cg height (m).
    """

    t_s: np.ndarray
    condition: object
    plant: object
    cg_height_m: float


def window_times(case, n_points, program=None, offset=0.0):
    """``n_points`` times evenly spaced over a case's entry window (s).

    Parameters
    ----------
    case : str
        Entry case.
    n_points : int
        Number of times (>= 1); the window's ends included when ``offset`` is 0.
    program : str, optional
        Program kind; default the case's own.
    offset : float
        Shift as a fraction of the spacing, in [0, 1): 0.5 gives the midpoints of the
        ``n_points + 1`` grid (a grid disjoint from it, inside the window).

    Returns
    -------
    numpy.ndarray
    """
    from rotornet_ctrl import flight_cases

    n_points = int(v.check_range("n_points", n_points, 1, 100000))
    offset = float(v.check_range("offset", offset, 0.0, 1.0, hi_open=True))
    res = flight_cases.case_trajectory(case, program)
    i0, i1 = flight_cases.trajectory_window(res)
    t0, t1 = float(res.t[i0]), float(res.t[i1])
    if offset == 0.0:
        return np.linspace(t0, t1, n_points)
    h = (t1 - t0) / n_points
    return t0 + h * (offset + np.arange(n_points))


def window_set(case, times, cg_height=None, program=None, net_tilt="rigid", net_model=None,
               **vehicle_changes):
    """The conditions of a case's entry at arbitrary times of its window (:class:`WindowSet`).

    Between the trajectory's output samples (0.3-0.5 s apart along cr247-fig17) the
    coning angle, spin rate and speed are interpolated linearly in time (exact at
    the samples, error ~ h^2/8 of their second derivatives between them), and the
    model's own equilibrium is solved there, as at a sample
    (:meth:`FlightCondition.from_trajectory_point`): so the checks are not limited to
    the trajectory's sample spacing.

    Parameters
    ----------
    case : str
        Entry case.
    times : array_like
        Times (s) inside the window (:func:`rotornet_ctrl.flight_cases.trajectory_window`).
    cg_height : float, optional
        cg height (m); default the case vehicle's.
    program, net_tilt, **vehicle_changes
        As in :func:`rotornet_ctrl.flight_cases.case_condition_set` (SI).
    net_model : {"rigid", "membrane"} or None
        None (default): :data:`~rotornet_ctrl.augmentation.DEFAULT_NET_MODEL`, the
        membrane net.
        Net model of the plants (:func:`rotornet_ctrl.augmentation.plant.loop_plant`,
        the one place a condition becomes a plant in either model); the membrane
        model analyses each condition at its coned membrane equilibrium (the
        trajectory's q and deceleration), one cached build per coning angle.

    Returns
    -------
    WindowSet
    """
    from rotornet_ctrl import flight_cases
    from rotornet_ctrl.augmentation import plant as ap
    from rotornet_ctrl.dynamics import FlightCondition

    res = flight_cases.case_trajectory(case, program)
    i0, i1 = flight_cases.trajectory_window(res)
    t = np.atleast_1d(np.asarray(times, dtype=float))
    v.check_range("times", t, float(res.t[i0]), float(res.t[i1]), "s")
    changes = dict(vehicle_changes)
    if cg_height is not None:
        changes["cg_height"] = float(cg_height)
    veh, _ = flight_cases.case_vehicle(case, net_tilt, **changes)
    tt = np.asarray(res.t, float)
    cond = FlightCondition.from_equilibrium(np.interp(t, tt, np.asarray(res.beta_b, float)),
                                            np.interp(t, tt, np.asarray(res.omega, float)),
                                            speed=np.interp(t, tt, np.asarray(res.u, float)),
                                            **veh.vehicle())
    return WindowSet(t, cond, ap.loop_plant(cond, net_model), float(veh.cg_height))


def _cg_heights(case, net_tilt, cg_dispersion, vehicle_changes):
    from rotornet_ctrl import flight_cases

    veh, _ = flight_cases.case_vehicle(case, net_tilt, **vehicle_changes)
    h0 = float(veh.cg_height)
    return tuple([h0] + [h0 * float(f) for f in cg_dispersion])


def _check(gains, sets, margins):
    """DenseCheck of a design over WindowSets of the same times (one per cg height)."""
    Z, Gr, St, Al, Gm, Pm = ([] for _ in range(6))
    for ws in sets:
        z, gr, w = evaluate_design(ws.plant, ws.condition, gains)
        # the one verdict, root set by root set (the closed loop's complex form has
        # no ignorable state: every root counts)
        st = np.array([_verdict.verdict(w[i], 0).stable for i in range(w.shape[0])])
        al = np.full(z.shape, np.nan)
        gm = np.full(z.shape, np.nan)
        pm = np.full(z.shape, np.nan)
        if margins:
            for i in np.flatnonzero(st):
                g_i = gains_at(gains, ws.condition.take(int(i)))
                al[i], gm[i], pm[i] = disk_margin(ws.plant.take(int(i)), g_i)
        Z.append(z)
        Gr.append(gr)
        St.append(st)
        Al.append(al)
        Gm.append(gm)
        Pm.append(pm)
    return DenseCheck(np.asarray(sets[0].t_s, float), tuple(ws.cg_height_m for ws in sets),
                      np.array(Z), np.array(Gr), np.array(St), np.array(Al), np.array(Gm),
                      np.array(Pm))


def dense_check(gains, case, n_points, cg_heights=None, program=None, net_tilt="rigid",
                margins=True, times=None, net_model=None, **vehicle_changes):
    """Check a design on ``n_points`` conditions of a case's entry window at several cg heights.

    Parameters
    ----------
    gains : AugmentationGains or GainSchedule
        The design (:func:`~rotornet_ctrl.augmentation.tuning.gains_at` at each condition).
    case : str
        Entry case.
    n_points : int
        Conditions along the window, evenly spaced in time (:func:`window_times`;
        between the trajectory's samples as :func:`window_set` says).
    cg_heights : sequence of float, optional
        cg heights (m); default the case's and :data:`CG_DISPERSION` of it.
    program, net_tilt, **vehicle_changes
        As in :func:`rotornet_ctrl.flight_cases.case_condition_set` (SI).
    margins : bool
        Compute the disk margin at every stable condition.
    times : array_like, optional
        The times (s) instead of the even grid (``n_points`` then ignored).
    net_model : {"rigid", "membrane"} or None
        None (default): :data:`~rotornet_ctrl.augmentation.DEFAULT_NET_MODEL`, the
        membrane net.
        Net model (:func:`window_set`).

    Returns
    -------
    DenseCheck
    """
    if cg_heights is None:
        cg_heights = _cg_heights(case, net_tilt, CG_DISPERSION, vehicle_changes)
    cg_heights = tuple(float(h) for h in cg_heights)
    t = window_times(case, n_points, program) if times is None else np.asarray(times, float)
    sets = [window_set(case, t, h, program, net_tilt, net_model, **vehicle_changes)
            for h in cg_heights]
    return _check(gains, sets, margins)


def dominates(check, baseline):
    """Is a design's dense check no worse than a baseline's at every cg height?

    Parameters
    ----------
    check, baseline : DenseCheck
        The same conditions (times and cg heights).

    Returns
    -------
    bool
        At every cg height: the smallest worst damping ratio over the window is at
        least the baseline's, and no more conditions are unstable (the verdict).
    """
    if check.damping_ratio.shape != baseline.damping_ratio.shape:
        raise ValueError("the two dense checks are not on the same conditions")
    zc = check.damping_ratio.min(axis=1)
    zb = baseline.damping_ratio.min(axis=1)
    nc = np.sum(~check.stable, axis=1)
    nb = np.sum(~baseline.stable, axis=1)
    return bool(np.all(zc >= zb) and np.all(nc <= nb))


@dataclasses.dataclass(frozen=True)
class EntryDesign:
    """A fixed set and a schedule tuned along an entry, with their dense checks.

    Attributes
    ----------
    fixed : TuneResult
        Fixed optimum over the delivered schedule's tuning samples (every cg height).
    schedule : ScheduleResult
        The tuned schedule of the delivered step (warm-started from ``fixed``).
    design : GainSchedule
        The delivered design: ``schedule.schedule``, or, if no exchange step gave a
        schedule that dominates the fixed set on the dense check
        (:func:`dominates`), the fixed set at every node (``fallback``).
    check : DenseCheck
        Dense check of ``design`` (``n_dense`` times x the cg heights; disk margins).
    fixed_check : DenseCheck
        Dense check of the fixed set (same conditions).
    between, fixed_between : DenseCheck
        ``design`` and the fixed set a quarter of the way between the dense grid's
        times (its midpoints are the exchange's), at the tuned cg heights and half-way
        between the nominal and each dispersed one: conditions no tuning step saw
        (the in-between behaviour).
    n_samples : int
        Tuning samples of the delivered step in all (every cg height), exchanges
        included.
    n_dense : int
        Dense-check conditions along the window per cg height (``dense_factor`` x
        ``n_samples`` asked).
    exchanges : int
        Exchange steps taken (dense-check conditions added to the samples).
    description : str
        Case, window and vehicle.
    fallback : bool
        The fixed set was delivered (no tuned schedule dominated it).
    steps : tuple of dict
        Per step: samples, sample scores of the schedule and the fixed set, the
        dense worst damping of both per cg height, whether it dominated.
    """

    fixed: object
    schedule: object
    design: GainSchedule
    check: DenseCheck
    fixed_check: DenseCheck
    between: DenseCheck
    fixed_between: DenseCheck
    n_samples: int
    n_dense: int
    exchanges: int
    description: str
    fallback: bool = False
    steps: tuple = ()

    @property
    def dominates(self):
        """The delivered design is no worse than the fixed set on the dense check."""
        return dominates(self.check, self.fixed_check)

    @property
    def dominates_between(self):
        """... and on the in-between conditions (measured, not enforced)."""
        return dominates(self.between, self.fixed_between)


def _stack(sets):
    return stack_plants([s.plant.take(i) for s in sets for i in range(s.plant.batch_shape[0])])


def _local_minima(z):
    """Indices of the local minima of a 1-D array (ends included)."""
    z = np.asarray(z, float)
    lo = np.concatenate([[np.inf], z[:-1]])
    hi = np.concatenate([z[1:], [np.inf]])
    return np.flatnonzero((z <= lo) & (z <= hi))


def design_for_entry(case, n_samples=24, n_nodes=4, variable=DEFAULT_SCHEDULE_VARIABLE,
                     cg_dispersion=CG_DISPERSION, dense_factor=DENSE_FACTOR, program=None,
                     net_tilt="rigid", actuator="series", objective="damping", bounds=None,
                     exchange_steps=6, margins=True, gain_tolerance=1.0, phase_tolerance=0.0,
                     net_model=None, **vehicle_changes):
    """Tune a fixed set and a schedule along a case's entry that dominates it on a dense check.

    1. Samples: ``n_samples`` times evenly over the window (:func:`window_times`) at
       the nominal cg height and the dispersed ones, one multi-model set.  The fixed
       optimum over all of them (:func:`~rotornet_ctrl.augmentation.tuning.tune`),
       then the schedule warm-started from it (never worse on the samples).
    2. Exchange: the dense grid (``dense_factor`` x ``n_samples`` times, every cg
       height) is evaluated; its local minima where the schedule does worse than on
       its samples are added to the samples; the fixed set is re-tuned from the
       previous one and the schedule from the better of the previous schedule and
       the new fixed set.  The midpoints in time of the dense grid are searched
       alike.  Up to ``exchange_steps`` times, until no such condition is left.
    3. Acceptance: of the steps whose schedule dominates their fixed set on the dense
       grid (:func:`dominates`: at every cg height, worst damping no lower and no
       more conditions unstable), the one with the best worst damping is delivered;
       if none does, the fixed set itself (every node the same gains: ``fallback``).
       So the delivered design is never worse than the fixed set on its own samples
       and on the dense check.
    4. The in-between check (``between``): a quarter of the way between the dense
       grid's times, at the tuned cg heights and half-way between them, conditions no
       step saw.

    Parameters
    ----------
    case : str
        Entry case.
    n_samples : int
        Tuning samples along the window, at each cg height.
    n_nodes : int
        Schedule nodes (at quantiles of the samples' variable).
    variable : str
        Scheduling variable (:data:`~rotornet_ctrl.augmentation.tuning.SCHEDULE_VARIABLES`).
    cg_dispersion : sequence of float
        Factors on the nominal cg height tuned and checked besides it (empty: nominal only).
    dense_factor : int
        Dense-check conditions per tuning sample (>= 5).
    program, net_tilt, **vehicle_changes
        As in :func:`rotornet_ctrl.flight_cases.case_condition_set`.
    actuator, objective
        As in :func:`~rotornet_ctrl.augmentation.tuning.tune`.
    bounds : TuningBounds, optional
        Default :func:`~rotornet_ctrl.augmentation.plant.default_bounds`.
    exchange_steps : int
        Largest number of exchange steps (0: none).
    margins : bool
        Disk margins in the dense check.
    gain_tolerance, phase_tolerance : float
        Robustness of the tuning (factor, rad), as in
        :func:`~rotornet_ctrl.augmentation.tuning.tune`.
    net_model : {"rigid", "membrane"} or None
        None (default): :data:`~rotornet_ctrl.augmentation.DEFAULT_NET_MODEL`, the
        membrane net.
        Net model of every sample, dense and in-between condition (:func:`window_set`).

    Returns
    -------
    EntryDesign
    """
    from rotornet_ctrl import flight_cases
    from rotornet_ctrl.augmentation import plant as ap

    net_model = resolve_net_model(net_model)
    n_samples = int(v.check_range("n_samples", n_samples, 2, 500))
    dense_factor = int(v.check_range("dense_factor", dense_factor, 5, 100))
    exchange_steps = int(v.check_range("exchange_steps", exchange_steps, 0, 100))
    rob = {"gain_tolerance": gain_tolerance, "phase_tolerance": phase_tolerance}
    heights = _cg_heights(case, net_tilt, cg_dispersion, vehicle_changes)
    changes = {k: x for k, x in vehicle_changes.items() if k != "cg_height"}
    t_s = window_times(case, n_samples, program)
    sets = [window_set(case, t_s, h, program, net_tilt, net_model, **changes) for h in heights]
    t_d = window_times(case, dense_factor * n_samples, program)
    dense = [window_set(case, t_d, h, program, net_tilt, net_model, **changes) for h in heights]
    # the exchange also looks half-way between the dense times: a dip narrower than the
    # dense spacing (cr247-fig17 at cg 1.08 m near 65 s, the whirl from the path root
    # past the divergence boundary) was otherwise seen by the in-between check only
    t_m = 0.5 * (t_d[:-1] + t_d[1:])
    mids = ([window_set(case, t_m, h, program, net_tilt, net_model, **changes) for h in heights]
            if exchange_steps else [])  # built only when an exchange looks at them
    if bounds is None:
        bounds = ap.default_bounds(sets[0].condition)
    plant = _stack(sets)
    x = np.concatenate([np.atleast_1d(schedule_values(s.condition, variable)) for s in sets])
    fixed = tune(plant, bounds, actuator=actuator, objective=objective, **rob)
    xs = np.sort(np.atleast_1d(schedule_values(sets[0].condition, variable)))
    nodes = np.unique(np.quantile(xs, np.linspace(0.0, 1.0, int(n_nodes))))
    sched = tune_schedule(plant, x, nodes, bounds, variable=variable, fixed=fixed,
                          actuator=actuator, objective=objective, **rob)
    cands = []
    steps = 0
    while True:
        cs_ = _check(sched.schedule, dense, False)
        cf_ = _check(fixed.gains, dense, False)
        ok = dominates(cs_, cf_)
        cands.append((sched, fixed, cs_, cf_, int(plant.batch_shape[0]), steps, ok))
        if steps >= exchange_steps:
            break
        floor = float(np.min(sched.damping_ratio))
        cm_ = _check(sched.schedule, mids, False)
        add = []  # (set, index) of the local minima below the floor along dense + mids
        for a in range(len(dense)):
            z = np.empty(2 * t_d.size - 1)
            z[0::2], z[1::2] = cs_.damping_ratio[a], cm_.damping_ratio[a]
            add += [((dense, mids)[i % 2][a], i // 2) for i in _local_minima(z) if z[i] < floor]
        if not add:
            break
        plant = stack_plants([plant.take(i) for i in range(plant.batch_shape[0])]
                             + [st.plant.take(i) for st, i in add])
        x = np.concatenate([x, [float(schedule_values(st.condition.take(i), variable))
                                for st, i in add]])
        # the fixed optimum of the enlarged samples, re-tuned from the previous one
        fixed = tune(plant, bounds, actuator=actuator, objective=objective, coarse=None,
                     extra_starts=(fixed.gains,), **rob)
        # from the better of the previous schedule and the new fixed optimum (never
        # worse than the fixed set on the enlarged samples)
        sched = tune_schedule(plant, x, nodes, bounds, variable=variable, fixed=fixed,
                              actuator=actuator, objective=objective, start=sched.schedule,
                              **rob)
        steps += 1
    good = [c for c in cands if c[6]]
    fallback = not good
    if good:
        sched, fixed, _, _, n_s, _, _ = max(good, key=lambda c: (c[2].worst_damping_ratio, c[5]))
        design = sched.schedule
    else:
        sched, fixed, _, _, n_s, _, _ = cands[-1]
        design = GainSchedule(variable, sched.schedule.points,
                              tuple(fixed.gains for _ in sched.schedule.points),
                              fixed=fixed.gains)
    check = _check(design, dense, margins)
    fcheck = _check(fixed.gains, dense, False)
    h0 = heights[0]
    mid_h = tuple(heights) + tuple(0.5 * (h0 + h) for h in heights[1:])
    t_b = t_d[:-1] + 0.25 * np.diff(t_d)  # a quarter of the way: neither dense nor mids
    between = [window_set(case, t_b, h, program, net_tilt, net_model, **changes) for h in mid_h]
    info = tuple({"step": c[5], "n_samples": c[4], "schedule_score": c[0].score,
                  "fixed_score": c[0].fixed_score,
                  "dense_worst_by_cg": [float(z) for z in c[2].damping_ratio.min(axis=1)],
                  "fixed_dense_worst_by_cg": [float(z) for z in c[3].damping_ratio.min(axis=1)],
                  "dense_n_unstable": c[2].n_unstable, "dominates": c[6]} for c in cands)
    res = flight_cases.case_trajectory(case, program)
    i0, i1 = flight_cases.trajectory_window(res)
    _, what = flight_cases.case_vehicle(case, net_tilt, **changes)
    desc = (f"{case}, window t = {res.t[i0]:.1f}-{res.t[i1]:.1f} s, cg "
            f"{', '.join(f'{h:.3g}' for h in heights)} m; {what}"
            + ("" if net_model == "rigid" else f"; {net_model} net model"))
    return EntryDesign(fixed, sched, design, check, fcheck, _check(design, between, False),
                       _check(fixed.gains, between, False), n_s, int(t_d.size), steps, desc,
                       fallback, info)


@dataclasses.dataclass(frozen=True)
class EntryAnswer:
    """What the model says about stabilising an entry window at one vehicle.

    Attributes
    ----------
    design : EntryDesign
    stabilised : bool
        The delivered design is stable with positive worst damping on the whole dense
        check and on the in-between conditions.
    bound_damping_ratio : float or None
        If not: the best worst damping reached at the worst condition alone, from
        ``starts`` grid starts and the design's own gains there.  Any schedule gives
        that condition one gain set, so no schedule does better there than the best
        single-condition gains: the bound is as good as the local searches from
        those starts find (a best found, not a certificate of the global optimum).
        A positive bound means the bound does not rule a schedule out.
    bound_t_s, bound_cg_height_m : float or None
        Where.
    bound_mode : str or None
        The least-damped closed-loop mode there with the design's gains, named by its
        open-loop origin.
    bound_root : complex or None
        That root (1/s).
    sweep : tuple of (float, float)
        (cg height m, best single-condition worst damping at that time) over a cg
        sweep, if not stabilised.
    """

    design: EntryDesign
    stabilised: bool
    bound_damping_ratio: float | None = None
    bound_t_s: float | None = None
    bound_cg_height_m: float | None = None
    bound_mode: str | None = None
    bound_root: complex | None = None
    sweep: tuple = ()

    def statement(self):
        """The answer in one paragraph (what the model says, with the numbers)."""
        d = self.design
        c, b, f = d.check, d.between, d.fixed_check
        hs = ", ".join(f"{h:.3g}" for h in c.cg_heights_m)
        what = ("the fixed set at every node (no tuned schedule dominated it)" if d.fallback
                else f"a schedule of {len(d.design.points)} nodes on {d.design.variable}")
        head = (f"{d.description}. Delivered design: {what}, tuned on {d.n_samples} samples "
                f"({d.exchanges} exchange steps). Dense check ({d.n_dense} times x cg {hs} m "
                f"= {c.stable.size} conditions): worst damping ratio "
                f"{c.worst_damping_ratio:.4g}, {c.n_unstable} unstable; the fixed set "
                f"{f.worst_damping_ratio:.4g}, {f.n_unstable} unstable. In between "
                f"({b.stable.size} conditions no step saw): {b.worst_damping_ratio:.4g}, "
                f"{b.n_unstable} unstable.")
        if self.stabilised:
            return head + (" Answer: the design stabilises every condition of the window "
                           "with positive worst damping at the nominal and dispersed cg "
                           "heights.")
        r = "" if self.bound_root is None else (
            f", root {self.bound_root.real:.3g}{self.bound_root.imag:+.3g}i 1/s")
        verdict = ("the bound is positive, so it does not exclude a schedule: the search "
                   "did not find one" if self.bound_damping_ratio > 0 else
                   "the bound is not positive: no schedule can stabilise that condition")
        sweep = "; ".join(f"cg {h:.3g} m: {z:.4g}" for h, z in self.sweep)
        return head + (f" Answer: not stabilised. Worst at t = {self.bound_t_s:.2f} s, cg "
                       f"{self.bound_cg_height_m:.3g} m, mode {self.bound_mode}{r}; the best "
                       f"single-condition gains reach {self.bound_damping_ratio:.4g} there "
                       f"(a bound on every schedule, which gives that condition one gain "
                       f"set): {verdict}. Best single-condition damping there against the "
                       f"cg height: {sweep}.")

    def as_dict(self):
        """JSON-ready summary."""
        d = self.design

        def brief(c):
            return {"worst_damping_ratio": c.worst_damping_ratio, "n_unstable": c.n_unstable,
                    "n_conditions": int(c.stable.size),
                    "worst_by_cg": {f"{h:.4g}": float(z) for h, z in
                                    zip(c.cg_heights_m, c.damping_ratio.min(axis=1),
                                        strict=True)}}

        finite = d.check.disk_alpha[np.isfinite(d.check.disk_alpha)]
        return {"stabilised": self.stabilised, "description": d.description,
                "n_samples": d.n_samples, "n_dense": d.n_dense, "exchanges": d.exchanges,
                "fallback_to_fixed": d.fallback, "dominates_fixed": d.dominates,
                "dominates_fixed_between": d.dominates_between,
                "schedule_score": d.schedule.score, "fixed_score": d.schedule.fixed_score,
                "dense_worst_damping_ratio": d.check.worst_damping_ratio,
                "dense_n_unstable": d.check.n_unstable,
                "fixed_dense_worst_damping_ratio": d.fixed_check.worst_damping_ratio,
                "fixed_dense_n_unstable": d.fixed_check.n_unstable,
                "dense": brief(d.check), "fixed_dense": brief(d.fixed_check),
                "between": brief(d.between), "fixed_between": brief(d.fixed_between),
                "min_disk_margin_alpha": float(finite.min()) if finite.size else None,
                "bound_damping_ratio": self.bound_damping_ratio, "bound_t_s": self.bound_t_s,
                "bound_cg_height_m": self.bound_cg_height_m, "bound_mode": self.bound_mode,
                "bound_root_per_s": None if self.bound_root is None else
                [self.bound_root.real, self.bound_root.imag],
                "cg_sweep": [list(p) for p in self.sweep], "steps": list(d.steps),
                "statement": self.statement()}


_DESIGN_ONLY = ("n_nodes", "variable", "cg_dispersion", "dense_factor", "program", "net_tilt",
                "net_model",
                "actuator", "objective", "bounds", "exchange_steps", "margins",
                "gain_tolerance", "phase_tolerance")


def entry_answer(case="cr247-fig17", n_samples=24, starts=12, sweep_factors=(0.5, 0.75, 1.0),
                 **design_kwargs):
    """Can a schedule stabilise the case's window?  Design, check and, if not, bound it.

    Parameters
    ----------
    case : str
        Entry case.
    n_samples : int
        Tuning samples per cg height.
    starts : int
        Local starts for the single-condition bound.
    sweep_factors : sequence of float
        cg heights (factors on the nominal) of the sweep, if not stabilised.
    **design_kwargs
        Passed to :func:`design_for_entry` (``hub_radius`` m, ``cg_height`` m ...).

    Returns
    -------
    EntryAnswer
    """
    from rotornet_ctrl.augmentation import plant as ap

    d = design_for_entry(case, n_samples=n_samples, **design_kwargs)
    checks = (d.check, d.between)
    ok = all(c.all_stable and c.worst_damping_ratio > 0 for c in checks)
    if ok:
        return EntryAnswer(d, True)
    c = min(checks, key=lambda c: c.worst_damping_ratio)
    a, i = np.unravel_index(np.argmin(c.damping_ratio), c.damping_ratio.shape)
    h = float(c.cg_heights_m[a])
    t = float(c.t_s[i])
    veh_changes = {k: x for k, x in design_kwargs.items()
                   if k not in _DESIGN_ONLY and k != "cg_height"}
    prog = design_kwargs.get("program")
    nt = design_kwargs.get("net_tilt", "rigid")
    nm = resolve_net_model(design_kwargs.get("net_model"))
    ws = window_set(case, [t], h, prog, nt, nm, **veh_changes)
    cond = ws.condition.take(0)
    b = design_kwargs.get("bounds") or ap.default_bounds(ws.condition)
    act = design_kwargs.get("actuator", "series")
    g_here = gains_at(d.design, cond)
    # the design's own gains there are a start too, so the bound is never below them
    r = tune(ws.plant, b, actuator=act, starts=starts, extra_starts=(g_here,))
    cl = ap.closed_loop_modes(cond, g_here, net_model=nm)
    worst_mode = min(cl.modes, key=lambda m: m.damping_ratio)
    sweep = []
    h0 = float(_cg_heights(case, nt, (), {**veh_changes,
                                          "cg_height": design_kwargs.get("cg_height")})[0])
    for f in sweep_factors:
        w2 = window_set(case, [t], h0 * f, prog, nt, nm, **veh_changes)
        sweep.append((h0 * f, tune(w2.plant, b, actuator=act, starts=starts).worst_damping_ratio))
    root = getattr(worst_mode, "eigenvalue", None)
    return EntryAnswer(d, False, r.worst_damping_ratio, t, h, worst_mode.name,
                       None if root is None else complex(root), tuple(sweep))
