"""Atmosphere models: density, pressure, temperature, speed of sound, viscosity vs altitude.

* :class:`USStandardAtmosphere1962` (``US1962``): what CR-247 used for Earth, built
  from the standard's layer definitions, -5 to 700 km (equal to the 1976 standard
  below 51 km).
* :class:`ExponentialAtmosphere` and :func:`earth_exponential`: the idealized
  isothermal exponential atmosphere of the closed-form entry solutions (Table 1,
  h_s = 18,000 ft).
* :class:`MarsMeanAtmosphere` (``MARS_MEAN``): a present-day mean Mars model with
  cited parameters.  CR-247's NASA TN D-2525 Model 3 is *not* reproduced (its
  parameters are not available); a case can give its own parameters.

All models are vectorised over altitude (m) and raise a ValueError naming the
altitude and the covered range outside it, never NaN.  The 1976 standard is not
included: no package covering it to 150 km is a dependency of this project, and
CR-247's numbers rest on 1962.
"""

from rotornet_ctrl.atmosphere._base import AtmosphereModel, AtmosphereState, check_altitude
from rotornet_ctrl.atmosphere.exponential import (
    MARS_MEAN,
    ExponentialAtmosphere,
    MarsMeanAtmosphere,
    earth_exponential,
)
from rotornet_ctrl.atmosphere.us1962 import US1962, USStandardAtmosphere1962

__all__ = [
    "AtmosphereModel",
    "AtmosphereState",
    "check_altitude",
    "USStandardAtmosphere1962",
    "US1962",
    "ExponentialAtmosphere",
    "earth_exponential",
    "MarsMeanAtmosphere",
    "MARS_MEAN",
]
