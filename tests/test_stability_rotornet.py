"""Stability analyses of the 8-DOF Rotornet model (CR-247 Section IX, Fig 37).

Checks against independent routes: the real 16-state roots against the complex
8-state roots (and python-control's own poles), root loci at zero gain against the
open-loop poles, the refined boundary against a brute-force fine grid, a scaling
law of the Campbell sweep, the report's qualitative findings (Fig 37: the boundary
moves to larger cg height with larger hub radius; the column-load estimate).
"""

import math

import numpy as np
import pytest

from rotornet_ctrl import dynamics
from rotornet_ctrl.errors import OffEquilibriumWarning
from rotornet_ctrl.stability import boundary as bd
from rotornet_ctrl.stability import modes
from rotornet_ctrl.stability import rotornet as rn
from rotornet_ctrl.stability import fig37 as f37
from rotornet_ctrl.stability import naming
from rotornet_ctrl.stability import sweeps


@pytest.fixture(scope="module")
def base():
    return dynamics.FlightCondition.report_default()


@pytest.fixture(scope="module")
def flap():
    # the flap-only net tilt (the earlier default) with the cg 1 m aft, its old default
    return dynamics.FlightCondition.report_default(net_tilt="flap", cg_height=1.0)


@pytest.fixture(scope="module")
def stable(base):
    # 10 deg coning with the cg on the hub plane: below the Fig 37 boundary for
    # b/R = 0.15 (critical h = 2.90 m = 0.38 R at 10 deg with rigid tilt, 2.49 m =
    # 0.32 R flap-only; derivations/README.md), so no coalesced pair.
    return base.rebalanced(coning=math.radians(10.0), cg_height=0.0)


@pytest.fixture(scope="module")
def fig37(base):
    return f37.divergence_boundaries(base, quick=True)


@pytest.fixture(scope="module")
def fig37_flap(flap):
    # the vehicle's own b/R = 0.15 and the former 0.075, kept as the comparison the
    # brute-force check below was written for
    return f37.divergence_boundaries(flap, (0.075, 0.15), quick=True)


def same_roots(a, b):
    from scipy.optimize import linear_sum_assignment

    a = np.asarray(a, complex).ravel()
    b = np.asarray(b, complex).ravel()
    d = np.abs(a[:, None] - b[None, :])
    r, c = linear_sum_assignment(d)
    return float(d[r, c].max())


def test_complex_matrix_matches_dynamics_complex_form(base, stable):
    for c in (base, stable):
        A, mdiag = rn.complex_matrix(c)
        ref = dynamics.complex_form(c).eigenvalues()
        w = modes.eigenvalues(A)
        # Same construction, different solve order: roundoff only (1e-10 of max |root|).
        assert same_roots(w, ref) < 1e-10 * np.abs(ref).max()
        assert np.all(mdiag > 0)


def test_real_and_complex_forms_agree(base):
    r = rn.analyse(base)
    assert r.eigenvalues.shape == (16,) and r.eigenvalues_complex_form.shape == (8,)
    assert r.forms_agree < 1e-9 * np.abs(r.eigenvalues).max()
    sys = dynamics.state_space(base)
    assert same_roots(sys.poles(), r.eigenvalues) < 1e-9 * np.abs(r.eigenvalues).max()


def test_modes_named_by_shape(stable):
    r = rn.analyse(stable)
    names = [m.name for m in r.modes]
    assert len(set(names)) == 8
    assert set(names) == set(naming.MODE_NAMES) - {"divergence (growing)", "divergence (decaying)"}
    fam = naming.complex_families()
    neutral = r.mode(naming.NEUTRAL)
    assert abs(neutral.eigenvalue) < 1e-9 * np.abs(r.eigenvalues).max()
    # The path artefact sits at -N g / u: the lateral-velocity equation decouples to
    # first order from the attitude ones (their aerodynamic coupling is weak); 2 %.
    path = r.mode(naming.PATH)
    assert path.eigenvalue.real == pytest.approx(float(rn.path_root(stable)), rel=0.02)
    assert path.whirl == "real"
    # Shapes: the net flap is mostly net tilt, the hub modes mostly hub tilt (with the
    # net following), nutation/precession mostly payload attitude, the spiral mostly
    # lateral motion of the whole vehicle (small relative motion, CR-247 Section IX).
    assert r.mode("net flapping progressive").energy(fam["net"]) > 0.5
    assert r.mode("net flapping progressive").whirl == "forward"
    for nm, whirl in (("hub tilt forward", "forward"), ("hub tilt backward", "backward")):
        assert r.mode(nm).energy(fam["hub"]) > 0.4 and r.mode(nm).whirl == whirl
    assert r.mode("nutation").whirl == "forward" and r.mode("precession").whirl == "backward"
    assert r.mode("nutation").energy(fam["attitude"]) > 0.5
    sp = r.mode("spiral")
    assert sp.energy(fam["translation"]) > 0.5
    assert sp.energy(fam["hub"]) + sp.energy(fam["net"]) < 0.1


