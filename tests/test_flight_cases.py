"""The one case service: a case gives one flight condition through every command.

Regression (issue 9): for the same case ``stability``/``boundary`` flew the
constant-margin program with the case's scaled vehicle while ``augment``/``tune``
flew the case's own program with the unscaled "report vehicle" (a user's case
file got three answers).  Here the open-loop eigenvalues of one case must be the
same through ``rotornet stability``, ``rotornet augment`` and the API; the
trajectory point's own deceleration is echoed beside the analysed one.  The
expected vehicle is rebuilt in the test from the case file (weight / g0, net
mass, radius), not from stored numbers, so nothing here depends on b/R.
"""

import json
import math

import numpy as np
import pytest

from rotornet_ctrl import dynamics, flight_cases
from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.cli import main
from rotornet_ctrl.constants import G0
from rotornet_ctrl.entry import case_path, load_case
from rotornet_ctrl.stability import rotornet as rn


@pytest.fixture(scope="module")
def user_case(tmp_path_factory):
    """A user's case file: the Mars case (another mass and radius), copied, despun.

    cr247-mars's payload spins with the rotor, which the rigid-net model refuses
    (tests/test_mars_stability.py); this user's vehicle has a bearing instead.
    """
    p = tmp_path_factory.mktemp("case") / "my-mars.toml"
    text = case_path("cr247-mars").read_text()
    old = "payload_spins_with_rotor = true"
    assert old in text
    p.write_text(text.replace(old, "payload_spins_with_rotor = false"))
    return str(p)


def _run_json(capsys, argv):
    code = main(argv + ["--json"])
    return code, json.loads(capsys.readouterr().out)


def _pairs(z):
    return np.array([complex(a, b) for a, b in z])


@pytest.mark.parametrize("case", ["cr247-fig17", "user"])
def test_same_case_same_open_loop_roots_everywhere(case, user_case, capsys):
    case = user_case if case == "user" else case
    _, st = _run_json(capsys, ["stability", "--net-model", "rigid", case])
    _, ag = _run_json(capsys, ["augment", "--net-model", "rigid",
                               case, "--gain", "0.05", "--phase", "-90"])
    cond, src = flight_cases.case_condition(case, net_model="rigid")
    api = rn.analyse(cond).eigenvalues_complex_form
    a, b = _pairs(st["eigenvalues_complex_form"]), _pairs(ag["open_loop_eigenvalues_complex_form"])
    scale = np.abs(api).max()
    # same matrices, same LAPACK call: equal to roundoff (1e-12 of the largest root)
    assert np.abs(np.sort_complex(a) - np.sort_complex(api)).max() < 1e-12 * scale
    assert np.abs(np.sort_complex(b) - np.sort_complex(api)).max() < 1e-12 * scale
    # both echo the same vehicle, program and point
    for key in ("vehicle", "program", "trajectory_point", "trajectory_index",
                "trajectory_deceleration_g", "deceleration_g"):
        assert st[key] == ag[key], key
    # the vehicle is the case's: its total mass and radius
    c = load_case(case)
    assert float(cond.payload_mass + cond.hub_mass + cond.net_mass) == pytest.approx(
        c.weight / G0, rel=1e-12)
    assert float(cond.net_radius) == pytest.approx(c.rotor.radius, rel=1e-12)
    # the program is the case's own
    res = flight_cases.case_trajectory(case)
    assert st["program"] == res.program
    # the point is the trajectory's peak deceleration; both decelerations echoed
    i = int(np.argmax(res.deceleration))
    assert st["trajectory_index"] == i
    assert st["trajectory_deceleration_g"] == pytest.approx(res.deceleration[i] / G0, rel=1e-12)
    assert st["trajectory_dynamic_pressure_Pa"] == pytest.approx(res.q[i], rel=1e-12)
    assert st["deceleration_g"] == pytest.approx(float(cond.deceleration) / G0, rel=1e-12)
    assert src.describe() == st["condition_source"]


def test_tune_set_uses_the_same_vehicle_and_program():
    cset = ap.condition_set("cr247-fig17", n_points=4, net_model="rigid")
    res = flight_cases.case_trajectory("cr247-fig17")
    for k, i in enumerate(cset.indices):
        c, _ = flight_cases.case_condition("cr247-fig17", at=float(res.t[i]), net_model="rigid")
        one = cset.condition.take(k)
        assert float(one.deceleration) == pytest.approx(float(c.deceleration), rel=1e-12)
        assert float(one.payload_mass) == pytest.approx(float(c.payload_mass), rel=1e-12)
        assert cset.details[k]["trajectory_deceleration_g"] == pytest.approx(
            res.deceleration[i] / G0, rel=1e-12)
    assert cset.source.program == res.program


