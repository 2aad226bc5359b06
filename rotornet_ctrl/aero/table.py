"""Cached table of the coned net's Newtonian coefficients over hub coning and incidence.

:func:`aero_table` solves the coned equilibrium on the coned-net table's grid of
hub angles (:func:`rotornet_ctrl.net.solve_coned_at_beta`, continuation in
beta_b), integrates the Newtonian pressure at each angle of attack of its own
grid (:func:`rotornet_ctrl.aero.newtonian.coned_net_coefficients`) and keeps the
result in memory and on disk, in the coned-net cache folder
(:func:`rotornet_ctrl.net.cache_dir`).  The key hashes the coned-net table's
own key (design, grid, solver tolerance, solver sources, numpy/scipy versions:
:func:`rotornet_ctrl.net.cache_key`) with the source of the modules here
(:data:`AERO_MODULES`) and the incidence grid, so a change of either physics
makes a new table.  A file that does not match is recomputed and overwritten.

Interpolation: bicubic splines (scipy ``RectBivariateSpline``) over beta_b and
alpha, the alpha grid mirrored to negative incidence with each quantity's parity
(C_D, C_A even; C_L, C_N, C_m, centre of pressure odd), so the slopes at alpha = 0
are those symmetry requires.  Outside the grid: ValueError naming the range.
"""

from __future__ import annotations

import bisect
import dataclasses
import functools
import hashlib
import importlib.util
import json
import math
import os
import tempfile
import zipfile
from pathlib import Path

import numpy as np
from scipy.interpolate import RectBivariateSpline

from rotornet_ctrl import _validate as v
from rotornet_ctrl.aero.heating import upstream_rim_heating_ratio
from rotornet_ctrl.aero.newtonian import coned_net_coefficients
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.net import STANDARD_NET, NetDesign, cache_dir, solve_coned_at_beta
from rotornet_ctrl.net import cache_key as net_cache_key
from rotornet_ctrl.net.table import DEFAULT_BETA_MAX, DEFAULT_N_POINTS

__all__ = ["AeroTable", "AeroSlice", "aero_table", "build_aero_table", "aero_cache_key",
           "aero_cache_path",
           "AERO_MODULES", "DEFAULT_ALPHA_MAX", "DEFAULT_N_ALPHA"]

#: Largest tabulated angle of attack (rad): 40 deg, so that alpha + beta_b <= 90 deg
#: over the default hub-angle range (50 deg) and the local shadow rule is exact.
DEFAULT_ALPHA_MAX = math.radians(40.0)
#: Incidence grid points (1 deg spacing).
DEFAULT_N_ALPHA = 41

#: Modules (besides the coned-net solver, keyed through its own key) whose source
#: is part of this table's key.
AERO_MODULES = ("rotornet_ctrl.aero.newtonian", "rotornet_ctrl.aero.heating",
                "rotornet_ctrl.aero.table")

_FIELDS = {  # name -> parity in alpha
    "drag": +1, "lift": -1, "axial_force": +1, "normal_force": -1, "moment": -1,
    "center_of_pressure": -1,
}
_EXTRA = ("rim_heating_ratio", "lift_to_drag_ratio")
_PARITY_EXTRA = {"rim_heating_ratio": +1, "lift_to_drag_ratio": -1}


