"""Helpers shared by the subcommands: unit-aware arguments and JSON output.

JSON output is one object; numeric keys are ``<quantity>_<unit>`` and both the
report's units and SI are present (``max_temperature_degF`` beside
``max_temperature_K``).  Use :func:`rotornet_ctrl.units.both_units` to add such a pair.
"""

import json
import sys

from rotornet_ctrl import units as u
from rotornet_ctrl._json import jsonable

__all__ = ["quantity", "emit_json"]


def quantity(report_unit, si_unit, name):
    """Return an argparse ``type`` that parses "2000 lb" / "2000" into SI.

    A bare number means the report's unit (``report_unit``).

    Examples
    --------
    >>> f = quantity("ft/s", "m/s", "velocity")
    >>> round(f("26000"), 1), round(f("7924.8 m/s"), 1)
    (7924.8, 7924.8)
    """

    def _parse(text):
        return u.parse_quantity(text, report_unit, si_unit, name)

    _parse.__name__ = name
    return _parse


def emit_json(obj, stream=None):
    """Print ``obj`` as one JSON object (sorted keys kept in insertion order)."""
    stream = stream or sys.stdout
    json.dump(jsonable(obj), stream, indent=2)
    stream.write("\n")
