"""Newtonian aerodynamics of the coned net at incidence (CR-247 Section VII.E)."""

import math

import numpy as np
import pytest

from rotornet_ctrl.aero import (
    coned_net_coefficients,
    flat_disk_coefficients,
    surface_coefficients,
    upstream_rim_heating_ratio,
)
from rotornet_ctrl.aero.table import aero_table
from rotornet_ctrl.net import BVP_TOL, coned_table, solve_coned, solve_coned_at_beta

A15 = math.radians(15.0)


def _straight_cone(beta, n=401):
    r = np.linspace(0.0, 1.0, n)
    ds = (r[1] - r[0]) / math.cos(beta)
    w = np.full(n, ds)
    w[0] = w[-1] = ds / 2
    return r, r * math.tan(beta), np.full(n, beta), w


def test_flat_disk_closed_form():
    # flat coned solution (B = 0): the Newtonian flat disk, C_N = 2 cos^2 a on the face;
    # L/D = tan a = cot(90 deg - a), centre of pressure at the centre (uniform C_p).
    # Tolerance 1e-9: Simpson quadrature of a smooth integrand on 801 points.
    s = solve_coned(0.0)
    for deg in (0.0, 5.0, 15.0, 30.0, 60.0):
        a = math.radians(deg)
        c = coned_net_coefficients(s, a)
        ref = flat_disk_coefficients(a)
        assert c.drag == pytest.approx(float(ref["drag"]), rel=1e-9)
        assert c.lift == pytest.approx(float(ref["lift"]), rel=1e-9, abs=1e-12)
        assert c.lift_to_drag == pytest.approx(math.tan(a), rel=1e-9, abs=1e-12)
        assert abs(c.center_of_pressure) < 1e-12
        assert abs(c.side_force) < 1e-15


def test_report_numbers_at_15_deg():
    # CR-247 VII.E: "L/D of about 0.25", c.p. "about four percent of the radius".
    # The flat disk gives tan 15 = 0.268 and 0; a slightly curved face gives both:
    # the sphere cap of radius R/0.56^2 (the sphere whose stagnation heating the flat
    # disk's 0.56 matches, Section IV.B) gives 0.253 and 4.4 %, a 12 deg cone 0.255 and 4.0 %.
    assert math.tan(A15) == pytest.approx(0.25, rel=0.08)
    rs = 1 / 0.56**2
    n = 801
    psi = np.linspace(0.0, math.asin(1 / rs), n)
    w = np.full(n, rs * psi[1])
    w[0] = w[-1] = w[0] / 2
    cap = surface_coefficients(A15, rs * np.sin(psi), rs * (1 - np.cos(psi)), psi, w)
    assert cap.lift_to_drag == pytest.approx(0.25, abs=0.01)
    assert cap.center_of_pressure == pytest.approx(0.04, abs=0.005)
    cone = surface_coefficients(A15, *_straight_cone(math.radians(12.0)))
    assert cone.lift_to_drag == pytest.approx(0.25, abs=0.01)
    assert cone.center_of_pressure == pytest.approx(0.04, abs=0.002)


def test_zero_incidence_returns_axial_drag():
    # alpha = 0: the coned table's C_D (hub force, eq 6) to solver tolerance
    t = coned_table()
    for deg in (5.0, 20.0, 33.0, 50.0):
        b = math.radians(deg)
        c = coned_net_coefficients(solve_coned_at_beta(b), 0.0)
        assert c.drag == pytest.approx(t.drag_coefficient_at(b), rel=20 * BVP_TOL)
        assert c.lift == 0.0 and c.moment == 0.0


def test_lift_to_drag_falls_and_cp_grows_with_coning():
    # the report's words (VII.E): L/D "decreases as the coning angle increases", the
    # centre-of-pressure offset "increases with coning angle"
    t = aero_table()
    betas = np.radians(np.arange(0.0, 51.0, 5.0))
    ld = t.lift_to_drag(betas, A15)
    cp = t.value("center_of_pressure", betas, A15)
    assert np.all(np.diff(ld) < 0)
    assert np.all(np.diff(cp) > 0)


