"""The generic stability machinery against systems with closed-form answers.

Independent of the Rotornet model: a spinning symmetric rigid body on a tilt
spring (nutation and precession frequencies in closed form), a Jeffcott rotor
with rotating (internal) damping (closed-form whirl-instability threshold), and a
two-link column with an elastic base (closed-form divergence load), plus the
root locus of a damped oscillator and python-control's own root locus.
"""

import math

import numpy as np
import pytest

from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.stability import boundary as bd
from rotornet_ctrl.stability import loci, modes, tracking

J = np.array([[0.0, 1.0], [-1.0, 0.0]])


def same_roots(a, b, atol):
    """Whether two root sets are equal as multisets (optimal matching, max distance)."""
    from scipy.optimize import linear_sum_assignment

    a = np.asarray(a, complex).ravel()
    b = np.asarray(b, complex).ravel()
    if a.size != b.size:
        return False
    d = np.abs(a[:, None] - b[None, :])
    r, c = linear_sum_assignment(d)
    return bool(d[r, c].max() <= atol)


# --- a spinning symmetric rigid body: I_t th'' +- I_p Omega th' + k th = 0 ---------------

def gyro_body(It, Ip, omega, k):
    """Real two-plane form (theta_x, theta_y) and complex form Theta = th_x + i th_y."""
    M = It * np.eye(2)
    G = Ip * omega * J
    K = k * np.eye(2)
    A = modes.first_order_form(M, None, K, G)
    # I_t Theta'' - i I_p Omega Theta' + k Theta = 0
    Ac = np.array([[0.0, 1.0], [-k / It, 1j * Ip * omega / It]])
    return A, Ac


def gyro_closed_form(It, Ip, omega, k):
    """Whirl frequencies (rad/s) from -I_t w^2 + I_p Omega w + k = 0: (nutation, precession).

    Nutation is the root with the sign of the spin (forward whirl).
    """
    disc = math.sqrt((Ip * omega) ** 2 + 4 * It * k)
    s = math.copysign(1.0, omega)
    return s * (Ip * abs(omega) + disc) / (2 * It), s * (Ip * abs(omega) - disc) / (2 * It)


@pytest.mark.parametrize("omega", [5.0, -5.0, 40.0])
def test_gyroscopic_body_nutation_precession(omega):
    It, Ip, k = 2.0, 3.0, 50.0
    A, Ac = gyro_body(It, Ip, omega, k)
    w_nut, w_prec = gyro_closed_form(It, Ip, omega, k)
    wc = modes.eigenvalues(Ac)
    # Undamped: the roots are i*omega exactly; 1e-9 relative is LAPACK roundoff on 2x2.
    assert np.allclose(wc.real, 0.0, atol=1e-9 * abs(w_nut))
    assert np.allclose(np.sort(wc.imag), np.sort([w_nut, w_prec]), rtol=1e-10)
    # Real form = complex-form roots with their conjugates.
    wr = modes.eigenvalues(A)
    both = np.concatenate([wc, wc.conj()])
    assert same_roots(wr, both, 1e-9 * abs(w_nut))
    # And complex_to_real gives the same real system's spectrum.
    assert same_roots(modes.eigenvalues(modes.complex_to_real(Ac)), wr, 1e-9 * abs(w_nut))
    # Mode records of the complex form: nutation whirls with the spin, precession against.
    w, v = modes.eigen(Ac)
    recs = modes.modes_from_eigen(w, v, ["Theta"], omega=omega, complex_form=True)
    by_whirl = {m.whirl: m for m in recs}
    assert set(by_whirl) == {"forward", "backward"}
    assert by_whirl["forward"].frequency_rad_s == pytest.approx(abs(w_nut), rel=1e-10)
    assert by_whirl["backward"].frequency_rad_s == pytest.approx(abs(w_prec), rel=1e-10)
    assert by_whirl["forward"].frequency_per_rev == pytest.approx(abs(w_nut / omega), rel=1e-10)


def test_free_gyroscope_nutation_at_inertia_ratio_per_rev():
    # k = 0: nutation at (I_p / I_t) cycles/rev, precession at 0 (a neutral root).
    It, Ip, omega = 2.0, 3.0, 10.0
    _, Ac = gyro_body(It, Ip, omega, 0.0)
    w, v = modes.eigen(Ac)
    recs = modes.modes_from_eigen(w, v, ["Theta"], omega=omega, complex_form=True)
    fwd = [m for m in recs if m.whirl == "forward"][0]
    assert fwd.frequency_per_rev == pytest.approx(Ip / It, rel=1e-12)
    neutral = [m for m in recs if m.whirl == "real"][0]
    assert abs(neutral.eigenvalue) < 1e-12
    assert neutral.damping_ratio == 0.0


