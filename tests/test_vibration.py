"""Net vibration modes (CR-247 Section IX, Figs 33-36, eq 62).

Independent references: the exact closed form of the flat isotensoid
(:func:`isotensoid_out_of_plane_exact`, derived in its docstring from the
energies in the fibre-angle coordinate), eq (62) itself, exact rigid-body
solutions (tilt at 1/rev, rotation about the spin axis at 0), the coned solver's
flat limit, and the report's qualitative statements (Fig 34's hub shear, Fig 35's
sub-1/rev flapping).
"""

import json
import math

import numpy as np
import pytest

from rotornet_ctrl.cli import main
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.vibration import (
    eq62_frequency_per_rev,
    isotensoid_out_of_plane_exact,
    net_modes,
)


@pytest.fixture(scope="module")
def coned30():
    # CR-247 Fig 35: the standard net coned to ~30 deg at the hub (Fig 7 shape), with the
    # report's hub ring b/R = 0.15 (Sections II and X; the default)
    return net_modes("standard", coning_deg=30.0, n_modes=8)


# ---------------------------------------------------------------- eq 62


def test_eq62_b_to_zero_is_exactly_one_per_rev():
    # Rigid tilt W = r is an exact solution at 1/rev (Section IX); the FE model
    # contains it exactly up to the quadrature/eigen-solver rounding (1e-8).
    m = net_modes("isotensoid", 0.0, n_modes=1)
    assert abs(m.first_out_of_plane_per_rev - 1.0) < 1e-8
    assert isotensoid_out_of_plane_exact(0.0) == 1.0
    assert eq62_frequency_per_rev(0.0) == 1.0


@pytest.mark.parametrize("b", [0.005, 0.01, 0.02, 0.03])
def test_eq62_slope_at_small_hub(b):
    # Eq (62): omega_bar - 1 = b/(pi R) to first order; the issue asks for the
    # increment to agree within 3 % at b/R <= 0.03 (the O(b^2) term is 2.5 % at 0.03).
    m = net_modes("isotensoid", b, n_modes=1)
    inc = m.first_out_of_plane_per_rev - 1.0
    assert abs(inc / (b / math.pi) - 1.0) < 0.03


def test_eq62_slope_limit_is_one_over_pi():
    # Richardson extrapolation of the increment ratio to b -> 0 from two small b
    # (error O(b)): the limit must be 1/pi to 0.2 %.
    f = [net_modes("isotensoid", b, n_modes=1).first_out_of_plane_per_rev for b in (0.002, 0.004)]
    s1, s2 = (f[0] - 1) / 0.002, (f[1] - 1) / 0.004
    assert abs((2 * s1 - s2) * math.pi - 1.0) < 2e-3


@pytest.mark.parametrize("b", [0.0, 0.05, 0.15, 0.3])
@pytest.mark.parametrize("n", [1, 2, 3])
def test_fe_matches_isotensoid_closed_form(b, n):
    # Second method: the exact solution in the fibre angle (k = (2m+1) pi/(pi - 2 gamma_b)).
    # Quadratic elements at 48 elements: eigenvalue error ~ h^4 ~ 1e-8; 1e-6 allows it.
    m = net_modes("isotensoid", b, harmonic=n, n_modes=3)
    fe = [f for f, k in zip(m.frequencies_per_rev, m.kinds, strict=True) if k == "out-of-plane"]
    ex = [isotensoid_out_of_plane_exact(b, n, j) for j in range(3)]
    np.testing.assert_allclose(fe, ex, rtol=1e-6)


def test_standard_net_rigid_tilt_and_faster_rise():
    # Any flat prestress in radial equilibrium has W = r at 1/rev when b = 0
    # (the truncated net with its tab load included); DESIGN.md: the truncated,
    # tabbed net rises faster than eq 62.
    m0 = net_modes("standard", 0.0, n_modes=1)
    assert abs(m0.first_out_of_plane_per_rev - 1.0) < 1e-7
    m = net_modes("standard", 0.03, n_modes=1)
    assert m.first_out_of_plane_per_rev - 1.0 > 1.1 * (eq62_frequency_per_rev(0.03) - 1.0)


# ---------------------------------------------------------------- convergence