@dataclasses.dataclass(frozen=True)
class AeroTable:
    """Newtonian coefficients of the coned net on a (beta_b, alpha) grid, with interpolation.

    Attributes
    ----------
    design : NetDesign
        The net.
    beta_hub : numpy.ndarray
        Hub coning angles (rad).
    alpha : numpy.ndarray
        Angles of attack, spin axis to flow (rad).
    drag, lift, axial_force, normal_force, moment, center_of_pressure : numpy.ndarray
        Shape (n_beta, n_alpha): C_D, C_L, C_A, C_N, C_m about the hub (over
        q pi R^3) and the centre of pressure over R (see
        :class:`rotornet_ctrl.aero.AeroCoefficients`).
    rim_heating_ratio : numpy.ndarray
        Shape (n_beta, n_alpha): upstream-rim heating over its axial-flow value
        (:func:`rotornet_ctrl.aero.heating.upstream_rim_heating_ratio` at the rim's
        coning angle).
    lift_to_drag_ratio : numpy.ndarray
        lift / drag on the grid (computed from them when not given).
    beta_rim : numpy.ndarray
        Rim coning angle at each hub angle (rad).
    """

    design: NetDesign
    beta_hub: np.ndarray
    alpha: np.ndarray
    drag: np.ndarray
    lift: np.ndarray
    axial_force: np.ndarray
    normal_force: np.ndarray
    moment: np.ndarray
    center_of_pressure: np.ndarray
    rim_heating_ratio: np.ndarray
    beta_rim: np.ndarray
    lift_to_drag_ratio: np.ndarray = None
    _splines: dict = dataclasses.field(init=False, repr=False, compare=False)
    _bmax: float = dataclasses.field(init=False, repr=False, compare=False)
    _amax: float = dataclasses.field(init=False, repr=False, compare=False)

    def __post_init__(self):
        b, a = np.asarray(self.beta_hub, float), np.asarray(self.alpha, float)
        if self.lift_to_drag_ratio is None:
            object.__setattr__(self, "lift_to_drag_ratio",
                               np.asarray(self.lift, float) / np.asarray(self.drag, float))
        if a[0] != 0.0 or np.any(np.diff(a) <= 0) or np.any(np.diff(b) <= 0):
            raise ComputationError("aero table grid must increase, alpha from 0")
        am = np.concatenate([-a[:0:-1], a])
        spl = {}
        for name, parity in list(_FIELDS.items()) + list(_PARITY_EXTRA.items()):
            y = np.asarray(getattr(self, name), float)
            if y.shape != (b.size, a.size) or not np.all(np.isfinite(y)):
                raise ComputationError(f"aero table {name} has a bad shape or non-finite values")
            ym = np.concatenate([parity * y[:, :0:-1], y], axis=1)
            spl[name] = RectBivariateSpline(b, am, ym, kx=3, ky=3)
        object.__setattr__(self, "_splines", spl)
        object.__setattr__(self, "_bmax", float(b[-1]))
        object.__setattr__(self, "_amax", float(a[-1]))

    @property
    def beta_max(self):
        """Largest tabulated hub coning angle (rad)."""
        return float(self.beta_hub[-1])

    @property
    def alpha_max(self):
        """Largest tabulated angle of attack (rad)."""
        return float(self.alpha[-1])

    def _check(self, beta_hub, alpha):
        # scalar fast path (numpy floats are floats; NaN fails the comparisons)
        if not (isinstance(beta_hub, float) and 0.0 <= beta_hub <= self._bmax):
            beta_hub = v.check_range("beta_hub", beta_hub, 0.0, self.beta_max, "rad")
        if not (isinstance(alpha, float) and 0.0 <= alpha <= self._amax):
            alpha = v.check_range("angle_of_attack", alpha, 0.0, self.alpha_max, "rad")
        return beta_hub, alpha

    def value(self, name, beta_hub, alpha):
        """Return one tabulated quantity at (beta_b, alpha) (rad, rad).

        Parameters
        ----------
        name : str
            ``drag``, ``lift``, ``axial_force``, ``normal_force``, ``moment``,
            ``center_of_pressure``, ``rim_heating_ratio`` or ``lift_to_drag_ratio``
        (L/D tabulated and splined itself, within spline error of lift/drag).
        beta_hub : float or array_like
            Hub coning angle (rad), in [0, beta_max].
        alpha : float or array_like
            Angle of attack (rad), in [0, alpha_max].

        Returns
        -------
        float or numpy.ndarray
        """
        if name not in self._splines:
            raise ValueError(f"name = {name!r} is not one of {', '.join(self._splines)}")
        b, a = self._check(beta_hub, alpha)
        y = self._splines[name].ev(b, a)
        return float(y) if np.ndim(y) == 0 else y

    def lift_to_drag_and_slope(self, beta_hub, alpha):
        """Return (L/D, d(L/D)/d alpha (1/rad)) at (beta_b, alpha) from the L/D spline."""
        b, a = self._check(beta_hub, alpha)
        spl = self._splines["lift_to_drag_ratio"]
        return float(spl.ev(b, a)), float(spl.ev(b, a, dy=1))

    def at_coning(self, beta_hub):
        """Return the :class:`AeroSlice` at a hub coning angle (rad), memoised for the last one."""
        memo = self.__dict__.get("_slice")
        if memo is None or memo.beta_hub != beta_hub:
            memo = AeroSlice(self, beta_hub)
            object.__setattr__(self, "_slice", memo)
        return memo

    def lift_to_drag(self, beta_hub, alpha):
        """Return L/D at (beta_b, alpha) (rad, rad)."""
        return self.value("lift", beta_hub, alpha) / self.value("drag", beta_hub, alpha)

    def max_lift_to_drag(self, beta_hub, alpha_max):
        """Return the L/D at the largest allowed incidence (L/D grows with alpha here).

        Parameters
        ----------
        beta_hub : float
            Hub coning angle (rad).
        alpha_max : float
            Allowed angle of attack (rad), <= the table's.
        """
        return self.lift_to_drag(beta_hub, alpha_max)

    def alpha_for_lift_to_drag(self, beta_hub, lift_to_drag):
        """Return the angle of attack (rad) giving |L/D| at hub angle beta_b (rad).

        L/D increases monotonically with alpha on the tabulated range (a test);
        solved by bisection to 1e-10 rad.

        Raises
        ------
        ValueError
            If |L/D| exceeds what the table's largest incidence gives.
        """
        target = abs(float(lift_to_drag))
        top = self.lift_to_drag(beta_hub, self._amax)
        if target > top:
            raise ValueError(
                f"lift_to_drag = {lift_to_drag:.6g} exceeds {top:.4g}, the L/D at the table's "
                f"largest incidence ({math.degrees(self.alpha_max):.4g} deg) at beta_hub = "
                f"{math.degrees(beta_hub):.4g} deg")
        lo, hi = 0.0, self.alpha_max
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            if self.lift_to_drag(beta_hub, mid) < target:
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)


