"""Table 2 idealized trajectory and the sizing relations (CR-247 Section VII, eqs 27-61)."""

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from rotornet_ctrl import constants as c
from rotornet_ctrl import sizing as sz
from rotornet_ctrl import units as u
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.materials import get_material

# Values of cr247.toml, repeated so the tests run on a bare clone; the first test
# checks them against the file when the shared reference is present.
REF = {
    "table1": {"weight_lb": 2000, "area_ft2": 2000, "drag_coefficient": 1.75,
               "entry_velocity_ft_s": 26000, "entry_angle_deg": 5, "scale_height_ft": 18000},
    "table1.idealized": {"max_temperature_degF": 1310, "velocity_at_max_temperature_ft_s": 22000,
                         "deceleration_at_max_temperature_g": 12.2, "max_deceleration_g": 18.7,
                         "temperature_at_max_deceleration_degF": 1120,
                         "velocity_at_max_deceleration_ft_s": 15800},
    "table2": {"velocity_at_max_temperature_over_entry": 0.85,
               "velocity_at_max_deceleration_over_entry": 0.61,
               "deceleration_at_max_temperature_over_max": 0.65,
               "temperature_at_max_deceleration_over_max": 0.89},
    "performance": {"weight_fraction_constant": 6.5e-6, "radius_constant": 2.8e-6,
                    "constant_stress_weight_penalty": 1.30,
                    "constant_stress_beta_at_max_temperature_deg": 19,
                    "constant_margin_beta_at_max_temperature_deg": 25,
                    "silica_weight_density_lb_in3": 0.080,
                    "thickness_coefficient_silica_in": 0.070},
    "figure17": {"altitude_of_max_temperature_ft": 265000,
                  "altitude_of_max_deceleration_ft": 243000},
    "glide_example": {"velocity_ft_s": 45000, "n": 3, "temperature_degF": 1650,
                      "load_factor": 10, "lift_to_drag": -0.2, "weight_lb": 4000,
                      "radius_ft": 49, "density_slug_ft3": 3e-9,
                      "convective_heating_btu_ft2_s": 13,
                      "surface_temperature_with_radiation_degF": 1800,
                      "weight_fraction_silica_sf5": 0.037},
}
_TOML = Path(__file__).resolve().parents[2] / "shared/reference/cr247.toml"


@pytest.mark.skipif(not _TOML.exists(), reason="shared reference not present (bare clone)")
def test_reference_copy_matches_cr247_toml():
    data = tomllib.loads(_TOML.read_text())
    for key, values in REF.items():
        node = data
        for part in key.split("."):
            node = node[part]
        for k, val in values.items():
            assert node[k] == val, f"{key}.{k}"


def _table1():
    t = REF["table1"]
    return sz.idealized_ballistic(
        t["weight_lb"] * u.LBF, t["area_ft2"] * u.FT**2, t["drag_coefficient"],
        t["entry_velocity_ft_s"] * u.FT, t["entry_angle_deg"] * u.DEG,
        t["scale_height_ft"] * u.FT)


def test_table1_idealized_column():
    # Table 1, idealized column: temperatures within 10 degF (the report rounds them to
    # 10 degF and E4 says the formulas give 1306), the rest within 2 % (3-digit rounding).
    r, ref = _table1(), REF["table1.idealized"]
    assert u.K_to_degF(r.max_temperature) == pytest.approx(ref["max_temperature_degF"], abs=10)
    assert u.K_to_degF(r.temperature_at_max_deceleration) == pytest.approx(
        ref["temperature_at_max_deceleration_degF"], abs=10)
    assert r.velocity_at_max_temperature / u.FT == pytest.approx(
        ref["velocity_at_max_temperature_ft_s"], rel=0.02)
    assert r.deceleration_at_max_temperature_g == pytest.approx(
        ref["deceleration_at_max_temperature_g"], rel=0.02)
    assert r.max_deceleration_g == pytest.approx(ref["max_deceleration_g"], rel=0.02)
    assert r.velocity_at_max_deceleration / u.FT == pytest.approx(
        ref["velocity_at_max_deceleration_ft_s"], rel=0.02)
    # erratum E4: k = 3 and K = 18e-9 give 1306 degF (to the degree)
    assert u.K_to_degF(r.max_temperature) == pytest.approx(1306, abs=1)


