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
hub ring b/R = 0.15 (CR-247 Sections II and X), k_h = 2e6 N m/rad, cg 0.9 m =
0.117 R aft; rigid net tilt, the default; numbers from ``rotornet stability`` /
``rotornet boundary`` / ``derivations/divergence_study.py`` at the time of writing,
recomputed there, never stored):

* the violent divergence of Fig 37 is a coalescence of the two slow whole-vehicle
  whirls (the backward spiral and the forward nutation) into ``+-sigma`` at a
  small frequency (0.028 of the spin at the onset, 25 deg, b/R = 0.15; 0.95 % at
  h = 2 m: a static divergence, |Im| ~ 0.05 |Re|); the backward
  precession (payload attitude with the net precessing on the hub) is left.  Its
  critical cg height aft of the hub plane is positive at every coning angle
  (3-40 deg) and hub radius, falls with coning and rises with hub radius: h/R at
  10/15/20/25/30 deg = 0.130/0.085/0.062/0.048/0.038 (b/R = 0.05),
  0.193/0.126/0.092/0.070/0.056 (0.075), 0.256/0.166/0.121/0.093/0.073 (0.10),
  0.378/0.246/0.178/0.137/0.107 (0.15), 9-21 % below the static column-load
  estimate (1/2) b cot(beta) (more at large b and coning) - CR-247 Section IX's
  findings.  The default condition (25 deg, 0.117 R) is inside (0.137 R = 1.05 m);
  at h = 2 m it diverges at +8.04 1/s;
* the spiral (slow backward whirl of the whole vehicle, small relative motion) is
  mildly unstable at the default (+0.0042 1/s, doubling in 164 s, 0.039 /rev
  backward) - the report's "mild spiral instability"; at 25 deg it grows alone
  for h = 0.77-1.05 m and is stable below; with the cg on the hub plane it is
  stable above ~9 deg coning (-0.029 1/s at 20 deg) and mildly unstable below
  (+0.003 1/s at 5 deg);
* no other instability: the backward-whirl instability the flap-only model showed
  with the cg forward of the hub plane is gone (none at h/R -0.2-0 for 10-30 deg and
  b/R 0.05-0.15; largest growth there -0.0012 1/s);
* along the cr247-fig17 constant-margin entry with the default cg (the case
  vehicle, h/R and b/R as report_default's), the frozen-time roots diverge
  violently from ~61 to ~68 s (up to +5.3 1/s at 66 s), and the spiral alone grows
  elsewhere (up to +0.068 1/s near t = 96 s at low coning and high spin); with the
  cg on the hub plane nowhere violently (the spiral alone, the same +0.068 1/s).

With ``net_tilt="flap"`` (``--net-tilt flap``) the earlier results return: a
divergence at 25 deg with the cg on the hub plane (critical h = -0.21 m = -0.027 R
at 25 deg, b/R = 0.15), a coalescence of nutation and precession at ~0.07 /rev.
"""

__all__ = []
