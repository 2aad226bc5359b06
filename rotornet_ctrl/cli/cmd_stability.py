"""``rotornet stability CASE``: the modes of one flight condition of the 8-DOF model.

CASE fixes the flight condition:

``default``
    ``dynamics.FlightCondition.report_default()``: the report's nominal vehicle
    and flight condition (see that constructor for its sources).
a built-in entry case (``cr247-fig17`` ...)
    the case's constant-margin entry is flown and the condition at its peak
    deceleration (largest column load on the payload) is frozen with
    ``dynamics.FlightCondition.from_trajectory_point``: coning, spin and speed
    from the trajectory, dynamic pressure and deceleration from the linear
    model's own equilibrium (they differ from the trajectory's: another net
    model), the vehicle from the case (mass, net mass, radius) with
    report_default's assumptions scaled to it
    (:func:`rotornet_ctrl.stability.cases.vehicle_for_case`).

The options then change one field each (the rest held): ``--beta`` the coning
angle (deg), ``--spin`` the spin rate (rpm), ``--cg-height`` the payload cg height
above the hub plane and ``--hub-radius`` the hub radius, both as fractions of the
net radius R when bare numbers ("0.05") or as lengths with a unit ("3 ft", "1 m").

``--gains FILE`` closes the gyro/actuator augmentation loop of
:mod:`rotornet_ctrl.augmentation` with the gains of a TOML gains file
(:func:`rotornet_ctrl.augmentation.gains_file.read_gains`, as ``rotornet tune
--out`` writes it): the modes shown are then the closed-loop modes of the
augmented vehicle, each named after the open-loop mode it grows from as |A|
rises from 0 (:func:`rotornet_ctrl.augmentation.plant.closed_loop_modes`), with
the shape of the closed-loop eigenvector.  ``eigenvalues`` are then the roots of
the real augmented system (:func:`rotornet_ctrl.augmentation.plant.
augmented_state_space`), ``eigenvalues_complex_form`` those of the complex
closed loop, and ``open_loop_eigenvalues`` the real roots without the loop.
With the stiff actuator at zero gain the loop is not the open loop: the hub is
held on the payload (its tilt and rate are no states); with the series actuator
at zero gain and k_s, c_s equal to the vehicle's own hub spring and damper it is.

``--net-tilt {rigid,flap}`` picks the kinematics of the net's tilt mode
(``dynamics.FlightCondition.net_tilt``, ``derivations/README.md`` "Review"):
``rigid`` (default), the (nearly) rigid tilt of the cone relative to the hub that
CR-247 Section IX describes; ``flap``, generators flapping about their hinge
tangents only (the earlier model, for comparison).  The JSON records it.
"""

import math

COMMAND = "stability"
HELP = ("modes of a flight condition (8-DOF linear model): frequencies, damping, "
        "shapes, named spiral/nutation/net flapping/hub modes")


def add_arguments(p):
    """Register the subcommand's arguments on parser ``p``."""
    p.add_argument("case", metavar="CASE",
                   help="'default' (FlightCondition.report_default: 25 deg coning, 11.9 g, "
                        "cg 0.5 m = 0.065 R aft) or a built-in entry case (cr247-fig17 ...): its "
                        "constant-margin entry at peak deceleration, the case's vehicle")
    p.add_argument("--beta", metavar="DEG", default=None,
                   help="coning angle (deg); q and deceleration are rebalanced")
    p.add_argument("--spin", metavar="RPM", default=None, help="spin rate (rpm, or '30 rad/s')")
    p.add_argument("--cg-height", metavar="H", default=None,
                   help="payload cg height above (aft of, on the payload side of) the hub "
                        "plane: h/R, or a length ('3 ft'); > 0 is the column-load side")
    p.add_argument("--hub-radius", metavar="B", default=None,
                   help="hub radius: b/R, or a length ('2 ft')")
    p.add_argument("--gains", metavar="FILE", default=None,
                   help="TOML gains file (rotornet tune --out): show the closed-loop modes "
                        "of the augmented vehicle (gyro -> gain -> hub-tilt actuator)")
    add_net_tilt_argument(p)
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")


#: Net-tilt kinematics the commands offer; the first is their default.
NET_TILT_OPTIONS = ("rigid", "flap")


