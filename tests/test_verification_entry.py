"""Tuning that holds: dominance over the fixed set, the two-axis disk margin, --schedule alone."""

import json
import math

import numpy as np
import pytest

from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.augmentation.loop import AugmentationGains
from rotornet_ctrl.augmentation.maps import loop_transfer
from rotornet_ctrl.augmentation.tuning import (
    GainSchedule,
    evaluate,
    evaluate_design,
    tune,
    tune_schedule,
)
from rotornet_ctrl.augmentation.verification import (
    _OMEGA,
    DenseCheck,
    design_for_entry,
    disk_margin_of_loop,
    dominates,
    mu_diagonal_2x2,
    two_axis_disk_margin,
    window_set,
)
from rotornet_ctrl.stability.verdict import verdict

CASE = "cr247-fig17"


def _smallest_destabilising(M):
    """1 / min max(|d1|, |d2|) over det(I - M diag(d1, d2)) = 0, by brute force.

    det = 1 - a d1 - e d2 + det(M) d1 d2 = 0 gives d2 = (1 - a d1) / (e - det(M) d1)
    for each complex d1 (the definition of mu, not the D-scaling theorem).
    """
    from scipy.optimize import minimize

    a, e = M[0, 0], M[1, 1]
    dm = np.linalg.det(M)

    def cost(lr, th):
        d1 = np.exp(lr) * np.exp(1j * th)
        d2 = (1.0 - a * d1) / (e - dm * d1)
        return np.maximum(np.abs(d1), np.abs(d2))

    LR, TH = np.meshgrid(np.linspace(-7.0, 7.0, 1401), np.linspace(-math.pi, math.pi, 721))
    C = cost(LR, TH)
    k = np.unravel_index(np.argmin(C), C.shape)
    r = minimize(lambda p: cost(p[0], p[1]), [LR[k], TH[k]], method="Nelder-Mead",
                 options={"xatol": 1e-12, "fatol": 1e-14, "maxiter": 4000})
    return 1.0 / min(float(r.fun), float(C[k]))


def test_two_block_mu_is_the_smallest_destabilising_perturbation():
    rng = np.random.default_rng(7)
    for _ in range(4):
        M = rng.normal(size=(2, 2)) + 1j * rng.normal(size=(2, 2))
        mu = float(mu_diagonal_2x2(M))
        # known bounds: spectral radius <= mu <= largest singular value
        assert max(abs(np.linalg.eigvals(M))) <= mu * (1 + 1e-12)
        assert mu <= np.linalg.norm(M, 2) * (1 + 1e-12)
        # the definition by brute force (grid + Nelder-Mead on a kink: 1e-6 relative)
        assert mu == pytest.approx(_smallest_destabilising(M), rel=1e-6)
    # a diagonal matrix: each axis alone, mu = the larger entry
    assert float(mu_diagonal_2x2(np.diag([0.3 + 0.4j, -2.0]))) == pytest.approx(2.0, rel=1e-15)


def test_two_axis_disk_margin_equals_the_complex_form():
    """The real 2x2 loop at the actuator, independent axis perturbations (mu), against
    the complex SISO form's max |S - 1/2| over both signs of omega (same grid)."""
    cs = ap.condition_set(CASE, n_points=3, net_model="rigid")
    g = AugmentationGains(2.18, -0.027, 2.04e6, 5.5e4)
    grid = np.concatenate([-_OMEGA[::-1], _OMEGA])
    for i in range(3):
        p = cs.plant.take(i)
        assert evaluate(p, g)[1] < 0  # a stable loop: the margin is defined
        a2 = two_axis_disk_margin(p, g)
        a1, _, _ = disk_margin_of_loop(loop_transfer(p, g, grid))
        # rounding of a 2x2 inverse and of S - 1/2 near its peak: 1e-9 relative
        assert a2 == pytest.approx(a1, rel=1e-9)
    with pytest.raises(ValueError, match="omega"):
        two_axis_disk_margin(cs.plant.take(0), g, omega=[-1.0])


def _dc(z, stable):
    z = np.asarray(z, float)
    nan = np.full(z.shape, np.nan)
    return DenseCheck(np.arange(z.shape[1], dtype=float), tuple(range(z.shape[0])), z, -z,
                      np.asarray(stable), nan, nan, nan)


def test_dominates_is_per_cg_height():
    base = _dc([[0.01, 0.02], [0.005, 0.03]], [[True, True], [True, True]])
    # better at one cg height, worse at the other: not dominating
    assert not dominates(_dc([[0.02, 0.02], [0.004, 0.05]], np.ones((2, 2), bool)), base)
    assert dominates(_dc([[0.01, 0.01], [0.005, 0.005]], np.ones((2, 2), bool)), base)
    # an extra unstable condition is worse even with the same worst damping
    worse = _dc([[0.01, 0.02], [0.005, 0.03]], [[True, False], [True, True]])
    assert not dominates(worse, base)
    with pytest.raises(ValueError, match="same conditions"):
        dominates(_dc([[0.1]], [[True]]), base)


def test_schedule_start_keeps_the_fixed_guarantee():
    """A warm start worse than the fixed set is not used; a better one is continued."""
    cs = ap.condition_set(CASE, n_points=4, net_model="rigid")
    b = ap.default_bounds(cs.condition)
    x = cs.condition.speed
    fixed = tune(cs.plant, b, coarse=(3, 6, 2, 2), starts=1)
    nodes = np.array([x.min(), x.max()])
    bad = GainSchedule("speed_m_s", nodes, (AugmentationGains(1e-3, 0.0, 1e6, 1e4),) * 2)
    r1 = tune_schedule(cs.plant, x, nodes, b, fixed=fixed, start=bad, maxiter=20)
    assert r1.score >= r1.fixed_score
    r2 = tune_schedule(cs.plant, x, nodes, b, fixed=fixed, start=r1.schedule, maxiter=20)
    assert r2.score >= r1.score >= r2.fixed_score


