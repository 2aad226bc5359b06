"""`rotornet stability --gains FILE`: closed-loop modes from a gains file; the Fig 37 writers.

The gains file is written with :mod:`rotornet_ctrl.augmentation.gains_file` (as
``rotornet tune --out`` does), read back by the CLI, and the closed loop it shows
is compared with the augmentation API called directly on the original gains.
"""

import ast
import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from rotornet_ctrl import dynamics
from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.augmentation.gains_file import write_gains
from rotornet_ctrl.augmentation.loop import AugmentationGains
from rotornet_ctrl.cli import main
from rotornet_ctrl.stability import rotornet as rn
from rotornet_ctrl.stability import fig37
from rotornet_ctrl.stability import naming
from rotornet_ctrl.stability.export import write_boundary_csv, write_boundary_json

# The gains file stores the phase in degrees: radians(degrees(phi)) can differ from
# phi by one ulp (~2e-16 relative), the CLI and the direct call then solve the same
# (or a one-ulp-different) eigenproblem, and eigenvalues of these matrices (entries
# up to ~1e5, roots well separated at the conditions used) move by ~1e-13 of the
# largest root for such a change.  1e-9 of the largest root is far above that
# roundoff and far below any physical change (a 1e-6 change of the gain moves the
# roots by ~1e-7 relative).
RTOL = 1e-9


def run_json(capsys, argv):
    rc = main(argv)
    out = capsys.readouterr()
    assert rc == 0, out.err
    return json.loads(out.out)


def as_complex(pairs):
    return np.array([complex(re, im) for re, im in pairs])


def max_matched_distance(a, b):
    """Largest distance between two root sets paired by least total distance."""
    a, b = np.asarray(a, complex), np.asarray(b, complex)
    assert a.shape == b.shape
    cost = np.abs(a[:, None] - b[None, :])
    r, c = linear_sum_assignment(cost)
    return float(cost[r, c].max())


BASE = dynamics.FlightCondition.report_default()
# a condition where the default vehicle has only the mild spiral to fight: 10 deg
# coning, cg on the hub plane (see stability/__init__.py)
LOW = BASE.rebalanced(coning=math.radians(10.0), cg_height=0.0)
K_H, C_H = float(BASE.hub_stiffness), float(BASE.hub_damping)

GAINS = {
    "stiff": AugmentationGains(0.05, math.radians(-90.0)),
    "stiff-lag": AugmentationGains(0.03, math.radians(-80.0), gyro_lag=0.02),
    "series": AugmentationGains(0.04, math.radians(-86.0), 6.3e5, 9.3e3),
    "series-lag": AugmentationGains(0.2, math.radians(30.0), 3.0e5, 4.0e3, 0.05),
}


@pytest.mark.parametrize("label", sorted(GAINS))
@pytest.mark.parametrize("where", ["default", "low"])
def test_gains_file_gives_the_augmentation_api_closed_loop(capsys, tmp_path, label, where):
    gains = GAINS[label]
    path = write_gains(tmp_path / "gains.toml", gains, comment="test gains")
    if where == "default":
        cond, argv = BASE, ["stability", "--net-model", "rigid", "default"]
    else:
        cond, argv = LOW, ["stability", "--net-model", "rigid",
                           "default", "--beta", "10", "--cg-height", "0"]
    d = run_json(capsys, argv + ["--gains", str(path), "--json"])

    # the gains as read
    g = d["gains"]
    assert g["actuator"] == gains.actuator
    assert g["gain"] == gains.gain
    assert g["phase_deg"] == pytest.approx(math.degrees(gains.phase), rel=1e-15)
    assert g["ks"] == gains.ks and g["cs"] == gains.cs
    assert g["gyro_lag_s"] == gains.gyro_lag

    # complex form against closed_loop_modes called directly with the original gains
    direct = ap.closed_loop_modes(cond, gains, net_model="rigid")
    c_cli = as_complex(d["eigenvalues_complex_form"])
    scale = float(np.abs(direct.eigenvalues).max())
    assert max_matched_distance(c_cli, direct.eigenvalues) <= RTOL * scale
    # names: the same named roots, each at the same place
    by_name = {m.name: m.eigenvalue for m in direct.modes}
    assert sorted(m["name"] for m in d["modes"]) == sorted(by_name)
    for m in d["modes"]:
        z = complex(*m["eigenvalue_per_s"])
        assert abs(z - by_name[m["name"]]) <= RTOL * scale
        assert m["growth_rate_per_s"] == pytest.approx(z.real, abs=0.0)
    # real form against the augmented python-control StateSpace, independently
    ss = ap.augmented_state_space(cond, gains, net_model="rigid")
    w_ss = np.linalg.eigvals(np.asarray(ss.A, dtype=float))
    w_cli = as_complex(d["eigenvalues"])
    assert max_matched_distance(w_cli, w_ss) <= RTOL * float(np.abs(w_ss).max())
    # the two forms are one closed loop (1e-9: roundoff of two different assemblies)
    assert d["forms_agree_per_s"] <= RTOL * float(np.abs(w_ss).max())
    # the open loop is kept beside it, unchanged by the loop
    ol = rn.analyse(cond)
    assert max_matched_distance(as_complex(d["open_loop_eigenvalues"]), ol.eigenvalues) == 0.0
    assert d["closed_loop_stable"] == (not d["unstable_modes"])
    # the verdict is the roots', never a label's (issue 9): every closed-loop root of
    # the complex form counts (it has no ignorable state)
    assert d["closed_loop_stable"] == all(m.growth_rate_per_s < 0 for m in direct.modes)


