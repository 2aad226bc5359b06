"""Numeric fingerprint of the generated 8-DOF matrices (sympy's test_kane5 style).

``tests/data/dynamics_fingerprint.json`` holds the generated matrices evaluated at four
seeded random parameter points, captured from ``_generated.py`` as committed at d92e88f,
before the derivation was reorganised for speed and the two kinematics became one
function of the lead-lag participation kappa.  Any rewrite of the derivation must give
the same physics: the same matrices to round-off at the same points, for both kinematics.
"""

import json
from pathlib import Path

import numpy as np
import pytest

from rotornet_ctrl.dynamics import _generated as gen

DATA = json.loads((Path(__file__).parent / "data" / "dynamics_fingerprint.json").read_text())
POINTS = DATA["points"]


def _args(point, kappa):
    a = dict(point["arguments"], kappa=float(kappa))
    return [a[n] for n in gen.ARGUMENTS]


@pytest.mark.parametrize("kappa", [0, 1])
@pytest.mark.parametrize("ip", range(len(POINTS)))
def test_generated_matrices_match_the_fingerprint(ip, kappa):
    """Every matrix by origin equals the captured one; tolerance: round-off.

    rtol 1e-9 relative to the largest entry of each matrix: the generated expressions
    are cse'd differently after a rewrite, so the sums are evaluated in another order
    (a few ulp of the largest term), never a different physics (which moves entries
    by O(1) of their size).
    """
    point = POINTS[ip]
    got = dict(zip(gen.MATRICES, gen.linear_matrices(*_args(point, kappa)), strict=True))
    assert tuple(DATA["matrices"]) == tuple(gen.MATRICES)
    for name, ref in point[f"kappa{kappa}"].items():
        ref = np.asarray(ref)
        scale = max(np.abs(ref).max(), 1e-300)
        np.testing.assert_allclose(got[name], ref, rtol=0, atol=1e-9 * scale,
                                   err_msg=f"{name}, kappa={kappa}, point {ip}")


@pytest.mark.parametrize("ip", range(len(POINTS)))
def test_equilibrium_terms_match_the_fingerprint(ip):
    """The collective hinge terms and the drag do not depend on kappa (rtol 1e-12)."""
    point = POINTS[ip]
    for kappa in (0, 1):
        got = gen.equilibrium_terms(*_args(point, kappa))
        np.testing.assert_allclose(got, point["equilibrium_terms"], rtol=1e-12)


def test_kappa_interpolates_between_the_kinematics():
    """kappa enters the generated matrices as a polynomial of degree <= 2 (the lead-lag
    turn kappa sin(beta) eta is first order in the coordinates; the Lagrangian is
    quadratic), so a value between 0 and 1 is the quadratic through 0, 1/2, 1: here
    the second difference at 0, 1/2, 1 fixes the curvature and predicts kappa = 1/4
    and 3/4 exactly (to round-off, rtol 1e-9 of the largest entry)."""
    point = POINTS[0]
    vals = {k: np.array(gen.linear_matrices(*_args(point, k))) for k in (0, 0.25, 0.5, 0.75, 1)}
    a0, ah, a1 = vals[0], vals[0.5], vals[1]
    # Lagrange interpolation through kappa = 0, 1/2, 1
    for k in (0.25, 0.75):
        l0 = (k - 0.5) * (k - 1) / 0.5
        lh = k * (k - 1) / -0.25
        l1 = k * (k - 0.5) / 0.5
        pred = l0 * a0 + lh * ah + l1 * a1
        np.testing.assert_allclose(vals[k], pred, rtol=0, atol=1e-9 * np.abs(a1).max())
