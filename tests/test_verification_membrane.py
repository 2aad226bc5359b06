"""The verification condition sets and the spiral point on the membrane net (issue 13).

``tune --hold`` / ``--dense-check`` build their conditions with the requested net
model through the one path (``verification.window_set`` -> ``plant.loop_plant``);
checked against an independent implementation of the same closed loop: the real
python-control plant of the membrane model (``plant.augmented_state_space``, built
from the real matrices, not the complex form) and its poles.
"""

import json
import math

import numpy as np
import pytest

from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.augmentation.loop import AugmentationGains
from rotornet_ctrl.augmentation.tuning import GainSchedule, gains_at
from rotornet_ctrl.augmentation.verification import dense_check, window_set
from rotornet_ctrl.cli import main
from rotornet_ctrl.constants import G0
from rotornet_ctrl.dynamics import membrane as mb
from rotornet_ctrl.errors import ComputationError

CASE = "cr247-fig17"


def _schedule():
    g1 = AugmentationGains(3.0, math.radians(-4.0), 2.4e5, 4e3, servo_lag=0.002)
    g2 = AugmentationGains(1.0, math.radians(-20.0), 3e5, 1e4, servo_lag=0.002)
    return GainSchedule("speed_m_s", [2000.0, 7900.0], (g1, g2))


def test_membrane_dense_check_is_python_controls_poles():
    # two times of the window, the nominal cg and one dispersed: two builds
    sched = _schedule()
    ws0 = window_set(CASE, [50.0, 75.0], net_model="membrane")
    heights = (ws0.cg_height_m, 1.2 * ws0.cg_height_m)
    dc = dense_check(sched, CASE, 2, cg_heights=heights, margins=False, times=[50.0, 75.0],
                     net_model="membrane")
    assert dc.damping_ratio.shape == (2, 2)
    for a, h in enumerate(heights):
        ws = window_set(CASE, dc.t_s, h, net_model="membrane")
        assert ws.plant.net_model == "membrane"
        for i in range(2):
            cond = ws.condition.take(i)
            poles = ap.augmented_state_space(cond, gains_at(sched, cond), "membrane").poles()
            # the real form: the complex form's roots, their conjugates and the
            # lateral position's two exact zeros (left out by the verdict)
            live = poles[np.abs(poles) > 1e-9 * np.abs(poles).max()]
            assert bool(np.all(live.real < 0)) == bool(dc.stable[a, i])
            # 1e-6 relative: two eigen-solves of 36- and 40-state matrices whose roots
            # span 1e-2 .. 1e4 1/s
            assert float(live.real.max()) == pytest.approx(float(dc.growth_rate[a, i]),
                                                           rel=1e-6, abs=1e-8)


def test_membrane_window_set_analyses_the_trajectorys_deceleration():
    # at a trajectory sample the membrane plant is the membrane equilibrium at the
    # trajectory's own deceleration (issue 13: within 1 %), the rigid cone's not
    from rotornet_ctrl import flight_cases

    res = flight_cases.case_trajectory(CASE)
    i = int(np.argmax(np.asarray(res.deceleration)))
    ws = window_set(CASE, [float(res.t[i])], net_model="membrane")
    _, _, a = mb.condition_model(ws.condition)
    assert float(a[0]) == pytest.approx(float(res.deceleration[i]), rel=0.01)
    assert float(ws.condition.deceleration[0]) > 1.5 * float(res.deceleration[i])
    assert float(res.deceleration[i]) / G0 > 15.0


