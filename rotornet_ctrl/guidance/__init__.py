"""Closed-loop guidance of the entry: spin-rate control (issue 10, CR-247 Section VI) and
the equilibrium glide (issue 11, Sections VII.D-E, X).

* :mod:`~rotornet_ctrl.guidance.spin`: the controller flown in the entry ODE, least
  authority by bisection, linearisation and loop design, the exact constant-margin
  program's torque.
* :mod:`~rotornet_ctrl.guidance.trade`: the mass trade (``rotornet spin-trade``).
* :mod:`~rotornet_ctrl.guidance.modulator`: on/off rim rockets, relay limit cycle.
* :mod:`~rotornet_ctrl.guidance.glide`: equilibrium-glide guidance of the lifting entry.
"""

from rotornet_ctrl.guidance.spin import (ClosedLoopResult, SpinController,
                                         constant_margin_torque, design_points,
                                         least_authority, run_closed_loop, spin_plant_nlsys)
from rotornet_ctrl.guidance.trade import SpinTrade, spin_trade

__all__ = ["SpinController", "ClosedLoopResult", "run_closed_loop", "least_authority",
           "design_points", "spin_plant_nlsys", "constant_margin_torque", "SpinTrade",
           "spin_trade"]
