"""The package's nonlinear flight model against the generated 8-DOF matrices and closed forms.

The linearisation identity ties the two independent models together: the complex-step
Jacobian of :class:`rotornet_ctrl.flight.NonlinearModel` at a balanced steady state,
restricted to the 16 cyclic states, against :func:`rotornet_ctrl.dynamics.first_order`
(public API only), for both net-tilt kinematics and at more than one condition.
"""

import math

import numpy as np
import pytest

from rotornet_ctrl.dynamics import FlightCondition, first_order
from rotornet_ctrl.flight import CYCLIC_STATES, NonlinearModel, Vehicle

OTHER = [i for i in range(21) if i not in CYCLIC_STATES]


def _conditions(tilt):
    base = FlightCondition.report_default(net_tilt=tilt)
    # a second balanced state: other coning, spin, cg height (the hub radius is the
    # default's, whatever it is: nothing here depends on its value)
    other = base.rebalanced(coning=math.radians(15.0), spin_rate=70.0, speed=5000.0,
                            cg_height=-0.3)
    return [base, other]


def _linearise(cond):
    model = NonlinearModel(Vehicle.from_condition(cond))
    x0 = model.steady_state(float(cond.coning), float(cond.spin_rate))
    params = dict(dynamic_pressure=float(cond.dynamic_pressure), speed=float(cond.speed))
    A, B = model.linearize(x0, np.zeros(3), params)
    return model, x0, params, A, B


@pytest.fixture(scope="module", params=["rigid", "flap"])
def lins(request):
    return [(c, _linearise(c)) for c in _conditions(request.param)]


def test_linearisation_reproduces_the_generated_matrices(lins):
    """A and B of the 16 cyclic states agree with first_order to 1e-6 of each row's
    largest entry (the issue's tolerance; observed ~1e-10, set by the model's inner
    central differences, ~1e-11 relative each)."""
    for cond, (_, _, _, A, B) in lins:
        A_lin, B_lin, _ = first_order(cond)
        Ac = A[np.ix_(CYCLIC_STATES, CYCLIC_STATES)]
        scale = np.abs(A_lin).max(axis=1, keepdims=True)
        assert np.all(np.abs(Ac - A_lin) <= 1e-6 * scale)
        Bc = B[list(CYCLIC_STATES), :2]
        assert np.all(np.abs(Bc - B_lin) <= 1e-6 * np.abs(B_lin).max())
        ev_n = np.sort_complex(np.linalg.eigvals(Ac))
        ev_l = np.sort_complex(np.linalg.eigvals(A_lin))
        assert np.abs(ev_n - ev_l).max() < 1e-6 * np.abs(ev_l).max()


def test_cyclic_motion_decouples_from_coning_axial_and_spin(lins):
    """By axial symmetry the collective coning, axial motion and spin do not couple with
    the cyclic states at first order (what lets the 8-DOF model leave them out)."""
    for _, (_, _, _, A, _) in lins:
        scale = np.abs(A).max()
        assert np.abs(A[np.ix_(CYCLIC_STATES, OTHER)]).max() < 1e-8 * scale
        assert np.abs(A[np.ix_(OTHER, CYCLIC_STATES)]).max() < 1e-8 * scale


def test_balanced_state_is_an_equilibrium_and_drag_balances(lins):
    """At from_equilibrium's state every acceleration vanishes (to 1e-8 of A's scale: the
    inner differences' rounding), and the model's own Newtonian drag over the total mass
    is the condition's deceleration (closed form of the derivation, 1e-9)."""
    for cond, (model, x0, params, A, _) in lins:
        f0, drag, a_d = model.evaluate(x0, np.zeros(3), params)
        assert np.abs(f0).max() < 1e-8 * np.abs(A).max()
        assert a_d == pytest.approx(float(cond.deceleration), rel=1e-9)
        assert drag == pytest.approx(float(cond.drag()), rel=1e-9)


