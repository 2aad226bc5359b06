"""FlightCondition's vehicle / rebalanced / stack / take: the one place for each job."""

import math

import numpy as np
import pytest

from rotornet_ctrl import dynamics
from rotornet_ctrl.dynamics import VEHICLE_FIELDS, FlightCondition


def test_vehicle_round_trips_through_from_equilibrium():
    c = FlightCondition.report_default()
    again = FlightCondition.from_equilibrium(c.coning, c.spin_rate, speed=c.speed, **c.vehicle())
    # the same explicit solve on the same inputs: equal to round-off
    np.testing.assert_allclose(again.deceleration, c.deceleration, rtol=1e-14)
    assert set(c.vehicle()) == set(VEHICLE_FIELDS)


def test_rebalanced_matches_a_fresh_equilibrium_and_scales_hub_inertia_as_b_squared():
    c = FlightCondition.report_default()
    r = c.rebalanced(coning=math.radians(30.0), hub_radius=2 * float(c.hub_radius))
    fresh = FlightCondition.from_equilibrium(
        math.radians(30.0), c.spin_rate, speed=c.speed,
        **{**c.vehicle(), "hub_radius": 2 * float(c.hub_radius),
           "hub_polar_inertia": 4 * float(c.hub_polar_inertia),
           "hub_transverse_inertia": 4 * float(c.hub_transverse_inertia)})
    np.testing.assert_allclose(r.dynamic_pressure, fresh.dynamic_pressure, rtol=1e-14)
    hinge, axial = r.equilibrium_residuals()
    assert abs(float(hinge)) < 1e-12 and abs(float(axial)) < 1e-12
    with pytest.raises(ValueError, match="unknown vehicle field"):
        c.rebalanced(cg_hieght=1.0)


def test_stack_take_subset_are_inverse():
    c = FlightCondition.report_default()
    conds = [c.rebalanced(cg_height=h) for h in (0.1, 0.2, 0.3)]
    batch = FlightCondition.stack(conds)
    assert batch.shape == (3,)
    for i, ci in enumerate(conds):
        np.testing.assert_array_equal(dynamics.matrices(batch.take(i)).M, dynamics.matrices(ci).M)
    sub = batch.subset([2, 0])
    np.testing.assert_array_equal(np.asarray(sub.cg_height), [0.3, 0.1])
    with pytest.raises(ValueError, match="index"):
        batch.take(3)
    with pytest.raises(ValueError, match="net_tilt"):
        FlightCondition.stack([c, FlightCondition.report_default(net_tilt="flap")])
