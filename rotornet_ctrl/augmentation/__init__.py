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
    the 8-DOF model (:mod:`rotornet_ctrl.dynamics`) as the loop's plant, flight
    conditions along an entry trajectory, the stated tuning bounds, closed-loop
    modes named after the stability analysis's open-loop modes.
``maps``
    Fig 38/39 maps, root loci against |A|, gain and phase margins.
``tuning``
    worst-case tuning over a set of flight conditions, gain schedules.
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
At the point of the ``cr247-fig17`` entry where the report vehicle
(``FlightCondition.report_default`` data) is unstable through the spiral alone
(t = 91.5 s, 9.7 g, coning 4.4 deg, spin 120.8 rad/s; the spiral root
0.063 - 0.734i 1/s, a slow whirl against the spin), with 1 deg / 0.001 grids:

1. Spiral stabilised near 90 deg displacement: yes.  The least gain is at
   phi = -86 deg, |A| = 0.026 rad/rad; at phi = -90 deg the same; phi = +90 deg
   never stabilises it (|A| <= 0.2).  The sign is -90 deg in our convention: the
   hub 90 deg behind the error in the sense of the spin, which is 90 deg *ahead* in
   the sense of the spiral's own (backward) whirl.  The report does not say which
   sign it meant.
2. A higher mode destabilised by the gain: yes, the nutation (forward whirl,
   18.1 rad/s = 0.15 cycles/rev) crosses at |A| = 0.005 at phi = -86 deg, below
   the gain the spiral needs, so with the stiff actuator no (|A|, phi) on the map
   stabilises every mode at once: stronger than the report's "tended to".
3. Series compliance relieves it: yes.  At |A| = 0.039 (1.5 x the spiral's least
   gain) the stiff actuator leaves the largest growth rate at +0.56 1/s; the best
   k_s, c_s of a 25 x 25 grid (6.3e5 N m/rad, 9.3e3 N m s/rad) give -0.084 1/s,
   every root stable.

Along the whole entry window (1 g to half the peak deceleration after it) the
report vehicle also has the violent divergence near peak coning (Section IX's first
instability, Fig 37; ``derivations/README.md``: at 25 deg coning with the 15 % hub
the model is violently unstable for any cg height in [-6, 6] m), growing at up to
~20 1/s; no gain within the bounds
(|A| <= 3) stabilises it, so ``rotornet tune`` over the full window returns an
unstable worst case (reported, not hidden), and ``--mild-only`` tunes over the
conditions without it.  There, the best worst-case design found is stable but has
small phase margins (about 1 deg), and asking for robustness (``gain_tolerance``,
``phase_tolerance``) finds no stable design: the fixed-gain loop over the entry is
fragile in this model.
"""

__all__ = []
