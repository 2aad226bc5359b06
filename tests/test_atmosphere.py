"""Atmosphere models against published tables, their definitions and each other."""

import math

import numpy as np
import pytest

from rotornet_ctrl.atmosphere import (
    MARS_MEAN,
    US1962,
    ExponentialAtmosphere,
    MarsMeanAtmosphere,
    earth_exponential,
)

# Published 1962 densities (kg/m^3) at geometric altitude (km), reference/sources.md
# "Earth: U.S. Standard Atmosphere 1962" [C].  They are quoted to 4 significant digits,
# so the rounding alone is up to 5e-4 relative; tolerance 6e-4.
PUBLISHED_1962 = {79.994: 2.001e-5, 90: 3.170e-6, 100: 4.974e-7, 110: 9.829e-8,
                  120: 2.436e-8, 150: 1.836e-9, 160: 1.159e-9, 300: 3.585e-11,
                  500: 1.577e-12, 700: 1.537e-13}


@pytest.mark.parametrize("z_km, rho", sorted(PUBLISHED_1962.items()))
def test_1962_against_published_densities(z_km, rho):
    assert US1962.density(z_km * 1e3) == pytest.approx(rho, rel=6e-4)


# U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, Table I) densities at geometric altitude,
# 5 significant digits (recalled values, cross-checked by their agreement here with the
# independent 1962 layer definitions).  1962 = 1976 below 51 km, so the only difference
# allowed is the 5-digit rounding of the table (up to 1e-4): tolerance 2e-4.
PUBLISHED_1976 = {0: 1.2250, 5: 0.73643, 10: 0.41351, 20: 0.088910, 30: 0.018410,
                  40: 0.0039957, 50: 0.0010269}


@pytest.mark.parametrize("z_km, rho", sorted(PUBLISHED_1976.items()))
def test_1962_equals_1976_below_51_km(z_km, rho):
    assert US1962.density(z_km * 1e3) == pytest.approx(rho, rel=2e-4)


def test_1962_sea_level_and_layer_temperatures():
    # The defining values: 288.15 K, 101325 Pa at sea level, 216.65 K from 11 to 20 km',
    # 270.65 K at 47-52 km', 180.65 K at 79-88.743 km' (sources.md); exact to round-off.
    assert US1962.pressure(0.0) == pytest.approx(101325.0, rel=1e-12)
    assert US1962.temperature(0.0) == pytest.approx(288.15, rel=1e-12)
    r0 = 6356766.0
    z_of_h = lambda h: r0 * h / (r0 - h)  # noqa: E731
    for h, t in [(15e3, 216.65), (50e3, 270.65), (85e3, 180.65)]:
        assert US1962.temperature(z_of_h(h)) == pytest.approx(t, rel=1e-12)
    # Above 90 km the molecular-scale temperature is linear in geometric altitude:
    # 180.65 + 3*10 = 210.65 K at 100 km, +5*10 = 260.65 at 110, +10*10 = 360.65 at 120.
    assert US1962.temperature(np.array([100e3, 110e3, 120e3])) == pytest.approx(
        [210.65, 260.65, 360.65], rel=1e-12)


def test_1962_pressure_is_hydrostatic_across_layers():
    # dp/dz = -rho g must hold everywhere (second path to the closed-form layer integrals);
    # central difference with dz = 1 m: truncation ~ (dz/H)^2 ~ 1e-8, tolerance 1e-6.
    z = np.array([1e3, 11.5e3, 25e3, 48e3, 70e3, 89.9e3, 90.1e3, 105e3, 140e3, 400e3, 650e3])
    dz = 1.0
    dpdz = (US1962.pressure(z + dz) - US1962.pressure(z - dz)) / (2 * dz)
    g = 9.80665 * (6356766.0 / (6356766.0 + z)) ** 2
    np.testing.assert_allclose(dpdz, -US1962.density(z) * g, rtol=1e-6)