def test_lift_to_drag_increases_with_alpha():
    # alpha_for_lift_to_drag relies on it
    t = aero_table()
    a = np.radians(np.linspace(0, 40, 81))
    for deg in (0.0, 20.0, 40.0, 50.0):
        ld = t.lift_to_drag(np.full_like(a, math.radians(deg)), a)
        assert np.all(np.diff(ld) > 0)


def test_slice_is_the_tables_spline():
    # AeroSlice (the simulator's per-evaluation look-up: per-cell cubics, Horner) against
    # the table's own bicubic spline, a second path: the spline is cubic in alpha between
    # its knots (the 1 deg grid) and the slice's 0.25 deg cells lie inside them, so its
    # Hermite cubics from the spline's values and slopes are that cubic: equal to
    # rounding (measured 1.1e-15 in C_D and L/D, 1.4e-13 /rad in the slope; bounds
    # 1e-12 and 1e-10).  The inverse returns the incidence of its L/D to 1e-15
    # (bound 1e-12), and the paired look-up is the single ones exactly.
    t = aero_table()
    for b in (0.0, 0.25, 0.4136974254, 0.87):
        sl = t.at_coning(b)
        for a in np.linspace(0.0, t.alpha_max, 401):
            a = float(a)
            cd, ld = sl.drag_and_lift_to_drag(a)
            assert (cd, ld) == (sl.drag(a), sl.lift_to_drag(a))
            assert cd == pytest.approx(t.value("drag", b, a), abs=1e-12)
            assert ld == pytest.approx(t.value("lift_to_drag_ratio", b, a), abs=1e-12)
            assert sl.lift_to_drag_and_slope(a)[1] == pytest.approx(
                t.lift_to_drag_and_slope(b, a)[1], abs=1e-10)
        top = sl.lift_to_drag(t.alpha_max)
        for target in np.linspace(1e-4, top - 1e-4, 201):
            assert sl.lift_to_drag(sl.alpha_for_lift_to_drag(float(target))) == \
                pytest.approx(float(target), abs=1e-12)
        assert sl.alpha_for_lift_to_drag(-0.1) == 0.0
        assert sl.alpha_for_lift_to_drag(top + 0.1) == t.alpha_max
    with pytest.raises(ValueError, match="angle_of_attack"):
        t.at_coning(0.2).drag_and_lift_to_drag(t.alpha_max + 1e-9)


def test_panel_sum_with_shadow():
    # second method: brute-force azimuth-by-azimuth panel sum with C_p = 2 sin^2(delta)
    # where sin(delta) > 0, against the closed-form azimuthal integrals; a steep cone
    # at 30 deg (alpha + beta = 100 deg) so part of the face is in shadow.
    # Tolerance 1e-5: the panel sum is second order across the shadow kink (4000 panels).
    beta = math.radians(70.0)
    a = math.radians(30.0)
    r, z, b, w = _straight_cone(beta, n=201)
    closed = surface_coefficients(a, r, z, b, w)
    phi = (np.arange(4000) + 0.5) * 2 * math.pi / 4000
    dphi = 2 * math.pi / 4000
    vhat = np.array([math.sin(a), 0.0, math.cos(a)])
    F = np.zeros(3)
    M = np.zeros(3)
    for ri, zi, bi, wi in zip(r, z, b, w):
        n = np.stack([np.sin(bi) * np.cos(phi), np.sin(bi) * np.sin(phi),
                      -np.cos(bi) * np.ones_like(phi)])
        sd = -(vhat @ n)
        cp = np.where(sd > 0, 2 * sd**2, 0.0)
        dF = -n * cp * ri * wi * dphi
        pos = np.stack([ri * np.cos(phi), ri * np.sin(phi), zi * np.ones_like(phi)])
        F += dF.sum(axis=1)
        M += np.cross(pos.T, dF.T).sum(axis=0)
    F /= math.pi
    M /= math.pi
    assert np.any(-(vhat @ np.stack([np.sin(beta) * np.cos(phi), np.sin(beta) * np.sin(phi),
                                     -np.cos(beta) * np.ones_like(phi)])) < 0)
    assert F[2] == pytest.approx(closed.axial_force, rel=1e-5)
    assert F[0] == pytest.approx(closed.normal_force, rel=1e-5)
    assert abs(F[1]) < 1e-12
    assert M[1] == pytest.approx(closed.moment, rel=1e-5)


