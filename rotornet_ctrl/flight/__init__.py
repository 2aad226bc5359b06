"""Nonlinear flight of the Rotornet: payload, spinning hub and net, with the augmentation loop.

* :mod:`.model`: the nonlinear payload / hub / net model (:class:`NonlinearModel`,
  ``f(t, x, u, params)``), whose linearisation at a balanced steady state is the
  8-DOF model of :mod:`rotornet_ctrl.dynamics`.
"""

from rotornet_ctrl.flight.model import (
    COORDINATES,
    CYCLIC_STATES,
    INPUTS,
    STATE_NAMES,
    NonlinearModel,
    Vehicle,
    complex_step_jacobian,
)

__all__ = ["COORDINATES", "CYCLIC_STATES", "INPUTS", "STATE_NAMES", "NonlinearModel", "Vehicle",
           "complex_step_jacobian"]
