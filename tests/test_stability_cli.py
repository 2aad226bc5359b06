"""`rotornet stability` / `rotornet boundary`, trajectory modes, plots, the report section."""

import json
import math

import numpy as np
import pytest

from rotornet_ctrl import dynamics, flight_cases
from rotornet_ctrl.cli import main
from rotornet_ctrl.stability import sweeps
from rotornet_ctrl.stability import trajectory as tr


def run_json(capsys, argv):
    rc = main(argv)
    out = capsys.readouterr()
    assert rc == 0, out.err
    return json.loads(out.out)


def test_stability_default_json(capsys):
    d = run_json(capsys, ["stability", "--net-model", "rigid", "default", "--json"])
    for key in ("eigenvalues", "eigenvalues_complex_form", "modes", "coning_deg", "coning_rad",
                "spin_rate_rpm", "spin_rate_rad_s", "cg_height_over_R", "hub_radius_over_R"):
        assert key in d
    assert len(d["eigenvalues"]) == 16 and all(len(p) == 2 for p in d["eigenvalues"])
    assert len(d["eigenvalues_complex_form"]) == 8
    for m in d["modes"]:
        for key in ("name", "frequency_per_rev", "damping_ratio", "growth_rate_per_s"):
            assert key in m
    # the 16 real-form roots are the 8 complex-form roots and their conjugates
    c8 = np.array([complex(*p) for p in d["eigenvalues_complex_form"]])
    c16 = np.sort_complex(np.array([complex(*p) for p in d["eigenvalues"]]))
    both = np.sort_complex(np.concatenate([c8, c8.conj()]))
    assert np.allclose(c16, both, atol=1e-9 * np.abs(c16).max())
    assert d["coning_deg"] == pytest.approx(25.0)
    # rigid net tilt by default: report_default's h = 0.5 m is inside the 25 deg boundary
    # (0.533 m, derivations/README.md), so only the mild spiral grows
    assert d["net_tilt"] == "rigid"
    assert d["unstable_modes"] == ["spiral"]


def test_stability_net_tilt_option(capsys):
    # flap-only net tilt (the earlier model) diverges at 25 deg with the cg 0.9 m aft:
    # at b/R = 0.15 its boundary is below the hub plane there (-0.21 m,
    # derivations/README.md); the rigid tilt diverges past its 1.05 m boundary (2 m:
    # +8.04 1/s), and at the default 0.9 m has the mild spiral alone
    d = run_json(capsys, ["stability", "--net-model", "rigid",
                          "default", "--net-tilt", "flap", "--json"])
    assert d["net_tilt"] == "flap" and d["cg_height_m"] == pytest.approx(0.9)
    assert "divergence (growing)" in d["unstable_modes"]
    r = run_json(capsys, ["stability", "--net-model", "rigid",
                          "default", "--net-tilt", "rigid", "--cg-height", "2 m",
                          "--json"])
    assert r["net_tilt"] == "rigid" and "divergence (growing)" in r["unstable_modes"]
    r = run_json(capsys, ["stability", "--net-model", "rigid",
                          "default", "--net-tilt", "rigid", "--json"])
    assert r["unstable_modes"] == ["spiral"]
    assert main(["stability", "default", "--net-tilt", "gimbal"]) == 2
    capsys.readouterr()


def test_stability_options_change_the_condition(capsys):
    d = run_json(capsys, ["stability", "--net-model", "rigid",
                          "default", "--beta", "10", "--cg-height", "0",
                          "--hub-radius", "0.1", "--spin", "500", "--json"])
    assert d["coning_deg"] == pytest.approx(10.0)
    assert d["cg_height_over_R"] == 0.0
    assert d["hub_radius_over_R"] == pytest.approx(0.1)
    assert d["spin_rate_rpm"] == pytest.approx(500.0)
    # a length with a unit is a length, a bare number a fraction of R
    e = run_json(capsys, ["stability", "--net-model", "rigid",
                          "default", "--cg-height", "1 m", "--json"])
    assert e["cg_height_m"] == pytest.approx(1.0)


def test_stability_case_and_text_output(capsys):
    assert main(["stability", "--net-model", "rigid", "cr247-fig17"]) == 0
    out = capsys.readouterr().out
    assert "peak deceleration" in out and "spiral" in out


@pytest.mark.parametrize("argv, needle", [
    (["stability", "nope"], "case"),
    (["stability", "default", "--beta", "-5"], "beta"),
    (["stability", "default", "--beta", "95"], "beta"),
    (["stability", "default", "--spin", "0"], "spin"),
    (["stability", "default", "--hub-radius", "0.9"], "hub_radius"),
    (["stability", "default", "--cg-height", "3 kg"], "cg_height"),
    (["boundary", "default", "--hub-radii", "0"], "hub_radii"),
])
def test_bad_input_exit_2(capsys, argv, needle):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert needle in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_boundary_json_and_files(capsys, tmp_path):
    d = run_json(capsys, ["boundary", "--net-model", "rigid",
                          "default", "--hub-radii", "0.05", "0.1", "--quick",
                          "--out", str(tmp_path), "--json"])
    assert [c["hub_radius_over_R"] for c in d["curves"]] == [0.05, 0.1]
    for c in d["curves"]:
        assert len(c["points"]) > 5
        assert set(c["points"][0]) == {"coning_deg", "cg_height_over_R"}
    # larger hub radius: larger critical cg height at 20 deg (Fig 37)
    h = [np.interp(20.0, [p["coning_deg"] for p in c["points"]],
                   [p["cg_height_over_R"] for p in c["points"]]) for c in d["curves"]]
    assert h[1] > h[0]
    for name in ("fig37_boundary.csv", "fig37_boundary.json", "fig37_boundary.png"):
        assert (tmp_path / name).stat().st_size > 0


