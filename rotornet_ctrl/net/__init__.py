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
from rotornet_ctrl.net.coned import (
    BVP_TOL,
    ConedSolution,
    loading_parameter,
    solve_coned,
    solve_coned_at_beta,
)
from rotornet_ctrl.net.table import (
    DEFAULT_BETA_MAX,
    DEFAULT_N_POINTS,
    ConedTable,
    build_coned_table,
    cache_dir,
    cache_key,
    cache_path,
    coned_table,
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
    "BVP_TOL",
    "ConedSolution",
    "loading_parameter",
    "solve_coned",
    "solve_coned_at_beta",
    "DEFAULT_BETA_MAX",
    "DEFAULT_N_POINTS",
    "ConedTable",
    "build_coned_table",
    "cache_dir",
    "cache_key",
    "cache_path",
    "coned_table",
]
