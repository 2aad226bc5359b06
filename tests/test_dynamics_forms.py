"""One complex form (with its mass matrix), chosen outputs, the one stiff-hub reduction."""

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from rotornet_ctrl import dynamics as dyn
from rotornet_ctrl.augmentation.loop import rotation_gain
from rotornet_ctrl.augmentation.reference_plant import GyroTwoBodyPlant

N = len(dyn.COORDINATES)


@pytest.fixture(scope="module")
def cond():
    return dyn.FlightCondition.report_default(cg_height=0.3)


def _match(a, b):
    cost = np.abs(np.asarray(a)[:, None] - np.asarray(b)[None, :])
    i, j = linear_sum_assignment(cost)
    return np.asarray(a)[i], np.asarray(b)[j]


def test_complex_second_order_reproduces_the_eigenvalues(cond):
    """Every eigenvalue s of the complex first-order A makes M s^2 + D s + K singular
    (smallest singular value below 1e-9 of the largest: round-off of the 8x8 solve)."""
    cm = dyn.complex_form(cond)
    assert cm.M.shape == cm.D.shape == cm.K.shape == (4, 4) and cm.b.shape == (4, 1)
    for s in cm.eigenvalues():
        P = cm.M * s**2 + cm.D * s + cm.K
        sv = np.linalg.svd(P, compute_uv=False)
        assert sv[-1] < 1e-9 * sv[0]


def test_complex_mass_matrix_is_the_real_planes_block(cond):
    """The complex M is real and equals each plane's block of the real M (no inertial
    coupling of the planes, which the derivation's structure checks assert)."""
    lm = dyn.matrices(cond)
    cm = dyn.complex_form(cond)
    np.testing.assert_array_equal(cm.M.imag, 0.0)
    np.testing.assert_array_equal(cm.M.real, lm.M[:4, :4])
    np.testing.assert_array_equal(cm.mass_diagonal, np.diag(lm.M)[:4])


def test_state_space_gyro_outputs_only(cond):
    """outputs=("gyro_x", "gyro_y"): the payload attitude, two outputs, same dynamics."""
    full = dyn.state_space(cond)
    gyro = dyn.state_space(cond, outputs=("gyro_x", "gyro_y"))
    assert tuple(gyro.output_labels) == ("gyro_x", "gyro_y") and gyro.noutputs == 2
    np.testing.assert_array_equal(gyro.A, full.A)
    np.testing.assert_array_equal(gyro.C, np.asarray(full.C)[:2])
    assert tuple(full.output_labels) == dyn.OUTPUTS + dyn.STATE_NAMES
    pick = dyn.state_space(cond, outputs=("eta_y_dot", "gyro_y"))
    C = np.asarray(pick.C)
    assert C[0, dyn.STATE_NAMES.index("eta_y_dot")] == 1.0 and C[0].sum() == 1.0
    assert C[1, dyn.STATE_NAMES.index("alpha_y")] == 1.0 and C[1].sum() == 1.0


@pytest.mark.parametrize("bad", ["gyro_z", ("gyro_x", "theta"), (), "gyro_x"])
def test_unknown_outputs_are_refused(cond, bad):
    with pytest.raises(ValueError, match="outputs"):
        dyn.state_space(cond, outputs=bad)


def _real_rows(n):
    """e = alpha (gyro, no lag) and de/dt = alpha_dot as rows over the 16 states."""
    names = dyn.STATE_NAMES
    E = np.zeros((2, n))
    Ed = np.zeros((2, n))
    for j, plane in enumerate("xy"):
        E[j, names.index(f"alpha_{plane}")] = 1.0
        Ed[j, names.index(f"alpha_{plane}_dot")] = 1.0
    hub = [names.index("gamma_x"), names.index("gamma_y")]
    rate = [names.index("gamma_x_dot"), names.index("gamma_y_dot")]
    return E, Ed, hub, rate


