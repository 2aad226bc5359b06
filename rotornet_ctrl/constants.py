"""Physical constants and the report's numerical constants, in SI.

Each report constant cites the CR-247 equation it comes from; the English-unit
value it was converted from is kept beside it so that the conversion can be
checked (``tests/test_constants.py``).  Conversion factors live in
:mod:`rotornet_ctrl.units`.
"""

from rotornet_ctrl import units as _u

__all__ = [
    "G0",
    "STEFAN_BOLTZMANN",
    "STEFAN_BOLTZMANN_CODATA",
    "EPS_VF_REPORT",
    "LEES_SPHERE_COEFF_ENGLISH",
    "RIM_HEATING_COEFF_ENGLISH",
    "RIM_TO_SPHERE_RATIO",
    "DISK_STAGNATION_TO_SPHERE_RATIO",
    "SHOCK_DETACHMENT_MAX_CONING",
    "DESIGN_MAX_CONING",
    "FRICTION_COEFF_FACTOR",
    "EARTH_RADIUS",
    "ORBIT_VELOCITY_REPORT",
    "lees_coefficient_si",
]

#: Standard gravity (m/s^2), exact by definition.
G0 = 9.80665

#: Stefan-Boltzmann constant (W m^-2 K^-4), CODATA 2018 exact value, for comparison.
STEFAN_BOLTZMANN_CODATA = 5.670374419e-8

#: The report's eq (8) value, 0.475e-12 Btu/(ft^2 s degR^4), converted to SI
#: (5.663e-8 W m^-2 K^-4, 0.14 % below CODATA).  Used by default so that the
#: report's temperatures are reproduced.
STEFAN_BOLTZMANN = 0.475e-12 * _u.BTU / _u.FT**2 * _u.RANKINE_PER_KELVIN**4

#: Emissivity times view factor, eq (9).
EPS_VF_REPORT = 1.4

#: Lees stagnation-point coefficient of eq (11), in the report's units:
#: q [Btu/ft^2 s] = 22e-9 sqrt(rho [slug/ft^3] / R [ft]) u^3 [ft/s].
LEES_SPHERE_COEFF_ENGLISH = 22e-9

#: Rim coefficient K of eq (12), 0.82 * 22e-9 rounded by the report to 18e-9.
RIM_HEATING_COEFF_ENGLISH = 18e-9

#: Rim of a shallow cone / flat disk against a sphere stagnation point, eq (10).
RIM_TO_SPHERE_RATIO = 0.82

#: Flat-disk stagnation point against a sphere of the same radius, Section IV.B.
DISK_STAGNATION_TO_SPHERE_RATIO = 0.56

#: Hub coning angle past which the shock attaches (rad), Section IV.B: 33 deg.
SHOCK_DETACHMENT_MAX_CONING = 33.0 * _u.DEG

#: The report's design limit on hub coning (rad), Section IV.B: 30 deg.
DESIGN_MAX_CONING = 30.0 * _u.DEG

#: Schlichting's rotating-disk friction factor of eq (25).
FRICTION_COEFF_FACTOR = 0.413

#: Mean Earth radius used for the round-planet trajectory (m).  The report's
#: U = sqrt(r g) = 26,000 ft/s implies r of about 6.4e6 m; we use the IUGG mean
#: radius 6371.0 km.
EARTH_RADIUS = 6.371e6

#: The report's orbit velocity U = sqrt(r g), 26,000 ft/s, in m/s (Section VII.D).
ORBIT_VELOCITY_REPORT = 26000.0 * _u.FT


def lees_coefficient_si(coeff_english):
    """Convert a heating coefficient from the report's units to SI.

    The report writes q = K sqrt(rho/R) u^3 with q in Btu/(ft^2 s), rho in
    slug/ft^3, R in ft and u in ft/s.  The SI coefficient gives q in W/m^2 with
    rho in kg/m^3, R in m and u in m/s.

    Parameters
    ----------
    coeff_english : float
        K in Btu ft^-2 s^-1 (slug/ft^3)^-1/2 ft^1/2 (ft/s)^-3.

    Returns
    -------
    float
        K in W m^-2 (kg/m^3)^-1/2 m^1/2 (m/s)^-3.

    Examples
    --------
    >>> round(lees_coefficient_si(18e-9) * 1e4, 4)
    1.7556
    """
    q_si_per_english = _u.BTU / _u.FT**2
    sqrt_rho_over_r = (_u.SLUG / _u.FT**3 / _u.FT) ** 0.5
    return coeff_english * q_si_per_english / sqrt_rho_over_r / _u.FT**3
