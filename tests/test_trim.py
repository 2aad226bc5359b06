"""Trim angle of attack and the attitude time constant (rotornet_ctrl.aero.trim)."""

import math

import pytest

from rotornet_ctrl.aero import trim
from rotornet_ctrl.aero.table import aero_table
from rotornet_ctrl.errors import ComputationError
from rotornet_ctrl.guidance.glide import GlideSpec

B20 = math.radians(20.0)


def test_cg_at_centre_of_pressure_trims_there():
    # report VII.E: the cg must sit on the pressure centre's line; brentq to 1e-12 rad
    t = aero_table()
    a = math.radians(15.0)
    e = t.value("center_of_pressure", B20, a)
    tp = trim.trim_from_cg_offset(t, B20, e)
    assert tp.angle_of_attack == pytest.approx(a, abs=1e-8)
    assert tp.lift_to_drag == pytest.approx(t.lift_to_drag(B20, a), rel=1e-9)
    assert tp.moment_slope > 0  # the coned net is statically stable (cp behind the cg)
    assert trim.cg_offset_for_trim(t, B20, a) == pytest.approx(e, rel=1e-9)


def test_hub_tilt_is_a_cg_offset_in_net_axes():
    t = aero_table()
    h, d = 0.5, math.radians(3.0)
    a = trim.trim_from_hub_tilt(t, B20, d, h).angle_of_attack
    b = trim.trim_angle_of_attack(t, B20, h * math.sin(d), h * math.cos(d)).angle_of_attack
    assert a == b
    assert trim.cg_moment(t, B20, a, h * math.sin(d), h * math.cos(d)) == pytest.approx(
        0.0, abs=1e-10)


def test_moment_source_trim():
    t = aero_table()
    tp = trim.trim_from_moment(t, B20, -0.05)
    assert t.value("moment", B20, tp.angle_of_attack) == pytest.approx(0.05, abs=1e-10)


def test_flat_disk_has_no_offset_trim():
    # Newtonian flat disk: uniform pressure, no moment about the centre at any incidence
    with pytest.raises(ComputationError, match="no trim"):
        trim.trim_from_cg_offset(aero_table(), 0.0, 0.02)


def test_attitude_time_constant_from_the_linear_model():
    # the precession mode's decay of the report's vehicle; the guidance's default is it
    from rotornet_ctrl.dynamics import FlightCondition

    tau, period = trim.attitude_time_constant(FlightCondition.report_default())
    assert tau == pytest.approx(GlideSpec().attitude_time_constant, rel=0.01)
    assert period < tau
