"""Coned equilibrium of the net under Newtonian pressure.

CR-247 Section III, Figs 7-12, eqs 4-7, 21-23.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.net import (
    BVP_TOL,
    STANDARD_NET,
    NetDesign,
    coned_table,
    solve_coned,
    solve_coned_at_beta,
    truncated_disk_stress,
)
from rotornet_ctrl.net.coned import _consts

# Agreement of the two drag paths: solve_bvp's collocation tolerance is 1e-8
# (relative residual); the hub force and the Simpson quadrature of the pressure
# (801 points on a smooth shape, error ~1e-11) then agree to about 1e-9.  1e-6
# leaves two decades of margin and is still 4 decades below eq (7)'s 0.3-1 %.
DRAG_AGREE = 1e-6


@pytest.fixture(scope="module")
def table():
    return coned_table(STANDARD_NET, use_disk_cache=False)


def test_b0_is_flat_disk_with_fig6_stress():
    s = solve_coned(0.0)
    assert np.all(s.beta == 0.0) and np.all(s.z == 0.0)
    rr = STANDARD_NET.effective_radius_over_Rref()
    # flat kinematics: r = R_ref sin(l / R_ref), to the BVP tolerance
    assert np.allclose(s.r * rr, np.sin(s.l * rr), atol=10 * BVP_TOL)
    # Fig 6 closed form with the tabs' rim stress (sources.md), BVP tolerance x10
    x = np.minimum(s.r * rr, STANDARD_NET.truncation_radius_over_Rref())  # BVP overshoot ~1e-11
    expect = truncated_disk_stress(x, STANDARD_NET.gamma_tip, STANDARD_NET.rim_stress_over_sref())
    assert np.allclose(s.tension, expect, rtol=10 * BVP_TOL, atol=0)
    assert s.rc_over_r == pytest.approx(1.0, abs=1e-8)
    assert s.ic_over_i == pytest.approx(1.0, abs=1e-8)


def test_flat_limit_of_drag_coefficient(table):
    # Newtonian flat disk: C_p = 2 over pi R^2 (hub cap included) -> C_D = 2;
    # net and tabs alone: 2 (1 - (b/R)^2).  B = 0 exactly: quadrature error only (1e-9).
    b = STANDARD_NET.hub_radius_over_R
    assert table.drag_coefficient[0] == pytest.approx(2.0, abs=1e-9)
    assert table.drag_coefficient_net[0] == pytest.approx(2 * (1 - b * b), abs=1e-9)
    # as beta_b -> 0 the coned C_D tends to the flat value: within 1 % below 3 deg
    # (the tolerance), and the gap shrinks monotonically toward 0
    for deg in (3.0, 2.0, 1.0, 0.5):
        assert abs(table.drag_coefficient_at(math.radians(deg)) - 2.0) < 0.01 * 2.0
    gaps = [2.0 - table.drag_coefficient_at(math.radians(d)) for d in (3.0, 2.0, 1.0, 0.5)]
    assert all(g1 > g2 > 0 for g1, g2 in zip(gaps, gaps[1:]))


def test_hub_force_equals_integrated_pressure_over_whole_range(table):
    # eq (6) with cos(gamma_b) against the quadrature of the Newtonian pressure over
    # the solved shape (net and tabs), at every tabulated B > 0.
    rel = np.abs(table.drag_coefficient_net[1:] / table.drag_coefficient_pressure[1:] - 1)
    assert rel.max() < DRAG_AGREE
    # and beyond the table, where the coning is extreme (beta_b 60-67 deg)
    for B in (1.0, 2.0):
        s = solve_coned(B)
        assert s.drag_coefficient_net / s.drag_coefficient_pressure - 1 == pytest.approx(
            0.0, abs=DRAG_AGREE)
    assert table.beta_max >= math.radians(40)  # past the 33 deg shock detachment limit


def test_eq7_disagrees_by_one_minus_cos_gamma_at_b_015R():
    # The issue: eq (7) drops cos(gamma_b), about 1 % at b = 0.15 R; the
    # disagreement with the pressure integral must be 1/cos(gamma_b) - 1 (1.1 %)
    # to the drag tolerance, at several B.
    d = NetDesign(hub_radius_over_R=0.15)
    gb = math.asin(0.15 * d.effective_radius_over_Rref())
    expected = 1 / math.cos(gb) - 1
    assert 0.009 < expected < 0.013
    for B in (0.05, 0.2, 0.4):
        s = solve_coned(B, d)
        assert s.drag_coefficient_eq7 / s.drag_coefficient_pressure - 1 == pytest.approx(
            expected, abs=DRAG_AGREE)
        assert s.drag_coefficient_net / s.drag_coefficient_pressure - 1 == pytest.approx(
            0.0, abs=DRAG_AGREE)


def test_shooting_reproduces_bvp_solution():
    # Second method: integrate the membrane equations as an initial-value problem
    # from the hub (x_b, z=0, beta_b, T_b from the BVP) with solve_ivp (rtol 1e-11);
    # the shape at the rim must match and the tab boundary conditions hold.
    # Tolerance 1e-6: the BVP's 1e-8 residual amplified along the fibre.
    from rotornet_ctrl.net.coned import _rhs_factory, _tip_residual

    d = STANDARD_NET
    c = _consts(d)
    for B in (0.1, 0.3):
        s = solve_coned(B, d)
        rr = c.rr
        y0 = [c.x_b, 0.0, s.beta_hub, s.hub_stress_over_sref * s.cos_gamma_hub]
        f = _rhs_factory(c, B)
        ivp = solve_ivp(lambda t, y: f(t, y[:, None])[:, 0], (c.lam_b, c.lam_t), y0,
                        rtol=1e-11, atol=1e-13, method="DOP853")
        yt = ivp.y[:, -1]
        assert yt[0] == pytest.approx(s.r[-1] * rr, abs=1e-6)
        assert yt[1] == pytest.approx(s.z[-1] * rr, abs=1e-6)
        assert yt[2] == pytest.approx(s.beta[-1], abs=1e-6)
        tang, norm = _tip_residual(c, B, yt)
        assert abs(tang) < 1e-6 and abs(norm) < 1e-6


def test_axial_force_balance_of_tabs_and_net():
    # Global axial equilibrium: hub axial force = pressure on the net + on the tabs,
    # checked in dimensional-free form at the hub: F_b/(s_ref a_f) = C_D,p B R m_R.
    c = _consts(STANDARD_NET)
    s = solve_coned(0.25)
    assert s.hub_force_axial == pytest.approx(
        s.drag_coefficient_pressure * 0.25 * c.rr * c.m_hat, rel=DRAG_AGREE)


def test_kinematics_sin_gamma_in_coned_shape():
    # Pinned net: sin(gamma) = r/R_ref in the coned shape, and ds/dl = cos(gamma):
    # the meridian arc length from the shape equals integral cos(gamma) dl
    # (trapezoid on 801 points: 1e-6 relative).
    s = solve_coned(0.3)
    rr = STANDARD_NET.effective_radius_over_Rref()
    assert np.allclose(np.sin(s.gamma), s.r * rr, atol=1e-14)
    ds = np.hypot(np.diff(s.r), np.diff(s.z))
    cg = np.cos(s.gamma)
    dl = np.diff(s.l)
    assert ds.sum() == pytest.approx(np.sum(0.5 * (cg[1:] + cg[:-1]) * dl), rel=1e-6)


def test_coned_shape_trends(table):
    # coning pulls the rim in and lowers the stress (Figs 7-9), monotone in beta_b
    assert np.all(np.diff(table.rc_over_r) < 0)
    assert np.all(np.diff(table.ic_over_i) < 0)
    assert np.all(np.diff(table.hub_stress_over_sref) < 0)
    assert np.all(np.diff(table.drag_coefficient) < 0)
    s = solve_coned(0.2)
    assert np.all(np.diff(s.beta) < 0)  # coning angle largest at the hub (Fig 8)
    assert np.all(np.diff(s.z) > 0)


def test_inertia_from_solution_vs_eq22(table):
    # I_c from integral r^2 dm equals 1 at B = 0 (flat) and differs from eq (22)'s
    # (R_c/R)^2 when coned: the net's inner mass moves in less than the rim.  Both
    # are tabulated; here only that both start at 1 and that the solution's
    # inertia is the smaller (a property of the solution, checked not assumed).
    assert table.ic_over_i[0] == pytest.approx(1.0, abs=1e-8)
    assert table.ic_over_i_eq22[0] == pytest.approx(1.0, abs=1e-8)
    assert np.all(table.ic_over_i[1:] < table.ic_over_i_eq22[1:])
    # flat inertia of the design from the solution = the design's radial moment
    c = _consts(STANDARD_NET)
    s = solve_coned(0.0)
    assert s.inertia_over_mR2 == pytest.approx(STANDARD_NET.radial_moment(2, 0.0), rel=1e-9)
    assert c.m_hat == pytest.approx(STANDARD_NET.total_mass())


def test_solve_at_beta_matches_solve_at_b(table):
    b = math.radians(25.0)
    s1 = solve_coned_at_beta(b)
    s2 = solve_coned(s1.loading)
    assert s2.beta_hub == pytest.approx(b, abs=1e-7)
    assert s2.drag_coefficient == pytest.approx(s1.drag_coefficient, rel=1e-7)


def test_tip_mass_ratio_design_changes_rim_stress():
    # heavier tabs -> higher rim stress in the flat disk (Fig 6 trend, coned solver)
    light = solve_coned(0.0, NetDesign(tip_mass_ratio=0.2))
    heavy = solve_coned(0.0, NetDesign(tip_mass_ratio=0.8))
    assert heavy.rim_stress_over_sref > light.rim_stress_over_sref


def test_bad_input():
    with pytest.raises(ValueError, match="loading"):
        solve_coned(-0.1)
    with pytest.raises(ValueError, match="loading"):
        solve_coned(float("nan"))
    with pytest.raises(ValueError, match="beta_hub"):
        solve_coned_at_beta(2.0)
    with pytest.raises(ValueError, match="tip_mass_ratio"):
        solve_coned(0.1, NetDesign(tip_mass_ratio=0.0))
    with pytest.raises(ValueError, match="design"):
        solve_coned(0.1, design="standard")


def test_far_beyond_range_is_a_computation_error():
    with pytest.raises(ComputationError, match="B"):
        solve_coned(10.0)


@settings(max_examples=8, deadline=None)
@given(
    # gamma_tip <= 80 deg and B <= 0.35 (beta_b below about 45 deg, past the 33 deg
    # shock-detachment limit the simulator uses): the domain where the solver is
    # claimed to converge (corners checked).  Nearly untruncated nets (gamma_tip >=
    # 82 deg) with small hubs and heavy tips fail to converge from about B = 0.3
    # (the rim boundary layer); that is reported as a ComputationError, tested above.
    gamma_deg=st.floats(55.0, 80.0),
    hub=st.floats(0.0, 0.3),
    tip=st.floats(0.2, 2.0),
    B=st.floats(0.02, 0.35),
)
def test_drag_paths_agree_for_any_design(gamma_deg, hub, tip, B):
    # The hub-force / pressure identity holds for every design, not just the
    # standard one (tolerance: DRAG_AGREE, as above); coning lowers C_D below the
    # flat 2 (hub cap included) and the flat-limit of the net alone.
    d = NetDesign(gamma_tip=math.radians(gamma_deg), hub_radius_over_R=hub, tip_mass_ratio=tip)
    s = solve_coned(B, d)
    assert s.beta_hub > 0
    assert s.drag_coefficient_net / s.drag_coefficient_pressure - 1 == pytest.approx(
        0.0, abs=DRAG_AGREE)
    assert s.drag_coefficient < 2.0
    assert s.drag_coefficient_net < 2 * (1 - hub**2)


def test_loading_parameter_eq5_scaling():
    # eq (5): B ~ rho u^2 R / (omega^2 m_R); exact algebra -> 1e-14
    from rotornet_ctrl.net import loading_parameter

    B = loading_parameter(2e-6, 6000.0, 8.0, 12.0, 40.0)
    assert B == pytest.approx(2e-6 * 6000.0**2 * math.pi * 12.0 / (64.0 * 40.0), rel=1e-14)
    assert loading_parameter(2e-6, 6000.0, 16.0, 12.0, 40.0) == pytest.approx(B / 4, rel=1e-14)
    assert loading_parameter(2e-6, 6000.0, 8.0, 24.0, 80.0) == pytest.approx(B, rel=1e-14)
    with pytest.raises(ValueError, match="spin_rate"):
        loading_parameter(2e-6, 6000.0, 0.0, 12.0, 40.0)
    with pytest.raises(ValueError, match="rotor_mass"):
        loading_parameter(2e-6, 6000.0, 8.0, 12.0, float("nan"))
