"""``rotornet report``: write the regenerated figures and tables into ``reports/``."""

import sys

COMMAND = "report"
HELP = ("regenerate the report's figures and tables into reports/ (PNG, CSV/JSON, README.md); "
        "built in a staging folder and moved into place at the end, so an interrupted run "
        "leaves the previous report as it was; --only keeps the other sections in the index")


def add_arguments(p):
    p.add_argument("--out", default="reports", help="output folder (default: reports)")
    p.add_argument("--quick", action="store_true", help="coarse grids, for a fast smoke run")
    p.add_argument("--only", nargs="+", metavar="SECTION", help="build only these sections")
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    p.add_argument("--force", action="store_true",
                   help="write into a non-empty folder that holds no rotornet report")


def run(args):
    from rotornet_ctrl.report import build_report

    log = None if args.quiet else (lambda line: print(line, file=sys.stderr))
    arts = build_report(args.out, quick=args.quick, only=args.only, log=log, force=args.force)
    print(f"wrote {len(arts)} files and {args.out}/README.md")
    return 0
