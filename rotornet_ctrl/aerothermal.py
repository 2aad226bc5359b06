"""Aerodynamic heating, radiative equilibrium and the spin friction torque (CR-247 IV, VI).

* Radiative equilibrium of the net's surface, eq (8): q = sigma eps(VF) tau^4, with
  the report's sigma (0.475e-12 Btu/ft^2 s R^4, :data:`constants.STEFAN_BOLTZMANN`) and
  eps(VF) = 1.4 (eq 9).
* Lees' stagnation-point heating on a sphere, eq (11): q_S = 22e-9 sqrt(rho/R) u^3
  (English units); the flat-disk stagnation point is 0.56 q_S and the rim of the
  disk or shallow cone 0.82 q_S (eq 10), which the report rounds to
  K = 18e-9 in eq (12).
* Friction torque on the spinning net, eqs (24)-(26): Schlichting's rotating disk in
  the subsonic flow behind the normal shock.

Everything is SI (kg/m^3, m/s, m, W/m^2, K, N m) and vectorised over numpy arrays;
the heating coefficients are given in the report's English units (as printed in
eqs 11-12) and converted once with :func:`constants.lees_coefficient_si`.

Examples
--------
>>> from rotornet_ctrl.units import K_to_degF, SLUG_PER_FT3, FT
>>> # Table 1, at the idealized maximum-temperature point (Table 2 eqs 29, 31)
>>> t = rim_temperature(2.867e-8 * SLUG_PER_FT3, 22008 * FT, 25.23 * FT)
>>> round(K_to_degF(t))
1306
"""

import math

import numpy as np

from rotornet_ctrl import _validate as v
from rotornet_ctrl import constants as c

__all__ = [
    "AIR_GAS_CONSTANT",
    "AIR_CP",
    "SUTHERLAND_BETA",
    "SUTHERLAND_S",
    "T_INF_DEFAULT",
    "sphere_stagnation_heating",
    "disk_stagnation_heating",
    "rim_heating_rate",
    "radiative_equilibrium_temperature",
    "radiative_heat_flux",
    "rim_temperature",
    "stagnation_temperature",
    "air_viscosity",
    "friction_torque",
]

#: Specific gas constant of air (J/(kg K)): R* / M0 = 8314.32 / 28.9644, the values of
#: the U.S. Standard Atmosphere 1962/1976 (sources.md).
AIR_GAS_CONSTANT = 8314.32 / 28.9644

#: cp of air as a calorically perfect diatomic gas (J/(kg K)): 7/2 R = 1004.7.
AIR_CP = 3.5 * AIR_GAS_CONSTANT

#: Sutherland's law constants for air, U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562),
#: eq (51): mu = beta T^1.5 / (T + S), beta = 1.458e-6 kg/(m s K^0.5), S = 110.4 K.
SUTHERLAND_BETA = 1.458e-6
SUTHERLAND_S = 110.4

#: Default free-stream temperature (K) for the stagnation temperature: the standard
#: atmospheres lie between about 180 and 220 K over 70-100 km, where the Rotornet
#: decelerates.  At orbital speed u^2/(2 cp) is about 3e4 K, so this barely matters.
T_INF_DEFAULT = 200.0


def _out(x):
    return float(x) if np.ndim(x) == 0 else x


def _fast(*values):
    """True when every value is a finite positive Python float/int (the scalar fast path).

    The simulator calls these functions at every step with plain floats; for those
    the validation reduces to this test and the arithmetic to ``math``.  Anything
    else (arrays, zero, negative, NaN) goes through the full ``_validate`` path,
    which gives the error messages.
    """
    for x in values:
        if type(x) not in (float, int) or not (0.0 < x < math.inf):
            return False
    return True


_K_CACHE = {}


def _k_si(coeff_english):
    k = _K_CACHE.get(coeff_english)
    if k is None:
        k = _K_CACHE[coeff_english] = c.lees_coefficient_si(coeff_english)
    return k


def _lees(rho, u, radius, coeff_english):
    if _fast(rho, u, radius):
        return _k_si(coeff_english) * math.sqrt(rho / radius) * u**3
    rho = v.check_nonnegative("rho", rho, "kg/m^3")
    u = v.check_nonnegative("u", u, "m/s")
    radius = v.check_positive("radius", radius, "m")
    k = _k_si(coeff_english)
    return _out(k * np.sqrt(np.asarray(rho) / np.asarray(radius)) * np.asarray(u) ** 3)


def sphere_stagnation_heating(rho, u, radius):
    """Lees' stagnation-point convective heating rate on a sphere (eq 11).

    Parameters
    ----------
    rho : float or array_like
        Free-stream density (kg/m^3), >= 0.
    u : float or array_like
        Flight speed (m/s), >= 0.
    radius : float or array_like
        Sphere radius (m), > 0.

    Returns
    -------
    float or numpy.ndarray
        Heating rate q_S (W/m^2).

    References
    ----------
    CR-247 eq (11), after L. Lees (the report's Reference 12).
    """
    return _lees(rho, u, radius, c.LEES_SPHERE_COEFF_ENGLISH)


