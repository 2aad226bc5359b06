"""The 8-DOF linear model: structure, limiting cases, forms, constructors, bad input."""

import math
import types
import warnings

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from rotornet_ctrl import dynamics as dyn
from rotornet_ctrl.constants import G0
from rotornet_ctrl.errors import OffEquilibriumWarning
from rotornet_ctrl.dynamics import _generated as gen
from rotornet_ctrl.dynamics.model import _assemble


@pytest.fixture(scope="module")
def cond():
    return dyn.FlightCondition.report_default(cg_height=0.3)


def _match(a, b):
    """Pair two eigenvalue sets (optimal assignment); return the paired arrays."""
    cost = np.abs(a[:, None] - b[None, :])
    i, j = linear_sum_assignment(cost)
    return a[i], b[j]


def _cx(A):
    n = A.shape[-1] // 2
    return A[..., :n, :n] + 1j * A[..., n:, :n]


# -- structure ---------------------------------------------------------------
def test_mass_matrix_symmetric_positive_definite(cond):
    M = dyn.matrices(cond).M
    # symmetric exactly (the generated entries are the same expressions)
    assert np.array_equal(M, M.T)
    assert np.linalg.eigvalsh(M).min() > 0


def test_mass_matrix_is_the_rigid_body_inertia_when_all_tilts_agree(cond):
    """Translate everything by x and tilt all bodies together: M gives the total mass.

    A uniform lateral translation is x_p = 1 with everything else 0: kinetic
    energy (1/2) m_tot, so M[x_p, x_p] = payload + hub + net outboard of the ring.
    """
    M = dyn.matrices(cond).M
    assert M[0, 0] == pytest.approx(float(cond.total_mass), rel=1e-13)


def test_gyroscopic_matrix_skew_and_proportional_to_spin(cond):
    G1 = dyn.matrices(cond).G
    G2 = dyn.matrices(cond.rebalanced(spin_rate=2 * cond.spin_rate)).G
    assert np.array_equal(G1, -G1.T)
    assert np.abs(G1).max() > 0
    # rounding only: the generated G is linear in Omega
    assert np.allclose(G2, 2 * G1, rtol=1e-13, atol=1e-13 * np.abs(G1).max())


def test_two_plane_block_structure(cond):
    """Real matrices have the form [[P, -Q], [Q, P]] (tilt vectors keep the planes symmetric)."""
    lm = dyn.matrices(cond)
    for A in (lm.M, lm.D, lm.G, lm.K, lm.Kc):
        np.testing.assert_array_equal(A[4:, 4:], A[:4, :4])
        np.testing.assert_array_equal(A[:4, 4:], -A[4:, :4])


# -- limiting cases ---------------------------------------------------------
def _net_block_eigs(lm):
    """Eigenvalues of the net tilt alone (payload and hub clamped), complex form."""
    i = dyn.COORDINATES.index("eta_x")
    M = _cx(lm.M)[..., i, i]
    C = _cx(lm.velocity)[..., i, i]
    K = _cx(lm.stiffness)[..., i, i]
    disc = np.sqrt(C * C - 4 * M * K + 0j)
    return np.array([(-C + disc) / (2 * M), (-C - disc) / (2 * M)])


def test_flat_net_flaps_at_exactly_one_per_rev():
    """Aerodynamics and preloads off, b = 0, flat, hub and payload held: 0 and 2/rev.

    A rigid generator hinged on the spin axis flaps at exactly 1/rev in the rotating
    frame; seen from the non-rotating frame the tilt has roots 0 and 2i Omega.
    beta = 0 lies outside FlightCondition's range, so the generated arguments are
    built directly.
    """
    c = dyn.FlightCondition.report_default()
    args = dict(zip(gen.ARGUMENTS, c.generated_arguments(), strict=True))
    args.update(b=0.0, beta=0.0, qbar=0.0, a_d=0.0)
    args.update(zip(("Mn0", "Mn1", "Mn2"),
                    dyn.net_generator_moments(c.design, c.net_mass, c.net_radius, 0.0),
                    strict=True))
    lm = _assemble([np.asarray(args[n]) for n in gen.ARGUMENTS])
    lam = np.sort_complex(_net_block_eigs(lm))
    Om = args["Omega"]
    assert np.abs(lam - np.array([0.0, 2j * Om])).max() < 1e-9 * Om
    rotating = lam - 1j * Om  # X_rot = X e^{-i Omega t}
    assert np.allclose(np.abs(rotating.imag), Om, rtol=1e-9)