def test_spin_torque_spins_up_the_polar_inertia():
    """At the steady state a spin torque T gives dOmega/dt = T / J_pol, with J_pol = J_h
    (with the net inside the ring, ``hub_body``) + integral r^2 dm over the coned net
    (b^2 Mn0 + 2 b cos(beta) Mn1 + cos^2(beta) Mn2)."""
    cond = FlightCondition.report_default()
    model, x0, params, _, _ = _linearise(cond)
    T = 250.0
    f = model.rhs(0.0, x0, np.array([0.0, 0.0, T]), params)
    mn0, mn1, mn2 = (float(m) for m in cond.net_moments)
    b, c = float(cond.hub_radius), math.cos(float(cond.coning))
    jpol = float(cond.hub_body[2]) + b * b * mn0 + 2 * b * c * mn1 + c * c * mn2
    assert f[20] == pytest.approx(T / jpol, rel=1e-8)
    assert model.polar_inertia(float(cond.coning)) == pytest.approx(jpol, rel=1e-14)


def test_angular_momentum_is_conserved_when_the_cone_moves():
    """Without torque, a coning rate changes the spin as the polar inertia changes:
    d(J_pol Omega)/dt = 0, i.e. dOmega/dt = -Omega (dJ_pol/dbeta) beta' / J_pol (no aero,
    no deceleration: only the kinetic terms act)."""
    cond = FlightCondition.report_default()
    model = NonlinearModel(Vehicle.from_condition(cond))
    beta, om = float(cond.coning), float(cond.spin_rate)
    x = model.steady_state(beta, om)
    bdot = 0.3
    x[18] = bdot
    f = model.rhs(0.0, x, np.zeros(3), dict(dynamic_pressure=0.0, speed=1000.0,
                                             deceleration=0.0))
    h = 1e-6
    dj = (model.polar_inertia(beta + h) - model.polar_inertia(beta - h)) / (2 * h)
    assert f[20] == pytest.approx(-om * dj * bdot / model.polar_inertia(beta), rel=1e-6)


def test_bad_input():
    cond = FlightCondition.report_default()
    vh = Vehicle.from_condition(cond)
    import dataclasses

    with pytest.raises(ValueError, match="hub_transverse_inertia"):
        dataclasses.replace(vh, hub_transverse_inertia=0.1 * vh.hub_polar_inertia)
    with pytest.raises(ValueError, match="n_azimuth"):
        NonlinearModel(vh, n_azimuth=3)
    with pytest.raises(ValueError, match="net_moments"):
        dataclasses.replace(vh, net_moments=(1.0, 2.0, 1.0))
    with pytest.raises(ValueError, match="coning"):
        NonlinearModel(vh).steady_state(0.0, 40.0)


def test_cg_offset_loads_the_payload_as_the_column_load_predicts():
    """A lateral payload cg offset e: at the steady state the deceleration field's force
    m_P a_d on the offset mass is a generalised moment -m_P a_d e on alpha_x (dz/dalpha_x
    = -e); the model's initial accelerations equal M^-1 Q of the linear mass matrix
    (1e-5: the neglected terms are O(e^2) and the rounding of the inner differences)."""
    import dataclasses

    from rotornet_ctrl.dynamics import matrices

    cond = FlightCondition.report_default()
    e = 0.01
    vh = dataclasses.replace(Vehicle.from_condition(cond), payload_cg_offset=e)
    model = NonlinearModel(vh)
    x0 = model.steady_state(float(cond.coning), float(cond.spin_rate))
    f = model.rhs(0.0, x0, np.zeros(3), dict(dynamic_pressure=float(cond.dynamic_pressure),
                                             speed=float(cond.speed)))
    Q = np.zeros(8)
    Q[1] = -float(cond.payload_mass) * float(cond.deceleration) * e
    expect = np.linalg.solve(matrices(cond).M, Q)
    assert np.abs(f[10:18] - expect).max() < 1e-5 * np.abs(expect).max()
