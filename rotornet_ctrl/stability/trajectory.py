"""Frozen-time modes along an entry trajectory.

At each chosen point of a trajectory from :mod:`rotornet_ctrl.entry`, the flight
condition (spin rate, coning angle, dynamic pressure, deceleration, speed) is
frozen and the modes of the 8-DOF linear model are computed and named by shape
(:func:`rotornet_ctrl.stability.rotornet.analyse`).  Frozen-time roots are a
guide, not a proof: they are meaningful where the condition changes slowly
against the mode's own time scale, which the result reports as the ratio of the
mode's time to double or halve to the time the trajectory takes to change its
dynamic pressure by a factor e.
"""

import dataclasses

import numpy as np
from scipy.optimize import linear_sum_assignment

from rotornet_ctrl import dynamics
from rotornet_ctrl._json import finite_or_null
from rotornet_ctrl.stability import modes as _modes
from rotornet_ctrl.stability import rotornet as _rn
from rotornet_ctrl.stability import naming as _naming
from rotornet_ctrl.stability import tracking as _tracking
from rotornet_ctrl.stability import verdict as _verdict

# A coalesced pair is two of the slow whirls past their collision: nutation and
# precession with flap-only net tilt, spiral and nutation with rigid net tilt (which
# of them grows is not defined by the shape), so its names cast no vote for a branch
# name and do not count as a disagreement.
_COALESCED = ("divergence (growing)", "divergence (decaying)")

__all__ = ["TrajectoryStability", "trajectory_modes"]


@dataclasses.dataclass(frozen=True)
class TrajectoryStability:
    """Frozen-time modes at points along an entry.

    Attributes
    ----------
    indices : numpy.ndarray of int
        Trajectory sample indices analysed.
    t : numpy.ndarray
        Time (s).
    h : numpy.ndarray
        Altitude (m).
    names : tuple of str
        Branch names (columns of the arrays below), vehicle modes first.  Each
        root is followed continuously along the entry (MAC tracking) and the
        branch takes the shape name it has at most points.
    eigenvalues : numpy.ndarray, shape (n_points, n_modes), complex
        Complex-form root of each branch (1/s).
    growth_rate_per_s : numpy.ndarray, shape (n_points, n_modes)
        ``Re`` of the roots (1/s).
    frequency_per_rev : numpy.ndarray, shape (n_points, n_modes)
        Signed ``Im / omega`` (cycles/rev, + forward whirl).
    max_growth_rate_per_s : numpy.ndarray, shape (n_points,)
        Largest growth rate over the vehicle modes (1/s).
    least_stable_index : int
        Position (in ``indices``) of the largest ``max_growth_rate_per_s``.
    least_stable_mode : str
        The shape name of the root that has it at that point (for example
        ``"divergence (growing)"`` once nutation and precession have coalesced).
    q_e_folding_time_s : numpy.ndarray, shape (n_points,)
        ``q / |dq/dt|`` (s): how fast the frozen condition changes.
    missing : tuple of (int, str)
        (point, branch name) pairs where the root's own shape name at that point
        differs from its branch name (veering; coalescence is not counted).
    """

    indices: np.ndarray
    t: np.ndarray
    h: np.ndarray
    names: tuple
    eigenvalues: np.ndarray
    growth_rate_per_s: np.ndarray
    frequency_per_rev: np.ndarray
    max_growth_rate_per_s: np.ndarray
    least_stable_index: int
    least_stable_mode: str
    q_e_folding_time_s: np.ndarray
    missing: tuple

    def as_dict(self):
        """JSON-ready dict: per-mode series and the least stable point."""
        k = self.least_stable_index
        out = {
            "time_s": self.t,
            "altitude_m": self.h,
            "max_growth_rate_per_s": self.max_growth_rate_per_s,
            "least_stable_time_s": float(self.t[k]),
            "least_stable_altitude_m": float(self.h[k]),
            "least_stable_mode": self.least_stable_mode,
            "least_stable_growth_rate_per_s": float(self.max_growth_rate_per_s[k]),
            "modes": {},
        }
        for j, n in enumerate(self.names):
            g = self.growth_rate_per_s[:, j]
            f = self.frequency_per_rev[:, j]
            out["modes"][n] = {
                "growth_rate_per_s": [finite_or_null(x) for x in g],
                "frequency_per_rev": [finite_or_null(x) for x in f],
            }
        return out

    def plot(self, fig=None, **kwargs):
        """Growth rate and frequency of each mode along the entry (two panels).

        A thin call into :func:`rotornet_ctrl.plots.stability.plot_trajectory_stability`
        (matplotlib is imported only now); ``fig`` and ``kwargs`` go to it.  Returns
        the figure.
        """
        from rotornet_ctrl.plots import stability as _plots

        return _plots.plot_trajectory_stability(self, fig=fig, **kwargs)