def test_dlogrho_dh_matches_finite_difference():
    # Analytic d(ln rho)/dh against a central difference (dz = 1 m, error ~1e-8); also the
    # scalar and array paths must agree to round-off.
    z = np.array([0.5e3, 15e3, 40e3, 60e3, 85e3, 95e3, 130e3, 250e3])
    fd = (np.log(US1962.density(z + 1.0)) - np.log(US1962.density(z - 1.0))) / 2.0
    np.testing.assert_allclose(US1962.dlogrho_dh(z), fd, rtol=1e-6)
    for zi in z:
        assert US1962.dlogrho_dh(float(zi)) == pytest.approx(US1962.dlogrho_dh(z)[z == zi][0],
                                                             rel=1e-13)


def test_scalar_and_vector_paths_agree():
    z = np.linspace(-5e3, 700e3, 2001)
    rho_v = US1962.density(z)
    rho_s = np.array([US1962.density(float(zi)) for zi in z])
    np.testing.assert_allclose(rho_v, rho_s, rtol=1e-13)
    assert rho_v.shape == z.shape and np.all(np.diff(rho_v) < 0)


def test_properties_speed_of_sound_and_viscosity_at_sea_level():
    # Standard sea-level values: a = 340.294 m/s, mu = 1.7894e-5 Pa s (1962 and 1976 tables).
    s = US1962.properties(0.0)
    assert s.speed_of_sound == pytest.approx(340.294, abs=1e-3)
    assert s.viscosity == pytest.approx(1.7894e-5, rel=1e-4)
    s2 = US1962.properties(np.array([0.0, 50e3]))
    assert s2.density.shape == (2,)


@pytest.mark.parametrize("h", [-5001.0, 700001.0, math.nan, math.inf])
def test_out_of_range_raises_naming_altitude_and_range(h):
    with pytest.raises(ValueError, match=r"altitude = .* outside the range .*\[-5000, 700000\] m"):
        US1962.density(h)
    with pytest.raises(ValueError, match="outside the range"):
        US1962.density(np.array([0.0, h]))


def test_exponential_model_and_idealized_earth():
    hs = 18000 * 0.3048
    atm = earth_exponential(hs)
    h = np.array([0.0, hs, 3 * hs])
    np.testing.assert_allclose(atm.density(h), 1.225 * np.exp(-h / hs), rtol=1e-14)
    np.testing.assert_allclose(atm.dlogrho_dh(h), -1 / hs, rtol=1e-14)
    with pytest.raises(ValueError, match="scale_height"):
        ExponentialAtmosphere(1.0, -1.0, 250.0, 28.96)
    with pytest.raises(ValueError, match="outside the range"):
        atm.density(800e3)


def test_mars_mean_model_parameters_and_range():
    # sources.md "Mars" [V]: rho_0 0.020 kg/m^3, h_s 11.1 km, p_0 636 Pa, 210 K.
    assert MARS_MEAN.density(0.0) == pytest.approx(0.020)
    assert MARS_MEAN.density(11.1e3) == pytest.approx(0.020 / math.e)
    assert MARS_MEAN.pressure(0.0) == pytest.approx(636.0)
    # Speed of sound of CO2 at 210 K, gamma 1.30: about 229 m/s (sqrt(gamma R T)).
    assert MARS_MEAN.speed_of_sound(0.0) == pytest.approx(228.85, abs=0.1)
    custom = MarsMeanAtmosphere(surface_density=0.04, scale_height=9e3)
    assert custom.density(9e3) == pytest.approx(0.04 / math.e)
    with pytest.raises(ValueError, match="Mars"):
        MARS_MEAN.density(400e3)


# Above 51 km the standards differ.  sources.md gives the 1962/1976 density ratio [C]; with
# 1976 densities (NOAA-S/T 76-1562 Table I, recalled to 4-5 digits) our 1962 model must give
# those ratios.  Tolerance 0.002: the ratios are quoted to 3 digits.
RATIO_1962_1976 = {70: (8.2829e-5, 1.057), 80: (1.8458e-5, 1.083), 90: (3.416e-6, 0.928),
                   100: (5.604e-7, 0.888), 120: (2.222e-8, 1.097), 150: (2.076e-9, 0.885)}


@pytest.mark.parametrize("z_km, pair", sorted(RATIO_1962_1976.items()))
def test_1962_differs_from_1976_above_51_km_as_published(z_km, pair):
    rho76, ratio = pair
    assert US1962.density(z_km * 1e3) / rho76 == pytest.approx(ratio, abs=0.002)
