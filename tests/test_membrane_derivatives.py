"""The membrane model's exact linearisation (issue 13, the cost of a build).

A build linearises the net's generalised forces by complex step through the
kinematics' closed-form derivatives (``_MembraneKinematics.jets``: the trigonometric
fields' psi-derivatives, the frames' rotation derivatives, all cg heights as exact
polynomials in h).  Before, the kinematic derivatives were 4th-order central finite
differences of the positions (``_FiniteDifferenceJets``, still the rigid generators'
route).  These tests check the closed forms against an independent reference and the
whole linearisation against the finite-difference route.
"""

import numpy as np
import pytest

from rotornet_ctrl.dynamics import membrane as mb
from rotornet_ctrl.net import STANDARD_NET
from rotornet_ctrl.vibration.modes import DEFAULT_MODULUS_OVER_STRESS


def _kinematics(harmonic, n_shapes=2, n_elements=8, coning_deg=25.0):
    st = mb._shape_stage(STANDARD_NET, coning_deg, n_shapes, n_elements,
                         DEFAULT_MODULUS_OVER_STRESS, "follower", harmonic)
    return mb._MembraneKinematics(st.pts, n_shapes, harmonic), st


class _FDKinematics(mb._MembraneKinematics):
    """The same membrane through the finite-difference route, its hub centre at h0 + h."""

    def __init__(self, pts, n_shapes, harmonic, h0=0.0):
        super().__init__(pts, n_shapes, harmonic)
        self.h0 = h0

    def pos_mass(self, q, psi, h):
        return self.pos(q, psi, h + self.h0)

    pos_area = pos_mass

    def jets(self, q, qd, psi, act):
        return mb._FiniteDifferenceJets.jets(self, q, qd, psi, act)


def _at(jets, h):
    (J0, J1), (a0, a1), _, r_x, r_p = jets
    return {"J": J0 + h * J1, "acc": a0 + h * a1, "r_xi": r_x, "r_psi": r_p}


@pytest.mark.parametrize("harmonic", [1, 3])
def test_exact_kinematic_derivatives_against_extended_precision_differences(harmonic):
    # Reference: the same 4th-order differences in extended precision (long double,
    # eps 1.1e-19): truncation ~step^4 ~ 1e-16, rounding ~eps/step^2 ~ 3e-12 of the
    # acceleration -- three decades below the float64 differences' rounding
    # (~eps/step^2 ~ 6e-9), so it tells which of the two is the more accurate.
    if np.finfo(np.longdouble).eps > 1e-18:
        pytest.skip("long double is not wider than double on this platform")
    kin, _ = _kinematics(harmonic)
    rng = np.random.default_rng(7)
    n = 2 * kin.nb
    q = rng.uniform(-0.3, 0.3, n)          # large tilts and shapes: every term nonzero
    qd = rng.uniform(-1.0, 1.0, n)
    psi = 2 * np.pi * np.arange(12) / 12
    act = list(range(n))
    h = 0.4
    exact = _at(kin.jets(q, qd, psi, act), h)
    fd64 = _at(mb._FiniteDifferenceJets.jets(kin, q, qd, psi, act), h)
    ld = np.longdouble
    ref = _at(mb._FiniteDifferenceJets.jets(kin, q.astype(ld), qd.astype(ld), psi.astype(ld),
                                            act), h)
    for key, tol in (("J", 1e-12), ("acc", 1e-10), ("r_xi", 1e-14), ("r_psi", 1e-12)):
        scale = float(np.max(np.abs(ref[key])))
        err_exact = float(np.max(np.abs(exact[key] - ref[key]))) / scale
        err_fd = float(np.max(np.abs(fd64[key] - ref[key]))) / scale
        assert err_exact < tol, (key, err_exact)
        if key in ("J", "acc"):
            # the closed form is more accurate than the float64 differences it replaces
            assert err_exact < 0.1 * err_fd, (key, err_exact, err_fd)


def test_linearisation_equals_the_finite_difference_route_at_any_cg_height():
    # The whole linearisation (complex step, forces by origin, exact polynomials in h)
    # against the finite-difference route evaluated with the hub centre at a fixed
    # h0 = 0.6 R: the polynomial at h0 must give that route's matrices.  Bound 1e-7 of
    # each part's largest entry: the route's own error is its acceleration rounding,
    # ~eps/step^2 ~ 6e-9 (K_cf), 1e-12 elsewhere.
    kin, st = _kinematics(1)
    h0 = 0.6
    fd = _FDKinematics(st.pts, kin.ns, 1, h0)
    na = 12
    psi = 2 * np.pi * np.arange(na) / na
    wm = (st.pts["m"] * st.pts["w"])[:, None] * np.full(na, 1.0 / na)[None, :]
    wa = st.pts["w"][:, None] * np.full(na, 2 * np.pi / na)[None, :]
    p_ref = 2.0 * np.cos(st.pts["beta"]) ** 2
    cap = np.pi * st.cap_cd
    for model in ("newtonian", "follower"):
        ex = mb._linearise(kin, psi, wm, wa, model, p_ref, cap)
        ref = mb._linearise(fd, psi, wm, wa, model, p_ref, cap)
        for part, c in ex.items():
            if part == "K_cap":
                continue      # the cap's hub centre is not the kinematics' (next test)
            at_h0 = c[0] + c[1] * h0 + c[2] * h0 * h0
            scale = float(np.max(np.abs(ref[part][0])))
            if scale == 0.0:      # the follower load has no damping
                assert model == "follower" and part == "D_aero"
                assert np.all(at_h0 == 0.0)
                continue
            err = float(np.max(np.abs(at_h0 - ref[part][0]))) / scale
            assert err < 1e-7, (model, part, err)
        # the h terms are there (the net's moment arm about the payload cg): the mass
        # matrix quadratic in h, the deceleration and pressure stiffness linear
        for part, k in (("M", 2), ("K_decel", 1), ("K_aero", 1)):
            assert np.max(np.abs(ex[part][k])) > 1e-3 * np.max(np.abs(ex[part][0])), part


