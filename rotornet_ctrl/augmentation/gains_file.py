"""Augmentation gains in a small TOML file, read by the stability commands and the simulator.

Format (SI, angles in degrees as the CLI prints them)::

    # rotornet_ctrl augmentation gains
    [augmentation]
    actuator = "series"          # "stiff" or "series"
    gain = 1.25                  # |A|, rad of hub tilt per rad of gyro error
    phase_deg = 92.5             # phase of A, positive in the spin direction
    ks_N_m_per_rad = 3.0e5       # series spring (series actuator only)
    cs_N_m_s_per_rad = 4.0e3     # series damper (series actuator only)
    gyro_lag_s = 0.0             # gyro first-order lag

    [schedule]                   # optional: gains tuned at several points
    variable = "time_s"
    points = [...]
    gain = [...]
    phase_deg = [...]
    ks_N_m_per_rad = [...]
    cs_N_m_s_per_rad = [...]

Read with :mod:`tomllib`; written by hand (a few scalar and array keys), with
``repr`` of each float so that reading back gives the same numbers bit for bit.
"""

import math
import tomllib

from rotornet_ctrl._io import atomic_write, check_output_file

from rotornet_ctrl.augmentation.loop import AugmentationGains
from rotornet_ctrl.augmentation.tuning import GainSchedule

__all__ = ["write_gains", "read_gains", "read_schedule"]

_SCALAR_KEYS = {"actuator", "gain", "phase_deg", "ks_N_m_per_rad", "cs_N_m_s_per_rad",
                "gyro_lag_s"}
_SCHEDULE_KEYS = {"variable", "points", "gain", "phase_deg", "ks_N_m_per_rad",
                  "cs_N_m_s_per_rad"}


def _f(x):
    x = float(x)
    if not math.isfinite(x):
        raise ValueError(f"refusing to write a non-finite number ({x}) to a gains file")
    return repr(x)


def _arr(xs):
    return "[" + ", ".join(_f(x) for x in xs) + "]"


def write_gains(path, gains, schedule=None, comment=None, force=False):
    """Write gains (and optionally a schedule) to a TOML file.

    Parameters
    ----------
    path : str or pathlib.Path
        File to write.
    gains : AugmentationGains
        The fixed gain set.
    schedule : GainSchedule, optional
        A schedule to store beside it.
    comment : str, optional
        One-line comment written at the top (e.g. how the gains were tuned).
    force : bool, optional
        Replace an existing file that is not a gains file (refused otherwise).

    Returns
    -------
    pathlib.Path
        The file written.
    """
    lines = ["# rotornet_ctrl augmentation gains (SI; phase positive in the spin direction)"]
    if comment:
        lines += [f"# {line}" for line in str(comment).splitlines()]
    lines += ["[augmentation]", f'actuator = "{gains.actuator}"', f"gain = {_f(gains.gain)}",
              f"phase_deg = {_f(math.degrees(gains.phase))}"]
    if gains.ks is not None:
        lines += [f"ks_N_m_per_rad = {_f(gains.ks)}", f"cs_N_m_s_per_rad = {_f(gains.cs)}"]
    lines.append(f"gyro_lag_s = {_f(gains.gyro_lag)}")
    if schedule is not None:
        if schedule.gains[0].gyro_lag != gains.gyro_lag:
            raise ValueError("the schedule's gyro lag differs from the fixed gains'")
        var = str(schedule.variable).replace('"', "")
        lines += ["", "[schedule]", f'variable = "{var}"', f"points = {_arr(schedule.points)}",
                  f"gain = {_arr(g.gain for g in schedule.gains)}",
                  f"phase_deg = {_arr(math.degrees(g.phase) for g in schedule.gains)}"]
        if schedule.gains[0].ks is not None:
            lines += [f"ks_N_m_per_rad = {_arr(g.ks for g in schedule.gains)}",
                      f"cs_N_m_s_per_rad = {_arr(g.cs for g in schedule.gains)}"]
    path = check_output_file(path, "gains file", kind=is_gains_file, force=force)
    with atomic_write(path) as fh:  # a failed write leaves the previous gains file valid
        fh.write("\n".join(lines) + "\n")
    return path


def is_gains_file(data):
    """Whether ``data`` (bytes) is a gains file (TOML with an ``[augmentation]`` table)."""
    try:
        return "augmentation" in tomllib.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, tomllib.TOMLDecodeError):
        return False


def _load(path):
    from rotornet_ctrl._validate import read_toml  # every read fault a ValueError

    return read_toml(path, "gains file")


