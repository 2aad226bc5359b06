"""Flight stability of the Rotornet (CR-247 Section IX): modes, loci, boundaries.

Submodules (import the one you need; none imports matplotlib, and python-control
is imported only inside the functions that use it):

``modes``
    vectorised eigen-analysis, first-order and complex forms, :class:`Mode` records.
``tracking``
    root tracking across parameter steps (MAC + assignment).
``loci``
    root loci against a feedback gain (python-control ``StateSpace``), parameter
    loci, Campbell sweeps.
``boundary``
    two-parameter stability boundaries (grid + vectorised bisection).
``rotornet``
    the analyses of the 8-DOF model of :mod:`rotornet_ctrl.dynamics`: modes named
    by shape, the Fig 37 divergence boundary with static estimates, spiral sweeps.
``cases``
    flight conditions from the built-in entry cases (constant-margin runs).
``trajectory``
    frozen-time modes along an entry trajectory.
``export``
    CSV and JSON files of the Fig 37 boundary (the PNG beside them:
    :func:`rotornet_ctrl.plots.stability.write_divergence_boundary_files`).

What the model shows (``report_default`` vehicle: 2000 lb, 60 lb net, R = 7.69 m,
k_h = 2e6 N m/rad; numbers from ``rotornet stability`` / ``rotornet boundary`` /
``rotornet report`` at the time of writing, recomputed there, never stored):

* the violent divergence of Fig 37 is a coalescence of the two payload-attitude
  whirls (nutation and precession, after the spiral's branch passes near zero
  frequency) into ``+-sigma`` at a small forward whirl frequency; its critical cg
  height aft of the hub plane falls with coning and rises with hub radius
  (b/R = 0.075: h/R ~ +0.13 at 10 deg, +0.03 at 15, -0.04 at 20, -0.11 at 25), close
  to the static column-load estimate from the model's stiffness; the default
  condition (25 deg, h = 0.13 R aft) is deep in it (sigma = 13.5 1/s);
* the spiral (slow backward whirl of the whole vehicle, small relative motion) is
  stable at the default (-0.116 1/s) and mildly unstable (~+0.003 1/s) at low
  coning with the cg on the hub plane, more so with the cg aft;
* a second, backward-whirl instability appears with the cg forward of the hub
  plane at 15-25 deg coning and small hub radius;
* along the cr247-fig17 constant-margin entry with the default cg, the frozen-time
  roots diverge violently from ~51 to ~81 s (87-71 km).
"""

__all__ = []
