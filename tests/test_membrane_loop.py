"""The augmentation loop closed on the membrane-net model (issue 13, ``--net-model``).

Checks: the one plant interface (``augmentation.plant.plant_from_second_order``)
gives the rigid model's plant from its real matrices exactly as the complex-form
path does; the membrane plant's open loop has the membrane model's own roots; the
stiff actuator at zero gain is the hub locked to the payload (a second method:
``dynamics.model.hub_locked`` on the membrane matrices); the series actuator at
zero gain on the vehicle's own hub spring/damper is the open loop; the real
python-control closed loop agrees with the complex one; the CLI runs with
``--net-model membrane`` on augment, stability --gains and boundary.
"""

import json
import math

import numpy as np
import pytest

from rotornet_ctrl.augmentation import analysis as an
from rotornet_ctrl.augmentation import loop as al
from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.cli import main
from rotornet_ctrl.dynamics import FlightCondition
from rotornet_ctrl.dynamics import membrane as mb
from rotornet_ctrl.dynamics import membrane_study as ms
from rotornet_ctrl.dynamics.model import hub_locked


@pytest.fixture(scope="module")
def cond():
    # report_default: 25 deg, b/R 0.15 (one membrane build, cached for the module)
    return FlightCondition.report_default()


@pytest.fixture(scope="module")
def plant(cond):
    return ap.loop_plant(cond, "membrane")


def _match(a, b):
    """Largest distance between two root sets after an optimal pairing (1/s)."""
    from scipy.optimize import linear_sum_assignment

    cost = np.abs(np.asarray(a)[:, None] - np.asarray(b)[None, :])
    r, c = linear_sum_assignment(cost)
    return float(cost[r, c].max())


def test_one_interface_gives_the_rigid_plant(cond):
    # two paths to the rigid plant: dynamics.complex_form (loop_plant) and the real
    # LinearMatrices through membrane.complex_matrices; the same formula, so equal to
    # roundoff (1e-12 of the largest entry: the operations differ only in order)
    ref = ap.loop_plant(cond, net_model="rigid")
    lm = ap.model_matrices(cond, "rigid")
    Mc, Vc, Kc, bc, _ = mb.complex_matrices(lm)
    p = ap.plant_from_second_order(Mc, Vc, Kc, bc, mb.complex_coordinates(lm.coordinates),
                                   cond.hub_stiffness, cond.hub_damping, net_model="rigid")
    assert p.state_names == ref.state_names
    assert np.abs(p.F0 - ref.F0).max() <= 1e-12 * np.abs(ref.F0).max()
    assert np.abs(p.b - ref.b).max() <= 1e-12 * np.abs(ref.b).max()
    assert p.ignorable == ref.ignorable == (0,)


def test_membrane_open_loop_is_the_membrane_model(cond, plant):
    # open loop (own hub restraint) = the membrane model's complex roots
    # (flight_cases.membrane_point, the --net-model membrane stability path);
    # 1e-9 of the largest root: the same matrices, F0 - b row adds roundoff only
    from rotornet_ctrl.flight_cases import membrane_point

    w = np.linalg.eigvals(al.open_loop_matrix(plant))
    ref = membrane_point(cond).eigenvalues_complex_form
    assert _match(w, ref) <= 1e-9 * np.abs(ref).max()
    assert plant.state_names[:4] == ("X_p", "A", "Gamma", "H_1")
    assert plant.net_model == "membrane"


def test_stiff_actuator_at_zero_gain_locks_the_hub(cond, plant):
    # second method: delete the gamma rows/columns of the real membrane matrices
    lm = hub_locked(mb.condition_model(cond)[0])
    ref = mb.complex_eigenvalues(lm)
    ref = ref[np.abs(ref) > 1e-9 * np.abs(ref).max()]  # the lateral position's zero
    w, _ = al.closed_loop_eigenvalues(plant, 0.0, 0.0)
    assert len(w) == len(ref)
    assert _match(w, ref) <= 1e-8 * np.abs(ref).max()


def test_series_at_zero_gain_on_own_hub_is_the_open_loop(cond, plant):
    w, _ = al.closed_loop_eigenvalues(plant, 0.0, 0.0, float(cond.hub_stiffness),
                                      float(cond.hub_damping))
    ol = ap.open_loop(cond, "membrane")
    nz = ol.eigenvalues_complex_form[np.abs(ol.eigenvalues_complex_form) > 1e-9]
    assert _match(w, nz) <= 1e-9 * np.abs(nz).max()


@pytest.mark.parametrize("gains", [al.AugmentationGains(0.3, math.radians(90.0)),
                                   al.AugmentationGains(0.5, math.radians(45.0), 2e5, 4e3, 0.05)])
