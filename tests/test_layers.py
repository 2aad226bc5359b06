"""The package's layering: physics never imports plotting, pint, SymPy or the CLI.

CONVENTIONS.md: imports flow one way, numeric models -> analyses -> plots/report/CLI.
This scans every module's imports with ``ast`` (no execution) and checks them,
and checks that ``import rotornet_ctrl`` itself pulls in none of the heavy edges.
"""

import ast
import os
import subprocess
import sys
from pathlib import Path

PKG = Path(__file__).resolve().parents[1] / "rotornet_ctrl"

# Modules allowed to import the edge libraries.
EDGE_PREFIXES = ("cli", "plots", "report")
# units.py is the one place pint enters, lazily inside parse_quantity.
PINT_ALLOWED = {"units"}
FORBIDDEN_IN_CORE = ("matplotlib", "rotornet_ctrl.cli", "rotornet_ctrl.plots",
                     "rotornet_ctrl.report", "sympy")


def _module_name(path):
    return ".".join(path.relative_to(PKG).with_suffix("").parts)


def _imports(path, with_function=False):
    """Yield every imported module name (with the name of the enclosing function, or None)."""
    tree = ast.parse(path.read_text(), filename=str(path))

    def walk(node, func):
        for child in ast.iter_child_nodes(node):
            f = child.name if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)) else func
            if isinstance(child, ast.Import):
                for a in child.names:
                    yield a.name, func
            elif isinstance(child, ast.ImportFrom) and child.module and child.level == 0:
                yield child.module, func
            yield from walk(child, f)

    for imp, func in walk(tree, None):
        yield (imp, func) if with_function else imp


def test_core_does_not_import_edges():
    # One door only: a result's ``.plot()`` method may import rotornet_ctrl.plots (and
    # through it matplotlib) inside its body, python-control's lazy .plot(); nothing
    # else in the core, at module level or in any other function, may.
    offenders = []
    for path in PKG.rglob("*.py"):
        name = _module_name(path)
        if name.split(".")[0] in EDGE_PREFIXES:
            continue
        for imp, func in _imports(path, with_function=True):
            if func == "plot" and imp.startswith("rotornet_ctrl.plots"):
                continue
            if imp.startswith(FORBIDDEN_IN_CORE):
                offenders.append(f"{name} imports {imp}")
            if imp.startswith("pint") and name not in PINT_ALLOWED:
                offenders.append(f"{name} imports {imp}")
    assert offenders == []


def test_import_package_is_light():
    code = (
        "import sys, rotornet_ctrl;"
        "bad=[m for m in ('matplotlib','matplotlib.pyplot','pint','sympy') if m in sys.modules];"
        "print(','.join(bad))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""


def test_report_and_plots_do_not_import_the_cli():
    # The CLI sits on top: report and plots are called by it, never the reverse.
    offenders = []
    for path in PKG.rglob("*.py"):
        name = _module_name(path)
        if name.split(".")[0] not in ("report", "plots"):
            continue
        for imp in _imports(path):
            if imp.startswith("rotornet_ctrl.cli"):
                offenders.append(f"{name} imports {imp}")
    assert offenders == []


def test_public_names_are_lazy_and_plot_alone_brings_pyplot():
    # Every exported name resolves to the object at its module path without
    # importing matplotlib, pint or SymPy; only calling .plot() imports pyplot.
    code = (
        "import sys, importlib, rotornet_ctrl as r\n"
        "heavy = ('matplotlib', 'matplotlib.pyplot', 'pint', 'sympy')\n"
        "for n, (mod, attr) in r._EXPORTS.items():\n"
        "    assert getattr(r, n) is getattr(importlib.import_module(mod), attr), n\n"
        "    assert n in dir(r) and n in r.__all__, n\n"
        "modes = r.modes(r.FlightCondition.report_default())\n"
        "print('heavy:' + ','.join(m for m in heavy if m in sys.modules))\n"
        "fig = modes.plot()\n"
        "print('matplotlib.pyplot' in sys.modules, type(fig).__name__)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, env={**os.environ, "MPLBACKEND": "Agg"})
    before, after = out.stdout.strip().splitlines()
    assert before == "heavy:"
    assert after == "True Figure"


def test_unknown_public_name_is_an_attribute_error():
    import pytest

    import rotornet_ctrl

    with pytest.raises(AttributeError, match="no_such_thing"):
        rotornet_ctrl.no_such_thing  # noqa: B018