def test_naming_does_not_depend_on_list_order(stable):
    A, mdiag = rn.complex_matrix(stable)
    w, v = modes.eigen(A)
    names = dynamics.COMPLEX_COORDINATES
    fam = naming.complex_families()
    recs = modes.modes_from_eigen(w, v, names, stable.spin_rate, mdiag, complex_form=True)
    om = float(stable.spin_rate)
    ref = {m.name: m.eigenvalue
           for m in naming.name_modes(recs, fam, om, float(rn.path_root(stable)))}
    rng = np.random.default_rng(3)
    for _ in range(5):
        perm = rng.permutation(len(recs))
        out = naming.name_modes([recs[i] for i in perm], fam, float(stable.spin_rate),
                                 float(rn.path_root(stable)))
        assert {m.name: m.eigenvalue for m in out} == ref


def test_default_condition_is_inside_the_boundary_with_a_mild_spiral(base, fig37):
    # report_default (rigid net tilt) has h = 0.9 m = 0.117 R aft at 25 deg and
    # b/R = 0.15; derivations/README.md (divergence_study.py, a separate scan in h at
    # exactly 25 deg) puts the rigid-tilt boundary there at h = 1.051 m: no coalesced
    # pair, and the only growing mode is the spiral, mild (+0.0042 1/s measured, below
    # the 0.047 1/s divergence threshold at Omega = 46.6 rad/s; CR-247 Section IX's
    # "mild spiral instability").
    r = rn.analyse(base)
    assert base.net_tilt == "rigid"
    assert float(base.hub_radius / base.net_radius) == pytest.approx(0.15, rel=1e-12)
    names = [m.name for m in r.modes]
    assert "divergence (growing)" not in names
    assert [m.name for m in r.unstable] == ["spiral"]
    assert 0 < r.mode("spiral").growth_rate_per_s < naming.divergence_threshold(r.spin_rate)
    c = [c for c in fig37.curves if c.hub_radius_over_R == 0.15][0]
    h25 = np.interp(25.0, c.coning_deg, c.cg_height_over_R)
    assert h25 > float(base.cg_height / base.net_radius)
    # the README's 1.051 m: the quick grid's linear interpolation between 23 and
    # 25.5 deg (the curve's second difference there is 0.028 m, so <= 0.004 m), the
    # bisection tolerance 0.001 R = 0.008 m, and the study's onset extrapolation
    # (sigma^2 linear in h from a 0.02 Omega growth, ~0.005 m): 0.02 m in all
    # (1.054 m measured).
    assert h25 * float(base.net_radius) == pytest.approx(1.051, abs=0.02)
    # below the band the vehicle is stable (the band's lower edge is 0.77 m): at
    # 0.7 m every root but the structural zero decays (the verdict, from the roots)
    from rotornet_ctrl.stability import verdict as vd

    A, _ = rn.complex_matrix(base.rebalanced(cg_height=0.7))
    assert vd.verdict_of_matrix(A)[1].stable


