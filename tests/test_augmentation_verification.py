"""Dense check of a design: the one verdict against python-control's poles; disk margins."""

import json
import math

import numpy as np
import pytest

from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.augmentation.loop import AugmentationGains
from rotornet_ctrl.augmentation.tuning import GainSchedule, gains_at
from rotornet_ctrl.augmentation.verification import (
    dense_check,
    disk_margin,
    disk_margin_of_loop,
    window_set,
)

CASE = "cr247-fig17"


def _schedule():
    g1 = AugmentationGains(2.0, math.radians(-5.0), 4e5, 2e4)
    g2 = AugmentationGains(1.0, math.radians(-20.0), 3e5, 1e4)
    return GainSchedule("speed_m_s", [2000.0, 7900.0], (g1, g2))


def test_dense_check_verdict_agrees_with_python_control_poles():
    sched = _schedule()
    dc = dense_check(sched, CASE, 4, cg_heights=None, margins=False, net_model="rigid")
    assert dc.damping_ratio.shape == (3, 4)  # nominal and +-20 % cg
    # the check's conditions: evenly spaced times, between the trajectory's samples
    # (verification.window_set); python-control's poles of the same conditions
    ws = window_set(CASE, dc.t_s, dc.cg_heights_m[0], net_model="rigid")
    for i in range(4):
        cond = ws.condition.take(i)
        ss = ap.augmented_state_space(cond, gains_at(sched, cond), net_model="rigid")
        poles = ss.poles()
        # the real form's poles: the complex form's roots, their conjugates and the
        # ignorable lateral position's two exact zeros (left out by the verdict)
        live = poles[np.abs(poles) > 1e-9 * np.abs(poles).max()]
        assert bool(np.all(live.real < 0)) == bool(dc.stable[0, i])
        assert float(live.real.max()) == pytest.approx(float(dc.growth_rate[0, i]), rel=1e-6,
                                                       abs=1e-9)


def test_window_set_is_the_trajectory_point_at_a_sample():
    """At a trajectory sample the interpolated condition is the sample's exactly."""
    cs = ap.condition_set(CASE, n_points=5, net_model="rigid")
    ws = window_set(CASE, cs.points, net_model="rigid")
    # the same conditions to the bit, and the same plant to round-off: one path hands
    # the generated equilibrium code scalars, the other arrays of equal values, and
    # numpy's scalar and vectorised arithmetic may differ in the last bit (1 ulp of the
    # dynamic pressure seen): 4 ulp of the largest entry
    for field in ("coning", "spin_rate", "speed"):
        assert np.array_equal(getattr(ws.condition, field), getattr(cs.condition, field))
    np.testing.assert_allclose(ws.plant.F0, cs.plant.F0, rtol=0,
                               atol=4 * np.finfo(float).eps * np.abs(cs.plant.F0).max())
    assert np.array_equal(ws.plant.b, cs.plant.b)
    # between two samples: the coning angle, spin and speed lie between theirs
    t_mid = 0.5 * (cs.points[1] + cs.points[2])
    mid = window_set(CASE, [t_mid], net_model="rigid").condition
    for field in ("coning", "spin_rate", "speed"):
        a, b = (float(getattr(cs.condition, field)[k]) for k in (1, 2))
        assert min(a, b) <= float(getattr(mid, field)[0]) <= max(a, b)
    with pytest.raises(ValueError, match="times"):
        window_set(CASE, [cs.points[-1] + 10.0], net_model="rigid")


def test_disk_margin_formula_matches_python_control():
    import control

    # a real SISO loop (negative feedback) P = 4 / (s^2 + 2 s + 3); in this package's
    # positive-feedback convention L = -P.  |S - 1/2| is even in omega for a real loop.
    P = control.tf([4.0], [1.0, 2.0, 3.0])
    w = np.geomspace(1e-3, 1e3, 4001)
    dm, _, dpm = control.disk_margins(P, w, skew=0.0)
    Pw = P(1j * w)
    alpha, gm, pm = disk_margin_of_loop(-np.concatenate([Pw, np.conj(Pw)]))
    assert alpha == pytest.approx(dm, rel=1e-10)
    assert math.degrees(pm) == pytest.approx(dpm, rel=1e-6)


def test_disk_margin_lies_inside_the_loop_margins():
    # the disk's gain and phase ranges are guaranteed, so they cannot exceed the
    # margins found on the (|A|, phi) axes by root bisection (maps.loop_margins)
    from rotornet_ctrl.augmentation.maps import loop_margins
    from rotornet_ctrl.augmentation.reference_plant import GyroTwoBodyPlant

    lp = GyroTwoBodyPlant().loop_plant()
    g = AugmentationGains(0.5, math.radians(90.0), 5e4, 500.0)
    alpha, gm, pm = disk_margin(lp, g)
    m = loop_margins(lp, g.gain, g.phase, g.ks, g.cs)
    assert 0 < alpha
    assert gm <= m.gain_up * (1 + 1e-3)
    assert (1.0 - alpha / 2) / (1.0 + alpha / 2) >= 1.0 / m.gain_down * (1 - 1e-3)
    assert pm <= min(m.phase_lead, m.phase_lag) + 1e-3


