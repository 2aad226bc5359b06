"""``rotornet augment CASE --gain G --phase DEG [--ks K --cs C]``: closed-loop modes.

CASE fixes the flight condition as for ``rotornet stability``: ``default`` is
``dynamics.FlightCondition.report_default()``; a built-in entry case (``cr247-fig17``)
is flown and frozen at its peak deceleration, or with ``--at spiral`` at the point
where it is unstable through the spiral alone, or ``--at SECONDS``.  ``--cg-height``
changes the report vehicle's cg height (m aft of the hub plane, or with a unit).  The loop: attitude gyro ->
A = |A| e^{i phi} -> actuator tilting the hub relative to the payload; stiff
actuator by default, the series spring/damper compliance (Fig 39) with --ks/--cs.
Phase is positive in the spin direction (+90 deg: the hub tilted 90 deg ahead of
the error in the sense of the spin).  --gains FILE reads the loop from a gains file
written by ``rotornet tune``.  ``--net-tilt {rigid,flap}`` picks the net-tilt
kinematics of the vehicle (default rigid, as for ``rotornet stability``); the JSON
records it.
"""

import math

COMMAND = "augment"
HELP = "closed-loop modes with the gyro/actuator stability augmentation (Figs 38-39)"

_KS_UNITS = ("ft*lbf/radian", "N*m/radian")
_CS_UNITS = ("ft*lbf*s/radian", "N*m*s/radian")


def add_arguments(p):
    """Register the options."""
    from rotornet_ctrl.cli._common import quantity, real

    p.add_argument("case", metavar="CASE", help="'default' or a built-in entry case (peak deceleration)")
    p.add_argument("--gain", type=real("gain", 0.0, 1e3), default=None,
                   help="|A|, rad of hub tilt per rad of gyro error, in [0, 1000]")
    p.add_argument("--phase", type=quantity("deg", "rad", "phase"), default=None,
                   help="phase of A (deg; + in the spin direction)")
    p.add_argument("--ks", type=quantity(*_KS_UNITS, "ks"), default=None,
                   help="series spring (ft lbf/rad, or '3e5 N*m/rad'); with --cs")
    p.add_argument("--cs", type=quantity(*_CS_UNITS, "cs"), default=None,
                   help="series damper (ft lbf s/rad, or with a unit); with --ks")
    p.add_argument("--gyro-lag", type=quantity("s", "s", "gyro_lag"), default=0.0,
                   help="gyro first-order lag time constant (s)")
    p.add_argument("--gains", metavar="FILE", default=None,
                   help="read the loop from a gains TOML file (instead of --gain/--phase...)")
    add_condition_arguments(p, "peak-deceleration")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")


def add_condition_arguments(p, default_at):
    """Add --at, --cg-height and --net-tilt (shared by augment, augment-map, tune)."""
    from rotornet_ctrl.cli._common import quantity
    from rotornet_ctrl.cli.cmd_stability import add_net_tilt_argument

    if default_at is not None:
        p.add_argument("--at", default=default_at,
                       help="point of an entry case: 'peak-deceleration', 'spiral' (the point "
                            "unstable through the spiral alone) or a time in s "
                            f"(default: {default_at})")
    p.add_argument("--cg-height", type=quantity("ft", "m", "cg_height"), default=None,
                   help="report vehicle's payload cg aft of the hub plane (ft, or '1 m')")
    add_net_tilt_argument(p)


def vehicle_changes(args):
    """Return the report-vehicle changes the options ask for (net tilt always)."""
    out = {} if args.cg_height is None else {"cg_height": args.cg_height}
    out["net_tilt"] = args.net_tilt
    return out


def gains_from_args(args):
    """Return the :class:`AugmentationGains` the options describe (ValueError if inconsistent)."""
    from rotornet_ctrl.augmentation.gains_file import read_gains
    from rotornet_ctrl.augmentation.loop import AugmentationGains

    if args.gains is not None:
        if any(x is not None for x in (args.gain, args.phase, args.ks, args.cs)):
            raise ValueError("--gains FILE replaces --gain/--phase/--ks/--cs; give one or the other")
        return read_gains(args.gains)
    if args.gain is None or args.phase is None:
        raise ValueError("--gain and --phase are required (or --gains FILE)")
    return AugmentationGains(args.gain, args.phase, args.ks, args.cs, args.gyro_lag)


def gains_json(out, g):
    """Add the gain keys (both unit systems) to a JSON dict."""
    from rotornet_ctrl import units as u

    out["actuator"] = g.actuator
    out["gain"] = g.gain
    out["phase_deg"] = math.degrees(g.phase)
    out["phase_rad"] = g.phase
    out["ks"] = g.ks
    out["cs"] = g.cs
    if g.ks is not None:
        out["ks_N_m_per_rad"] = g.ks
        out["ks_ft_lbf_per_rad"] = g.ks / (u.LBF * u.FT)
        out["cs_N_m_s_per_rad"] = g.cs
        out["cs_ft_lbf_s_per_rad"] = g.cs / (u.LBF * u.FT)
    out["gyro_lag_s"] = g.gyro_lag
    return out


def run(args):
    """Print the closed-loop modes; return the exit code."""
    from rotornet_ctrl.augmentation import plant as ap
    from rotornet_ctrl.cli._common import emit_json

    g = gains_from_args(args)
    cond, where = ap.case_condition(args.case, at=args.at, **vehicle_changes(args))
    res = ap.closed_loop_modes(cond, g)
    out = {"case": args.case, "condition_source": where, "net_tilt": cond.net_tilt}
    gains_json(out, g)
    out["stable"] = res.stable
    out["worst_damping_ratio"] = res.worst_damping_ratio
    out["max_growth_rate_per_s"] = res.max_growth_rate
    out["open_loop_max_growth_rate_per_s"] = res.open_loop_max_growth_rate
    out["eigenvalues_complex_form"] = [[float(z.real), float(z.imag)] for z in res.eigenvalues]
    out["modes"] = [m.as_dict() for m in res.modes]
    if args.json:
        emit_json(out)
        return 0
    print(f"Augmented Rotornet: {args.case} ({where})")
    extra = "" if g.ks is None else f", k_s {g.ks:.4g} N m/rad, c_s {g.cs:.4g} N m s/rad"
    print(f"  {g.actuator} actuator, |A| {g.gain:.4g}, phase {math.degrees(g.phase):.2f} deg"
          f"{extra}, gyro lag {g.gyro_lag:.3g} s")
    print(f"  {'mode (from open loop)':30s} {'growth 1/s':>11s} {'freq rad/s':>11s} {'freq /rev':>10s} {'zeta':>8s}")
    for m in res.modes:
        print(f"  {m.name:30s} {m.growth_rate_per_s:11.4g} {m.frequency_rad_s:11.4g} "
              f"{m.frequency_per_rev:10.4f} {m.damping_ratio:8.4f}")
    print(f"  {'stable' if res.stable else 'UNSTABLE'}; worst damping ratio {res.worst_damping_ratio:.4f}"
          f" (open loop max growth {res.open_loop_max_growth_rate:.4g} 1/s)")
    return 0
