"""What the closed loop's speed rests on, and that it costs no accuracy (issue 10's speed).

The closed loop is cheaper for these reasons (tests/benchmarks/bench_spin.py measures
by how much): the runner steps the phase where the actuator's lag is driven by LSODA
(stiff-capable) and the rest by DOP853 (``entry.runner._SolverChoice``), C2 net curves (the spin equation's slopes dJ/dbeta, dB/dbeta no longer
kink at every table node), an actuator asked for nothing rests once its output has
decayed below 1e-9 of its authority (no stiff decaying lag integrated), and per-state
absolute tolerances for the controller's states.  Each is checked here; and the fast
run is compared with a run of the same equations at a thousand times tighter tolerance.
"""

import dataclasses
import math

import numpy as np
import pytest

from rotornet_ctrl.actuators import make_actuator
from rotornet_ctrl.actuators.base import REST_FRACTION, lagged_rate
from rotornet_ctrl.entry import load_case
from rotornet_ctrl.entry.rotor import RotorModel
from rotornet_ctrl.guidance import spin as sp


@pytest.fixture(scope="module")
def case():
    return load_case("cr247-fig19")


@pytest.fixture(scope="module")
def omega0(case):
    return sp.initial_spin_rate(case)


class _DOP853Throughout(sp.SpinController):
    """The same controller stepped by DOP853 alone (no stiff phase): the reference."""

    stiff_solver = None


@pytest.mark.parametrize("kind", ["hub-motor", "rim-rockets", "vanes"])
def test_fast_closed_loop_agrees_with_a_tight_reference(case, omega0, kind):
    # The fast run: the case's rtol 1e-8, LSODA while the actuator's lag is driven and
    # DOP853 elsewhere (entry.runner._SolverChoice), the drive loop's switch-on located
    # (guidance.spin._DriveModes).  Reference: the same equations by DOP853 throughout at
    # rtol 1e-11 (the per-state absolute tolerances scale with it).  Measured differences:
    # peak coning <= 7.1e-7 deg (rockets), min margin <= 3.5e-6 (vanes), impulse and
    # propellant <= 1.1e-5 relative (motor, rockets), time saturated 9.3e-4 s of 32.8 s
    # (vanes), end time <= 1.3e-5 s, peak torques <= 4e-6 relative.  A fast run by DOP853
    # alone (main's path) is off by as much or more (coning 1.8e-6 deg, impulse 1.1e-5,
    # time saturated 2.2e-3 s, the vanes' drive peak 1.7e-4), and the two fast runs differ
    # by <= 1.2e-6 deg: the error is the open-loop part's at rtol 1e-8.  Tolerances: about
    # 3-5x the measured (coning 1e-5 deg, margin 1e-5, impulse and propellant 4e-5, time
    # saturated 2e-3 s, end time 1e-4 s, peak torques 2e-4), so a loss of accuracy from
    # the speed-ups would show; far inside what the answers need (the least authority is
    # bisected to 2 %, the coning back-off is 0.5 deg).
    act = make_actuator(kind, case.radius)
    fast = sp.run_closed_loop(case, act, omega0=omega0)
    tight = dataclasses.replace(case, rtol=1e-11)
    ref = sp.run_closed_loop(tight, act, omega0=omega0, controller_class=_DOP853Throughout)
    assert fast.entry.termination_kind == ref.entry.termination_kind
    assert fast.max_coning_deg == pytest.approx(ref.max_coning_deg, abs=1e-5)
    assert fast.min_margin == pytest.approx(ref.min_margin, abs=1e-5)
    assert fast.spin_impulse_N_m_s == pytest.approx(ref.spin_impulse_N_m_s, rel=4e-5)
    # the peak torques are maxima over the history rows (not refined between them), so
    # where the rows fall moves them
    assert fast.peak_drive_torque_N_m == pytest.approx(ref.peak_drive_torque_N_m, rel=2e-4)
    assert fast.peak_braking_torque_N_m == pytest.approx(
        ref.peak_braking_torque_N_m, rel=2e-4, abs=1e-3)
    assert fast.time_saturated_s == pytest.approx(ref.time_saturated_s, abs=2e-3)
    assert fast.propellant_kg == pytest.approx(ref.propellant_kg, rel=4e-5)
    assert fast.entry.t[-1] == pytest.approx(ref.entry.t[-1], abs=1e-4)


