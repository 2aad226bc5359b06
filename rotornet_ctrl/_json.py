"""Numbers written to files and JSON: one formatting policy, one rule for non-finite values.

Every JSON object the package writes (``--json`` output, report files, saved
results) and every CSV number goes through this module, so that

* **numbers carry a fixed number of significant digits**
  (:data:`SIGNIFICANT_DIGITS` = 10): a float is written as the shortest text
  that reads back as ``x`` rounded to 10 significant digits.  Ten digits are
  far more than any model here is good for (the eigenvalue solves agree to
  ~1e-12 relative, the net table is interpolated to ~1e-6), and few enough
  that the last-bit noise of a rerun (BLAS threading, summation order) does not
  change the file, so ``rotornet report`` run twice leaves ``git status``
  clean.  A number read back is within ``5e-10`` relative of the one written.
* **non-finite numbers are refused** by default: a NaN in a result means it was
  not computed, and the caller must say why instead.  Where a NaN has a stated
  meaning in a field's documentation ("no crossing found in the range
  searched"), the caller asks for ``nonfinite="null"`` and NaN, +inf and -inf
  are written as JSON ``null``; the field's documentation says what ``null``
  means.  ``NaN``/``Infinity`` tokens (not JSON) are never written.
"""

import json
import math

import numpy as np

__all__ = ["SIGNIFICANT_DIGITS", "NONFINITE_CHOICES", "format_number", "round_number",
           "jsonable", "dumps"]

#: Significant digits of every float written to a file or printed as JSON.
SIGNIFICANT_DIGITS = 10

#: What :func:`jsonable` does with NaN and +-inf.
NONFINITE_CHOICES = ("error", "null")


def round_number(x, digits=SIGNIFICANT_DIGITS):
    """Return the float ``x`` rounded to ``digits`` significant digits.

    Parameters
    ----------
    x : float
        Any float (units unchanged); NaN and +-inf are returned as they are.
    digits : int
        Significant digits (>= 1).

    Examples
    --------
    >>> round_number(0.1 + 0.2)
    0.3
    >>> round_number(-0.0)
    0.0
    """
    x = float(x)
    if not math.isfinite(x):
        return x
    # "+ 0.0" turns -0.0 into 0.0: a rounded zero has no sign worth writing.
    return float(f"{x:.{digits}g}") + 0.0


def format_number(x, digits=SIGNIFICANT_DIGITS):
    """Text of a number for a CSV cell: floats to ``digits`` significant digits.

    Non-float values (ints, strings, bools) are returned unchanged; floats use
    ``'{:.10g}'`` (``-0`` written as ``0``).

    Examples
    --------
    >>> format_number(2.0 / 3.0)
    '0.6666666667'
    >>> format_number(-0.0), format_number(7)
    ('0', 7)
    """
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (float, np.floating)):
        return f"{round_number(x, digits):.{digits}g}"
    if isinstance(x, np.integer):
        return int(x)
    return x


def _nonfinite(x, nonfinite):
    if nonfinite == "null":
        return None
    raise ValueError(f"refusing to write a non-finite number ({x}) to JSON: the result was not "
                     "computed (a field whose NaN has a stated meaning asks for nonfinite='null')")


def jsonable(obj, nonfinite="error", digits=SIGNIFICANT_DIGITS):
    """Convert numpy scalars/arrays, tuples and nested dicts to JSON types.

    Parameters
    ----------
    obj : object
        Nested dicts, lists, tuples, numpy arrays and scalars, floats, ints,
        strings, bools and None.
    nonfinite : {"error", "null"}
        What NaN and +-inf become: a :class:`ValueError` (the default; the
        module docstring says why) or JSON ``null``.
    digits : int or None
        Significant digits of floats (None: unrounded).

    Returns
    -------
    object
        The same structure of dict/list/float/int/str/bool/None.

    Examples
    --------
    >>> jsonable({"a": np.float64(1.0) / 3.0, "b": np.arange(2)})
    {'a': 0.3333333333, 'b': [0, 1]}
    >>> jsonable([float("nan")], nonfinite="null")
    [None]
    """
    if nonfinite not in NONFINITE_CHOICES:
        raise ValueError(f"nonfinite = {nonfinite!r} is not one of 'error', 'null'")
    if isinstance(obj, dict):
        return {str(k): jsonable(v, nonfinite, digits) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v, nonfinite, digits) for v in obj]
    if isinstance(obj, np.ndarray):
        return jsonable(obj.tolist(), nonfinite, digits)
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (np.floating, float)):
        x = float(obj)
        if not math.isfinite(x):
            return _nonfinite(x, nonfinite)
        return x if digits is None else round_number(x, digits)
    if isinstance(obj, np.integer):
        return int(obj)
    return obj


def dumps(obj, nonfinite="error", indent=2, default=None):
    """JSON text of ``obj`` under the policy (10 significant digits); as :func:`json.dumps`.

    Parameters
    ----------
    obj : object
        As for :func:`jsonable`.
    nonfinite : {"error", "null"}
        As for :func:`jsonable`.
    indent : int
        Indentation of the JSON text.
    default : callable, optional
        As for :func:`json.dumps` (for objects :func:`jsonable` leaves alone);
        its results are not rounded.
    """
    return json.dumps(jsonable(obj, nonfinite), indent=indent, allow_nan=False, default=default)
