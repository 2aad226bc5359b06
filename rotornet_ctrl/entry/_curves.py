"""Fast scalar evaluation of smooth tabulated curves for the trajectory integrator.

The net tables and material curves are vectorised numpy/scipy objects; a
trajectory evaluates them one point at a time thousands of times, where the
per-call overhead of numpy dominates.  :class:`HermiteCurve` resamples a curve
once on a uniform grid (values and slopes) and evaluates the piecewise cubic
Hermite interpolant and its exact derivative in pure Python.  Because value and
derivative come from the same piecewise cubic, relations such as
d(I_c)/dt = I dJ/dbeta dbeta/dt hold exactly for the interpolant (the
angular-momentum test rests on that).
"""

import bisect
import math

import numpy as np

__all__ = ["HermiteCurve"]


class HermiteCurve:
    """Piecewise cubic Hermite interpolant on a uniform grid.

    Parameters
    ----------
    x0, x1 : float
        Grid ends (x0 < x1).
    values : array_like
        Curve values at ``numpy.linspace(x0, x1, len(values))``.
    slopes : array_like
        Derivatives dy/dx at the same nodes.
    name : str
        Quoted in range errors.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.linspace(0.0, 1.0, 11)
    >>> c = HermiteCurve(0.0, 1.0, x**3, 3 * x**2, "cube")
    >>> round(c.value(0.55), 12), round(c.deriv(0.55), 12)
    (0.166375, 0.9075)
    """

    def __init__(self, x0, x1, values, slopes, name):
        self.x0 = float(x0)
        self.x1 = float(x1)
        self.y = [float(a) for a in np.asarray(values, dtype=float)]
        self.d = [float(a) for a in np.asarray(slopes, dtype=float)]
        self.n = len(self.y) - 1
        if self.n < 1 or len(self.d) != len(self.y) or not self.x1 > self.x0:
            raise ValueError(f"curve {name!r}: need >= 2 nodes and x1 > x0")
        if not all(math.isfinite(a) for a in self.y + self.d):
            raise ValueError(f"curve {name!r}: non-finite tabulated values")
        self.dx = (self.x1 - self.x0) / self.n
        self.name = name
        self.increasing = all(b > a for a, b in zip(self.y, self.y[1:], strict=False))

    @classmethod
    def from_function(cls, f, x0, x1, n, name, df=None, fd_step=None):
        """Sample a vectorised function (and its derivative) on ``n`` cells.

        Parameters
        ----------
        f : callable
            Vectorised function of x.
        x0, x1 : float
            Range.
        n : int
            Number of cells.
        name : str
            Name for messages.
        df : callable, optional
            Vectorised derivative; default central differences of ``f`` with
            step ``fd_step`` (one-sided at the ends).
        fd_step : float, optional
            Finite-difference step (default 1e-6 of the range).
        """
        x = np.linspace(x0, x1, n + 1)
        y = np.asarray(f(x), dtype=float)
        if df is not None:
            d = np.asarray(df(x), dtype=float)
        else:
            hstep = fd_step or 1e-6 * (x1 - x0)
            xp = np.minimum(x + hstep, x1)
            xm = np.maximum(x - hstep, x0)
            d = (np.asarray(f(xp), dtype=float) - np.asarray(f(xm), dtype=float)) / (xp - xm)
        return cls(x0, x1, y, d, name)

    def _cell(self, x):
        if not (self.x0 <= x <= self.x1):
            raise ValueError(
                f"{self.name}: argument {x:.6g} is outside the tabulated range "
                f"[{self.x0:.6g}, {self.x1:.6g}]")
        i = int((x - self.x0) / self.dx)
        if i >= self.n:
            i = self.n - 1
        s = (x - self.x0) / self.dx - i
        return i, s

    def value(self, x):
        """Interpolated value at scalar ``x``."""
        i, s = self._cell(x)
        y0, y1 = self.y[i], self.y[i + 1]
        m0, m1 = self.d[i] * self.dx, self.d[i + 1] * self.dx
        s2 = s * s
        s3 = s2 * s
        return ((2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * m0
                + (-2 * s3 + 3 * s2) * y1 + (s3 - s2) * m1)

    def deriv(self, x):
        """Return the derivative of the interpolant at scalar ``x``."""
        i, s = self._cell(x)
        y0, y1 = self.y[i], self.y[i + 1]
        m0, m1 = self.d[i] * self.dx, self.d[i + 1] * self.dx
        s2 = s * s
        return ((6 * s2 - 6 * s) * y0 + (3 * s2 - 4 * s + 1) * m0
                + (-6 * s2 + 6 * s) * y1 + (3 * s2 - 2 * s) * m1) / self.dx

    def value_and_deriv(self, x):
        """Both at once (one cell look-up)."""
        return self.value(x), self.deriv(x)

    def inverse(self, target):
        """Solve value(x) = target for a strictly increasing curve (scalar).

        Raises
        ------
        ValueError
            If the curve is not increasing or ``target`` is outside its range.
        """
        if not self.increasing:
            raise ValueError(f"{self.name}: curve is not increasing; no inverse")
        y = self.y
        if not (y[0] <= target <= y[-1]):
            raise ValueError(
                f"{self.name}: value {target:.6g} is outside the tabulated range "
                f"[{y[0]:.6g}, {y[-1]:.6g}]")
        i = min(max(bisect.bisect_right(y, target) - 1, 0), self.n - 1)
        lo = self.x0 + i * self.dx
        hi = lo + self.dx
        # Newton from the linear guess, safeguarded by the bracket [lo, hi].
        y0, y1 = y[i], y[i + 1]
        x = lo + (target - y0) / (y1 - y0) * self.dx if y1 > y0 else lo
        for _ in range(30):
            f = self.value(x) - target
            if f > 0:
                hi = x
            else:
                lo = x
            dfdx = self.deriv(x)
            xn = x - f / dfdx if dfdx > 0 else 0.5 * (lo + hi)
            if not (lo <= xn <= hi):
                xn = 0.5 * (lo + hi)
            if abs(xn - x) <= 1e-15 * max(1.0, abs(x)):
                return xn
            x = xn
        return x
