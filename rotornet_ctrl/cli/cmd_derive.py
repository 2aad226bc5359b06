"""``rotornet derive``: regenerate the symbolic 8-DOF equations and the generated code.

Runs ``derivations/derive_linear_model.py`` (SymPy; imported only here, at run
time) and writes ``derivations/out/matrices.tex``, ``derivations/out/matrices.md``
and ``rotornet_ctrl/dynamics/_generated.py``, then redraws the coordinate-system
figure ``derivations/out/coordinates.png``.  ``--check`` writes nothing and exits
1 when a committed text output differs from a fresh derivation (0 when all are
current).  The figure is not compared (its bytes depend on the matplotlib build).

``derivations/`` lives beside the package in the repository, not in an installed
wheel: with a non-editable install the command says so and exits 2.
"""

import importlib.util
import sys
from pathlib import Path

COMMAND = "derive"
HELP = ("regenerate the SymPy derivation of the 8-DOF model (LaTeX + generated code); "
        "--check: exit 1 if the committed outputs are out of date")

SCRIPT = "derivations/derive_linear_model.py"
FIGURE_SCRIPT = "derivations/schematic.py"


def add_arguments(p):
    """Register --check, --root and --no-figure."""
    p.add_argument("--check", action="store_true",
                   help="compare the committed outputs with a fresh derivation; write nothing")
    p.add_argument("--root", default=None,
                   help="repository root holding derivations/ (default: the one beside the "
                        "installed rotornet_ctrl package)")
    p.add_argument("--no-figure", action="store_true",
                   help="do not redraw derivations/out/coordinates.png")


def repo_root(root=None):
    """Return the repository root that holds ``derivations/`` (ValueError if there is none)."""
    import rotornet_ctrl

    base = Path(root) if root is not None else Path(rotornet_ctrl.__file__).resolve().parents[1]
    if not (base / SCRIPT).is_file():
        raise ValueError(
            f"derivations not found: {base / SCRIPT} does not exist. `rotornet derive` needs "
            "the source repository (an editable install, `pip install -e .`); an installed "
            "wheel has no derivations/ folder. Pass --root to point at a checkout.")
    return base


def load_script(root, rel=SCRIPT):
    """Import a derivation script from ``root/rel`` as a module (it imports SymPy)."""
    path = Path(root) / rel
    name = "_rotornet_" + path.stem
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod


def run(args):
    """Derive; write the outputs, or with --check compare them (exit 1 if stale)."""
    root = repo_root(args.root)
    script = load_script(root)
    outs = script.outputs()
    if args.check:
        bad = script.compare(outs, root)
        if bad:
            for rel in bad:
                print(f"out of date: {rel} (run `rotornet derive`)", file=sys.stderr)
            return 1
        print(f"up to date: {', '.join(sorted(outs))}")
        return 0
    script.write(outs, root)
    for rel in sorted(outs):
        print(f"wrote {rel}")
    if not args.no_figure:
        fig = load_script(root, FIGURE_SCRIPT)
        print(f"wrote {fig.draw(root)}")
    return 0