@pytest.mark.parametrize("beta_deg, b_over_R", [(10.0, 0.0), (25.0, 0.075), (40.0, 0.2)])
def test_coned_net_flap_frequency_closed_form(beta_deg, b_over_R):
    """Cone held at beta, no aerodynamics or deceleration, hub and payload clamped.

    Each generator flaps independently in the rotating frame with
    nu^2 = cos(2 beta) + b cos(beta) Mn1 / Mn2 (centrifugal stiffness of a rigid
    rod hinged at radius b), so the non-rotating roots are i Omega (1 +/- nu).
    cos(2 beta) < 1: the coned net's first flap frequency falls below 1/rev (Fig 35).
    This is the flap-only net (``net_tilt="flap"``): the held cone's constraint is a
    hinge moment about the tangent, which a cyclic flap does no work against.  (With
    the rigid tilt a held, unbalanced cone has no such natural constraint: the
    constraint moment works through the lead-lag turn's second-order form, so the
    rigid-tilt closed form below uses a balanced cone.)
    """
    c0 = dyn.FlightCondition.report_default(net_tilt="flap")
    c = c0.replace(coning=math.radians(beta_deg), hub_radius=b_over_R * c0.net_radius,
                   dynamic_pressure=0.0, deceleration=0.0)
    Mn0, Mn1, Mn2 = c.net_moments
    nu = math.sqrt(math.cos(2 * c.coning) + c.hub_radius * math.cos(c.coning) * Mn1 / Mn2)
    lam = np.sort_complex(_net_block_eigs(dyn.matrices(c)))
    Om = c.spin_rate
    expect = np.sort_complex(np.array([1j * Om * (1 - nu), 1j * Om * (1 + nu)]))
    assert np.abs(lam - expect).max() < 1e-9 * Om


@pytest.mark.parametrize("beta_deg", [10.0, 25.0, 40.0])
def test_rigid_tilt_net_at_zero_hub_radius_is_a_gimballed_newtonian_gyro(beta_deg):
    """Rigid tilt (the default), b = 0, balanced cone, hub and payload clamped.

    With b = 0 the lead-lag turn makes the net mode an exact rigid rotation of the
    cone about its apex: a gyro on a gimbal at the hub centre.  Written out by hand
    (complex form, eta = eta_x + i eta_y):

    * transverse inertia about the apex A = Mn2 (cos^2(beta)/2 + sin^2(beta)),
      polar inertia C = Mn2 cos^2(beta) (generator at s carries radius s cos beta);
      gyroscopic term -i Omega C (the torque-free nutation i Omega C/A: 2/rev flat);
    * no centrifugal stiffness (a rigid rotation leaves Omega^2 |d r/d psi|^2 alone);
    * deceleration field on the cone's mass centre Mn1 sin(beta)/Mn0 aft of the apex:
      -a_d Mn1 sin(beta);
    * Newtonian moment about the apex, p = rho (V_rel . n)^2, dA = s cos(beta) ds dpsi,
      r x n = -s e_psi, V_rel . n = -u cos(beta) + u sin(beta) w.e_psi + s w'.e_psi for
      a rotation vector w: stiffness 4 pi qbar cos^2(beta) sin(beta) A2 and damping
      4 pi (qbar/u) cos^2(beta) A3.

    Roots of A lambda^2 + (d_a - i Omega C) lambda + (k_a - a_d Mn1 sin beta) = 0.
    The balance (from_equilibrium) makes the generators' second-order form drop out.
    Tolerance 1e-9 Omega: both sides are closed forms evaluated in double precision
    (observed ~3e-16).
    """
    c0 = dyn.FlightCondition.report_default()
    assert c0.net_tilt == "rigid"
    kw = {f: getattr(c0, f) for f in (
        "payload_mass", "payload_inertia", "cg_height", "hub_stiffness", "hub_damping",
        "hub_polar_inertia", "hub_transverse_inertia", "hub_mass", "net_mass", "net_radius")}
    c = dyn.FlightCondition.from_equilibrium(math.radians(beta_deg), c0.spin_rate,
                                             speed=c0.speed, hub_radius=0.0, **kw)
    be, Om = float(c.coning), float(c.spin_rate)
    q, a_d, u = float(c.dynamic_pressure), float(c.deceleration), float(c.speed)
    Mn0, Mn1, Mn2 = (float(x) for x in c.net_moments)
    A2, A3 = float(c.area_moments[2]), float(c.area_moments[3])
    inertia = Mn2 * (math.cos(be) ** 2 / 2 + math.sin(be) ** 2)
    polar = Mn2 * math.cos(be) ** 2
    k_a = 4 * math.pi * q * math.cos(be) ** 2 * math.sin(be) * A2
    d_a = 4 * math.pi * q / u * math.cos(be) ** 2 * A3
    expect = np.sort_complex(np.roots([inertia, d_a - 1j * Om * polar,
                                       k_a - a_d * Mn1 * math.sin(be)]))
    lam = np.sort_complex(_net_block_eigs(dyn.matrices(c)))
    assert np.abs(lam - expect).max() < 1e-9 * Om
    # and it is not the flap-only net's answer (which adds the coning softening)
    flap = np.sort_complex(_net_block_eigs(dyn.matrices(c.replace(net_tilt="flap"))))
    assert np.abs(flap - expect).max() > 1e-2 * Om