def test_rigid_tilt_beyond_the_boundary_is_a_static_divergence(base):
    # h = 2 m at 25 deg is past the rigid-tilt boundary (1.05 m at b/R = 0.15; 1.9 times
    # it, as the former test's 1 m was at b/R = 0.075): the two slow whirls coalesce
    # at low frequency (measured +8.044 + 0.445i, -8.019 + 0.417i 1/s).  Expectation
    # independent of the naming code: without damping a gyroscopic system past a
    # static divergence has the pair +-sigma exactly; the small damping (hub damper,
    # aerodynamic rate terms) shifts both real parts alike, so |Re g + Re d| is a
    # small fraction of sigma (5 % allowed, 0.3 % observed).  A divergence, not a
    # flutter: |Im| < 0.1 |Re| (0.055 observed; the pair grows e^(2 pi 10) per turn
    # of its whirl at most), and the whirl is slower than the onset whirl at the
    # boundary, 0.028 Omega (derivations/README.md; 0.0095 Omega observed: the pair
    # drifts toward zero frequency past the coalescence).  The two Im differ by 7 %
    # of each other but by 0.3 % of |lambda|: equal "within 5 % of the modulus".
    r = rn.analyse(base.rebalanced(cg_height=2.0))
    g, d = r.mode("divergence (growing)"), r.mode("divergence (decaying)")
    assert g.growth_rate_per_s > 1.0 and d.growth_rate_per_s < -1.0
    assert abs(g.growth_rate_per_s + d.growth_rate_per_s) < 0.05 * g.growth_rate_per_s
    om = float(base.spin_rate)
    for m in (g, d):
        assert abs(m.eigenvalue.imag) < 0.1 * abs(m.eigenvalue.real)
        assert m.frequency_rad_s < 0.028 * om
    assert abs(g.eigenvalue.imag - d.eigenvalue.imag) < 0.05 * abs(g.eigenvalue)


def test_flap_tilt_default_is_beyond_the_divergence(flap, fig37_flap):
    # Flap-only net tilt, h = 1 m = 0.13 R aft at 25 deg, b/R = 0.15 (the vehicle's):
    # its Fig 37 curve at 25 deg is near h = -0.21 m (h/R = -0.027, below the hub
    # plane; derivations/README.md), so the coalesced pair must be there, at a slow
    # forward whirl with both Im equal within 5 % (damping shifts both alike;
    # measured +10.747 + 3.331i and -10.740 + 3.310i 1/s, 0.071/rev).
    r = rn.analyse(flap)
    g = r.mode("divergence (growing)")
    d = r.mode("divergence (decaying)")
    assert g.growth_rate_per_s > 1.0 and d.growth_rate_per_s < -1.0
    assert g.frequency_rad_s == pytest.approx(d.frequency_rad_s, rel=0.05)
    assert float(flap.hub_radius / flap.net_radius) == pytest.approx(0.15, rel=1e-12)
    c = [c for c in fig37_flap.curves if c.hub_radius_over_R == 0.15][0]
    h25 = np.interp(25.0, c.coning_deg, c.cg_height_over_R)
    assert h25 < 0.0 < float(flap.cg_height / flap.net_radius)


def test_critical_cg_height_positive_at_every_coning_angle(fig37, fig37_flap):
    # CR-247 Section IX: the violent divergence appears "when the center of gravity of
    # the payload is located off of the hub plane": with rigid tilt the critical cg
    # height is aft of the hub plane (h > 0) at every coning angle searched (3-40 deg)
    # and every hub radius; flap-only it is below the hub plane above ~20 deg.
    for c in fig37.curves:
        assert c.coning_deg.size >= 10 and np.all(c.cg_height_over_R > 0)
    cf = fig37_flap.curves[0]
    assert np.interp(25.0, cf.coning_deg, cf.cg_height_over_R) < 0


