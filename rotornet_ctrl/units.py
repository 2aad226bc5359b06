"""The boundary between the report's English units and SI.

The physics core works in SI floats (m, kg, s, N, Pa, K, rad, W).  CR-247 works in
ft, lb (force), slug, degF/degR and Btu.  The float conversion factors below are
exact by definition; :func:`parse_quantity` (which uses pint, imported only when
called) turns user text such as ``"2000 lb"`` or ``"1600 degF"`` into an SI float
at the CLI and case-file edges.

Weight: the report's "lb" is pound-force.  When a force is asked for and the user
writes a mass unit ("2000 lb", "907 kg"), the mass is taken as a weight at standard
gravity, which is what the report means by W.
"""

import math

__all__ = [
    "FT",
    "INCH",
    "LBF",
    "LBM",
    "SLUG",
    "BTU",
    "DEG",
    "RANKINE_PER_KELVIN",
    "PSF",
    "PSI",
    "KSI",
    "RPM",
    "SLUG_PER_FT3",
    "degF_to_K",
    "K_to_degF",
    "degR_to_K",
    "K_to_degR",
    "parse_quantity",
    "both_units",
]

#: metre per foot (exact).
FT = 0.3048
#: metre per inch (exact).
INCH = 0.0254
#: newton per pound-force (exact: 0.45359237 kg * 9.80665 m/s^2).
LBF = 4.4482216152605
#: kilogram per pound-mass (exact).
LBM = 0.45359237
#: kilogram per slug (lbf s^2 / ft).
SLUG = LBF / FT
#: joule per British thermal unit (International Table).
BTU = 1055.05585262
#: radian per degree.
DEG = math.pi / 180.0
#: degree Rankine per kelvin (exact).
RANKINE_PER_KELVIN = 1.8
#: pascal per lbf/ft^2.
PSF = LBF / FT**2
#: pascal per lbf/in^2.
PSI = LBF / INCH**2
#: pascal per ksi.
KSI = 1000.0 * PSI
#: rad/s per revolution per minute.
RPM = 2.0 * math.pi / 60.0
#: kg/m^3 per slug/ft^3.
SLUG_PER_FT3 = SLUG / FT**3


def degF_to_K(t_f):
    """Convert degrees Fahrenheit to kelvin.

    Examples
    --------
    >>> round(degF_to_K(32.0), 2)
    273.15
    """
    return (t_f + 459.67) / RANKINE_PER_KELVIN


def K_to_degF(t_k):
    """Convert kelvin to degrees Fahrenheit.

    Examples
    --------
    >>> round(K_to_degF(373.15), 6)
    212.0
    """
    return t_k * RANKINE_PER_KELVIN - 459.67


def degR_to_K(t_r):
    """Convert degrees Rankine to kelvin."""
    return t_r / RANKINE_PER_KELVIN


def K_to_degR(t_k):
    """Convert kelvin to degrees Rankine."""
    return t_k * RANKINE_PER_KELVIN


_UREG = None


def _ureg():
    global _UREG
    if _UREG is None:
        import pint  # the edge only: the physics core never imports pint

        _UREG = pint.UnitRegistry()
    return _UREG


def _split_number_unit(text):
    text = text.strip()
    i = 0
    # longest leading substring that parses as a float
    best = None
    for j in range(len(text), 0, -1):
        try:
            best = float(text[:j])
            i = j
            break
        except ValueError:
            continue
    if best is None:
        return None, text
    return best, text[i:].strip()


def parse_quantity(value, report_unit, si_unit, name):
    """Turn a number or a "number unit" string into an SI float.

    Parameters
    ----------
    value : float, int or str
        ``2000``, ``"2000"`` (both meaning the report's unit), ``"2000 lb"``,
        ``"907 kg"``, ``"1600 degF"``, ``"26000 ft/s"``.
    report_unit : str
        pint unit that a bare number means (the report's unit), e.g. ``"lbf"``.
    si_unit : str
        pint unit of the returned float, e.g. ``"N"``.
    name : str
        Parameter name for error messages.

    Returns
    -------
    float
        The value in ``si_unit``.

    Raises
    ------
    ValueError
        If the text is not a number with a unit, the unit is unknown, or its
        dimension does not match (message names ``name``).

    Examples
    --------
    >>> round(parse_quantity("2000 lb", "lbf", "N", "weight"), 1)
    8896.4
    >>> round(parse_quantity(1600, "degF", "K", "temperature"), 2)
    1144.26
    """
    import pint

    ureg = _ureg()
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        number, unit = float(value), ""
    elif isinstance(value, str):
        number, unit = _split_number_unit(value)
        if number is None:
            raise ValueError(f"{name} = {value!r} is not a number with an optional unit")
    else:
        raise ValueError(f"{name} = {value!r} is not a number with an optional unit")
    if not math.isfinite(number):
        raise ValueError(f"{name} = {value!r} is not finite; a finite number is required")
    unit = unit or report_unit
    try:
        q = ureg.Quantity(number, ureg.parse_units(unit))
    except (pint.errors.UndefinedUnitError, pint.errors.DefinitionSyntaxError, AttributeError,
            AssertionError, TypeError, ValueError):
        raise ValueError(f"{name} = {value!r}: unknown unit {unit!r}") from None
    target = ureg.parse_units(si_unit)
    try:
        return float(q.to(target).magnitude)
    except pint.errors.DimensionalityError:
        # A weight written as a mass (the report's "lb"): W = m g0.
        if q.check("[mass]") and ureg.Quantity(1, target).check("[force]"):
            return float((q * ureg.Quantity(9.80665, "m/s^2")).to(target).magnitude)
        raise ValueError(
            f"{name} = {value!r}: unit {unit!r} is not a {ureg.Quantity(1, target).dimensionality}"
            f" quantity (expected something convertible to {si_unit}, e.g. {report_unit})"
        ) from None


# Conversions from SI to the report's unit, keyed by the report-unit suffix; used by
# both_units so that every command spells its keys the same way.
_FROM_SI = {
    "ft": lambda x: x / FT,
    "ft_s": lambda x: x / FT,
    "ft2": lambda x: x / FT**2,
    "in": lambda x: x / INCH,
    "lb": lambda x: x / LBF,
    "slug": lambda x: x / SLUG,
    "slug_ft2": lambda x: x / (SLUG * FT**2),
    "slug_ft3": lambda x: x / SLUG_PER_FT3,
    "degF": K_to_degF,
    "degR": K_to_degR,
    "deg": lambda x: x / DEG,
    "psf": lambda x: x / PSF,
    "psi": lambda x: x / PSI,
    "ksi": lambda x: x / KSI,
    "rpm": lambda x: x / RPM,
    "btu_ft2_s": lambda x: x / (BTU / FT**2),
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
