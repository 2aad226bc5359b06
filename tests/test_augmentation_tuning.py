"""Maps, margins, tuning, schedules and the gains file, on the closed-form test plant."""

import math

import numpy as np
import pytest

from rotornet_ctrl.augmentation.gains_file import read_gains, write_gains
from rotornet_ctrl.augmentation.loop import (
    AugmentationGains,
    closed_loop_eigenvalues,
    stack_plants,
)
from rotornet_ctrl.augmentation.maps import (
    compliance_map,
    tilt_gain_locus,
    gain_phase_map,
    loop_margins,
    max_growth,
)
from rotornet_ctrl.augmentation.reference_plant import GyroTwoBodyPlant
from rotornet_ctrl.augmentation.tuning import (
    TuningBounds,
    compare_schedule,
    tune,
    tune_schedule,
)
from rotornet_ctrl.errors import ComputationError

PLANT = GyroTwoBodyPlant()
LP = PLANT.loop_plant()
# A set of "flight conditions": aerodynamic stiffness and spin momentum varied.
SET = stack_plants([PLANT.replace(k_a=ka, H=H).loop_plant()
                    for ka in (1000.0, 4000.0) for H in (300.0, 600.0, 1000.0)])
BOUNDS = TuningBounds.around(5.0e4, 100.0, gain_max=3.0)


def test_map_zero_gain_row_is_open_loop():
    m = gain_phase_map(LP, np.linspace(0.0, 1.0, 6), np.radians(np.arange(-180, 180, 30.0)))
    ol, _ = closed_loop_eigenvalues(LP, 0.0, 0.0)
    # at |A| = 0 every phase is the same (hub-locked) open loop
    np.testing.assert_allclose(m.spiral_growth[0], m.spiral_growth[0, 0], atol=1e-12)
    assert m.spiral_growth[0, 0] == pytest.approx(np.max(ol.real), abs=1e-12)


def test_map_spiral_branch_matches_closed_form():
    # regressive whirl = branch 0 of the hub-locked open loop (negative frequency)
    ol, _ = closed_loop_eigenvalues(LP, 0.0, 0.0)
    si = int(np.argmin(ol.imag))
    gains = np.linspace(0.0, 2.0, 21)
    phases = np.radians([0.0, 60.0, 90.0, 135.0])
    m = gain_phase_map(LP, gains, phases, spiral_index=si)
    for i in (5, 20):
        for j, ph in enumerate(phases):
            roots = PLANT.stiff_characteristic_roots(gains[i] * np.exp(1j * ph))
            # continuity from the open loop keeps the regressive root (Im < 0 here
            # over this range: checked by the closed form)
            reg = roots[np.argmin(roots.imag)]
            assert m.spiral_growth[i, j] == pytest.approx(reg.real, abs=1e-9)


def test_map_and_locus_agree():
    phases = np.radians([90.0])
    gains = np.linspace(0.0, 3.0, 31)
    m = gain_phase_map(LP, gains, phases)
    loc = tilt_gain_locus(LP, gains, phases[0])
    np.testing.assert_allclose(m.spiral_growth[:, 0], loc.roots[:, loc.spiral_index].real, atol=1e-12)


def test_margins_are_where_the_map_crosses():
    g, ph = 0.5, math.radians(90.0)
    mg = loop_margins(LP, g, ph)
    # just inside each margin stable, just outside unstable (1e-3 relative steps,
    # larger than the bisection tolerance 1e-4)
    assert max_growth(LP, g / mg.gain_down * 1.001, ph) < 0 < max_growth(LP, g / mg.gain_down * 0.999, ph)
    assert max_growth(LP, g, ph + mg.phase_lead * 0.999) < 0 < max_growth(LP, g, ph + mg.phase_lead * 1.001)
    assert max_growth(LP, g, ph - mg.phase_lag * 0.999) < 0 < max_growth(LP, g, ph - mg.phase_lag * 1.001)
    with pytest.raises(ComputationError, match="unstable"):
        loop_margins(LP, 0.5, math.radians(-90.0))