def test_table2_factors():
    # Table 2 (eqs 31, 32, 34) to the report's two-digit rounding (+-0.005)
    ref = REF["table2"]
    r = _table1()
    ui = REF["table1"]["entry_velocity_ft_s"] * u.FT
    assert r.velocity_at_max_temperature / ui == pytest.approx(
        ref["velocity_at_max_temperature_over_entry"], abs=0.005)
    assert r.velocity_at_max_deceleration / ui == pytest.approx(
        ref["velocity_at_max_deceleration_over_entry"], abs=0.005)
    assert r.deceleration_at_max_temperature / r.max_deceleration == pytest.approx(
        ref["deceleration_at_max_temperature_over_max"], abs=0.005)
    assert r.temperature_at_max_deceleration / r.max_temperature == pytest.approx(
        ref["temperature_at_max_deceleration_over_max"], abs=0.005)
    # eq 32 directly
    assert sz.max_load_factor(ui, 5 * u.DEG, 18000 * u.FT) == pytest.approx(r.max_deceleration_g)
    # eq 33 with k = 3 and k = e^2: heating-rate ratio sqrt(e^2/3)
    assert r.max_heating_rate / r.heating_rate_at_max_deceleration == pytest.approx(
        math.sqrt(math.e**2 / 3), rel=1e-12)


def test_table2_against_integrated_trajectory():
    # Second path: integrate du/dt = -D/m, dh/dt = -u sin(theta) through an exponential
    # atmosphere (the Allen-Eggers assumptions) and locate the peaks numerically.
    t = REF["table1"]
    w, a, cd = t["weight_lb"] * u.LBF, t["area_ft2"] * u.FT**2, t["drag_coefficient"]
    ui, th, hs = t["entry_velocity_ft_s"] * u.FT, 5 * u.DEG, 18000 * u.FT
    m, rho0, r = w / c.G0, 1.225, math.sqrt(a / math.pi)
    k = c.lees_coefficient_si(c.RIM_HEATING_COEFF_ENGLISH)

    def rhs(_t, y):
        vel, h = y
        rho = rho0 * math.exp(-h / hs)
        return [-0.5 * rho * vel**2 * cd * a / m, -vel * math.sin(th)]

    # start at 250 km, where exp(-h/h_s) ~ 1e-20: the entry speed is then u_i to 1e-16
    sol = solve_ivp(rhs, (0, 600), [ui, 250e3], method="DOP853", rtol=1e-11, atol=1e-9,
                    dense_output=True)
    tt = np.linspace(0, sol.t[-1], 200001)
    vel, h = sol.sol(tt)
    rho = rho0 * np.exp(-h / hs)
    q = k * np.sqrt(rho / r) * vel**3
    dec = 0.5 * rho * vel**2 * cd * a / m
    res = sz.idealized_ballistic(w, a, cd, ui, th, hs, surface_density=rho0)
    iq, idec = np.argmax(q), np.argmax(dec)
    # grid of 3e-3 s and flat peaks: agreement to 1e-6 in the peak values and 1e-3 in
    # the conditions at the peaks
    assert q[iq] == pytest.approx(res.max_heating_rate, rel=1e-6)
    assert dec[idec] == pytest.approx(res.max_deceleration, rel=1e-6)
    assert vel[iq] == pytest.approx(res.velocity_at_max_temperature, rel=1e-3)
    assert vel[idec] == pytest.approx(res.velocity_at_max_deceleration, rel=1e-3)
    assert dec[iq] == pytest.approx(res.deceleration_at_max_temperature, rel=1e-3)
    assert q[idec] == pytest.approx(res.heating_rate_at_max_deceleration, rel=1e-3)
    # altitudes h_s ln(rho0/rho) (200 m: the grid step times u sin theta, and more)
    assert h[iq] == pytest.approx(res.altitude_at_max_temperature, abs=200)
    assert h[idec] == pytest.approx(res.altitude_at_max_deceleration, abs=200)
    # and the Allen-Eggers velocity-density relation along the path
    np.testing.assert_allclose(
        sz.ballistic_velocity(rho[::5000], w, a, cd, ui, th, hs), vel[::5000], rtol=1e-8)


