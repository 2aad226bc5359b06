"""Helpers shared by the subcommands: checked arguments, exit codes and output.

JSON output is one object; numeric keys are ``<quantity>_<unit>`` and both the
report's units and SI are present (``max_temperature_degF`` beside
``max_temperature_K``).  Use :func:`rotornet_ctrl.units.both_units` to add such a pair.

Argument types (:func:`quantity`, :func:`real`, :func:`integer`) raise
``argparse.ArgumentTypeError`` carrying the real reason (the dimension, the
allowed range), so argparse's one-line error says it instead of "invalid value".
Every result is checked finite before it is printed (:func:`check_result`).
"""

import argparse
import json
import math
import sys

from rotornet_ctrl import _validate as v
from rotornet_ctrl import units as u
from rotornet_ctrl._json import jsonable
from rotornet_ctrl.errors import ComputationError

__all__ = ["quantity", "bounded_quantity", "real", "integer", "emit_json", "check_result",
           "EXIT_OK", "EXIT_FAILED", "EXIT_INVALID", "EXIT_VERDICT", "EXIT_INTERRUPTED",
           "EXIT_BROKEN_PIPE"]

#: Computed.
EXIT_OK = 0
#: Valid input whose computation failed or left the model's range.
EXIT_FAILED = 1
#: Input invalid by itself (value, unit, key, file, path), found before computing.
EXIT_INVALID = 2
#: Computed, but the result violates a limit or is unstable (verdict flags).
EXIT_VERDICT = 3
#: Interrupted (Ctrl-C): 128 + SIGINT.
EXIT_INTERRUPTED = 130
#: stdout closed by the reader (``| head``): 128 + SIGPIPE, as a shell reports it.
EXIT_BROKEN_PIPE = 141


def _argparse_type(name, parse):
    def _parse(text):
        try:
            return parse(text)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None

    _parse.__name__ = name
    return _parse


def quantity(report_unit, si_unit, name):
    """Return an argparse ``type`` that parses "2000 lb" / "2000" into SI.

    A bare number means the report's unit (``report_unit``).  The rules of
    :func:`rotornet_ctrl.units.parse_quantity` apply (angle units, rates, absolute
    temperatures, at most 200 characters, finite).

    Examples
    --------
    >>> f = quantity("ft/s", "m/s", "velocity")
    >>> round(f("26000"), 1), round(f("7924.8 m/s"), 1)
    (7924.8, 7924.8)
    """
    return _argparse_type(name, lambda text: u.parse_quantity(text, report_unit, si_unit, name))


def bounded_quantity(report_unit, si_unit, name, lo, hi, *, lo_open=False, hi_open=False):
    """Like :func:`quantity`, and the value must lie in ``[lo, hi]`` (report units).

    The message states the range in the report's unit, whatever unit the user wrote.

    Examples
    --------
    >>> f = bounded_quantity("deg", "rad", "coning", 0.0, 90.0, hi_open=True)
    >>> round(f("0.5 rad"), 3)
    0.5
    """

    def parse(text):
        x = u.parse_quantity(text, report_unit, si_unit, name)
        shown = u.parse_quantity(f"{x!r} {si_unit}", si_unit, report_unit, name)
        v.check_range(name, shown, lo, hi, report_unit, lo_open=lo_open, hi_open=hi_open)
        return x

    return _argparse_type(name, parse)


def real(name, lo=-math.inf, hi=math.inf, *, lo_open=False, hi_open=False):
    """Return an argparse ``type`` for a plain number in ``[lo, hi]`` (ends open if asked).

    Examples
    --------
    >>> real("cd", 0.0, 10.0, lo_open=True)("1.75")
    1.75
    """

    def parse(text):
        number, rest = u._split_number_unit(text[: u.MAX_QUANTITY_CHARS + 1])
        if number is None or rest or len(text) > u.MAX_QUANTITY_CHARS:
            raise ValueError(f"{name} = {v.echo(text)} is not a number")
        return v.check_range(name, number, lo, hi, lo_open=lo_open, hi_open=hi_open)

    return _argparse_type(name, parse)


def integer(name, lo, hi):
    """Return an argparse ``type`` for an integer in ``[lo, hi]``.

    Examples
    --------
    >>> integer("points", 1, 500)("12")
    12
    """
    return _argparse_type(name, lambda text: v.check_int(name, text, lo, hi))


def check_result(obj, name="result"):
    """Raise ComputationError if ``obj`` holds a NaN or infinite number; return ``obj``.

    Walks dicts, lists, tuples and arrays; the message names the quantity by its
    key path (``table[3].drag_coefficient``).  Used by the JSON and text emitters:
    a result that is not finite has not been computed, exit 1.
    """
    import numpy as np

    stack = [(name, obj)]
    while stack:
        path, x = stack.pop()
        if isinstance(x, dict):
            stack.extend((f"{k}" if path == name else f"{path}.{k}", val)
                         for k, val in x.items())
        elif isinstance(x, (list, tuple)):
            stack.extend((f"{path}[{i}]", val) for i, val in enumerate(x))
        elif isinstance(x, np.ndarray):
            if x.dtype.kind in "fc" and not np.isfinite(x).all():
                i = int(np.flatnonzero(~np.isfinite(x))[0])
                raise ComputationError(
                    f"{path}[{i}] = {x.ravel()[i]} is not finite: the computation left the "
                    "model's range")
            if x.dtype == object:
                stack.extend((f"{path}[{i}]", val) for i, val in enumerate(x.ravel()))
        elif isinstance(x, (float, np.floating, complex, np.complexfloating)):
            if not np.isfinite(x):
                raise ComputationError(f"{path} = {x} is not finite: the computation left "
                                       "the model's range")
    return obj


def emit_json(obj, stream=None):
    """Print ``obj`` as one JSON object after checking every number is finite.

    The text is built first and written at once, so a failure leaves stdout empty.
    """
    stream = stream or sys.stdout
    check_result(obj)
    text = json.dumps(jsonable(obj), indent=2)
    stream.write(text + "\n")