def disk_stagnation_heating(rho, u, radius):
    """Stagnation-point heating of a flat disk: 0.56 of the sphere's (Section IV.B).

    Parameters
    ----------
    rho : float or array_like
        Free-stream density (kg/m^3).
    u : float or array_like
        Flight speed (m/s).
    radius : float or array_like
        Disk radius (m).

    Returns
    -------
    float or numpy.ndarray
        Heating rate (W/m^2).
    """
    q_s = np.asarray(sphere_stagnation_heating(rho, u, radius))
    return _out(c.DISK_STAGNATION_TO_SPHERE_RATIO * q_s)


def rim_heating_rate(rho, u, radius, coeff=c.RIM_HEATING_COEFF_ENGLISH):
    """Convective heating rate at the rim of the Rotornet (eq 12, eq 27).

    Parameters
    ----------
    rho : float or array_like
        Free-stream density (kg/m^3), >= 0.
    u : float or array_like
        Flight speed (m/s), >= 0.
    radius : float or array_like
        Rotornet radius R (m), > 0.
    coeff : float, optional
        K in the report's English units (Btu/ft^2 s with rho in slug/ft^3, R in ft,
        u in ft/s); default 18e-9, the report's rounding of 0.82 * 22e-9 (eq 12).

    Returns
    -------
    float or numpy.ndarray
        Heating rate q (W/m^2).
    """
    if not _fast(coeff):
        v.check_positive("coeff", coeff)
    return _lees(rho, u, radius, coeff)


def radiative_equilibrium_temperature(q, eps_vf=c.EPS_VF_REPORT):
    """Surface temperature in radiative equilibrium with a heating rate (eq 8).

    Parameters
    ----------
    q : float or array_like
        Heating rate (W/m^2), >= 0.
    eps_vf : float, optional
        Emissivity times view factor (-), default 1.4 (eq 9).

    Returns
    -------
    float or numpy.ndarray
        Temperature tau = (q / (sigma eps(VF)))^(1/4) (K).

    Examples
    --------
    >>> round(radiative_equilibrium_temperature(radiative_heat_flux(1200.0)), 9)
    1200.0
    """
    if _fast(q, eps_vf):
        return (q / (c.STEFAN_BOLTZMANN * eps_vf)) ** 0.25
    q = v.check_nonnegative("q", q, "W/m^2")
    e = v.check_positive("eps_vf", eps_vf)
    return _out((np.asarray(q) / (c.STEFAN_BOLTZMANN * e)) ** 0.25)


def radiative_heat_flux(temperature, eps_vf=c.EPS_VF_REPORT):
    """Heat flux radiated at a surface temperature, the inverse of eq (8).

    Parameters
    ----------
    temperature : float or array_like
        Surface temperature (K), >= 0.
    eps_vf : float, optional
        Emissivity times view factor (-), default 1.4.

    Returns
    -------
    float or numpy.ndarray
        q = sigma eps(VF) tau^4 (W/m^2).
    """
    if _fast(temperature, eps_vf):
        return c.STEFAN_BOLTZMANN * eps_vf * temperature**4
    t = v.check_nonnegative("temperature", temperature, "K")
    e = v.check_positive("eps_vf", eps_vf)
    return _out(c.STEFAN_BOLTZMANN * e * np.asarray(t) ** 4)


def rim_temperature(rho, u, radius, eps_vf=c.EPS_VF_REPORT, coeff=c.RIM_HEATING_COEFF_ENGLISH):
    """Rim temperature in radiative equilibrium with the rim heating (eq 12).

    Parameters
    ----------
    rho : float or array_like
        Free-stream density (kg/m^3).
    u : float or array_like
        Flight speed (m/s).
    radius : float or array_like
        Rotornet radius (m).
    eps_vf : float, optional
        Emissivity times view factor (-), default 1.4.
    coeff : float, optional
        Rim heating coefficient K in English units (default 18e-9, eq 12).

    Returns
    -------
    float or numpy.ndarray
        Temperature (K).
    """
    return radiative_equilibrium_temperature(rim_heating_rate(rho, u, radius, coeff), eps_vf)