def test_mesh_convergence():
    # Quadratic elements: eigenvalue error ~ h^4 for smooth modes; the in-plane
    # mode has a hub shear layer and converges more slowly.  Each halving of h
    # must cut the change by > 8x (out-of-plane) and > 4x (in-plane), and the
    # default mesh (48) must be within 1e-4 relative of the 96-element result.
    res = {ne: net_modes("standard", 0.15, n_modes=1, n_elements=ne) for ne in (12, 24, 48, 96)}
    for attr, ratio in (("first_out_of_plane_per_rev", 8.0), ("first_in_plane_per_rev", 4.0)):
        f = [getattr(res[ne], attr) for ne in (12, 24, 48, 96)]
        d = np.abs(np.diff(f))
        assert d[1] * ratio < d[0] and d[2] * ratio < d[1], (attr, f)
        assert abs(f[2] - f[3]) / f[3] < 1e-4
    # the coupled coned problem (30 deg): the default mesh within 1e-4 of 96 elements
    c = [net_modes("standard", 0.15, coning_deg=30.0, n_modes=4, n_elements=ne)
         .first_flapping_per_rev for ne in (12, 24, 48, 96)]
    d = np.abs(np.diff(c))
    assert d[2] < d[1] < d[0] and abs(c[2] - c[3]) / c[3] < 1e-4, c


# ---------------------------------------------------------------- rigid bodies, flat/coned


def test_rigid_rotation_about_axis_is_neutral_flat_and_coned():
    # n = 0, b = 0: rotation about the spin axis is a symmetry, so a zero
    # frequency whenever the prestress, centrifugal and pressure loads are in
    # equilibrium; for the coned net this checks the coned solver's shape,
    # tension and pressure against this model's variational equilibrium.
    # Tolerance 1e-3 cycles/rev (lambda^2 ~ 1e-6 of the spin's square).
    for kw in ({"coning_deg": 0.0}, {"coning_deg": 30.0}):
        m = net_modes("standard", 0.0, harmonic=0, n_modes=4, **kw)
        assert m.frequencies_per_rev[0] < 1e-3, kw


def test_coned_limit_reproduces_flat():
    # Second path: the coned solver at a tiny hub angle against the closed-form
    # flat prestress.  The coupling is O(beta), the frequency shift O(beta): at
    # 0.001 deg the first modes agree to 1e-4 relative.
    flat = net_modes("standard", 0.15, n_modes=2)
    cone = net_modes("standard", 0.15, coning_deg=1e-3, n_modes=6)
    np.testing.assert_allclose(cone.first_flapping_per_rev, flat.first_out_of_plane_per_rev,
                               rtol=1e-4)
    np.testing.assert_allclose(cone.first_tangential_per_rev, flat.first_in_plane_per_rev,
                               rtol=1e-4)


def test_coned_30_first_flapping_below_one_per_rev(coned30):
    # CR-247 Fig 35: "the frequency of the first flapping mode is below one cycle
    # per revolution" for the ~30 deg coned net; the flat net is above 1/rev.
    assert coned30.coned
    assert coned30.first_flapping_per_rev < 1.0
    assert net_modes("standard", 0.15, n_modes=1).first_out_of_plane_per_rev > 1.0
    # Section IX: coning couples in-plane and out-of-plane motion.
    i = coned30.index_of_first("flapping")
    assert 0.5 < coned30.normal_fraction[i] < 0.999
    assert np.all(coned30.growth_over_spin == pytest.approx(0.0, abs=1e-6))


def test_newtonian_pressure_stiffness_raises_flapping(coned30):
    # p ~ cos^2(beta) (eq 4) falls as a generator tilts back: a restoring
    # aerodynamic stiffness that the fixed-magnitude follower preload lacks, so the
    # first flapping frequency must rise (at 30 deg with b/R = 0.15: 0.679 -> 0.746, still
    # below 1/rev; with the former b/R = 0.075 it rose from 0.988 past 1/rev).
    newt = net_modes("standard", 0.15, coning_deg=30.0, n_modes=8, pressure_model="newtonian")
    assert newt.first_flapping_per_rev > coned30.first_flapping_per_rev
    assert newt.first_flapping_per_rev == pytest.approx(0.7456, abs=1e-3)
    assert newt.pressure_model == "newtonian"


