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
import re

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
    "MAX_QUANTITY_CHARS",
    "PRINTED_UNITS",
    "SUFFIX_UNITS",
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

#: Longest quantity text accepted ("2000 lb", "1600 degF", "30 rad/s" need a dozen
#: characters; 200 leaves room for any real unit expression and bounds the parser's cost).
MAX_QUANTITY_CHARS = 200

# Units the CLI prints that pint does not define.  "psf" (lbf/ft^2) is the report's
# pressure unit (dynamic pressure, Fig 7); pint has "psi" but not "psf".
# "rev" (rev/s, rev/min) is the usual spelling of pint's "revolution".
_EXTRA_DEFINITIONS = ("psf = pound_force / foot ** 2", "rev = revolution")


def _ureg():
    global _UREG
    if _UREG is None:
        import pint  # the edge only: the physics core never imports pint

        reg = pint.UnitRegistry()
        for d in _EXTRA_DEFINITIONS:
            reg.define(d)
        _UREG = reg
    return _UREG


# A leading decimal number as Python's float() spells it (with "_" digit groups), or
# nan/inf.  re.match of this pattern is linear in the text: each character is looked
# at a bounded number of times (possessive "*+": no backtracking state is kept), so a
# long argument is split in microseconds, where the old longest-prefix float() search
# was quadratic (tests/benchmarks/bench_parse.py).
_NUMBER = re.compile(
    r"""[+-]?(?:
          (?:\d(?:_?\d)*+(?:\.(?:\d(?:_?\d)*+)?)?|\.\d(?:_?\d)*+)(?:[eE][+-]?\d(?:_?\d)*+)?
        | inf(?:inity)?(?![a-z])
        | nan(?![a-z])
    )""",
    re.VERBOSE | re.IGNORECASE,
)


def _split_number_unit(text):
    """Split ``" 12.5e3 ft/s"`` into ``(12500.0, "ft/s")``; ``(None, text)`` if no number."""
    text = text.strip()
    m = _NUMBER.match(text)
    if m is None:
        return None, text
    try:
        number = float(m.group(0))
    except (ValueError, OverflowError):  # pragma: no cover - the pattern is float()'s
        return None, text
    return number, text[m.end():].strip()


def _radian_power(ureg, units):
    """Exponent of radian in the root units of ``units`` (pint counts radian as 1)."""
    root = ureg.get_root_units(units)[1]
    return dict(root._units).get("radian", 0)


def _units_for(ureg, unit, target):
    """Parse ``unit``; a printed key suffix ("W_m2", "g") is read as what it stands for
    when pint's own reading of the text does not fit the target ("g" is gram to pint,
    standard gravity as the suffix of ``deceleration_g``)."""
    alias = SUFFIX_UNITS.get(unit)
    try:
        units = ureg.parse_units(unit)
    except Exception:
        if alias is None:
            raise
        return ureg.parse_units(alias)
    if alias is not None and alias != unit:
        one = ureg.Quantity(1, target)
        fits = ureg.Quantity(1, units).dimensionality == one.dimensionality or (
            one.check("[force]") and ureg.Quantity(1, units).check("[mass]"))
        if not fits:
            return ureg.parse_units(alias)
    return units


def _is_offset_temperature(units):
    names = dict(units._units)
    return len(names) == 1 and next(iter(names)) in (
        "degree_Fahrenheit", "degree_Celsius", "degree_Rankine", "kelvin")


