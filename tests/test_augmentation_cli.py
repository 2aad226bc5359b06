"""The augment, augment-map and tune commands (public interface) and their bad input."""

import json
import math

import pytest

from rotornet_ctrl.augmentation.gains_file import read_gains
from rotornet_ctrl.cli import main


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_augment_json(capsys):
    out = _json(capsys, ["augment", "--net-model", "rigid",
                         "cr247-fig17", "--at", "spiral", "--gain", "0.04",
                         "--phase", "-90", "--ks", "4.2e5 N*m/rad", "--cs", "5.2e3 N*m*s/rad",
                         "--json"])
    for key in ("gain", "phase_deg", "ks", "cs", "modes", "stable", "worst_damping_ratio",
                "eigenvalues_complex_form", "ks_ft_lbf_per_rad"):
        assert key in out
    assert out["phase_deg"] == pytest.approx(-90.0)
    assert out["ks_N_m_per_rad"] == pytest.approx(4.2e5)
    names = [m["name"] for m in out["modes"]]
    assert "spiral" in names


def test_net_tilt_option_is_recorded_and_changes_the_model(capsys, tmp_path):
    # At the peak deceleration of cr247-fig17 (coning ~22 deg, h = 0.5 m aft) the
    # flap-only net diverges violently (its boundary lies below the hub plane above
    # ~20 deg: derivations/README.md), the rigid-tilt net does not (boundary ~0.6 m
    # at 22 deg): the open-loop growth must differ by orders of magnitude.
    argv = ["augment", "--net-model", "rigid",
            "cr247-fig17", "--gain", "0", "--phase", "0", "--json"]
    rigid = _json(capsys, argv)
    flap = _json(capsys, argv + ["--net-tilt", "flap"])
    assert rigid["net_tilt"] == "rigid" and flap["net_tilt"] == "flap"
    assert flap["open_loop_max_growth_rate_per_s"] > 1.0
    assert rigid["open_loop_max_growth_rate_per_s"] < 0.05
    m = _json(capsys, ["augment-map", "--net-model", "rigid",
                       "default", "--quick", "--net-tilt", "flap", "--out",
                       str(tmp_path), "--json"])
    assert m["net_tilt"] == "flap"
    t = _json(capsys, ["tune", "--net-model", "rigid", "default", "--net-tilt", "flap", "--json"])
    assert t["net_tilt"] == "flap"


def test_augment_zero_gain_is_the_open_loop(capsys):
    out = _json(capsys, ["augment", "--net-model", "rigid",
                         "default", "--gain", "0", "--phase", "0",
                         "--ks", "2e6 N*m/rad", "--cs", "2e3 N*m*s/rad", "--json"])
    # the report vehicle's own hub restraint is 2e6 N m/rad, 2e3 N m s/rad
    assert out["max_growth_rate_per_s"] == pytest.approx(out["open_loop_max_growth_rate_per_s"],
                                                         rel=1e-9)


def test_tune_writes_a_gains_file_that_augment_reads(tmp_path, capsys):
    path = tmp_path / "gains.toml"
    out = _json(capsys, ["tune", "--net-model", "rigid",
                         "cr247-fig17", "--points", "8", "--mild-only", "--out",
                         str(path), "--json"])
    for key in ("gain", "phase_deg", "ks", "cs", "worst_damping_ratio", "worst_condition",
                "margins", "all_stable"):
        assert key in out
    assert out["worst_damping_ratio"] >= out["coarse_worst_damping_ratio"]
    g = read_gains(path)
    assert g.gain == out["gain"] and g.ks == out["ks"]
    assert math.degrees(g.phase) == pytest.approx(out["phase_deg"], abs=1e-12)
    again = _json(capsys, ["augment", "--net-model", "rigid",
                           "cr247-fig17", "--at", str(out["worst_condition"]["t_s"]),
                           "--gains", str(path), "--json"])
    # the same loop at the worst condition: the same worst damping (1e-9: same matrices)
    assert again["worst_damping_ratio"] == pytest.approx(out["worst_damping_ratio"], abs=1e-9)


def test_augment_map_writes_files(tmp_path, capsys):
    out = _json(capsys, ["augment-map", "--net-model", "rigid",
                         "cr247-fig17", "--quick", "--out", str(tmp_path),
                         "--json"])
    assert any(f.endswith("fig38_gain_phase_map.png") for f in out["files"])
    assert any(f.endswith("fig39_compliance_map.png") for f in out["files"])
    assert "findings" in out


@pytest.mark.parametrize("argv, word", [
    (["augment", "default", "--gain", "-1", "--phase", "90"], "gain"),
    (["augment", "default", "--gain", "1"], "--phase"),
    (["augment", "default", "--gain", "1", "--phase", "9", "--ks", "5"], "cs"),
    (["augment", "default", "--gain", "1", "--phase", "nan"], "phase"),
    (["augment", "nonexistent-case", "--gain", "1", "--phase", "9"], "nonexistent-case"),
    (["augment", "cr247-fig17", "--at", "later", "--gain", "1", "--phase", "9"], "at"),
    (["augment", "cr247-fig17", "--at", "1e6", "--gain", "1", "--phase", "9"], "at"),
    (["tune", "default", "--points", "0"], "points"),
    (["tune", "default", "--gain-tolerance", "0.5"], "gain_tolerance"),
])
def test_bad_input_exits_2(capsys, argv, word):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert word in err and "Traceback" not in err


def test_report_section_quick(tmp_path):
    from rotornet_ctrl.report import sec_augmentation

    arts = sec_augmentation.build(tmp_path, quick=True)
    names = {a.path.name for a in arts}
    for f in ("fig38_gain_phase_map.png", "fig38_gain_loci.png", "fig39_compliance_map.png",
              "augmentation_worst_case.csv", "augmentation_tuned_loci.png", "augmentation_gains.toml"):
        assert f in names
    assert all(a.path.exists() for a in arts)
    assert {a.rebuilds for a in arts} >= {"Fig 38", "Fig 39"}
    read_gains(tmp_path / "augmentation_gains.toml")
