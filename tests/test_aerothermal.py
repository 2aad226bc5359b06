"""Heating, radiative equilibrium and friction torque (CR-247 Section IV, eqs 8-12, 24-26)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rotornet_ctrl import aerothermal as at
from rotornet_ctrl import constants as c
from rotornet_ctrl import units as u

# cr247.toml [constants], repeated so the tests run on a bare clone (checked against
# the file in test_sizing.py when it is present).
SIGMA_ENGLISH = 0.475e-12
RIM_RATIO = 0.82
DISK_RATIO = 0.56


def test_eq8_in_report_units():
    # eq 8 directly in Btu/ft^2 s and degR: tau = 2000 R, eps VF = 1.4.
    q_eng = SIGMA_ENGLISH * 1.4 * 2000.0**4
    q_si = at.radiative_heat_flux(u.degR_to_K(2000.0), 1.4)
    # unit conversion only: agreement to round-off
    assert q_si / (u.BTU / u.FT**2) == pytest.approx(q_eng, rel=1e-12)


@given(st.floats(10.0, 5000.0), st.floats(0.2, 2.0))
def test_radiative_inverse_pair(t, e):
    assert at.radiative_equilibrium_temperature(at.radiative_heat_flux(t, e), e) == pytest.approx(
        t, rel=1e-12)


def test_fig13_more_emissive_is_cooler():
    # Fig 13: at one heating rate a larger eps(VF) gives a lower temperature, as e^(-1/4).
    q = 1e5
    t = [at.radiative_equilibrium_temperature(q, e) for e in (1.0, 1.4, 2.0)]
    assert t[0] > t[1] > t[2]
    assert t[0] / t[2] == pytest.approx(2.0**0.25, rel=1e-12)


def test_rim_coefficient_is_082_of_lees():
    # eq 10-12: 0.82 * 22e-9 = 18.04e-9, printed 18e-9 (0.2 % rounding).
    rho, vel, r = 1e-5, 7000.0, 10.0
    qs = at.sphere_stagnation_heating(rho, vel, r)
    assert at.rim_heating_rate(rho, vel, r) / qs == pytest.approx(RIM_RATIO, rel=3e-3)
    assert at.rim_heating_rate(rho, vel, r, coeff=RIM_RATIO * 22e-9) / qs == pytest.approx(
        RIM_RATIO, rel=1e-12)
    assert at.disk_stagnation_heating(rho, vel, r) / qs == pytest.approx(DISK_RATIO, rel=1e-12)


def test_lees_in_report_units():
    # eq 11 evaluated by hand in English units: rho 1e-8 slug/ft^3, R 25 ft, 20,000 ft/s
    q_eng = 22e-9 * math.sqrt(1e-8 / 25.0) * 20000.0**3
    q = at.sphere_stagnation_heating(1e-8 * u.SLUG_PER_FT3, 20000 * u.FT, 25 * u.FT)
    assert q / (u.BTU / u.FT**2) == pytest.approx(q_eng, rel=1e-12)


def test_scaling_laws_vectorised():
    rho = np.array([1e-6, 4e-6])
    q = at.rim_heating_rate(rho, np.array([5000.0, 10000.0]), np.array([10.0, 40.0]))
    # sqrt(4) * 2^3 / sqrt(4) = 8
    assert q[1] / q[0] == pytest.approx(8.0, rel=1e-12)


def test_rim_temperature_table1_point():
    # Table 1 / erratum E4: the idealized max-temperature point gives 1306 degF
    # (the report prints 1310); the inputs are Table 2 eqs 29-31 rounded to 4 digits.
    t = at.rim_temperature(2.867e-8 * u.SLUG_PER_FT3, 22008 * u.FT, 25.23 * u.FT)
    assert u.K_to_degF(t) == pytest.approx(1306.0, abs=1.0)


def test_sutherland_reference_values():
    # USSA 1976 Table: mu(288.15 K) = 1.7894e-5 Pa s; mu(216.65 K) = 1.4216e-5 Pa s
    # (the standard's tabulated values, 5 digits).
    assert at.air_viscosity(288.15) == pytest.approx(1.7894e-5, rel=1e-4)
    assert at.air_viscosity(216.65) == pytest.approx(1.4216e-5, rel=1e-4)


def test_stagnation_temperature_energy():
    # h0 = cp T + u^2/2 conserved: at rest T0 = T; at 1000 m/s adds 1e6/(2 cp)
    assert at.stagnation_temperature(0.0, 250.0) == 250.0
    assert at.stagnation_temperature(1000.0, 250.0) == pytest.approx(
        250.0 + 1e6 / (2 * at.AIR_CP), rel=1e-12)
    assert at.AIR_CP == pytest.approx(1004.7, abs=0.1)


def test_friction_torque_eq26_equals_eq24_25():
    # eq 26 is eq 24 with eq 25 substituted; check with an explicit post-shock state:
    # density ratio 6 across the shock, rho2 u2 = rho1 u1.
    rho1, u1, omega, r, tw = 3e-5, 6000.0, 3.0, 12.0, 1100.0
    rho2, u2 = 6 * rho1, u1 / 6
    mu = at.air_viscosity(0.5 * (at.stagnation_temperature(u1) + tw))
    cf = 0.413 / (omega * r) * math.sqrt(u2 * mu / (rho2 * r))
    t24 = -cf * rho2 / 2 * (omega * r) ** 2 * math.pi * r**3
    assert at.friction_torque(rho1, u1, omega, r, tw) == pytest.approx(t24, rel=1e-12)


def test_friction_torque_opposes_spin_and_scales():
    base = at.friction_torque(1e-5, 7000.0, 2.0, 20.0, 1000.0)
    assert base < 0
    assert at.friction_torque(1e-5, 7000.0, -2.0, 20.0, 1000.0) == pytest.approx(-base)
    # T ~ R^3.5 omega sqrt(rho) at fixed temperatures
    assert at.friction_torque(4e-5, 7000.0, 2.0, 20.0, 1000.0) / base == pytest.approx(2.0)
    assert at.friction_torque(1e-5, 7000.0, 6.0, 20.0, 1000.0) / base == pytest.approx(3.0)
    assert at.friction_torque(1e-5, 7000.0, 2.0, 40.0, 1000.0) / base == pytest.approx(2**3.5)


@settings(max_examples=50)
@given(st.floats(1e-9, 1e-2), st.floats(100.0, 12000.0), st.floats(0.1, 100.0))
def test_heating_monotone(rho, vel, r):
    q = at.rim_heating_rate(rho, vel, r)
    assert at.rim_heating_rate(rho * 1.1, vel, r) > q
    assert at.rim_heating_rate(rho, vel * 1.1, r) > q
    assert at.rim_heating_rate(rho, vel, r * 1.1) < q


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: at.rim_heating_rate(1e-5, 7000.0, 0.0), "radius"),
        (lambda: at.rim_heating_rate(-1e-5, 7000.0, 1.0), "rho"),
        (lambda: at.rim_heating_rate(1e-5, float("nan"), 1.0), "u"),
        (lambda: at.radiative_equilibrium_temperature(-1.0), "q"),
        (lambda: at.radiative_equilibrium_temperature(1.0, eps_vf=0.0), "eps_vf"),
        (lambda: at.air_viscosity(0.0), "temperature"),
        (lambda: at.friction_torque(1e-5, 7000.0, float("nan"), 1.0, 1000.0), "omega"),
        (lambda: at.friction_torque(1e-5, 7000.0, 1.0, -1.0, 1000.0), "radius"),
        (lambda: at.friction_torque(1e-5, 7000.0, 1.0, 1.0, 0.0), "wall_temperature"),
    ],
)
def test_bad_input_names_parameter(call, name):
    with pytest.raises(ValueError, match=rf"^{name} = "):
        call()


def test_constants_used():
    # the SI Stefan-Boltzmann constant is the report's eq 8 value, not CODATA
    assert c.STEFAN_BOLTZMANN / c.STEFAN_BOLTZMANN_CODATA == pytest.approx(0.9987, abs=2e-4)


def test_scalar_fast_path_equals_array_path():
    # plain floats take a math-only path; it must equal the numpy path to round-off
    rho, vel, r, tw, w = 2.3e-5, 6543.0, 11.0, 1020.0, 2.5
    one = np.array([1.0])
    assert at.rim_heating_rate(rho, vel, r) == pytest.approx(
        at.rim_heating_rate(rho * one, vel, r)[0], rel=1e-14)
    assert at.rim_temperature(rho, vel, r) == pytest.approx(
        at.rim_temperature(rho * one, vel, r)[0], rel=1e-14)
    assert at.radiative_heat_flux(tw) == pytest.approx(at.radiative_heat_flux(tw * one)[0],
                                                       rel=1e-14)
    assert at.air_viscosity(tw) == pytest.approx(at.air_viscosity(tw * one)[0], rel=1e-14)
    assert at.stagnation_temperature(vel) == pytest.approx(
        at.stagnation_temperature(vel * one)[0], rel=1e-14)
    assert at.friction_torque(rho, vel, w, r, tw) == pytest.approx(
        at.friction_torque(rho * one, vel, w, r, tw)[0], rel=1e-14)