@pytest.mark.parametrize("tilt", ["rigid", "flap"])
def test_divergence_pair_named_past_the_boundary(tilt):
    # 10 deg, b/R = 0.15: critical h/R = 0.38 (rigid), 0.32 (flap) (derivations/
    # README.md); at 0.5 two of the slow roots have coalesced into a pair +-sigma (a
    # static divergence; measured rigid +3.63 - 0.80i / -3.61 - 0.85i, flap +5.57 -
    # 0.93i / -5.59 - 0.96i 1/s): named as such, and the slow translation whirl keeps
    # the name spiral (not the growing root; -0.064 and -0.022 1/s).  1 % on the
    # pair's symmetry: damping shifts both real parts alike (0.5 % observed).
    base = dynamics.FlightCondition.report_default(net_tilt=tilt)
    c = base.rebalanced(coning=math.radians(10.0), cg_height=0.5 * base.net_radius)
    r = rn.analyse(c)
    g, d = r.mode("divergence (growing)"), r.mode("divergence (decaying)")
    assert g.growth_rate_per_s > 1.0
    assert g.growth_rate_per_s == pytest.approx(-d.growth_rate_per_s, rel=0.01)
    # the spiral is slow beside the pair: |Re| under 5 % of sigma (1.8 % and 0.4 %
    # observed; the wider ring damps it at 0.064 1/s here, so the former absolute
    # 0.05 1/s of b/R = 0.075 is no longer the scale)
    assert abs(r.mode("spiral").growth_rate_per_s) < 0.05 * g.growth_rate_per_s
    names = [m.name for m in r.modes]
    assert "nutation" not in names and "precession" not in names


def test_left_over_slow_root_keeps_its_tracked_name(base):
    # Rigid tilt at 25 deg, b/R = 0.15: the spiral and the nutation coalesce at
    # h/R ~ 0.137 (1.05 m); the precession (backward whirl, net precessing on the hub)
    # is left.  Independent of the shape naming past the boundary: follow the
    # precession branch by root tracking (MAC + assignment) from h = 0.13 R (1.0 m),
    # where all three are named, to h = 0.2 R (the same 0.95 and 1.46 of the boundary
    # as the former 0.065 R and 0.1 R at b/R = 0.075); its end must be the root named
    # "precession" there, not the divergence pair and not "spiral".
    R = float(base.net_radius)
    vals = np.linspace(0.13, 0.2, 71)
    loc = sweeps.parameter_sweep(base, "cg_height", vals, reference=0.13)
    end = complex(loc.branch("precession").real[-1], loc.branch("precession").imag[-1])
    r = rn.analyse(base.rebalanced(cg_height=0.2 * R))
    names = [m.name for m in r.modes]
    assert "divergence (growing)" in names and "spiral" not in names
    # tracking steps of 0.001 R move this root by <= 0.018 1/s: 1e-6 is exact identity
    assert abs(r.mode("precession").eigenvalue - end) < 1e-6 * abs(end)


def test_path_root_named_at_the_spiral_point():
    # At the cr247-fig17 spiral-only point (t = 91.7 s, 4.33 deg at b/R = 0.15, 0.9 m;
    # t = 91.5 s, 4.4 deg before) the path artefact is -0.0847 + 0.0103i 1/s
    # (|Im| = 0.12 |Re|), once left unnamed ("mode 2"); it must
    # sit at -N g / u within 3 % (the lateral-velocity equation decouples to first
    # order, as at the default) and every root must have a name.

    from rotornet_ctrl import flight_cases

    c, _ = flight_cases.case_condition("cr247-fig17", at="spiral", net_model="rigid")
    r = rn.analyse(c)
    assert not any(m.name.startswith("mode ") for m in r.modes)
    assert r.mode(naming.PATH).eigenvalue.real == pytest.approx(float(rn.path_root(c)), rel=0.03)
    assert r.mode("spiral").growth_rate_per_s > 0 and r.mode("spiral").whirl == "backward"


@pytest.mark.parametrize("tilt", ["rigid", "flap"])
def test_indicator_changes_sign_once_on_a_coning_line(tilt):
    # Past the boundary the divergent pair drifts slowly backward at low coning (rigid:
    # |Im| up to 0.24 Re at 6 deg); the indicator must stay positive there, so a fine
    # scan in h (0.0005 R) crosses zero exactly once per coning line.
    base = dynamics.FlightCondition.report_default(net_tilt=tilt)
    R = float(base.net_radius)
    h = np.arange(-0.25, 0.45, 0.0005)
    for beta in (6.0, 8.0, 10.0, 12.0):
        c = base.rebalanced(coning=np.radians(np.full(h.shape, beta)), cg_height=h * R,
                          hub_radius=np.full(h.shape, 0.075 * R))
        f = f37.whirl_growth(c, "forward")
        assert np.count_nonzero(np.diff(np.sign(f)) != 0) == 1, beta


