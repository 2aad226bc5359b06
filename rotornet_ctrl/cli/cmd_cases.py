"""``rotornet cases``: list the built-in entry cases."""

COMMAND = "cases"
HELP = "list the built-in entry cases (rotornet simulate CASE)"


def add_arguments(p):
    """Register the arguments."""
    p.add_argument("--json", action="store_true", help="print one JSON object")


def run(args):
    """Run the command; return the exit code."""
    from rotornet_ctrl.cli._common import emit_json
    from rotornet_ctrl.entry import list_cases

    cases = list_cases()
    if args.json:
        emit_json({"cases": [{"name": n, "description": d} for n, d in cases]})
        return 0
    width = max(len(n) for n, _ in cases)
    for name, desc in cases:
        print(f"{name:<{width}}  {desc}")
    return 0