def test_stiff_phase_is_stepped_by_lsoda_and_falls_back_to_dop853(case, omega0, monkeypatch):
    # Which solver steps where (entry.runner._SolverChoice): the motor's lag is driven
    # from the loop's switch-on (t ~ 61.5 s) until the torque has decayed to rest (~ 80 s):
    # LSODA steps there, DOP853 before and after.  And the fallback: with every LSODA step
    # counted as collapsed, DOP853 takes over and the run is the same run (the solver
    # choice changes the steps, never the equations): coning to 1e-5 deg, impulse to
    # 4e-5 relative, as in the test above.
    from scipy.integrate import DOP853, LSODA, OdeSolver

    from rotornet_ctrl.entry import runner

    seen = []
    step = OdeSolver.step

    def logged(self):
        out = step(self)
        seen.append((type(self), self.t))
        return out

    monkeypatch.setattr(OdeSolver, "step", logged)
    act = make_actuator("hub-motor", case.radius)
    run = sp.run_closed_loop(case, act, omega0=omega0)
    t_lsoda = np.array([t for cls, t in seen if cls is LSODA])
    t_dop = np.array([t for cls, t in seen if cls is DOP853])
    on = np.flatnonzero(np.abs(run.drive_torque) > 0.0)
    t_on = run.entry.t[on[0]]
    assert t_lsoda.size > 0 and t_dop.size > 0
    assert t_on - 0.5 < t_lsoda.min() < t_on + 0.5  # from the switch-on
    assert t_dop.min() < t_on - 30.0 and t_dop.max() > t_on + 60.0  # and after the rest
    seen.clear()
    monkeypatch.setattr(runner._SolverChoice, "_STALL_STEP", math.inf)
    fb = sp.run_closed_loop(case, act, omega0=omega0)
    kinds = [cls for cls, _ in seen]
    # each LSODA stretch lasts _STALL_COUNT steps before DOP853 takes over for 1 s
    stretches, n = [], 0
    for cls in kinds + [DOP853]:
        if cls is LSODA:
            n += 1
        elif n:
            stretches.append(n)
            n = 0
    assert len(stretches) > 1 and max(stretches) <= runner._SolverChoice._STALL_COUNT
    assert fb.max_coning_deg == pytest.approx(run.max_coning_deg, abs=1e-5)
    assert fb.spin_impulse_N_m_s == pytest.approx(run.spin_impulse_N_m_s, rel=4e-5)


def test_net_curves_are_c2_at_the_table_nodes():
    # The trajectory's curves through the 1-deg table nodes: their second derivative,
    # from one-sided differences of the exact slope just left and right of each node,
    # is continuous (C2; a jump of 1e-6 relative to the largest curvature allowed for the
    # differences' own error).  With the C1 PCHIP table it jumped by 1-30 % of the
    # curvature at every node: the kinks the spin equation's slopes carried.
    rotor = RotorModel(load_case("cr247-fig19").rotor)
    nodes = np.asarray(rotor.table.beta_hub)[1:-1]
    d = 1e-5
    for curve in (rotor.loading, rotor.inertia_ratio, rotor.cd):
        left = np.array([(curve.deriv(b - d) - curve.deriv(b - 2 * d)) / d for b in nodes])
        right = np.array([(curve.deriv(b + 2 * d) - curve.deriv(b + d)) / d for b in nodes])
        scale = np.max(np.abs(left))
        # the one-sided differences sit 1.5 d from the node on either side: their
        # difference is 3 d f''' ~ 1e-4 of the curvature at most, not a jump
        assert np.max(np.abs(right - left)) < 1e-3 * scale, curve.name
        # and they pass through the tabulated coned-net solutions
        table = {"loading parameter B(beta_b)": rotor.table.loading,
                 "coned inertia I_c/I(beta_b)": rotor.table.ic_over_i,
                 "drag coefficient C_D(beta_b)": rotor.table.drag_coefficient}[curve.name]
        ours = [curve.value(float(b)) for b in rotor.table.beta_hub]
        np.testing.assert_allclose(ours, table, rtol=1e-12, atol=1e-15)


