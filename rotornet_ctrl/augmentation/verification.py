"""Tuning that holds: design along an entry, the dense check, disk margins, the answer.

:func:`design_for_entry` tunes the fixed gain set and a schedule over samples of a
case's entry window (at the nominal cg height and at dispersed ones), then checks
the design on a dense set of the same window (:func:`dense_check`): at least five
times the tuning samples, at every cg height, with the one verdict
(:mod:`rotornet_ctrl.stability.verdict`) at each condition and the loop's disk
margin at the actuator (:func:`disk_margin`).  Conditions of the dense check where
the design does worse than on its samples are added to the tuning samples and the
schedule is re-tuned from where it was (an exchange method for the semi-infinite
problem "every condition of the window"); the final dense check is on a grid the
tuning never saw.

:func:`entry_answer` states what the model says at a vehicle: the design
stabilises every dense-check condition with positive worst damping, or, if not,
the bound - the best worst-case damping reached at the worst condition alone from
many starts (no schedule can beat the best gains for that one condition), which
mode it is - and a sweep of the cg height for where it becomes possible.

Disk margin
-----------
The loop broken at the actuator command is one complex SISO loop in the complex
form, L(i omega) = A G(i omega) over omega of both signs
(:func:`~rotornet_ctrl.augmentation.maps.loop_transfer`; closed loop 1 - L = 0).  The
balanced disk margin (skew 0; Seiler, Packard & Gahinet, "An introduction to disk
margins", IEEE Control Systems 40 (2020)) is alpha = 1 / max_omega |S - 1/2| with
S = 1 / (1 - L), a stable nominal loop required; it guarantees stability for every
simultaneous gain in [(1 - alpha/2)/(1 + alpha/2), (1 + alpha/2)/(1 - alpha/2)] and
phase within +-2 atan(alpha/2) of the complex gain A.  Because the real 2x2 loop is
M^-1 diag(L(i w), conj L(-i w)) M with M/sqrt 2 unitary, max |S - 1/2| over both
signs of omega is also ||S_real - I/2||_inf of the real two-axis loop: alpha is the
exact margin for perturbations that rotate with the spin (the complex gain's own
gain and phase) and a lower bound of the MIMO disk margin for independent
perturbations of the two actuator axes.  python-control 0.10.2 has
``control.disk_margins``, but its MIMO case needs slycot's ``ab13md`` (not
installed), so the margin is computed here from the sensitivity on a frequency
grid (log-spaced 1e-4 .. 1e4 rad/s, both signs, refined at the peak); the SISO
formula is checked against ``control.disk_margins`` in the tests.
"""

import dataclasses
import math

import numpy as np

from rotornet_ctrl import _validate as v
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
           "DenseCheck", "dense_check", "EntryDesign", "design_for_entry", "EntryAnswer",
           "entry_answer"]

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


def _condition_sets(case, n_points, cg_heights, program, net_tilt, vehicle_changes):
    from rotornet_ctrl.augmentation import plant as ap

    return [ap.condition_set(case, n_points=n_points, program=program, net_tilt=net_tilt,
                             **{**vehicle_changes, "cg_height": h}) for h in cg_heights]


def _cg_heights(case, net_tilt, cg_dispersion, vehicle_changes):
    from rotornet_ctrl import flight_cases

    veh, _ = flight_cases.case_vehicle(case, net_tilt, **vehicle_changes)
    h0 = float(veh.cg_height)
    return tuple([h0] + [h0 * float(f) for f in cg_dispersion])


def dense_check(gains, case, n_points, cg_heights=None, program=None, net_tilt="rigid",
                margins=True, **vehicle_changes):
    """Check a design on ``n_points`` conditions of a case's entry window at several cg heights.

    Parameters
    ----------
    gains : AugmentationGains or GainSchedule
        The design (:func:`~rotornet_ctrl.augmentation.tuning.gains_at` at each condition).
    case : str
        Entry case.
    n_points : int
        Conditions along the window (:func:`rotornet_ctrl.flight_cases.trajectory_window`).
    cg_heights : sequence of float, optional
        cg heights (m); default the case's and :data:`CG_DISPERSION` of it.
    program, net_tilt, **vehicle_changes
        As in :func:`rotornet_ctrl.flight_cases.case_condition_set` (SI).
    margins : bool
        Compute the disk margin at every stable condition.

    Returns
    -------
    DenseCheck
    """
    if cg_heights is None:
        cg_heights = _cg_heights(case, net_tilt, CG_DISPERSION, vehicle_changes)
    cg_heights = tuple(float(h) for h in cg_heights)
    sets = _condition_sets(case, n_points, cg_heights, program, net_tilt, vehicle_changes)
    Z, Gr, St, Al, Gm, Pm = ([] for _ in range(6))
    for cs in sets:
        z, gr, w = evaluate_design(cs.plant, cs.condition, gains)
        # the one verdict, root set by root set (the closed loop's complex form has
        # no ignorable state: every root counts)
        st = np.array([_verdict.verdict(w[i], 0).stable for i in range(w.shape[0])])
        al = np.full(z.shape, np.nan)
        gm = np.full(z.shape, np.nan)
        pm = np.full(z.shape, np.nan)
        if margins:
            for i in np.flatnonzero(st):
                g_i = gains_at(gains, cs.condition.take(int(i)))
                al[i], gm[i], pm[i] = disk_margin(cs.plant.take(int(i)), g_i)
        Z.append(z)
        Gr.append(gr)
        St.append(st)
        Al.append(al)
        Gm.append(gm)
        Pm.append(pm)
    return DenseCheck(np.asarray(sets[0].points, float), cg_heights, np.array(Z), np.array(Gr),
                      np.array(St), np.array(Al), np.array(Gm), np.array(Pm))


