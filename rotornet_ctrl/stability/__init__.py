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
``verdict``
    the one stability verdict, from the roots: every root but the ignorable
    lateral position's exact zero must have Re < 0 (used by every command, the
    report and the API; a mode label never decides).
``naming``
    the one mode namer of the 8-DOF model (names by shape), its thresholds named
    once (non-oscillating ``|Im| <= 0.5 |Re|``, divergence ``1e-3 |Omega|``).
``rotornet``
    the modes of one flight condition of the 8-DOF model of
    :mod:`rotornet_ctrl.dynamics` (:func:`~rotornet_ctrl.stability.rotornet.analyse`).
``sweeps``
    parameter loci, Campbell sweeps, the hub-moment locus (not Fig 38), one mode
    against a parameter.
``fig37``
    the Fig 37 divergence boundary with the static estimates.
``trajectory``
    frozen-time modes along an entry trajectory.
Flight conditions of a case (vehicle, program, trajectory point) come from the case
service :mod:`rotornet_ctrl.flight_cases`.

``export``
    CSV and JSON files of the Fig 37 boundary (the PNG beside them:
    :func:`rotornet_ctrl.plots.stability.write_divergence_boundary_files`).

What the model shows (``report_default`` vehicle: 2000 lb, 60 lb net, R = 7.69 m,
k_h = 2e6 N m/rad, cg 0.5 m = 0.065 R aft; rigid net tilt, the default; numbers
from ``rotornet stability`` / ``rotornet boundary`` / ``rotornet report`` at the time
of writing, recomputed there, never stored):

* the violent divergence of Fig 37 is a coalescence of the two slow whole-vehicle
  whirls (the backward spiral and the forward nutation) into ``+-sigma`` at a
  frequency near zero (below 1 % of the spin, 0.14 % at h = 1 m: a static
  divergence); the backward
  precession (payload attitude with the net precessing on the hub) is left.  Its
  critical cg height aft of the hub plane is positive at every coning angle
  (3-40 deg) and hub radius, falls with coning and rises with hub radius: h/R at
  10/15/20/25/30 deg = 0.127/0.083/0.061/0.047/0.037 (b/R = 0.05),
  0.190/0.124/0.090/0.069/0.055 (0.075), 0.252/0.164/0.119/0.092/0.072 (0.10),
  0.376/0.244/0.177/0.136/0.107 (0.15), the static column-load estimate 2-20 %
  lower (more at large b) - CR-247 Section IX's findings.  The default condition
  (25 deg, 0.065 R) is inside (0.069 R); at h = 1 m it diverges at +6.58 1/s;
* the spiral (slow backward whirl of the whole vehicle, small relative motion) is
  mildly unstable at the default (+0.0035 1/s, doubling in 196 s, 0.027 /rev
  backward) - the report's "mild spiral instability"; with the cg on the hub plane
  it is stable above ~7 deg coning (-0.028 1/s at 20 deg) and mildly unstable below
  (+0.003 1/s at 5 deg);
* no other instability: the backward-whirl instability the flap-only model showed
  with the cg forward of the hub plane is gone (none at h/R -0.2-0 for 10-30 deg and
  b/R 0.05-0.15);
* along the cr247-fig17 constant-margin entry with the default cg, the frozen-time
  roots diverge violently from ~60 to ~71 s (82-76 km, 26-33 deg coning, up to
  4.9 1/s); with the cg on the hub plane nowhere (the spiral alone grows, at up to
  +0.069 1/s near t = 96 s at low coning and high spin).

With ``net_tilt="flap"`` (``--net-tilt flap``) the earlier results return: a
divergence at 25 deg with the cg on the hub plane (critical h/R ~ -0.11 at 25 deg,
b/R = 0.075), a coalescence of nutation and precession at ~0.085 /rev.
"""

__all__ = []