class AeroSlice:
    """The table at one hub coning angle, as fast scalar functions of alpha.

    Cubic Hermite interpolation on a 0.25 deg grid of values and alpha-slopes taken
    from the table's splines, in plain ``math``: the simulator's per-step lookups when
    the coning is constant.  The splines are cubic in alpha between their knots (the
    1 deg grid), and each 0.25 deg cell lies inside one knot interval, so the Hermite
    cubics are the spline itself to rounding (a test).  Each cell's cubic is kept as
    its power-series coefficients in the cell's own coordinate s = alpha/h - i (Horner,
    direct cell index: no search).

    Parameters
    ----------
    table : AeroTable
        The table.
    beta_hub : float
        Hub coning angle (rad).
    """

    _STEP = math.radians(0.25)

    def __init__(self, table, beta_hub):
        b, _ = table._check(float(beta_hub), 0.0)
        self.beta_hub = b
        self.alpha_max = table.alpha_max
        n = int(math.ceil(self.alpha_max / self._STEP))
        self._h = self.alpha_max / n
        grid = np.linspace(0.0, self.alpha_max, n + 1)
        bb = np.full_like(grid, b)
        self._coef = {}
        nodes = {}
        for name in ("drag", "lift_to_drag_ratio"):
            spl = table._splines[name]
            y = nodes[name] = spl.ev(bb, grid)
            m = spl.ev(bb, grid, dy=1) * self._h  # slopes per cell width
            y0, y1, m0, m1 = y[:-1], y[1:], m[:-1], m[1:]
            # the Hermite cubic y0 H00 + m0 H10 + y1 H01 + m1 H11 in powers of s
            c = np.stack([y0, m0, 3.0 * (y1 - y0) - 2.0 * m0 - m1,
                          2.0 * (y0 - y1) + m0 + m1], axis=1)
            self._coef[name] = [tuple(row) for row in c.tolist()]
        #: L/D at the grid points (increasing: the inverse's cell search)
        self._ld_nodes = nodes["lift_to_drag_ratio"].tolist()
        self._cd, self._ld = self._coef["drag"], self._coef["lift_to_drag_ratio"]
        self._last = n - 1

    def _cell(self, alpha):
        if not 0.0 <= alpha <= self.alpha_max:
            raise ValueError(f"angle_of_attack = {alpha:.6g} rad is outside the allowed range "
                             f"[0, {self.alpha_max:.6g}] rad")
        x = alpha / self._h
        i = int(x)
        if i > self._last:
            i = self._last
        return i, x - i

    def _eval(self, name, alpha, slope=False):
        i, t = self._cell(alpha)
        c0, c1, c2, c3 = self._coef[name][i]
        val = c0 + t * (c1 + t * (c2 + t * c3))
        if not slope:
            return val
        return val, (c1 + t * (2.0 * c2 + 3.0 * t * c3)) / self._h

    def drag(self, alpha):
        """C_D at alpha (rad), alpha in [0, alpha_max]."""
        return self._eval("drag", alpha)

    def alpha_for_lift_to_drag(self, target):
        """Incidence alpha (rad) in [0, alpha_max] where this slice's L/D is ``target`` (-).

        The inverse of :meth:`lift_to_drag` (L/D increases with alpha on the table, a
        test): the interval by bisection of the grid values, then Newton on its cubic
        from the chord's root (the chord misses by ~1e-5 rad on a 0.25 deg interval, so
        two steps reach rounding).  Out of range: 0 or alpha_max.
        """
        y = self._ld_nodes
        if target <= y[0]:
            return 0.0
        if target >= y[-1]:
            return self.alpha_max
        i = bisect.bisect_right(y, target) - 1
        if i > self._last:
            i = self._last
        c0, c1, c2, c3 = self._ld[i]
        t = (target - c0) / (y[i + 1] - c0)
        # two Newton steps, each kept in the cell [0, 1] (written out: the simulator's
        # per-evaluation inverse)
        t -= (c0 + t * (c1 + t * (c2 + t * c3)) - target) / (c1 + t * (2.0 * c2 + 3.0 * t * c3))
        t = 0.0 if t < 0.0 else (1.0 if t > 1.0 else t)
        t -= (c0 + t * (c1 + t * (c2 + t * c3)) - target) / (c1 + t * (2.0 * c2 + 3.0 * t * c3))
        t = 0.0 if t < 0.0 else (1.0 if t > 1.0 else t)
        return (i + t) * self._h

    def drag_and_lift_to_drag(self, alpha):
        """(C_D, L/D) at alpha (rad) in one pass (the simulator's per-evaluation pair)."""
        if not 0.0 <= alpha <= self.alpha_max:
            self._cell(alpha)  # raises, naming the range
        x = alpha / self._h  # (_cell written out: one call fewer per evaluation)
        i = int(x)
        if i > self._last:
            i = self._last
        t = x - i
        d0, d1, d2, d3 = self._cd[i]
        l0, l1, l2, l3 = self._ld[i]
        return d0 + t * (d1 + t * (d2 + t * d3)), l0 + t * (l1 + t * (l2 + t * l3))

    def lift_to_drag(self, alpha):
        """L/D at alpha (rad)."""
        return self._eval("lift_to_drag_ratio", alpha)

    def lift_to_drag_and_slope(self, alpha):
        """(L/D, d(L/D)/d alpha (1/rad)) at alpha (rad)."""
        return self._eval("lift_to_drag_ratio", alpha, slope=True)


