"""``rotornet simulate CASE``: fly an entry case and print its peaks."""

import sys
from pathlib import Path

COMMAND = "simulate"
HELP = "fly an entry case (built-in name or TOML path): peaks, histories, figures"

_PROGRAMS = ("constant-cd", "constant-margin", "spin-decay", "constant-stress")


def add_arguments(p):
    """Register the arguments."""
    p.add_argument("case", metavar="CASE", help="built-in case name (rotornet cases) or TOML file")
    p.add_argument("--program", choices=_PROGRAMS, help="override the case's program")
    traj = p.add_mutually_exclusive_group()
    traj.add_argument("--hold-trajectory", dest="hold", action="store_const", const=True,
                      help="spin decay along the held constant-margin trajectory (Fig 19)")
    traj.add_argument("--coupled", dest="hold", action="store_const", const=False,
                      help="spin decay with the drag fed back into the trajectory")
    p.add_argument("--guidance", choices=("none", "equilibrium-glide"), default=None,
                   help="fly in 3-DOF with lift: the case's [guidance]/[aerodynamics], this "
                        "guidance (none: constant incidence)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--out", metavar="DIR", help="write histories (CSV) and summary (JSON) here")
    p.add_argument("--plot", action="store_true",
                   help="write the Fig 17a/b-style figures (PNG) into --out (default .)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def summary_json(res):
    """Return the ``--json`` object: :meth:`rotornet_ctrl.entry.EntryResult.summary`."""
    return res.summary()


def _progress(quiet):
    if quiet or not sys.stderr.isatty():
        return None, None
    from tqdm import tqdm

    bar = tqdm(total=1000, desc="entry", unit="", file=sys.stderr, leave=False,
               bar_format="{desc}: {percentage:3.0f}%|{bar}| speed lost")

    def update(frac):
        n = int(frac * 1000)
        if n > bar.n:
            bar.update(n - bar.n)
    return update, bar


def run(args):
    """Run the command; return the exit code."""
    from rotornet_ctrl.cli._common import emit_json
    from rotornet_ctrl.entry import load_case, simulate

    case = load_case(args.case)
    if args.guidance is not None:
        from rotornet_ctrl.cli.cmd_aero import run_guided

        return run_guided(case, args)
    progress, bar = _progress(args.quiet)
    opts = {} if args.hold is None else {"hold_trajectory": args.hold}
    try:
        res = simulate(case, args.program, progress=progress, **opts)
    finally:
        if bar is not None:
            bar.close()
    summary = summary_json(res)
    if args.out or args.plot:
        out = Path(args.out or ".")
        out.mkdir(parents=True, exist_ok=True)
        stem = f"{case.name}_{(args.program or case.program.kind)}"
        if args.out:
            res.to_csv(out / f"{stem}.csv")
            # the summary and the peaks: EntryResult.load reads the pair back
            res.to_json(out / f"{stem}.json")
        if args.plot:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt

            from rotornet_ctrl.plots.entry import plot_rotor_response, plot_vehicle_motion

            figs = [("motion", plot_vehicle_motion(res)), ("rotor", plot_rotor_response(res))]
            if (args.program or case.program.kind) == "spin-decay":
                # Fig 19: the spin-decay program beside the constant-margin one it starts from
                from rotornet_ctrl.plots.entry import plot_spin_decay_comparison

                cm = simulate(case, "constant-margin")
                figs.append(("fig19", plot_spin_decay_comparison(cm, res)))
            for tag, fig in figs:
                fig.savefig(out / f"{stem}_{tag}.png", dpi=110, bbox_inches="tight")
                plt.close(fig)
    if args.json:
        emit_json(summary)
        return 0
    s = summary
    print(f"{res.case_name}: {res.program}")
    print(f"  max temperature   {s['max_temperature_degF']:8.0f} degF at "
          f"{s['altitude_at_max_temperature_ft']:9.0f} ft, "
          f"{s['velocity_at_max_temperature_ft_s']:7.0f} ft/s, "
          f"{s['deceleration_at_max_temperature_g']:5.1f} g")
    print(f"  max deceleration  {s['max_deceleration_g']:8.1f} g    at "
          f"{s['altitude_at_max_deceleration_ft']:9.0f} ft, "
          f"{s['velocity_at_max_deceleration_ft_s']:7.0f} ft/s, "
          f"{s['temperature_at_max_deceleration_degF']:5.0f} degF  (D/m)")
    print(f"  max coning        {s['max_coning_deg']:8.1f} deg  at "
          f"{s['altitude_at_max_coning_ft']:9.0f} ft")
    print(f"  end: {res.termination}")
    return 0