def test_delivered_design_dominates_the_fixed_set_as_delivered():
    """Samples at two cg heights, 2 nodes, exchange on the dense grid (5x): the delivered
    design is never worse than the fixed set on its own samples and, at every cg height,
    on the dense check; recomputed here from the roots with the one verdict."""
    ed = design_for_entry(CASE, n_samples=4, n_nodes=2, cg_dispersion=(1.2,),
                          exchange_steps=1, margins=False, net_model="rigid")
    assert ed.schedule.score >= ed.schedule.fixed_score
    assert ed.n_dense == 20 and ed.check.damping_ratio.shape == (2, 20)
    for a, h in enumerate(ed.check.cg_heights_m):
        ws = window_set(CASE, ed.check.t_s, h, net_model="rigid")
        zd, _, wd = evaluate_design(ws.plant, ws.condition, ed.design)
        zf, _ = evaluate(ws.plant, ed.fixed.gains)
        np.testing.assert_allclose(zd, ed.check.damping_ratio[a], rtol=0, atol=1e-12)
        st = np.array([verdict(w, 0).stable for w in wd])
        assert np.array_equal(st, ed.check.stable[a])
        assert zd.min() >= zf.min()
        stf = np.array([verdict(w, 0).stable
                        for w in evaluate_design(ws.plant, ws.condition, ed.fixed.gains)[2]])
        assert np.sum(~st) <= np.sum(~stf)
    assert ed.dominates
    # the in-between check: a quarter of the way between dense times (the midpoints
    # are the exchange's), and half-way in cg
    assert ed.between.stable.shape == (3, 19)
    tc = ed.check.t_s
    np.testing.assert_allclose(ed.between.t_s, tc[:-1] + 0.25 * np.diff(tc), rtol=1e-12)
    assert ed.between.cg_heights_m[2] == pytest.approx(0.5 * sum(ed.check.cg_heights_m))


def test_a_schedule_that_does_not_dominate_is_not_delivered(monkeypatch):
    """If every tuned schedule is worse than the fixed set on the dense check (forced
    here: the tuner's schedule replaced by a zero-gain one), the fixed set is delivered
    at every node."""
    import dataclasses

    from rotornet_ctrl.augmentation import verification as ver

    real = ver.tune_schedule

    def spoiled(*args, **kwargs):
        r = real(*args, **kwargs)
        g0 = dataclasses.replace(r.fixed.gains, gain=0.0)
        bad = GainSchedule(r.schedule.variable, r.schedule.points,
                           tuple(g0 for _ in r.schedule.points), fixed=r.fixed.gains)
        return dataclasses.replace(r, schedule=bad)

    monkeypatch.setattr(ver, "tune_schedule", spoiled)
    ed = design_for_entry(CASE, n_samples=2, n_nodes=2, cg_dispersion=(), exchange_steps=0,
                          margins=False, net_model="rigid")
    assert ed.fallback
    assert all(g == ed.fixed.gains for g in ed.design.gains)
    assert ed.dominates  # equal to the fixed set: not worse
    assert not any(s["dominates"] for s in ed.steps)


def test_tune_schedule_alone_states_what_it_does_between_the_samples(tmp_path, capsys):
    from rotornet_ctrl.augmentation.gains_file import read_gains
    from rotornet_ctrl.cli import main

    out = tmp_path / "g.toml"
    code = main(["tune", "--net-model", "rigid",
                 CASE, "--points", "4", "--schedule", "2", "--out", str(out),
                 "--json"])
    assert code == 0
    d = json.loads(capsys.readouterr().out)
    b = d["schedule"]["between_samples"]
    assert b["n_conditions"] == 3 and len(b["cg_heights_m"]) == 3  # nominal and +-20 %
    sched = read_gains(out)
    from rotornet_ctrl.augmentation.tuning import gains_at

    # the midpoints' roots from python-control's state space of the closed loop, at
    # every cg height; worst damping per cg height and the verdict per condition
    worst = {"s": [], "f": []}
    unstable = {"s": 0, "f": 0}
    for h in b["cg_heights_m"]:
        zs = {"s": [], "f": []}
        for t in b["t_s"]:
            cond = window_set(CASE, [t], h, net_model="rigid").condition.take(0)
            for key, design in (("s", sched), ("f", sched.fixed)):
                poles = ap.augmented_state_space(cond, gains_at(design, cond),
                                                 net_model="rigid").poles()
                live = poles[np.abs(poles) > 1e-9 * np.abs(poles).max()]
                zs[key].append(float(np.min(-live.real / np.abs(live))))
                unstable[key] += int(not verdict(live, 0).stable)
        for key in zs:
            worst[key].append(min(zs[key]))
    # the real form's damping ratios are the complex form's (conjugates): 1e-7 is the
    # eigen-solver's rounding on the 16-state real matrix near the least-damped root
    np.testing.assert_allclose(b["worst_by_cg_scheduled"], worst["s"], rtol=0, atol=1e-7)
    np.testing.assert_allclose(b["worst_by_cg_fixed"], worst["f"], rtol=0, atol=1e-7)
    assert (b["n_unstable_scheduled"], b["n_unstable_fixed"]) == (unstable["s"], unstable["f"])
    dom = all(a >= c for a, c in zip(worst["s"], worst["f"], strict=True))
    if abs(min(np.subtract(worst["s"], worst["f"]))) > 1e-7:  # not a tie within rounding
        assert b["schedule_dominates"] == (dom and unstable["s"] <= unstable["f"])
