"""The filamentary net: isotensoid geometry, truncation and tabs, coned equilibrium, tables.

NASA CR-247 Section III (Figs 4-12).  :mod:`.geometry` holds the flat-disk closed
forms and :class:`NetDesign`; :mod:`.coned` the coned equilibrium under Newtonian
pressure; :mod:`.table` the cached, interpolated tables the simulator uses.
"""

from rotornet_ctrl.net.geometry import (
    STANDARD_NET,
    CylinderDevelopment,
    NetDesign,
    cylinder_development,
    fibre_length,
    fibre_length_to_radius,
    fibre_path,
    isotensoid_inertia_over_mR2,
    isotensoid_mass,
    isotensoid_stress,
    isotensoid_weight,
    rim_stress_from_tip_mass_ratio,
    truncated_disk_stress,
    uniform_tip_mass_ratio,
)

__all__ = [
    "NetDesign",
    "STANDARD_NET",
    "CylinderDevelopment",
    "cylinder_development",
    "fibre_length",
    "fibre_length_to_radius",
    "fibre_path",
    "isotensoid_inertia_over_mR2",
    "isotensoid_mass",
    "isotensoid_stress",
    "isotensoid_weight",
    "rim_stress_from_tip_mass_ratio",
    "truncated_disk_stress",
    "uniform_tip_mass_ratio",
]