def test_hub_stiffness_to_infinity_gives_hub_locked_model(cond):
    """Eigenvalues converge to those of the model without hub tilt, error ~ 1/k_h."""
    locked = dyn.hub_locked(dyn.matrices(cond))
    M, C, K = _cx(locked.M), _cx(locked.velocity), _cx(locked.stiffness)
    n = M.shape[0]
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    ref = np.linalg.eigvals(A)
    errs = []
    for k in (1e10, 1e11, 1e12):
        ev = dyn.complex_form(cond.replace(hub_stiffness=k, hub_damping=0.0)).eigenvalues()
        ev = ev[np.argsort(np.abs(ev))][:n * 2]  # drop the hub mode (|lambda| ~ sqrt(k))
        a, b = _match(ev, ref)
        errs.append(np.abs(a - b).max() / np.abs(ref).max())
    assert errs[-1] < 1e-7
    # first-order convergence in 1/k_h: each decade of k cuts the error 10x
    # (measured 0.1000 +/- 1e-4; the bounds allow for rounding at k = 1e12)
    assert 0.08 < errs[1] / errs[0] < 0.12 and 0.08 < errs[2] / errs[1] < 0.12


def test_translation_root_and_path_root(cond):
    """An exact zero root (lateral position) and the real 'path' root near -N g / u.

    With the flight speed held fixed a sideslip decays as the drag turns with the
    relative wind, lambda ~ -D / (m u) = -a_d / u: an artefact of the fixed
    speed, not a mode.  1 % tolerance: the gyroscopic coupling to the slow modes
    moves it slightly (measured 0.14 %, mostly a tiny whirl frequency).
    """
    ev = dyn.complex_form(cond).eigenvalues()
    assert np.abs(ev).min() < 1e-9
    target = -float(cond.deceleration) / float(cond.speed)
    near = ev[np.argmin(np.abs(ev - target))]
    assert abs(near - target) < 1e-2 * abs(target)


# -- real and complex forms --------------------------------------------------
def test_complex_eigenvalues_with_conjugates_equal_real_ones(cond):
    A, _, _ = dyn.first_order(cond)
    real = np.linalg.eigvals(A)
    cplx = dyn.complex_form(cond).real_eigenvalues()
    a, b = _match(real, cplx)
    scale = np.maximum(np.abs(a), 1e-3 * np.abs(a).max())
    assert (np.abs(a - b) / scale).max() < 1e-9


def test_complex_transfer_equals_real_transfer(cond):
    """Gyro response to a hub moment: the complex form's G(s) matches the real MIMO one.

    For the rotationally symmetric plant, U = u_x + i u_y gives Y = G_c(s) U; the
    real 2x2 block is [[Re, -Im], [Im, Re]] of G_c(s) at real s (here s = 0.3i... is
    avoided: compare at a real s, where both are real-analytic).
    """
    A, B, C = dyn.first_order(cond)
    cm = dyn.complex_form(cond)
    s = 0.7
    Gr = C[:2] @ np.linalg.solve(s * np.eye(16) - A, B)
    Gc = (cm.C @ np.linalg.solve(s * np.eye(8) - cm.A, cm.B))[0, 0]
    expect = np.array([[Gc.real, -Gc.imag], [Gc.imag, Gc.real]])
    assert np.allclose(Gr, expect, rtol=1e-9, atol=1e-12 * np.abs(expect).max())


