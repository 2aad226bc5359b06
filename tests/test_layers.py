"""The package's layering: physics never imports plotting, pint, SymPy or the CLI.

CONVENTIONS.md: imports flow one way, numeric models -> analyses -> plots/report/CLI.
This scans every module's imports with ``ast`` (no execution) and checks them,
and checks that ``import rotornet_ctrl`` itself pulls in none of the heavy edges.
"""

import ast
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


def _imports(path):
    tree = ast.parse(path.read_text(), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.module


def test_core_does_not_import_edges():
    offenders = []
    for path in PKG.rglob("*.py"):
        name = _module_name(path)
        if name.split(".")[0] in EDGE_PREFIXES:
            continue
        for imp in _imports(path):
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