def parse_quantity(value, report_unit, si_unit, name):
    """Turn a number or a "number unit" string into an SI float.

    Rules beyond pint's dimension check (pint counts the radian as dimensionless):

    * an angle (``si_unit`` rad or deg) needs an angle unit (deg, rad, arcmin,
      arcsec, turn...) or a bare number: ``"5 %"`` and ``"0.1 m/m"`` are refused;
    * a rate in rad per time (``"rad/s"``) takes rpm, rad/s, deg/s, rev/s... and
      Hz, which counts cycles (revolutions): ``"7 Hz"`` is 7 rev/s = 420 rpm =
      43.98 rad/s; a bare ``"1/s"`` is refused there as ambiguous (rad or rev?);
    * an absolute temperature (K, degF, degR, degC) is refused when written as a
      difference (``"1600 delta_degF"``); ``"1600 degF"`` is absolute;
    * the key suffixes the CLI prints (``"ft_s"``, ``"W_m2"``, ``"btu_ft2_s"``,
      :data:`SUFFIX_UNITS`) are read as the units they stand for;
    * at most :data:`MAX_QUANTITY_CHARS` characters; the result must be finite.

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
        dimension does not match (message names ``name``, echoes at most a few dozen
        characters of the value and says what is expected).

    Examples
    --------
    >>> round(parse_quantity("2000 lb", "lbf", "N", "weight"), 1)
    8896.4
    >>> round(parse_quantity(1600, "degF", "K", "temperature"), 2)
    1144.26
    >>> round(parse_quantity("7 Hz", "rpm", "rad/s", "spin") / RPM, 6)
    420.0
    """
    import pint

    from rotornet_ctrl._validate import echo

    ureg = _ureg()
    shown = echo(value)
    expected = f"a number, or a number and a unit convertible to {si_unit} (bare: {report_unit})"
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        try:
            number, unit = float(value), ""
        except OverflowError:
            raise ValueError(f"{name} = {shown} is too large; expected {expected}") from None
    elif isinstance(value, str):
        if len(value) > MAX_QUANTITY_CHARS:
            raise ValueError(f"{name} = {shown} is {len(value)} characters long; at most "
                             f"{MAX_QUANTITY_CHARS} are accepted ({expected})")
        number, unit = _split_number_unit(value)
        if number is None:
            raise ValueError(f"{name} = {shown} is not {expected}")
    else:
        raise ValueError(f"{name} = {shown} is not {expected}")
    if not math.isfinite(number):
        raise ValueError(f"{name} = {shown} is not finite; a finite number is required")
    unit = unit or report_unit
    target = ureg.parse_units(si_unit)
    try:
        units = _units_for(ureg, unit, target)
        q = ureg.Quantity(number, units)
    except Exception:  # noqa: BLE001 - any failure to read user text is "unknown unit"
        # (pint's tokenizer raises TokenError, SyntaxError, AssertionError, KeyError ...)
        raise ValueError(f"{name} = {shown}: unknown unit {echo(unit)}; expected "
                         f"a unit convertible to {si_unit}, e.g. {report_unit}") from None
    want_rad = _radian_power(ureg, target)
    got_rad = _radian_power(ureg, units)
    factor = 1.0
    dim_target = ureg.Quantity(1, target).dimensionality
    # A torque per radian written without the radian ("N*m") keeps pint's reading.
    if want_rad != got_rad and not (want_rad < 0 and got_rad == 0):
        if want_rad == 1 and got_rad == 0 and ureg.Quantity(1, units).check("1/[time]") \
                and any(k.endswith("hertz") for k in dict(units._units)):
            factor = 2.0 * math.pi  # Hz counts cycles: 1 Hz = 1 rev/s = 2 pi rad/s
        else:
            if want_rad == 1 and not dict(dim_target):
                need = "an angle unit (deg, rad, arcmin, arcsec, turn) or a bare number"
            elif want_rad == 1 and ureg.Quantity(1, units).check("1/[time]"):
                need = "an angle per time (rpm, rev/s, rad/s, deg/s) or Hz (cycles/s)"
            else:
                need = f"a unit with the angle (radian) part of {si_unit}"
            raise ValueError(f"{name} = {shown}: unit {echo(unit)} is not accepted here; "
                             f"expected {need}, e.g. {report_unit}")
    if _is_offset_temperature(target) and not _is_offset_temperature(units) \
            and q.check("[temperature]"):
        raise ValueError(f"{name} = {shown}: {echo(unit)} is a temperature difference; an "
                         f"absolute temperature is asked for (e.g. degF, degR, K)")
    try:
        try:
            result = float(q.to(target).magnitude) * factor
        except pint.errors.DimensionalityError:
            # A weight written as a mass (the report's "lb"): W = m g0.
            if q.check("[mass]") and ureg.Quantity(1, target).check("[force]"):
                result = float((q * ureg.Quantity(9.80665, "m/s^2")).to(target).magnitude)
            else:
                raise ValueError(
                    f"{name} = {shown}: unit {echo(unit)} is not a {dim_target} quantity "
                    f"(expected something convertible to {si_unit}, e.g. {report_unit})"
                ) from None
    except (pint.errors.PintError, OverflowError, ZeroDivisionError) as exc:
        raise ValueError(f"{name} = {shown}: cannot convert to {si_unit} "
                         f"({type(exc).__name__})") from None
    if not math.isfinite(result):
        raise ValueError(f"{name} = {shown} is {result} in {si_unit}; a finite value is "
                         "required")
    return result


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


#: The unit each report-unit suffix of :func:`both_units` stands for, as the text
#: output spells it; every one is accepted by :func:`parse_quantity` (tests check
#: each against ``_FROM_SI``), so what the CLI prints it also reads.
PRINTED_UNITS = {
    "ft": "ft",
    "ft_s": "ft/s",
    "ft2": "ft^2",
    "in": "in",
    "lb": "lbf",
    "slug": "slug",
    "slug_ft2": "slug*ft^2",
    "slug_ft3": "slug/ft^3",
    "degF": "degF",
    "degR": "degR",
    "deg": "deg",
    "psf": "psf",
    "psi": "psi",
    "ksi": "ksi",
    "rpm": "rpm",
    # BTU above is the International Table Btu: pint's "Btu" is 1055.056 J (rounded,
    # 1.4e-7 off), its "Btu_it" the exact one
    "btu_ft2_s": "Btu_it/ft^2/s",
    "g": "g0",
}

#: Every ``<quantity>_<suffix>`` unit suffix of the JSON keys (and the text tables,
#: which print them) with the unit it stands for: the report's (:data:`PRINTED_UNITS`)
#: and SI.  :func:`parse_quantity` accepts each suffix as a unit spelling.
SUFFIX_UNITS = {
    **PRINTED_UNITS,
    "m": "m",
    "m_s": "m/s",
    "m_s2": "m/s^2",
    "m2": "m^2",
    "in2": "in^2",
    "kg": "kg",
    "kg_m2": "kg*m^2",
    "kg_m3": "kg/m^3",
    "K": "K",
    "rad": "rad",
    "rad_s": "rad/s",
    "Pa": "Pa",
    "N": "N",
    "W_m2": "W/m^2",
    "s": "s",
    "per_s": "1/s",
    "m3_N": "m^3/N",
    "ft3_lb": "ft^3/lbf",
    "N_m3": "N/m^3",
    "lb_ft3": "lbf/ft^3",
    "N_m_per_rad": "N*m/rad",
    "N_m_s_per_rad": "N*m*s/rad",
    "ft_lbf_per_rad": "ft*lbf/rad",
    "ft_lbf_s_per_rad": "ft*lbf*s/rad",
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
