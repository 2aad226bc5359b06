"""The options of the analysis commands, defined once (stability, boundary, augment,
augment-map, tune): one meaning per option in every command.

Meanings (the same in every command's ``--help``)
--------------------------------------------------
``--cg-height H``, ``--hub-radius B``
    A bare number is a fraction of the net radius R (h/R, b/R); a length with a
    unit ("0.5 m", "1.6 ft") is a length.  Why h/R: CR-247's stability results
    (Fig 37) and ours are stated in h/R and b/R, a case's vehicle is the report's
    scaled to its radius (``flight_cases.case_vehicle``) so a fraction means the
    same design on every case, and ``stability``/``boundary`` already read it so.
    (``augment``/``tune``/``augment-map`` read a bare number as feet before: give
    "1.64 ft" for the old meaning.)
``--ks K``, ``--cs C``, ``--moment-authority M``
    A bare number is SI (N m/rad, N m s/rad), the unit every output, JSON key and
    gains file uses; "3e5 ft*lbf/rad" works.  (A bare ``--ks`` was ft lbf/rad
    before, while the outputs were N m/rad.)
``--phase``, ``--phase-tolerance``: deg (or with a unit); ``--gyro-lag``: s.
``--program KIND``
    The entry program flown for an entry case (default: the case's own
    ``[program]``).
``--at POINT``
    ``peak-deceleration``, ``spiral`` or a time in s.
``--fail-unstable``
    Exit with status :data:`EXIT_UNSTABLE` (3, "computed, but the result violates
    a limit or is unstable") when the verdict is unstable; without it a verdict
    never changes the exit status (0).  The same code ``rotornet simulate
    --fail-on-event`` uses for a run that ends on a failure event
    (:data:`rotornet_ctrl.cli._common.EXIT_VERDICT`).
"""

# The net models of ``--net-model`` and their default, decided once in
# rotornet_ctrl.augmentation (``dynamics.membrane`` for "membrane").
from rotornet_ctrl.augmentation import DEFAULT_NET_MODEL, NET_MODELS
from rotornet_ctrl.cli._common import EXIT_VERDICT


__all__ = ["EXIT_UNSTABLE", "add_case_argument", "add_point_argument", "add_program_argument",
           "add_vehicle_arguments", "add_loop_arguments", "add_fail_unstable_argument",
           "vehicle_changes", "point", "gains_from_args", "condition_json", "condition_lines",
           "verdict_exit", "net_model", "model_words", "NET_MODELS", "DEFAULT_NET_MODEL",
           "MEMBRANE_COMMANDS"]

#: Commands whose analysis runs on either net model: every stability, boundary,
#: augmentation and tuning command (the loop closes on any two-plane second-order
#: model, ``augmentation.plant.plant_from_second_order``).
MEMBRANE_COMMANDS = ("stability", "boundary", "augment", "augment-map", "tune")

#: Exit status of a command whose computation succeeded but whose result is unstable
#: (or violates a limit), with ``--fail-unstable``.  0 ok, 1 failed computation, 2 bad
#: input, 3 this.
EXIT_UNSTABLE = EXIT_VERDICT

_KS_UNITS = ("N*m/radian", "N*m/radian")
_CS_UNITS = ("N*m*s/radian", "N*m*s/radian")


def add_case_argument(p, what):
    """Add the positional CASE (``what``: what the command does with an entry case)."""
    p.add_argument("case", metavar="CASE",
                   help="'default' (FlightCondition.report_default: 25 deg coning, the report's "
                        "vehicle), a built-in entry case (cr247-fig17 ...) or a .toml case "
                        f"file: {what}; the vehicle is the case's (report_default's "
                        "assumptions scaled to its mass and radius), the program the case's "
                        "own unless --program")


def add_point_argument(p, default):
    """Add ``--at`` (trajectory point of an entry case)."""
    p.add_argument("--at", default=None,
                   help="point of an entry case: 'peak-deceleration', 'spiral' (the "
                        "report's spiral-only point: where the rigid cone of CR-247 Section "
                        "IX finds the hub-locked vehicle unstable through the spiral alone, "
                        "whichever --net-model analyses it) or a time in s "
                        f"(default: {default}; refused with CASE 'default')")
    p.set_defaults(_at_default=default)


def point(args):
    """The trajectory point ``--at`` asks for (None with CASE 'default': the service refuses
    a given --at there), else the command's default."""
    from rotornet_ctrl import flight_cases

    if args.at is not None or flight_cases.check_case(args.case) == flight_cases.DEFAULT_CASE:
        return args.at
    return args._at_default


def add_program_argument(p):
    """Add ``--program`` (default: the case's own)."""
    from rotornet_ctrl.entry.programs import PROGRAM_KINDS

    p.add_argument("--program", choices=PROGRAM_KINDS, default=None,
                   help="entry program flown for an entry case (default: the case's own "
                        "[program])")


