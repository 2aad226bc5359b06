"""Isotensoid geometry, mass and flat-disk stress (CR-247 Section III, Figs 4-6, eqs 1-3, 21, 47).
"""

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad, solve_ivp

from rotornet_ctrl.net import (
    STANDARD_NET,
    NetDesign,
    cylinder_development,
    fibre_length,
    fibre_path,
    isotensoid_inertia_over_mR2,
    isotensoid_stress,
    isotensoid_weight,
    rim_stress_from_tip_mass_ratio,
    truncated_disk_stress,
    uniform_tip_mass_ratio,
)

REF = tomllib.loads(
    (Path(__file__).resolve().parents[2] / "shared/reference/cr247.toml").read_text()
) if (Path(__file__).resolve().parents[2] / "shared/reference/cr247.toml").exists() else None

# Values of cr247.toml [standard_net], repeated so the tests run on a bare clone.
GAMMA_TIP_DEG = 70
R_OVER_RREF = 0.94
TAB_RATIO = 0.44
TAB_INCREASE = 0.05


def test_reference_values_match_toml():
    if REF is None:
        pytest.skip("shared reference file not present in this checkout")
    sn = REF["standard_net"]
    assert sn["gamma_tip_deg"] == GAMMA_TIP_DEG
    assert sn["R_over_Rref"] == R_OVER_RREF
    assert sn["tip_tab_mass_over_truncated_fiber_mass"] == TAB_RATIO
    assert sn["tip_tab_radius_increase"] == TAB_INCREASE
    # Sections II and X: b/R = clamp diameter / disk diameter = 0.15, the default
    assert sn["hub_radius_over_R"] == STANDARD_NET.hub_radius_over_R


@settings(max_examples=60, deadline=None)
@given(
    omega=st.floats(0.1, 500.0),
    r_ref=st.floats(0.5, 200.0),
    rho=st.floats(100.0, 10000.0),
)
def test_eq3_uniform_stress_any_omega_rref(omega, r_ref, rho):
    # Eq (3) against the flat-disk membrane relations of DESIGN.md: radial
    # equilibrium d(T)/dr - T tan^2(gamma)/r + rho a_f omega^2 r / cos(gamma) = 0
    # with T = s a_f cos(gamma) solved for s at random radii; exact algebra, so
    # 1e-12 relative (rounding only).
    s = isotensoid_stress(rho, omega, r_ref)
    assert s == pytest.approx(0.5 * rho * (omega * r_ref) ** 2, rel=1e-14)
    r = np.linspace(0.05, 0.95, 7) * r_ref
    g = np.arcsin(r / r_ref)
    # for uniform s: dT/dr = -s a_f sin(g) dg/dr, dg/dr = 1/(R_ref cos g)
    a_f = 1.0
    dTdr = -s * a_f * np.sin(g) / (r_ref * np.cos(g))
    hoop = s * a_f * np.cos(g) * np.tan(g) ** 2 / r
    cent = rho * a_f * omega**2 * r / np.cos(g)
    resid = dTdr - hoop + cent
    assert np.max(np.abs(resid / cent)) < 1e-12


def test_uniform_stress_from_membrane_ode_flat_untruncated():
    # Second path: integrate the membrane ODE inward from a rim stress equal to
    # s_ref at r -> R_ref (start just inside, r = 0.999) and check the stress stays
    # s_ref to the integrator's tolerance (rtol 1e-10 -> 1e-8 allowed).
    def rhs(x, y):
        c = math.sqrt(1 - x * x)
        T = y[0]
        return [T * (x / c) ** 2 / x - 2 * x / c]  # T over s_ref a_f, x = r/R_ref

    x0 = 0.999
    sol = solve_ivp(rhs, (x0, 0.01), [math.sqrt(1 - x0**2)], rtol=1e-11, atol=1e-13,
                    dense_output=True)
    xs = np.linspace(0.01, x0, 50)
    s = sol.sol(xs)[0] / np.sqrt(1 - xs**2)
    assert np.max(np.abs(s - 1)) < 1e-8


def test_fibre_path_is_circle_through_origin_with_sin_gamma():
    # Fig 4: the path is a circle of diameter R_ref through the origin; the angle
    # between path and radius satisfies sin(gamma) = r/R_ref. Finite differences on
    # 4001 points: 1e-5 relative.
    x, y = fibre_path(3.0, n=4001)
    cx, cy = 0.0, 1.5  # phase 0: tangent along +x at the origin -> centre on +y
    assert np.max(np.abs(np.hypot(x - cx, y - cy) - 1.5)) < 1e-12
    r = np.hypot(x, y)
    dx, dy = np.gradient(x), np.gradient(y)
    cosang = (x * dx + y * dy) / (r * np.hypot(dx, dy) + 1e-300)
    inner = slice(10, -10)
    gamma = np.arccos(np.clip(cosang[inner], -1, 1))
    assert np.allclose(np.sin(gamma), r[inner] / 3.0, atol=1e-5)
    # arc length = R_ref pi/2 (eq 1)
    length = np.sum(np.hypot(np.diff(x), np.diff(y)))
    assert length == pytest.approx(fibre_length(3.0), rel=1e-6)


