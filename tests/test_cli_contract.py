"""The command-line contract (issue 15): exit codes, one stderr line, units, sizes, pipes.

Each example of the issue is reproduced here (it failed before the fix: a traceback,
exit 0 with a wrong number, or a bare "invalid value").  Commands run in-process
through ``rotornet_ctrl.cli.main`` except where a real pipe is needed.
"""

import json
import math
import os
import re
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

from rotornet_ctrl import units as u
from rotornet_ctrl.cli import main
from rotornet_ctrl.errors import ComputationError

SIZE = ["size", "--weight", "2000", "--velocity", "26000", "--load-factor", "10",
        "--temperature", "1000", "--material", "x37b-glass", "--safety-factor", "2"]


def run(capsys, argv):
    """Run ``rotornet argv``; return (code, stdout, stderr lines)."""
    code = main(argv)
    cap = capsys.readouterr()
    return code, cap.out, cap.err.splitlines()


def assert_error(capsys, argv, code, *words):
    got, out, err = run(capsys, argv)
    assert got == code, (argv, got, err)
    assert out == "", "nothing on stdout on error"
    assert len(err) == 1, err
    assert "Traceback" not in err[0]
    for w in words:
        assert w in err[0], (w, err[0])
    return err[0]


def with_option(base, name, value):
    args = list(base)
    if name in args:
        args[args.index(name) + 1] = value
    else:
        args += [name, value]
    return args


# --- argparse keeps the reason --------------------------------------------------

def test_wrong_dimension_names_the_dimension_and_the_expected_unit(capsys):
    # was: "argument --weight: invalid weight value: '2000 m'"
    line = assert_error(capsys, with_option(SIZE, "--weight", "2000 m"), 2,
                        "--weight", "'2000 m'", "[mass]", "lbf")
    assert "invalid weight value" not in line


def test_range_is_stated_for_bounded_options(capsys):
    assert_error(capsys, ["modes", "--elements", "0"], 2, "elements", "[4, 400]")
    assert_error(capsys, ["net", "--gamma-tip", "95"], 2, "gamma_tip", "(0, 90)")
    assert_error(capsys, ["modes", "--hub-radius", "1"], 2, "hub_radius_over_R", "[0, 1)")
    # quantities: the range in the report's unit whatever unit was written
    assert_error(capsys, ["modes", "--coning", "1 rad"], 2, "coning = 57.2958 deg",
                 "[0, 45] deg")
    assert_error(capsys, ["materials", "--temperature", "-500 degF"], 2,
                 "(-459.67, 100000] degF")


# --- overflow and size ------------------------------------------------------------

@pytest.mark.parametrize("argv, words", [
    (["modes", "--harmonic", "9" * 400], ["harmonic", "400 characters", "[0, 100]"]),
    (["modes", "--elements", str(10**9)], ["elements", "[4, 400]"]),
    (["modes", "--modes", "-1"], ["modes", "[1, 100]"]),
    (["net", "--loading", "1e308"], ["loading", "[0, 1e+06]"]),
    (["net", "--hub-radius", "nan"], ["hub_radius_over_R", "not finite"]),
    (["net", "--tab-radius-increase", "inf"], ["tab_radius_increase", "not finite"]),
    (SIZE[:-2] + ["--safety-factor", "1e400"], ["safety_factor", "not finite"]),
    (with_option(SIZE, "--weight", "1e308"), ["weight", "finite"]),  # 1e308 lbf = inf N
    (with_option(SIZE, "--weight", "9" * 400), ["weight", "at most 200"]),
    (["tune", "default", "--points", "100000"], ["points", "[1, 500]"]),
])
def test_overflow_and_size_refused_before_computing(capsys, argv, words):
    assert_error(capsys, argv, 2, *words)


def _deep_toml(tmp_path, depth=5000):
    f = tmp_path / "deep.toml"
    f.write_text("description = 'x'\na = " + "[" * depth + "]" * depth + "\n")
    return f