def test_cli_tune_dense_check_runs_on_the_membrane(capsys):
    code = main(["tune", CASE, "--net-model", "membrane", "--points", "1", "--dense-check",
                 "5", "--servo-lag", "0.002", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["net_model"] == "membrane"
    d = out["dense_check"]
    assert d["n_conditions"] == 5 and len(d["cg_heights_m"]) == 3
    # the dense check's verdicts are the one verdict of each condition's roots
    rows = d["conditions"]
    assert d["n_unstable"] == sum(not r["stable"] for r in rows)
    assert all(r["stable"] == (r["max_growth_rate_per_s"] < 0) for r in rows)


def test_cli_tune_hold_builds_its_sets_with_the_membrane(monkeypatch, capsys):
    # --hold is no longer refused and hands the net model to the entry design, whose
    # every condition set is a window_set (the one path, checked above); the design
    # itself (21 membrane builds at the smallest size) is stopped at its first set
    from rotornet_ctrl.augmentation import verification as ver

    seen = []

    def first_set(*args, net_model="rigid", **kw):
        seen.append(net_model if len(args) < 6 else args[5])
        raise ComputationError("stopped by the test after the first condition set")

    monkeypatch.setattr(ver, "window_set", first_set)
    code = main(["tune", CASE, "--net-model", "membrane", "--points", "2", "--schedule", "2",
                 "--hold", "--json"])
    err = capsys.readouterr().err
    assert code == 1 and "stopped by the test" in err
    assert seen == ["membrane"]


def test_spiral_point_is_the_reports_whichever_model_analyses_it(monkeypatch):
    # "spiral" is a flight condition of the case (one question, one answer from every
    # command and the API): the sample where the report's model, the rigid cone of
    # CR-247 Section IX, finds the hub-locked vehicle unstable through the spiral
    # alone (Figs 38-39), whichever net model then analyses it
    from rotornet_ctrl import flight_cases
    from rotornet_ctrl.augmentation.loop import closed_loop_eigenvalues

    picked = {m: flight_cases.case_condition(CASE, at="spiral", net_model=m)
              for m in ("rigid", "membrane")}
    (cr, sr), (cm, sm) = picked["rigid"], picked["membrane"]
    assert sr.index == sm.index and sr.t_s == sm.t_s
    for f in ("coning", "spin_rate", "speed", "cg_height"):
        assert float(getattr(cr, f)) == float(getattr(cm, f)), f
    assert "rigid-cone model" in sr.point and "rigid-cone model" in sm.point
    assert "analysed with the membrane net" in sm.point and "membrane" not in sr.point
    # recomputed from the rigid plants' zero-gain roots of the 16-point set: at the
    # picked sample exactly one root grows, a slow (< 0.1 /rev) oscillatory whirl
    rset = ap.condition_set(CASE, n_points=16, net_model="rigid")
    k = list(rset.indices).index(sr.index)
    w, _ = closed_loop_eigenvalues(rset.plant, 0.0, 0.0)
    grow = np.flatnonzero(w[k].real > 0)
    assert grow.size == 1
    z = w[k, grow[0]]
    assert abs(z) < 0.1 * float(rset.condition.spin_rate[k]) and abs(z.imag) > abs(z.real)

    # the membrane model's own spiral-only search stays in the API
    # (plant.spiral_point on a membrane condition set), at the window's two ends
    # (0.7 and 4.3 deg coning): with the net's structural damping the hub-locked
    # membrane vehicle's forward nutation is unstable at every condition
    # (dissipation on the spinning net: the dual-spin energy sink,
    # tests/test_membrane_damping.py), so it has no spiral-only point and says so
    cset = ap.condition_set(CASE, n_points=2, net_model="membrane")
    with pytest.raises(ComputationError, match="membrane net model"):
        ap.spiral_point(cset)
    # an undamped net: the membrane's own slow whirl alone grows at both; the
    # picked point is the one where it grows fastest, found on the membrane plants
    monkeypatch.setattr(mb, "DEFAULT_STRUCTURAL_DAMPING", 0.0)
    c0 = ap.condition_set(CASE, n_points=2, net_model="membrane")
    k, j = ap.spiral_point(c0)
    w, _ = closed_loop_eigenvalues(c0.plant, 0.0, 0.0)
    growing = [np.flatnonzero(w[i].real > 0) for i in range(2)]
    assert all(g.size == 1 for g in growing)
    slow = [w[i, g[0]].real for i, g in enumerate(growing)]
    assert k == int(np.argmax(slow)) and j == growing[k][0]
    assert abs(w[k, j]) < 0.1 * float(c0.condition.spin_rate[k])