def test_hub_centre_jacobian_against_differences():
    # The hub cap's force acts at the hub centre cg + h RP e_z: its exact Jacobian
    # (Jh0 + h Jh1) against 4th-order differences of the frames (rounding ~1e-12).
    nb = 5
    rng = np.random.default_rng(3)
    q = rng.uniform(-0.4, 0.4, 2 * nb)
    act = list(range(2 * nb))
    for h in (-0.7, 0.0, 1.3):
        J0, J1, RH = mb._hub_jacobian(q, nb, act)
        E = np.eye(2 * nb)
        ref = np.stack([mb._fd1(lambda qq, h=h: mb._frames(qq, nb, h)[1], q, E[i], mb._H1)
                        for i in act], -1)
        assert np.max(np.abs(J0 + h * J1 - ref)) < 1e-10
        assert np.max(np.abs(RH - mb._frames(q, nb, h)[0])) < 1e-15


def test_held_hub_matrices_of_a_higher_harmonic_have_no_deceleration_work():
    # A uniform deceleration field does no work on an n = 3 shape (its displacement
    # integrates to zero over the azimuth): exactly zero with the closed forms (the
    # finite differences left ~4e-15 of noise); and the held-hub build's h
    # coefficients vanish (only the payload tilt moves the hub centre).
    b = mb.membrane_build(20.0, harmonic=3, n_shapes=2, n_elements=8)
    assert np.all(b.poly["K_decel"] == 0.0)
    for part in ("M", "G", "K_cf", "K_aero", "D_aero"):
        assert np.all(b.poly[part][1:] == 0.0), part
        assert np.max(np.abs(b.poly[part][0])) > 0.0, part


@pytest.mark.parametrize("harmonic", [1, 2])
def test_field_is_the_vibration_models_harmonic_field(harmonic):
    # The rotating-wave form of the local field against the field written out as the
    # module docstring states it: shape k displaces the material at azimuth psi by
    # a_k (U cos n psi e_r - V sin n psi e_psi - W cos n psi e_Z) + b_k (U sin n psi
    # e_r + V cos n psi e_psi - W sin n psi e_Z), on the reference (r, -z); and its
    # psi-derivatives against differences of it (rounding ~1e-11, 1e-7).
    kin, _ = _kinematics(harmonic)
    p, ns, nb = kin.p, kin.ns, kin.nb
    rng = np.random.default_rng(11)
    q = rng.uniform(-0.5, 0.5, 2 * nb)
    a, b = q[3:3 + ns], q[nb + 3:nb + 3 + ns]

    def direct(psi, d=""):
        cn, sn = np.cos(harmonic * psi), np.sin(harmonic * psi)
        U, V, W = (p[d + c] for c in "UVW")
        ur = p[d + "r"][:, None] + (a @ U)[:, None] * cn + (b @ U)[:, None] * sn
        up = -(a @ V)[:, None] * sn + (b @ V)[:, None] * cn
        uz = -p[d + "z"][:, None] - (a @ W)[:, None] * cn - (b @ W)[:, None] * sn
        er = np.array([np.cos(psi), np.sin(psi), 0 * psi])[:, None, :]
        ep = np.array([-np.sin(psi), np.cos(psi), 0 * psi])[:, None, :]
        ez = np.array([0, 0, 1.0])[:, None, None]
        return ur * er + up * ep + uz * ez

    psi = 2 * np.pi * np.arange(12) / 12
    for deriv, d in ((False, ""), (True, "d")):
        assert np.max(np.abs(kin._local(q, psi, deriv) - direct(psi, d))) < 1e-14
    step = 1e-3
    d1 = (direct(psi - 2 * step) - 8 * direct(psi - step) + 8 * direct(psi + step)
          - direct(psi + 2 * step)) / (12 * step)
    d2 = (-direct(psi - 2 * step) + 16 * direct(psi - step) - 30 * direct(psi)
          + 16 * direct(psi + step) - direct(psi + 2 * step)) / (12 * step**2)
    assert np.max(np.abs(kin._local(q, psi, False, 1) - d1)) < 1e-8
    assert np.max(np.abs(kin._local(q, psi, False, 2) - d2)) < 1e-6


def test_unit_matrices_hold_the_conservative_symmetries_to_round_off():
    # The spin's inertial terms come from a kinetic energy: the gyroscopic matrix is
    # skew and the centrifugal stiffness symmetric, exactly.  With exact kinematic
    # derivatives both hold to round-off (observed 7e-16, 3e-16 of the largest
    # entry); the finite differences left 6e-13 and 1.3e-9 (25 deg, 6 shapes).
    # Bound 1e-13.
    b = mb.membrane_build(25.0, n_shapes=3, n_elements=8)
    G, K, M = b.poly["G"], b.poly["K_cf"], b.poly["M"]
    tr = lambda X: np.swapaxes(X, -1, -2)  # noqa: E731
    assert np.max(np.abs(G + tr(G))) <= 1e-13 * np.max(np.abs(G))
    assert np.max(np.abs(K - tr(K))) <= 1e-13 * np.max(np.abs(K))
    assert np.max(np.abs(M - tr(M))) <= 1e-13 * np.max(np.abs(M))
