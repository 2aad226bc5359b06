"""``rotornet spin-trade CASE``: lightest no-torque rotor against rotor + spin control."""

COMMAND = "spin-trade"
HELP = ("mass trade of CR-247 Section VI: total mass (rotor + spin-control actuator) against "
        "actuator authority over a grid of rotor masses")


def add_arguments(p):
    """Register the arguments."""
    from rotornet_ctrl.cli._common import quantity

    p.add_argument("case", metavar="CASE", help="built-in case name or TOML file")
    p.add_argument("--spin-control", choices=("hub-motor", "rim-rockets", "vanes"),
                   default=None, help="actuator (default hub-motor, rim-rockets where the "
                                      "payload spins with the rotor)")
    p.add_argument("--masses", type=int, default=20, help="number of rotor masses (>= 2)")
    p.add_argument("--min-mass", type=quantity("lb", "kg", "min_mass"),
                   help="lightest rotor (lb; default 0.75 x the case's)")
    p.add_argument("--max-mass", type=quantity("lb", "kg", "max_mass"),
                   help="heaviest rotor (lb; default 2 x the case's)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--out", metavar="DIR", help="write the table (CSV) and --plot figure here")
    p.add_argument("--plot", action="store_true", help="write the trade figure (PNG)")


def _finite(a):
    """List of floats with None where not finite (a rotor that no authority holds)."""
    import math

    return [float(x) if math.isfinite(x) else None for x in a]


def trade_json(tr):
    """The ``--json`` object (SI and lb); null where even unlimited authority fails."""
    from rotornet_ctrl import units as un

    return {"actuator": tr.kind, "authority_name": tr.authority_name,
            "authority_unit": tr.authority_unit, "actuator_mass_rule": tr.mass_rule,
            "rotor_mass_kg": tr.rotor_mass, "rotor_mass_lb": tr.rotor_mass / un.LBM,
            "no_torque_holds": tr.no_torque_holds, "authority": _finite(tr.authority),
            "peak_drive_torque_N_m": _finite(tr.peak_torque),
            "spin_impulse_N_m_s": _finite(tr.spin_impulse),
            "propellant_kg": _finite(tr.propellant),
            "actuator_mass_kg": _finite(tr.actuator_mass),
            "total_mass_kg": _finite(tr.total_mass),
            "lightest_no_torque_rotor_kg": tr.lightest_no_torque,
            "lightest_no_torque_rotor_lb": (None if tr.lightest_no_torque is None
                                            else tr.lightest_no_torque / un.LBM),
            "lightest_total_kg": tr.lightest_total[0],
            "lightest_total_rotor_kg": tr.lightest_total[1],
            "lightest_total_uses_spin_control": tr.lightest_total[2]}


def run(args):
    """Run the command; return the exit code."""
    import numpy as np

    from rotornet_ctrl.cli._common import emit_json
    from rotornet_ctrl.entry import load_case
    from rotornet_ctrl.guidance.trade import spin_trade

    case = load_case(args.case)
    kind = args.spin_control or ("rim-rockets" if dict(case.spin_control).get(
        "payload_spins_with_rotor") else "hub-motor")
    if args.masses < 2:
        raise ValueError(f"--masses = {args.masses}: must be >= 2")
    lo = args.min_mass if args.min_mass is not None else 0.75 * case.rotor.mass
    hi = args.max_mass if args.max_mass is not None else 2.0 * case.rotor.mass
    if not 0 < lo < hi:
        raise ValueError(f"--min-mass {lo:.4g} kg and --max-mass {hi:.4g} kg: need 0 < min < max")
    tr = spin_trade(case, kind, np.linspace(lo, hi, args.masses))
    out = trade_json(tr)
    if args.out or args.plot:
        from pathlib import Path

        d = Path(args.out or ".")
        d.mkdir(parents=True, exist_ok=True)
        from rotornet_ctrl.report import write_csv

        write_csv(d / f"{case.name}_spin_trade_{kind}.csv",
                  ["rotor_mass_kg", "no_torque_holds", f"{tr.authority_name}_{tr.authority_unit}",
                   "peak_drive_torque_N_m", "spin_impulse_N_m_s", "actuator_mass_kg",
                   "total_mass_kg"],
                  [[float(tr.rotor_mass[i]), bool(tr.no_torque_holds[i]), float(tr.authority[i]),
                    float(tr.peak_torque[i]), float(tr.spin_impulse[i]),
                    float(tr.actuator_mass[i]), float(tr.total_mass[i])]
                   for i in range(tr.rotor_mass.size)])
        if args.plot:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt

            from rotornet_ctrl.plots.spin import plot_spin_trade

            fig = plot_spin_trade(tr)
            fig.savefig(d / f"{case.name}_spin_trade_{kind}.png", dpi=110, bbox_inches="tight")
            plt.close(fig)
    if args.json:
        emit_json(out)
        return 0
    from rotornet_ctrl import units as un

    print(f"{case.name}: spin-control mass trade, {kind} ({tr.mass_rule})")
    print(f"  {'rotor lb':>9} {'no torque':>9} {tr.authority_name + ' ' + tr.authority_unit:>16} "
          f"{'actuator lb':>11} {'total lb':>9}")
    for i in range(tr.rotor_mass.size):
        verdict = "holds" if tr.no_torque_holds[i] else "fails"
        print(f"  {tr.rotor_mass[i] / un.LBM:9.1f} {verdict:>9} "
              f"{tr.authority[i]:16.4g} {tr.actuator_mass[i] / un.LBM:11.1f} "
              f"{tr.total_mass[i] / un.LBM:9.1f}")
    if tr.lightest_no_torque is not None:
        print(f"  lightest rotor with no torque: {tr.lightest_no_torque / un.LBM:.1f} lb")
    else:
        print("  no rotor on the grid holds without torque")
    m, mr, ctl = tr.lightest_total
    print(f"  lightest total: {m / un.LBM:.1f} lb (rotor {mr / un.LBM:.1f} lb, "
          + ("with spin control)" if ctl else "no torque)"))
    return 0
