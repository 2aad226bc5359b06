"""Trim angle of attack of the coned net and the attitude response time (CR-247 VII.E, X).

Quasi-steady trim
-----------------
A spinning vehicle under a moment precesses; it settles (with its precession
mode damped) where the aerodynamic moment about the centre of gravity vanishes.
With the cg at body position (x_cg, 0, z_cg) (body axes of
:mod:`rotornet_ctrl.aero.newtonian`: z downstream along the spin axis, the
upstream rim at x < 0), over R, the moment about the cg is::

    C_m,cg(alpha) = C_m(alpha) - z_cg C_N(alpha) + x_cg C_A(alpha) + C_m,source

so a lateral cg offset ``e = -x_cg`` toward the upstream rim trims where
``C_m - z_cg C_N + C_m,source = e C_A``; for z_cg = 0 and no moment source that is
e = centre of pressure (the report: "the center-of-pressure shift must be matched
by a shift of the center of gravity").  Three trim sources (Section X, Fig 47):

* a fixed cg offset e (the fixed-offset glide vehicle of Fig 47),
* a hub tilt delta of the net's axis relative to the payload, the cg a distance
  h behind the hub on the payload's axis: in net axes the cg sits at
  e = h sin(delta) to the upstream side, z_cg = h cos(delta),
* a moment source (vernier rockets): C_m,source.

The trim is taken as reached instantly (quasi-steady) when the attitude
response is fast against the trajectory: :func:`attitude_time_constant` gives
the time constant from the 8-DOF linear model (the decay time of its
precession mode, the mode a moment excites), and the guidance compares it with
the trajectory's time scales.
"""

from __future__ import annotations

import dataclasses
import math

from scipy.optimize import brentq

from rotornet_ctrl import _validate as v
from rotornet_ctrl.errors import ComputationError

__all__ = ["TrimPoint", "cg_moment", "trim_angle_of_attack", "trim_from_cg_offset",
           "trim_from_hub_tilt", "trim_from_moment", "cg_offset_for_trim",
           "attitude_time_constant"]


@dataclasses.dataclass(frozen=True)
class TrimPoint:
    """A trimmed flight state of the net.

    Attributes
    ----------
    angle_of_attack : float
        Trim alpha (rad).
    beta_hub : float
        Hub coning angle (rad).
    drag, lift, lift_to_drag : float
        C_D, C_L, L/D at trim (-).
    moment_slope : float
        d C_m,cg / d alpha at trim (1/rad); positive: a non-spinning vehicle
        would be statically stable there (a moment about +y lowers alpha).
    """

    angle_of_attack: float
    beta_hub: float
    drag: float
    lift: float
    lift_to_drag: float
    moment_slope: float


def cg_moment(table, beta_hub, alpha, cg_offset=0.0, cg_axial=0.0, moment_source=0.0):
    """Moment coefficient about the cg, C_m,cg (over q pi R^3) (module docstring).

    Parameters
    ----------
    table : AeroTable
        The aerodynamic table.
    beta_hub : float
        Hub coning angle (rad).
    alpha : float
        Angle of attack (rad).
    cg_offset : float, optional
        Lateral cg offset toward the upstream rim, e over R (-).
    cg_axial : float, optional
        Axial cg position behind the hub, z_cg over R (-).
    moment_source : float, optional
        Added moment coefficient about +y (-).

    Returns
    -------
    float
    """
    return (table.value("moment", beta_hub, alpha) - cg_axial * table.value(
        "normal_force", beta_hub, alpha) - cg_offset * table.value("axial_force", beta_hub, alpha)
        + moment_source)