def test_table_matches_direct_integration_off_grid():
    # bicubic interpolation between 1-deg nodes; 1e-6 is ~100x the observed error
    t = aero_table()
    b, a = math.radians(25.5), math.radians(12.5)
    c = coned_net_coefficients(solve_coned_at_beta(b), a)
    for k in ("drag", "lift", "moment", "center_of_pressure"):
        assert t.value(k, b, a) == pytest.approx(getattr(c, k), rel=1e-6, abs=1e-9)


def test_table_cached_on_disk(tmp_path, monkeypatch):
    from rotornet_ctrl.aero import table as tb
    monkeypatch.setenv("ROTORNET_CACHE", str(tmp_path))
    tb._cached.cache_clear()
    try:
        t1 = tb.aero_table()
        path = tb.aero_cache_path()
        assert path.exists()
        loaded = tb._load(path, tb.aero_cache_key(), t1.design)
        assert loaded is not None and np.array_equal(loaded.lift, t1.lift)
        path.write_bytes(b"corrupt")
        assert tb._load(path, tb.aero_cache_key(), t1.design) is None
    finally:
        tb._cached.cache_clear()


def test_upstream_rim_heating_at_15_deg():
    # Report (Section VII.E, Stainback's data): the upstream side of a disk pitched 15 deg
    # gains "about ten percent".  Effective-sphere model (aero.heating): the face is a
    # sphere of radius R/0.56^2, its stagnation point moves 15 deg upstream, the rim comes
    # from asin(0.56^2) = 18.3 deg to 3.3 deg of it: Lees' ratio q(3.3)/q(18.3) = 1.075.
    # Tolerance: "about ten percent" is one significant figure read off measured
    # distributions, so 5-15 % is what the sentence says; the model gives +7.5 %.
    # Independent check of the ratio: Lees' closed form at the two angles by hand.
    r = upstream_rim_heating_ratio(A15, 0.0)
    assert 1.05 < r < 1.15
    from rotornet_ctrl.aero.heating import lees_sphere_distribution

    th = math.asin(0.56**2)
    assert r == pytest.approx(lees_sphere_distribution(th - A15) / lees_sphere_distribution(th),
                              rel=1e-12)
    # the sign: the Newtonian flat disk has uniform p = cos^2(a) p_0, i.e. q ~ sqrt(p)
    # would give cos 15 = 0.966, a decrease -- the stagnation point's move is what raises it
    assert r > 1.0 > math.cos(A15)
    # axial flow returns 1; the increase grows with incidence up to the rim angle and then
    # holds (the stagnation point cannot leave the face)
    assert upstream_rim_heating_ratio(0.0, 0.0) == 1.0
    al = np.radians([0.0, 5.0, 10.0, 15.0, 18.0])
    assert np.all(np.diff(upstream_rim_heating_ratio(al, 0.0)) > 0)
    assert upstream_rim_heating_ratio(math.radians(25.0), 0.0) == pytest.approx(
        upstream_rim_heating_ratio(math.radians(30.0), 0.0), rel=1e-12)
    # the table holds the same model at each coning angle's rim slope (spline of an exact
    # grid function: 1e-3)
    t = aero_table()
    assert t.value("rim_heating_ratio", 0.0, A15) == pytest.approx(r, abs=1e-3)
    # a 10 % heating increase is (1.1)^(1/4) in temperature: +50 degF at 1650 degF
    # (report: "about 50 degF")
    tau = (1650 + 459.67)
    assert tau * (1.1**0.25 - 1) == pytest.approx(50.0, abs=2.0)