def test_damped_oscillator_record():
    m, c, k = 2.0, 0.6, 18.0
    A = modes.first_order_form([[m]], [[c]], [[k]])
    w, v = modes.eigen(A)
    (rec,) = modes.modes_from_eigen(w, v, ["x"], omega=3.0)
    zeta = c / (2 * math.sqrt(k * m))
    wn = math.sqrt(k / m)
    assert rec.damping_ratio == pytest.approx(zeta, rel=1e-12)
    assert rec.frequency_rad_s == pytest.approx(wn * math.sqrt(1 - zeta**2), rel=1e-12)
    assert rec.frequency_per_rev == pytest.approx(wn * math.sqrt(1 - zeta**2) / 3.0, rel=1e-12)
    assert rec.time_to_half_s == pytest.approx(math.log(2) / (zeta * wn), rel=1e-12)
    assert rec.time_to_double_s is None and rec.stable


def test_shape_phase_and_energy():
    # Two equal masses, coupled: in-phase and anti-phase modes, equal energy split.
    M = np.eye(2)
    K = np.array([[2.0, -1.0], [-1.0, 2.0]])
    w, v = modes.eigen(modes.first_order_form(M, None, K))
    recs = modes.modes_from_eigen(w, v, ["a", "b"], mass_diag=[1.0, 1.0])
    low, high = recs
    assert low.frequency_rad_s == pytest.approx(1.0, rel=1e-12)
    assert high.frequency_rad_s == pytest.approx(math.sqrt(3.0), rel=1e-12)
    ph_low = {e.coordinate: e.phase_deg for e in low.shape}
    ph_high = {e.coordinate: e.phase_deg for e in high.shape}
    assert abs(ph_low["a"] - ph_low["b"]) % 360 == pytest.approx(0.0, abs=1e-8)
    assert abs(ph_high["a"] - ph_high["b"]) % 360 == pytest.approx(180.0, abs=1e-8)
    assert low.energy(["a"]) == pytest.approx(0.5, abs=1e-12)


# --- Jeffcott rotor with internal (rotating) damping -----------------------------------

def jeffcott(m, k, ce, ci, omega):
    omega = np.asarray(omega, float)
    ce = np.asarray(ce, float)
    shape = np.broadcast_shapes(omega.shape, ce.shape)
    M = np.broadcast_to(m * np.eye(2), shape + (2, 2))
    D = (np.broadcast_to(ce, shape) + ci)[..., None, None] * np.eye(2)
    K = np.broadcast_to(k * np.eye(2), shape + (2, 2))
    Kc = (ci * np.broadcast_to(omega, shape))[..., None, None] * J
    return modes.first_order_form(M, D, K, None, Kc)


def test_jeffcott_threshold_by_boundary_search():
    m, k, ci = 1.0, 100.0, 0.2
    wn = math.sqrt(k / m)

    def indicator(Om, ce):
        return modes.max_real_part(jeffcott(m, k, ce, ci, Om))

    om_grid = np.linspace(5.0, 40.0, 8)
    ce_grid = np.linspace(0.01, 0.3, 7)
    # Tolerances: 1e-4 rad/s and 1e-5 N s/m are far below the grid steps, so the
    # check against the closed form can be 2x the tolerance (bisection midpoint
    # error is tol/2; the other factor covers roundoff in the indicator's sign).
    b = bd.find_boundary(indicator, om_grid, ce_grid, 1e-4, 1e-5, "spin", "ce")
    assert b.x.size > 4
    om_cr = wn * (1 + b.y / ci)
    ys = b.along == "y"
    xs = b.along == "x"
    assert np.all(np.abs(b.x[xs] - om_cr[xs]) < 2e-4)
    # Along ce lines: ce_cr = ci (Omega / wn - 1).
    ce_cr = ci * (b.x[ys] / wn - 1)
    assert np.all(np.abs(b.y[ys] - ce_cr) < 2e-5)
    # Unstable on the high-spin side, stable at more external damping.
    assert np.all(b.unstable_above[xs])
    assert not np.any(b.unstable_above[ys])


def test_jeffcott_whirl_locus_crosses_at_threshold():
    m, k, ce, ci = 1.0, 100.0, 0.05, 0.2
    wn = math.sqrt(k / m)
    om = np.linspace(1.0, 30.0, 59)
    cl = loci.campbell(lambda o: jeffcott(m, k, ce, ci, o), om)
    # The growing branch is a forward whirl at wn; it crosses where the closed form says.
    j = int(np.argmax(cl.roots[-1].real))
    branch = cl.roots[:, j]
    om_x = bd.first_crossing(om, branch.real)
    # The locus is sampled every 0.5 rad/s but Re(lambda) is linear in Omega here
    # ((ci Omega - (ce + ci) wn) / (2 m wn) to first order in damping), so linear
    # interpolation is exact to second order in the damping: 1e-3 relative.
    assert om_x == pytest.approx(wn * (1 + ce / ci), rel=1e-3)
    assert np.allclose(np.abs(branch.imag), wn, rtol=1e-3)
    # Continuity: no jump larger than the step would allow.
    assert np.max(np.abs(np.diff(branch))) < 0.1