def test_table2_densities_sit_at_fig17_altitudes_in_us1962():
    # Cross-check with the report's computer trajectory (Fig 17, cr247.toml [figure17]):
    # the idealized densities at the two peaks (eq 29), placed in the U.S. Standard
    # Atmosphere 1962 the report used, fall at 267,800 ft and 245,600 ft against the
    # printed 265,000 and 243,000 ft.  2 %: the report finds the idealized solution
    # "within a few percent" of the computer results (Section V).
    from scipy.optimize import brentq

    from rotornet_ctrl.atmosphere import US1962

    r = _table1()
    ref = REF["figure17"]
    for rho, key in [(r.density_at_max_temperature, "altitude_of_max_temperature_ft"),
                     (r.density_at_max_deceleration, "altitude_of_max_deceleration_ft")]:
        h = brentq(lambda z: math.log(US1962.density(z) / rho), 40e3, 120e3, xtol=1e-3)
        assert h / u.FT == pytest.approx(ref[key], rel=0.02)


def test_fig18_parameter_path_equals_table2():
    r = _table1()
    t = sz.max_temperature_from_heating_parameter(
        r.heating_parameter, REF["table1"]["entry_velocity_ft_s"] * u.FT, 18000 * u.FT)
    assert t == pytest.approx(r.max_temperature, rel=1e-12)
    # larger parameter (bigger, lighter rotor) -> cooler, as P^(-1/8)
    assert sz.max_temperature_from_heating_parameter(
        16 * r.heating_parameter, 26000 * u.FT, 18000 * u.FT) == pytest.approx(
        r.max_temperature / 2**0.5, rel=1e-12)


def test_eq42_eq45_constants():
    # eq 41/44 with erratum E1 (denominator (sigma eps VF tau^4)^(2/3)), C_D 1.75,
    # eps VF 1.4, K 18e-9: within 3 % of the printed 6.5e-6 and 2.8e-6.  We get
    # 6.555e-6 (+0.8 %) and 2.716e-6 (-2.98 %: the report's 2.8 is generous rounding;
    # eq 43 applied to its own 6.5e-6 gives 2.69e-6).
    ref = REF["performance"]
    c42 = sz.weight_fraction_constant()
    c45 = sz.radius_constant()
    assert c42 == pytest.approx(ref["weight_fraction_constant"], rel=0.03)
    assert c45 == pytest.approx(ref["radius_constant"], rel=0.03)
    # with the report's rounded 0.65 in eq 41 the constant is 6.56e-6
    assert sz.weight_fraction_constant(load_factor_ratio=0.65) == pytest.approx(6.5e-6, rel=0.015)


def test_size_rotor_reproduces_eq42_eq45_in_english_units():
    # the SI implementation and the English-unit eqs 42/45 are one formula (to round-off)
    w_lb, ui_fts, n, t_f = 10000.0, 36000.0, 10.0, 1600.0
    mat = get_material("silica")
    tau = u.degF_to_K(t_f)
    res = sz.size_rotor(w_lb * u.LBF, ui_fts * u.FT, n, tau, mat, 5.0)
    st4 = 0.475e-12 * u.K_to_degR(tau) ** 4  # Btu/ft^2 s
    lam_ft = mat.working_stress(tau, safety_factor=5.0) / (mat.density * c.G0) / u.FT
    frac = sz.weight_fraction_constant() * ui_fts ** (4 / 3) * n ** (4 / 3) * w_lb ** (
        1 / 3) / (st4 ** (2 / 3) * lam_ft)
    r_ft = sz.radius_constant() * ui_fts ** (4 / 3) * n ** (1 / 3) * w_lb ** (1 / 3) / st4 ** (
        2 / 3)
    assert res.weight_fraction == pytest.approx(frac, rel=1e-9)
    assert res.radius / u.FT == pytest.approx(r_ft, rel=1e-9)
    # eq 43: R = (2 sin 25 / (N_tau/N_N pi)) lambda / N_N * W_R/W_P
    assert res.radius == pytest.approx(
        2 * math.sin(25 * u.DEG) / (sz.LOAD_FACTOR_RATIO_MAX_TEMPERATURE * math.pi)
        * res.specific_strength / n * res.weight_fraction, rel=1e-12)
    # eq 36: the fibres carry N_tau W_P at the hub, at the working stress, at 25 deg
    assert res.working_stress * res.fibre_area * math.sin(res.coning_angle) == pytest.approx(
        res.load_factor_at_max_temperature * w_lb * u.LBF, rel=1e-12)
    # eq 59: the load density gives back the design temperature
    assert sz.temperature_from_load_density(
        res.load_density, res.velocity_at_max_temperature) == pytest.approx(tau, rel=1e-12)