def test_weight_eq1():
    # eq (1): W_ref = rho_f g a_f (pi/2) R_ref, exact.
    assert isotensoid_weight(2500.0, 2e-5, 30.0) == pytest.approx(
        2500.0 * 9.80665 * 2e-5 * math.pi / 2 * 30.0, rel=1e-14)


def test_cylinder_development_fig5_eq47():
    c = cylinder_development()
    # eq (47): A_cyl = (pi/2) pi R^2, exact.
    assert c.area_over_Rref2 == pytest.approx(math.pi**2 / 2, rel=1e-14)
    assert c.radius_over_Rref == pytest.approx(1 / math.sqrt(2), rel=1e-14)
    assert c.length_over_Rref == pytest.approx(math.pi / (2 * math.sqrt(2)), rel=1e-14)
    # fibre length preserved: helix length over the cylinder = (pi/2) R_ref
    helix = math.hypot(c.length_over_Rref, 2 * math.pi * c.radius_over_Rref * c.turns_per_fibre)
    assert helix == pytest.approx(math.pi / 2, rel=1e-14)
    # the square pattern maximises the area over helix angles (area ~ sin 2 gamma)
    for g in (0.3, 0.6, 1.0, 1.3):
        assert cylinder_development(g).area_over_Rref2 < c.area_over_Rref2


def test_standard_net_radii_and_tab_ratio():
    d = STANDARD_NET
    assert d.gamma_tip == pytest.approx(math.radians(GAMMA_TIP_DEG))
    # Section III: R/R_ref = 0.94 (sin 70 deg = 0.9397, the report rounds to 2 digits)
    assert d.truncation_radius_over_Rref() == pytest.approx(R_OVER_RREF, abs=0.005)
    assert d.effective_radius_over_Rref() == pytest.approx(
        d.truncation_radius_over_Rref() * (1 + TAB_INCREASE), rel=1e-14)
    # tab / truncated-fibre mass: the report says 0.44; our tab model (annular
    # sectors of the net's areal density at a, out to 1.05 a) gives 0.403.
    # Tolerance 10 % (the issue's) because the report's tab shape is not given.
    assert d.tab_mass_ratio() == pytest.approx(TAB_RATIO, rel=0.10)
    # hub ring: "a diameter of perhaps fifteen percent of the disk diameter" (Section II),
    # "about fifteen percent of the rotor diameter" (Section X): b/R = 0.15 (radius over
    # radius is diameter over diameter)
    assert d.hub_radius_over_R == 0.15


def test_mass_per_radius_integrates_to_one_and_moments():
    for d in (STANDARD_NET, NetDesign(math.radians(60), 0.1, 0.1),
              NetDesign(math.radians(70), 0.05, 0.075, tip_mass_ratio=0.8)):
        a = d.truncation_radius_over_Rref() / d.effective_radius_over_Rref()
        # quad to 1e-10: the integrand is smooth on each side of a
        tot = quad(d.mass_per_radius, 0, a, limit=200)[0] + quad(d.mass_per_radius, a, 1)[0]
        assert tot == pytest.approx(1.0, abs=1e-9)
        assert d.radial_moment(0, 0.0) == pytest.approx(1.0, abs=1e-12)
        for k in (1, 2, 3):
            b = d.hub_radius_over_R
            num = (quad(lambda x: x**k * d.mass_per_radius(x), b, a, limit=200)[0]
                   + quad(lambda x: x**k * d.mass_per_radius(x), a, 1)[0])
            assert d.radial_moment(k) == pytest.approx(num, rel=1e-9)


def test_isotensoid_inertia_eq21():
    # eq (21): I = 0.5 m_R R^2 for the (untruncated) isotensoid disk, exact
    # (Gauss-Legendre quadrature: 1e-13).
    assert isotensoid_inertia_over_mR2() == pytest.approx(0.5, abs=1e-13)
    d = NetDesign(gamma_tip=math.pi / 2, tab_radius_increase=0.0, hub_radius_over_R=0.0)
    assert d.radial_moment(2) == pytest.approx(0.5, abs=1e-13)


