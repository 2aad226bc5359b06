"""The symbolic linearisation against the independent numeric nonlinear model.

The numeric model is the package's :class:`rotornet_ctrl.flight.NonlinearModel`
(promoted from this file), which shares no code with the derivation: positions
from numpy rotation matrices in a different rotation order (R_y then R_x instead of
SymPy's body X then Y), the net as a mass rule along the generator x uniform-azimuth
quadrature nodes and Gauss-Legendre nodes for the pressure, the payload and the
spinning hub as clouds of point masses with the same mass, cg and inertias,
accelerations and Jacobians by differences of the positions, the equations of
motion by d'Alembert's principle (sum of J^T (m a - F) over all points = 0), and
Newtonian pressure from the exact perturbed normal r_s x r_psi.  The net tilt mode
is built from exact rotations of each generator: the flap about the hinge tangent,
then (``net_tilt="rigid"``, the default model, CR-247 Section IX) a turn by
sin(beta) (eta_x sin psi - eta_y cos psi) about the cone normal by Rodrigues'
formula -- another rotation order and axis than the derivation's (which turns about
the flapped generator's normal, to second order), so the derivation's claim that
the turn's second-order form does not matter is checked too.  It is a
``f(t, x, u, params)`` right-hand side (the ``control.nlsys`` convention) with the
collective coning, axial motion and spin as states as well; its Jacobian at the
steady state is taken by the complex step (exact to rounding for an analytic f)
and its 16 cyclic states are compared with the generated matrices (public API).
"""

import math

import numpy as np
import pytest

from rotornet_ctrl.dynamics import FlightCondition, first_order, matrices
from rotornet_ctrl.flight import CYCLIC_STATES, NonlinearModel, Vehicle

# -- the test vehicle (all effects on; numbers of Rotornet magnitude, not the report's) --
VEHICLE = dict(payload_mass=900.0, payload_inertia=850.0, cg_height=0.7, hub_mass=20.0,
               hub_transverse_inertia=5.0, hub_polar_inertia=6.0, hub_stiffness=2.0e5,
               hub_damping=300.0, hub_radius=0.6, net_mass=30.0, net_radius=7.6)
BETA, OMEGA, SPEED = 0.4, 40.0, 6000.0


def _condition(tilt, **over):
    kw = dict(VEHICLE, **over)
    return FlightCondition.from_equilibrium(BETA, OMEGA, speed=SPEED, net_tilt=tilt, **kw)


def _jacobian(cond, deceleration=None):
    model = NonlinearModel(Vehicle.from_condition(cond))
    x0 = model.steady_state(BETA, OMEGA)
    params = dict(dynamic_pressure=float(cond.dynamic_pressure), speed=SPEED)
    if deceleration is not None:
        # the column load on its own needs the axial reference held (as the linear
        # model's): with z_p free the drag itself decelerates the vehicle whatever the
        # frame's deceleration would drop out; and the cone held as in the linear model
        # (at a_d = 0 it is not balanced)
        params.update(deceleration=deceleration, hold_axial=True, hold_coning=True)
    A, B = model.linearize(x0, np.zeros(3), params, states=CYCLIC_STATES)
    f0 = model.rhs(0.0, x0, np.zeros(3), params)
    return A, B[:, :2], f0


@pytest.fixture(scope="module", params=["rigid", "flap"])
def linearisations(request):
    """Numeric and generated linearisations, for the default (rigid) and the flap net."""
    tilt = request.param
    cond = _condition(tilt)
    A_num, B_num, f0 = _jacobian(cond)
    A_sym, B_sym, _ = first_order(cond)
    return dict(f0=f0, A_num=A_num, B_num=B_num, A_sym=A_sym, B_sym=B_sym, cond=cond, tilt=tilt)


def test_steady_state_is_equilibrium_of_numeric_model(linearisations):
    # |q''| at the steady state vs the accelerations of a 1-rad tilt (A's scale):
    # the inner differences' rounding (~1e-10 relative) sets the 1e-8 bound.
    scale = np.abs(linearisations["A_num"]).max()
    assert np.abs(linearisations["f0"]).max() < 1e-8 * scale


def test_linearisation_matches_numeric_jacobian(linearisations):
    A_num, A_sym = linearisations["A_num"], linearisations["A_sym"]
    # Row-wise relative comparison: 1e-6 of each row's largest entry (the inner
    # differences' truncation and rounding are ~1e-11 each; the tolerance is the issue's).
    scale = np.abs(A_sym).max(axis=1, keepdims=True)
    assert np.all(np.abs(A_num - A_sym) <= 1e-6 * scale)
    B_num, B_sym = linearisations["B_num"], linearisations["B_sym"]
    assert np.allclose(B_num, B_sym, rtol=1e-6, atol=1e-6 * np.abs(B_sym).max())