def add_net_tilt_argument(p):
    """Add ``--net-tilt {rigid,flap}`` (default rigid) to parser ``p``."""
    p.add_argument("--net-tilt", choices=NET_TILT_OPTIONS, default=NET_TILT_OPTIONS[0],
                   help="kinematics of the net tilt mode: 'rigid' (default; the cone tilts "
                        "(nearly) rigidly relative to the hub, CR-247 Section IX) or 'flap' "
                        "(generators flap about their hinge tangents only)")


def fraction_or_length(text, R, name):
    """Parse "0.05" (a fraction of R) or "3 ft" (a length) into metres.

    Parameters
    ----------
    text : str
        The option's text.
    R : float
        Net radius (m).
    name : str
        Option name for messages.

    Returns
    -------
    float
        Length (m).
    """
    from rotornet_ctrl import units as u

    s = str(text).strip()
    try:
        return float(s) * R
    except ValueError:
        return u.parse_quantity(s, "ft", "m", name)


def condition_for(case, beta=None, spin=None, cg_height=None, hub_radius=None,
                  net_tilt=NET_TILT_OPTIONS[0]):
    """Build the FlightCondition for CASE and the option texts (see module doc).

    Changed parameters are rebalanced (``stability.rotornet.rebalanced``): the
    dynamic pressure and deceleration are solved again for the new cone.
    ``net_tilt`` ("rigid" or "flap") is the net-tilt kinematics of the vehicle.

    Returns
    -------
    (FlightCondition, str)
        The condition and a one-line description of where it came from.
    """
    from rotornet_ctrl import _validate as v
    from rotornet_ctrl import dynamics
    from rotornet_ctrl import units as u
    from rotornet_ctrl.stability import rotornet as rn

    v.check_choice("net_tilt", net_tilt, NET_TILT_OPTIONS)
    vehicle = dynamics.FlightCondition.report_default(net_tilt=net_tilt)
    if case == "default":
        cond = vehicle
        where = f"FlightCondition.report_default(net_tilt={net_tilt!r})"
    else:
        from rotornet_ctrl.entry import list_cases
        from rotornet_ctrl.stability import cases

        known = [n for n, _ in list_cases()]
        # a user's TOML case file works as a built-in name does (load_case reports a
        # missing or malformed file, naming it)
        if case not in known and not case.endswith(".toml"):
            raise ValueError(f"case = {case!r} is not 'default', a built-in entry case "
                             f"({', '.join(known)}) or a .toml case file")
        cond, where = cases.peak_deceleration_condition(
            case, cases.vehicle_for_case(case, vehicle))
        where += f", net_tilt={net_tilt!r}"
    R = float(cond.net_radius)
    changes = {}
    if beta is not None:
        deg = v.check_range("beta", math.degrees(u.parse_quantity(beta, "deg", "rad", "beta")),
                            0.0, 60.0, "deg", lo_open=True)
        changes["coning"] = math.radians(deg)
    if spin is not None:
        changes["spin_rate"] = v.check_positive(
            "spin", u.parse_quantity(spin, "rpm", "rad/s", "spin"), "rad/s")
    if cg_height is not None:
        changes["cg_height"] = v.check_range(
            "cg_height", fraction_or_length(cg_height, R, "cg_height"), -R, R, "m")
    if hub_radius is not None:
        changes["hub_radius"] = v.check_range(
            "hub_radius", fraction_or_length(hub_radius, R, "hub_radius"), 0.0, 0.5 * R, "m",
            lo_open=True)
    if changes:
        cond = rn.rebalanced(cond, **changes)
        where += " with " + ", ".join(sorted(changes)) + " changed (rebalanced)"
    return cond, where


def gains_dict(gains):
    """JSON-ready dict of the gains as read (|A| rad/rad, phase deg, k_s, c_s, lag s)."""
    ks = None if gains.ks is None else float(gains.ks)
    cs = None if gains.cs is None else float(gains.cs)
    return {"actuator": gains.actuator, "gain": float(gains.gain),
            "phase_deg": math.degrees(gains.phase), "ks": ks, "cs": cs,
            "ks_N_m_per_rad": ks, "cs_N_m_s_per_rad": cs, "gyro_lag_s": float(gains.gyro_lag)}


