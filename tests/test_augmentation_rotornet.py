"""The augmentation loop on the 8-DOF Rotornet model (rotornet_ctrl.dynamics).

Checks that do not depend on what the model predicts: the zero-gain loop is the
model's own open loop; the hub-locked (stiff, zero gain) loop is the model's own
``hub_locked`` reduction; the complex numpy loop and the python-control real loop
agree; the gains file reproduces the loop; tuning beats its coarse start.  What the
model predicts for the report's three findings is measured in
``test_augmentation_findings.py``.
"""

import math
import warnings

import numpy as np
import pytest

from rotornet_ctrl import dynamics
from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.augmentation.gains_file import read_gains, write_gains
from rotornet_ctrl.augmentation.loop import (
    AugmentationGains,
    closed_loop_eigenvalues,
    closed_loop_system,
)
from rotornet_ctrl.augmentation.tuning import tune
from rotornet_ctrl.stability.modes import first_order_form
from rotornet_ctrl.stability import verdict as vd

COND = dynamics.FlightCondition.report_default()
LP = ap.loop_plant(COND, net_model="rigid")


def _match(a, b):
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape, (a.shape, b.shape)
    return max(np.min(np.abs(b - x)) for x in a)


def _drop_zeros(w, n):
    """Drop the n roots nearest zero (the ignorable lateral position)."""
    w = np.asarray(w)
    return w[np.argsort(np.abs(w))][n:]


def test_zero_gain_with_own_restraint_is_the_models_open_loop():
    w, _ = closed_loop_eigenvalues(LP, 0.0, 0.3, ks=float(COND.hub_stiffness),
                                   cs=float(COND.hub_damping))
    ref = _drop_zeros(dynamics.complex_form(COND).eigenvalues(), 1)
    scale = np.max(np.abs(ref))
    # 1e-9 relative: the same matrix up to adding and removing the hub restraint
    assert _match(w, ref) < 1e-9 * scale
    real = _drop_zeros(dynamics.state_space(COND).poles(), 2)
    assert _match(np.concatenate([w, w.conj()]), real) < 1e-8 * scale


def test_hub_restraint_is_split_off_exactly():
    other = ap.loop_plant(COND.replace(hub_stiffness=7.0e5, hub_damping=3.0e4), net_model="rigid")
    # F0 carries no hub spring or damper, so it must not depend on them (1e-9 of the
    # largest entry: the two complex forms are separate M^-1 solves)
    np.testing.assert_allclose(other.F0, LP.F0, rtol=0, atol=1e-9 * np.abs(LP.F0).max())
    np.testing.assert_allclose(other.b, LP.b, rtol=1e-12)


def test_stiff_zero_gain_is_the_models_hub_locked_reduction():
    lm = dynamics.hub_locked(dynamics.matrices(COND))
    A = first_order_form(lm.M, lm.D, lm.K, lm.G, lm.Kc)
    ref = _drop_zeros(np.linalg.eigvals(A), 2)
    w, _ = closed_loop_eigenvalues(LP, 0.0, 0.0)
    scale = np.max(np.abs(ref))
    assert _match(np.concatenate([w, w.conj()]), ref) < 1e-8 * scale


@pytest.mark.parametrize("series, lag", [(False, 0.0), (False, 0.05), (True, 0.0), (True, 0.05)])
def test_python_control_loop_agrees_with_complex_numpy(series, lag):
    ks, cs = (3.0e5, 4.0e3) if series else (None, None)
    g = AugmentationGains(0.4, math.radians(80.0), ks, cs, lag)
    cond = COND.replace(hub_stiffness=ks, hub_damping=cs) if series else COND
    ss, spec = ap.real_loop(cond, net_model="rigid")
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # complex data must never reach python-control
        cl = closed_loop_system(ss, spec, g)
    w, _ = closed_loop_eigenvalues(LP, g.gain, g.phase, ks, cs, lag)
    real = _drop_zeros(cl.poles(), 2)
    assert _match(np.concatenate([w, w.conj()]), real) < 1e-8 * np.max(np.abs(real))


@pytest.mark.parametrize("gains", [AugmentationGains(0.8, math.radians(95.0)),
                                   AugmentationGains(0.3, math.radians(-40.0), 2.0e5, 1.5e3, 0.02)])
def test_gains_file_round_trip_gives_the_same_closed_loop(tmp_path, gains):
    back = read_gains(write_gains(tmp_path / "gains.toml", gains))
    cond = COND if gains.ks is None else COND.replace(hub_stiffness=gains.ks, hub_damping=gains.cs)
    ss, spec = ap.real_loop(cond, net_model="rigid")
    p1 = np.sort_complex(closed_loop_system(ss, spec, gains).poles())
    p2 = np.sort_complex(closed_loop_system(ss, spec, back).poles())
    # the file stores degrees: a few ulp of phase, far below 1e-10 relative in the poles
    np.testing.assert_allclose(p1, p2, rtol=1e-10, atol=1e-10)


