"""Input checks that raise a ValueError naming the parameter, its value and the range.

Every public function of the physics layers validates its inputs with these, so
that a bad value is reported where it enters rather than surfacing as a NaN.
Arrays are accepted: the check applies element-wise and the message quotes the
first offending element.
"""

import math
import re

import numpy as np

__all__ = [
    "check_finite",
    "check_positive",
    "check_nonnegative",
    "check_range",
    "check_choice",
    "check_int",
    "echo",
    "ECHO_CHARS",
    "read_toml",
    "MAX_TOML_BYTES",
]

#: Longest echo of a user's value in a message (characters of its repr).
ECHO_CHARS = 40


def echo(value, limit=ECHO_CHARS):
    """Return ``repr(value)`` cut to about ``limit`` characters, for error messages.

    A long value (a 100 kB argument, a huge unit string) is shown by its head and
    its length, so a message stays one readable line.

    Examples
    --------
    >>> echo("2000 m")
    "'2000 m'"
    >>> echo("x" * 1000)
    "'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx'... (1000 characters)"
    """
    try:
        text = repr(value)
    except Exception:  # a repr that fails must not hide the real error
        text = f"<{type(value).__name__}>"
    if len(text) <= limit:
        return text
    n = len(value) if isinstance(value, (str, bytes)) else len(text)
    head = text[: max(limit - 4, 8)]
    if isinstance(value, str):
        head = head + head[0]  # close the quote
    return f"{head}... ({n} characters)"


def _first_bad(arr, bad):
    idx = np.flatnonzero(bad)[0]
    return arr.ravel()[idx]


def _fmt(value):
    if isinstance(value, (float, np.floating)):
        return f"{float(value):.6g}"
    return repr(value)


def check_finite(name, value, unit=""):
    """Return ``value`` as float/ndarray after checking it is finite.

    Parameters
    ----------
    name : str
        Parameter name quoted in the error message.
    value : float or array_like
        The value to check.
    unit : str, optional
        Unit quoted in the message (for example ``"m"``).

    Returns
    -------
    float or numpy.ndarray
        ``value`` converted to float (a 0-d input returns a Python float).

    Raises
    ------
    ValueError
        If any element is NaN or infinite, or the value is not numeric.

    Examples
    --------
    >>> check_finite("mass", 2.0)
    2.0
    """
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {echo(value)} is not a number") from None
    bad = ~np.isfinite(arr)
    if bad.any():
        suffix = f" {unit}" if unit else ""
        raise ValueError(
            f"{name} = {_fmt(_first_bad(arr, bad))}{suffix} is not finite; a finite number is required"
        )
    return float(arr) if arr.ndim == 0 else arr


def check_positive(name, value, unit=""):
    """Check that ``value`` is finite and > 0; return it as float/ndarray.

    Examples
    --------
    >>> check_positive("radius", 3.0, "m")
    3.0
    """
    arr = check_finite(name, value, unit)
    a = np.asarray(arr)
    bad = a <= 0
    if bad.any():
        suffix = f" {unit}" if unit else ""
        raise ValueError(f"{name} = {_fmt(_first_bad(a, bad))}{suffix} must be > 0")
    return arr


def check_nonnegative(name, value, unit=""):
    """Check that ``value`` is finite and >= 0; return it as float/ndarray."""
    arr = check_finite(name, value, unit)
    a = np.asarray(arr)
    bad = a < 0
    if bad.any():
        suffix = f" {unit}" if unit else ""
        raise ValueError(f"{name} = {_fmt(_first_bad(a, bad))}{suffix} must be >= 0")
    return arr


def check_range(name, value, lo, hi, unit="", *, lo_open=False, hi_open=False):
    """Check ``lo <= value <= hi`` (ends open when asked); return it as float/ndarray.

    Parameters
    ----------
    name : str
        Parameter name for the message.
    value : float or array_like
        Value to check.
    lo, hi : float
        Bounds (``-math.inf``/``math.inf`` for none).
    unit : str, optional
        Unit quoted in the message.
    lo_open, hi_open : bool, optional
        Exclude the end point.

    Examples
    --------
    >>> check_range("coning angle", 0.3, 0.0, 1.5, "rad", lo_open=True)
    0.3
    """
    arr = check_finite(name, value, unit)
    a = np.asarray(arr)
    bad = (a <= lo) if lo_open else (a < lo)
    bad = bad | ((a >= hi) if hi_open else (a > hi))
    if bad.any():
        suffix = f" {unit}" if unit else ""
        left = "(" if lo_open else "["
        right = ")" if hi_open else "]"
        lo_s = "-inf" if lo == -math.inf else _fmt(lo)
        hi_s = "inf" if hi == math.inf else _fmt(hi)
        raise ValueError(
            f"{name} = {_fmt(_first_bad(a, bad))}{suffix} is outside the allowed range "
            f"{left}{lo_s}, {hi_s}{right}{suffix}"
        )
    return arr