# ---------------------------------------------------------------- in-plane (Fig 34)


def _shear_strain(m, j):
    # engineering in-plane shear of the shape: u_theta,r - u_theta/r + u_r,theta/r
    r = m.r_over_R
    U, V = m.shapes[j, 0], m.shapes[j, 1]
    n = m.harmonic
    sel = ~m.on_tab & (r > 0)
    r, U, V = r[sel], U[sel], V[sel]
    return r, np.gradient(V, r) - V / r + n * U / r


def test_first_in_plane_mode_shears_at_hub_and_stiffens_with_hub_radius():
    # Fig 34 text: large shear strain near the hub, fibres nearly radial there;
    # its frequency is raised by a larger fibre angle at the hub (larger b).
    m = net_modes("isotensoid", 0.075, n_modes=2)
    j = m.index_of_first("in-plane")
    r, g = _shear_strain(m, j)
    assert r[np.argmax(np.abs(g))] < 0.2
    f = [net_modes("isotensoid", b, n_modes=1).first_in_plane_per_rev for b in (0.03, 0.075, 0.15)]
    assert f[0] < f[1] < f[2]


def test_fibre_modulus_enters_in_plane_only():
    # Flat net: the out-of-plane problem sees only the prestress (exactly independent
    # of E), the in-plane one the fibre extension too: its first mode rises with
    # E/s (the hub shear layer narrows as sqrt(s/E) but stiffens).
    lo = net_modes("isotensoid", 0.075, n_modes=1, modulus_over_stress=100.0)
    hi = net_modes("isotensoid", 0.075, n_modes=1, modulus_over_stress=1000.0)
    assert lo.first_out_of_plane_per_rev == pytest.approx(hi.first_out_of_plane_per_rev, rel=1e-12)
    assert hi.first_in_plane_per_rev > 2 * lo.first_in_plane_per_rev


def test_hub_radius_for_fig33_caption_frequency():
    # Inverse problem used for the Fig 33 caption (1.26 cycles/rev): the FE root
    # against the closed form inverted by hand, k = sqrt(2 f^2 - 1),
    # gamma_b = (pi/2)(1 - 1/k), b/R = sin(gamma_b); tolerance = the root tolerance.
    from rotornet_ctrl.vibration import hub_radius_for_frequency

    k = math.sqrt(2 * 1.26**2 - 1)
    exact = math.sin(math.pi / 2 * (1 - 1 / k))
    assert hub_radius_for_frequency(1.26, "isotensoid", n_elements=16, tol=1e-7) == \
        pytest.approx(exact, abs=1e-6)
    with pytest.raises(ValueError, match="target_per_rev"):
        hub_radius_for_frequency(0.9, "isotensoid", n_elements=8)


# ---------------------------------------------------------------- bad input


@pytest.mark.parametrize("kw, word", [
    ({"net": "kite"}, "net"),
    ({"hub_radius_over_R": -0.1}, "hub_radius_over_R"),
    ({"hub_radius_over_R": 0.95}, "hub_radius_over_R"),
    ({"harmonic": -1}, "harmonic"),
    ({"harmonic": 1.5}, "harmonic"),
    ({"coning_deg": -5.0}, "coning_deg"),
    ({"coning_deg": 60.0}, "coning_deg"),
    ({"coning_deg": float("nan")}, "coning_deg"),
    ({"n_elements": 2}, "n_elements"),
    ({"n_modes": 0}, "n_modes"),
    ({"modulus_over_stress": 0.5}, "modulus_over_stress"),
    ({"coning_deg": 10.0, "loading": 0.1}, "loading"),
    ({"net": "isotensoid", "coning_deg": 10.0}, "isotensoid"),
    ({"pressure_model": "piston"}, "pressure_model"),
])
def test_bad_input_names_parameter(kw, word):
    with pytest.raises(ValueError, match=word):
        net_modes(**kw)


def test_coned_properties_refuse_flat_names(coned30):
    with pytest.raises(ValueError, match="first_flapping_per_rev"):
        coned30.first_out_of_plane_per_rev  # noqa: B018


