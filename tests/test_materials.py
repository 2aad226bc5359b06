"""Fibre strength tables, working stress and the temperature-weight parameter (Section VIII)."""

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rotornet_ctrl import constants as c
from rotornet_ctrl import materials as mt
from rotornet_ctrl import units as u

NAMES = ["silica", "e-glass", "s-glass", "x37b-glass", "rene41", "ht1"]


def test_all_materials_listed():
    assert sorted(mt.MATERIALS) == sorted(NAMES)
    for name in NAMES:
        m = mt.get_material(name)
        assert m.name == name
        # every table cites a source with a sources.md confidence tag
        assert any(tag in m.source for tag in ("[V]", "[M]", "[C]", "[D]"))
        assert "Approximation" in m.source


def test_x37b_zero_at_1500F():
    # Section V: "X-37B glass fiber, which has a zero-strength temperature of 1500 degF"
    m = mt.get_material("x37b-glass")
    assert u.K_to_degF(m.zero_strength_temperature) == pytest.approx(1500.0, abs=1e-9)
    assert m.ultimate_strength(m.zero_strength_temperature) == 0.0
    assert m.ultimate_strength(u.degF_to_K(1400.0)) > 0.0


def test_densities_from_sources():
    # sources.md densities (g/cc): E 2.58 [V], S 2.48 [V], silica 2.20 [M], Rene 8.25 [M],
    # HT-1 1.38 [M]
    expect = {"e-glass": 2580, "s-glass": 2480, "silica": 2200, "rene41": 8250, "ht1": 1380}
    for k, rho in expect.items():
        assert mt.get_material(k).density == rho
    # eq 49: silica 0.080 lb/in^3, within 1 % of 2200 kg/m^3 (2214)
    assert mt.get_material("silica").density * c.G0 / (u.LBF / u.INCH**3) == pytest.approx(
        0.080, rel=0.01)


def test_table_points_reproduced():
    # the PCHIP interpolant passes through the table points exactly (to round-off)
    for m in mt.MATERIALS.values():
        t = np.array([p[0] for p in m.table])
        s = np.array([p[1] for p in m.table])
        np.testing.assert_allclose(m.ultimate_strength(t), s, rtol=1e-12, atol=1e-3)


def test_source_values():
    # spot values quoted in sources.md
    e = mt.get_material("e-glass")
    assert e.ultimate_strength(23 + 273.15) == pytest.approx(3.45e9)
    assert e.ultimate_strength(538 + 273.15) == pytest.approx(1.73e9)
    s = mt.get_material("s-glass")
    assert s.ultimate_strength(371 + 273.15) == pytest.approx(4.45e9)
    r = mt.get_material("rene41")
    assert r.ultimate_strength(870 + 273.15) == pytest.approx(0.70e9)
    si = mt.get_material("silica")
    # pristine silica 5.9 GPa at room temperature [V], within 1 % (855 ksi = 5.895 GPa)
    assert si.ultimate_strength(295.0) == pytest.approx(5.9e9, rel=0.01)


def test_silica_honours_glide_crosscheck():
    # sources.md [C]: the glide example implies ~200 ksi ultimate at ~1650-1800 degF.
    si = mt.get_material("silica")
    s = si.ultimate_strength(u.degF_to_K(np.array([1650.0, 1725.0, 1800.0]))) / u.KSI
    assert s[1] == pytest.approx(200.0, rel=1e-9)
    # within 10 % of 200 ksi over the whole band
    assert np.all(np.abs(s / 200.0 - 1) < 0.10)


@settings(max_examples=60)
@given(st.sampled_from(NAMES), st.floats(0.0, 1.0), st.floats(0.0, 1.0))
def test_strength_monotone_non_increasing(name, a, b):
    m = mt.get_material(name)
    t1, t2 = sorted((a * m.zero_strength_temperature, b * m.zero_strength_temperature))
    assert m.ultimate_strength(t2) <= m.ultimate_strength(t1) + 1e-6


def test_below_table_is_room_temperature_value():
    m = mt.get_material("silica")
    assert m.ultimate_strength(0.0) == m.ultimate_strength(m.table_start_temperature)