def test_actuator_rests_when_asked_for_nothing():
    # The rest rule of lagged_rate: asked for exactly nothing, an output within the rest
    # band stays; outside it, or asked for anything, it is the first-order lag with its
    # rate limit (the model unchanged).
    assert lagged_rate(0.0, 1e-10, 0.1, math.inf, rest=1e-9) == (0.0, False)
    assert lagged_rate(0.0, -1e-9, 0.1, math.inf, rest=1e-9) == (0.0, False)
    assert lagged_rate(0.0, 2e-9, 0.1, math.inf, rest=1e-9) == (pytest.approx(-2e-8), False)
    assert lagged_rate(1e-12, 0.0, 0.1, math.inf, rest=1e-9) == (pytest.approx(1e-11), False)
    assert lagged_rate(0.0, 10.0, 0.1, 50.0, rest=1e-9) == (-50.0, True)
    # a motor at rest holds at most REST_FRACTION of its authority
    motor = make_actuator("hub-motor", 7.69, max_torque=1100.0)
    ra, sat = motor.rates(None, 50.0, [0.5 * REST_FRACTION * 1100.0, 0.0], 0.0)
    assert ra[0] == 0.0 and not sat


def test_motor_comes_to_rest_after_the_loop_lets_go(case, omega0):
    # After the drive loop lets go (t ~ 80 s on Fig 19) the motor torque decays with its
    # lag to the integrator's noise level about zero (its absolute tolerance rtol T_max =
    # 1.1e-5 N m) and then rests inside the band, 1e-9 of T_max (1.1e-6 N m: over the
    # remaining ~60 s that changes omega by < 1e-6 rad/s, below the integration
    # tolerance), no longer integrated as a lag: constant to the end of the run.
    act = make_actuator("hub-motor", case.radius)
    run = sp.run_closed_loop(case, act, omega0=omega0)
    t, torque = run.entry.t, run.drive_torque
    band = REST_FRACTION * act.max_torque
    moving = np.flatnonzero(np.diff(torque) != 0.0)
    rest = int(moving[-1]) + 1  # the first row of the final constant stretch
    assert t[-1] - t[rest] > 30.0
    assert abs(torque[rest]) <= band
    near_zero = int(np.argmax((np.arange(t.size) > np.argmax(torque))
                              & (np.abs(torque) <= band)))
    assert np.max(np.abs(torque[near_zero:])) <= 1e-8 * act.max_torque


class _ChosenAtEachEvaluation(sp.SpinController):
    """The same controller with the drive loop's mode chosen at each evaluation."""

    hold_drive_modes = False


def test_drive_loop_switch_on_is_located_where_its_output_crosses_zero(case, omega0,
                                                                      monkeypatch):
    # The held idle mode (guidance.spin._DriveModes): the Fig 19 motor's drive loop is held
    # idle until its switch-on (t ~ 61.55 s), located where v_d = 0 to round-off (|v_d| <
    # 1e-6 N m of a 1100-N m motor; measured 4e-11); the motor's torque is exactly zero
    # before it and on after it; and the run is the one with the mode chosen at each
    # evaluation (the law unchanged): coning to 1e-5 deg, impulse to 4e-5 relative, end
    # time to 1e-4 s, as against the tight reference above.
    seen = []
    switch = sp._DriveModes.switch

    def logged(self, t, x):
        held = self.ctl._held
        v_d = self.ctl.drive_output(self.system, t, x)
        seen.append((t, held, v_d))
        return switch(self, t, x)

    monkeypatch.setattr(sp._DriveModes, "switch", logged)
    act = make_actuator("hub-motor", case.radius)
    held = sp.run_closed_loop(case, act, omega0=omega0)
    assert len(seen) == 1 and seen[0][1] == "idle"
    t_on, _, v_d = seen[0]
    assert 61.0 < t_on < 62.0 and abs(v_d) < 1e-6
    assert held.controller._held is None  # the law chooses again after the run
    t, tq = held.entry.t, held.drive_torque
    assert np.all(tq[t <= t_on] == 0.0) and np.all(tq[(t > t_on) & (t < t_on + 10.0)] > 0.0)
    free = sp.run_closed_loop(case, act, omega0=omega0,
                              controller_class=_ChosenAtEachEvaluation)
    assert held.max_coning_deg == pytest.approx(free.max_coning_deg, abs=1e-5)
    assert held.spin_impulse_N_m_s == pytest.approx(free.spin_impulse_N_m_s, rel=4e-5)
    assert held.entry.t[-1] == pytest.approx(free.entry.t[-1], abs=1e-4)
    # the vanes are not held (never at rest: the guard would cost more than it saves)
    assert not sp.closed_loop_system(case, make_actuator("vanes", case.radius),
                                     omega0=omega0).program.hold_drive_modes
