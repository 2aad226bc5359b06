"""Closed-loop guidance of the entry: spin-rate control (issue 10, CR-247 Section VI)."""

from rotornet_ctrl.guidance.spin import (ClosedLoopResult, SpinController, design_points,
                                         least_authority, run_closed_loop, spin_plant_nlsys)

__all__ = ["SpinController", "ClosedLoopResult", "run_closed_loop", "least_authority",
           "design_points", "spin_plant_nlsys"]