@pytest.fixture(scope="module")
def trajectory_set():
    return ap.condition_set("cr247-fig17", n_points=6, net_model="rigid")


def test_condition_set_spans_the_critical_phase(trajectory_set):
    from rotornet_ctrl.entry import load_case, simulate

    res = simulate(load_case("cr247-fig17"))
    d = [x["trajectory_deceleration_g"] for x in trajectory_set.details]
    assert d[0] >= 1.0 - 1e-9
    assert trajectory_set.points[0] < res.max_temperature.t < res.max_deceleration.t < trajectory_set.points[-1]
    assert trajectory_set.plant.batch_shape == (len(d),)


def test_tune_on_the_trajectory_beats_the_coarse_grid(trajectory_set):
    b = ap.default_bounds(trajectory_set.condition)
    res = tune(trajectory_set.plant, b, actuator="series", coarse=(5, 8, 4, 4), maxiter=150)
    assert res.worst_damping_ratio >= res.coarse_worst_damping_ratio
    assert res.worst_damping_ratio == pytest.approx(float(np.min(res.damping_ratio)))
    assert 0 <= res.worst_condition < len(res.damping_ratio)


def test_tune_over_the_mild_conditions_stabilises_every_one_flap_only():
    # Flap-only net tilt with the cg 0.95 m aft (the earlier model): without the violent
    # divergence (which no bounded gain removes there), the tuned loop makes every
    # condition of the set stable.  At 1.0 m the set is at the edge: its conditions sit
    # on the trajectory's history rows, and rows 0.3 s apart (the integrator landing on
    # the atmosphere's layers or not) give a best of +0.0079 or -0.0012; at 0.95 m the
    # answer is +0.0097 or +0.0069 and the coarse grid's is negative in both.
    cset = ap.condition_set("cr247-fig17", n_points=12, net_tilt="flap",
                            cg_height=0.95, net_model="rigid").mild_only()
    assert len(cset.points) >= 4
    res = tune(cset.plant, ap.default_bounds(cset.condition), actuator="series")
    assert res.all_stable
    assert res.worst_damping_ratio > 0
    assert res.worst_damping_ratio >= res.coarse_worst_damping_ratio
    assert res.margins is not None and res.margins.gain_up > 1 and res.margins.phase_lead > 0


def test_tune_stabilises_every_condition_rigid_tilt_cg_inside_the_boundary():
    # Rigid net tilt (default) with the cg 0.3 m aft: below the Fig 37 critical height
    # over the whole entry (0.83 m at 30 deg coning for b/R = 0.15, derivations/
    # README.md; 0.43 m even at the former b/R = 0.075), so the open loop
    # has only the slow whirls to fix.  The test: the tuned design is at least
    # as good as the coarse map's best point and every condition of the set is stable.
    cset = ap.condition_set("cr247-fig17", n_points=12, cg_height=0.3, net_model="rigid")
    assert cset.condition.net_tilt == "rigid"
    res = tune(cset.plant, ap.default_bounds(cset.condition), actuator="series")
    assert res.worst_damping_ratio >= res.coarse_worst_damping_ratio
    assert res.all_stable
    assert res.worst_damping_ratio > 0
    assert res.margins is not None and res.margins.gain_up > 1 and res.margins.phase_lead > 0


def test_tune_over_the_full_window_rigid_tilt():
    # Rigid net tilt (default: b/R = 0.15, cg 0.9 m aft, h/R scaled to the case), full
    # window (12 samples): the open loop diverges violently at the two 31-32 deg samples
    # (past the Fig 37 boundary: +3.07 and +4.17 1/s) and is mildly unstable through
    # the spiral at seven more (up to +0.066 1/s at 4.33 deg).  What the model gives:
    # the tuned series design (|A| = 1.71 at -3.9 deg, k_s = 7.2e5 N m/rad,
    # c_s = 1.75e4 N m s/rad) stabilises every condition, the violent divergence
    # included: worst damping ratio +0.011, largest growth -0.00028 1/s (at 0.77 deg).
    # (At b/R = 0.075 and 0.5 m the best design found left the worst case near neutral,
    # +0.003 1/s: the wider hub ring is what makes the whole window stabilisable.)
    # Independent of the tuner's own bookkeeping: the verdict of the closed-loop roots
    # recomputed at the tuned gains says stable at every condition.
    cset = ap.condition_set("cr247-fig17", n_points=12, net_model="rigid")
    assert cset.condition.net_tilt == "rigid"
    w0, _ = closed_loop_eigenvalues(cset.plant, 0.0, 0.0, float(COND.hub_stiffness),
                                    float(COND.hub_damping))
    assert w0.real.max() > 1.0
    res = tune(cset.plant, ap.default_bounds(cset.condition), actuator="series")
    assert res.worst_damping_ratio >= res.coarse_worst_damping_ratio
    g = res.gains
    w, _ = closed_loop_eigenvalues(cset.plant, g.gain, g.phase, g.ks, g.cs)
    assert np.all(vd.max_growth_rate(w) < 0)
    assert res.all_stable and np.max(res.growth_rate) < 0
    assert res.worst_damping_ratio > 0


