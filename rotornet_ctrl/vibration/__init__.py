"""Vibration modes of the spinning prestressed net (CR-247 Section IX, Figs 33-36, eq 62).

One circumferential harmonic at a time, frequencies in cycles per revolution in
the rotating frame.  :mod:`.fem` holds the finite-element model (a two-family
fibre net: fibre extension, prestress geometric stiffness, Coriolis and
centrifugal terms, follower pressure), :mod:`.modes` the reference states (flat
closed form, coned equilibrium from :mod:`rotornet_ctrl.net`) and
:func:`net_modes`.
"""

from rotornet_ctrl.vibration.modes import (
    DEFAULT_MODULUS_OVER_STRESS,
    DEFAULT_N_ELEMENTS,
    ISOTENSOID_NET,
    NetModes,
    eq62_frequency_per_rev,
    isotensoid_out_of_plane_exact,
    net_modes,
)
from rotornet_ctrl.vibration.sweeps import (
    ConingSweep,
    HubSweep,
    coning_sweep,
    hub_radius_for_frequency,
    hub_radius_sweep,
)

__all__ = [
    "NetModes",
    "net_modes",
    "eq62_frequency_per_rev",
    "isotensoid_out_of_plane_exact",
    "ISOTENSOID_NET",
    "DEFAULT_MODULUS_OVER_STRESS",
    "DEFAULT_N_ELEMENTS",
    "HubSweep",
    "hub_radius_sweep",
    "ConingSweep",
    "coning_sweep",
    "hub_radius_for_frequency",
]