def test_recovered_second_order_matrices_match(linearisations):
    """Each origin separately: velocity and displacement matrices from the numeric Jacobian."""
    cond = linearisations["cond"]
    lm = matrices(cond)
    A_num = linearisations["A_num"]
    K_num = -lm.M @ A_num[8:, :8]
    C_num = -lm.M @ A_num[8:, 8:]
    # the damping (hub damper + aerodynamic rate terms) is small beside G: compare it
    # on its own scale, so a 1 % error in D_aero would show (1e-2 >> 1e-5)
    D_num = C_num - lm.G
    assert np.abs(D_num - lm.D).max() < 1e-5 * np.abs(lm.D).max()
    assert np.abs(C_num - lm.velocity).max() < 1e-5 * np.abs(lm.G).max()
    assert np.abs(K_num - lm.stiffness).max() < 1e-5 * np.abs(lm.stiffness).max()
    # the column load on its own: the deceleration part of the numeric stiffness
    A0, _, _ = _jacobian(cond, deceleration=0.0)
    Aa, _, _ = _jacobian(cond, deceleration=float(cond.deceleration))
    assert np.abs(Aa - A_num).max() < 1e-9 * np.abs(A_num).max()   # held or free: same
    Kdec_num = -lm.M @ Aa[8:, :8] - (-lm.M @ A0[8:, :8])
    Kdec = lm.parts["K_decel"]
    assert np.abs(Kdec_num - Kdec).max() < 1e-5 * np.abs(Kdec).max()


def test_linearisation_eigenvalues_match(linearisations):
    ev_n = np.sort_complex(np.linalg.eigvals(linearisations["A_num"]))
    ev_s = np.sort_complex(np.linalg.eigvals(linearisations["A_sym"]))
    scale = np.abs(ev_s).max()
    assert np.abs(ev_n - ev_s).max() < 1e-5 * scale


def test_numeric_hinge_balance_and_drag():
    """The equilibrium (qbar, a_d) balances a hand-written collective hinge moment, and the
    numeric model's drag is a_d times the total mass."""
    cond = _condition("rigid")
    q, a = float(cond.dynamic_pressure), float(cond.deceleration)
    b, beta = VEHICLE["hub_radius"], BETA
    L = VEHICLE["net_radius"] - b
    mn0, mn1, mn2 = (float(m) for m in cond.net_moments)
    # hinge moment per unit azimuth, rotating frame, steady: centrifugal Omega^2 r dm at
    # arm s sin(beta) (r = b + s cos(beta)); deceleration a dm at arm s cos(beta);
    # Newtonian 2 q cos^2(beta) on the area r ds at arm s
    m_cf = -OMEGA**2 * math.sin(beta) * (b * mn1 + math.cos(beta) * mn2) / (2 * math.pi)
    m_dec = -a * math.cos(beta) * mn1 / (2 * math.pi)
    p = 2 * q * math.cos(beta) ** 2
    m_aero = p * (b * L**2 / 2 + math.cos(beta) * L**3 / 3)
    assert abs(m_cf + m_dec + m_aero) < 1e-10 * abs(m_cf)
    drag = 2 * math.pi * p * (b * L + math.cos(beta) * L**2 / 2) * math.cos(beta)
    assert drag == pytest.approx(a * float(cond.total_mass), rel=1e-12)
    model = NonlinearModel(Vehicle.from_condition(cond))
    _, drag_num, a_num = model.evaluate(model.steady_state(BETA, OMEGA), np.zeros(3),
                                        dict(dynamic_pressure=q, speed=SPEED))
    assert drag_num == pytest.approx(drag, rel=1e-10)
    assert a_num == pytest.approx(a, rel=1e-10)


def test_numeric_model_tells_the_two_net_kinematics_apart(linearisations):
    """The check above discriminates: the numeric model of one net mode is far from the
    generated matrices of the other (the lead-lag turn changes A by O(1) of a row's
    largest entry, observed 2-6; the bound 1e-2 is 1000x the agreement tolerance)."""
    other = {"rigid": "flap", "flap": "rigid"}[linearisations["tilt"]]
    A_other, _, _ = first_order(linearisations["cond"].replace(net_tilt=other))
    scale = np.abs(A_other).max(axis=1, keepdims=True)
    assert np.max(np.abs(linearisations["A_num"] - A_other) / scale) > 1e-2