def test_compliance_map_shape_and_stiff_reference():
    cm = compliance_map(LP, np.geomspace(1e3, 1e6, 4), np.geomspace(10.0, 1e3, 3), 1.0, math.pi / 2)
    assert cm.max_growth.shape == (4, 3)
    assert cm.stiff_max_growth == pytest.approx(float(max_growth(LP, 1.0, math.pi / 2)), abs=1e-12)
    # the stiffest, lightly damped compliance approaches the stiff actuator's slow roots
    assert np.isfinite(cm.spiral_growth).all()


@pytest.mark.parametrize("actuator", ["stiff", "series"])
def test_tune_beats_coarse_map_and_stabilises_every_condition(actuator):
    res = tune(SET, BOUNDS, actuator=actuator, coarse=(6, 12, 4, 4))
    assert res.worst_damping_ratio >= res.coarse_worst_damping_ratio
    assert res.all_stable
    assert np.all(res.growth_rate < 0)
    assert res.worst_damping_ratio == pytest.approx(res.damping_ratio[res.worst_condition])
    assert res.gains.gain <= BOUNDS.gain_max
    if actuator == "series":
        assert BOUNDS.ks_range[0] <= res.gains.ks <= BOUNDS.ks_range[1]
        assert BOUNDS.cs_range[0] <= res.gains.cs <= BOUNDS.cs_range[1]
    assert res.margins is not None and res.margins.gain_up > 1.0


def test_tune_respects_moment_authority():
    b = TuningBounds.around(5.0e4, 100.0, gain_max=3.0, moment_authority=2.0e3)
    res = tune(SET, b, coarse=(5, 8, 4, 4))
    assert res.gains.gain * res.gains.ks <= 2.0e3 * (1 + 1e-9)


class _Cond:
    """A stand-in flight condition carrying a speed (m/s) per plant of SET."""

    def __init__(self, speed):
        self.speed = np.asarray(speed, float)


SPEEDS = np.array([7800.0, 7000.0, 6000.0, 5000.0, 4000.0, 3000.0])


@pytest.mark.parametrize("actuator", ["stiff", "series"])
def test_schedule_is_never_worse_than_the_fixed_set_on_its_samples(actuator):
    fixed = tune(SET, BOUNDS, actuator=actuator, coarse=(5, 12, 3, 3))
    res = tune_schedule(SET, SPEEDS, 3, BOUNDS, variable="speed_m_s", fixed=fixed,
                        actuator=actuator)
    # the start is the fixed set exactly (every node holds it), and every accepted
    # step raises the worst case: exact inequality, no tolerance
    assert res.fixed_score == pytest.approx(fixed.score, abs=1e-12)
    assert res.score >= res.fixed_score
    assert res.damping_ratio.min() >= res.fixed_damping_ratio.min() - 1e-12
    cmp = compare_schedule(SET, _Cond(SPEEDS), res.schedule, fixed.gains)
    np.testing.assert_allclose(cmp.scheduled_damping_ratio, res.damping_ratio, atol=1e-12)
    # interpolation: at a node the node's gains; between, |A| between its neighbours
    s = res.schedule
    assert s.at(float(s.points[0])).gain == pytest.approx(s.gains[0].gain)
    mid = s.at(0.5 * float(s.points[0] + s.points[1]))
    assert min(s.gains[0].gain, s.gains[1].gain) <= mid.gain <= max(s.gains[0].gain,
                                                                      s.gains[1].gain)
    # outside the nodes: "hold" gives the end node's gains, as the file states
    assert s.at(1.0e5).gain == pytest.approx(s.gains[-1].gain)


def test_gains_at_reads_the_schedule_variable():
    from rotornet_ctrl.augmentation.tuning import GainSchedule, gains_at

    g1 = AugmentationGains(1.0, 0.2, 1e5, 1e3)
    g2 = AugmentationGains(2.0, 0.4, 4e5, 4e3)
    s = GainSchedule("speed_m_s", [1000.0, 3000.0], (g1, g2))
    g = gains_at(s, _Cond(2000.0))
    # linear in |A| and phi, log-linear in k_s, c_s: geometric means at the midpoint
    assert g.gain == pytest.approx(1.5) and g.phase == pytest.approx(0.3)
    assert g.ks == pytest.approx(2e5) and g.cs == pytest.approx(2e3)
    assert gains_at(g1, _Cond(2000.0)) is g1
    with pytest.raises(ValueError, match="speed_m_s"):
        GainSchedule("speed_m_s", [1000.0, 3000.0], (g1, g2), outside="error").at(5000.0)
    with pytest.raises(ValueError, match="variable"):
        GainSchedule("time_s", [1.0], (g1,))


