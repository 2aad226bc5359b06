"""``rotornet augment-map CASE [--out DIR]``: the Fig 38 and Fig 39 maps and loci.

CASE as for ``rotornet augment``, but an entry case is taken by default at its
spiral-only point (``--at spiral``), where Fig 38's question - stabilising the
spiral - arises.  Writes into DIR (default ``augment-map``): the gain/phase map of the spiral mode
and of the least-damped other mode with the stiff actuator (Fig 38), the root loci
against |A| at several phases, and the series-compliance maps (Fig 39): the
gain/phase map with the default compliance and the (k_s, c_s) map at a high gain;
each as PNG with the numbers in CSV/JSON.
"""

COMMAND = "augment-map"
HELP = "Fig 38/39 maps: spiral and higher-mode growth over gain/phase and series compliance"


def add_arguments(p):
    """Register the options."""
    p.add_argument("case", metavar="CASE", help="'default' or a built-in entry case (peak deceleration)")
    p.add_argument("--out", default="augment-map", help="output folder (default: augment-map)")
    from rotornet_ctrl.cli.cmd_augment import add_condition_arguments

    add_condition_arguments(p, "spiral")
    p.add_argument("--quick", action="store_true", help="coarse grids")
    p.add_argument("--json", action="store_true", help="print a JSON summary")


def run(args):
    """Write the maps; return the exit code."""
    from pathlib import Path

    from rotornet_ctrl.augmentation import plant as ap
    from rotornet_ctrl.cli._common import emit_json
    from rotornet_ctrl.cli.cmd_augment import vehicle_changes
    from rotornet_ctrl.report.sec_augmentation import write_maps

    cond, where = ap.case_condition(args.case, at=args.at, **vehicle_changes(args))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    arts, summary = write_maps(out, cond, quick=args.quick)
    summary = {"case": args.case, "condition_source": where, "net_tilt": cond.net_tilt,
               **summary,
               "files": [str(a.path) for a in arts]}
    if args.json:
        emit_json(summary)
    else:
        print(f"wrote {len(arts)} files to {out}/")
        for key, val in summary.items():
            if key not in ("files",):
                print(f"  {key}: {val}")
    return 0
