"""``rotornet idealized``, ``rotornet size`` and ``rotornet materials`` (through cli.main)."""

import json

import pytest

from rotornet_ctrl.cli import main

TABLE1 = ["idealized", "--weight", "2000", "--area", "2000", "--cd", "1.75", "--velocity",
          "26000", "--angle", "5", "--scale-height", "18000"]
GLIDE = ["size", "--weight", "4000 lb", "--velocity", "45000 ft/s", "--load-factor", "10",
         "--temperature", "1650 degF", "--material", "silica", "--safety-factor", "5",
         "--program", "glide"]


def _with(base, change):
    """``base`` with the option ``change[0]`` set to ``change[1]`` (added if absent)."""
    args = list(base)
    if change[0] in args:
        args[args.index(change[0]) + 1] = change[1]
    else:
        args += change
    return args


def _json(capsys, argv):
    assert main(argv + ["--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_idealized_table1_json(capsys):
    out = _json(capsys, TABLE1)
    # Table 1 idealized column (cr247.toml [table1.idealized]); tolerances as in
    # test_sizing: 10 degF for temperatures, 2 % otherwise
    assert out["max_temperature_degF"] == pytest.approx(1310, abs=10)
    assert out["velocity_at_max_temperature_ft_s"] == pytest.approx(22000, rel=0.02)
    assert out["deceleration_at_max_temperature_g"] == pytest.approx(12.2, rel=0.02)
    assert out["max_deceleration_g"] == pytest.approx(18.7, rel=0.02)
    assert out["temperature_at_max_deceleration_degF"] == pytest.approx(1120, abs=10)
    assert out["velocity_at_max_deceleration_ft_s"] == pytest.approx(15800, rel=0.02)
    # SI twins are the same quantities (conversion only)
    assert out["max_temperature_K"] == pytest.approx((out["max_temperature_degF"] + 459.67) / 1.8)
    assert out["velocity_at_max_deceleration_m_s"] == pytest.approx(
        out["velocity_at_max_deceleration_ft_s"] * 0.3048)
    assert out["max_deceleration_m_s2"] == pytest.approx(out["max_deceleration_g"] * 9.80665)


def test_idealized_units_accepted(capsys):
    a = _json(capsys, TABLE1)
    b = _json(capsys, ["idealized", "--weight", "8896.443 N", "--area", "185.806 m^2", "--cd",
                       "1.75", "--velocity", "7924.8 m/s", "--angle", "0.0872665 rad",
                       "--scale-height", "5486.4 m"])
    # inputs given to 6-7 digits: agreement to 1e-5
    assert b["max_temperature_K"] == pytest.approx(a["max_temperature_K"], rel=1e-5)
    assert b["max_deceleration_g"] == pytest.approx(a["max_deceleration_g"], rel=1e-5)


def test_idealized_text_output(capsys):
    assert main(TABLE1) == 0
    text = capsys.readouterr().out
    assert "max temperature" in text and "degF" in text


def test_size_glide_json(capsys):
    out = _json(capsys, GLIDE)
    # Section VII.D glide example: R = 49 ft (2 ft), rho 3e-9 slug/ft^3 (15 %)
    assert out["radius_ft"] == pytest.approx(49, abs=2)
    assert out["density_slug_ft3"] == pytest.approx(3e-9, rel=0.15)
    assert out["lift_to_drag"] == pytest.approx(-0.2, rel=0.005)
    for key in ("radius_m", "weight_fraction", "rotor_weight_lb", "rotor_weight_N",
                "thickness_in", "thickness_m"):
        assert key in out
    assert out["rotor_weight_lb"] == pytest.approx(out["weight_fraction"] * 4000, rel=1e-9)


def test_size_programs(capsys):
    base = ["size", "--weight", "10000", "--velocity", "36000", "--load-factor", "10",
            "--temperature", "1600", "--material", "silica", "--safety-factor", "5"]
    m = _json(capsys, base)
    s = _json(capsys, base + ["--program", "constant-stress"])
    # Section VII.C: 30 % penalty (1.302 with the exact e^(2/3)/3)
    assert s["weight_fraction"] / m["weight_fraction"] == pytest.approx(1.30, rel=0.005)
    assert s["coning_angle_at_max_temperature_deg"] == pytest.approx(19, abs=0.5)
    assert m["coning_angle_deg"] == pytest.approx(25)


def test_materials_command(capsys):
    out = _json(capsys, ["materials", "--temperature", "1600"])
    names = [d["name"] for d in out["materials"]]
    assert names == ["silica", "e-glass", "s-glass", "x37b-glass", "rene41", "ht1"]
    x37 = out["materials"][names.index("x37b-glass")]
    assert x37["zero_strength_temperature_degF"] == pytest.approx(1500)
    assert x37["ultimate_strength_ksi"] == 0.0 and x37["above_zero_strength_temperature"]


@pytest.mark.parametrize(
    "argv, fragment",
    [
        (["--weight", "0"], "weight = 0 N must be > 0"),
        (["--weight", "nan"], "weight"),
        (["--angle", "95"], "angle = 95 deg is outside the allowed range (0, 90]"),
        (["--angle", "0"], "angle = 0 deg is outside"),
        (["--area", "-3"], "area = "),
        (["--velocity", "0"], "entry_velocity = 0"),
        (["--cd", "0"], "cd = 0 is outside the allowed range (0, 100]"),
        (["--velocity", "26000 kg"], "velocity"),
        (["--radius", "0"], "radius = 0"),
    ],
)
def test_idealized_bad_input_exit2(capsys, argv, fragment):
    assert main(_with(TABLE1, argv)) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and fragment in err[0]
    assert "Traceback" not in err[0]


@pytest.mark.parametrize(
    "argv, fragment",
    [
        (["--material", "kevlar"], "material = 'kevlar' is not one of"),
        (["--safety-factor", "0"], "safety_factor = 0 is outside"),
        (["--safety-factor", "-2"], "safety_factor = -2 is outside"),
        (["--temperature", "2500"], "temperature (for material 'silica')"),
        (["--weight", "-4000"], "weight = "),
        (["--velocity", "-1"], "entry_velocity = "),
        (["--load-factor", "0"], "load_factor = 0"),
        (["--load-factor", "nan"], "load_factor = nan"),
        (["--coning-angle", "120"], "coning_angle = "),
        (["--program", "parachute"], "invalid choice"),
    ],
)
def test_size_bad_input_exit2(capsys, argv, fragment):
    assert main(_with(GLIDE, argv)) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and fragment in err[0], err


@pytest.mark.parametrize("section", ["sec_thermal", "sec_performance"])
def test_report_sections_quick(tmp_path, section):
    import csv
    import importlib

    mod = importlib.import_module(f"rotornet_ctrl.report.{section}")
    arts = mod.build(tmp_path, quick=True)
    assert arts and all(a.path.exists() and a.path.stat().st_size > 0 for a in arts)
    rebuilt = {a.rebuilds for a in arts}
    if section == "sec_thermal":
        assert {"Fig 13", "Fig 31", "Fig 32"} <= rebuilt
    else:
        assert {"Table 1", "Table 2", "Fig 18", "Fig 29", "Fig 30"} <= rebuilt
        assert {f"Fig {k}" for k in range(20, 29)} <= rebuilt
        with open(tmp_path / "table1_idealized.csv") as fh:
            rows = {r["quantity"]: r for r in csv.DictReader(fh)}
        # the written table carries our number beside the report's (10 degF, as above)
        r = rows["max_temperature_degF"]
        assert float(r["rotornet_ctrl_idealized"]) == pytest.approx(float(r["report_idealized"]),
                                                                   abs=10)
