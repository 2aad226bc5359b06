"""Flight stability of the Rotornet (CR-247 Section IX): modes, loci, boundaries.

Submodules (import the one you need; none imports matplotlib, and python-control
is imported only inside the functions that use it):

``modes``
    vectorised eigen-analysis, first-order and complex forms, :class:`Mode` records.
``tracking``
    root tracking across parameter steps (MAC + assignment).
``loci``
    root loci against an actuator gain (python-control ``StateSpace``), parameter
    loci, Campbell sweeps.
``boundary``
    two-parameter stability boundaries (grid + vectorised bisection).
``rotornet``
    the analyses of the 8-DOF Rotornet model of :mod:`rotornet_ctrl.dynamics`:
    mode naming by shape, the Fig 37 divergence boundary, the spiral mode.
``trajectory``
    frozen-time modes along an entry trajectory.
"""

__all__ = []