def test_deeply_nested_case_file_is_refused(capsys, tmp_path):
    # was: RecursionError traceback from tomllib
    f = _deep_toml(tmp_path)
    assert_error(capsys, ["simulate", str(f)], 2, "nested too deeply")


def test_deeply_nested_gains_file_is_refused(capsys, tmp_path):
    f = _deep_toml(tmp_path)
    assert_error(capsys, ["stability", "default", "--gains", str(f)], 2, "gains file",
                 "nested too deeply")


def test_toml_integers_outside_64_bit_and_nonfinite_floats_refused(tmp_path):
    from rotornet_ctrl._validate import read_toml

    big = tmp_path / "big.toml"
    big.write_text(f"x = {10**400}\n")
    with pytest.raises(ValueError, match="64-bit"):
        read_toml(big, "case file")
    nan = tmp_path / "nan.toml"
    nan.write_text("[s]\ny = [1.0, nan]\n")
    with pytest.raises(ValueError, match=r"s\.y\[1\] = nan is not finite"):
        read_toml(nan, "case file")


def test_nonfinite_result_is_a_computation_error_naming_the_quantity(capsys, monkeypatch):
    from rotornet_ctrl.cli import _common, cmd_cases

    with pytest.raises(ComputationError, match=r"table\[1\]\.cd = inf"):
        _common.check_result({"table": [{"cd": 1.0}, {"cd": math.inf}]})
    with pytest.raises(ComputationError, match=r"x\[2\] = nan"):
        _common.check_result({"x": np.array([0.0, 1.0, np.nan])})

    def fake_run(args):
        _common.emit_json({"ok": 1.0, "growth_rate_per_s": float("nan")})
        return 0

    monkeypatch.setattr(cmd_cases, "run", fake_run)
    assert_error(capsys, ["cases"], 1, "growth_rate_per_s = nan")


@pytest.mark.parametrize("printed, code", [
    ("time to double       inf s\n", 1), ("growth -nan 1/s\n", 1), ("x = INF\n", 1),
    ("information on infinite and nano things\n", 0), ("x = 1.5e+300\n", 0),
])
def test_text_output_is_checked_finite(capsys, monkeypatch, printed, code):
    from rotornet_ctrl.cli import cmd_cases

    def text(args):
        print("header")
        print(printed, end="")
        return 0

    monkeypatch.setattr(cmd_cases, "run", text)
    if code:
        assert_error(capsys, ["cases"], 1, "not finite", printed.strip()[:10])
    else:
        assert run(capsys, ["cases"])[:2] == (0, "header\n" + printed)


def test_half_printed_output_is_dropped_on_error(capsys, monkeypatch):
    from rotornet_ctrl.cli import cmd_cases

    def half(args):
        print("first table row")
        raise ComputationError("solver did not converge at row 2")

    monkeypatch.setattr(cmd_cases, "run", half)
    assert_error(capsys, ["cases"], 1, "row 2")


# --- units --------------------------------------------------------------------------

@pytest.mark.parametrize("text", ["5 %", "0.1 m/m", "3 dimensionless", "0.2 percent"])
def test_angle_needs_an_angle_unit(capsys, text):
    # was accepted: pint's radian is dimensionless
    with pytest.raises(ValueError, match="angle unit"):
        u.parse_quantity(text, "deg", "rad", "beta")
    assert_error(capsys, ["stability", "default", "--beta", text], 2, "beta", "angle unit")


@pytest.mark.parametrize("text, deg", [("5", 5.0), ("5 deg", 5.0), ("0.1 rad", math.degrees(0.1)),
                                       ("300 arcmin", 5.0), ("0.25 turn", 90.0)])
def test_angle_units_accepted(text, deg):
    assert u.parse_quantity(text, "deg", "rad", "beta") == pytest.approx(math.radians(deg),
                                                                        rel=1e-12)


