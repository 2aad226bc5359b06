"""Flight conditions of the stability analysis taken from entry cases.

A built-in entry case (``rotornet_ctrl/cases/*.toml``, e.g. ``cr247-fig17``) is
flown with the constant-margin program (:func:`rotornet_ctrl.entry.simulate`); a
point of the trajectory fixes the coning angle, spin rate and speed, and the
linear model's own equilibrium gives the dynamic pressure and deceleration
(``FlightCondition.from_trajectory_point``).

The vehicle is the case's: its total mass (weight / g0), net mass and net radius.
What a case does not carry (payload pitch inertia, cg height, hub mass, radius,
inertias, spring and damper) is ``FlightCondition.report_default``'s assumption
scaled to the case (:func:`vehicle_for_case`): lengths with the net radius R,
masses with the total mass m, inertias, hub spring and damper with m R^2 (so
the hub's natural frequency and damping time are kept).  For ``cr247-fig17`` the
scale factors are 1 in length and 0.97 in mass (the case's 2000 lb include the
rotor; report_default's 2000 lb exclude it).
"""

import functools

import numpy as np

from rotornet_ctrl import dynamics
from rotornet_ctrl.errors import ComputationError

__all__ = ["entry_trajectory", "vehicle_data", "vehicle_for_case",
           "peak_deceleration_condition", "trajectory_condition"]


@functools.lru_cache(maxsize=8)
def entry_trajectory(case_name):
    """Fly the constant-margin entry of a built-in case (cached per process).

    Parameters
    ----------
    case_name : str
        Built-in case name (``rotornet_ctrl.entry.list_cases``).

    Returns
    -------
    rotornet_ctrl.entry.EntryResult
    """
    from rotornet_ctrl import entry

    case = entry.load_case(case_name)
    return entry.simulate(case, "constant-margin")


def vehicle_for_case(case_name, base=None):
    """Scale ``base``'s vehicle (default ``report_default``) to a case's mass and radius.

    Parameters
    ----------
    case_name : str
        Built-in entry case.
    base : FlightCondition, optional
        The vehicle whose assumptions are scaled.

    Returns
    -------
    FlightCondition
        ``base`` with the case's total mass, net mass and net radius, lengths scaled
        by ``R / R_base``, the hub mass by ``m / m_base`` and inertias, hub spring
        and damper by ``(m / m_base) (R / R_base)^2``; coning, spin rate and speed are
        ``base``'s, the steady state rebalanced for the new vehicle
        (``FlightCondition.rebalanced``; replaced by each trajectory point).
    """
    from rotornet_ctrl import entry
    from rotornet_ctrl.constants import G0

    base = base or dynamics.FlightCondition.report_default()
    case = entry.load_case(case_name)
    m = float(case.weight) / G0
    m_net = float(case.rotor.mass)
    R = float(case.rotor.radius)
    m0 = float(base.payload_mass + base.hub_mass + base.net_mass)
    lam = R / float(base.net_radius)
    mu = m / m0
    mr2 = mu * lam**2
    m_hub = float(base.hub_mass) * mu
    if not m - m_net - m_hub > 0:
        raise ComputationError(f"case {case_name!r}: no payload mass left after the net "
                               f"({m_net:.3g} kg) and hub ({m_hub:.3g} kg) of {m:.3g} kg")
    return base.rebalanced(
        payload_mass=m - m_net - m_hub, payload_inertia=base.payload_inertia * mr2,
        cg_height=base.cg_height * lam, hub_radius=base.hub_radius * lam,
        hub_stiffness=base.hub_stiffness * mr2, hub_damping=base.hub_damping * mr2,
        hub_polar_inertia=base.hub_polar_inertia * mr2,
        hub_transverse_inertia=base.hub_transverse_inertia * mr2, hub_mass=m_hub,
        net_mass=m_net, net_radius=R)


def vehicle_data(base=None):
    """``from_trajectory_point`` keyword arguments: the vehicle of ``base`` (no speed).

    Parameters
    ----------
    base : FlightCondition, optional
        Default ``FlightCondition.report_default()``.

    Returns
    -------
    dict
        Payload, hub and net data (SI) and the net-tilt kinematics ``net_tilt``.
    """
    base = base or dynamics.FlightCondition.report_default()
    return dict(payload_mass=base.payload_mass, payload_inertia=base.payload_inertia,
                cg_height=base.cg_height, hub_radius=base.hub_radius,
                hub_stiffness=base.hub_stiffness, hub_damping=base.hub_damping,
                hub_polar_inertia=base.hub_polar_inertia,
                hub_transverse_inertia=base.hub_transverse_inertia, hub_mass=base.hub_mass,
                net_mass=base.net_mass, net_radius=base.net_radius, design=base.design,
                net_tilt=base.net_tilt)


def trajectory_condition(result, index, base=None):
    """Return the flight condition at one trajectory point, with the vehicle of ``base``.

    Parameters
    ----------
    result : rotornet_ctrl.entry.EntryResult
        The trajectory.
    index : int
        Sample index.
    base : FlightCondition, optional
        Vehicle data (default ``report_default``).

    Returns
    -------
    FlightCondition
    """
    return dynamics.FlightCondition.from_trajectory_point(result, int(index), **vehicle_data(base))


def peak_deceleration_condition(case_name, base=None):
    """Return the condition at the peak deceleration of a case's constant-margin entry.

    The peak deceleration is where the column load on the payload (the cause of
    the Fig 37 divergence) is largest.

    Parameters
    ----------
    case_name : str
        Built-in entry case.
    base : FlightCondition, optional
        Vehicle data (default :func:`vehicle_for_case`).

    Returns
    -------
    (FlightCondition, str)
        The condition and a description of the point (time, altitude, g).
    """
    res = entry_trajectory(case_name)
    if base is None:
        base = vehicle_for_case(case_name)
    dec = np.asarray(res.deceleration, float)
    if dec.size == 0 or not np.all(np.isfinite(dec)):
        raise ComputationError(f"case {case_name!r}: the trajectory has no deceleration history")
    i = int(np.argmax(dec))
    cond = trajectory_condition(res, i, base)
    where = (f"{case_name} constant-margin entry at peak deceleration: t = {res.t[i]:.1f} s, "
             f"h = {res.h[i] / 1000:.1f} km, {dec[i] / 9.80665:.1f} g on the trajectory, "
             f"coning {np.degrees(res.beta_b[i]):.1f} deg")
    return cond, where