def test_eq62_bad_input():
    with pytest.raises(ValueError, match="hub_radius_over_R"):
        eq62_frequency_per_rev(1.5)
    with pytest.raises(ValueError, match="mode"):
        isotensoid_out_of_plane_exact(0.1, 1, -1)


def test_missing_kind_raises():
    m = net_modes("isotensoid", 0.075, n_modes=1)
    with pytest.raises(ComputationError):
        m._first("flapping")


# ---------------------------------------------------------------- CLI


def test_cli_json_flat(capsys):
    assert main(["modes", "--net", "isotensoid", "--hub-radius", "0.05", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in ("first_out_of_plane_per_rev", "first_in_plane_per_rev", "eq62_per_rev",
                "hub_radius_over_R", "modes", "shapes", "coning_deg", "coning_rad"):
        assert key in out
    assert out["first_out_of_plane_per_rev"] == pytest.approx(isotensoid_out_of_plane_exact(0.05),
                                                              rel=1e-6)
    assert "first_flapping_per_rev" not in out
    assert len(out["shapes"]["modes"]) == len(out["modes"])


def test_cli_json_coned(capsys, coned30):
    assert main(["modes", "--coning", "30", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["first_flapping_per_rev"] == pytest.approx(coned30.first_flapping_per_rev, rel=1e-9)
    assert "first_out_of_plane_per_rev" not in out
    assert out["coning_rad"] == pytest.approx(math.radians(30.0))


def test_cli_text_and_bad_input(capsys):
    assert main(["modes", "--net", "standard"]) == 0
    text = capsys.readouterr().out
    assert "out-of-plane" in text and "eq (62)" in text
    assert main(["modes", "--hub-radius", "2"]) == 2
    assert "hub_radius_over_R" in capsys.readouterr().err


def test_sparse_shift_invert_matches_dense_eigen_solve():
    # Two solvers for the same gyroscopic pencil: shift-invert Arnoldi (used for
    # n_wanted) against dense QZ.  Agreement to 1e-8 (both near machine precision
    # on well-separated real eigenvalues of a 600-state problem).
    from rotornet_ctrl.net import STANDARD_NET, solve_coned_at_beta
    from rotornet_ctrl.vibration import modes as vm
    from rotornet_ctrl.vibration.fem import assemble, build_mesh, solve_quadratic

    sol = solve_coned_at_beta(math.radians(20.0), STANDARD_NET)
    regions = vm._coned_regions(sol, 24, vm.DEFAULT_MODULUS_OVER_STRESS)
    mesh = build_mesh(regions)
    mats = assemble(regions, mesh, 1)
    dense, _ = solve_quadratic(mats.M, mats.H, mats.K)
    sparse, _ = solve_quadratic(mats.M, mats.H, mats.K, n_wanted=6)
    np.testing.assert_allclose(np.sort(sparse[:6].real), np.sort(dense[:6].real), atol=1e-8)


# ---------------------------------------------------------------- the report's hub (b/R = 0.15)


def test_default_hub_is_the_reports_fifteen_percent(capsys):
    # CR-247 Section II: a clamp ring "having a diameter of perhaps fifteen percent of the
    # disk diameter"; Section X: "about fifteen percent of the rotor diameter": b/R = 0.15.
    assert net_modes("standard", n_modes=1).hub_radius_over_R == 0.15
    assert net_modes("isotensoid", n_modes=1).hub_radius_over_R == 0.15
    assert main(["modes", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["hub_radius_over_R"] == 0.15
    # other hubs stay available
    assert main(["modes", "--hub-radius", "0.075", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["hub_radius_over_R"] == 0.075


def test_eq62_against_the_exact_flat_isotensoid_at_the_reports_hub():
    # Eq (62) at b/R = 0.15: 1 + 0.15/pi = 1.04775.  The exact flat isotensoid, inverted by
    # hand (gamma_b = asin(b/R), k = pi/(pi - 2 gamma_b), f^2 = (1 + k^2)/2), is 1.05434: eq 62
    # (first order in b) underestimates the increment over 1/rev by 12 % at this hub (it was
    # 6 % at b/R = 0.075).  FE at 48 elements against the hand formula: 1e-6 (h^4 error).
    b = 0.15
    g = math.asin(b)
    k = math.pi / (math.pi - 2 * g)
    exact = math.sqrt((1 + k * k) / 2)
    assert exact == pytest.approx(1.054342, abs=1e-6)
    assert eq62_frequency_per_rev(b) == pytest.approx(1 + b / math.pi, rel=1e-15)
    fe = net_modes("isotensoid", b, n_modes=1).first_out_of_plane_per_rev
    assert fe == pytest.approx(exact, rel=1e-6)
    assert (exact - 1) / (b / math.pi) == pytest.approx(1.138, abs=0.001)


def test_fig33_caption_1_26_compared_with_figs_33_and_34_at_the_reports_hub():
    # The transcription prints 1.26 cycles/rev beside Fig 33; it may belong to Fig 34.  At
    # b/R = 0.15 neither first mode is within the stated 5 % (FIG33_MATCH_TOLERANCE): the
    # out-of-plane mode is 1.054 (isotensoid, exact) / 1.072 (standard), modulus-free, so
    # 1.26 cannot be Fig 33's; the in-plane one is 0.791 / 1.109 at E/s_ref = 250 and reaches
    # 1.26 at E/s_ref ~ 509 / 312 (checked by re-solving at that modulus, to 1e-5).
    from rotornet_ctrl.vibration import FIG33_MATCH_TOLERANCE, fig33_caption_comparison

    c = fig33_caption_comparison()
    assert c["hub_radius_over_R"] == 0.15 and FIG33_MATCH_TOLERANCE == 0.05
    assert c["matches"] == []
    assert c["isotensoid"]["out_of_plane_per_rev"] == pytest.approx(
        isotensoid_out_of_plane_exact(0.15), rel=1e-6)
    for net in ("standard", "isotensoid"):
        for kind in ("out_of_plane_per_rev", "in_plane_per_rev"):
            assert abs(c[net][kind] / 1.26 - 1) > FIG33_MATCH_TOLERANCE, (net, kind)
        e = c[net]["modulus_over_stress_for_in_plane"]
        m = net_modes(net, 0.15, n_modes=1, modulus_over_stress=e)
        assert m.first_in_plane_per_rev == pytest.approx(1.26, rel=1e-5)
        assert m.first_out_of_plane_per_rev == pytest.approx(c[net]["out_of_plane_per_rev"],
                                                             rel=1e-12)
    assert c["standard"]["in_plane_per_rev"] == pytest.approx(1.1091, abs=1e-4)
    assert c["isotensoid"]["in_plane_per_rev"] == pytest.approx(0.7906, abs=1e-4)
    assert 250 < c["standard"]["modulus_over_stress_for_in_plane"] < \
        c["isotensoid"]["modulus_over_stress_for_in_plane"] < 600
    assert "cannot be Fig 33" in c["verdict"]


def test_coned_30_at_the_reports_hub_first_flapping_is_the_forward_wave(coned30):
    # Fig 35 at b/R = 0.15: the first flapping mode is below 1/rev (0.679) as the report
    # says, but it is the forward wave, strongly coupled to in-plane motion (normal KE share
    # 0.62); the backward flapping wave stays just above 1/rev (1.008).  At b/R = 0.075 the
    # backward wave was the one below (0.9885) - the first in-plane mode (0.34 there, 1.11
    # here) then lay far below the flapping ones.  Values to 1e-3 (mesh converged to 1e-4).
    i = coned30.index_of_first("flapping")
    assert coned30.directions[i] == "forward"
    assert coned30.frequencies_per_rev[i] == pytest.approx(0.6786, abs=1e-3)
    assert coned30.normal_fraction[i] == pytest.approx(0.618, abs=0.01)
    back = [f for f, k, d in zip(coned30.frequencies_per_rev, coned30.kinds, coned30.directions,
                                 strict=True) if k == "flapping" and d == "backward"]
    assert back[0] == pytest.approx(1.0083, abs=1e-3)
    old = net_modes("standard", 0.075, coning_deg=30.0, n_modes=4)
    j = old.index_of_first("flapping")
    assert old.directions[j] == "backward" and old.frequencies_per_rev[j] < 1.0