def test_fig6_truncated_disk_stress_behaviour():
    g = math.radians(70)
    a = math.sin(g)
    x = np.linspace(0, a, 101)
    # uniform when the tip force equals the truncated fibre's (s_a = s_ref): exact
    assert np.allclose(truncated_disk_stress(x, g, 1.0), 1.0, atol=1e-14)
    # the uniform point tip mass gives s_a = s_ref
    assert rim_stress_from_tip_mass_ratio(uniform_tip_mass_ratio(g), g) == pytest.approx(1.0)
    heavy = truncated_disk_stress(x, g, 1.5)
    light = truncated_disk_stress(x, g, 0.5)
    assert heavy[-1] == pytest.approx(1.5) and light[-1] == pytest.approx(0.5)
    assert np.all(np.diff(heavy) > 0) and np.all(np.diff(light) < 0)
    # centre approaches s_ref: within (1 - a^2) |s_a - 1| = 0.117 * 0.5 of it
    for s in (heavy, light):
        assert abs(s[0] - 1) <= (1 - a * a) * 0.5 + 1e-14
    # no tips: hub stress = rho omega^2 a^2/2 = a^2 s_ref (sources.md)
    assert truncated_disk_stress(0.0, g, 0.0) == pytest.approx(a * a, rel=1e-14)


def test_fig6_closed_form_matches_membrane_ode():
    # Second method: integrate the flat membrane ODE inward from the rim stress.
    g = math.radians(70)
    a = math.sin(g)
    for sa in (0.3, 0.79, 1.0, 1.7):
        def rhs(x, y):
            c2 = 1 - x * x
            return [y[0] * x / c2 - 2 * x / math.sqrt(c2)]
        sol = solve_ivp(rhs, (a, 0.01), [sa * math.cos(g)], rtol=1e-11, atol=1e-13,
                        dense_output=True)
        xs = np.linspace(0.01, a, 40)
        s_ode = sol.sol(xs)[0] / np.sqrt(1 - xs**2)
        assert np.allclose(s_ode, truncated_disk_stress(xs, g, sa), rtol=1e-8)


def test_standard_net_rim_stress_from_tabs():
    # tab centrifugal force over the uniform-stress tip force: for sector tabs
    # (2/3)((1.05)^3 - 1) a^2 / cos^2(gamma_tip) ... computed in closed form here.
    d = STANDARD_NET
    a = d.truncation_radius_over_Rref()
    mu = 1 / (2 * math.pi * a * math.cos(d.gamma_tip))
    force = 2 * math.pi * mu * a**3 * (1.05**3 - 1) / 3  # integral r dm over tabs
    assert d.rim_stress_over_sref() == pytest.approx(2 * force / math.cos(d.gamma_tip), rel=1e-12)
    assert d.rim_stress_over_sref() < 1  # the standard tabs are lighter than uniform


@pytest.mark.parametrize("kwargs, word", [
    (dict(gamma_tip=0.0), "gamma_tip"),
    (dict(gamma_tip=2.0), "gamma_tip"),
    (dict(gamma_tip=float("nan")), "gamma_tip"),
    (dict(tab_radius_increase=-0.1), "tab_radius_increase"),
    (dict(hub_radius_over_R=-0.01), "hub_radius_over_R"),
    (dict(hub_radius_over_R=0.99), "hub_radius_over_R"),
    (dict(tip_mass_ratio=-1.0), "tip_mass_ratio"),
    (dict(gamma_tip=math.pi / 2), "gamma_tip"),
])
def test_bad_design_input(kwargs, word):
    with pytest.raises(ValueError, match=word):
        NetDesign(**kwargs)


def test_bad_function_input():
    with pytest.raises(ValueError, match="omega"):
        isotensoid_stress(1000.0, float("nan"), 1.0)
    with pytest.raises(ValueError, match="r_ref"):
        isotensoid_stress(1000.0, 1.0, -1.0)
    with pytest.raises(ValueError, match="r_over_R"):
        STANDARD_NET.mass_per_radius(1.5)
    with pytest.raises(ValueError, match="r_over_Rref"):
        truncated_disk_stress(0.99, math.radians(70), 1.0)


def test_uniform_tip_mass_against_sources_md():
    # sources.md "Isotensoid net": uniform-stress tip mass over the (remaining) net
    # fibre mass = (R/2a) sqrt(1 - a^2/R^2) / asin(a/R): 0.216 at a/R = 0.9 and
    # 0.131 at 0.95 (quoted to 3 digits -> 5e-4); ours is over the truncated
    # fibre mass, so convert by (pi/2 - gamma)/gamma.
    for a, quoted in ((0.9, 0.216), (0.95, 0.131)):
        g = math.asin(a)
        ours = uniform_tip_mass_ratio(g) * (math.pi / 2 - g) / g
        assert ours == pytest.approx(quoted, abs=5e-4)