def test_real_and_complex_closed_loops_agree(cond, gains):
    # closed_loop_analysis raises unless the python-control real form and the complex
    # form agree to 1e-6 of the largest root; every closed-loop root gets a name
    res = an.closed_loop_analysis(cond, gains, net_model="membrane")
    assert res["forms_agree"] <= 1e-6 * np.abs(res["eigenvalues"]).max()
    names = [m.name for m in res["modes"]]
    assert "spiral" in names and all(names)
    n_states = 2 * (3 + mb.DEFAULT_N_SHAPES)
    expect = n_states + (1 if gains.gyro_lag else 0) - (2 if gains.ks is None else 0) - 1
    assert len(res["eigenvalues_complex_form"]) == expect


def test_membrane_modes_named_by_shape(cond, plant):
    modes = ap.rn_modes(cond, "membrane", plant)
    names = [m.name for m in modes]
    for nm in ("lateral position (neutral)", "path (artefact, u fixed)", "spiral",
               "nutation", "precession", "hub tilt forward", "hub tilt backward"):
        assert names.count(nm) == 1
    # the spiral is the slow backward whirl (< 0.1 /rev, CR-247 Section IX)
    sp = modes[names.index("spiral")]
    assert sp.eigenvalue.imag < 0 and abs(sp.eigenvalue) < 0.1 * float(cond.spin_rate)


def test_condition_model_batches_like_scalars(cond):
    two = FlightCondition.stack([cond, cond.rebalanced(coning=math.radians(20.0))])
    lm, q, a = mb.condition_model(two)
    one, q1, a1 = mb.condition_model(two.take(1))
    assert lm.M.shape[0] == 2
    assert np.array_equal(lm.K[1], one.K) and q[1] == q1 and a[1] == a1


def test_membrane_boundary_brackets_the_growth(cond, monkeypatch):
    # With the net's structural damping (the default, membrane.DEFAULT_STRUCTURAL_DAMPING)
    # the nutation grows faster than the threshold at every cg height (the dual-spin
    # energy sink, tests/test_membrane_damping.py): no crossing.
    hs = np.arange(0.0, 0.41, 0.05)
    damped = ms.divergence_boundaries(cond, (0.15,), coning_deg=[25.0], cg_height_over_R=hs)
    assert list(damped.curves[0].coning_deg) == []
    # The undamped net (zeta_s = 0) has the divergence boundary: the bisected
    # critical cg height lies where the largest growth rate crosses the threshold:
    # below it by 1e-3 R the growth is under, above it over (the bisection tolerance
    # is 1e-3 R)
    monkeypatch.setattr(mb, "DEFAULT_STRUCTURAL_DAMPING", 0.0)
    res = ms.divergence_boundaries(cond, (0.15,), coning_deg=[25.0], cg_height_over_R=hs)
    c = res.curves[0]
    assert list(c.coning_deg) == [25.0]
    R = float(cond.net_radius)
    thr = 1e-3 * float(cond.spin_rate)
    base = cond.rebalanced(coning=math.radians(25.0), hub_radius=0.15 * R)
    h = np.array([c.cg_height_over_R[0] - 1e-3, c.cg_height_over_R[0] + 1e-3]) * R
    gm, _ = ms.growth_vs_cg_height(base, h)
    assert gm[0] < thr < gm[1]
    d = res.as_dict()
    assert d["net_model"] == "membrane" and d["curves"][0]["points"][0]["coning_deg"] == 25.0


def test_cli_augment_membrane(capsys):
    # cr247-fig17's peak deceleration: the membrane plant is analysed at the
    # trajectory's own deceleration (1 %, issue 13), not the rigid cone's 32.7 g
    code = main(["augment", "cr247-fig17", "--gain", "0.3", "--phase", "90",
                 "--net-model", "membrane", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["net_model"] == "membrane"
    assert out["membrane_deceleration_g"] == pytest.approx(out["trajectory_deceleration_g"],
                                                           rel=0.01)
    assert out["deceleration_g"] > 1.5 * out["trajectory_deceleration_g"]  # the rigid cone's
    assert len(out["open_loop_eigenvalues_complex_form"]) == 2 * (3 + mb.DEFAULT_N_SHAPES)
    assert out["stable"] == all(m["growth_rate_per_s"] < 0 for m in out["modes"])


def test_cli_stability_gains_membrane(tmp_path, capsys):
    from rotornet_ctrl.augmentation.gains_file import write_gains

    f = tmp_path / "g.toml"
    write_gains(f, al.AugmentationGains(0.3, math.radians(90.0)))
    code = main(["stability", "default", "--net-model", "membrane", "--gains", str(f), "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["gains"]["actuator"] == "stiff"
    assert out["stable"] == out["closed_loop_stable"]
    assert out["open_loop_stable"] is not None and len(out["modes"]) > 0
