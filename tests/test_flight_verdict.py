"""The flown nonlinear loop against the linear verdicts in frozen-time windows of the entry.

* Without augmentation the least stable whirl (the spiral) grows at the linear model's
  rate within 10 % (the issue's tolerance).
* With the gains of the gains file (``read_gains``: fixed set or schedule), the dense
  check's verdict holds in flight: a condition it calls stable stays bounded (and
  decays), one it calls unstable grows, at a rate near the linear one.

The conditions are the dense check's own (``augmentation.plant.condition_set`` of
``cr247-fig17``), each frozen (``FlightPath.frozen_at``).  The flight's actuator is
made the linear loop's: the servo the design states (``servo_lag``, the same model in
the linear loop; 0.1 ms for a design without one), stroke and rate limits far beyond
what the windows command.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.augmentation.gains_file import read_gains
from rotornet_ctrl.augmentation.loop import AugmentationGains
from rotornet_ctrl.augmentation.verification import dense_check, window_set
from rotornet_ctrl.dynamics import first_order
from rotornet_ctrl.flight import (
    CYCLIC_STATES,
    ActuatorLimits,
    Disturbance,
    FlightPath,
    NonlinearModel,
    Vehicle,
    fly,
    loop_jacobian,
)

CASE = "cr247-fig17"
GAINS = Path(__file__).resolve().parents[1] / "reports" / "augmentation_gains.toml"
N_POINTS = 6
# the nominal cg of the report vehicle and one past its divergence boundary (1.055 m),
# where the dense check finds conditions the design does not hold
CG_HEIGHTS = (0.9, 1.3)
# the earlier gains file's fixed set, tuned with an ideal servo (servo_lag 0)
IDEAL = AugmentationGains(3.0, math.radians(-3.42660934824519), 896297.0828829692,
                          20968.076151037258)


def _linear_loop(gains):
    """The linear loop's actuator: the design's servo, limits beyond reach."""
    return ActuatorLimits(stroke=math.radians(45.0), rate=20.0,
                          time_constant=gains.servo_lag if gains.servo_lag > 0 else 1e-4)


def _log_slope(t, tilt, start):
    """Least-squares slope of log(tilt) over t >= start (1/s)."""
    k = t >= start
    return float(np.polyfit(t[k], np.log(tilt[k]), 1)[0])


def test_open_loop_spiral_grows_at_the_linear_rate():
    """Started on the least stable whirl's eigenvector (0.5 deg of payload tilt) at the
    window condition where that whirl grows fastest, the nonlinear model's payload
    tilt grows at the linear model's Re(lambda) within 10 % over 12 s (about one
    e-fold)."""
    cs = ap.condition_set(CASE, n_points=N_POINTS, cg_height=CG_HEIGHTS[0], net_model="rigid")
    best = None
    for i in range(N_POINTS):
        c = cs.condition.take(i)
        A, _, _ = first_order(c)
        ev, vec = np.linalg.eig(A)
        osc = np.flatnonzero(np.abs(ev.imag) > 1e-3)
        k = osc[np.argmax(ev.real[osc])]
        # a whirl, not a divergence: the largest real part overall is this one's
        if ev.real[k] >= ev.real.max() - 1e-9 and (best is None or ev.real[k] > best[1].real):
            best = (c, ev[k], vec[:, k])
    cond, lam, vec = best
    assert lam.real > 0.02    # a spiral fast enough to measure in a short window
    amp = math.radians(0.5) / abs(vec[1])
    model = NonlinearModel(Vehicle.from_condition(cond))
    x0 = model.steady_state(float(cond.coning), float(cond.spin_rate))
    x0[list(CYCLIC_STATES)] += amp * np.real(vec)
    T = 12.0
    res = fly(cond, FlightPath.frozen_at(cond), None, t_end=T, initial_state=x0,
              output_rate=10.0, k_spin=0.0)
    slope = _log_slope(res.t, res.payload_tilt, 0.0)
    assert abs(slope - lam.real) <= 0.1 * abs(lam.real), (slope, lam.real)


@pytest.fixture(scope="module")
def verdicts():
    gains = read_gains(GAINS)
    dc = dense_check(gains, CASE, N_POINTS, cg_heights=CG_HEIGHTS, margins=False,
                     net_model="rigid")
    # the dense check's own conditions (its window times, interpolated between samples)
    sets = [window_set(CASE, dc.t_s, h, net_model="rigid") for h in CG_HEIGHTS]
    return gains, dc, sets


def test_flown_loop_linearised_is_the_dense_check(verdicts):
    """The flown loop (model, gyro, servo, series actuator) linearised by the complex step at
    every dense-check condition has the dense check's largest real part: within 1e-5 1/s +
    1 %, both with the design's own servo (one model; a design without a servo_lag is
    flown with 0.1 ms, whose lag was 0.4 % on the fast pair; with the design's servo
    the difference is rounding).  The two models are built independently (numeric
    nonlinear model vs the generated 8-DOF matrices and augmentation.loop's
    closed-loop assembly)."""
    gains, dc, sets = verdicts
    lim = _linear_loop(gains)
    for a in range(len(CG_HEIGHTS)):
        for i in range(N_POINTS):
            ev = np.linalg.eigvals(loop_jacobian(sets[a].condition.take(i), gains, limits=lim))
            ev = ev[np.abs(ev) > 1e-7]          # the translations' zero roots
            ref = float(dc.growth_rate[a, i])
            assert abs(ev.real.max() - ref) <= 1e-5 + 0.01 * abs(ref), (a, i, ev.real.max(), ref)
            assert (ev.real.max() < 0) == bool(dc.stable[a, i])


def test_default_servo_lag_destabilises_the_design(verdicts):
    """fly's default 20 ms servo (an assumption, not CR-247's) puts a fast pair in the right
    half plane at the dense check's first condition for the design tuned with an ideal
    servo (the earlier gains file's fixed set, |A| 3, phase -3.43 deg, k_s 8.96e5 N m/rad,
    c_s 2.10e4 N m s/rad: observed +5.6 1/s at 40 rad/s, cg 0.9 m), where a 1 ms servo
    leaves it stable: why a design must be tuned with the servo it flies."""
    _, _, sets = verdicts
    ideal = IDEAL
    cond = sets[0].condition.take(0)
    for tau, unstable in ((1e-3, False), (0.02, True)):
        lim = ActuatorLimits(stroke=math.radians(45.0), rate=20.0, time_constant=tau)
        ev = np.linalg.eigvals(loop_jacobian(cond, ideal, limits=lim))
        ev = ev[np.abs(ev) > 1e-7]
        assert (ev.real.max() > 1.0) == unstable, (tau, ev.real.max())
        assert (ev.real.max() < 0) != unstable


def _fly_window(gains, cond, t_end, tilt):
    dist = Disturbance(tilt=tilt, tilt_rate=0.2 * tilt)
    return fly(cond, FlightPath.frozen_at(cond), gains, limits=_linear_loop(gains),
               disturbance=dist,
               t_end=t_end, output_rate=20.0, k_spin=0.0)


def test_stable_verdict_stays_bounded_in_flight(verdicts):
    """The dense check's most stable condition, flown with its gains from a 1 deg start:
    the payload tilt decays (log-slope over the last half < 0) and never exceeds the
    start by more than the first nutation swing (1.5x)."""
    gains, dc, sets = verdicts
    gr = np.where(dc.stable, dc.growth_rate, np.inf)
    a, i = np.unravel_index(np.argmin(gr), gr.shape)
    assert dc.stable[a, i] and dc.growth_rate[a, i] < -0.01
    cond = sets[a].condition.take(int(i))
    tilt0 = math.radians(1.0)
    res = _fly_window(gains, cond, 8.0, tilt0)
    assert res.termination == "end time"
    assert res.payload_tilt.max() < 1.5 * tilt0
    assert _log_slope(res.t, res.payload_tilt, 4.0) < 0.0
    assert res.payload_tilt[-1] < tilt0


def test_unstable_verdict_grows_in_flight(verdicts):
    """The dense check's fastest-growing condition, flown with its gains from a 0.05 deg
    start: the payload tilt grows, at the linear growth rate within 15 % over the
    second half of a window of four e-folds.  The design is the earlier ideal-servo
    fixed set (IDEAL; flown with a 0.1 ms servo), whose fast pair grows at cg 1.3 m
    (+2.27 1/s at t = 69.4 s, flown 2.40 at 1 ms: 5.7 %); the gains file's design
    (tuned with its servo) has only a slow path-root divergence there (+0.019 1/s,
    a 200 s window its start barely excites)."""
    _, _, sets = verdicts
    dc = dense_check(IDEAL, CASE, N_POINTS, cg_heights=CG_HEIGHTS, margins=False,
                     net_model="rigid")
    gr = np.where(dc.stable, -np.inf, dc.growth_rate)
    a, i = np.unravel_index(np.argmax(gr), gr.shape)
    assert not dc.stable[a, i] and dc.growth_rate[a, i] > 1.0
    rate = float(dc.growth_rate[a, i])
    cond = sets[a].condition.take(int(i))
    tilt0 = math.radians(0.05)
    T = 4.0 / rate
    res = _fly_window(IDEAL, cond, T, tilt0)
    assert res.payload_tilt[-1] > 10 * tilt0
    slope = _log_slope(res.t, res.payload_tilt, 0.5 * T)
    assert abs(slope - rate) <= 0.15 * rate, (slope, rate)


@pytest.mark.slow
def test_full_entry_bounded_with_the_gains_and_divergent_without():
    """The whole cr247-fig17 entry from 1 g at the nominal cg, trajectory integrated with
    the flight, 2 deg / 0.5 deg/s start: with the gains file's design (which the dense
    check, 24 conditions, finds stable at every condition of the window) and fly's
    default actuator (the design's own servo, 5 deg stroke, 20 deg/s rate limit), the
    tilt stays within its start and ends below a tenth of it (observed 0.0106 deg, the
    rate limit active 0.05 s at the start) at the entry's end speed; open loop (which the linear model
    finds unstable near the coning peak) the attitude diverges (observed at t = 60.6 s).
    About 15 s of CPU: marked slow."""
    from rotornet_ctrl.cli.cmd_fly import flight_setup

    gains = read_gains(GAINS)
    dc = dense_check(gains, CASE, 24, cg_heights=(CG_HEIGHTS[0],), margins=False,
                     net_model="rigid")
    assert dc.all_stable
    cond, path = flight_setup(CASE, cg_height=CG_HEIGHTS[0])
    dist = Disturbance(tilt=math.radians(2.0), tilt_rate=math.radians(0.5))
    closed = fly(cond, path, gains, disturbance=dist, output_rate=5.0)
    assert closed.termination.startswith("end speed reached")
    assert closed.payload_tilt.max() <= dist.tilt * (1 + 1e-9)
    assert closed.payload_tilt[-1] < 0.1 * dist.tilt
    open_ = fly(cond, path, None, disturbance=dist, output_rate=5.0)
    assert open_.termination.startswith("diverged")
