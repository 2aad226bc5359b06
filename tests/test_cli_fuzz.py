"""Property-based fuzz of the command line (issue 15): hostile values for every option.

Every option of every subcommand is discovered from the argparse parser
(:func:`rotornet_ctrl.cli.build_parser`), so a new option is fuzzed without editing
this file.  Each invocation runs in-process through ``rotornet_ctrl.cli.main`` with
captured streams, in a temporary working directory, and must keep the contract:

* exit code in {0, 1, 2, 3};
* on a nonzero code exactly one line on stderr and nothing on stdout;
* never a traceback, never the catch-all "internal error" (every known failure class
  is handled where it arises), no Python/numpy warning text on stderr;
* bounded time: hypothesis' per-example deadline is the hang guard (a parse that
  went quadratic again, a solver that never returns).

Heavy computations are kept out: a value that an option's own type accepts is only
run when the command is light (``LIGHT``) and the option is not a size (elements,
points...); other commands and size options are fuzzed in their invalid space (the
value is discarded when the type accepts it).  Free-text options of heavy commands
(case names, paths) run for real in the ``slow`` test.  Case and gains files are
fuzzed by mutating a valid file (hostile values, unknown keys, deep nesting).
"""

import argparse
import contextlib
import io
import os
from datetime import timedelta

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from rotornet_ctrl.cli import build_parser, main

SIZE = ["size", "--weight", "2000", "--velocity", "26000", "--load-factor", "10",
        "--temperature", "1000", "--material", "x37b-glass", "--safety-factor", "2"]
IDEALIZED = ["idealized", "--weight", "2000", "--area", "2000", "--cd", "1.75", "--velocity",
             "26000", "--angle", "5", "--scale-height", "23500"]

#: A valid, quick invocation of each command; the fuzzed option is set on top of it.
BASE = {
    "size": SIZE,
    "idealized": IDEALIZED,
    "materials": ["materials"],
    "cases": ["cases"],
    "net": ["net", "--loading", "0.1"],
    "modes": ["modes", "--elements", "8"],
    "stability": ["stability", "--net-model", "rigid", "default"],
    "simulate": ["simulate", "cr247-table1", "--quiet"],
    "augment": ["augment", "--net-model", "rigid", "default", "--gain", "1", "--phase", "0"],
    "tune": ["tune", "--net-model", "rigid", "default", "--points", "1"],
    "boundary": ["boundary", "--net-model", "rigid", "default", "--quick", "--hub-radii", "0.15"],
    "augment-map": ["augment-map", "--net-model", "rigid", "default", "--quick"],
    "report": ["report", "--quick", "--quiet"],
    "derive": ["derive", "--no-figure"],
}
#: Commands whose base run takes well under a second: any value is run for real.
LIGHT = {"size", "idealized", "materials", "cases", "net", "modes", "stability", "simulate"}
#: Commands never run by the fuzz (minutes of work, whatever the input): parsed only.
PARSE_ONLY = {"derive", "report"}
#: Options whose valid values scale the work (grid and mesh sizes): invalid space only.
SIZES = {"elements", "harmonic", "modes", "points", "schedule", "hub_radii"}

ALLOWED_CODES = {0, 1, 2, 3}


def _options():
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    out = []
    for name, sp in sorted(sub.choices.items()):
        for a in sp._actions:
            if a.nargs == 0 or isinstance(a, argparse._HelpAction):
                continue  # flags take no value
            out.append((name, a.dest, a))
    return out


OPTIONS = _options()


def _accepted(action, value):
    """Would argparse accept ``value`` for ``action`` (type and choices)?"""
    try:
        x = action.type(value) if action.type else value
    except (argparse.ArgumentTypeError, ValueError, TypeError):
        return False
    return action.choices is None or x in action.choices


def _argv(command, action, value):
    base = list(BASE.get(command, [command]))
    if not action.option_strings:  # the positional (CASE): replace the base's
        pos = [i for i, t in enumerate(base[1:], 1) if not t.startswith("-")
               and not base[i - 1].startswith("--")]
        if pos:
            base[pos[0]] = value
        else:
            base.append(value)
        return base
    opt = action.option_strings[-1]
    if opt in base:
        i = base.index(opt)
        del base[i: i + 2]
    return base + [f"{opt}={value}"]  # "=" so that values starting with "-" stay values


class _Stub(Exception):
    pass


def invoke(argv, tmp_path, monkeypatch, run_command=True):
    """Run ``rotornet argv`` in ``tmp_path``; return (code, stdout, stderr)."""
    monkeypatch.chdir(tmp_path)
    if not run_command:
        from rotornet_ctrl import cli

        real_build = cli.build_parser

        def stubbed():
            p = real_build()

            def stub(args):
                return 0  # parsed: the command itself is not run

            for sp in next(a for a in p._actions
                           if isinstance(a, argparse._SubParsersAction)).choices.values():
                sp.set_defaults(_run=stub)
            return p

        monkeypatch.setattr(cli, "build_parser", stubbed)
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(argv)
    return code, out.getvalue(), err.getvalue()