def test_bad_parameters():
    t = aero_table()
    with pytest.raises(ValueError, match="angle_of_attack"):
        t.value("drag", 0.1, math.radians(45.0))
    with pytest.raises(ValueError, match="beta_hub"):
        t.value("drag", -0.1, 0.1)
    with pytest.raises(ValueError, match="lift_to_drag"):
        t.alpha_for_lift_to_drag(0.1, 5.0)


def test_local_similarity_reproduces_lees_sphere():
    # second method: the local-similarity integral with Newtonian p = cos^2 on the sphere
    # against Lees' closed form (both hypersonic, rho mu ~ p); 1 % to theta = 1.2 rad
    # (the closed form takes u_e from Newtonian flow, the integral from isentropic expansion)
    from rotornet_ctrl.aero.heating import lees_sphere_distribution, local_similarity_heating

    th = np.linspace(0.0, 1.2, 2401)
    q = local_similarity_heating(th, np.sin(th), np.cos(th) ** 2, math.sqrt(0.4 / 1.4))
    ref = lees_sphere_distribution(th)
    assert np.max(np.abs(q - ref)) < 0.01
    assert lees_sphere_distribution(0.0) == 1.0


def test_disk_model_centre_and_rim():
    # centre 0.56 of the sphere (the model's calibration, Section IV.B); the rim of the
    # locally similar disk falls short of the report's 0.82 (eq 10): recorded, not hidden.
    # The sharp-corner limit bounds it (a second evaluation, without the corner term):
    # the rim grows with the corner exponent toward 0.741 and stays below 0.82.
    from rotornet_ctrl.aero.heating import disk_heating_distribution, disk_rim_sharp_corner_limit

    assert disk_heating_distribution(0.0) == pytest.approx(0.56, rel=1e-12)
    rim = disk_heating_distribution(1.0)
    assert rim == pytest.approx(0.643, abs=1e-3)
    lim = disk_rim_sharp_corner_limit()
    assert lim == pytest.approx(0.741, abs=1e-3)
    rims = [disk_heating_distribution(1.0, corner_exponent=m, n=40001) for m in (8, 32, 200)]
    assert rims[0] < rims[1] < rims[2] < lim < 0.82
    assert lim - rims[2] < 0.01  # m = 200 within 1 % of the limit (its corner is 1/200 wide)


def test_shallow_cone_heating():
    # Fig 14's shallow cone: the disk's flow on ds = dr/cos(beta); local similarity gives
    # the disk times sqrt(cos beta) (exact in the model: 1e-9 is interpolation of the
    # same grid).  beta = 0 is the disk.  Its rim is below the disk's, so taking the
    # disk's rim for the cone (eq 10) is on the conservative side, as the report says.
    from rotornet_ctrl.aero.heating import (
        disk_heating_distribution,
        shallow_cone_heating_distribution,
    )

    x = np.linspace(0.0, 1.0, 11)
    assert np.allclose(shallow_cone_heating_distribution(x, 0.0), disk_heating_distribution(x),
                       rtol=1e-9)
    b = math.radians(20.0)
    assert np.allclose(shallow_cone_heating_distribution(x, b),
                       math.sqrt(math.cos(b)) * disk_heating_distribution(x), rtol=1e-9)
    assert shallow_cone_heating_distribution(1.0, b) < disk_heating_distribution(1.0)
    with pytest.raises(ValueError, match="coning"):
        shallow_cone_heating_distribution(0.5, math.radians(70.0))
    with pytest.raises(ValueError, match="unknown disk option"):
        shallow_cone_heating_distribution(0.5, b, corner=3)