def test_complex_form_never_handed_to_python_control(cond):
    """python-control 0.10 drops imaginary parts with only a ComplexWarning."""
    import control

    cm = dyn.complex_form(cond)
    assert isinstance(cm.A, np.ndarray) and np.iscomplexobj(cm.A)
    assert np.abs(cm.A.imag).max() > 0
    # the hazard the design avoids: complex -> StateSpace warns and loses Im
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(np.exceptions.ComplexWarning):
            control.ss(cm.A, cm.B, cm.C, np.zeros((1, 1)))
    sys = dyn.state_space(cond)
    assert not np.iscomplexobj(sys.A)
    assert np.allclose(np.sort_complex(sys.poles()), np.sort_complex(np.linalg.eigvals(
        dyn.first_order(cond)[0])))


def test_state_space_names(cond):
    sys = dyn.state_space(cond)
    assert tuple(sys.state_labels) == dyn.STATE_NAMES
    assert tuple(sys.input_labels) == dyn.INPUTS
    assert tuple(sys.output_labels) == dyn.OUTPUTS + dyn.STATE_NAMES
    assert sys.nstates == 16 and len(dyn.STATE_NAMES) == 16
    # the gyro reads the payload tilt
    C = np.asarray(sys.C)
    assert C[0, dyn.STATE_NAMES.index("alpha_x")] == 1.0
    assert C[1, dyn.STATE_NAMES.index("alpha_y")] == 1.0


def test_state_space_rejects_batches(cond):
    with pytest.raises(ValueError, match="single flight condition"):
        dyn.state_space(cond.replace(cg_height=np.array([0.1, 0.2])))


def test_vectorised_build_equals_loop(cond):
    hs = np.linspace(-0.5, 1.5, 5)
    bs = np.array([0.3, 0.5, 0.7, 0.9, 1.1])
    batch = cond.rebalanced(cg_height=hs, hub_radius=bs)
    lmb = dyn.matrices(batch)
    A, B, C = dyn.first_order(batch)
    cm = dyn.complex_form(batch)
    assert lmb.M.shape == (5, 8, 8) and A.shape == (5, 16, 16) and cm.A.shape == (5, 8, 8)
    for i in range(5):
        one = cond.rebalanced(cg_height=float(hs[i]), hub_radius=float(bs[i]))
        np.testing.assert_allclose(lmb.K[i], dyn.matrices(one).K, rtol=1e-14, atol=0)
        np.testing.assert_allclose(A[i], dyn.first_order(one)[0], rtol=1e-12, atol=1e-12)


# -- constructors ------------------------------------------------------------
def test_report_default_is_consistent():
    c = dyn.FlightCondition.report_default()
    hinge, axial = c.equilibrium_residuals()
    assert abs(hinge) < 1e-12 and abs(axial) < 1e-12
    # Table 1 (computer): 11.9 g at the temperature peak, u = 21 500 ft/s
    assert float(c.load_factor) == pytest.approx(11.9, rel=1e-12)
    assert float(c.speed) == pytest.approx(21500 * 0.3048, rel=1e-12)
    # W/A = 1 lb/ft^2 with A = 2000 ft^2: R = sqrt(2000/pi) ft
    assert float(c.net_radius) == pytest.approx(math.sqrt(2000 / math.pi) * 0.3048, rel=1e-12)
    # drag / total mass = the deceleration (the axial balance)
    assert float(c.drag()) == pytest.approx(float(c.total_mass * c.deceleration), rel=1e-12)


def test_from_equilibrium_hinge_balance_closed_form():
    """Rigid-generator hinge balance, written out by hand (per unit azimuth):

    2 qbar cos^2(b) int s (b + s cos beta) ds = Omega^2 sin(beta) int s (b + s cos beta) dm
    + a_d cos(beta) int s dm, each per 2 pi of azimuth.
    """
    c = dyn.FlightCondition.report_default(coning=math.radians(18.0))
    Mn0, Mn1, Mn2 = c.net_moments
    A0, A1, A2, A3 = c.area_moments
    b, be, Om = c.hub_radius, c.coning, c.spin_rate
    lhs = 2 * c.dynamic_pressure * math.cos(be) ** 2 * (b * A1 + math.cos(be) * A2) * 2 * math.pi
    rhs = (Om**2 * math.sin(be) * (b * Mn1 + math.cos(be) * Mn2)
           + c.deceleration * math.cos(be) * Mn1)
    assert lhs == pytest.approx(rhs, rel=1e-12)