def test_eigenvalue_gradient_matches_finite_differences():
    # d lambda = w^H dF v / (w^H v) against central differences of the roots; the
    # roots are matched by nearest neighbour.  Step 1e-5 relative: truncation
    # O(h^2) ~ 1e-10 and roundoff ~ eps |lambda| / h ~ 1e-11 |lambda|, so 1e-5
    # relative to the largest gradient of the set is a loose, failing-if-wrong bound.
    from rotornet_ctrl.augmentation.optimise import eigenvalue_gradients

    for lag in (0.0, 0.05):
        th = np.array([0.7, 0.4, math.log(3e4), math.log(120.0)])
        w, G = eigenvalue_gradients(SET, th[0], th[1], math.exp(th[2]), math.exp(th[3]), lag)
        for j in range(4):
            h = 1e-5 * max(1.0, abs(th[j]))
            tp, tm = th.copy(), th.copy()
            tp[j] += h
            tm[j] -= h
            wp, _ = closed_loop_eigenvalues(SET, tp[0], tp[1], math.exp(tp[2]), math.exp(tp[3]), lag)
            wm, _ = closed_loop_eigenvalues(SET, tm[0], tm[1], math.exp(tm[2]), math.exp(tm[3]), lag)
            for i in range(w.shape[0]):
                ip = [int(np.argmin(abs(wp[i] - z))) for z in w[i]]
                im = [int(np.argmin(abs(wm[i] - z))) for z in w[i]]
                fd = (wp[i][ip] - wm[i][im]) / (2 * h)
                assert np.max(np.abs(fd - G[i, :, j])) <= 1e-5 * np.max(np.abs(G[i, :, j])) + 1e-9
    # stiff actuator: dF from a central difference of the matrix, same formula
    w, G = eigenvalue_gradients(SET, 0.7, 0.4)
    for j, (dg, dp) in enumerate(((1e-6, 0.0), (0.0, 1e-6))):
        wp, _ = closed_loop_eigenvalues(SET, 0.7 + dg, 0.4 + dp)
        wm, _ = closed_loop_eigenvalues(SET, 0.7 - dg, 0.4 - dp)
        for i in range(w.shape[0]):
            ip = [int(np.argmin(abs(wp[i] - z))) for z in w[i]]
            im = [int(np.argmin(abs(wm[i] - z))) for z in w[i]]
            fd = (wp[i][ip] - wm[i][im]) / 2e-6
            assert np.max(np.abs(fd - G[i, :, j])) <= 1e-5 * np.max(np.abs(G[i, :, j])) + 1e-9


def test_minimax_optimiser_finds_the_kink_of_a_max_min():
    # max_x min(x, 2 - x) = 1 at x = 1, a kink where both pieces are active:
    # the LP step lands on it, where a smooth method would oscillate
    from rotornet_ctrl.augmentation.optimise import maximise_min

    def fun(x):
        return np.array([x[0], 2.0 - x[0]]), np.array([[1.0], [-1.0]])

    r = maximise_min(fun, [0.1], [-10.0], [10.0], [1.0])
    assert r["x"][0] == pytest.approx(1.0, abs=1e-9)
    assert r["value"] == pytest.approx(1.0, abs=1e-9)


