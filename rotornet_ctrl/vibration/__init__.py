"""Vibration modes of the spinning prestressed net (CR-247 Section IX, Figs 33-36, eq 62).

One circumferential harmonic at a time, frequencies in cycles per revolution in
the rotating frame.  :mod:`.fem` holds the finite-element model (a two-family
fibre net: fibre extension, prestress geometric stiffness, Coriolis and
centrifugal terms, follower pressure), :mod:`.modes` the reference states (flat
closed form, coned equilibrium from :mod:`rotornet_ctrl.net`) and
:func:`net_modes`.

The hub ring is the report's b/R = 0.15 by default (Section II: a clamp-ring
diameter of "perhaps fifteen percent of the disk diameter"; Section X: "about
fifteen percent of the rotor diameter").  At that hub, n = 1, rotating frame
(``rotornet modes``; :func:`fig33_caption_comparison`):

* flat net, first out-of-plane (Fig 33): 1.0543 cycles/rev for the flat
  isotensoid (exact closed form), 1.0718 for the standard truncated, tabbed net;
  eq (62) gives 1 + 0.15/pi = 1.0477.  First in-plane (Fig 34): 0.7906
  (isotensoid) and 1.1091 (standard) at E/s_ref = 250.
* The "1.26 cycles/rev" printed beside Fig 33 in the transcription matches
  neither within 5 %.  It cannot be the out-of-plane mode at this hub: that mode
  does not depend on the fibre modulus and reaches 1.26 only at b/R = 0.48
  (isotensoid) or 0.40 (standard net).  It could be Fig 34's in-plane mode, whose
  frequency scales with the fibre modulus the report does not give: 1.26 at
  E/s_ref = 509 (isotensoid) or 312 (standard net).
* coned to 30 deg at the hub (Figs 35-36, standard net): the first flapping mode
  is 0.6786 cycles/rev, below 1/rev as the report says.  It is the forward wave,
  strongly coupled with the in-plane motion (normal share of kinetic energy 0.62);
  the backward flapping wave stays at 1.0083.  At b/R = 0.075 it was the other way
  round (backward 0.9885, forward 1.2481), because the first in-plane mode there is
  far below the flapping ones (0.34 against 1.03) instead of beside them (1.11
  against 1.07).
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
    FIG33_MATCH_TOLERANCE,
    ConingSweep,
    HubSweep,
    coning_sweep,
    fig33_caption_comparison,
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
    "fig33_caption_comparison",
    "FIG33_MATCH_TOLERANCE",
]