def check_choice(name, value, choices):
    """Check that ``value`` is one of ``choices``; return it.

    Examples
    --------
    >>> check_choice("program", "spin-decay", ["constant-cd", "spin-decay"])
    'spin-decay'
    """
    if value not in choices:
        allowed = ", ".join(repr(c) for c in choices)
        raise ValueError(f"{name} = {echo(value)} is not one of {allowed}")
    return value


def check_int(name, value, lo, hi):
    """Check that ``value`` is an integer with ``lo <= value <= hi``; return it as int.

    Text is accepted when it is a plain decimal integer of at most 20 characters
    (the range check then gives the real reason a 400-digit number is refused).

    Examples
    --------
    >>> check_int("harmonic", "3", 0, 50)
    3
    """
    if isinstance(value, str):
        text = value.strip()
        if len(text) > 20 or re.fullmatch(r"[+-]?[0-9]+", text) is None:
            raise ValueError(f"{name} = {echo(value)} is not an integer in [{lo}, {hi}]")
        value = int(text)
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"{name} = {echo(value)} is not an integer in [{lo}, {hi}]")
    if not lo <= value <= hi:
        raise ValueError(f"{name} = {int(value)} is outside the allowed range [{lo}, {hi}]")
    return int(value)


def check_int_at_least(name, value, lo):
    """Check that ``value`` is an integer (not a bool) with ``value >= lo``; return it as int.

    Examples
    --------
    >>> check_int_at_least("n_shapes", 6, 1)
    6
    """
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < lo:
        raise ValueError(f"{name} = {value!r} must be an integer >= {lo}")
    return int(value)


#: Largest TOML input read (bytes).  A case or gains file is a few kB; the limit
#: keeps a mistaken path (a log, a disk image) from being read into memory.
MAX_TOML_BYTES = 1_000_000
#: TOML 1.0: "Arbitrary 64-bit signed integers ... should be accepted and handled
#: losslessly.  If an integer cannot be represented losslessly, an error must be
#: thrown."  tomllib returns Python ints of any size, so the check is made here.
_TOML_INT_RANGE = (-(2**63), 2**63 - 1)


def read_toml(path, what):
    """Read a TOML file into a dict, every fault a ValueError naming ``what`` and the file.

    Refused: a missing, unreadable or non-regular file, one larger than
    :data:`MAX_TOML_BYTES`, text that is not UTF-8 or not TOML, nesting too deep for
    the parser (``RecursionError`` in tomllib), integers outside TOML's 64-bit range
    and non-finite floats (``nan``, ``inf``: no rotornet input takes them).

    Parameters
    ----------
    path : str or pathlib.Path
        The file.
    what : str
        What the file is, for messages ("case file", "gains file").

    Returns
    -------
    dict
        The parsed TOML document.
    """
    import tomllib

    from rotornet_ctrl._io import read_text  # the one file reader (missing, folder, size, UTF-8)

    where = f"{what} = {echo(str(path), 80)}"
    text = read_text(path, what, MAX_TOML_BYTES)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"{where} is not valid TOML: {exc}") from None
    except RecursionError:
        raise ValueError(f"{where} is nested too deeply to parse") from None
    _check_toml_numbers(data, where)
    return data


def _check_toml_numbers(data, where):
    stack = [("", data)]
    while stack:
        key, x = stack.pop()
        if isinstance(x, dict):
            stack.extend((f"{key}.{k}" if key else str(k), val) for k, val in x.items())
        elif isinstance(x, list):
            stack.extend((f"{key}[{i}]", val) for i, val in enumerate(x))
        elif isinstance(x, bool):
            continue
        elif isinstance(x, int) and not _TOML_INT_RANGE[0] <= x <= _TOML_INT_RANGE[1]:
            raise ValueError(f"{where}: {key}: integer of {len(str(abs(x)))} digits is "
                             "outside TOML's 64-bit range")
        elif isinstance(x, float) and not math.isfinite(x):
            raise ValueError(f"{where}: {key} = {x} is not finite; a finite number is required")
