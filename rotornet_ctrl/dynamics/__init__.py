"""The 8-DOF linear flight-stability model of the Rotornet (CR-247 Section IX).

Payload lateral translation and pitch, hub tilt relative to the payload (spring,
damper, actuator) and net tilt relative to the hub, in two planes coupled by the
spin: 8 coordinates, 16 states.  The equations are derived symbolically by
``derivations/derive_linear_model.py`` (SymPy, Lagrange's equations in
multiblade coordinates, Newtonian aerodynamics, static preloads), which writes
the generated module ``_generated.py``; this package never imports SymPy.

Public API: :class:`FlightCondition` (parameters), :func:`matrices`
(:class:`LinearMatrices`), :func:`first_order`, :func:`state_space`
(python-control), :func:`complex_form` (:class:`ComplexModel`, numpy only),
:func:`hub_locked`, ``NET_TILT_CHOICES`` (kinematics of the net tilt mode: the
default "rigid", the report's (nearly) rigid tilt of the net relative to the hub,
or "flap", generators flapping only, for comparison), and
the names ``COORDINATES``, ``INPUTS``, ``OUTPUTS``, ``STATE_NAMES``.
Coordinates, frames and signs: ``derivations/README.md``.
"""

from .condition import (
    EQUILIBRIUM_TOLERANCE,
    NET_TILT_CHOICES,
    REPORT_VEHICLE,
    VEHICLE_FIELDS,
    FlightCondition,
    net_generator_moments,
    net_inboard,
)
from .model import (
    COMPLEX_COORDINATES,
    COMPLEX_STATE_NAMES,
    COORDINATES,
    INPUTS,
    OUTPUT_CHOICES,
    OUTPUTS,
    STATE_NAMES,
    ComplexModel,
    LinearMatrices,
    complex_form,
    first_order,
    hub_locked,
    matrices,
    state_space,
    stiff_hub_reduction,
)

__all__ = [
    "FlightCondition", "net_generator_moments", "net_inboard", "REPORT_VEHICLE",
    "NET_TILT_CHOICES", "VEHICLE_FIELDS", "EQUILIBRIUM_TOLERANCE",
    "COORDINATES", "INPUTS", "OUTPUTS", "OUTPUT_CHOICES", "STATE_NAMES", "COMPLEX_COORDINATES",
    "COMPLEX_STATE_NAMES", "LinearMatrices", "ComplexModel", "matrices", "first_order",
    "state_space", "complex_form", "hub_locked", "stiff_hub_reduction",
]