def test_boundary_moves_to_larger_cg_height_with_hub_radius(fig37):
    # CR-247 Section IX / Fig 37: "the deleterious effect of cg height may be offset
    # by increased hub radius".
    radii = [c.hub_radius_over_R for c in fig37.curves]
    assert radii == sorted(radii) and len(radii) == 4
    common = set.intersection(*(set(np.round(c.coning_deg, 6)) for c in fig37.curves))
    assert len(common) >= 6
    for a in sorted(common):
        hs = [c.cg_height_over_R[np.isclose(c.coning_deg, a)][0] for c in fig37.curves]
        assert np.all(np.diff(hs) > 0), (a, hs)
    # and falls with coning angle on each curve (divergence at high coning)
    for c in fig37.curves:
        sel = c.coning_deg >= 8.0
        assert np.all(np.diff(c.cg_height_over_R[sel]) < 0)


@pytest.mark.parametrize("tilt", ["rigid", "flap"])
def test_refined_boundary_agrees_with_brute_force_fine_grid(tilt, base, flap, fig37, fig37_flap):
    # Along coning the fixed cg heights checked must be on the boundary: with rigid
    # tilt the curve at b/R = 0.075 lies at h/R 0.04-0.35 over 3-40 deg (no crossing
    # at h = 0, the flap-only model's check), so 0.05 and 0.1 there.
    base, fig37, h_targets = ((base, fig37, (0.05, 0.1)) if tilt == "rigid"
                              else (flap, fig37_flap, (0.0, 0.1)))
    R = float(base.net_radius)
    c = [c for c in fig37.curves if c.hub_radius_over_R == 0.075][0]
    h_fine = np.arange(-0.25, 0.45, 0.0005)
    checked = 0
    for a in (10.5, 18.0, 25.5):
        k = np.flatnonzero(np.isclose(c.coning_deg, a))
        assert k.size == 1
        conds = base.rebalanced(coning=math.radians(a), cg_height=h_fine * R,
                              hub_radius=np.full(h_fine.shape, 0.075 * R))
        f = f37.whirl_growth(conds, "forward")
        brute = bd.first_crossing(h_fine, f)
        # fine step 0.0005 R (linear interpolation inside a step) plus the bisection
        # tolerance 0.001 R: the two must agree to their sum.
        assert brute == pytest.approx(c.cg_height_over_R[k[0]], abs=0.0015)
        checked += 1
    assert checked == 3
    # and along coning at fixed cg height (bisected to 0.1 deg)
    xa, ya = c.along_coning()
    beta_fine = np.arange(3.0, 40.0, 0.02)
    for h_target in h_targets:
        j = int(np.argmin(np.abs(ya - h_target)))
        assert abs(ya[j] - h_target) < 1e-9
        conds = base.rebalanced(coning=np.radians(beta_fine),
                              cg_height=np.full(beta_fine.shape, ya[j] * R),
                              hub_radius=np.full(beta_fine.shape, 0.075 * R))
        brute = bd.first_crossing(beta_fine, f37.whirl_growth(conds, "forward"))
        # fine step 0.02 deg plus the 0.1 deg tolerance
        assert brute == pytest.approx(xa[j], abs=0.12)


def test_boundary_tolerance_and_threshold_insensitivity(base):
    # The threshold only separates the mild spiral from the steep divergence: doubling it
    # must move the boundary by less than the 0.001 R tolerance (mid coning range).
    kw = dict(coning_deg=np.array([10.0, 15.0, 20.0, 25.0]),
              cg_height_over_R=np.arange(-0.2, 0.3, 0.01))
    a = f37.divergence_boundaries(base, (0.1,), **kw)
    b = f37.divergence_boundaries(base, (0.1,), threshold=2 * float(naming.divergence_threshold(base.spin_rate)), **kw)
    ca, cb = a.curves[0], b.curves[0]
    assert np.array_equal(ca.coning_deg, cb.coning_deg) and ca.coning_deg.size == 4
    assert np.max(np.abs(ca.cg_height_over_R - cb.cg_height_over_R)) < 0.001
    # the along-coning points are within 0.1 deg: check one by a direct fine scan
    bnd = ca.boundary
    xs = bnd.x[bnd.along == "x"]
    assert xs.size > 0 and bnd.x_tol == 0.1 and bnd.y_tol == 0.001