def check_contract(argv, code, out, err):
    shown = [a[:60] for a in argv]
    assert code in ALLOWED_CODES, (shown, code, err[:300])
    assert "Traceback" not in err, (shown, err[-2000:])
    assert "internal error" not in err, (shown, err[:300])
    assert "Warning:" not in err, (shown, err[:300])  # warnings.showwarning's format
    if code != 0:
        assert err.count("\n") == 1 and err.endswith("\n"), (shown, err[:500])
        assert out == "", (shown, out[:200])


# --- hostile values --------------------------------------------------------------

_NUMBERS = ["nan", "-nan", "inf", "-inf", "Infinity", "1e308", "-1e308", "1e400", "1e-320",
            "9" * 400, "-" + "9" * 30, "0", "-0", "-1", "0x10", "1_0", "١٢", "1e", "--", "-",
            "", " ", "\t", "0.0000", "2**1000", "1/0"]
_UNITS = ["%", "m/m", "Hz", "delta_degF", "psf", "parsecs/wombat", "m**99999", "m^1e308",
          "(", ")", "m/0", "degF/s", "1/s", "kg", "s", "dimensionless", "lb", "deg*m", "rad",
          "__import__('os')", "K", "degC", "rpm", "ft", "m", "ft/s", "eV", "g", "W_m2", "**",
          "m^-", "1e308 m", "degF*degF", "delta_degC", "turn"]
_TEXT = st.text(st.characters(blacklist_categories=("Cs",)), max_size=40)
_LONG = st.builds(lambda n, ch, unit: ch * n + unit, st.integers(150, 3000),
                  st.sampled_from(["1", "x", " ", "9", "e"]), st.sampled_from(["", " lb", " m"]))

hostile = st.one_of(
    st.sampled_from(_NUMBERS),
    st.builds(lambda n, unit: f"{n} {unit}", st.sampled_from(_NUMBERS[:12] + ["1", "5", "-3"]),
              st.sampled_from(_UNITS)),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**30), 10**30).map(str),
    _LONG,
    _TEXT,
)

FUZZ = settings(max_examples=12, deadline=timedelta(seconds=60),
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.filter_too_much, HealthCheck.too_slow])


def _runs_for_real(command, dest, action, value):
    if command in PARSE_ONLY or command not in BASE:
        return False
    if not _accepted(action, value):
        return True  # refused by argparse: nothing is computed
    return command in LIGHT and dest not in SIZES


_FAST = [(c, d, a) for c, d, a in OPTIONS
         if c in LIGHT or a.type is not None or a.choices is not None or c in PARSE_ONLY
         or c not in BASE]
_SLOW = [(c, d, a) for c, d, a in OPTIONS if (c, d, a) not in _FAST]


@pytest.mark.parametrize("command, dest, action", _FAST,
                         ids=[f"{c}-{d}" for c, d, _ in _FAST])
@FUZZ
@given(value=hostile)
def test_hostile_value_keeps_the_contract(command, dest, action, value, tmp_path_factory,
                                          monkeypatch):
    heavy = command not in LIGHT and command not in PARSE_ONLY and command in BASE
    if (heavy or dest in SIZES) and action.type is not None:
        assume(not _accepted(action, value))  # their valid space is not fuzzed (cost)
    argv = _argv(command, action, value)
    real = _runs_for_real(command, dest, action, value)
    code, out, err = invoke(argv, tmp_path_factory.mktemp("run"), monkeypatch, real)
    check_contract(argv, code, out, err)


@pytest.mark.slow
@pytest.mark.parametrize("command, dest, action", _SLOW,
                         ids=[f"{c}-{d}" for c, d, _ in _SLOW])
@settings(FUZZ, max_examples=3)  # augment-map --quick is ~8 s a run
@given(value=hostile)
def test_hostile_free_text_of_heavy_commands(command, dest, action, value, tmp_path_factory,
                                             monkeypatch):
    argv = _argv(command, action, value)
    code, out, err = invoke(argv, tmp_path_factory.mktemp("run"), monkeypatch, True)
    check_contract(argv, code, out, err)


def test_every_option_is_fuzzed():
    # the discovery found the options the issue names, and each is in one test
    found = {(c, d) for c, d, _ in OPTIONS}
    assert {("modes", "elements"), ("modes", "harmonic"), ("stability", "spin"),
            ("size", "temperature"), ("tune", "points"), ("simulate", "case")} <= found
    assert len(_FAST) + len(_SLOW) == len(OPTIONS)


# --- case and gains files ------------------------------------------------------------

def _case_keys():
    import tomllib

    from rotornet_ctrl.entry.case import case_path

    data = tomllib.loads(case_path("cr247-table1").read_text())
    return [(sec, key) for sec, table in data.items() if isinstance(table, dict)
            for key in table]


def _toml_value(value):
    """``value`` as a TOML basic string."""
    esc = value.replace("\\", "\\\\").replace('"', '\\"')
    esc = "".join(c if c.isprintable() else f"\\u{ord(c):04x}" for c in esc)
    return f'"{esc}"'