# --- a two-link column on an elastic base: divergence in closed form --------------------

def column(kb, P, k2=1.0, L=1.0, m=1.0, c=0.05, spin_coupling=0.0):
    """theta1, theta2 per plane; base spring kb, joint spring k2, dead load P.

    Two planes with an optional gyroscopic coupling, to show that gyroscopic terms
    leave a damped system's divergence load where the static stiffness puts it.
    """
    kb = np.asarray(kb, float)
    P = np.asarray(P, float)
    shape = np.broadcast_shapes(kb.shape, P.shape)
    kb = np.broadcast_to(kb, shape)
    P = np.broadcast_to(P, shape)
    K1 = np.zeros(shape + (2, 2))
    K1[..., 0, 0] = kb + k2 - P * L
    K1[..., 0, 1] = K1[..., 1, 0] = -k2
    K1[..., 1, 1] = k2 - P * L
    M1 = m * L**2 * np.array([[4.0 / 3.0, 0.5], [0.5, 1.0 / 3.0]])
    Z = np.zeros(shape + (2, 2))
    K = np.block([[K1, Z], [Z, K1]])
    M = np.broadcast_to(np.kron(np.eye(2), M1), shape + (4, 4))
    D = np.broadcast_to(c * np.eye(4), shape + (4, 4))
    G = np.broadcast_to(spin_coupling * np.kron(J, np.eye(2)), shape + (4, 4))
    return modes.first_order_form(M, D, K, G)


def column_critical_load(kb, k2=1.0, L=1.0):
    s = kb + 2 * k2
    return (s - np.sqrt(s * s - 4 * kb * k2)) / (2 * L)


@pytest.mark.parametrize("spin_coupling", [0.0, 0.7])
def test_column_divergence_boundary_and_brute_force(spin_coupling):
    def indicator(kb, P):
        return modes.max_real_part(column(kb, P, spin_coupling=spin_coupling))

    kb_grid = np.array([0.5, 1.0, 2.0, 4.0])
    P_grid = np.linspace(0.0, 1.0, 11)
    tol = 1e-4
    b = bd.find_boundary(indicator, kb_grid, P_grid, 1e-3, tol, "kb", "P", lines="y")
    kx, Pc = b.critical_y()
    assert np.array_equal(kx, kb_grid)
    # Closed form within the bisection tolerance (tol/2 midpoint error; the rest
    # is margin for the indicator's roundoff near its zero).
    assert np.allclose(Pc, column_critical_load(kb_grid), atol=tol)
    # Monotone: a stiffer base carries a larger load (the Fig 37 trend with hub radius).
    assert np.all(np.diff(Pc) > 0)
    # Brute-force fine grid: first crossing of the sampled indicator.
    P_fine = np.linspace(0.0, 1.0, 2001)
    for kb, pc in zip(kb_grid, Pc, strict=False):
        pb = bd.first_crossing(P_fine, indicator(np.full_like(P_fine, kb), P_fine))
        # Fine step 5e-4; linear interpolation of a kinked max-real-part is good to
        # about one step.
        assert pb == pytest.approx(pc, abs=5e-4 + tol)


def test_kth_largest_indicator_counts_unstable_roots():
    w = np.array([[0.1 + 1j, 0.1 - 1j, -2.0, 0.5], [-0.1, -0.2, 0.3, -1.0]])
    assert bd.kth_largest_real_part(w, 1).tolist() == [0.5, 0.3]
    assert bd.kth_largest_real_part(w, 2).tolist() == [0.1, -0.1]
    with pytest.raises(ValueError, match="k = 0"):
        bd.kth_largest_real_part(w, 0)


# --- tracking ----------------------------------------------------------------------------

def test_tracking_keeps_branches_through_a_frequency_crossing():
    p = np.linspace(0.5, 1.5, 41)  # omega_2 sweeps through omega_1 = 1
    K = np.zeros((p.size, 2, 2))
    K[:, 0, 0] = 1.0
    K[:, 1, 1] = p**2
    A = modes.first_order_form(np.broadcast_to(np.eye(2), K.shape), None, K)
    lc = loci.parameter_locus(lambda _: A, p, "p", "rad/s")
    up = lc.roots.imag > 0
    # Exactly one branch stays at 1 rad/s all along, one follows p.
    fixed = [j for j in range(4) if np.allclose(np.abs(lc.roots[:, j].imag), 1.0, atol=1e-9)]
    moving = [j for j in range(4) if np.allclose(np.abs(lc.roots[:, j].imag), p, atol=1e-9)]
    assert len(fixed) == 2 and len(moving) == 2
    assert up.shape == lc.roots.shape