def test_tune_writes_a_schedule_that_stability_reads(tmp_path, capsys):
    from rotornet_ctrl.cli import main

    out = tmp_path / "g.toml"
    code = main(["tune", "--net-model", "rigid",
                 CASE, "--points", "4", "--schedule", "2", "--out", str(out), "--json"])
    assert code == 0
    d = json.loads(capsys.readouterr().out)
    s = d["schedule"]
    assert s["variable"] == "speed_m_s" and len(s["nodes"]) == 2
    # never worse than the fixed set on its own samples
    assert s["score_scheduled"] >= s["score_fixed"]
    assert "[schedule]" in out.read_text()
    code = main(["stability", "--net-model", "rigid", CASE, "--gains", str(out), "--json"])
    d2 = json.loads(capsys.readouterr().out)
    assert d2["gains_scheduled"] is True
    assert code == 0


def test_entry_answer_bounds_an_unreachable_window():
    # |A| <= 1e-4 cannot touch the spiral and the divergence: the answer must say
    # "not stabilised", and its single-condition bound, started also from the
    # design's own gains there, is never below the design's damping at that point
    from rotornet_ctrl.augmentation.tuning import TuningBounds
    from rotornet_ctrl.augmentation.verification import entry_answer

    cs = ap.condition_set(CASE, n_points=3, net_model="rigid")
    b0 = ap.default_bounds(cs.condition)
    tiny = TuningBounds(1e-4, b0.ks_range, b0.cs_range)
    a = entry_answer(CASE, n_samples=3, starts=2, sweep_factors=(1.0,), cg_dispersion=(),
                     exchange_steps=0, margins=False, bounds=tiny, net_model="rigid")
    assert not a.stabilised
    assert a.design.check.n_unstable > 0
    assert a.bound_damping_ratio >= a.design.check.worst_damping_ratio - 1e-12
    assert a.bound_damping_ratio < 0  # the open loop's instability is beyond 1e-4 rad/rad
    assert isinstance(a.bound_mode, str) and a.bound_mode
    assert len(a.sweep) == 1
    # the statement gives the proof branch: a non-positive bound excludes every schedule
    text = a.statement()
    assert "not stabilised" in text and "no schedule can" in text
    assert a.as_dict()["statement"] == text


@pytest.mark.parametrize("argv, word", [
    (["--hold"], "--schedule"),
    (["--dense-check", "2"], "dense_check"),
])
def test_tune_bad_new_options(capsys, argv, word):
    from rotornet_ctrl.cli import main

    assert main(["tune", CASE, "--points", "3", *argv]) == 2
    err = capsys.readouterr().err
    assert word in err and err.count("\n") == 1


def test_eigenvalue_and_damping_gradients_on_the_rotornet_model():
    # the 8-DOF model along the entry (3 conditions, series loop): d lambda from the
    # left/right eigenvectors against central differences of the roots (step 1e-5
    # relative; measured agreement ~1e-8 of the largest gradient, bound 1e-6), and the
    # least-damped root's d zeta (what the tuner's LP uses): 1e-4 relative plus the
    # difference's roundoff: roots good to ~1e-14 (some 50 eps) of the largest
    # (|lambda| ~ 600 1/s), so zeta to ~1e-14 max|lambda| / |lambda_k|, over 2h (for
    # the slow spiral-like root, 5e-6 against a derivative of 3e-5; seen: 2e-8)
    from rotornet_ctrl.augmentation.loop import closed_loop_eigenvalues, damping_ratio
    from rotornet_ctrl.augmentation.optimise import eigenvalue_gradients, score_gradients

    pl = ap.condition_set(CASE, n_points=3, net_model="rigid").plant
    th = np.array([1.5, 0.3, math.log(4e5), math.log(2e4)])
    w, G = eigenvalue_gradients(pl, th[0], th[1], math.exp(th[2]), math.exp(th[3]))
    z, dz = score_gradients(w, G, "damping")
    for j in range(4):
        h = 1e-5 * max(1.0, abs(th[j]))
        tp, tm = th.copy(), th.copy()
        tp[j] += h
        tm[j] -= h
        wp, _ = closed_loop_eigenvalues(pl, tp[0], tp[1], math.exp(tp[2]), math.exp(tp[3]))
        wm, _ = closed_loop_eigenvalues(pl, tm[0], tm[1], math.exp(tm[2]), math.exp(tm[3]))
        for i in range(w.shape[0]):
            ip = [int(np.argmin(abs(wp[i] - x))) for x in w[i]]
            im = [int(np.argmin(abs(wm[i] - x))) for x in w[i]]
            fd = (wp[i][ip] - wm[i][im]) / (2 * h)
            assert np.max(np.abs(fd - G[i, :, j])) <= 1e-6 * np.max(np.abs(G[i, :, j]))
            k = int(np.argmin(z[i]))
            fdz = (damping_ratio(wp[i][ip[k]]) - damping_ratio(wm[i][im[k]])) / (2 * h)
            noise = 1e-14 * np.abs(w[i]).max() / abs(w[i][k]) / h
            assert float(fdz) == pytest.approx(float(dz[i, k, j]), rel=1e-4, abs=noise)