@dataclasses.dataclass(frozen=True)
class EntryDesign:
    """A fixed set and a schedule tuned along an entry, with their dense checks.

    Attributes
    ----------
    fixed : TuneResult
        Fixed optimum over the tuning samples (every cg height).
    schedule : ScheduleResult
        The schedule (warm-started from ``fixed``) over the same samples.
    design : GainSchedule
        The schedule (``schedule.schedule``).
    check : DenseCheck
        Dense check of the schedule.
    fixed_check : DenseCheck
        Dense check of the fixed set (same conditions).
    n_samples : int
        Tuning samples in all (every cg height), after the exchange steps.
    n_dense : int
        Dense-check conditions along the window (per cg height): ``dense_factor``
        x ``n_samples`` asked, fewer if the trajectory has fewer samples in the
        window (then every one of them).
    exchanges : int
        Exchange steps taken (conditions added from a separate refinement grid).
    description : str
        Case, window and vehicle.
    """

    fixed: object
    schedule: object
    design: GainSchedule
    check: DenseCheck
    fixed_check: DenseCheck
    n_samples: int
    n_dense: int
    exchanges: int
    description: str


def _stack_sets(sets, variable):
    plant = stack_plants([s.plant.take(i) for s in sets for i in range(s.plant.batch_shape[0])])
    x = np.concatenate([np.atleast_1d(schedule_values(s.condition, variable)) for s in sets])
    return plant, x