@pytest.mark.parametrize("gains", [
    AugmentationGains(1.3, math.radians(92.5)),
    AugmentationGains(0.7, math.radians(-30.0), 2.5e4, 75.0, 0.05),
])
def test_gains_file_round_trip_gives_same_closed_loop(tmp_path, gains):
    path = write_gains(tmp_path / "gains.toml", gains, comment="test")
    back = read_gains(path)
    assert back.actuator == gains.actuator
    w1, _ = closed_loop_eigenvalues(LP, gains.gain, gains.phase, gains.ks, gains.cs, gains.gyro_lag)
    w2, _ = closed_loop_eigenvalues(LP, back.gain, back.phase, back.ks, back.cs, back.gyro_lag)
    # degrees <-> radians in the file costs at most a few ulp of the phase
    np.testing.assert_allclose(np.sort_complex(w1), np.sort_complex(w2), rtol=1e-13, atol=1e-13)


@pytest.mark.parametrize("actuator", ["stiff", "series"])
def test_gains_file_with_schedule_round_trip(tmp_path, actuator):
    fixed = tune(SET, BOUNDS, actuator=actuator, coarse=(4, 8, 3, 3))
    res = tune_schedule(SET, SPEEDS, 3, BOUNDS, fixed=fixed, actuator=actuator, maxiter=40)
    path = write_gains(tmp_path / "g.toml", fixed.gains, schedule=res.schedule)
    back = read_gains(path)
    np.testing.assert_array_equal(back.points, res.schedule.points)
    assert back.variable == "speed_m_s" and back.outside == "hold"
    assert back.fixed.gain == fixed.gains.gain
    for a, b in zip(back.gains, res.schedule.gains, strict=True):
        assert a.gain == b.gain and a.ks == b.ks and a.cs == b.cs
        assert a.phase == pytest.approx(b.phase, abs=1e-15)
    # the same closed loop at every sample from the file as from the tuner
    cmp1 = compare_schedule(SET, _Cond(SPEEDS), res.schedule, fixed.gains)
    cmp2 = compare_schedule(SET, _Cond(SPEEDS), back, back.fixed)
    np.testing.assert_allclose(cmp1.scheduled_damping_ratio, cmp2.scheduled_damping_ratio,
                               rtol=1e-12, atol=1e-14)


_FIX = "[augmentation]\nactuator = \"stiff\"\ngain = 1.0\nphase_deg = 90.0\n"


@pytest.mark.parametrize("table, word", [
    ("variable = \"time_s\"\npoints = [1.0]\ngain = [1.0]\nphase_deg = [0.0]\n", "variable"),
    ("variable = \"speed_m_s\"\npoints = [1.0, 2.0]\ngain = [1.0]\nphase_deg = [0.0, 0.0]\n",
     "schedule.gain"),
    ("variable = \"speed_m_s\"\npoints = [2.0, 1.0]\ngain = [1.0, 1.0]\nphase_deg = [0.0, 0.0]\n",
     "increase"),
    ("variable = \"speed_m_s\"\npoints = [1.0]\ngain = [\"x\"]\nphase_deg = [0.0]\n",
     "schedule.gain"),
    ("variable = \"speed_m_s\"\npoints = [1.0]\ngain = [-1.0]\nphase_deg = [0.0]\n", "node 0"),
    ("variable = \"speed_m_s\"\npoints = [1.0]\ngain = [1.0]\n", "phase_deg"),
    ("variable = \"speed_m_s\"\npoints = [1.0]\ngain = [1.0]\nphase_deg = [0.0]\nfoo = 1\n",
     "foo"),
    ("variable = \"speed_m_s\"\noutside = \"wrap\"\npoints = [1.0]\ngain = [1.0]\n"
     "phase_deg = [0.0]\n", "outside"),
    ("variable = \"speed_m_s\"\npoints = []\ngain = []\nphase_deg = []\n", "points"),
])
def test_bad_schedule_table_is_one_line_error(tmp_path, table, word):
    p = tmp_path / "bad.toml"
    p.write_text(_FIX + "[schedule]\n" + table)
    with pytest.raises(ValueError, match=word) as exc:
        read_gains(p)
    assert "\n" not in str(exc.value)