def test_constant_stress_penalty_and_beta():
    # Section VII.C: penalty sin25/(0.65 sin30) = 1.30, beta_tau = 19 deg (eq 53)
    ref = REF["performance"]
    assert sz.constant_stress_penalty(load_factor_ratio=0.65) == pytest.approx(
        ref["constant_stress_weight_penalty"], abs=0.005)
    # with the exact e^(2/3)/3: 1.302, within 0.5 %
    assert sz.constant_stress_penalty() == pytest.approx(1.30, rel=0.005)
    # 18.94 deg, the report rounds to 19 (+-0.5 deg)
    assert sz.constant_stress_coning_at_max_temperature() / u.DEG == pytest.approx(
        ref["constant_stress_beta_at_max_temperature_deg"], abs=0.5)
    args = (10000 * u.LBF, 36000 * u.FT, 10.0, u.degF_to_K(1600.0), "silica", 5.0)
    m = sz.size_rotor(*args)
    s = sz.size_rotor(*args, program="constant-stress")
    assert s.weight_fraction / m.weight_fraction == pytest.approx(sz.constant_stress_penalty(),
                                                                  rel=1e-12)
    assert s.radius == m.radius  # same trajectory, same heating: same R (eq 44)
    assert s.coning_angle_at_max_temperature / u.DEG == pytest.approx(18.94, abs=0.01)
    assert s.coning_angle_at_max_deceleration == pytest.approx(30 * u.DEG)


def test_eq49_thickness_coefficient():
    # eq 48 with rho_f g = 0.080 lb/in^3 and W_R/(pi R^2) = 1 lb/ft^2 gives 0.0704 in,
    # printed 0.070 (rounded, so within 1 %).
    ref = REF["performance"]
    rho = ref["silica_weight_density_lb_in3"] * u.LBF / u.INCH**3 / c.G0
    r = 10.0
    w_r = 1.0 * u.PSF * math.pi * r**2
    t = sz.thickness_square_packing(w_r, r, rho)
    assert t / u.INCH == pytest.approx(ref["thickness_coefficient_silica_in"], rel=0.01)
    # t_sq = (4/pi) t_e (square packing of round fibres, text above eq 48)
    assert t == pytest.approx(4 / math.pi * sz.effective_thickness(w_r, r, rho), rel=1e-12)


def test_eq61_rope_length():
    assert sz.rope_length(7.0, 30 * u.DEG) == pytest.approx(math.pi * 7.0, rel=1e-12)


def test_glide_example():
    # Section VII.D: u = 45,000 ft/s (n = 3), 1650 degF, N = 10 (L/D = -0.2), W = 4000 lb
    # -> R = 49 ft (2 ft), rho = 3e-9 slug/ft^3 (15 %), q = 13 Btu/ft^2 s (the report's
    # two digits: 5 %), and 3.7 % with silica SF 5.
    g = REF["glide_example"]
    args = (g["weight_lb"] * u.LBF, g["velocity_ft_s"] * u.FT, g["load_factor"],
            u.degF_to_K(g["temperature_degF"]), "silica", 5.0)
    res = sz.size_rotor(*args, program="glide")
    assert res.radius / u.FT == pytest.approx(g["radius_ft"], abs=2.0)  # 48.1 ft
    assert res.density / u.SLUG_PER_FT3 == pytest.approx(g["density_slug_ft3"], rel=0.15)  # 3.10e-9
    assert res.lift_to_drag == pytest.approx(g["lift_to_drag"], rel=0.005)  # n = 2.996
    assert res.velocity_ratio_squared == pytest.approx(g["n"], rel=0.005)
    assert res.heating_rate / (u.BTU / u.FT**2) == pytest.approx(
        g["convective_heating_btu_ft2_s"], rel=0.05)
    # Weight fraction.  The report does not give beta; 30 deg (the design limit) is used.
    # With the silica strength at 1650 degF we get 3.30 %; with the radius sized for
    # 1650 degF convective and the strength at the 1800 degF that radiant heating
    # brings, 3.96 %.  The report's 3.7 % lies between (each end within 12 %).  Our
    # silica curve is anchored on this example (sources.md [C]), so this checks the
    # chain eq 57 -> eq 38 -> strength, not the curve.
    hot = sz.size_rotor(*args, program="glide",
                        material_temperature=u.degF_to_K(
                            g["surface_temperature_with_radiation_degF"]))
    target = g["weight_fraction_silica_sf5"]
    assert res.weight_fraction < target < hot.weight_fraction
    assert res.weight_fraction == pytest.approx(target, rel=0.12)
    assert hot.weight_fraction == pytest.approx(target, rel=0.12)
    assert hot.radius == res.radius