@pytest.mark.parametrize("phase_deg", [0.0, 37.0, -90.0])
def test_zero_gain_series_on_the_hub_spring_is_the_open_loop(capsys, tmp_path, phase_deg):
    # Series actuator with k_s, c_s = the vehicle's own hub spring and damper at
    # |A| = 0: the actuator base does not move, so the hub sits on its own spring
    # and the augmented system *is* the open loop (the phase is irrelevant).
    path = write_gains(tmp_path / "zero.toml",
                       AugmentationGains(0.0, math.radians(phase_deg), K_H, C_H))
    d = run_json(capsys, ["stability", "--net-model", "rigid",
                          "default", "--gains", str(path), "--json"])
    ol = rn.analyse(BASE)
    w = as_complex(d["eigenvalues"])
    scale = float(np.abs(ol.eigenvalues).max())
    # same matrix assembled two ways (dynamics.first_order vs control.interconnect):
    # roundoff only, see RTOL
    assert max_matched_distance(w, ol.eigenvalues) <= RTOL * scale
    assert max_matched_distance(w, as_complex(d["open_loop_eigenvalues"])) <= RTOL * scale
    # complex form: the open loop's roots less the neutral lateral position (exactly
    # 0, an ignorable state the closed loop drops)
    neutral = ol.mode(naming.NEUTRAL).eigenvalue
    assert abs(neutral) == 0.0
    ol_c = [m.eigenvalue for m in ol.modes if m.name != naming.NEUTRAL]
    assert max_matched_distance(as_complex(d["eigenvalues_complex_form"]), ol_c) <= RTOL * scale
    # and every closed-loop mode carries the open-loop mode's name and numbers
    for m in d["modes"]:
        ref = ol.mode(m["name"])
        assert abs(complex(*m["eigenvalue_per_s"]) - ref.eigenvalue) <= RTOL * scale
        assert m["whirl"] == ref.whirl
    assert d["unstable_modes"] == d["open_loop_unstable_modes"] == [m.name for m in ol.unstable]


def test_zero_gain_stiff_is_the_hub_locked_limit(capsys, tmp_path):
    # The stiff actuator at |A| = 0 holds the hub on the payload: the limit of the
    # open loop as the hub spring k_h -> infinity.  The remaining roots converge as
    # 1/k_h (a regular perturbation of the constraint), so at k_h = 1e11 N m/rad
    # (5e4 times the vehicle's) the relative distance is ~6e-7; 1e-5 allows for
    # that, and the error must shrink ~100x from 1e9 to 1e11 (the 1/k_h rate).
    path = write_gains(tmp_path / "locked.toml", AugmentationGains(0.0, 0.0))
    d = run_json(capsys, ["stability", "--net-model", "rigid",
                          "default", "--gains", str(path), "--json"])
    w = as_complex(d["eigenvalues_complex_form"])

    def rel_err(k):
        o = rn.analyse(BASE.replace(hub_stiffness=k)).eigenvalues_complex_form
        return max(float(np.min(np.abs(o - z))) / abs(z) for z in w)

    e9, e11 = rel_err(1e9), rel_err(1e11)
    assert e11 < 1e-5
    assert 30.0 < e9 / e11 < 300.0
    # the hub modes are gone: the hub tilt is no state
    names = {m["name"] for m in d["modes"]}
    assert "hub tilt forward" not in names and "hub tilt backward" not in names
    assert len(d["eigenvalues"]) == 12


