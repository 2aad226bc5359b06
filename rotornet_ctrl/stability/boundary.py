"""Stability boundaries in a plane of two parameters: coarse grid, then bisection.

The search (used for the divergence boundary of CR-247 Fig 37) works on any
vectorised *indicator* ``f(x, y)`` that is positive where the system is unstable
and negative where it is stable, typically a (k-th) largest real part of the
roots (:func:`kth_largest_real_part`).  It

1. evaluates ``f`` on a coarse grid (one batched eigen-solve),
2. brackets every sign change along each grid line in ``y`` (``x`` fixed) and in
   ``x`` (``y`` fixed), and
3. bisects every bracket at once (one batched eigen-solve per step) until it is
   narrower than the tolerance in that direction.

Bisection only needs the sign of ``f``, so it is robust where ``f`` has kinks
(two roots exchanging the lead); with both line families a boundary that runs
nearly parallel to one family is still resolved by the other.  A curve that
wiggles by less than a grid step between two grid lines can be missed: the grid
sets the resolution, the bisection the accuracy, and a test checks the result
against a brute-force fine grid.
"""

import dataclasses

import numpy as np

from rotornet_ctrl._validate import check_finite, check_positive
from rotornet_ctrl.errors import ComputationError

__all__ = [
    "StabilityBoundary",
    "find_boundary",
    "kth_largest_real_part",
    "first_crossing",
]


@dataclasses.dataclass(frozen=True)
class StabilityBoundary:
    """Points on the zero set of a stability indicator in a parameter plane.

    Attributes
    ----------
    x_name, y_name : str
        Parameter names.
    x_unit, y_unit : str
        Their units.
    x, y : numpy.ndarray, shape (n_points,)
        Boundary points, each within ``x_tol`` (points from ``y = const`` lines)
        or ``y_tol`` (points from ``x = const`` lines) of the true zero set.
    along : numpy.ndarray of str, shape (n_points,)
        ``"y"`` for points bisected along a line of constant ``x`` (accurate in
        ``y``), ``"x"`` for points bisected along a line of constant ``y``.
    unstable_above : numpy.ndarray of bool, shape (n_points,)
        True where the unstable side lies at larger ``y`` (``"y"`` points) or
        larger ``x`` (``"x"`` points).
    grid_x, grid_y : numpy.ndarray
        The coarse grid lines.
    grid_indicator : numpy.ndarray, shape (n_x, n_y)
        Indicator on the coarse grid (> 0 unstable).
    x_tol, y_tol : float
        Bisection tolerances (units of ``x`` and ``y``).
    evaluations : int
        Number of indicator evaluations (grid plus bisection).
    """

    x_name: str
    y_name: str
    x_unit: str
    y_unit: str
    x: np.ndarray
    y: np.ndarray
    along: np.ndarray
    unstable_above: np.ndarray
    grid_x: np.ndarray
    grid_y: np.ndarray
    grid_indicator: np.ndarray
    x_tol: float
    y_tol: float
    evaluations: int

    def critical_y(self):
        """First stable-to-unstable crossing in ``y`` on each ``x`` grid line.

        Returns
        -------
        x : numpy.ndarray
            Grid ``x`` values that have such a crossing.
        y : numpy.ndarray
            The lowest ``y`` (units of ``y``) at which the system turns unstable
            with ``y`` increasing from the grid's lowest value, where it is stable.
        """
        xs, ys = [], []
        for xv in self.grid_x:
            sel = (self.along == "y") & (self.x == xv) & self.unstable_above
            if sel.any():
                xs.append(xv)
                ys.append(self.y[sel].min())
        return np.asarray(xs), np.asarray(ys)

    def curve(self):
        """All boundary points ordered along ``x`` (then ``y``), as ``(x, y)``."""
        order = np.lexsort((self.y, self.x))
        return self.x[order], self.y[order]