def build_aero_table(design=STANDARD_NET, *, beta_max=DEFAULT_BETA_MAX, n_beta=DEFAULT_N_POINTS,
                     alpha_max=DEFAULT_ALPHA_MAX, n_alpha=DEFAULT_N_ALPHA):
    """Solve and integrate the table (no cache).

    Parameters
    ----------
    design : NetDesign, optional
        The net.
    beta_max : float, optional
        Largest hub coning angle (rad), default the coned table's 50 deg.
    n_beta : int, optional
        Hub-angle grid points (default the coned table's 51).
    alpha_max : float, optional
        Largest angle of attack (rad), in (0, 90 deg - beta_max]; default 40 deg.
    n_alpha : int, optional
        Incidence grid points (>= 4).

    Returns
    -------
    AeroTable
    """
    beta_max = v.check_range("beta_max", beta_max, 0.0, math.radians(80.0), "rad", lo_open=True)
    alpha_max = v.check_range("alpha_max", alpha_max, 0.0, math.pi / 2 - beta_max, "rad",
                              lo_open=True)
    for name, n in (("n_beta", n_beta), ("n_alpha", n_alpha)):
        if int(n) != n or n < 4:
            raise ValueError(f"{name} = {n!r} must be an integer >= 4")
    bgrid = np.linspace(0.0, beta_max, int(n_beta))
    agrid = np.linspace(0.0, alpha_max, int(n_alpha))
    data = {k: np.empty((bgrid.size, agrid.size)) for k in list(_FIELDS) + ["rim_heating_ratio"]}
    beta_rim = np.empty(bgrid.size)
    guess = None
    for i, b in enumerate(bgrid):
        guess = solve_coned_at_beta(float(b), design, guess=guess)
        beta_rim[i] = guess.beta_rim
        for j, a in enumerate(agrid):
            c = coned_net_coefficients(guess, float(a))
            for k in _FIELDS:
                data[k][i, j] = getattr(c, k)
        data["rim_heating_ratio"][i] = upstream_rim_heating_ratio(agrid, guess.beta_rim)
    return AeroTable(design, bgrid, agrid, beta_rim=beta_rim, **data)