def design_for_entry(case, n_samples=24, n_nodes=4, variable=DEFAULT_SCHEDULE_VARIABLE,
                     cg_dispersion=CG_DISPERSION, dense_factor=DENSE_FACTOR, program=None,
                     net_tilt="rigid", actuator="series", objective="damping", bounds=None,
                     exchange_steps=3, margins=True, gain_tolerance=1.0, phase_tolerance=0.0,
                     **vehicle_changes):
    """Tune a fixed set and a schedule along a case's entry and check them densely.

    Parameters
    ----------
    case : str
        Entry case.
    n_samples : int
        Tuning samples along the window, at each cg height.
    n_nodes : int
        Schedule nodes (evenly spaced in sample rank, i.e. in time along the window).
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
        Times conditions of a refinement grid (3 x the samples) where the schedule
        does worse than on its samples are added and the schedule re-tuned.
    margins : bool
        Disk margins in the dense check.
    gain_tolerance, phase_tolerance : float
        Robustness of the tuning (factor, rad), as in
        :func:`~rotornet_ctrl.augmentation.tuning.tune`.

    Returns
    -------
    EntryDesign
    """
    from rotornet_ctrl.augmentation import plant as ap

    n_samples = int(v.check_range("n_samples", n_samples, 2, 500))
    dense_factor = int(v.check_range("dense_factor", dense_factor, 5, 100))
    rob = {"gain_tolerance": gain_tolerance, "phase_tolerance": phase_tolerance}
    heights = _cg_heights(case, net_tilt, cg_dispersion, vehicle_changes)
    sets = _condition_sets(case, n_samples, heights, program, net_tilt, vehicle_changes)
    if bounds is None:
        bounds = ap.default_bounds(sets[0].condition)
    plant, x = _stack_sets(sets, variable)
    fixed = tune(plant, bounds, actuator=actuator, objective=objective, **rob)
    xs = np.sort(np.atleast_1d(schedule_values(sets[0].condition, variable)))
    nodes = np.unique(np.quantile(xs, np.linspace(0.0, 1.0, int(n_nodes))))
    sched = tune_schedule(plant, x, nodes, bounds, variable=variable, fixed=fixed,
                          actuator=actuator, objective=objective, **rob)
    # exchange: a refinement grid (3x, offset from the dense check's) between samples
    refine = _condition_sets(case, 3 * n_samples + 1, heights, program, net_tilt,
                             vehicle_changes)
    steps = 0
    for _ in range(int(exchange_steps)):
        worst = []
        for s in refine:
            z, _, _ = evaluate_design(s.plant, s.condition, sched.schedule)
            bad = np.flatnonzero(z < sched.damping_ratio.min())
            worst += [(float(z[i]), s, int(i)) for i in bad]
        if not worst:
            break
        worst.sort(key=lambda t: t[0])
        add = worst[: max(4, len(worst) // 2)]
        plant = stack_plants([plant.take(i) for i in range(plant.batch_shape[0])]
                             + [s.plant.take(i) for _, s, i in add])
        x = np.concatenate([x, [float(schedule_values(s.condition.take(i), variable))
                                for _, s, i in add]])
        # the fixed optimum of the enlarged samples, re-tuned from the previous one
        fixed = tune(plant, bounds, actuator=actuator, objective=objective, coarse=None,
                     extra_starts=(fixed.gains,), **rob)
        # re-tuned from the fixed optimum of the enlarged samples (never worse than it)
        sched = tune_schedule(plant, x, nodes, bounds, variable=variable, fixed=fixed,
                              actuator=actuator, objective=objective, **rob)
        steps += 1
    # dense_factor x the samples asked for; the trajectory's own samples limit it (the
    # cr247-fig17 window holds 121, all of them used from 24 x 5 up): n_dense is what
    # the check got
    check = dense_check(sched.schedule, case, dense_factor * n_samples, heights, program,
                        net_tilt, margins, **vehicle_changes)
    fcheck = dense_check(fixed.gains, case, dense_factor * n_samples, heights, program,
                         net_tilt, False, **vehicle_changes)
    return EntryDesign(fixed, sched, sched.schedule, check, fcheck,
                       int(plant.batch_shape[0]), int(check.t_s.size), steps,
                       sets[0].description)


@dataclasses.dataclass(frozen=True)
class EntryAnswer:
    """What the model says about stabilising an entry window at one vehicle.

    Attributes
    ----------
    design : EntryDesign
    stabilised : bool
        The schedule is stable with positive worst damping on the whole dense check.
    bound_damping_ratio : float or None
        If not: the best worst damping reached at the dense check's worst condition
        alone, from ``starts`` grid starts and the design's own gains there.  Any
        schedule gives that condition one gain set, so no schedule does better there
        than the best single-condition gains: the bound is as good as the local
        searches from those starts find (a best found, not a certificate of the
        global optimum).
    bound_t_s, bound_cg_height_m : float or None
        Where.
    bound_mode : str or None
        The least-damped closed-loop mode there, named by its open-loop origin.
    sweep : tuple of (float, float)
        (cg height m, best single-condition worst damping) over a cg sweep, if
        not stabilised.
    """

    design: EntryDesign
    stabilised: bool
    bound_damping_ratio: float | None = None
    bound_t_s: float | None = None
    bound_cg_height_m: float | None = None
    bound_mode: str | None = None
    sweep: tuple = ()

    def as_dict(self):
        """JSON-ready summary."""
        d = self.design
        return {"stabilised": self.stabilised, "description": d.description,
                "n_samples": d.n_samples, "n_dense": d.n_dense, "exchanges": d.exchanges,
                "schedule_score": d.schedule.score, "fixed_score": d.schedule.fixed_score,
                "dense_worst_damping_ratio": d.check.worst_damping_ratio,
                "dense_n_unstable": d.check.n_unstable,
                "fixed_dense_worst_damping_ratio": d.fixed_check.worst_damping_ratio,
                "fixed_dense_n_unstable": d.fixed_check.n_unstable,
                "bound_damping_ratio": self.bound_damping_ratio, "bound_t_s": self.bound_t_s,
                "bound_cg_height_m": self.bound_cg_height_m, "bound_mode": self.bound_mode,
                "cg_sweep": [list(p) for p in self.sweep]}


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
    ok = d.check.all_stable and d.check.worst_damping_ratio > 0
    if ok:
        return EntryAnswer(d, True)
    a, i = np.unravel_index(np.argmin(d.check.damping_ratio), d.check.damping_ratio.shape)
    h = d.check.cg_heights_m[a]
    veh_changes = {k: x for k, x in design_kwargs.items()
                   if k not in ("n_nodes", "variable", "cg_dispersion", "dense_factor",
                                "program", "net_tilt", "actuator", "objective", "bounds",
                                "exchange_steps", "margins", "gain_tolerance",
                                "phase_tolerance")}
    prog = design_kwargs.get("program")
    nt = design_kwargs.get("net_tilt", "rigid")
    cs = ap.condition_set(case, n_points=d.n_dense, program=prog, net_tilt=nt,
                          **{**veh_changes, "cg_height": h}).subset([int(i)])
    b = design_kwargs.get("bounds") or ap.default_bounds(cs.condition)
    act = design_kwargs.get("actuator", "series")
    # the design's own gains there are a start too, so the bound is never below them
    r = tune(cs.plant, b, actuator=act, starts=starts,
             extra_starts=(gains_at(d.design, cs.condition.take(0)),))
    cl = ap.closed_loop_modes(cs.condition.take(0), r.gains)
    mode = min(cl.modes, key=lambda m: m.damping_ratio).name
    sweep = []
    h0 = float(_cg_heights(case, nt, (), veh_changes)[0])
    for f in sweep_factors:
        c2 = ap.condition_set(case, n_points=d.n_dense, program=prog, net_tilt=nt,
                              **{**veh_changes, "cg_height": h0 * f}).subset([int(i)])
        sweep.append((h0 * f, tune(c2.plant, b, actuator=act,
                                   starts=starts).worst_damping_ratio))
    return EntryAnswer(d, False, r.worst_damping_ratio, float(d.check.t_s[i]), h, mode,
                       tuple(sweep))