def test_from_trajectory_point_uses_coning_spin_speed():
    res = types.SimpleNamespace(beta_b=np.radians([10.0, 20.0, 30.0]),
                                omega=np.array([30.0, 40.0, 50.0]),
                                u=np.array([7000.0, 6500.0, 5000.0]))
    d = dyn.FlightCondition.report_default()
    veh = dict(payload_mass=d.payload_mass, payload_inertia=d.payload_inertia,
               cg_height=0.2, hub_radius=d.hub_radius, hub_stiffness=d.hub_stiffness,
               hub_damping=d.hub_damping, hub_polar_inertia=d.hub_polar_inertia,
               hub_transverse_inertia=d.hub_transverse_inertia, hub_mass=d.hub_mass,
               net_mass=d.net_mass, net_radius=d.net_radius)
    c = dyn.FlightCondition.from_trajectory_point(res, 1, **veh)
    assert float(c.coning) == res.beta_b[1] and float(c.spin_rate) == 40.0
    assert float(c.speed) == 6500.0
    assert max(abs(x) for x in c.equilibrium_residuals()) < 1e-12
    with pytest.raises(ValueError, match="index"):
        dyn.FlightCondition.from_trajectory_point(res, 3, **veh)


def test_net_moments_from_the_net_model():
    """Mn_k = m_R R^k sum_j C(k,j) (-b/R)^(k-j) radial_moment(j, b/R)."""
    c = dyn.FlightCondition.report_default()
    R, b, m = c.net_radius, c.hub_radius, c.net_mass
    from scipy.integrate import quad

    x_a = c.design.truncation_radius_over_Rref() / c.design.effective_radius_over_Rref()
    for k, Mk in enumerate(c.net_moments):
        # direct quadrature of (r - b)^k dm/dr over [b, a] and [a, R] (the tab jump)
        def f(x, k=k):
            return ((x * R - b) ** k) * c.design.mass_per_radius(x) * m

        direct = quad(f, b / R, x_a, limit=200)[0] + quad(f, x_a, 1.0)[0]
        assert Mk == pytest.approx(direct, rel=1e-7)  # quad tolerance at the sqrt-like rise


def test_load_factor_property():
    c = dyn.FlightCondition.report_default()
    assert float(c.load_factor) == pytest.approx(float(c.deceleration) / G0)


# -- bad input ---------------------------------------------------------------
@pytest.mark.parametrize("field, value", [
    ("payload_mass", -1.0), ("payload_inertia", -5.0), ("hub_polar_inertia", -1.0),
    ("hub_transverse_inertia", -1.0), ("hub_mass", -2.0), ("net_mass", 0.0),
    ("coning", 0.0), ("coning", math.pi / 2), ("coning", -0.1), ("spin_rate", 0.0),
    ("dynamic_pressure", -1.0), ("speed", 0.0), ("hub_stiffness", -1.0),
    ("cg_height", float("nan")),
])
def test_bad_input_names_the_parameter(field, value):
    c = dyn.FlightCondition.report_default()
    with pytest.raises(ValueError, match=field):
        c.replace(**{field: value})


def test_bad_array_element_is_reported():
    c = dyn.FlightCondition.report_default()
    with pytest.raises(ValueError, match="spin_rate"):
        c.replace(spin_rate=np.array([10.0, 0.0]))


def test_hub_radius_must_be_inside_net():
    c = dyn.FlightCondition.report_default()
    with pytest.raises(ValueError, match="hub_radius"):
        c.replace(hub_radius=float(c.net_radius) * 1.01)