def _sources():
    out = {}
    for name in AERO_MODULES:
        spec = importlib.util.find_spec(name)
        try:
            out[name] = hashlib.sha256(Path(spec.origin).read_bytes()).hexdigest()
        except (AttributeError, TypeError, OSError) as exc:
            raise ComputationError(
                f"cannot read the source of {name} for the aero-table cache key: {exc}") from None
    return out


def aero_cache_key(design=STANDARD_NET, *, beta_max=DEFAULT_BETA_MAX, n_beta=DEFAULT_N_POINTS,
                   alpha_max=DEFAULT_ALPHA_MAX, n_alpha=DEFAULT_N_ALPHA):
    """Return the table's cache key (64 hex digits): the coned-net key, our sources, the grid."""
    spec = {"net": net_cache_key(design, beta_max=beta_max, n_points=n_beta),
            "sources": _sources(), "alpha_max": float(alpha_max), "n_alpha": int(n_alpha)}
    return hashlib.sha256(json.dumps(spec, sort_keys=True).encode()).hexdigest()


def aero_cache_path(design=STANDARD_NET, **grid):
    """Return the cache file that holds (or will hold) this table."""
    return cache_dir() / f"aero_coned_{aero_cache_key(design, **grid)[:20]}.npz"


_ARRAYS = ("beta_hub", "alpha", "beta_rim") + tuple(_FIELDS) + ("rim_heating_ratio",)


def _load(path, key, design):
    try:
        with np.load(path, allow_pickle=False) as f:
            if str(f["key"]) != key:
                return None
            data = {n: np.array(f[n], dtype=float) for n in _ARRAYS}
    except (OSError, KeyError, ValueError, EOFError, zipfile.BadZipFile):
        return None
    try:
        return AeroTable(design, **data)
    except (ComputationError, ValueError, TypeError):
        return None


def _save(path, key, table):
    """Write atomically (temp file + os.replace); False if the cache is not writable.

    The package's shared atomic-write helper (``rotornet_ctrl._io``), once merged,
    does this job; this function is the one place to switch.
    """
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp_aero_", suffix=".npz")
        with os.fdopen(fd, "wb") as fh:
            np.savez(fh, key=np.array(key), **{n: getattr(table, n) for n in _ARRAYS})
        os.replace(tmp, path)
        tmp = None
    except OSError:
        return False
    finally:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except OSError:
                pass
    return True


@functools.lru_cache(maxsize=8)
def _cached(design, use_disk):
    if not use_disk:
        return build_aero_table(design)
    key = aero_cache_key(design)
    path = aero_cache_path(design)
    table = _load(path, key, design)
    if table is None:
        table = build_aero_table(design)
        _save(path, key, table)
    return table


def aero_table(design=STANDARD_NET, *, use_disk_cache=True):
    """Return the coned net's aerodynamic table on the default grid (cached).

    Parameters
    ----------
    design : NetDesign, optional
        The net (standard net by default).
    use_disk_cache : bool, optional
        Read and write the on-disk cache.

    Returns
    -------
    AeroTable

    Examples
    --------
    >>> t = aero_table(use_disk_cache=False)
    >>> round(t.value("drag", 0.0, 0.0), 9)
    2.0
    """
    if not isinstance(design, NetDesign):
        raise ValueError(f"design = {design!r} is not a NetDesign")
    return _cached(design, bool(use_disk_cache))