@pytest.mark.parametrize("text, rpm", [("7 Hz", 420.0), ("420 rpm", 420.0), ("420", 420.0),
                                       ("7 rev/s", 420.0), ("44 rad/s", 44 * 60 / (2 * math.pi)),
                                       ("2520 deg/s", 420.0)])
def test_rates(text, rpm):
    # 1 Hz = 1 cycle/s = 60 rpm (was: 7 Hz read as 7 rad/s = 66.8 rpm)
    assert u.parse_quantity(text, "rpm", "rad/s", "spin") == pytest.approx(rpm * u.RPM,
                                                                          rel=1e-12)


def test_rate_in_bare_per_second_is_ambiguous():
    with pytest.raises(ValueError, match="Hz"):
        u.parse_quantity("7 1/s", "rpm", "rad/s", "spin")


def test_spin_in_hz_through_the_cli(capsys):
    code, out, _ = run(capsys, ["stability", "--net-model", "rigid",
                                "default", "--spin", "7 Hz", "--json"])
    assert code == 0
    assert json.loads(out)["spin_rate_rpm"] == pytest.approx(420.0, rel=1e-12)


def test_temperature_difference_refused_absolute_accepted(capsys):
    with pytest.raises(ValueError, match="temperature difference"):
        u.parse_quantity("1600 delta_degF", "degF", "K", "temperature")
    assert u.parse_quantity("1600 degF", "degF", "K", "t") == pytest.approx(
        u.degF_to_K(1600.0), rel=1e-15)
    assert u.parse_quantity("2059.67 degR", "degF", "K", "t") == pytest.approx(
        u.degF_to_K(1600.0), rel=1e-12)
    assert_error(capsys, with_option(SIZE, "--temperature", "1600 delta_degF"), 2,
                 "temperature difference")


def test_psf_accepted_on_the_command_line_and_in_case_files(tmp_path):
    assert u.parse_quantity("1 psf", "psf", "Pa", "q") == pytest.approx(u.PSF, rel=1e-15)
    from rotornet_ctrl.entry.case import case_path, load_case

    text = case_path("cr247-mars").read_text().replace(
        'kind = "mars-mean"', 'kind = "mars-mean"\nsurface_pressure = "12.5 psf"')
    f = tmp_path / "mars-psf.toml"
    f.write_text(text)
    case = load_case(f)
    assert case.atmosphere.surface_pressure == pytest.approx(12.5 * u.PSF, rel=1e-12)


def test_case_file_angle_needs_an_angle_unit(tmp_path):
    from rotornet_ctrl.entry.case import case_path, load_case

    text = case_path("cr247-table1").read_text().replace('angle = "5 deg"', 'angle = "5 %"')
    f = tmp_path / "pct.toml"
    f.write_text(text)
    with pytest.raises(ValueError, match="entry.angle.*angle unit"):
        load_case(f)


@pytest.mark.parametrize("suffix", sorted(u.PRINTED_UNITS))
def test_every_printed_report_unit_is_read_back(suffix):
    # round trip: the CLI prints x in the report unit; reading "x <unit>" gives the
    # SI value back (_FROM_SI is the printing side)
    si = {"ft": "m", "ft_s": "m/s", "ft2": "m^2", "in": "m", "lb": "N", "slug": "kg",
          "slug_ft2": "kg*m^2", "slug_ft3": "kg/m^3", "degF": "K", "degR": "K", "deg": "rad",
          "psf": "Pa", "psi": "Pa", "ksi": "Pa", "rpm": "rad/s", "btu_ft2_s": "W/m^2",
          "g": "m/s^2"}[suffix]
    x_si = 1234.5
    shown = u._FROM_SI[suffix](x_si)
    for spelling in (u.PRINTED_UNITS[suffix], suffix):
        back = u.parse_quantity(f"{shown!r} {spelling}", spelling, si, "x")
        # 1e-9: pint's Btu (International Table) and g0 agree with units.BTU to ~1e-12
        assert back == pytest.approx(x_si, rel=1e-9), spelling


