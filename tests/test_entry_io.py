"""Entry cases, results and command line: bad input, files, JSON keys."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from rotornet_ctrl.cli import main
from rotornet_ctrl.entry import load_case, simulate
from rotornet_ctrl.entry.result import HISTORY_FIELDS

FIG17 = open(load_case("cr247-fig17").source).read()


def _write(tmp_path, text, name="case.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


@pytest.mark.parametrize("edit, key, expected", [
    (lambda s: s.replace('weight = "2000 lb"', ""), "vehicle.weight", "missing"),
    (lambda s: s.replace('[entry]', '[entry]\nspeed = "1 ft/s"'), "entry.speed", "unknown key"),
    (lambda s: s.replace('velocity = "26000 ft/s"', 'velocity = "26000 lb"'), "entry.velocity",
     "ft/s"),
    (lambda s: s.replace('weight = "60 lb"', 'weight = "-60 lb"'), "rotor.weight", "> 0"),
    (lambda s: s.replace('weight = "60 lb"', 'weight = "3000 lb"'), "rotor.weight", "less than"),
    (lambda s: s.replace('angle = "5 deg"', 'angle = "120 deg"'), "entry.angle", "(-90, 90]"),
    (lambda s: s.replace('kind = "constant-margin"', 'kind = "glide"'), "program.kind",
     "constant-cd"),
    (lambda s: s.replace('kind = "us1962"', 'kind = "venus"'), "atmosphere.kind", "us1962"),
    (lambda s: s.replace('material = "x37b-glass"', 'material = "unobtainium"'),
     "rotor.material", "silica"),
    (lambda s: s + "\n[extras]\nx = 1\n", "extras", "unknown section"),
    (lambda s: s.replace('altitude = "400000 ft"', 'altitude = "3000 km"'), "entry.altitude",
     "range"),
    (lambda s: s.replace('strength_scale = 0.5790', 'strength_scale = "abc"'),
     "rotor.strength_scale", "finite number"),
])
def test_bad_case_file_names_file_key_and_expectation(tmp_path, edit, key, expected):
    p = _write(tmp_path, edit(FIG17))
    with pytest.raises(ValueError) as err:
        load_case(p)
    msg = str(err.value)
    assert str(p) in msg and key in msg and expected in msg


def test_bad_case_on_the_command_line_exits_2_with_one_line(tmp_path, capsys):
    p = _write(tmp_path, FIG17.replace('velocity = "26000 ft/s"', 'velocity = "26000 kg"'))
    assert main(["simulate", str(p), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "entry.velocity" in err and str(p) in err
    assert main(["simulate", "no-such-case", "--quiet"]) == 2
    assert "cr247-fig17" in capsys.readouterr().err


def test_not_toml_is_a_value_error(tmp_path):
    p = _write(tmp_path, "this is = = not toml")
    with pytest.raises(ValueError, match="not valid TOML"):
        load_case(p)


def test_user_toml_path_works_like_a_builtin(tmp_path):
    p = _write(tmp_path, FIG17.replace('name = "cr247-fig17"', 'name = "my-case"'))
    case = load_case(p)
    assert case.name == "my-case"
    a = simulate(case).summary()
    b = simulate(load_case("cr247-fig17")).summary()
    assert a["max_temperature_K"] == b["max_temperature_K"]


def test_exponential_atmosphere_and_switches_from_a_file(tmp_path):
    text = FIG17.replace('kind = "us1962"          # CR-247 Section V: U.S. Standard Atmosphere '
                         '1962 (its Ref 16)',
                         'kind = "exponential"\nscale_height = "18000 ft"')
    text = text.replace("[vehicle]", "[dynamics]\ngravity = false\ncurvature = false\n\n[vehicle]")
    case = load_case(_write(tmp_path, text))
    assert not case.gravity and not case.curvature
    assert case.atmosphere.scale_height == pytest.approx(18000 * 0.3048)


def test_run_that_leaves_the_model_ends_with_a_reason(tmp_path):
    # A rotor far too weak for the trajectory: constant margin needs more coning than the
    # net table holds (or the shock-detachment event comes first); either way the run stops
    # with a stated reason and finite histories, never NaN.
    text = FIG17.replace("strength_scale = 0.5790", "strength_scale = 0.01")
    text = text.replace('[program]\nkind = "constant-margin"',
                        '[program]\nkind = "constant-margin"\nmax_coning = "50 deg"')
    res = simulate(load_case(_write(tmp_path, text)))
    assert res.termination_kind == "left-model"
    assert "net table" in res.termination
    for name, _ in HISTORY_FIELDS:
        assert np.all(np.isfinite(getattr(res, name))), name
    # the run stopped within 1e-6 s of the boundary: the last coning close to the table's
    assert math.degrees(res.beta_b[-1]) > 45.0


def test_temperature_limit_event(tmp_path):
    # A heavier, steeper vehicle (W/A = 10 psf at 20 deg) heats the glass towards its
    # 1500 degF zero strength.  Approaching it the ultimate strength vanishes, so a spinning
    # rotor reaches "hub stress at ultimate" first; a usage limit below that (1000 degF)
    # ends the run by the temperature event, located on the dense output.
    text = FIG17.replace('weight = "2000 lb"', 'weight = "20000 lb"').replace(
        'angle = "5 deg"', 'angle = "20 deg"').replace(
        'kind = "constant-margin"', 'kind = "constant-cd"\ndrag_coefficient = 1.75')
    res = simulate(load_case(_write(tmp_path, text)))
    assert res.termination_kind == "hub-stress-ultimate"
    assert res.hub_stress[-1] == pytest.approx(res.ultimate_strength[-1], rel=1e-6)
    limited = text.replace("margin_of_safety = 1.0",
                           'margin_of_safety = 1.0\nmax_temperature = "1000 degF"')
    res = simulate(load_case(_write(tmp_path, limited, "limited.toml")))
    assert res.termination_kind == "temperature-limit"
    assert res.temperature[-1] == pytest.approx((1000 + 459.67) / 1.8, rel=1e-8)
    bad = text.replace("margin_of_safety = 1.0",
                       'margin_of_safety = 1.0\nmax_temperature = "1600 degF"')
    with pytest.raises(ValueError, match="rotor.max_temperature"):
        load_case(_write(tmp_path, bad, "bad.toml"))


def test_result_csv_and_json(tmp_path):
    res = simulate(load_case("cr247-table1"))
    p = res.to_csv(tmp_path / "h.csv")
    data = np.genfromtxt(p, delimiter=",", names=True)
    assert len(data) == res.t.size
    header = p.read_text().splitlines()[0]
    assert header.startswith("t [s],h [m],u [m/s]")
    np.testing.assert_allclose(data[data.dtype.names[1]], res.h, rtol=1e-9)
    s = json.loads(res.to_json(tmp_path / "s.json"))
    assert s["termination_kind"] == "end-speed"
    assert s == json.loads((tmp_path / "s.json").read_text())


REQUIRED_KEYS = ["max_temperature_degF", "altitude_at_max_temperature_ft",
                 "velocity_at_max_temperature_ft_s", "deceleration_at_max_temperature_g",
                 "max_deceleration_g", "altitude_at_max_deceleration_ft",
                 "velocity_at_max_deceleration_ft_s", "temperature_at_max_deceleration_degF",
                 "max_coning_deg", "termination",
                 "max_temperature_K", "altitude_at_max_temperature_m",
                 "velocity_at_max_temperature_m_s", "deceleration_at_max_temperature_m_s2",
                 "max_deceleration_m_s2", "altitude_at_max_deceleration_m",
                 "velocity_at_max_deceleration_m_s", "temperature_at_max_deceleration_K",
                 "max_coning_rad"]


def test_cli_simulate_json_keys_and_units(capsys):
    assert main(["simulate", "cr247-fig17", "--json", "--quiet"]) == 0
    out = json.loads(capsys.readouterr().out)
    for k in REQUIRED_KEYS:
        assert k in out, k
    assert out["max_temperature_degF"] == pytest.approx(out["max_temperature_K"] * 1.8 - 459.67)
    assert out["max_deceleration_g"] == pytest.approx(out["max_deceleration_m_s2"] / 9.80665)
    assert out["altitude_at_max_temperature_ft"] == pytest.approx(
        out["altitude_at_max_temperature_m"] / 0.3048)


def test_cli_program_override_out_and_plot(tmp_path, capsys):
    assert main(["simulate", "cr247-fig17", "--program", "constant-cd", "--out", str(tmp_path),
                 "--plot", "--quiet"]) == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert "cr247-fig17_constant-cd.csv" in names and "cr247-fig17_constant-cd.json" in names
    assert any(n.endswith("_motion.png") for n in names)
    assert "constant-cd" in capsys.readouterr().out


def test_cli_cases_lists_every_builtin(capsys):
    assert main(["cases"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert {line.split()[0] for line in out} >= {"cr247-table1", "cr247-fig17", "cr247-fig19",
                                                  "cr247-mars"}


def test_cli_runs_as_a_program():
    # the installed entry point, one line of error on bad input
    r = subprocess.run([sys.executable, "-m", "rotornet_ctrl.cli", "simulate", "nope"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1


def test_report_section_writes_its_artifacts(tmp_path):
    from rotornet_ctrl.report import sec_entry

    arts = sec_entry.build(tmp_path, quick=True)
    assert sec_entry.ORDER == 40
    assert {a.rebuilds for a in arts} >= {"Fig 17a", "Fig 17b", "Fig 19", "Table 1"}
    for a in arts:
        assert a.path.is_file() and a.path.stat().st_size > 100
    table = json.loads((tmp_path / "entry_table1.json").read_text())
    assert len(table["rows"]) == 8


def _variant(tmp_path, name, **repl):
    text = FIG17
    for a, b in repl.items():
        text = text.replace(a, b)
    return load_case(_write(tmp_path, text, f"{name}.toml"))


def test_skip_out_ground_end_time_and_step_budget(tmp_path):
    from rotornet_ctrl.errors import ComputationError

    strong = {"strength_scale = 0.5790": "strength_scale = 1000.0"}
    # A lifting vehicle (L/D = 1) entering at 1 deg pulls up and leaves the atmosphere.
    skip = _variant(tmp_path, "skip", **strong, **{
        'angle = "5 deg"': 'angle = "1 deg"',
        'kind = "constant-margin"': 'kind = "constant-cd"\nlift_to_drag = 1.0'})
    res = simulate(skip)
    assert res.termination_kind == "skip-out"
    assert res.h[-1] == pytest.approx(skip.end.exit_altitude + 1.0, abs=1e-3)
    # A dense vehicle (10^4 psf, terminal speed ~2200 ft/s at sea level) entering steeply at
    # 5000 ft/s from 100,000 ft reaches the ground still fast (the rotor made absurdly
    # strong, Rene 41 x 1e6, so that no material event comes first: this tests the event).
    ground = _variant(tmp_path, "ground", **{
        "strength_scale = 0.5790": "strength_scale = 1e6",
        'material = "x37b-glass"': 'material = "rene41"',
        'weight = "2000 lb"': 'weight = "20000000 lb"', 'angle = "5 deg"': 'angle = "60 deg"',
        'velocity = "26000 ft/s"': 'velocity = "5000 ft/s"',
        'altitude = "400000 ft"': 'altitude = "100000 ft"',
        'kind = "constant-margin"': 'kind = "constant-cd"'})
    res = simulate(ground)
    assert res.termination_kind == "ground" and res.h[-1] == pytest.approx(0.0, abs=1e-3)
    # A time limit shorter than the flight.
    short = _variant(tmp_path, "short", **{"[end]": '[end]\nmax_time = "30 s"'})
    res = simulate(short)
    assert res.termination_kind == "end-time" and res.t[-1] == pytest.approx(30.0)
    # A step budget too small: ComputationError (CLI exit 1), never a hang.
    tiny = _variant(tmp_path, "tiny", **{"[program]": "[numerics]\nmax_steps = 10\n\n[program]"})
    with pytest.raises(ComputationError, match="did not finish within 10"):
        simulate(tiny)
    assert main(["simulate", tiny.source, "--quiet"]) == 1


def test_cases_pickle_for_parallel_runs():
    # A run is a pure function of its case; cases must survive pickling (process pools).
    import pickle

    case = load_case("cr247-table1")
    again = pickle.loads(pickle.dumps(case))
    assert simulate(again).summary() == simulate(case).summary()


def test_simulate_plot_of_a_spin_decay_case_includes_fig19(tmp_path):
    # issue 3: --plot writes the figures, for a spin-decay case the Fig 19 comparison too
    from rotornet_ctrl.cli import main

    assert main(["simulate", "cr247-fig19", "--out", str(tmp_path), "--plot", "--quiet"]) == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert "cr247-fig19_spin-decay_fig19.png" in names
    assert "cr247-fig19_spin-decay_rotor.png" in names
