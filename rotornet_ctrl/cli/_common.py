"""Helpers shared by the subcommands: unit-aware arguments and JSON output.

JSON output is one object; numeric keys are ``<quantity>_<unit>`` and both the
report's units and SI are present (``max_temperature_degF`` beside
``max_temperature_K``).  Use :func:`both_units` to add such a pair.
"""

import json
import sys

from rotornet_ctrl import units as u
from rotornet_ctrl._json import jsonable

__all__ = ["quantity", "emit_json", "both_units"]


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


# Conversions from SI to the report's unit, keyed by the report-unit suffix; used by
# both_units so that every command spells its keys the same way.
_FROM_SI = {
    "ft": lambda x: x / u.FT,
    "ft_s": lambda x: x / u.FT,
    "ft2": lambda x: x / u.FT**2,
    "in": lambda x: x / u.INCH,
    "lb": lambda x: x / u.LBF,
    "slug": lambda x: x / u.SLUG,
    "slug_ft2": lambda x: x / (u.SLUG * u.FT**2),
    "slug_ft3": lambda x: x / u.SLUG_PER_FT3,
    "degF": u.K_to_degF,
    "degR": u.K_to_degR,
    "deg": lambda x: x / u.DEG,
    "psf": lambda x: x / u.PSF,
    "psi": lambda x: x / u.PSI,
    "ksi": lambda x: x / u.KSI,
    "rpm": lambda x: x / u.RPM,
    "btu_ft2_s": lambda x: x / (u.BTU / u.FT**2),
    "g": lambda x: x / 9.80665,
}


def both_units(out, quantity_name, si_value, si_suffix, report_suffix):
    """Add ``<q>_<si_suffix>`` and ``<q>_<report_suffix>`` to ``out``.

    Parameters
    ----------
    out : dict
        Mapping to add to (modified in place and returned).
    quantity_name : str
        Key stem, e.g. ``"max_temperature"``.
    si_value : float
        The value in SI.
    si_suffix : str
        SI unit suffix, e.g. ``"K"``, ``"m_s"``, ``"m_s2"``.
    report_suffix : str
        One of the report-unit suffixes (``"degF"``, ``"ft"``, ``"ft_s"``, ``"g"``...).

    Examples
    --------
    >>> both_units({}, "altitude", 3048.0, "m", "ft")
    {'altitude_m': 3048.0, 'altitude_ft': 10000.0}
    """
    out[f"{quantity_name}_{si_suffix}"] = float(si_value)
    out[f"{quantity_name}_{report_suffix}"] = float(_FROM_SI[report_suffix](si_value))
    return out


def emit_json(obj, stream=None):
    """Print ``obj`` as one JSON object (sorted keys kept in insertion order)."""
    stream = stream or sys.stdout
    json.dump(jsonable(obj), stream, indent=2)
    stream.write("\n")