@pytest.mark.parametrize("text, word", [
    ("[augmentation]\nactuator = \"stiff\"\ngain = 1.0\n", "phase_deg"),
    ("[augmentation]\nactuator = \"wobbly\"\ngain = 1.0\nphase_deg = 90.0\n", "wobbly"),
    ("[augmentation]\nactuator = \"stiff\"\ngain = -1.0\nphase_deg = 90.0\n", "gain"),
    ("[augmentation]\nactuator = \"stiff\"\ngain = 1.0\nphase_deg = 90.0\nfoo = 1\n", "foo"),
    ("[augmentation]\nactuator = \"series\"\ngain = 1.0\nphase_deg = 90.0\n", "ks_N_m_per_rad"),
    ("[augmentation]\nactuator = \"stiff\"\ngain = \"big\"\nphase_deg = 90.0\n", "gain"),
    ("[augmentation\n", "TOML"),
    ("[other]\nx = 1\n", "other"),
])
def test_bad_gains_file(tmp_path, text, word):
    p = tmp_path / "bad.toml"
    p.write_text(text)
    with pytest.raises(ValueError, match=word):
        read_gains(p)


def test_bad_tuning_input():
    with pytest.raises(ValueError, match="gain_max"):
        TuningBounds(-1.0, (1.0, 2.0), (1.0, 2.0))
    with pytest.raises(ValueError, match="ks_range"):
        TuningBounds(1.0, (2.0, 1.0), (1.0, 2.0))
    with pytest.raises(ValueError, match="actuator"):
        tune(SET, BOUNDS, actuator="hydraulic")
    with pytest.raises(ValueError, match="objective"):
        tune(SET, BOUNDS, objective="speed")
    with pytest.raises(ValueError, match="gains"):
        gain_phase_map(LP, [1.0, 0.5], [0.0, 1.0])
    with pytest.raises(ValueError, match="does not exist"):
        read_gains("/nonexistent/gains.toml")


def test_findings_on_the_closed_form_plant():
    from rotornet_ctrl.augmentation.findings import measure_findings

    ol, _ = closed_loop_eigenvalues(LP, 0.0, 0.0)
    si = int(np.argmin(ol.imag))  # the regressive whirl
    f = measure_findings(LP, np.linspace(0.0, 0.1, 101), np.radians(np.arange(-180.0, 180.0, 5.0)),
                         np.geomspace(1e3, 1e6, 4), np.geomspace(1.0, 1e3, 3), spiral_index=si)
    # closed form: best phase +90 deg; least gain ~ -c_a/H = 0.0125 (0.011 with inertia,
    # see test_phase_90_stabilises_the_regressive_whirl); -90 deg never stabilises
    assert math.degrees(f.best_phase) == pytest.approx(90.0, abs=5.0)
    assert f.least_stabilising_gain == pytest.approx(0.011, abs=0.0015)
    assert f.stabilising_gain_at_90 == f.least_stabilising_gain
    assert f.stabilising_gain_at_minus_90 is None
    assert f.open_loop_spiral == pytest.approx(ol[si])


@pytest.mark.parametrize("ks, cs, gain, phase_deg, lag", [
    (5e4, 500.0, 0.5, 90.0, 0.0), (5e4, 500.0, 0.5, 90.0, 0.05), (1e5, 2000.0, 1.0, 60.0, 0.0)])
def test_margins_two_ways(ks, cs, gain, phase_deg, lag):
    # on the (|A|, phi) axes by bisection on the roots, and from the loop transfer
    # A G(i omega) broken at the actuator (crossovers of |A G| = 1 and arg A G = 0)
    from rotornet_ctrl.augmentation.maps import frequency_margins

    ph = math.radians(phase_deg)
    m1 = loop_margins(LP, gain, ph, ks, cs, lag)
    m2 = frequency_margins(LP, AugmentationGains(gain, ph, ks, cs, lag))
    # 1e-3: the bisection stops at 1e-4 (relative / rad); brentq is exact to 1e-12
    for a, b in ((m1.gain_up, m2.gain_up), (m1.gain_down, m2.gain_down)):
        assert a == b or a == pytest.approx(b, rel=1e-3)
    assert m1.phase_lead == pytest.approx(m2.phase_lead, abs=1e-3)
    assert m1.phase_lag == pytest.approx(m2.phase_lag, abs=1e-3)
