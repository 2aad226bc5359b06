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
rigid body on the hub, CR-247 Section IX), the hub ring b/R = 0.15 (CR-247 Sections
II and X) and ``report_default``'s cg 0.9 m aft, scaled with R for the case vehicle
(:mod:`rotornet_ctrl.flight_cases`).  At the point of the ``cr247-fig17`` entry where
the vehicle is unstable through the spiral alone (``plant.spiral_point``: t = 91.7 s,
coning 4.33 deg, spin 120.7 rad/s; 9.5 g on the trajectory, 17.4 g in the linear
model's own equilibrium; the spiral root 0.0657 - 0.692i 1/s, a slow whirl against
the spin), with 5 deg / 0.0025 grids (crossings refined to
``findings.CROSSING_RESOLUTION``) and a 12 x 12 (k_s, c_s) grid
(``tests/test_augmentation_findings.py``; ``rotornet report`` recomputes them on its
own grids):

1. Spiral stabilised near 90 deg displacement: yes.  The least gain is near
   phi = -90 deg (-85 deg on the 5 deg grid), |A| = 0.039 rad/rad (0.0394 at
   -90 deg); phi = +90 deg never stabilises it (|A| <= 0.2).  The sign is -90 deg in
   our convention: the hub 90 deg behind the error in the sense of the spin, which
   is 90 deg *ahead* in the sense of the spiral's own (backward) whirl.  The report
   does not say which sign it meant.
2. A higher mode destabilised by the gain: yes, the nutation (forward whirl,
   30.5 rad/s = 0.25 cycles/rev with the hub locked) crosses at |A| = 0.0080, a
   fifth of the gain the spiral needs (a tenth at the former b/R = 0.075 and
   0.5 m: 0.006 against 0.062), so with the stiff actuator no (|A|, phi) on the map
   stabilises every mode at once: stronger than the report's "tended to".
3. Series compliance relieves it: yes.  At |A| = 0.059 (1.5 x the spiral's least
   gain) the stiff actuator leaves the largest growth rate at +1.10 1/s; the best
   k_s, c_s of the grid (2.4e5 N m/rad, 3.0e3 N m s/rad) give -0.077 1/s, every
   root stable.

At 4.33 deg coning the net-tilt kinematics hardly matters (flap-only: least gain
0.039, the nutation at 0.0080, +1.10 against -0.076 1/s).

Along the whole entry window (1 g to half the peak deceleration after it, 12
points) the rigid-tilt vehicle with the cg 0.9 m aft also has the violent
divergence of Fig 37 at peak coning (the two points at 31-32 deg coning,
open-loop growth +3.07 and +4.17 1/s; the spiral grows at seven more, up to
+0.066 1/s), and there the loop does what it could not with flap-only tilt: the tuned series design
(``rotornet tune cr247-fig17``, damping objective, the minimax search of
:mod:`~rotornet_ctrl.augmentation.optimise` from the coarse grid; gains and margins in
the report's ``augmentation_gains.toml`` and tuning table) makes every condition
stable, the violent divergence included (``tests/test_augmentation_rotornet.py``
checks it by the verdict of the recomputed closed-loop roots), with slim margins.
(At the former b/R = 0.075
and 0.5 m no single gain set found stabilised every condition: the best largest
growth of a 25 x 36 x 9 x 9 grid was +0.003 1/s; the wider hub ring is what makes
the whole entry stabilisable.)  With flap-only tilt the divergence is beyond any
bounded gain (worst damping -0.53 at t = 56.4 s, growth 12.2 1/s).
A fixed set stable at its samples need not be stable between them or at dispersed cg
heights; the speed-scheduled design of :mod:`~rotornet_ctrl.augmentation.verification`
dominates the fixed set on a dense check and is checked in between (``entry_answer``;
at b/R = 0.15 and cg 0.9 m: stable at all 120 dense conditions x cg 0.72/0.9/1.08 m,
worst damping +0.0151 against the fixed set's +0.0020, and +0.0090 at the 595
in-between conditions).
"""

__all__ = ["NET_MODELS", "DEFAULT_NET_MODEL", "resolve_net_model"]

#: Net models the loop closes on and every stability, boundary, augmentation and
#: tuning analysis runs on (``--net-model``): ``"rigid"``, the 8-DOF model's
#: rigid-generator cone at its own equilibrium (CR-247 Section IX's reading), and
#: ``"membrane"``, the coned membrane net of :mod:`rotornet_ctrl.dynamics.membrane` at
#: the trajectory's own q and deceleration.
NET_MODELS = ("rigid", "membrane")

#: The package's default net model: the one place it is decided.  Every API function
#: that takes ``net_model`` takes ``None`` for it (:func:`resolve_net_model`), and
#: every CLI command's ``--net-model`` defaults to it, so every command and the API
#: give the same answer.
#:
#: The membrane net (issue 13: the model CR-247 Section IX says reliable results
#: need), since its checks pass (``tests/test_membrane*.py``): with rigid generators
#: it reduces to the 8-DOF model; hub and payload held it has the vibration model's
#: frequencies (Figs 33-36) and the isotensoid's exact first mode; it converges with
#: the retained shapes and the mesh; its condition is the trajectory's own q and
#: deceleration (1 %), where the rigid cone analyses about twice the loading; and
#: tuning holds on it along cr247-fig17.  The rigid cone stays available
#: (``net_model="rigid"``, ``--net-model rigid``): it is the report's reading, kept
#: to reproduce CR-247 (the report's sections pass it explicitly).
DEFAULT_NET_MODEL = "membrane"


def resolve_net_model(net_model=None):
    """Return the net model to use: ``None`` is :data:`DEFAULT_NET_MODEL`.

    Parameters
    ----------
    net_model : {"rigid", "membrane"} or None
        The model asked for; None for the package's default.

    Returns
    -------
    str
        One of :data:`NET_MODELS`.

    Raises
    ------
    ValueError
        If ``net_model`` is not None and not one of :data:`NET_MODELS`.
    """
    if net_model is None:
        return DEFAULT_NET_MODEL
    from rotornet_ctrl import _validate as v

    return v.check_choice("net_model", net_model, NET_MODELS)
