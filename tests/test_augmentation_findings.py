"""The report's qualitative findings on augmentation (CR-247 Section IX, Figs 38-39), on the model.

Quoted findings: the spiral "could be suppressed by ... an actuator that would tilt
the hub relative to the payload in a direction displaced 90 deg with respect to the
error signal"; the gain that stabilises it "also tended to destabilize one of the
higher modes"; "alleviated by inserting a parallel spring and damping compliance in
series with the actuator".  Measured at the point of the cr247-fig17 entry where
the vehicle is unstable through the spiral alone (``plant.spiral_point``).

Rigid net tilt (the default; CR-247 Section IX's (nearly) rigid tilt of the net on
the hub) with report_default's hub ring b/R = 0.15 and cg 0.9 m aft (scaled with R
for the case vehicle).  The spiral-only point is the entry's last sample
(4.33 deg coning, Omega = 120.7 rad/s, spiral +0.0657 - 0.692i 1/s); the 30.4 deg
point, whose single growing root +2.91 + 1.93i 1/s is the violent divergence, is not
a spiral point (``spiral_point`` asks for growth below the divergence threshold).
What the model gives there (``measure_findings`` with the grids of the fixture):
all three findings hold.  The displacement that stabilises the spiral is -90 deg in
our convention (best phase -85 deg on the 5 deg grid; the
hub tilted 90 deg *behind* the error in the sense of the spin; the spiral whirls
against the spin, so this is 90 deg ahead in the sense of the spiral's own whirl),
least gain 0.039 (0.0394 at -90 deg); the nutation is destabilised at |A| = 0.0080
(a fifth of it; at b/R = 0.075 and 0.5 m it was a tenth, 0.006 against 0.062); the
series compliance turns +1.10 1/s into -0.077 1/s.
"""

import math

import numpy as np
import pytest

from rotornet_ctrl.augmentation import plant as ap
from rotornet_ctrl.augmentation.findings import measure_findings


@pytest.fixture(scope="module")
def findings():
    cset = ap.condition_set("cr247-fig17", n_points=8, net_model="rigid")
    assert cset.condition.net_tilt == "rigid"
    i, si = ap.spiral_point(cset)
    plant = cset.plant.take(i)
    _, _, names = ap.open_loop_names(cset.condition.take(i), plant)
    assert names[si] == "spiral"
    b = ap.default_bounds(cset.condition)
    f = measure_findings(plant, np.linspace(0.0, 0.2, 81), np.radians(np.arange(-180.0, 180.0, 5.0)),
                         np.geomspace(*b.ks_range, 12), np.geomspace(*b.cs_range, 12), spiral_index=si,
                         branch_names=names)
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
    # the mode is a higher one (not the spiral, not the path artefact): the nutation
    names = {n for _, n, _ in findings.destabilised}
    assert "spiral" not in names and not any(n.startswith("path") for n in names)
    assert "nutation" in names


def test_series_compliance_relieves_it(findings):
    assert findings.stiff_growth_at_relief_gain > 0
    assert findings.series_growth_at_relief_gain < 0


def test_crossing_gains_resolved_independently_of_the_grid():
    """Regression (issue 9): the committed nutation crossing 0.0103 was the grid's step
    (101 points over 0-0.5); a fine grid gives ~0.0056.  The refined crossings must
    not depend on the coarse grid: two coarse grids, and a brute-force fine locus
    (step 2e-5, followed from |A| = 0) as the independent oracle, within twice
    CROSSING_RESOLUTION.  Nothing b/R-specific is asserted."""
    from rotornet_ctrl.augmentation.findings import CROSSING_RESOLUTION
    from rotornet_ctrl.augmentation.maps import tilt_gain_locus

    cset = ap.condition_set("cr247-fig17", n_points=8, net_model="rigid")
    i, si = ap.spiral_point(cset)
    plant = cset.plant.take(i)
    _, _, names = ap.open_loop_names(cset.condition.take(i), plant)
    b = ap.default_bounds(cset.condition)
    ph = np.radians([-90.0])
    ks, cs = np.geomspace(*b.ks_range, 3), np.geomspace(*b.cs_range, 3)
    coarse = [measure_findings(plant, np.linspace(0.0, 0.5, n), ph, ks, cs, spiral_index=si,
                               branch_names=names) for n in (26, 101)]
    nut = [dict((nm, g) for _, nm, g in f.destabilised)["nutation"] for f in coarse]
    least = [f.least_stabilising_gain for f in coarse]
    fine = np.arange(0.0, 0.1 + 1e-12, 2e-5)
    loc = tilt_gain_locus(plant, fine, ph[0], spiral_index=si)
    j = names.index("nutation")
    g_nut = float(loc.gains[np.argmax(loc.roots[:, j].real > 0)])
    g_sp = float(loc.gains[np.argmax(loc.roots[:, si].real < 0)])
    tol = 2 * CROSSING_RESOLUTION
    assert all(abs(x - g_nut) <= tol for x in nut), (nut, g_nut)
    assert all(abs(x - g_sp) <= tol for x in least), (least, g_sp)
    # the coarse grid's step (0.02 and 0.005) is far larger than the tolerance
    assert np.diff(coarse[0].gain_grid).max() > 10 * tol