def test_zero_gain_is_the_hub_locked_model(cond):
    """Gain 0 holds the hub on the payload: the first-order constrained reduction has the
    eigenvalues of the second-order model with the gamma coordinates deleted
    (hub_locked), a second method (rel 1e-8 of the largest root: two different
    eliminations, round-off of the solves)."""
    A, B, _ = dyn.first_order(cond)
    E, Ed, hub, rate = _real_rows(A.shape[-1])
    Fr, keep = dyn.stiff_hub_reduction(A, B, E, Ed, np.zeros((2, 2)), hub, rate)
    assert [dyn.STATE_NAMES[k] for k in keep] == [s for s in dyn.STATE_NAMES
                                                  if not s.startswith("gamma")]
    ref = np.linalg.eigvals(dyn.hub_locked(dyn.matrices(cond)).first_order()[0])
    a, b = _match(np.linalg.eigvals(Fr), ref)
    assert np.abs(a - b).max() < 1e-8 * np.abs(ref).max()


def test_real_and_complex_reductions_agree(cond):
    """The real two-plane reduction with the rotation block of A = |A| e^{i phi} has the
    complex reduction's eigenvalues and their conjugates (rel 1e-8 of the largest)."""
    gain, phase = 0.4, 1.1
    A, B, _ = dyn.first_order(cond)
    E, Ed, hub, rate = _real_rows(A.shape[-1])
    Fr, _ = dyn.stiff_hub_reduction(A, B, E, Ed, rotation_gain(gain, phase), hub, rate)
    cm = dyn.complex_form(cond)
    nq = 4
    names = dyn.COMPLEX_COORDINATES
    e = np.zeros((1, 2 * nq))
    ed = np.zeros((1, 2 * nq))
    e[0, names.index("A")] = 1.0
    ed[0, nq + names.index("A")] = 1.0
    ih, ihr = names.index("Gamma"), nq + names.index("Gamma")
    Fc, _ = dyn.stiff_hub_reduction(cm.A, cm.B, e, ed,
                                    np.array([[gain * np.exp(1j * phase)]]), [ih], [ihr])
    wc = np.linalg.eigvals(Fc)
    a, b = _match(np.linalg.eigvals(Fr), np.concatenate([wc, np.conj(wc)]))
    assert np.abs(a - b).max() < 1e-8 * np.abs(b).max()


def test_reduction_matches_the_closed_form_of_the_two_body_plant():
    """The gyroscopic two-body plant with a stiff actuator, h = A p: the characteristic
    equation (I_p + I_r (1 + A)) s^2 + (c_a - i H (1 + A)) s + k_a = 0, written by hand
    (reference_plant) -- an oracle independent of the reduction (rel 1e-9)."""
    plant = GyroTwoBodyPlant(I_p=3.0, I_r=0.4, H=5.0, k_a=2.0, c_a=-0.05, k_h=10.0, c_h=0.3)
    lp = plant.loop_plant()
    A = 0.3 * np.exp(0.7j)
    e = np.zeros((1, 4))
    ed = np.zeros((1, 4))
    e[0, lp.i_att] = 1.0
    ed[0, lp.i_rate] = 1.0
    F, keep = dyn.stiff_hub_reduction(lp.F0, lp.b[:, None], e, ed, np.array([[A]]),
                                      [lp.i_hub], [lp.i_hub_rate])
    assert keep == [lp.i_att, lp.i_rate]
    a, b = _match(np.linalg.eigvals(F), plant.stiff_characteristic_roots(A))
    assert np.abs(a - b).max() < 1e-9 * np.abs(b).max()


def test_reduction_refuses_an_actuator_that_cannot_move_the_hub(cond):
    A, B, _ = dyn.first_order(cond)
    E, Ed, hub, rate = _real_rows(A.shape[-1])
    with pytest.raises(dyn.model.ComputationError, match="cannot move the hub"):
        dyn.stiff_hub_reduction(A, np.zeros_like(B), E, Ed, np.eye(2), hub, rate)
