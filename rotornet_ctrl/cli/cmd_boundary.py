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
``rotornet stability``); the JSON records it.  ``--net-model`` (default
:data:`rotornet_ctrl.augmentation.DEFAULT_NET_MODEL`, the membrane net): the
membrane-net model's boundary
(:func:`rotornet_ctrl.dynamics.membrane_study.divergence_boundaries`: coning angles
on grid lines, every root counted, with the coning angles unstable at every cg
height and those without a crossing listed).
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


def _write_membrane_files(res, outdir, stem="fig37_boundary_membrane"):
    """Write the membrane model's boundary as CSV, JSON and PNG (the rigid files' layout).

    CSV columns as ``stability.export.write_boundary_csv``; ``kind`` is ``membrane``
    (the roots' boundary), ``static-estimate``, ``half-b-cot-beta``,
    ``unstable-everywhere`` (cg height: the bottom of the scan) and ``no-crossing``
    (the top).
    """
    import csv

    import matplotlib.pyplot as plt

    from rotornet_ctrl._io import atomic_write
    from rotornet_ctrl.plots.stability import plot_divergence_boundary
    from rotornet_ctrl.stability.export import write_boundary_json

    lo, hi = res.cg_range_over_R
    csv_path = outdir / f"{stem}.csv"
    with atomic_write(csv_path, newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["hub_radius_over_R", "kind", "coning_deg", "cg_height_over_R"])
        for c in res.curves:
            rows = (("membrane", c.coning_deg, c.cg_height_over_R),
                    ("static-estimate", c.static_coning_deg, c.static_cg_height_over_R),
                    ("half-b-cot-beta", c.formula_coning_deg, c.formula_cg_height_over_R),
                    ("unstable-everywhere", c.unstable_everywhere_deg,
                     [lo] * len(c.unstable_everywhere_deg)),
                    ("no-crossing", c.no_crossing_deg, [hi] * len(c.no_crossing_deg)))
            for kind, xs, ys in rows:
                for a, h in zip(xs, ys, strict=True):
                    w.writerow([c.hub_radius_over_R, kind, f"{a:.6g}", f"{h:.6g}"])
    json_path = write_boundary_json(res, outdir / f"{stem}.json")
    png_path = outdir / f"{stem}.png"
    fig = plot_divergence_boundary(res, title="membrane net: divergence boundary "
                                              "(unstable above each curve)")
    try:
        with atomic_write(png_path, binary=True) as fh:
            fig.savefig(fh, format="png", dpi=120)
    finally:
        plt.close(fig)
    return [csv_path, json_path, png_path]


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
                                            net_tilt=args.net_tilt, net_model=co.net_model(args),
                                            **co.vehicle_changes(args))
    model = co.net_model(args)
    if model == "membrane":
        from rotornet_ctrl.dynamics import membrane_study

        res = membrane_study.divergence_boundaries(base, radii, quick=args.quick)
    else:
        res = fig37.divergence_boundaries(base, radii, quick=args.quick)
    out = {"case": args.case, "net_model": model}
    co.condition_json(out, base, src)
    where = out["condition_source"]
    out.update(res.as_dict())
    if args.out:
        outdir = Path(args.out)
        outdir.mkdir(parents=True, exist_ok=True)
        files = (write_divergence_boundary_files(res, outdir) if model == "rigid"
                 else _write_membrane_files(res, outdir))
        out["files"] = [str(f) for f in files]
    if args.json:
        emit_json(out)
        return 0
    print(f"Fig 37 divergence boundary, {co.model_words(model)}: {args.case} ({where})")
    print(f"  net tilt kinematics: {base.net_tilt}")
    print(f"  net model: {model}; indicator: {res.indicator}")
    tol = ("coning on grid lines" if res.coning_tol_deg is None
           else f"tolerance {res.coning_tol_deg} deg in coning")
    print(f"  {tol}, {res.cg_tol_over_R} R in cg height")
    for c in res.curves:
        print(f"  b/R = {c.hub_radius_over_R:g}: critical h/R (unstable above)")
        for a, h in zip(c.coning_deg, c.cg_height_over_R, strict=False):
            print(f"    coning {a:6.2f} deg  h/R {h:8.4f}")
        for a in getattr(c, "unstable_everywhere_deg", ()):
            print(f"    coning {a:6.2f} deg  unstable at every cg height of the scan")
        for a in getattr(c, "no_crossing_deg", ()):
            print(f"    coning {a:6.2f} deg  no crossing in the scan")
    if args.out:
        print("wrote " + ", ".join(out["files"]))
    return 0