def trajectory_modes(result, indices=None, n_points=60, vehicle=None):
    """Frozen-time modes at points along an entry trajectory.

    Parameters
    ----------
    result : entry result
        A trajectory from :mod:`rotornet_ctrl.entry` (arrays ``t``, ``h``, ``q``
        ..., read through ``dynamics.FlightCondition.from_trajectory_point``).
    indices : array_like of int, optional
        Sample indices to analyse (default: ``n_points`` spread evenly in time).
    n_points : int, optional
        Number of points when ``indices`` is not given.
    vehicle : FlightCondition, optional
        Whose vehicle (``vehicle.vehicle()``) flies the trajectory (default
        ``report_default``'s; a case's: :func:`rotornet_ctrl.flight_cases.
        case_vehicle`); each point takes the trajectory's coning, spin and speed
        and the linear model's own equilibrium
        (``FlightCondition.from_trajectory_point``).

    Returns
    -------
    TrajectoryStability

    Raises
    ------
    ValueError
        For indices outside the trajectory or ``n_points < 2``.
    ComputationError
        If no point could be analysed.
    """
    t_all = np.asarray(result.t, float)
    n = t_all.size
    if indices is None:
        if int(n_points) != n_points or n_points < 2:
            raise ValueError(f"n_points = {n_points!r} must be an integer >= 2")
        idx = np.unique(np.searchsorted(t_all, np.linspace(t_all[0], t_all[-1], int(n_points))))
        idx = idx[idx < n]
    else:
        idx = np.asarray(indices, int)
        if idx.ndim != 1 or idx.size < 1 or idx.min() < -n or idx.max() >= n:
            raise ValueError(f"indices must be 1-D within 0..{n - 1}")
        idx = idx % n
    veh = (vehicle or dynamics.FlightCondition.report_default()).vehicle()
    conds = [dynamics.FlightCondition.from_trajectory_point(result, int(i), **veh) for i in idx]
    fam = _naming.complex_families()
    cnames = tuple(dynamics.COMPLEX_COORDINATES)
    W, V, point_names, omegas = [], [], [], []
    for c in conds:
        A, mdiag = _rn.complex_matrix(c)
        n_ignorable = _verdict.ignorable_states(A)
        w, v = _modes.eigen(A)
        om = float(c.spin_rate)
        recs = [_modes.mode_record(w[k], v[:, k], cnames, om, mdiag, complex_form=True,
                                   name=f"mode {k + 1}") for k in range(w.size)]
        named = _naming.name_modes(recs, fam, om, path_root=float(_rn.path_root(c)))
        W.append(w)
        V.append(v)
        point_names.append([m.name for m in named])
        omegas.append(om)
    W = np.array(W)
    V = np.array(V)
    omegas = np.array(omegas)
    # Follow each root continuously along the entry (MAC + root distance), then give
    # each branch the name its shape has at most points (an assignment, so names stay
    # unique): where modes veer (hub and net flap exchange character at high coning)
    # a point-by-point naming would jump between branches.
    tracked, perm = _tracking.track_roots(W, V)
    labels = sorted(n for n in {n for row in point_names for n in row} - set(_COALESCED)
                    if n in _naming.MODE_NAMES)
    counts = np.zeros((W.shape[1], len(labels)))
    for i, row in enumerate(point_names):
        for j in range(W.shape[1]):
            nm = row[perm[i, j]]
            if nm in labels:
                counts[j, labels.index(nm)] += 1
    r_, c_ = linear_sum_assignment(-counts)
    branch = [f"unnamed branch {j + 1}" for j in range(W.shape[1])]
    for j, k in zip(r_, c_, strict=False):
        branch[j] = labels[k]
    order = [n for n in _naming.MODE_NAMES if n in branch and n not in _naming.NOT_MODES]
    order += [n for n in branch if n not in order and n not in _naming.NOT_MODES]
    order += [n for n in _naming.NOT_MODES if n in branch]
    cols = [branch.index(n) for n in order]
    names = tuple(order)
    E = tracked[:, cols]
    F = E.imag / omegas[:, None]
    G = E.real
    # the one verdict (stability.verdict): every root but the ignorable lateral
    # position's exact zero counts, whatever its branch is called
    live = ~_verdict.neutral_mask(E, n_ignorable)
    Gv = np.where(live, G, -np.inf)
    gmax = Gv.max(axis=1)
    k = int(np.argmax(gmax))
    worst_col = int(np.argmax(Gv[k]))
    # the point's own shape name of that root (e.g. "divergence (growing)")
    worst = point_names[k][perm[k, cols[worst_col]]]
    # points where the shape names disagree with the branch names
    missing = tuple((i, names[j]) for i in range(len(idx)) for j in range(len(names))
                    if point_names[i][perm[i, cols[j]]] not in _COALESCED
                    and point_names[i][perm[i, cols[j]]] != names[j])
    q = np.asarray(result.q, float)
    dq = np.gradient(q, t_all)
    with np.errstate(divide="ignore"):
        tq = np.where(dq != 0, q / np.abs(np.where(dq != 0, dq, 1.0)), np.inf)[idx]
    return TrajectoryStability(
        indices=idx, t=t_all[idx], h=np.asarray(result.h, float)[idx], names=names,
        eigenvalues=E, growth_rate_per_s=G, frequency_per_rev=F, max_growth_rate_per_s=gmax,
        least_stable_index=k, least_stable_mode=worst, q_e_folding_time_s=tq,
        missing=tuple(missing),
    )