def test_column_load_about_the_hub(cond):
    """Tilting payload and hub together about the hub centre: the stiffness falls by N m_P g h.

    The motion v = (x_p = -h theta, alpha = theta) keeps the hub centre fixed.  Its
    stiffness v^T K_tot v is linear in the cg height h with slope exactly
    -a_d m_P (the column load of CR-247 Section IX): the deceleration field on hub
    and net, +a_d (m_h + Mn0), plus the Newtonian forces, -D, with D = a_d m_tot.
    """
    hs = np.array([-1.0, 0.0, 0.7, 1.9])
    lm = dyn.matrices(cond.replace(cg_height=hs))
    K = lm.stiffness
    i_x, i_a = dyn.COORDINATES.index("x_p"), dyn.COORDINATES.index("alpha_x")
    kv = K[:, i_a, i_a] - hs * (K[:, i_x, i_a] + K[:, i_a, i_x]) + hs**2 * K[:, i_x, i_x]
    slope = np.polyfit(hs, kv, 1)[0]
    curv = np.polyfit(hs, kv, 2)[0]
    expect = -float(cond.deceleration) * float(cond.payload_mass)
    assert slope == pytest.approx(expect, rel=1e-9)
    assert abs(curv) < 1e-9 * abs(expect)


def test_without_aerodynamics_the_system_is_conservative(cond):
    """No pressure, no damper: no circulatory terms, and the eigenvalues of the complex
    form come in pairs (lambda, -conj(lambda)) (gyroscopic conservative system).
    Without pressure the cone is off equilibrium on purpose (a structural check of the
    matrices, not a flight state): the rigid-tilt condition warns."""
    with pytest.warns(OffEquilibriumWarning, match="hinge-moment residual"):
        c = cond.replace(dynamic_pressure=0.0, hub_damping=0.0)
    lm = dyn.matrices(c)
    assert np.abs(lm.Kc).max() == 0.0 and np.abs(lm.D).max() == 0.0
    ev = dyn.complex_form(c).eigenvalues()
    a, b = _match(ev, -np.conj(ev))
    assert np.abs(a - b).max() < 1e-9 * np.abs(ev).max()


def test_aerodynamic_damping_of_lateral_velocity(cond):
    """Newtonian cone in sideslip: lateral force per lateral velocity = D tan^2(beta) / u.

    The pressure on a cone element depends on the normal velocity; a sideslip v
    changes V.n by -v sin(beta) cos(psi); integrated, the lateral force is
    -(D / u) tan^2(beta) v.  (The path root -a_d/u also involves the vehicle
    turning into the relative wind, through the attitude terms.)
    """
    lm = dyn.matrices(cond)
    D = float(cond.drag())
    expect = D * math.tan(float(cond.coning)) ** 2 / float(cond.speed)
    assert lm.D[0, 0] == pytest.approx(expect, rel=1e-12)


def test_flat_cone_drag_coefficient_is_newtonian():
    """beta -> 0: C_D = 2 on the annulus b..R (Newtonian flat disk, CR-247 eq 4)."""
    c = dyn.FlightCondition.report_default(coning=1e-6)
    R, b = float(c.net_radius), float(c.hub_radius)
    cd = float(c.drag()) / (float(c.dynamic_pressure) * math.pi * R**2)
    assert cd == pytest.approx(2 * (1 - (b / R) ** 2), rel=1e-10)


def test_no_steady_cone_is_a_computation_error():
    """A net-dominated vehicle with its mass at the rim: the deceleration field's hinge
    moment outweighs the pressure's, so no dynamic pressure holds the cone."""
    from rotornet_ctrl.errors import ComputationError
    from rotornet_ctrl.net import NetDesign

    d = dyn.FlightCondition.report_default()
    heavy_rim = NetDesign(tip_mass_ratio=50.0)
    with pytest.raises(ComputationError, match="no steady cone"):
        dyn.FlightCondition.from_equilibrium(
            math.radians(5.0), 40.0, speed=6000.0, payload_mass=1e-3, payload_inertia=1e-3,
            cg_height=0.0, hub_radius=d.hub_radius, hub_stiffness=1e6, hub_damping=0.0,
            hub_polar_inertia=0.0, hub_transverse_inertia=0.0, hub_mass=0.0,
            net_mass=d.net_mass, net_radius=d.net_radius, design=heavy_rim)


def test_fields_that_do_not_broadcast_are_rejected():
    c = dyn.FlightCondition.report_default()
    with pytest.raises(ValueError, match="broadcast"):
        c.replace(cg_height=np.zeros(3), hub_radius=np.full(4, 0.5))