def test_trajectory_modes_along_fig17():
    res = flight_cases.case_trajectory("cr247-fig17")
    ts = tr.trajectory_modes(res, n_points=30)
    assert ts.t.size == ts.h.size == ts.growth_rate_per_s.shape[0] >= 25
    assert "spiral" in ts.names and "net flapping progressive" in ts.names
    # h = 0.5 m aft (rigid net tilt) is beyond the Fig 37 boundary at the high-coning
    # part of the entry (28-33 deg, where it is h/R ~ 0.05-0.06 = 0.4-0.46 m): the least
    # stable point is a coalesced (divergent) pair in mid-entry.
    k = ts.least_stable_index
    assert ts.least_stable_mode == "divergence (growing)"
    assert ts.max_growth_rate_per_s[k] > 1.0
    assert ts.t[0] < ts.t[k] < ts.t[-1]
    # continuity of the tracked net-flap branch (no jumps between branches):
    j = ts.names.index("net flapping progressive")
    assert np.all(np.abs(np.diff(ts.frequency_per_rev[:, j])) < 0.3)
    # with the cg on the hub plane, the early entry (low coning) is free of divergence
    ts0 = tr.trajectory_modes(res, indices=[5, 10],
                              vehicle=dynamics.FlightCondition.report_default(cg_height=0.0))
    assert ts0.max_growth_rate_per_s.max() < 0.05  # below 1e-3 |Omega| at every point (Omega > 50 rad/s)
    with pytest.raises(ValueError, match="n_points"):
        tr.trajectory_modes(res, n_points=1)
    with pytest.raises(ValueError, match="indices"):
        tr.trajectory_modes(res, indices=[10_000])


def test_case_vehicle_scaling():
    from rotornet_ctrl import dynamics
    from rotornet_ctrl.constants import G0
    from rotornet_ctrl.entry import load_case

    base = dynamics.FlightCondition.report_default()
    for name in ("cr247-fig17", "cr247-mars"):
        case = load_case(name)
        v, _ = flight_cases.case_vehicle(name)
        total = float(v.payload_mass + v.hub_mass + v.net_mass)
        assert total == pytest.approx(case.weight / G0, rel=1e-12)
        assert float(v.net_radius) == pytest.approx(case.rotor.radius, rel=1e-12)
        lam = float(v.net_radius / base.net_radius)
        # lengths scale with R: the same h/R and b/R as report_default
        assert float(v.cg_height / v.net_radius) == pytest.approx(
            float(base.cg_height / base.net_radius), rel=1e-12)
        # CR-247 Sections II and X: a clamp ring of "perhaps fifteen percent" of the
        # disk diameter, so b/R = 0.15 for every case (the report vehicle's ratio)
        assert float(v.hub_radius / v.net_radius) == pytest.approx(0.15, rel=1e-12)
        mu = total / float(base.payload_mass + base.hub_mass + base.net_mass)
        assert float(v.payload_inertia) == pytest.approx(
            float(base.payload_inertia) * mu * lam**2, rel=1e-12)
    # the Fig 17 case flies the report's vehicle: same radius, 3 % lighter (its
    # 2000 lb include the 60 lb rotor)
    v, _ = flight_cases.case_vehicle("cr247-fig17")
    assert float(v.net_radius) == pytest.approx(float(base.net_radius), rel=1e-12)


def test_plots_return_figures(tmp_path):
    from rotornet_ctrl import dynamics
    from rotornet_ctrl.plots import stability as pst

    base = dynamics.FlightCondition.report_default()
    st = base.rebalanced(coning=math.radians(10.0), cg_height=0.0)
    figs = [
        pst.plot_root_locus(sweeps.hub_moment_locus(st, np.linspace(0, 1e5, 5))),
        pst.plot_parameter_locus(sweeps.parameter_sweep(st, "coning", np.linspace(5, 15, 5))),
        pst.plot_campbell(sweeps.campbell_sweep(st, np.linspace(300, 600, 4))),
        pst.plot_spiral([sweeps.mode_sweep(st, "cg_height", np.linspace(-0.1, 0.1, 5))]),
    ]
    for f in figs:
        assert f.axes
    with pytest.raises(ValueError, match="against"):
        pst.plot_trajectory_stability(None, against="mach")


def test_report_section_quick(tmp_path):
    from rotornet_ctrl.report import sec_stability

    assert sec_stability.ORDER == 70
    arts = sec_stability.build(tmp_path, quick=True)
    names = {a.path.name for a in arts}
    for want in ("fig37_boundary.png", "fig37_boundary.csv", "stability_spiral.png",
                 "stability_root_locus_gain.png", "stability_trajectory_time.png",
                 "stability_campbell.png"):
        assert want in names
    assert any(a.rebuilds == "Fig 37" for a in arts)
    for a in arts:
        assert a.path.stat().st_size > 0


def test_stability_accepts_a_user_toml_case(tmp_path, capsys):
    # A user's case file works as the built-in name does (issue 3: "A user's own TOML
    # file works the same way"): the copy of cr247-fig17 gives the same eigenvalues.
    import json
    import shutil

    from rotornet_ctrl.cli import main
    from rotornet_ctrl.entry import case_path

    p = tmp_path / "my17.toml"
    shutil.copy(case_path("cr247-fig17"), p)
    assert main(["stability", "--net-model", "rigid", "cr247-fig17", "--json"]) == 0
    ref = json.loads(capsys.readouterr().out)
    assert main(["stability", "--net-model", "rigid", str(p), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["eigenvalues"] == ref["eigenvalues"]