def kth_largest_real_part(w, k=1, neutral_tol=None):
    """Return the k-th largest real part of each row of roots (1/s).

    Positive exactly when at least ``k`` roots are in the right half-plane, so
    it indicates "more than ``k - 1`` unstable roots": with a known mild
    instability of ``k - 1`` roots present everywhere, its zero set is the
    boundary of a further instability.

    Parameters
    ----------
    w : array_like, shape (..., n)
        Roots (1/s).
    k : int, optional
        Rank (1 = largest).
    neutral_tol : float, optional
        Roots with ``|lambda|`` below this (1/s) are left out (structurally
        neutral roots such as a free position coordinate).

    Returns
    -------
    numpy.ndarray, shape (...)

    Examples
    --------
    >>> float(kth_largest_real_part([-1.0, 0.2, 0.5], k=2))
    0.2
    """
    w = np.asarray(w, dtype=complex)
    if int(k) != k or k < 1 or k > w.shape[-1]:
        raise ValueError(f"k = {k!r} must be an integer in 1..{w.shape[-1]}")
    re = w.real.copy()
    if neutral_tol is not None:
        re[np.abs(w) < neutral_tol] = -np.inf
    re = -np.sort(-re, axis=-1)
    out = re[..., int(k) - 1]
    if np.any(np.isneginf(out)):
        raise ComputationError(f"fewer than {k} roots remain after leaving out the neutral ones")
    return out


def _bisect(indicator, lo, hi, f_lo, fixed, fixed_is_x, tol, max_iter):
    """Vectorised bisection of brackets [lo, hi] (sign(f(lo)) != sign(f(hi)))."""
    lo = lo.astype(float).copy()
    hi = hi.astype(float).copy()
    s_lo = np.sign(f_lo)
    n_eval = 0
    for _ in range(max_iter):
        if np.all(hi - lo <= tol):
            break
        mid = 0.5 * (lo + hi)
        f = indicator(fixed, mid) if fixed_is_x else indicator(mid, fixed)
        f = np.asarray(f, float)
        n_eval += f.size
        if not np.all(np.isfinite(f)):
            raise ComputationError("the stability indicator returned a non-finite value")
        same = np.sign(f) == s_lo
        lo = np.where(same, mid, lo)
        hi = np.where(same, hi, mid)
    else:
        if not np.all(hi - lo <= tol):
            raise ComputationError(f"bisection did not reach tolerance {tol:g} in {max_iter} steps")
    return 0.5 * (lo + hi), n_eval


def _brackets(F, axis):
    """Index pairs of sign changes of F along ``axis``; returns (i_line, j_lower)."""
    s = np.sign(F)
    if axis == 1:
        ch = s[:, :-1] * s[:, 1:] <= 0
        ch &= ~((s[:, :-1] == 0) & (s[:, 1:] == 0))
        return np.nonzero(ch)
    ch = s[:-1, :] * s[1:, :] <= 0
    ch &= ~((s[:-1, :] == 0) & (s[1:, :] == 0))
    j, i = np.nonzero(ch.T)
    return j, i


