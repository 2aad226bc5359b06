"""Unit conversions at the edge (exact definitions) and the report's constants in SI."""

import math

import pytest

from rotornet_ctrl import constants as c
from rotornet_ctrl import units as u


def test_exact_definitions():
    # NIST SP 811: 1 ft = 0.3048 m, 1 lbf = 4.4482216152605 N, 1 slug = 14.5939029 kg.
    assert u.SLUG == pytest.approx(14.5939029372, rel=1e-10)
    assert u.degF_to_K(-459.67) == 0.0
    assert u.K_to_degF(u.degF_to_K(1308.0)) == pytest.approx(1308.0, abs=1e-12)


def test_report_stefan_boltzmann_is_close_to_codata():
    # eq (8): 0.475e-12 Btu/ft^2 s R^4 is the report's rounding of sigma; 0.5 % covers it.
    assert c.STEFAN_BOLTZMANN == pytest.approx(c.STEFAN_BOLTZMANN_CODATA, rel=5e-3)


def test_rim_coefficient_round_trip():
    # eq (12) in SI then back: q[Btu/ft^2 s] must equal 18e-9 sqrt(rho/R) u^3 in English.
    rho_e, r_e, u_e = 3e-9, 49.0, 45000.0
    q_english = 18e-9 * math.sqrt(rho_e / r_e) * u_e**3
    k = c.lees_coefficient_si(18e-9)
    q_si = k * math.sqrt(rho_e * u.SLUG_PER_FT3 / (r_e * u.FT)) * (u_e * u.FT) ** 3
    assert q_si / (u.BTU / u.FT**2) == pytest.approx(q_english, rel=1e-12)


@pytest.mark.parametrize(
    "text, report, si, expected",
    [
        ("2000 lb", "lbf", "N", 2000 * u.LBF),
        ("2000", "lbf", "N", 2000 * u.LBF),
        ("26000 ft/s", "ft/s", "m/s", 26000 * u.FT),
        ("1600 degF", "degF", "K", u.degF_to_K(1600.0)),
        ("36000 ft/s", "ft/s", "m/s", 36000 * u.FT),
        ("5 deg", "deg", "rad", 5 * u.DEG),
    ],
)
def test_parse_quantity(text, report, si, expected):
    assert u.parse_quantity(text, report, si, "x") == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("text", ["abc", "nan", "3 parsecs/wombat", "2 m"])
def test_parse_quantity_rejects(text):
    with pytest.raises(ValueError, match="weight"):
        u.parse_quantity(text, "lbf", "N", "weight")