def stagnation_temperature(u_inf, T_inf=T_INF_DEFAULT, cp=AIR_CP):
    """Stagnation temperature of a calorically perfect gas: T0 = T_inf + u^2 / (2 cp).

    Total enthalpy h0 = cp T + u^2/2 is conserved through the normal shock and the
    deceleration to the stagnation point.  At orbital speed this perfect-gas value
    (about 3e4 K at 7.9 km/s) is far above the real one: dissociation and
    ionisation of the air absorb much of the energy, so the real-gas stagnation
    temperature is several times lower.  The friction torque, the only user, takes sqrt(mu) at the
    average of this and the wall temperature, and Sutherland's mu grows only like
    T^(1/2) when hot, so the torque grows like T0^(1/4): a factor 2 error in T0
    moves it by 19 %.

    Parameters
    ----------
    u_inf : float or array_like
        Flight speed (m/s), >= 0.
    T_inf : float or array_like, optional
        Free-stream temperature (K), > 0; default :data:`T_INF_DEFAULT`.
    cp : float, optional
        Specific heat at constant pressure (J/(kg K)); default 7/2 R_air.

    Returns
    -------
    float or numpy.ndarray
        Stagnation temperature (K).
    """
    if _fast(u_inf, T_inf, cp):
        return T_inf + u_inf**2 / (2.0 * cp)
    uu = v.check_nonnegative("u_inf", u_inf, "m/s")
    t = v.check_positive("T_inf", T_inf, "K")
    cp = v.check_positive("cp", cp, "J/(kg K)")
    return _out(np.asarray(t) + np.asarray(uu) ** 2 / (2.0 * cp))


def air_viscosity(temperature):
    """Dynamic viscosity of air by Sutherland's law (U.S. Standard Atmosphere 1976).

    mu = beta T^(3/2) / (T + S), beta = 1.458e-6 kg/(m s K^(1/2)), S = 110.4 K.
    The law is fitted to below ~2000 K; the report takes mu from a handbook table
    (its Reference 13) that is not available, so this is the cited substitute.

    Parameters
    ----------
    temperature : float or array_like
        Gas temperature (K), > 0.

    Returns
    -------
    float or numpy.ndarray
        Viscosity (Pa s).

    Examples
    --------
    >>> round(air_viscosity(288.15) * 1e5, 4)
    1.7894
    """
    if _fast(temperature):
        return SUTHERLAND_BETA * temperature**1.5 / (temperature + SUTHERLAND_S)
    t = np.asarray(v.check_positive("temperature", temperature, "K"))
    return _out(SUTHERLAND_BETA * t**1.5 / (t + SUTHERLAND_S))


def friction_torque(
    rho_inf,
    u_inf,
    omega,
    radius,
    wall_temperature,
    T_inf=T_INF_DEFAULT,
    coeff=c.FRICTION_COEFF_FACTOR,
):
    """Aerodynamic friction torque on the spinning net, eqs (24)-(26).

    T_F = -(pi/2) 0.413 R^3 omega sqrt(rho u mu R), with the properties behind the
    normal shock: rho u = rho_inf u_inf (mass flux is continuous through the
    shock), and mu from Sutherland's law (:func:`air_viscosity`) at the average
    of the stagnation and wall temperatures, as the report says.

    Parameters
    ----------
    rho_inf : float or array_like
        Free-stream density (kg/m^3), >= 0.
    u_inf : float or array_like
        Flight speed (m/s), >= 0.
    omega : float or array_like
        Spin rate (rad/s); the torque has the opposite sign.
    radius : float or array_like
        Rotornet radius R (m), > 0.
    wall_temperature : float or array_like
        Net surface temperature (K), > 0.
    T_inf : float or array_like, optional
        Free-stream temperature (K), for the stagnation temperature.
    coeff : float, optional
        Schlichting's rotating-disk factor (-), default 0.413 (eq 25).

    Returns
    -------
    float or numpy.ndarray
        Torque about the spin axis (N m), of opposite sign to ``omega``.

    References
    ----------
    CR-247 eqs (24)-(26); H. Schlichting, Boundary-Layer Theory (the report's Ref. 18).
    """
    if _fast(rho_inf, u_inf, radius, wall_temperature, T_inf, coeff) and type(omega) in (
            float, int) and math.isfinite(omega):
        t_avg = 0.5 * (T_inf + u_inf**2 / (2.0 * AIR_CP) + wall_temperature)
        mu = SUTHERLAND_BETA * t_avg**1.5 / (t_avg + SUTHERLAND_S)
        return -0.5 * math.pi * coeff * radius**3 * omega * math.sqrt(
            rho_inf * u_inf * mu * radius)
    rho = np.asarray(v.check_nonnegative("rho_inf", rho_inf, "kg/m^3"))
    uu = np.asarray(v.check_nonnegative("u_inf", u_inf, "m/s"))
    w = np.asarray(v.check_finite("omega", omega, "rad/s"))
    r = np.asarray(v.check_positive("radius", radius, "m"))
    tw = np.asarray(v.check_positive("wall_temperature", wall_temperature, "K"))
    k = v.check_positive("coeff", coeff)
    t_avg = 0.5 * (np.asarray(stagnation_temperature(uu, T_inf)) + tw)
    mu = np.asarray(air_viscosity(t_avg))
    return _out(-0.5 * math.pi * k * r**3 * w * np.sqrt(rho * uu * mu * r))