#: Why each net model would be the default (``--net-model`` help).
_DEFAULT_WHY = {
    "membrane": "the flexible membrane net passes the checks issue 13 names (reduction to the "
                "8-DOF model, the vibration model's frequencies, convergence, the "
                "trajectory's own loading, tuning along the entry); the rigid cone is the "
                "report's reading (CR-247 Section IX), kept to reproduce it",
    "rigid": "the report's reading (CR-247 Section IX)",
}


def add_vehicle_arguments(p, cg_height=True, hub_radius=True, rigid_only=False):
    """Add ``--cg-height``, ``--hub-radius`` (each optional), ``--net-tilt``, ``--net-model``.

    ``rigid_only``: the command has the rigid-cone model only (``rotornet fly``); its
    ``--net-model`` takes "rigid" (the default there) and refuses "membrane"
    (:func:`net_model`).
    """
    if cg_height:
        p.add_argument("--cg-height", metavar="H", default=None,
                       help="payload cg aft of (on the payload side of) the hub plane: a bare "
                            "number is h/R (fraction of the net radius), or a length with a "
                            "unit ('0.5 m', '1.6 ft'); > 0 is the column-load side")
    if hub_radius:
        p.add_argument("--hub-radius", metavar="B", default=None,
                       help="hub radius: a bare number is b/R, or a length ('2 ft')")
    p.add_argument("--net-tilt", choices=("rigid", "flap"), default="rigid",
                   help="kinematics of the net tilt mode: 'rigid' (default; the cone tilts "
                        "(nearly) rigidly relative to the hub, CR-247 Section IX) or 'flap' "
                        "(generators flap about their hinge tangents only)")
    models = ("'rigid': the 8-DOF model's rigid-generator cone at its own equilibrium; "
              "'membrane': the coned membrane net with its n = 1 vibration shapes at the "
              "trajectory's own q and deceleration and the net's structural damping zeta_s "
              "0.005 (dynamics.membrane)")
    if rigid_only:
        default = "only 'rigid' here (this command flies the rigid-cone model)"
    else:
        default = f"default {DEFAULT_NET_MODEL!r}: {_DEFAULT_WHY[DEFAULT_NET_MODEL]}"
    p.add_argument("--net-model", choices=NET_MODELS, default=None,
                   help=f"{models}; {default}")


def add_loop_arguments(p):
    """Add the loop options ``--gain --phase --ks --cs --gyro-lag --gains``."""
    from rotornet_ctrl.cli._common import quantity, real

    p.add_argument("--gain", type=real("gain", 0.0, 1e3), default=None,
                   help="|A|, rad of hub tilt per rad of gyro error, in [0, 1000]")
    p.add_argument("--phase", type=quantity("deg", "rad", "phase"), default=None,
                   help="phase of A (deg; + in the spin direction)")
    p.add_argument("--ks", type=quantity(*_KS_UNITS, "ks"), default=None,
                   help="series spring: bare N*m/rad (or '2.2e5 ft*lbf/rad'); with --cs")
    p.add_argument("--cs", type=quantity(*_CS_UNITS, "cs"), default=None,
                   help="series damper: bare N*m*s/rad (or with a unit); with --ks")
    p.add_argument("--gyro-lag", type=quantity("s", "s", "gyro_lag"), default=0.0,
                   help="gyro first-order lag time constant (s)")
    p.add_argument("--gains", metavar="FILE", default=None,
                   help="read the loop from a gains TOML file (instead of --gain/--phase...)")


def add_fail_unstable_argument(p):
    """Add ``--fail-unstable`` (exit 3 on an unstable verdict)."""
    p.add_argument("--fail-unstable", action="store_true",
                   help=f"exit with status {EXIT_UNSTABLE} if the verdict is unstable "
                        "(0 otherwise; 1 failed computation, 2 bad input)")


def verdict_exit(args, stable):
    """Exit status of a verdict command: 3 if unstable and ``--fail-unstable``, else 0."""
    return EXIT_UNSTABLE if getattr(args, "fail_unstable", False) and not stable else 0


def _fraction_or_length(text, R, name):
    from rotornet_ctrl import units as u

    from rotornet_ctrl import _validate as v

    s = str(text).strip()
    try:
        x = float(s)
    except ValueError:
        return u.parse_quantity(s, "m", "m", name)
    return v.check_finite(name, x, "(fraction of R)") * R


def model_words(model):
    """How a command's description line names the net model it used."""
    return "rigid-cone model (8-DOF)" if model == "rigid" else f"{model}-net model"


def net_model(args):
    """Return the net model of ``--net-model``; ValueError where it is not supported.

    The one check and resolution of the option for every command: pass its value on
    to the analysis (``net_model=co.net_model(args)``).  Absent, it is
    :data:`~rotornet_ctrl.augmentation.DEFAULT_NET_MODEL` for the commands of
    :data:`MEMBRANE_COMMANDS`, and "rigid" for the others (the only model they have).
    """
    m = getattr(args, "net_model", None)
    cmd = getattr(args, "command", None)
    if m is None:
        m = DEFAULT_NET_MODEL if cmd in MEMBRANE_COMMANDS else "rigid"
    if m != "rigid" and cmd not in MEMBRANE_COMMANDS:
        raise ValueError(f"--net-model = {m!r} is not supported by '{cmd}'; allowed: rigid "
                         f"(membrane: rotornet {', '.join(MEMBRANE_COMMANDS)}, rotornet flutter)")
    return m


