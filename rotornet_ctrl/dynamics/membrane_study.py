"""Membrane net against rigid cone: the Fig 37 boundary and the slow whirl (issue 13).

Both models at the same vehicle, coning angle, spin rate and speed; each at its own
steady state (the rigid cone's hinge balance, the membrane's coned equilibrium: the
trajectory's), so the comparison is what the analysis of one trajectory point gives
with each net model.  Verdicts come from the roots (``stability.verdict``).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .membrane import (complex_eigenvalues, complex_matrices, membrane_build, membrane_matrices,
                       vehicle_arguments)

__all__ = ["growth_vs_cg_height", "boundary_table"]


def _vehicle_kw(cond):
    kw = vehicle_arguments(cond)
    del kw["cg_height"]
    return kw


def _max_growth(ev):
    """Largest real part, the exact translation zero left out (one per condition)."""
    from rotornet_ctrl.stability.verdict import max_growth_rate

    return max_growth_rate(ev, 1)


def growth_vs_cg_height(cond, cg_heights, build=None, **build_options):
    """Return the largest growth rate (1/s) of both models over cg heights (m).

    Parameters
    ----------
    cond : FlightCondition
        Scalar rigid-cone condition (its vehicle, coning, spin rate and speed).
    cg_heights : array_like
        Cg heights aft of the hub plane (m).
    build : MembraneBuild, optional
        At the condition's coning angle and b/R.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Membrane and rigid-cone largest growth rates (1/s), each (len(cg_heights),).
    """
    from . import model

    h = np.asarray(cg_heights, dtype=float)
    if build is None:
        bR = float(cond.hub_radius / cond.net_radius)
        build = membrane_build(math.degrees(float(cond.coning)),
                               dataclasses.replace(cond.design, hub_radius_over_R=bR),
                               **build_options)
    lm = membrane_matrices(build, cg_height=h, **_vehicle_kw(cond))
    g_mem = _max_growth(complex_eigenvalues(lm))
    rig = cond.replace(cg_height=h)
    g_rig = _max_growth(model.complex_form(rig).eigenvalues())
    return np.atleast_1d(g_mem), np.atleast_1d(g_rig)


def _static_crossing(build, cond, h):
    """First cg height of h at which det of the complex stiffness (x_p removed) changes sign."""
    lm = membrane_matrices(build, cg_height=h, **_vehicle_kw(cond))
    _, _, K, _, _ = complex_matrices(lm)
    d = np.linalg.det(K[..., 1:, 1:]).real
    idx = np.flatnonzero(np.sign(d[1:]) != np.sign(d[:-1]))
    if not len(idx):
        return math.nan
    i = idx[0]
    return float(h[i] - d[i] * (h[i + 1] - h[i]) / (d[i + 1] - d[i]))


def _first_above(h, g, level):
    idx = np.flatnonzero(g > level)
    if not len(idx):
        return math.nan
    i = idx[0]
    if i == 0:
        return float(h[0])
    return float(h[i - 1] + (level - g[i - 1]) * (h[i] - h[i - 1]) / (g[i] - g[i - 1]))


def boundary_table(base, coning_deg=(10.0, 15.0, 20.0, 25.0, 30.0), hub_radii_over_R=(0.075, 0.15),
                   h_max_over_R=0.4, n_h=161, violent_per_s=0.1, **build_options):
    """Return the Fig 37 comparison: critical cg heights of both models.

    Per coning angle and hub radius (the base vehicle rebalanced at its spin rate):
    the growth at h = 0 (the slow whirl, "spiral"), the first cg height at which a
    root grows faster than ``violent_per_s`` (the violent divergence of Section IX,
    a stated threshold: the divergent root grows at ~0.1 Omega within a metre), and
    the membrane's static boundary (det of the complex stiffness through 0).

    Returns
    -------
    list of dict
        Rows: ``coning_deg``, ``b_over_R``, ``growth_h0_membrane``,
        ``growth_h0_rigid`` (1/s), ``h_violent_membrane_m``, ``h_violent_rigid_m``,
        ``h_static_membrane_m``, ``qbar_membrane_Pa``, ``qbar_rigid_Pa``,
        ``decel_membrane_g``, ``decel_rigid_g``.
    """
    from rotornet_ctrl.constants import G0

    from .membrane import steady_state

    rows = []
    R = float(base.net_radius)
    h = np.linspace(-0.05 * R, h_max_over_R * R, n_h)
    for bR in hub_radii_over_R:
        for cd in coning_deg:
            cond = base.rebalanced(coning=math.radians(cd), hub_radius=bR * R)
            build = membrane_build(cd, dataclasses.replace(cond.design, hub_radius_over_R=bR),
                                   **build_options)
            gm, gr = growth_vs_cg_height(cond, h, build)
            g0m, g0r = growth_vs_cg_height(cond, [0.0], build)
            q, a = steady_state(build, cond.spin_rate, cond.net_mass, cond.net_radius,
                                cond.total_mass)
            rows.append({
                "coning_deg": cd, "b_over_R": bR,
                "growth_h0_membrane": float(g0m[0]), "growth_h0_rigid": float(g0r[0]),
                "h_violent_membrane_m": _first_above(h, gm, violent_per_s),
                "h_violent_rigid_m": _first_above(h, gr, violent_per_s),
                "h_static_membrane_m": _static_crossing(build, cond, h),
                "qbar_membrane_Pa": float(q), "qbar_rigid_Pa": float(cond.dynamic_pressure),
                "decel_membrane_g": float(a) / G0, "decel_rigid_g": float(cond.deceleration) / G0,
            })
    return rows
