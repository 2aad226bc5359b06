"""Convective heating distributions on the sphere and the flat disk (CR-247 Figs 14-15).

* Sphere: Lees' laminar distribution in the hypersonic limit (L. Lees, "Laminar heat
  transfer over blunt-nosed bodies at hypersonic flight speeds", Jet Propulsion 26,
  1956), with theta the angle from the stagnation point::

      q/q_s = 2 theta sin(theta) cos^2(theta) / sqrt(D),
      D = theta^2 - theta sin(4 theta)/2 + (1 - cos(4 theta))/8

* Any axisymmetric face: Lees' local-similarity integral (rho mu ~ p) for a given
  pressure distribution, edge velocity from the isentropic expansion of the
  stagnation gas (gamma = 1.4)::

      q(s)/q(0) = p u_e r / sqrt(2 int_0^s p u_e r^2 ds) / sqrt(2 (du_e/ds)_0)

  On the sphere with Newtonian p = p_0 cos^2(theta) it reproduces the closed form
  within 1 % to theta = 1.2 rad (a test).
* Flat disk: the report takes its distribution from Reference 10 (not in the text),
  quoting 0.56 of the sphere's stagnation heating at the centre and 0.82 at the rim
  (eq 10).  Model here: p/p_0 = 1 - c1 x^2 - c2 x^m (x = r/R), c1 = 0.56^4 so that
  the stagnation velocity gradient gives the report's 0.56 (q ~ sqrt(du_e/ds)),
  c2 = 1 - p*/p_0 - c1 so the rim is at the sonic pressure p*/p_0 = 0.528, m = 8
  (the expansion confined to the outer fifth of the face).  This local-similarity
  disk reaches only 0.64 of q_s(R) at the rim, not 0.82: the corner's heating is
  not a locally similar flow, and the report's eq (10) rests on the measured value.

Everything is a ratio to the stagnation heating of a sphere of the same radius (-).
"""

import math

import numpy as np
from scipy.integrate import cumulative_simpson

from rotornet_ctrl import _validate as v

__all__ = ["lees_sphere_distribution", "local_similarity_heating", "disk_heating_distribution",
           "SONIC_PRESSURE_RATIO", "GAMMA"]

#: Ratio of specific heats of the expansion (-).
GAMMA = 1.4
#: Sonic over stagnation pressure, (2/(gamma+1))^(gamma/(gamma-1)) (-).
SONIC_PRESSURE_RATIO = (2 / (GAMMA + 1)) ** (GAMMA / (GAMMA - 1))


def lees_sphere_distribution(theta):
    """Lees' hypersonic laminar heating on a sphere over its stagnation value (-).

    Parameters
    ----------
    theta : float or array_like
        Angle from the stagnation point (rad), in [0, pi/2].

    Returns
    -------
    float or numpy.ndarray
    """
    th = np.asarray(v.check_range("theta", theta, 0.0, math.pi / 2, "rad"), dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        d = th**2 - th * np.sin(4 * th) / 2 + (1 - np.cos(4 * th)) / 8
        q = 2 * th * np.sin(th) * np.cos(th) ** 2 / np.sqrt(d)
    q = np.where(th < 1e-3, 1.0 - th**2 * 0.5, q)  # series near 0 (the ratio tends to 1)
    return float(q) if q.ndim == 0 else q


def local_similarity_heating(s, r, pressure_ratio, stagnation_gradient):
    """Lees' local-similarity heating over its stagnation value (module docstring).

    Parameters
    ----------
    s : array_like
        Surface distance from the stagnation point (any length unit), increasing from 0.
    r : array_like
        Distance from the axis (same unit).
    pressure_ratio : array_like
        p / p_0 along s (-).
    stagnation_gradient : float
        d(u_e/u_max)/ds at s = 0 (1/length), u_max the isentropic limit speed.

    Returns
    -------
    numpy.ndarray
        q(s)/q(0) (-); the first point is 1.
    """
    s, r, p = (np.asarray(a, dtype=float) for a in (s, r, pressure_ratio))
    ue = np.sqrt(np.clip(1.0 - p ** ((GAMMA - 1) / GAMMA), 0.0, None))
    f = p * ue
    integral = cumulative_simpson(f * r * r, x=s, initial=0.0)
    # first interval: the integrand grows like s^3 there (r ~ s, u_e ~ s), so its
    # integral is s f r^2 / 4 (Simpson's first-interval formula is not)
    integral[1] = s[1] * f[1] * r[1] ** 2 / 4
    out = np.ones_like(s)
    out[1:] = f[1:] * r[1:] / np.sqrt(2 * integral[1:]) / math.sqrt(2 * stagnation_gradient)
    return out


def disk_heating_distribution(x, stagnation_ratio=0.56, corner_exponent=8.0,
                              rim_pressure_ratio=SONIC_PRESSURE_RATIO, n=4001):
    """Flat-disk heating over the sphere's stagnation heating (module docstring model).

    Parameters
    ----------
    x : array_like
        r / R on the face, in [0, 1].
    stagnation_ratio : float, optional
        Disk centre over sphere stagnation heating (-), the report's 0.56.
    corner_exponent : float, optional
        m of the corner expansion (-), > 2.
    rim_pressure_ratio : float, optional
        p/p_0 at the rim (-), default sonic.
    n : int, optional
        Quadrature points.

    Returns
    -------
    float or numpy.ndarray
    """
    xq = np.asarray(v.check_range("x", x, 0.0, 1.0), dtype=float)
    k = v.check_range("stagnation_ratio", stagnation_ratio, 0.0, 1.0, lo_open=True)
    m = v.check_range("corner_exponent", corner_exponent, 2.0, math.inf, lo_open=True)
    c1 = k**4
    c2 = 1.0 - v.check_range("rim_pressure_ratio", rim_pressure_ratio, 0.0, 1.0) - c1
    if c2 < 0:
        raise ValueError(f"rim_pressure_ratio = {rim_pressure_ratio!r} is above the central "
                         f"pressure drop allows (must be <= {1 - c1:.4g})")
    g = np.linspace(0.0, 1.0, int(n))
    p = 1.0 - c1 * g**2 - c2 * g**m
    beta = math.sqrt((GAMMA - 1) / GAMMA * c1)
    q = k * local_similarity_heating(g, g, p, beta)
    out = np.interp(xq, g, q)
    return float(out) if out.ndim == 0 else out
