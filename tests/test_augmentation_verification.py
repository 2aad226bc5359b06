"""Dense check of a design: the one verdict against python-control's poles; disk margins."""

import json
import math

import numpy as np
import pytest

from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.augmentation.loop import AugmentationGains
from rotornet_ctrl.augmentation.tuning import GainSchedule, gains_at
from rotornet_ctrl.augmentation.verification import dense_check, disk_margin, disk_margin_of_loop

CASE = "cr247-fig17"


def _schedule():
    g1 = AugmentationGains(2.0, math.radians(-5.0), 4e5, 2e4)
    g2 = AugmentationGains(1.0, math.radians(-20.0), 3e5, 1e4)
    return GainSchedule("speed_m_s", [2000.0, 7900.0], (g1, g2))


def test_dense_check_verdict_agrees_with_python_control_poles():
    sched = _schedule()
    dc = dense_check(sched, CASE, 4, cg_heights=None, margins=False)
    assert dc.damping_ratio.shape == (3, 4)  # nominal and +-20 % cg
    cs = ap.condition_set(CASE, n_points=4, cg_height=dc.cg_heights_m[0])
    for i in range(4):
        cond = cs.condition.take(i)
        ss = ap.augmented_state_space(cond, gains_at(sched, cond))
        poles = ss.poles()
        # the real form's poles: the complex form's roots, their conjugates and the
        # ignorable lateral position's two exact zeros (left out by the verdict)
        live = poles[np.abs(poles) > 1e-9 * np.abs(poles).max()]
        assert bool(np.all(live.real < 0)) == bool(dc.stable[0, i])
        assert float(live.real.max()) == pytest.approx(float(dc.growth_rate[0, i]), rel=1e-6,
                                                       abs=1e-9)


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
    code = main(["tune", CASE, "--points", "4", "--schedule", "2", "--out", str(out), "--json"])
    assert code == 0
    d = json.loads(capsys.readouterr().out)
    s = d["schedule"]
    assert s["variable"] == "speed_m_s" and len(s["nodes"]) == 2
    # never worse than the fixed set on its own samples
    assert s["score_scheduled"] >= s["score_fixed"]
    assert "[schedule]" in out.read_text()
    code = main(["stability", CASE, "--gains", str(out), "--json"])
    d2 = json.loads(capsys.readouterr().out)
    assert d2["gains_scheduled"] is True
    assert code == 0


def test_entry_answer_bounds_an_unreachable_window():
    # |A| <= 1e-4 cannot touch the spiral and the divergence: the answer must say
    # "not stabilised", and its single-condition bound, started also from the
    # design's own gains there, is never below the design's damping at that point
    from rotornet_ctrl.augmentation.tuning import TuningBounds
    from rotornet_ctrl.augmentation.verification import entry_answer

    cs = ap.condition_set(CASE, n_points=3)
    b0 = ap.default_bounds(cs.condition)
    tiny = TuningBounds(1e-4, b0.ks_range, b0.cs_range)
    a = entry_answer(CASE, n_samples=3, starts=2, sweep_factors=(1.0,), cg_dispersion=(),
                     exchange_steps=0, margins=False, bounds=tiny)
    assert not a.stabilised
    assert a.design.check.n_unstable > 0
    assert a.bound_damping_ratio >= a.design.check.worst_damping_ratio - 1e-12
    assert a.bound_damping_ratio < 0  # the open loop's instability is beyond 1e-4 rad/rad
    assert isinstance(a.bound_mode, str) and a.bound_mode
    assert len(a.sweep) == 1


@pytest.mark.parametrize("argv, word", [
    (["--hold"], "--schedule"),
    (["--dense-check", "2"], "dense_check"),
])
def test_tune_bad_new_options(capsys, argv, word):
    from rotornet_ctrl.cli import main

    assert main(["tune", CASE, "--points", "3", *argv]) == 2
    err = capsys.readouterr().err
    assert word in err and err.count("\n") == 1
