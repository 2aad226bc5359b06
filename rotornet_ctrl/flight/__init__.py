"""Nonlinear flight of the Rotornet: payload, spinning hub and net, with the augmentation loop.

* :mod:`.model`: the nonlinear payload / hub / net model (:class:`NonlinearModel`,
  ``f(t, x, u, params)``), whose linearisation at a balanced steady state is the
  8-DOF model of :mod:`rotornet_ctrl.dynamics`.
* :mod:`.trajectory`: :class:`FlightSchedule`, the flight state along an entry run
  (interpolated in time) or frozen at one condition.
* :mod:`.simulate`: :func:`fly`, the model flown with the gyro / complex-gain /
  actuator loop (:class:`ActuatorLimits`, :class:`GyroModel`, :class:`Disturbance`),
  returning :class:`FlightResult`.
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
from rotornet_ctrl.flight.simulate import (
    LOOP_STATE_NAMES,
    METHODS,
    ActuatorLimits,
    Disturbance,
    FlightResult,
    GyroModel,
    fly,
)
from rotornet_ctrl.flight.trajectory import FlightSchedule

__all__ = ["COORDINATES", "CYCLIC_STATES", "INPUTS", "STATE_NAMES", "NonlinearModel", "Vehicle",
           "complex_step_jacobian", "FlightSchedule", "fly", "FlightResult", "ActuatorLimits",
           "GyroModel", "Disturbance", "LOOP_STATE_NAMES", "METHODS"]