_RAW = st.sampled_from(["nan", "inf", "-inf", "1e308", "-1e308", str(10**400), "0", "-1",
                        "true", "[]", "{}", "[1, 2]", "{a = 1}", "1979-05-27",
                        "[" * 3000 + "]" * 3000, "{a=" * 600 + "1" + "}" * 600,
                        '"' + "x" * 5000 + '"', '"1 ' + "m" * 300 + '"'])


@st.composite
def case_mutation(draw):
    keys = _case_keys()
    sec, key = draw(st.sampled_from(keys + [("program", "unknown_key"), ("nosuch", "x")]))
    raw = draw(st.one_of(_RAW, hostile.map(_toml_value)))
    return sec, key, raw


def _mutated_case(sec, key, raw):
    from rotornet_ctrl.entry.case import case_path

    lines = case_path("cr247-table1").read_text().splitlines()
    out, current, done = [], "", False
    for line in lines:
        s = line.strip()
        if s.startswith("[") and s.endswith("]"):
            if current == sec and not done:
                out.append(f"{key} = {raw}")
                done = True
            current = s[1:-1]
        elif current == sec and s.split("=")[0].strip() == key:
            out.append(f"{key} = {raw}")
            done = True
            continue
        out.append(line)
    if not done:
        if current != sec:
            out.append(f"[{sec}]")
        out.append(f"{key} = {raw}")
    return "\n".join(out) + "\n"  # invalid TOML is a fair input too


@pytest.mark.slow
@settings(FUZZ, max_examples=40)
@given(mutation=case_mutation())
def test_hostile_case_file_keeps_the_contract(mutation, tmp_path_factory, monkeypatch):
    # `simulate` is the command that reads every key of a case file
    tmp = tmp_path_factory.mktemp("case")
    f = tmp / "case.toml"
    f.write_text(_mutated_case(*mutation))
    argv = ["simulate", str(f), "--quiet"]
    code, out, err = invoke(argv, tmp, monkeypatch)
    check_contract(argv, code, out, err)


@pytest.mark.parametrize("raw", ["nan", "1e308", str(10**400), "[" * 3000 + "]" * 3000,
                                 '"1 ' + "m" * 300 + '"', '"5 %"', '"5 m"', "true"])
def test_hostile_case_values_are_refused_as_input(raw, tmp_path, monkeypatch):
    # the deterministic core of the case-file fuzz: each is an input error (exit 2)
    f = tmp_path / "case.toml"
    f.write_text(_mutated_case("entry", "angle", raw))
    argv = ["simulate", str(f), "--quiet"]
    code, out, err = invoke(argv, tmp_path, monkeypatch)
    check_contract(argv, code, out, err)
    assert code == 2, err


_GAINS = ('[augmentation]\nactuator = "series"\ngain = 0.5\nphase_deg = 20.0\n'
          'ks_N_m_per_rad = 3e5\ncs_N_m_s_per_rad = 1e4\ngyro_lag_s = 0.0\n')


@st.composite
def gains_text(draw):
    keys = ["gain", "phase_deg", "actuator", "ks_N_m_per_rad", "cs_N_m_s_per_rad",
            "gyro_lag_s", "other"]
    key = draw(st.sampled_from(keys))
    raw = draw(st.one_of(_RAW, hostile.map(_toml_value)))
    lines = [ln for ln in _GAINS.splitlines() if not ln.startswith(key + " ")]
    if draw(st.booleans()):
        return "\n".join(lines + [f"{key} = {raw}"]) + "\n"
    return draw(st.sampled_from(["", "\x00\xff", "= 1", "[a]\n[a]\n", "gain = [[[[[["])) + raw


@settings(FUZZ, max_examples=40)
@given(text=gains_text())
def test_hostile_gains_file_keeps_the_contract(text, tmp_path_factory, monkeypatch):
    tmp = tmp_path_factory.mktemp("gains")
    f = tmp / "gains.toml"
    f.write_bytes(text.encode("utf-8", "surrogatepass"))
    argv = ["stability", "--net-model", "rigid", "default", "--gains", str(f)]
    code, out, err = invoke(argv, tmp, monkeypatch)
    check_contract(argv, code, out, err)


@pytest.mark.parametrize("make", [
    lambda p: p.mkdir(),                      # a directory
    lambda p: p.write_text(""),               # empty
    lambda p: p.write_bytes(b"\xff\xfe\x00"),  # not UTF-8
])
def test_gains_path_faults(make, tmp_path, monkeypatch):
    f = tmp_path / "g.toml"
    make(f)
    argv = ["stability", "--net-model", "rigid", "default", "--gains", str(f)]
    code, out, err = invoke(argv, tmp_path, monkeypatch)
    check_contract(argv, code, out, err)
    assert code == 2


@pytest.mark.skipif(os.geteuid() == 0, reason="root reads any file")
def test_unreadable_gains_file(tmp_path, monkeypatch):
    f = tmp_path / "g.toml"
    f.write_text(_GAINS)
    f.chmod(0)
    argv = ["stability", "--net-model", "rigid", "default", "--gains", str(f)]
    code, out, err = invoke(argv, tmp_path, monkeypatch)
    check_contract(argv, code, out, err)
    assert code == 2