def test_mac_limits():
    rng = np.random.default_rng(5)
    V = rng.normal(size=(6, 3)) + 1j * rng.normal(size=(6, 3))
    m = tracking.mac(V, V * (2 - 1j))
    assert np.allclose(np.diag(m), 1.0, atol=1e-12)
    assert np.all((m >= 0) & (m <= 1 + 1e-12))


# --- root loci -------------------------------------------------------------------------

def oscillator_plant(m=1.0, k=4.0):
    import control

    A = [[0.0, 1.0], [-k / m, 0.0]]
    B = [[0.0], [1.0 / m]]
    C = [[0.0, 1.0]]  # rate output: u = -g x' is a damper of g N s/m
    return control.ss(A, B, C, [[0.0]], inputs=["u"], outputs=["v"], states=["x", "xd"])


def test_root_locus_zero_gain_is_open_loop_and_matches_closed_form():
    import control

    sys = oscillator_plant()
    g = np.linspace(0.0, 6.0, 31)
    rl = loci.gain_root_locus(sys, g)
    assert same_roots(rl.poles[0], sys.poles(), 1e-12)
    # m s^2 + g s + k = 0
    for gi, row in zip(g, rl.poles, strict=False):
        exact = np.roots([1.0, gi, 4.0])
        # 1e-6: a double root at g = 4 is only determined to sqrt(eps) ~ 1e-8 by
        # either route, times the root's scale (2 rad/s), with margin.
        assert same_roots(row, exact, 1e-6)
    # python-control's polynomial route agrees, and so does control.feedback.
    pc = loci.siso_root_locus(sys, g, "u", "v")
    assert same_roots(pc.poles[0], sys.poles(), 1e-10)
    for i in (5, 20, 30):
        fb = control.feedback(sys, g[i]).poles()
        assert same_roots(rl.poles[i], fb, 1e-8)
        assert same_roots(pc.poles[i], fb, 1e-6)


def test_two_plane_rotated_gain_is_complex_gain():
    # Gyroscopic body with a tilt actuator in both planes, gain k e^{i phi}: the
    # real-form loop with the plane rotation equals the complex loop k e^{i phi}.
    import control

    It, Ip, om, ks = 2.0, 3.0, 10.0, 5.0
    A, Ac = gyro_body(It, Ip, om, ks)
    B = np.zeros((4, 2))
    B[2, 0] = B[3, 1] = 1.0 / It
    C = np.zeros((2, 4))
    C[0, 0] = C[1, 1] = 1.0
    sys = control.ss(A, B, C, np.zeros((2, 2)))
    phi = math.radians(90.0)
    gains = np.array([0.0, 1.0, 3.0])
    rl = loci.gain_root_locus(sys, gains, loci.plane_rotation(phi))
    for k, row in zip(gains, rl.poles, strict=False):
        # complex loop: It Th'' - i Ip om Th' + (ks + k e^{i phi}) Th = 0
        Acl = np.array([[0.0, 1.0], [-(ks + k * np.exp(1j * phi)) / It, 1j * Ip * om / It]])
        wc = modes.eigenvalues(Acl)
        assert same_roots(row, np.concatenate([wc, wc.conj()]), 1e-9)


# --- bad input -------------------------------------------------------------------------

def test_bad_inputs():
    with pytest.raises(ValueError, match="square"):
        modes.eigenvalues(np.zeros((2, 3)))
    with pytest.raises(ValueError, match="non-finite"):
        modes.eigenvalues([[np.nan]])
    with pytest.raises(ValueError, match="x_grid"):
        bd.find_boundary(lambda x, y: x, [1.0, 0.0], [0.0, 1.0], 1e-3, 1e-3)
    with pytest.raises(ValueError, match="y_tol"):
        bd.find_boundary(lambda x, y: x, [0.0, 1.0], [0.0, 1.0], 1e-3, 0.0)
    with pytest.raises(ValueError, match="feedback_matrix"):
        loci.gain_root_locus(oscillator_plant(), [0.0, 1.0], np.eye(2))
    with pytest.raises(ValueError, match="input"):
        loci.gain_root_locus(oscillator_plant(), [0.0], inputs=["nope"])
    with pytest.raises(ValueError, match="spin_rates"):
        loci.campbell(lambda o: o, [0.0, 1.0])
    with pytest.raises(ComputationError, match="singular"):
        modes.first_order_form(np.zeros((2, 2)), None, np.eye(2))