def test_text_output_names_the_closed_loop(capsys, tmp_path):
    path = write_gains(tmp_path / "g.toml", GAINS["series"])
    assert main(["stability", "--net-model", "rigid", "default", "--gains", str(path)]) == 0
    out = capsys.readouterr().out
    assert "closed loop" in out and "series actuator" in out and "spiral" in out
    # rigid net tilt at report_default (h = 0.5 m inside the boundary): the spiral alone
    assert "open loop unstable: spiral" in out


BAD_FILES = {
    "not toml": "this is [ not toml",
    "no table": "gain = 1.0\n",
    "missing gain": '[augmentation]\nactuator = "stiff"\nphase_deg = 90.0\n',
    "negative gain": '[augmentation]\nactuator = "stiff"\ngain = -1.0\nphase_deg = 90.0\n',
    "bad actuator": '[augmentation]\nactuator = "hydraulic"\ngain = 1.0\nphase_deg = 90.0\n',
    "series without ks": '[augmentation]\nactuator = "series"\ngain = 1.0\nphase_deg = 90.0\n',
    "string gain": '[augmentation]\nactuator = "stiff"\ngain = "big"\nphase_deg = 90.0\n',
}


@pytest.mark.parametrize("label", sorted(BAD_FILES) + ["missing file"])
def test_bad_gains_file_exits_2(capsys, tmp_path, label):
    path = tmp_path / "bad.toml"
    if label != "missing file":
        path.write_text(BAD_FILES[label])
    assert main(["stability", "default", "--gains", str(path), "--json"]) == 2
    cap = capsys.readouterr()
    err = cap.err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert "gain" in err or "augmentation" in err
    assert cap.out == ""


def test_boundary_writers(tmp_path):
    # a small real boundary (three coning lines, one hub radius): seconds
    res = fig37.divergence_boundaries(BASE, (0.075,), coning_deg=np.array([10.0, 15.0, 20.0]),
                                   cg_height_over_R=np.arange(-0.25, 0.45, 0.01))
    c = res.curves[0]
    p = write_boundary_csv(res, tmp_path / "b.csv")
    with open(p, newline="") as fh:
        rows = list(csv.DictReader(fh))
    kinds = [r["kind"] for r in rows]
    assert kinds.count("8-dof") == c.coning_deg.size
    assert kinds.count("static-estimate") == c.static_coning_deg.size
    assert kinds.count("half-b-cot-beta") == c.formula_coning_deg.size
    pts = [(float(r["coning_deg"]), float(r["cg_height_over_R"])) for r in rows
           if r["kind"] == "8-dof"]
    # 6 significant digits in the CSV
    assert np.allclose(pts, np.column_stack([c.coning_deg, c.cg_height_over_R]), rtol=1e-5,
                       atol=1e-6)
    q = write_boundary_json(res, tmp_path / "b.json")
    # a results file: the package's 10 significant digits (rotornet_ctrl._json)
    from rotornet_ctrl._json import SIGNIFICANT_DIGITS, jsonable

    assert json.loads(q.read_text()) == jsonable(res.as_dict(), digits=SIGNIFICANT_DIGITS)


def test_report_section_uses_the_library_writer(tmp_path):
    # the report no longer depends on a CLI command module
    from rotornet_ctrl.report import sec_stability

    tree = ast.parse(Path(sec_stability.__file__).read_text())
    mods = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
    mods |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    assert not any(m.startswith("rotornet_ctrl.cli.cmd_") for m in mods)
    arts = sec_stability.build(tmp_path, quick=True)
    names = {Path(a.path).name for a in arts}
    for n in ("fig37_boundary.csv", "fig37_boundary.json", "fig37_boundary.png"):
        assert n in names and (tmp_path / n).stat().st_size > 0
    d = json.loads((tmp_path / "fig37_boundary.json").read_text())
    assert [c["hub_radius_over_R"] for c in d["curves"]] == [0.05, 0.075, 0.10, 0.15]
