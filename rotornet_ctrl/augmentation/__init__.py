"""Gyro + hub-tilt actuator stability augmentation (CR-247 Section IX, Figs 38-39).

An attitude reference gyro measures the payload attitude; an actuator tilts the hub
relative to the payload by A = |A| e^{i phi} times the error (a 2x2 rotation-matrix
gain coupling the two planes in the real form).  Two actuator models: a stiff
position actuator (the hub tilt *is* the command) and the actuator in series with a
parallel spring k_s and damper c_s (Fig 39), which gives the hub tilt its own
dynamics.  Optional first-order gyro lag.

Submodules (import what you need):

``loop``
    the loop: :class:`~.loop.AugmentationGains`, :class:`~.loop.LoopPlant`, the
    complex closed loop in numpy (vectorised) and the real one in python-control
    (``interconnect`` with named signals; exact constrained reduction for the stiff
    actuator).  Sign convention of phi: module docstring of ``loop``.
``reference_plant``
    a payload + spinning rotor with closed-form closed-loop roots, on which the
    machinery is tested independently of the Rotornet model.
``plant``
    the 8-DOF model (:mod:`rotornet_ctrl.dynamics`) as the loop's plant, the case
    service's conditions along an entry trajectory (:mod:`rotornet_ctrl.flight_cases`)
    with their plants, the stated tuning bounds, closed-loop modes named after the
    stability analysis's open-loop modes (verdict: :mod:`rotornet_ctrl.stability.verdict`).
``maps``
    Fig 38/39 maps, root loci against the hub-tilt gain |A| (``tilt_gain_locus``),
    gain and phase margins.
``tuning``
    worst-case tuning over a set of flight conditions, gain schedules, ``gains_at``.
``optimise``
    eigenvalue gradients (left/right eigenvectors) and the minimax trust-region SLP.
``verification``
    dense check along an entry (dispersed cg, disk margins), the scheduled design
    that holds, the answer at a vehicle.
``findings``
    the report's three qualitative findings, measured.
``gains_file``
    the TOML gains file the CLI and the simulator read.

Phase convention
----------------
Tilts are complex x + i y with the spin about +Z turning x into y, so phi > 0
rotates the command *in the spin direction*: phi = -90 deg is the hub tilted 90 deg
*behind* the error in the sense of the spin.

What the model gives (the report's findings, measured)
------------------------------------------------------
Rigid net tilt (``net_tilt="rigid"``, the default: the Rotornet tilts as a (nearly)
rigid body on the hub, CR-247 Section IX) and ``report_default``'s cg 0.5 m aft.  At
the point of the ``cr247-fig17`` entry where the vehicle is unstable through the
spiral alone (t = 91.5 s, coning 4.4 deg, spin 120.8 rad/s; 9.7 g on the
trajectory, 18.0 g in the linear model's own equilibrium (17.5 g with the unscaled
vehicle); the spiral root 0.063 - 0.744i 1/s, a slow whirl against the spin), with
1 deg / 0.001 grids and a 25 x 25 (k_s, c_s) grid.  The numbers below were measured
with report_default's unscaled vehicle, before the case service
(:mod:`rotornet_ctrl.flight_cases`) gave every command the case's vehicle (3 % lighter
for cr247-fig17); with it they move by a few percent (spiral 0.065 - 0.745i 1/s,
least gain 0.064, nutation crossing 0.0056 at -90 deg, now resolved to 1e-4 rather
than the gain grid's step; ``rotornet report`` recomputes them):

1. Spiral stabilised near 90 deg displacement: yes.  The least gain is at
   phi = -90 deg, |A| = 0.062 rad/rad; phi = +90 deg never stabilises it
   (|A| <= 0.2).  The sign is -90 deg in our convention: the hub 90 deg behind the
   error in the sense of the spin, which is 90 deg *ahead* in the sense of the
   spiral's own (backward) whirl.  The report does not say which sign it meant.
2. A higher mode destabilised by the gain: yes, the nutation (forward whirl,
   21.0 rad/s = 0.17 cycles/rev with the hub locked) crosses at |A| = 0.006 at
   phi = -90 deg, a tenth of the gain the spiral needs, so with the stiff actuator
   no (|A|, phi) on the map stabilises every mode at once: stronger than the
   report's "tended to".
3. Series compliance relieves it: yes.  At |A| = 0.093 (1.5 x the spiral's least
   gain) the stiff actuator leaves the largest growth rate at +1.26 1/s; the best
   k_s, c_s of the grid (2.0e5 N m/rad, 4.3e3 N m s/rad, inside the grid) give
   -0.082 1/s, every root stable.

At 4.4 deg coning the net-tilt kinematics hardly matters (flap-only: least gain
0.061, the nutation at 0.006, +1.23 against -0.082 1/s); the numbers differ from
the earlier ones (least gain 0.026 at -86 deg) through the cg height, 1 m then.

Along the whole entry window (1 g to half the peak deceleration after it, 12
points) the rigid-tilt vehicle with the cg 0.5 m aft also has the violent
divergence of Fig 37 at peak coning (t = 59.6-70.9 s, 26-33 deg coning;
open-loop growth up to 4.7 1/s at the 12 points, 4.9 1/s sampled finely), and there the
loop can do what it could not with flap-only tilt.  ``rotornet tune cr247-fig17``
(series actuator, damping objective, 12 points; the minimax search of
:mod:`~rotornet_ctrl.augmentation.optimise` from the coarse grid) gives |A| = 2.36,
phi = -5.6 deg, k_s = 3.2e5 N m/rad, c_s = 1.5e4 N m s/rad, worst damping ratio +0.0040,
stable at all 12 points (Nelder-Mead, before it, stopped at -0.0023 with 8 of 12
unstable), margins gain x1.06 / /1.24, phase +0.9 / -0.4 deg.  ``--objective
real_part``: stable at all 12, worst damping 1.9e-4, phase margin 0.005 deg.
``--mild-only`` (dropping the two points past the boundary): +0.0060 over 10.  With
flap-only tilt the divergence is beyond any bounded gain (worst damping -0.65 at
76.6 s, growth 17.5 1/s at |A| = 3).  A fixed set stable at its samples is not stable
between them and at dispersed cg heights; the speed-scheduled design of
:mod:`~rotornet_ctrl.augmentation.verification` is (``entry_answer``: stable at all
120 dense conditions x cg 0.4/0.5/0.6 m, worst damping +0.0046, where a fixed set
tuned over the same samples leaves 56 unstable).
"""

__all__ = []
