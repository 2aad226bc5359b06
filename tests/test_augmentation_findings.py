"""The report's qualitative findings on augmentation (CR-247 Section IX, Figs 38-39), on the model.

Quoted findings: the spiral "could be suppressed by ... an actuator that would tilt
the hub relative to the payload in a direction displaced 90 deg with respect to the
error signal"; the gain that stabilises it "also tended to destabilize one of the
higher modes"; "alleviated by inserting a parallel spring and damping compliance in
series with the actuator".  Measured at the point of the cr247-fig17 entry where
the vehicle is unstable through the spiral alone (``plant.spiral_point``).

What the model gives (the numbers are in the module docstring of
``rotornet_ctrl.augmentation`` and the report page): the displacement that
stabilises the spiral is -90 deg in our convention (the hub tilted 90 deg *behind*
the error in the sense of the spin; the spiral whirls against the spin, so this is
90 deg ahead in the sense of the spiral's own whirl).
"""

import math

import numpy as np
import pytest

from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.augmentation.findings import measure_findings


@pytest.fixture(scope="module")
def findings():
    cset = ap.condition_set("cr247-fig17", n_points=8)
    i, si = ap.spiral_point(cset)
    plant = cset.plant.take(i)
    b = ap.default_bounds(cset.condition)
    f = measure_findings(plant, np.linspace(0.0, 0.2, 81), np.radians(np.arange(-180.0, 180.0, 5.0)),
                         np.geomspace(*b.ks_range, 12), np.geomspace(*b.cs_range, 12), spiral_index=si)
    return f


def test_spiral_is_a_mild_slow_instability(findings):
    z = findings.open_loop_spiral
    assert 0 < z.real < 0.2          # mild: doubles in more than ~3.5 s
    assert abs(z.imag) > abs(z.real)  # a whirl (spiral), not a divergence


def test_spiral_stabilised_near_90_deg_displacement(findings):
    # 90 deg displaced within the 5 deg grid plus 10 deg: the report's figure is not
    # in its text, so "near 90 deg" is all there is to compare with.
    assert abs(abs(math.degrees(findings.best_phase)) - 90.0) <= 15.0
    assert findings.least_stabilising_gain is not None
    # the sign: behind the error in the spin sense stabilises, ahead does not
    assert findings.stabilising_gain_at_minus_90 is not None
    assert findings.stabilising_gain_at_90 is None


def test_a_higher_mode_is_destabilised_by_the_gain(findings):
    assert findings.destabilised, "no mode destabilised: the report's second finding is absent"
    assert min(g for _, _, g in findings.destabilised) <= 1.5 * findings.least_stabilising_gain


def test_series_compliance_relieves_it(findings):
    assert findings.stiff_growth_at_relief_gain > 0
    assert findings.series_growth_at_relief_gain < 0