def test_explicit_program_is_flown():
    a = flight_cases.case_trajectory("cr247-table1")
    b = flight_cases.case_trajectory("cr247-table1", "constant-margin")
    assert a.program != b.program
    assert flight_cases.case_trajectory("cr247-table1") is a  # cached per process
    with pytest.raises(ValueError, match="program"):
        flight_cases.case_trajectory("cr247-table1", "warp-drive")


def test_bare_cg_height_is_h_over_R_in_every_command(capsys):
    R = float(dynamics.FlightCondition.report_default().net_radius)
    _, st = _run_json(capsys, ["stability", "--net-model", "rigid",
                               "default", "--cg-height", "0.03"])
    _, ag = _run_json(capsys, ["augment", "--net-model", "rigid",
                               "default", "--gain", "0", "--phase", "0",
                               "--cg-height", "0.03"])
    assert st["cg_height_m"] == pytest.approx(0.03 * R, rel=1e-12)
    assert ag["cg_height_m"] == pytest.approx(0.03 * R, rel=1e-12)
    # a length with a unit is a length
    _, ag = _run_json(capsys, ["augment", "--net-model", "rigid",
                               "default", "--gain", "0", "--phase", "0",
                               "--cg-height", "1 ft"])
    assert ag["cg_height_m"] == pytest.approx(0.3048, rel=1e-12)


def test_bare_ks_is_SI(capsys):
    _, ag = _run_json(capsys, ["augment", "--net-model", "rigid",
                               "default", "--gain", "0.5", "--phase", "-90",
                               "--ks", "3e5", "--cs", "3e3"])
    assert ag["ks_N_m_per_rad"] == 3e5 and ag["cs_N_m_s_per_rad"] == 3e3
    _, ag = _run_json(capsys, ["augment", "--net-model", "rigid",
                               "default", "--gain", "0.5", "--phase", "-90",
                               "--ks", "3e5 ft*lbf/rad", "--cs", "3e3 ft*lbf*s/rad"])
    assert ag["ks_N_m_per_rad"] == pytest.approx(3e5 * 4.4482216152605 * 0.3048, rel=1e-12)


def test_fail_unstable_exit_code(capsys, tmp_path):
    """Exit 3 only with --fail-unstable and an unstable verdict (the default is unstable:
    its spiral grows, by the verdict of test_stability_verdict)."""
    unstable = not rn.analyse(dynamics.FlightCondition.report_default()).stable
    assert unstable
    assert main(["stability", "--net-model", "rigid", "default"]) == 0
    assert main(["stability", "--net-model", "rigid", "default", "--fail-unstable"]) == 3
    # low coning with the cg on the hub plane: stable (spiral decays), exit 0
    low = dynamics.FlightCondition.report_default().rebalanced(coning=math.radians(10.0),
                                                              cg_height=0.0)
    assert rn.analyse(low).stable
    assert main(["stability", "--net-model", "rigid", "default", "--beta", "10", "--cg-height", "0",
                 "--fail-unstable"]) == 0
    assert main(["augment", "--net-model", "rigid",
                 "default", "--gain", "0", "--phase", "0", "--fail-unstable"]) == 3
    capsys.readouterr()
    from rotornet_ctrl.cli import cmd_augment, cmd_stability, cmd_tune

    for mod in (cmd_stability, cmd_augment, cmd_tune):
        assert "--fail-unstable" in _help(mod) and "3" in _help(mod)


def _help(mod):
    import argparse

    p = argparse.ArgumentParser()
    mod.add_arguments(p)
    return p.format_help()


def test_tune_fail_unstable(capsys, tmp_path):
    """A tune over the default condition with a tiny gain bound cannot stabilise the spiral."""
    code, out = _run_json(capsys, ["tune", "--net-model", "rigid",
                                   "default", "--actuator", "stiff", "--gain-max",
                                   "1e-4", "--fail-unstable", "--out", str(tmp_path / "g.toml")])
    assert out["all_stable"] is False and code == 3
    assert out["n_unstable_conditions"] == 1
    assert (tmp_path / "g.toml").exists()


def test_cli_program_option_is_flown_and_echoed(capsys):
    _, own = _run_json(capsys, ["stability", "--net-model", "rigid", "cr247-table1"])
    _, cm = _run_json(capsys, ["stability", "--net-model", "rigid",
                               "cr247-table1", "--program", "constant-margin"])
    assert own["program"] == flight_cases.case_trajectory("cr247-table1").program
    assert cm["program"].startswith("constant-margin")
    assert own["trajectory_deceleration_g"] != cm["trajectory_deceleration_g"]