def test_glide_eq57_is_steady_k1():
    # eq 56: q^2 = 2 K^2 N W u^4 / (C_D pi R^3) at the glide radius -> q = sigma eps tau^4
    res = sz.size_rotor(4000 * u.LBF, 45000 * u.FT, 10.0, u.degF_to_K(1650.0), "silica", 5.0,
                        program="glide")
    k = c.lees_coefficient_si(c.RIM_HEATING_COEFF_ENGLISH)
    q = math.sqrt(2 * k**2 * 10 * 4000 * u.LBF * (45000 * u.FT) ** 4
                  / (1.75 * math.pi * res.radius**3))
    assert q == pytest.approx(res.heating_rate, rel=1e-12)
    # and eq 27 at the glide density and radius gives the same heating
    assert k * math.sqrt(res.density / res.radius) * (45000 * u.FT) ** 3 == pytest.approx(
        res.heating_rate, rel=1e-12)


def test_vectorised_matches_scalar():
    ws = np.array([1000.0, 5000.0, 20000.0]) * u.LBF
    vec = sz.size_rotor(ws, 36000 * u.FT, 10.0, u.degF_to_K(1600.0), "rene41", 2.5)
    for i, w in enumerate(ws):
        one = sz.size_rotor(float(w), 36000 * u.FT, 10.0, u.degF_to_K(1600.0), "rene41", 2.5)
        assert vec.weight_fraction[i] == pytest.approx(one.weight_fraction, rel=1e-14)
        assert vec.thickness[i] == pytest.approx(one.thickness, rel=1e-14)


_w = st.floats(100.0, 1e6)
_u = st.floats(3000.0, 15000.0)
_n = st.floats(2.0, 30.0)
_t = st.floats(900.0, 1300.0)


@settings(max_examples=40, deadline=None)
@given(_w, _u, _n, _t, st.sampled_from(sz.PROGRAMS[:2]))
def test_scaling_laws(w, vel, n, t, program):
    base = sz.size_rotor(w, vel, n, t, "silica", 5.0, program=program)
    # W_R/W_P ~ W^(1/3) (eq 41)
    assert sz.size_rotor(8 * w, vel, n, t, "silica", 5.0, program=program).weight_fraction == (
        pytest.approx(2 * base.weight_fraction, rel=1e-10))
    # R ~ u_i^(4/3), W_R/W_P ~ u_i^(4/3)
    big = sz.size_rotor(w, 1.5 * vel, n, t, "silica", 5.0, program=program)
    assert big.radius == pytest.approx(base.radius * 1.5 ** (4 / 3), rel=1e-10)
    assert big.weight_fraction == pytest.approx(base.weight_fraction * 1.5 ** (4 / 3), rel=1e-10)
    # R ~ N^(1/3), W_R/W_P ~ N^(4/3)
    hn = sz.size_rotor(w, vel, 2 * n, t, "silica", 5.0, program=program)
    assert hn.radius == pytest.approx(base.radius * 2 ** (1 / 3), rel=1e-10)
    assert hn.weight_fraction == pytest.approx(base.weight_fraction * 2 ** (4 / 3), rel=1e-10)
    # R independent of material and safety factor (eq 44); fraction ~ SF / lambda
    other = sz.size_rotor(w, vel, n, t, "rene41", 2.5, program=program)
    assert other.radius == base.radius
    mat_s, mat_r = get_material("silica"), get_material("rene41")
    assert other.weight_fraction / base.weight_fraction == pytest.approx(
        mat_s.specific_strength(t, 5.0) / mat_r.specific_strength(t, 2.5), rel=1e-10)
    # hotter design (same material strength): smaller radius, R ~ tau^(-8/3)
    hot = sz.size_rotor(w, vel, n, 1.1 * t, "silica", 5.0, program=program,
                        material_temperature=t)
    assert hot.radius == pytest.approx(base.radius * 1.1 ** (-8 / 3), rel=1e-10)


@settings(max_examples=40, deadline=None)
@given(st.floats(100.0, 1e6), st.floats(1.0, 4.0), st.floats(4.0, 40.0), _t)
def test_glide_scaling(w, n_ratio, n, t):
    vel = math.sqrt(n_ratio) * c.ORBIT_VELOCITY_REPORT
    base = sz.size_rotor(w, vel, n, t, "silica", 5.0, program="glide")
    assert base.lift_to_drag == pytest.approx((1 - n_ratio) / n, rel=1e-9, abs=1e-12)
    assert sz.size_rotor(8 * w, vel, n, t, "silica", 5.0, program="glide").weight_fraction == (
        pytest.approx(2 * base.weight_fraction, rel=1e-10))
    assert sz.size_rotor(w, vel, n, t, "e-glass" if t < 1100 else "rene41", 1.5,
                         program="glide").radius == base.radius