def _num(table, key, where):
    val = table[key]
    if isinstance(val, bool) or not isinstance(val, (int, float)):
        raise ValueError(f"{where}.{key} = {val!r} is not a number")
    return float(val)


def read_gains(path):
    """Read the fixed gain set of a gains file.

    Parameters
    ----------
    path : str or pathlib.Path
        TOML file written by :func:`write_gains` (or by hand in that format).

    Returns
    -------
    AugmentationGains

    Raises
    ------
    ValueError
        For a missing file, invalid TOML, a missing or unknown key, or a bad value.
    """
    data = _load(path)
    fixed = _fixed(data)
    _schedule(data, fixed)  # a malformed [schedule] is refused, not silently ignored
    return fixed


def _fixed(data):
    unknown = set(data) - {"augmentation", "schedule"}
    if unknown:
        raise ValueError(f"gains file: unknown table {sorted(unknown)[0]!r}; "
                         "allowed: augmentation, schedule")
    if "augmentation" not in data:
        raise ValueError("gains file: the [augmentation] table is missing")
    t = data["augmentation"]
    bad = set(t) - _SCALAR_KEYS
    if bad:
        raise ValueError(f"augmentation.{sorted(bad)[0]} is not a known key; allowed: "
                         + ", ".join(sorted(_SCALAR_KEYS)))
    for key in ("actuator", "gain", "phase_deg"):
        if key not in t:
            raise ValueError(f"augmentation.{key} is missing")
    actuator = t["actuator"]
    if actuator not in ("stiff", "series"):
        raise ValueError(f"augmentation.actuator = {actuator!r} is not one of 'stiff', 'series'")
    ks = cs = None
    if actuator == "series":
        for key in ("ks_N_m_per_rad", "cs_N_m_s_per_rad"):
            if key not in t:
                raise ValueError(f"augmentation.{key} is missing (series actuator)")
        ks = _num(t, "ks_N_m_per_rad", "augmentation")
        cs = _num(t, "cs_N_m_s_per_rad", "augmentation")
    elif "ks_N_m_per_rad" in t or "cs_N_m_s_per_rad" in t:
        raise ValueError("augmentation: ks/cs given for the stiff actuator; use actuator = \"series\"")
    lag = _num(t, "gyro_lag_s", "augmentation") if "gyro_lag_s" in t else 0.0
    return AugmentationGains(_num(t, "gain", "augmentation"),
                             math.radians(_num(t, "phase_deg", "augmentation")), ks, cs, lag)


def read_schedule(path):
    """Read the ``[schedule]`` table of a gains file as a :class:`GainSchedule` (or None)."""
    data = _load(path)
    return _schedule(data, _fixed(data))


def _schedule(data, fixed):
    if "schedule" not in data:
        return None
    t = data["schedule"]
    if not isinstance(t, dict):
        raise ValueError("gains file: schedule must be a table ([schedule])")
    bad = set(t) - _SCHEDULE_KEYS
    if bad:
        raise ValueError(f"schedule.{sorted(bad)[0]} is not a known key")
    need = ["variable", "points", "gain", "phase_deg"]
    if fixed.actuator == "series":
        need += ["ks_N_m_per_rad", "cs_N_m_s_per_rad"]
    for key in need:
        if key not in t:
            raise ValueError(f"schedule.{key} is missing")
    if not isinstance(t["variable"], str) or not t["variable"].strip():
        raise ValueError(f"schedule.variable = {t['variable']!r} must be a non-empty string")
    if not isinstance(t["points"], list) or len(t["points"]) < 2:
        raise ValueError("schedule.points must be an array of at least 2 numbers")
    n = len(t["points"])
    for key in need[1:]:
        if not isinstance(t[key], list) or len(t[key]) != n:
            raise ValueError(f"schedule.{key} must be an array of {n} numbers")
        for i, x in enumerate(t[key]):
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                raise ValueError(f"schedule.{key}[{i}] = {x!r} is not a finite number")
    gains = []
    for i in range(n):
        ks = t["ks_N_m_per_rad"][i] if fixed.actuator == "series" else None
        cs = t["cs_N_m_s_per_rad"][i] if fixed.actuator == "series" else None
        gains.append(AugmentationGains(float(t["gain"][i]), math.radians(float(t["phase_deg"][i])),
                                       None if ks is None else float(ks),
                                       None if cs is None else float(cs), fixed.gyro_lag))
    try:
        return GainSchedule(str(t["variable"]), [float(x) for x in t["points"]], tuple(gains))
    except ValueError as exc:
        raise ValueError(f"gains file: [schedule]: {exc}") from None
