"""The actuator servo in the linear loop is the flown loop's servo.

The linear loop (``augmentation.loop``: complex form ``lag_chain`` /
``closed_loop_matrix``, real form ``closed_loop_system``) carries the flown
actuator's first-order position servo, delta' = (A e - delta) / tau_s
(``flight.simulate``), as two states.  Checked here:

* against the flown loop linearised (``flight.loop_jacobian``: the nonlinear model,
  gyro and servo by the complex step), root by root, at dense-check conditions of
  ``cr247-fig17``, slow and fast roots, with fly's default servo (20 ms) and 5 ms;
* the complex form against the independent real python-control assembly
  (``control.interconnect``, and the stiff constrained reduction) with the servo;
* servo lag 0 is today's loop exactly, and a vanishing servo lag tends to it.
"""

import math

import numpy as np
import pytest

from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.augmentation.gains_file import read_gains, write_gains
from rotornet_ctrl.augmentation.loop import (
    AugmentationGains,
    closed_loop_eigenvalues,
    closed_loop_matrix,
    closed_loop_system,
)
from rotornet_ctrl.flight import ActuatorLimits, loop_jacobian

CASE = "cr247-fig17"
# the delivered fixed set's series actuator (reports/augmentation_gains.toml, rounded)
GAINS = AugmentationGains(3.0, math.radians(-3.43), 9.0e5, 2.1e4)


@pytest.fixture(scope="module")
def conds():
    cs = ap.condition_set(CASE, n_points=3, cg_height=0.9, net_model="rigid")
    return [cs.condition.take(i) for i in (0, 1)]


def _nearest_rel(ref, roots):
    """Largest over ``ref`` of the distance to the nearest of ``roots``, relative to |ref|."""
    return max(float(np.min(np.abs(roots - r))) / max(abs(r), 1e-3) for r in ref)


@pytest.mark.parametrize("tau", [0.005, 0.02])
def test_servo_loop_is_the_flown_loop_linearised(conds, tau):
    """Every root of the linear loop with the servo (both halves of the complex form)
    is a root of the flown loop's Jacobian within 1e-7 relative, and the largest real
    parts agree within 1e-7 1/s.  Observed 3e-10..6e-10: both are exact linearisations
    (generated 8-DOF matrices vs the complex step of the nonlinear model), the rest is
    rounding.  The flown Jacobian has two roots more (16 linear vs 18 nonzero: the
    spin state and the collective coning, which the two-plane loop does not carry);
    they are not the least stable.  The conditions cover slow roots (spiral,
    -2e-4 1/s) and the fast pair the 20 ms servo drives unstable (+5.6 1/s at
    40 rad/s at the first)."""
    for cond in conds:
        w, _ = closed_loop_eigenvalues(ap.loop_plant(cond, "rigid"), GAINS.gain, GAINS.phase,
                                       GAINS.ks, GAINS.cs, servo_lag=tau)
        lin = np.concatenate([w, np.conj(w)])
        lim = ActuatorLimits(stroke=math.radians(45.0), rate=20.0, time_constant=tau)
        ev = np.linalg.eigvals(loop_jacobian(cond, GAINS, limits=lim))
        ev = ev[np.abs(ev) > 1e-7]          # the translations' zero roots
        assert lin.size == 16 and ev.size == 18
        assert _nearest_rel(lin, ev) < 1e-7
        assert abs(ev.real.max() - lin.real.max()) < 1e-7
    # the fast pair at the first condition with fly's default servo is unstable
    if tau == 0.02:
        w, _ = closed_loop_eigenvalues(ap.loop_plant(conds[0], "rigid"), GAINS.gain, GAINS.phase,
                                       GAINS.ks, GAINS.cs, servo_lag=tau)
        k = int(np.argmax(w.real))
        assert w[k].real > 1.0 and abs(w[k].imag) > 20.0