@settings(max_examples=40, deadline=None)
@given(st.floats(1e-3, 1e3), st.floats(3000.0, 15000.0), st.floats(1.0, 1.1))
def test_fig18_fig30_monotone(p, vel, f):
    t0 = sz.max_temperature_from_heating_parameter(p, vel, 5000.0)
    assert sz.max_temperature_from_heating_parameter(p * f, vel, 5000.0) <= t0
    assert sz.max_temperature_from_heating_parameter(p, vel * f, 5000.0) >= t0
    assert sz.temperature_from_load_density(p * f, vel) >= sz.temperature_from_load_density(p, vel)


def test_entry_angle_and_altitude():
    hs = 18000 * u.FT
    res = sz.size_rotor(2000 * u.LBF, 26000 * u.FT, 18.71285311697621, u.degF_to_K(1300.0),
                        "silica", 5.0, scale_height=hs, surface_density=1.225)
    # eq 32 inverted gives back Table 1's 5 deg (N_N from the Table 1 case)
    assert res.entry_angle / u.DEG == pytest.approx(5.0, rel=1e-9)
    assert res.altitude == pytest.approx(hs * math.log(1.225 / res.density), rel=1e-12)
    with pytest.raises(ValueError, match="^load_factor = .*sin"):
        sz.size_rotor(2000 * u.LBF, 3000.0, 50.0, 1000.0, "silica", 5.0, scale_height=hs)
    with pytest.raises(ComputationError, match="below the surface"):
        sz.exponential_altitude(2.0, 1.225, hs)


ARGS = dict(weight=1e4, entry_velocity=8000.0, load_factor=10.0, temperature=1100.0,
            material="silica", safety_factor=5.0)


@pytest.mark.parametrize(
    "change, pattern",
    [
        (dict(weight=0.0), "^weight = 0 N must be > 0"),
        (dict(weight=float("nan")), "^weight = nan N is not finite"),
        (dict(entry_velocity=-1.0), "^entry_velocity = "),
        (dict(load_factor=0.0), "^load_factor = "),
        (dict(temperature=-5.0), "^temperature = "),
        (dict(temperature=2000.0), r"^temperature \(for material 'silica'\) = 2000 K is outside"),
        (dict(material="unobtainium"), "^material = 'unobtainium' is not one of"),
        (dict(safety_factor=0.0), "^safety_factor = 0 is outside the allowed range"),
        (dict(program="parachute"), "^program = 'parachute' is not one of"),
        (dict(coning_angle=0.0), "^coning_angle = 0 rad is outside"),
        (dict(coning_angle=2.0), "^coning_angle = 2 rad is outside"),
        (dict(temperature=get_material("silica").zero_strength_temperature),
         "zero-strength point"),
        (dict(program="glide", entry_velocity=30000.0, load_factor=1.0), r"\|L/D\|"),
    ],
)
def test_size_rotor_bad_input(change, pattern):
    with pytest.raises(ValueError, match=pattern):
        sz.size_rotor(**{**ARGS, **change})


@pytest.mark.parametrize(
    "change, pattern",
    [
        (dict(weight=-1.0), "^weight = "),
        (dict(area=0.0), "^area = "),
        (dict(radius=0.0), "^radius = "),
        (dict(entry_velocity=0.0), "^entry_velocity = "),
        (dict(entry_angle=0.0), "^entry_angle = 0 rad is outside the allowed range"),
        (dict(entry_angle=1.6), "^entry_angle = "),
        (dict(scale_height=float("nan")), "^scale_height = nan"),
        (dict(drag_coefficient=-1.75), "^drag_coefficient = "),
        (dict(eps_vf=0.0), "^eps_vf = "),
    ],
)
def test_idealized_bad_input(change, pattern):
    args = dict(weight=1e4, area=200.0, drag_coefficient=1.75, entry_velocity=7900.0,
                entry_angle=0.1, scale_height=5500.0)
    with pytest.raises(ValueError, match=pattern):
        sz.idealized_ballistic(**{**args, **change})