def vehicle_changes(args):
    """The vehicle changes the options ask for, in SI (cg height, hub radius, m).

    A bare number is a fraction of the case vehicle's net radius (module doc).
    """
    from rotornet_ctrl import _validate as v
    from rotornet_ctrl import flight_cases

    net_model(args)
    cg = getattr(args, "cg_height", None)
    b = getattr(args, "hub_radius", None)
    out = {}
    if cg is None and b is None:
        return out
    veh, _ = flight_cases.case_vehicle(args.case, args.net_tilt)
    R = float(veh.net_radius)
    if cg is not None:
        out["cg_height"] = v.check_range("cg_height", _fraction_or_length(cg, R, "cg_height"),
                                         -R, R, "m")
    if b is not None:
        out["hub_radius"] = v.check_range("hub_radius", _fraction_or_length(b, R, "hub_radius"),
                                          0.0, 0.5 * R, "m", lo_open=True)
    return out


def gains_from_args(args):
    """Return the :class:`AugmentationGains` the loop options describe (ValueError if not)."""
    from rotornet_ctrl.augmentation.gains_file import read_gains
    from rotornet_ctrl.augmentation.loop import AugmentationGains

    if args.gains is not None:
        if any(x is not None for x in (args.gain, args.phase, args.ks, args.cs)):
            raise ValueError("--gains FILE replaces --gain/--phase/--ks/--cs; give one or the other")
        return read_gains(args.gains)
    if args.gain is None or args.phase is None:
        raise ValueError("--gain and --phase are required (or --gains FILE)")
    return AugmentationGains(args.gain, args.phase, args.ks, args.cs, args.gyro_lag)


def condition_json(out, cond, source):
    """Add the condition (both unit systems) and where it came from to a JSON dict.

    ``deceleration_g`` / ``dynamic_pressure_psf`` are the analysed ones (the linear
    model's equilibrium); ``trajectory_deceleration_g`` / ``trajectory_dynamic_pressure_psf``
    the trajectory's at the same point (None for ``default``).
    """
    from rotornet_ctrl.units import both_units

    R = float(cond.net_radius)
    out["condition_source"] = source.describe()
    out.update(source.as_dict())
    out["net_tilt"] = cond.net_tilt
    both_units(out, "coning", float(cond.coning), "rad", "deg")
    both_units(out, "spin_rate", float(cond.spin_rate), "rad_s", "rpm")
    both_units(out, "cg_height", float(cond.cg_height), "m", "ft")
    out["cg_height_over_R"] = float(cond.cg_height) / R
    both_units(out, "hub_radius", float(cond.hub_radius), "m", "ft")
    out["hub_radius_over_R"] = float(cond.hub_radius) / R
    both_units(out, "net_radius", R, "m", "ft")
    both_units(out, "dynamic_pressure", float(cond.dynamic_pressure), "Pa", "psf")
    both_units(out, "deceleration", float(cond.deceleration), "m_s2", "g")
    both_units(out, "speed", float(cond.speed), "m_s", "ft_s")
    return out


def condition_lines(out):
    """Text lines describing the condition of a :func:`condition_json` dict."""
    lines = [f"  from: {out['condition_source']}",
             f"  coning {out['coning_deg']:.2f} deg, spin {out['spin_rate_rpm']:.1f} rpm, "
             f"h/R {out['cg_height_over_R']:.4f}, b/R {out['hub_radius_over_R']:.4f}, "
             f"net tilt {out['net_tilt']}"]
    q, g = out["dynamic_pressure_psf"], out["deceleration_g"]
    if "membrane_dynamic_pressure_Pa" in out:
        # the membrane model analyses its own (coned membrane) equilibrium, not the
        # rigid cone's of deceleration_g
        line = (f"  analysed (the coned membrane equilibrium): "
                f"q {out['membrane_dynamic_pressure_Pa']:.1f} Pa, "
                f"{out['membrane_deceleration_g']:.2f} g")
        if out.get("trajectory_deceleration_g") is not None:
            line += (f"; the trajectory has q {out['trajectory_dynamic_pressure_Pa']:.1f} Pa, "
                     f"{out['trajectory_deceleration_g']:.2f} g")
        lines.append(line)
    elif out.get("trajectory_deceleration_g") is None:
        lines.append(f"  q {q:.2f} psf, {g:.2f} g")
    else:
        lines.append(f"  analysed (the linear model's own equilibrium at this coning and spin): "
                     f"q {q:.2f} psf, {g:.2f} g; the trajectory has "
                     f"q {out['trajectory_dynamic_pressure_psf']:.2f} psf, "
                     f"{out['trajectory_deceleration_g']:.2f} g (another net model)")
    return lines