def test_closed_loop_modes_names_and_zero_gain():
    res = ap.closed_loop_modes(COND, AugmentationGains(0.0, 0.0, float(COND.hub_stiffness),
                                                       float(COND.hub_damping)), net_model="rigid")
    ref = {m.name: m.eigenvalue for m in ap.rn_modes(COND, net_model="rigid")}
    for m in res.modes:
        # zero gain with the model's own hub restraint: every root is its named mode
        assert abs(m.eigenvalue - ref[m.name]) < 1e-8 * max(1.0, abs(ref[m.name]))


def test_margins_two_ways_on_the_model():
    from rotornet_ctrl.augmentation.maps import frequency_margins, loop_margins

    from rotornet_ctrl import flight_cases

    c, _ = flight_cases.case_condition("cr247-fig17", at="spiral", net_model="rigid")
    p = ap.loop_plant(c, net_model="rigid")
    # the Fig 39 relief design under rigid net tilt at the spiral point (b/R = 0.15,
    # 0.9 m; tests/test_augmentation_findings.py: relief gain 0.059, k_s 2.39e5,
    # c_s 2.95e3) at -90 deg: stable (-0.078 1/s, by the verdict), so margins exist
    # (gain up 1.12, down 3.99, phase lead 1.35 rad, lag 1.20 rad measured)
    g = AugmentationGains(0.059, math.radians(-90.0), 2.39e5, 2.95e3)
    w, _ = closed_loop_eigenvalues(p, g.gain, g.phase, g.ks, g.cs)
    assert vd.max_growth_rate(w) < 0
    m1 = loop_margins(p, g.gain, g.phase, g.ks, g.cs)
    m2 = frequency_margins(p, g)
    # 1e-3: bisection tolerance 1e-4 (relative / rad) in loop_margins
    assert m1.phase_lead == pytest.approx(m2.phase_lead, abs=1e-3)
    assert m1.phase_lag == pytest.approx(m2.phase_lag, abs=1e-3)
    assert m1.gain_down == pytest.approx(m2.gain_down, rel=1e-3)
    if math.isfinite(m1.gain_up):
        assert m1.gain_up == pytest.approx(m2.gain_up, rel=1e-3)
    else:  # loop_margins searches factors up to 100 only
        assert m2.gain_up > 100


def test_augmented_state_space_from_a_gains_file(tmp_path):
    g = AugmentationGains(0.039, math.radians(-86.0), 6.3e5, 9.3e3)
    sys = ap.augmented_state_space(COND, read_gains(write_gains(tmp_path / "g.toml", g)),
                                   net_model="rigid")
    w, _ = closed_loop_eigenvalues(LP, g.gain, g.phase, g.ks, g.cs)
    real = _drop_zeros(sys.poles(), 2)
    assert _match(np.concatenate([w, w.conj()]), real) < 1e-8 * np.max(np.abs(real))
    assert "alpha_x" in sys.state_labels and sys.input_labels == ["d_1", "d_2"]


def test_stiff_actuator_is_the_stiff_spring_limit_on_the_model():
    # Independent of the constrained reduction: a series spring k_s -> infinity (damper
    # in proportion) holds the hub to the command; the roots that stay finite converge
    # to the stiff actuator's, the error falling like 1/k_s.
    gain, phase = 0.03, math.radians(-90.0)
    stiff, _ = closed_loop_eigenvalues(LP, gain, phase)
    errs = []
    for ks in (1e9, 1e10, 1e11):
        w, _ = closed_loop_eigenvalues(LP, gain, phase, ks=ks, cs=ks * 1e-3)
        slow = w[np.argsort(np.abs(w))][: len(stiff)]
        errs.append(_match(stiff, slow))
    assert errs[0] > errs[1] > errs[2]
    assert errs[2] < 1e-3 * np.max(np.abs(stiff))


def test_gyro_lag_root_is_named():
    res = ap.closed_loop_modes(COND, AugmentationGains(0.0, 0.0, gyro_lag=0.05), net_model="rigid")
    lag = [m for m in res.modes if m.name == "gyro lag"]
    assert len(lag) == 1
    # at zero gain the lag state feeds nothing back: its root is exactly -1/tau
    assert lag[0].eigenvalue == pytest.approx(-20.0, abs=1e-9)
    assert len({m.name for m in res.modes}) == len(res.modes)