@pytest.mark.parametrize("series, lag", [(False, 0.0), (False, 0.01), (True, 0.0), (True, 0.01)])
def test_python_control_loop_with_servo_agrees_with_complex_numpy(conds, series, lag):
    """The real python-control loop (interconnect with a servo block; the stiff
    reduction with servo states) and the complex numpy form give the same roots,
    1e-8 of the largest (the tolerance of the servo-free agreement test in
    test_augmentation_rotornet)."""
    ks, cs = (GAINS.ks, GAINS.cs) if series else (None, None)
    g = AugmentationGains(0.4 if not series else GAINS.gain, GAINS.phase, ks, cs, lag, 0.02)
    cond = conds[0]
    cond_r = cond.replace(hub_stiffness=ks, hub_damping=cs) if series else cond
    ss, spec = ap.real_loop(cond_r, net_model="rigid")
    cl = closed_loop_system(ss, spec, g)
    w, _ = closed_loop_eigenvalues(ap.loop_plant(cond, "rigid"), g.gain, g.phase, ks, cs, lag,
                                   servo_lag=g.servo_lag)
    real = cl.poles()
    real = real[np.abs(real) > 1e-9 * np.max(np.abs(real))]
    ref = np.concatenate([w, np.conj(w)])
    assert real.size == ref.size
    assert max(float(np.min(np.abs(real - r))) for r in ref) < 1e-8 * np.max(np.abs(real))


def test_zero_servo_lag_is_todays_loop_and_a_vanishing_one_tends_to_it(conds):
    """servo_lag = 0 gives exactly the matrix of the loop without the argument (same
    states, bit for bit).  A vanishing servo tends to it at first order: the largest
    root shift at tau = 1e-5 s is 10x that at 1e-6 s (within 8..12; observed 10.0 and
    10.1), at 1e-6 s below 1e-4 of the largest |root| (observed 2e-3 and 9e-3 1/s of
    about 200 rad/s), and the servo's own root sits near -1/tau."""
    P = ap.loop_plant(conds[0], net_model="rigid")
    for ks, cs in ((None, None), (GAINS.ks, GAINS.cs)):
        F0, n0 = closed_loop_matrix(P, GAINS.gain, GAINS.phase, ks, cs, 0.01)
        F1, n1 = closed_loop_matrix(P, GAINS.gain, GAINS.phase, ks, cs, 0.01, servo_lag=0.0)
        assert n0 == n1 and np.array_equal(F0, F1)
        w0, _ = closed_loop_eigenvalues(P, GAINS.gain, GAINS.phase, ks, cs, 0.01)
        shift = []
        for tau in (1e-5, 1e-6):
            w1, _ = closed_loop_eigenvalues(P, GAINS.gain, GAINS.phase, ks, cs, 0.01,
                                            servo_lag=tau)
            assert w1.size == w0.size + 1
            assert np.min(np.abs(w1 + 1.0 / tau)) < 1e-2 / tau
            shift.append(max(float(np.min(np.abs(w1 - r))) for r in w0))
        assert 8.0 < shift[0] / shift[1] < 12.0, shift
        assert shift[1] < 1e-4 * np.max(np.abs(w0))


def test_servo_lag_is_carried_by_the_gains_file_and_refused_negative(tmp_path):
    g = GAINS.replace(servo_lag=0.02)
    back = read_gains(write_gains(tmp_path / "g.toml", g))
    assert back.servo_lag == 0.02
    with pytest.raises(ValueError, match="servo_lag"):
        AugmentationGains(1.0, 0.0, servo_lag=-0.01)
    cond0 = ap.condition_set(CASE, n_points=1, net_model="rigid").condition.take(0)
    with pytest.raises(ValueError, match="servo_lag"):
        closed_loop_matrix(ap.loop_plant(cond0, "rigid"), 1.0, 0.0, servo_lag=-1.0)


def test_fly_defaults_to_the_servo_the_design_assumes(conds):
    """A design that states its servo lag is flown with it by default (one servo model):
    loop_jacobian without limits has the linear loop's roots with that servo (1e-7
    relative, as above); a design without one gets fly's 0.02 s default servo."""
    g = GAINS.replace(servo_lag=0.005)
    assert ActuatorLimits.for_design(g).time_constant == 0.005
    assert ActuatorLimits.for_design(GAINS).time_constant == ActuatorLimits().time_constant
    assert ActuatorLimits.for_design(g, time_constant=0.01).time_constant == 0.01
    cond = conds[0]
    w, _ = closed_loop_eigenvalues(ap.loop_plant(cond, "rigid"), g.gain, g.phase, g.ks, g.cs,
                                   servo_lag=g.servo_lag)
    ev = np.linalg.eigvals(loop_jacobian(cond, g))
    ev = ev[np.abs(ev) > 1e-7]
    assert _nearest_rel(np.concatenate([w, np.conj(w)]), ev) < 1e-7