def test_working_stress_sf_and_margin():
    m = mt.get_material("rene41")
    t = 1000.0
    su = m.ultimate_strength(t)
    assert m.working_stress(t, safety_factor=2.5) == pytest.approx(su / 2.5)
    # eq 16: s_w = s_ult / (1 + M.S.)
    assert m.working_stress(t, margin=1.5) == pytest.approx(su / 2.5)
    with pytest.raises(ValueError, match="exactly one"):
        m.working_stress(t)
    with pytest.raises(ValueError, match="exactly one"):
        m.working_stress(t, safety_factor=2.0, margin=1.0)
    with pytest.raises(ValueError, match="^safety_factor = "):
        m.working_stress(t, safety_factor=0.0)
    with pytest.raises(ValueError, match="^margin = "):
        m.working_stress(t, margin=-0.5)


def test_scaled_copy():
    m = mt.get_material("x37b-glass")
    h = m.scaled(0.6)
    t = np.linspace(300.0, m.zero_strength_temperature, 17)
    np.testing.assert_allclose(h.ultimate_strength(t), 0.6 * m.ultimate_strength(t), rtol=1e-12,
                               atol=1e-6)
    assert h.strength_scale == pytest.approx(0.6)
    assert h.density == m.density and h.zero_strength_temperature == m.zero_strength_temperature
    assert m.strength_scale == 1.0  # the original is untouched (frozen)
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.density = 1.0


def test_specific_strength_definition():
    m = mt.get_material("silica")
    # eq 39: lambda = s / (rho g)
    assert m.specific_strength(1000.0) == pytest.approx(
        m.ultimate_strength(1000.0) / (2200.0 * c.G0))
    assert m.specific_strength(1000.0, 5.0) == pytest.approx(m.specific_strength(1000.0) / 5)


def test_temperature_weight_parameter_and_optimum():
    for m in mt.MATERIALS.values():
        t_opt = m.optimum_temperature()
        grid = np.linspace(m.table_start_temperature, m.zero_strength_temperature, 2001)
        f = m.temperature_weight_parameter(grid)
        # the optimiser's answer is at least as good as a dense grid (to 1e-6)
        assert m.temperature_weight_parameter(t_opt) >= f.max() * (1 - 1e-6)
        # the parameter is proportional to eps^(2/3) / SF, so the optimum does not move
        assert m.temperature_weight_parameter(t_opt, 1.4, 5.0) == pytest.approx(
            m.temperature_weight_parameter(t_opt) * 1.4 ** (2 / 3) / 5.0)
        assert m.optimum_temperature(1.4, 5.0) == pytest.approx(t_opt, abs=0.5)
    # Fig 32 / Section VIII: the silica peak is flat over ~400 degF near the report's
    # 1600-1650 degF design points: within 10 % of the peak from 1500 to 1900 degF
    # ("relatively flat" is the report's word; 10 % is our reading of it).
    si = mt.get_material("silica")
    t_opt = si.optimum_temperature()
    assert 1500.0 < u.K_to_degF(t_opt) < 1900.0
    band = si.temperature_weight_parameter(u.degF_to_K(np.array([1500.0, 1900.0])))
    assert np.all(band > 0.90 * si.temperature_weight_parameter(t_opt))
    # HT-1 is "far too sensitive to temperature": its peak is far below silica's
    assert mt.get_material("ht1").temperature_weight_parameter(
        mt.get_material("ht1").optimum_temperature()) < 0.1 * si.temperature_weight_parameter(
        t_opt)


def test_bad_inputs():
    with pytest.raises(ValueError, match="^material = 'kevlar' is not one of"):
        mt.get_material("kevlar")
    m = mt.get_material("x37b-glass")
    with pytest.raises(ValueError, match=r"temperature \(for material 'x37b-glass'\) = .* range"):
        m.ultimate_strength(u.degF_to_K(1600.0))
    with pytest.raises(ValueError, match="range"):
        m.ultimate_strength(-1.0)
    with pytest.raises(ValueError, match="not finite"):
        m.ultimate_strength(float("nan"))
    with pytest.raises(ValueError, match="^factor = "):
        m.scaled(0.0)
    with pytest.raises(ValueError, match="range"):
        m.ultimate_strength(np.array([300.0, 2000.0]))


def test_scalar_fast_path_equals_array_path():
    # plain floats use the PCHIP pieces directly; same cubic, so equal to round-off
    for m in mt.MATERIALS.values():
        t = np.linspace(0.0, m.zero_strength_temperature, 501)
        arr = m.ultimate_strength(t)
        one = np.array([m.ultimate_strength(float(x)) for x in t])
        np.testing.assert_allclose(one, arr, rtol=1e-12, atol=1e-6 * arr.max())
        assert m.working_stress(float(t[100]), safety_factor=2.0) == pytest.approx(arr[100] / 2)
