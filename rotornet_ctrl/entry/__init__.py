"""Nonlinear planar entry simulator: point-mass motion, rotor programs, events, results.

CR-247 Sections V-VI (Table 1, Figs 17 and 19).  Layers:

* :mod:`.dynamics`: the vehicle equations (eqs 13-15 plus lift), ``f(t, x, u, params)``
  in the python-control ``nlsys`` convention; they see only C_D and L/D.
* :mod:`.rotor`: the rotor relations (net table, eqs 2, 5, 6, 12, 16-18, 20-22).
* :mod:`.programs`: pluggable programs (constant C_D, constant margin, constant hub
  stress, spin decay) mapping the flight state to commands.
* :mod:`.runner`: the integrator with events; :func:`simulate` is a pure function
  of an :class:`EntryCase`; :func:`spin_decay_along` is the Fig 19 computation.
* :mod:`.result`: :class:`EntryResult` (histories, peaks, termination; CSV/JSON).
* :mod:`.case`: TOML cases (``rotornet_ctrl/cases/*.toml`` or a user's file).
* :mod:`.calibration`: the one calibrated number (the glass strength scale of
  ``cr247-fig17``).

The deceleration reported everywhere is the aerodynamic load factor D/m (m/s^2
inside, g at the edges); gravity is not included in it.
"""

from rotornet_ctrl.entry.case import (
    EndConditions,
    EntryCase,
    EntryState,
    ProgramSpec,
    case_path,
    list_cases,
    load_case,
)
from rotornet_ctrl.entry.dynamics import (
    EARTH,
    MARS,
    Planet,
    VehicleParams,
    entry_nlsys,
    entry_rhs,
)
from rotornet_ctrl.entry.programs import (
    PROGRAM_KINDS,
    Command,
    ConstantDrag,
    ConstantHubStress,
    ConstantMargin,
    FlightPoint,
    Program,
    SpinDecay,
)
from rotornet_ctrl.entry.result import HISTORY_FIELDS, EntryResult, Peak
from rotornet_ctrl.entry.rotor import LeftModelRange, RotorModel, RotorSpec, net_table
from rotornet_ctrl.entry.runner import (
    EntrySystem,
    build_system,
    make_program,
    simulate,
    spin_decay_along,
)

__all__ = [
    "EntryCase", "EntryState", "EndConditions", "ProgramSpec", "load_case", "list_cases",
    "case_path", "Planet", "EARTH", "MARS", "VehicleParams", "entry_rhs", "entry_nlsys",
    "PROGRAM_KINDS", "Program", "FlightPoint", "Command", "ConstantDrag", "ConstantMargin",
    "ConstantHubStress", "SpinDecay", "EntryResult", "Peak", "HISTORY_FIELDS", "RotorSpec",
    "RotorModel", "LeftModelRange", "net_table", "EntrySystem", "build_system",
    "make_program", "simulate", "spin_decay_along",
]