def run(args):
    """Run the subcommand; return the exit code."""
    from rotornet_ctrl.cli._common import emit_json
    from rotornet_ctrl.units import both_units
    from rotornet_ctrl.stability import rotornet as rn

    gains = None
    if args.gains is not None:
        from rotornet_ctrl.augmentation.gains_file import read_gains

        # read first: a bad file is bad input (ValueError, exit 2) before any work
        gains = read_gains(args.gains)
    cond, where = condition_for(args.case, args.beta, args.spin, args.cg_height, args.hub_radius,
                                net_tilt=args.net_tilt)
    res = rn.analyse(cond)
    R = float(cond.net_radius)
    out = {"case": args.case, "condition_source": where, "net_tilt": cond.net_tilt}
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
    def pairs(zs):
        return [[float(z.real), float(z.imag)] for z in zs]

    if gains is None:
        eig, eig_c, modes, agree = (res.eigenvalues, res.eigenvalues_complex_form, res.modes,
                                    res.forms_agree)
        verdict = res.verdict
        unstable = [m.name for m in res.unstable]
    else:
        from rotornet_ctrl.augmentation.analysis import closed_loop_analysis

        cla = closed_loop_analysis(cond, gains)
        eig, eig_c, modes, agree = (cla["eigenvalues"], cla["eigenvalues_complex_form"],
                                    cla["modes"], cla["forms_agree"])
        # the one verdict (stability.verdict), from the closed-loop roots; the modes
        # of the growing roots are listed by root, whatever their label
        verdict = cla["closed_loop"].verdict
        unstable = [m.name for m in cla["closed_loop"].unstable]
        out["gains_file"] = str(args.gains)
        out["gains"] = gains_dict(gains)
    out["eigenvalues"] = pairs(eig)
    out["eigenvalues_complex_form"] = pairs(eig_c)
    out["forms_agree_per_s"] = agree
    out["modes"] = [m.as_dict() for m in modes]
    out["unstable_modes"] = unstable
    out["stable"] = verdict.stable
    out["max_growth_rate_per_s"] = verdict.max_growth_rate_per_s
    if gains is not None:
        out["open_loop_eigenvalues"] = pairs(res.eigenvalues)
        out["open_loop_eigenvalues_complex_form"] = pairs(res.eigenvalues_complex_form)
        out["open_loop_unstable_modes"] = [m.name for m in res.unstable]
        out["open_loop_stable"] = res.stable
        out["closed_loop_stable"] = verdict.stable
    if args.json:
        emit_json(out)
        return 0
    print(f"Rotornet modes: {args.case} ({where})")
    print(f"  coning {out['coning_deg']:.2f} deg, spin {out['spin_rate_rpm']:.1f} rpm, "
          f"h/R {out['cg_height_over_R']:.4f}, b/R {out['hub_radius_over_R']:.4f}, "
          f"q {out['dynamic_pressure_psf']:.2f} psf, {out['deceleration_g']:.2f} g, "
          f"net tilt {cond.net_tilt}")
    if gains is not None:
        extra = ("" if gains.ks is None else
                 f", k_s {gains.ks:.4g} N m/rad, c_s {gains.cs:.4g} N m s/rad")
        print(f"  closed loop ({args.gains}): {gains.actuator} actuator, |A| {gains.gain:.4g} "
              f"rad/rad, phase {out['gains']['phase_deg']:.2f} deg{extra}, gyro lag "
              f"{gains.gyro_lag:.3g} s")
        print("  open loop unstable: " + (", ".join(out["open_loop_unstable_modes"]) or "none"))
    print(f"  {'mode':28s} {'growth 1/s':>11s} {'freq /rev':>10s} {'freq rad/s':>11s} "
          f"{'zeta':>8s} {'whirl':>9s}  t2 or t1/2 (s)")
    for m in modes:
        t = (f"doubles {m.time_to_double_s:.3g}" if m.time_to_double_s
             else (f"halves {m.time_to_half_s:.3g}" if m.time_to_half_s else "neutral"))
        fpr = "-" if m.frequency_per_rev is None else f"{m.frequency_per_rev:.4f}"
        print(f"  {m.name:28s} {m.growth_rate_per_s:11.4g} {fpr:>10s} {m.frequency_rad_s:11.4g} "
              f"{m.damping_ratio:8.4f} {m.whirl:>9s}  {t}")
    if unstable:
        print("  unstable: " + ", ".join(unstable))
    return 0