def trim_angle_of_attack(table, beta_hub, cg_offset=0.0, cg_axial=0.0, moment_source=0.0):
    """Solve C_m,cg(alpha) = 0 for alpha in (0, alpha_max] (brentq, 1e-12 rad).

    Parameters
    ----------
    table, beta_hub, cg_offset, cg_axial, moment_source
        As in :func:`cg_moment`.

    Returns
    -------
    TrimPoint

    Raises
    ------
    ValueError
        For non-finite parameters.
    ComputationError
        If no trim lies within the table's incidence range.
    """
    b = v.check_range("beta_hub", beta_hub, 0.0, table.beta_max, "rad")
    e = v.check_finite("cg_offset", cg_offset)
    zc = v.check_finite("cg_axial", cg_axial)
    ms = v.check_finite("moment_source", moment_source)

    def f(a):
        return cg_moment(table, b, a, e, zc, ms)

    lo, hi = 1e-9, table.alpha_max
    if f(lo) * f(hi) > 0:
        raise ComputationError(
            f"no trim angle of attack in (0, {math.degrees(hi):.4g}] deg for cg_offset = "
            f"{e:.4g} R, "
            f"cg_axial = {zc:.4g} R, moment_source = {ms:.4g} at beta_hub = "
            f"{math.degrees(b):.4g} deg (C_m,cg keeps one sign)")
    a = brentq(f, lo, hi, xtol=1e-12)
    h = 1e-5
    slope = (f(min(a + h, hi)) - f(max(a - h, 0.0))) / (min(a + h, hi) - max(a - h, 0.0))
    cd, cl = table.value("drag", b, a), table.value("lift", b, a)
    return TrimPoint(a, b, cd, cl, cl / cd, slope)


def trim_from_cg_offset(table, beta_hub, cg_offset, cg_axial=0.0):
    """Trim from a fixed cg offset e (over R) toward the upstream rim (Fig 47)."""
    return trim_angle_of_attack(table, beta_hub, cg_offset, cg_axial)


def trim_from_hub_tilt(table, beta_hub, hub_tilt, cg_distance):
    """Trim from a hub tilt delta (rad) with the cg a distance h (over R) behind the hub.

    In net axes the cg sits at e = h sin(delta), z_cg = h cos(delta).
    """
    d = v.check_range("hub_tilt", hub_tilt, 0.0, math.pi / 2, "rad", hi_open=True)
    h = v.check_nonnegative("cg_distance", cg_distance)
    return trim_angle_of_attack(table, beta_hub, h * math.sin(d), h * math.cos(d))


def trim_from_moment(table, beta_hub, moment_source, cg_axial=0.0):
    """Trim from a moment source (vernier rockets), coefficient over q pi R^3."""
    return trim_angle_of_attack(table, beta_hub, 0.0, cg_axial, moment_source)


def cg_offset_for_trim(table, beta_hub, alpha, cg_axial=0.0):
    """Lateral cg offset e (over R) that trims at alpha (rad): (C_m - z_cg C_N) / C_A."""
    return ((table.value("moment", beta_hub, alpha)
             - cg_axial * table.value("normal_force", beta_hub, alpha))
            / table.value("axial_force", beta_hub, alpha))


def attitude_time_constant(condition):
    """Time constant (s) of the attitude response to a moment, from the 8-DOF model.

    The reciprocal decay rate of the precession mode (the slow backward whirl a
    moment excites; ``rotornet_ctrl.modes``), 1/|Re(lambda)|.  Its period
    2 pi/|Im(lambda)| is returned too, for the time-scale comparison.

    Parameters
    ----------
    condition : rotornet_ctrl.dynamics.FlightCondition
        The flight condition.

    Returns
    -------
    (float, float)
        (tau (s), precession period (s)).

    Raises
    ------
    ComputationError
        If the precession mode does not decay (no first-order response exists).
    """
    from rotornet_ctrl.stability.rotornet import analyse

    m = analyse(condition).mode("precession")
    if not m.growth_rate_per_s < 0:
        raise ComputationError(
            f"the precession mode does not decay (growth rate {m.growth_rate_per_s:.4g} 1/s): "
            "no first-order attitude response")
    return -1.0 / m.growth_rate_per_s, 2 * math.pi / abs(m.frequency_rad_s)