def find_boundary(indicator, x_grid, y_grid, x_tol, y_tol, x_name="x", y_name="y",
                  x_unit="", y_unit="", lines="both", max_iter=80):
    """Locate the zero set of a stability indicator in the ``(x, y)`` plane.

    Parameters
    ----------
    indicator : callable
        ``indicator(X, Y) -> F`` for arrays ``X, Y`` of one shape (units of
        ``x`` and ``y``), ``F`` of that shape: > 0 unstable, < 0 stable (for
        example the largest real part of the roots, 1/s).
    x_grid, y_grid : array_like, 1-D, increasing
        Coarse grid lines (units of ``x`` and ``y``).
    x_tol, y_tol : float
        Tolerances of the bisection along ``x`` and along ``y`` (> 0).
    x_name, y_name, x_unit, y_unit : str, optional
        Labels carried into the result.
    lines : {"both", "y", "x"}, optional
        Bisect along lines of constant ``x`` (``"y"``), of constant ``y``
        (``"x"``), or both.
    max_iter : int, optional
        Bisection steps at most.

    Returns
    -------
    StabilityBoundary

    Raises
    ------
    ValueError
        For non-increasing grids or non-positive tolerances.
    ComputationError
        If the indicator is non-finite or bisection stalls.

    Examples
    --------
    The unit circle as the boundary of ``x^2 + y^2 - 1``:

    >>> import numpy as np
    >>> b = find_boundary(lambda x, y: x**2 + y**2 - 1, np.linspace(0, 0.9, 4),
    ...                   np.linspace(0, 2, 5), 1e-6, 1e-6, lines="y")
    >>> np.allclose(b.y, np.sqrt(1 - b.x**2), atol=1e-6)
    True
    """
    xg = np.asarray(check_finite("x_grid", x_grid), float)
    yg = np.asarray(check_finite("y_grid", y_grid), float)
    for nm, g in (("x_grid", xg), ("y_grid", yg)):
        if g.ndim != 1 or g.size < 2 or np.any(np.diff(g) <= 0):
            raise ValueError(f"{nm} must be 1-D, increasing, with at least 2 values")
    x_tol = check_positive("x_tol", x_tol, x_unit)
    y_tol = check_positive("y_tol", y_tol, y_unit)
    if lines not in ("both", "x", "y"):
        raise ValueError(f"lines = {lines!r} is not one of 'both', 'x', 'y'")
    X, Y = np.meshgrid(xg, yg, indexing="ij")
    F = np.asarray(indicator(X, Y), float)
    if F.shape != X.shape:
        raise ComputationError(f"indicator returned shape {F.shape}; {X.shape} was expected")
    if not np.all(np.isfinite(F)):
        raise ComputationError("the stability indicator returned a non-finite value on the grid")
    n_eval = F.size
    xs, ys, along, up = [], [], [], []
    if lines in ("both", "y"):
        i, j = _brackets(F, axis=1)
        if i.size:
            yb, n = _bisect(indicator, yg[j], yg[j + 1], F[i, j], xg[i], True, y_tol, max_iter)
            n_eval += n
            xs.append(xg[i])
            ys.append(yb)
            along.append(np.full(i.size, "y"))
            up.append(F[i, j + 1] > F[i, j])
    if lines in ("both", "x"):
        j, i = _brackets(F, axis=0)
        if i.size:
            xb, n = _bisect(indicator, xg[i], xg[i + 1], F[i, j], yg[j], False, x_tol, max_iter)
            n_eval += n
            xs.append(xb)
            ys.append(yg[j])
            along.append(np.full(i.size, "x"))
            up.append(F[i + 1, j] > F[i, j])
    def cat(parts, dt):
        return np.concatenate(parts) if parts else np.zeros(0, dt)

    return StabilityBoundary(
        x_name, y_name, x_unit, y_unit,
        cat(xs, float), cat(ys, float), cat(along, "<U1"), cat(up, bool),
        xg, yg, F, float(x_tol), float(y_tol), int(n_eval),
    )


def first_crossing(values, f):
    """First stable-to-unstable crossing of sampled ``f`` (linear interpolation).

    A brute-force reference for tests: ``f`` sampled finely along one line.

    Parameters
    ----------
    values : array_like, shape (n,)
        Increasing sample positions.
    f : array_like, shape (n,)
        Indicator samples (> 0 unstable).

    Returns
    -------
    float or None
        Position of the first sign change from <= 0 to > 0, or None if none.

    Examples
    --------
    >>> first_crossing([0.0, 1.0, 2.0], [-1.0, -0.5, 0.5])
    1.5
    """
    v = np.asarray(values, float)
    f = np.asarray(f, float)
    idx = np.nonzero((f[:-1] <= 0) & (f[1:] > 0))[0]
    if idx.size == 0:
        return None
    k = idx[0]
    return float(v[k] - f[k] * (v[k + 1] - v[k]) / (f[k + 1] - f[k]))
