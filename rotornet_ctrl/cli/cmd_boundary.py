"""``rotornet boundary CASE``: the divergence boundary of CR-247 Fig 37.

For each hub radius b/R, the critical payload cg height above the hub plane (h/R)
against the net's coning angle (deg): above it the vehicle diverges violently.
CASE fixes everything else exactly as for ``rotornet stability`` (the case service,
:func:`rotornet_ctrl.flight_cases.case_condition`: ``default``, or an entry case's
vehicle, program (``--program``) and point (``--at``, default the peak
deceleration)); along the coning axis the flight
condition is re-balanced at each coning angle (see
:func:`rotornet_ctrl.stability.fig37.divergence_boundaries`).  ``--out DIR``
writes ``fig37_boundary.csv``, ``fig37_boundary.json`` and ``fig37_boundary.png``.
``--net-tilt {rigid,flap}`` picks the net-tilt kinematics (default rigid, as for
``rotornet stability``); the JSON records it.
"""

COMMAND = "boundary"
HELP = ("divergence ('catastrophic flutter') boundary of Fig 37: critical cg height vs "
        "coning angle, one curve per hub radius b/R")

DEFAULT_HUB_RADII = (0.05, 0.075, 0.10, 0.15)


def add_arguments(p):
    """Register the subcommand's arguments on parser ``p``."""
    from rotornet_ctrl.cli import _case_options as co

    co.add_case_argument(p, "its condition at --at (default its peak deceleration) is the "
                            "base of the search")
    co.add_point_argument(p, "peak-deceleration")
    co.add_program_argument(p)
    from rotornet_ctrl.cli._common import real

    p.add_argument("--hub-radii", nargs="+", type=real("hub_radii", 0.0, 1.0, hi_open=True),
                   metavar="B", default=None,
                   help="hub radii as b/R in [0, 1) (default 0.05 0.075 0.10 0.15)")
    p.add_argument("--quick", action="store_true", help="coarser grid (same tolerances)")
    p.add_argument("--out", metavar="DIR", default=None, help="write CSV, JSON and PNG here")
    co.add_vehicle_arguments(p, cg_height=False, hub_radius=False)
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")


def run(args):
    """Run the subcommand; return the exit code."""
    from pathlib import Path

    from rotornet_ctrl import _validate as v
    from rotornet_ctrl import flight_cases
    from rotornet_ctrl.cli import _case_options as co
    from rotornet_ctrl.cli._common import emit_json
    from rotornet_ctrl.plots.stability import write_divergence_boundary_files
    from rotornet_ctrl.stability import fig37

    radii = tuple(args.hub_radii) if args.hub_radii else DEFAULT_HUB_RADII
    for r in radii:
        v.check_range("hub_radii", r, 0.0, 0.5, lo_open=True)
    base, src = flight_cases.case_condition(args.case, at=co.point(args), program=args.program,
                                            net_tilt=args.net_tilt, **co.vehicle_changes(args))
    res = fig37.divergence_boundaries(base, radii, quick=args.quick)
    out = {"case": args.case}
    co.condition_json(out, base, src)
    where = out["condition_source"]
    out.update(res.as_dict())
    if args.out:
        outdir = Path(args.out)
        outdir.mkdir(parents=True, exist_ok=True)
        files = write_divergence_boundary_files(res, outdir)
        out["files"] = [str(f) for f in files]
    if args.json:
        emit_json(out)
        return 0
    print(f"Fig 37 divergence boundary: {args.case} ({where})")
    print(f"  net tilt kinematics: {base.net_tilt}")
    print(f"  tolerance {res.coning_tol_deg} deg in coning, {res.cg_tol_over_R} R in cg height")
    for c in res.curves:
        print(f"  b/R = {c.hub_radius_over_R:g}: critical h/R (unstable above)")
        for a, h in zip(c.coning_deg, c.cg_height_over_R, strict=False):
            print(f"    coning {a:6.2f} deg  h/R {h:8.4f}")
    if args.out:
        print("wrote " + ", ".join(out["files"]))
    return 0