# Last "_" segments of a JSON key that are units; a key ending in one of them must
# have its unit suffix in units.SUFFIX_UNITS (so a new unit is not forgotten).
_UNIT_TOKENS = {"m", "s", "s2", "m2", "m3", "ft", "ft2", "ft3", "K", "Pa", "N", "rad", "deg",
                "lb", "psf", "psi", "ksi", "rpm", "g", "kg", "slug", "in", "in2", "degF", "degR",
                "W", "lbf", "Hz"}

_COLLECT = [
    SIZE,
    ["net", "--loading", "0.1"],
    ["stability", "--net-model", "rigid", "default"],
    ["materials"],
    ["idealized", "--weight", "2000", "--area", "2000", "--cd", "1.75", "--velocity",
     "26000", "--angle", "5", "--scale-height", "23500"],
]


def _keys(obj):
    if isinstance(obj, dict):
        for k, val in obj.items():
            yield k
            yield from _keys(val)
    elif isinstance(obj, list):
        for val in obj:
            yield from _keys(val)


def _suffix(key):
    parts = key.split("_")
    for i in range(1, len(parts)):
        s = "_".join(parts[i:])
        if s in u.SUFFIX_UNITS:
            return s
    return None


def test_every_unit_the_cli_prints_is_accepted(capsys):
    ureg = u._ureg()
    seen = set()
    for argv in _COLLECT:
        code, out, _ = run(capsys, argv + ["--json"])
        assert code == 0, argv
        for key in _keys(json.loads(out)):
            s = _suffix(key)
            if s is None:
                assert key.split("_")[-1] not in _UNIT_TOKENS, f"unknown unit suffix in {key}"
                continue
            seen.add(s)
        # the text tables print the same units (some as the suffix spelling)
        code, out, _ = run(capsys, argv)
        assert code == 0
        for tok in re.findall(r"\d\s+([A-Za-z][A-Za-z0-9_^/*]*)\s*$", out, re.M):
            if tok in u.SUFFIX_UNITS or tok in u.PRINTED_UNITS.values():
                seen.add(tok)
    assert {"ft", "ft_s", "degF", "psf", "rpm", "btu_ft2_s", "W_m2", "kg_m3"} <= seen
    for s in seen:
        text = u.SUFFIX_UNITS.get(s, s)
        ureg.parse_units(text)  # pint reads it
        u._units_for(ureg, s, ureg.parse_units(text))  # and so does parse_quantity


# --- parsing cost and echo --------------------------------------------------------

@pytest.mark.parametrize("size", [10**3, 10**5])
def test_long_values_refused_with_a_short_echo(capsys, size):
    # was: 126 s to refuse a 100 kB argument, echoed whole on stderr
    line = assert_error(capsys, with_option(SIZE, "--weight", "1" * size + " lb"), 2,
                        f"{size + 3} characters")
    assert len(line) < 300


def test_long_unit_in_a_case_file_refused_with_a_short_echo(tmp_path):
    from rotornet_ctrl.entry.case import case_path, load_case

    text = case_path("cr247-table1").read_text().replace(
        'angle = "5 deg"', f'angle = "5 {"d" * 300_000}"')
    f = tmp_path / "long.toml"
    f.write_text(text)
    with pytest.raises(ValueError, match="characters long") as exc:
        load_case(f)
    assert len(str(exc.value)) < 400


def test_splitter_reads_what_float_reads():
    for text, want in [("12.5e3 ft/s", (12500.0, "ft/s")), ("1_000 ft", (1000.0, "ft")),
                       (".5", (0.5, "")), ("-3e-2deg", (-0.03, "deg")), ("5 eV", (5.0, "eV")),
                       ("inf", (math.inf, "")), ("nanometre", (None, "nanometre")),
                       ("e5", (None, "e5")), ("+", (None, "+"))]:
        assert u._split_number_unit(text) == want, text


