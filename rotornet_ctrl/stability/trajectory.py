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

from rotornet_ctrl import dynamics
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.stability import rotornet as _rn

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
        Mode names (columns of the arrays below), vehicle modes first.
    eigenvalues : numpy.ndarray, shape (n_points, n_modes), complex
        Complex-form root of each named mode (1/s); NaN where a point has no
        root of that name (recorded in ``missing``).
    growth_rate_per_s : numpy.ndarray, shape (n_points, n_modes)
        ``Re`` of the roots (1/s).
    frequency_per_rev : numpy.ndarray, shape (n_points, n_modes)
        Signed ``Im / omega`` (cycles/rev, + forward whirl).
    max_growth_rate_per_s : numpy.ndarray, shape (n_points,)
        Largest growth rate over the vehicle modes (1/s).
    least_stable_index : int
        Position (in ``indices``) of the largest ``max_growth_rate_per_s``.
    least_stable_mode : str
        The mode that has it.
    q_e_folding_time_s : numpy.ndarray, shape (n_points,)
        ``q / |dq/dt|`` (s): how fast the frozen condition changes.
    missing : tuple of (int, str)
        (point, mode name) pairs where the naming did not find that mode.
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
                "growth_rate_per_s": [None if not np.isfinite(x) else float(x) for x in g],
                "frequency_per_rev": [None if not np.isfinite(x) else float(x) for x in f],
            }
        return out


def trajectory_modes(result, indices=None, n_points=60, condition=None):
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
    condition : callable, optional
        ``condition(result, index) -> FlightCondition`` (default
        ``dynamics.FlightCondition.from_trajectory_point``); lets a caller
        change a design parameter (hub radius, cg height) along the whole entry.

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
    build = condition or dynamics.FlightCondition.from_trajectory_point
    results = [_rn.analyse(build(result, int(i))) for i in idx]
    names = [m for m in _rn.MODE_NAMES if m not in _rn.NOT_MODES]
    names += [m for m in _rn.NOT_MODES]
    seen = {m.name for r in results for m in r.modes}
    names = tuple(m for m in names if m in seen)
    E = np.full((idx.size, len(names)), np.nan + 1j * np.nan)
    F = np.full((idx.size, len(names)), np.nan)
    missing = []
    for i, r in enumerate(results):
        by = {m.name: m for m in r.modes}
        for j, nm in enumerate(names):
            if nm in by:
                E[i, j] = by[nm].eigenvalue
                F[i, j] = by[nm].eigenvalue.imag / r.spin_rate
            else:
                missing.append((i, nm))
    vehicle = [j for j, nm in enumerate(names) if nm not in _rn.NOT_MODES]
    if not vehicle:
        raise ComputationError("no vehicle mode was named at any trajectory point")
    G = E.real
    Gv = np.where(np.isfinite(G[:, vehicle]), G[:, vehicle], -np.inf)
    gmax = Gv.max(axis=1)
    if not np.all(np.isfinite(gmax)):
        raise ComputationError("a trajectory point has no named vehicle mode")
    k = int(np.argmax(gmax))
    worst = names[vehicle[int(np.argmax(Gv[k]))]]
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
