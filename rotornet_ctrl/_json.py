"""Numbers written to files and JSON: one formatting policy, one rule for non-finite values.

Two kinds of output, two precisions, one rule each:

* **files that record results** (the report's CSV/JSON, ``rotornet simulate --out``,
  :meth:`~rotornet_ctrl.entry.EntryResult.to_json`/``to_csv``, figures' data)
  carry a fixed :data:`SIGNIFICANT_DIGITS` = 10 significant digits: a float is
  written as the shortest text that reads back as ``x`` rounded to 10 digits
  (:func:`dumps`, :func:`format_number`).  Ten digits are far more than any model
  here is good for (eigenvalue solves agree to ~1e-12 relative, the net table
  is interpolated to ~1e-6), and few enough that the last-bit noise of a rerun
  (BLAS threading, summation order) does not change the file, so
  ``rotornet report`` run twice leaves ``git status`` clean.  A number read back
  is within ``5e-10`` relative of the one computed.
* **machine interfaces between commands and the API** (``--json`` on stdout, the
  gains file that ``tune`` writes and ``augment`` reads) keep every bit
  (:func:`jsonable` with ``digits=None``, the default; ``repr`` round-trips), so
  that the same question asked through a command and through the API gives the
  same number, not one within 5e-10 of it.
* **non-finite numbers are refused** by default, in both: a NaN in a result
  means it was not computed, and the caller must say why instead.  Where a
  non-finite value has a stated meaning in a field's documentation ("no crossing
  found", "no authority limit"), the field is written with
  :func:`finite_or_null`, or a whole object with ``nonfinite="null"``, and is JSON
  ``null``.  ``NaN``/``Infinity`` tokens (not JSON) are never written.
"""

import json
import math

import numpy as np

__all__ = ["SIGNIFICANT_DIGITS", "NONFINITE_CHOICES", "format_number", "round_number",
           "finite_or_null", "jsonable", "dumps"]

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


def finite_or_null(x):
    """``float(x)``, or None (JSON ``null``) for NaN and +-inf: one field with a stated meaning.

    For a field whose documentation says what ``null`` means (an infinite gain
    margin: no crossing; an unbounded moment authority; a root not tracked at
    that step), where the rest of the object keeps the default refusal.

    Examples
    --------
    >>> finite_or_null(2.5), finite_or_null(float("inf"))
    (2.5, None)
    """
    x = float(x)
    return x if math.isfinite(x) else None


def _nonfinite(x, nonfinite):
    if nonfinite == "null":
        return None
    raise ValueError(f"refusing to write a non-finite number ({x}) to JSON: the result was not "
                     "computed (a field whose NaN has a stated meaning asks for nonfinite='null')")


def jsonable(obj, nonfinite="error", digits=None):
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
        Significant digits of floats (None, the default: every bit, for
        machine interfaces; :data:`SIGNIFICANT_DIGITS` for files, as :func:`dumps`).

    Returns
    -------
    object
        The same structure of dict/list/float/int/str/bool/None.

    Examples
    --------
    >>> jsonable({"a": np.float64(1.0) / 3.0, "b": np.arange(2)}, digits=10)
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
    """JSON text of ``obj`` for a file: 10 significant digits; otherwise as :func:`json.dumps`.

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
    return json.dumps(jsonable(obj, nonfinite, SIGNIFICANT_DIGITS), indent=indent,
                      allow_nan=False, default=default)