def test_long_argument_and_choice_echo_cut(capsys):
    assert_error(capsys, ["modes", "--net", "x" * 3000], 2, "3000 characters", "standard")
    assert_error(capsys, ["cases", "y" * 5000], 2, "5000 characters")
    assert_error(capsys, ["cases", "a\nb"], 2)  # a newline in an argument stays one line


# --- the edge: warnings, unexpected exceptions, Ctrl-C, pipes --------------------

def test_library_warnings_do_not_leak_own_warnings_are_one_line(capsys, monkeypatch):
    from rotornet_ctrl.cli import cmd_cases

    def noisy(args):
        np.log(np.zeros(1))  # RuntimeWarning: divide by zero
        warnings.warn("pint-ish noise", DeprecationWarning, stacklevel=1)
        print("done")
        return 0

    monkeypatch.setattr(cmd_cases, "run", noisy)
    code, out, err = run(capsys, ["cases"])
    assert (code, out, err) == (0, "done\n", [])


def test_own_warnings_are_shown_once_after_success(capsys, monkeypatch):
    from rotornet_ctrl.cli import cmd_cases
    from rotornet_ctrl.errors import RotornetWarning

    def caveat(args):
        for _ in range(3):
            warnings.warn("condition off equilibrium\nsecond line", RotornetWarning,
                          stacklevel=1)
        return 0

    monkeypatch.setattr(cmd_cases, "run", caveat)
    code, out, err = run(capsys, ["cases"])
    assert (code, out) == (0, "")
    assert err == ["rotornet: warning: condition off equilibrium second line"]


def test_unreadable_file_is_an_input_error(tmp_path, monkeypatch):
    import rotornet_ctrl._io as io
    from rotornet_ctrl._validate import read_toml

    f = tmp_path / "g.toml"
    f.write_text("a = 1\n")

    def denied(*args, **kwargs):
        raise PermissionError(13, "Permission denied", str(f))

    # root reads any file: the denial is patched into the one file reader
    monkeypatch.setattr(io, "open", denied, raising=False)
    with pytest.raises(ValueError, match="gains file = .* cannot be read .permission denied"):
        read_toml(f, "gains file")


@pytest.mark.parametrize("exc, code, word", [
    (KeyError("x"), 1, "internal error: KeyError"),
    (ZeroDivisionError("float division by zero"), 1, "internal error"),
    (MemoryError(), 1, "out of memory"),
    (RecursionError(), 1, "recursion"),
    (OverflowError("math range error"), 1, "OverflowError"),
    (ComputationError("solver did not converge"), 1, "did not converge"),
    (ValueError("beta = 'x' is not a number\nsecond line"), 2, "second line"),
    (KeyboardInterrupt(), 130, "interrupted"),
])
def test_every_exception_is_one_line(capsys, monkeypatch, exc, code, word):
    from rotornet_ctrl.cli import cmd_cases

    def boom(args):
        raise exc

    monkeypatch.setattr(cmd_cases, "run", boom)
    assert_error(capsys, ["cases"], code, word)


def test_no_command_is_one_line(capsys):
    assert_error(capsys, [], 2, "command is required")


def test_help_states_the_exit_codes(capsys):
    code, out, _ = run(capsys, ["--help"])
    assert code == 0
    for c in ("0 ", "1 ", "2 ", "3 ", "130", "141"):
        assert f"\n  {c}" in out


@pytest.mark.parametrize("argv", [["net", "--json"], ["cases"],
                                  ["stability", "--net-model", "rigid", "default"]])
def test_broken_pipe_exits_quietly(argv):
    # `rotornet net --json | head -c 100`: the reader closes the pipe before all is
    # written.  Was: a BrokenPipeError traceback.  Now: exit 141, nothing on stderr.
    env = {**os.environ, "MPLBACKEND": "Agg"}
    root = Path(__file__).resolve().parents[1]
    p = subprocess.Popen([sys.executable, "-m", "rotornet_ctrl.cli", *argv], cwd=root,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    p.stdout.close()
    err = p.stderr.read().decode()
    assert p.wait() == 141
    assert err == ""
