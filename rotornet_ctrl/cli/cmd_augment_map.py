"""``rotornet augment-map CASE [--out DIR]``: the Fig 38 and Fig 39 maps and loci.

CASE as for ``rotornet augment`` (the case service,
:func:`rotornet_ctrl.flight_cases.case_condition`), but an entry case is taken by
default at its spiral-only point (``--at spiral``), where Fig 38's question -
stabilising the spiral - arises.  The maps give no single verdict (each cell has
its own, :mod:`rotornet_ctrl.stability.verdict`), so there is no ``--fail-unstable``.  Writes into DIR (default ``augment-map``): the gain/phase map of the spiral mode
and of the least-damped other mode with the stiff actuator (Fig 38), the root loci
against |A| at several phases, and the series-compliance maps (Fig 39): the
gain/phase map with the default compliance and the (k_s, c_s) map at a high gain;
each as PNG with the numbers in CSV/JSON.  The loop is closed on the
``--net-model`` (default :data:`rotornet_ctrl.augmentation.DEFAULT_NET_MODEL`, the
membrane net; ``rigid`` the report's rigid cone, as the report's Figs 38-39 use it);
the point ``--at spiral`` is the case service's, found with the rigid cone whichever
model is mapped.
"""

COMMAND = "augment-map"
HELP = "Fig 38/39 maps: spiral and higher-mode growth over gain/phase and series compliance"


def add_arguments(p):
    """Register the options."""
    from rotornet_ctrl.cli import _case_options as co

    co.add_case_argument(p, "frozen at --at (default its spiral-only point)")
    p.add_argument("--out", default="augment-map", help="output folder (default: augment-map)")
    co.add_point_argument(p, "spiral")
    co.add_program_argument(p)
    co.add_vehicle_arguments(p)
    p.add_argument("--quick", action="store_true", help="coarse grids")
    p.add_argument("--json", action="store_true", help="print a JSON summary")


def run(args):
    """Write the maps; return the exit code."""
    from pathlib import Path

    from rotornet_ctrl import flight_cases
    from rotornet_ctrl.cli import _case_options as co
    from rotornet_ctrl.cli._common import emit_json
    from rotornet_ctrl.report.sec_augmentation import write_maps

    flight_cases.check_loop_case(args.case)   # the loop is modelled on a despun payload
    cond, src = flight_cases.case_condition(args.case, at=co.point(args), program=args.program,
                                            net_tilt=args.net_tilt, net_model=co.net_model(args),
                                            **co.vehicle_changes(args))
    model = co.net_model(args)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    arts, summary = write_maps(out, cond, quick=args.quick, net_model=model)
    head = {"case": args.case, "net_model": model}
    co.condition_json(head, cond, src)
    if model == "membrane":
        from rotornet_ctrl.cli._membrane_stability import membrane_condition_json

        membrane_condition_json(head, cond)
    summary = {**head, **summary, "files": [str(a.path) for a in arts]}
    if args.json:
        emit_json(summary)
    else:
        print(f"Fig 38/39 maps, {co.model_words(model)}: {args.case}")
        print(f"wrote {len(arts)} files to {out}/")
        for line in co.condition_lines(head):
            print(line)
        for key, val in summary.items():
            if key not in head and key != "files":
                print(f"  {key}: {val}")
    return 0