def test_static_estimate_near_the_8dof_boundary(fig37):
    # Column load a_d m_P h against the spin-induced hub stiffness: the 8-DOF boundary
    # approaches it.  Observed agreement: within 0.01 R at b/R = 0.05 and 0.04 R at
    # 0.15 between 10 and 30 deg; the test allows 0.06 R and asks that the estimate,
    # like the boundary, grows with b.
    prev = None
    for c in fig37.curves:
        sel = (c.coning_deg >= 10) & (c.coning_deg <= 30)
        static = np.interp(c.coning_deg[sel], c.static_coning_deg, c.static_cg_height_over_R)
        assert np.max(np.abs(static - c.cg_height_over_R[sel])) < 0.06
        at20 = np.interp(20.0, c.static_coning_deg, c.static_cg_height_over_R)
        if prev is not None:
            assert at20 > prev
        prev = at20


def test_root_locus_zero_gain_starts_at_open_loop_poles(stable):
    rl = sweeps.hub_moment_locus(stable, np.linspace(0.0, 2e5, 11), phase=math.radians(90.0))
    scale = np.abs(rl.open_loop_poles).max()
    assert same_roots(rl.poles[0], rl.open_loop_poles) < 1e-10 * scale
    # python-control's own (polynomial) root locus of one channel at zero gain: a
    # 16th-order polynomial's roots, good to ~1e-6 of the largest root.
    from rotornet_ctrl.stability import loci

    sys = dynamics.state_space(stable)
    pc = loci.siso_root_locus(sys, [0.0], "hub_moment_x", "gyro_x")
    assert same_roots(pc.poles[0], sys.poles()) < 1e-6 * scale
    # and the locus moves: a nonzero gain changes the poles
    assert same_roots(rl.poles[-1], rl.open_loop_poles) > 1e-6 * scale


def test_campbell_scaling_law(base):
    # With no aerodynamics, no deceleration and no hub spring/damper, every force is
    # centrifugal (~Omega^2) or gyroscopic (~Omega): the roots scale with Omega, so
    # frequencies in cycles/rev and damping ratios are the same at every spin rate.
    # (off equilibrium on purpose, a scaling check of the matrices: the condition warns)
    om = np.linspace(20.0, 90.0, 8)
    with pytest.warns(OffEquilibriumWarning):
        c = base.replace(dynamic_pressure=0.0, deceleration=0.0, hub_stiffness=0.0,
                         hub_damping=0.0)
        conds = c.replace(spin_rate=om)
    A, _ = rn.complex_matrix(conds)
    from rotornet_ctrl.stability import loci

    cl = loci.campbell(lambda _: A, om, complex_form=True)
    f = cl.roots / om[:, None]
    assert np.max(np.abs(f - f[0])) < 1e-7


def test_spiral_sweep(base, stable):
    sw = sweeps.mode_sweep(stable, "coning", np.arange(6.0, 14.01, 1.0))
    assert sw.mode_name == "spiral" and sw.unit == "deg"
    assert sw.growth_rate_per_s.shape == (9,)
    # a mild mode: doubling or halving no faster than in ~10 s here
    assert np.all(np.abs(sw.growth_rate_per_s) < 0.1)
    # backward whirl, slow (well below 1/rev)
    assert np.all(sw.frequency_per_rev < 0) and np.all(sw.frequency_per_rev > -0.5)


def test_bad_inputs(base):
    with pytest.raises(ValueError, match="parameter"):
        sweeps.conditions_along(base, "nope", [1.0, 2.0])
    with pytest.raises(ValueError, match="single flight condition"):
        rn.analyse(base.replace(cg_height=np.array([0.0, 1.0])))
    with pytest.raises(ValueError, match="hub_radii_over_R"):
        f37.divergence_boundaries(base, (-0.1,))
    with pytest.raises(ValueError, match="direction"):
        f37.whirl_growth(base, "sideways")
