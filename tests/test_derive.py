"""``rotornet derive``: the committed derivation outputs are current; the check works."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from rotornet_ctrl.cli import cmd_derive, main

ROOT = Path(__file__).resolve().parents[1]


def test_committed_outputs_are_current(capsys):
    """A fresh SymPy derivation reproduces the committed LaTeX and generated module,
    reporting each stage on stderr (not a terminal here: one line per stage)."""
    assert main(["derive", "--check"]) == 0
    out = capsys.readouterr()
    assert "up to date" in out.out
    stages = [ln for ln in out.err.splitlines() if ln.startswith("derive [")]
    assert len(stages) == 8 and stages[0].startswith("derive [1/8] kinematics")
    assert "derive: done in" in out.err


def _fake_tree(tmp_path):
    (tmp_path / "derivations").mkdir()
    shutil.copy(ROOT / cmd_derive.SCRIPT, tmp_path / cmd_derive.SCRIPT)
    script = cmd_derive.load_script(ROOT)
    outs = {rel: (ROOT / rel).read_text() for rel in
            (script.OUT_TEX, script.OUT_MD, script.OUT_PY)}
    script.write(outs, tmp_path)
    return outs


def test_check_reports_a_stale_output(tmp_path, monkeypatch, capsys):
    """--check exits 1 naming the file when a committed output differs, 0 when equal.

    The derivation itself is replaced by the committed texts (the real derivation
    runs in the test above), so this exercises the comparison and the exit codes.
    """
    outs = _fake_tree(tmp_path)
    real_load = cmd_derive.load_script

    def load(root, rel=cmd_derive.SCRIPT):
        mod = real_load(root, rel)
        monkeypatch.setattr(mod, "outputs", lambda: dict(outs))
        return mod

    monkeypatch.setattr(cmd_derive, "load_script", load)
    assert main(["derive", "--check", "--root", str(tmp_path)]) == 0
    gen = tmp_path / "rotornet_ctrl" / "dynamics" / "_generated.py"
    gen.write_text(gen.read_text() + "# edited by hand\n")
    capsys.readouterr()
    assert main(["derive", "--check", "--root", str(tmp_path)]) == 1
    assert "_generated.py" in capsys.readouterr().err
    # writing restores it
    assert main(["derive", "--root", str(tmp_path), "--no-figure"]) == 0
    assert main(["derive", "--check", "--root", str(tmp_path)]) == 0


def test_missing_derivations_is_a_clear_error(tmp_path, capsys):
    assert main(["derive", "--check", "--root", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "derivations not found" in err and "editable" in err


def test_package_import_does_not_run_sympy():
    code = ("import sys, rotornet_ctrl.dynamics as d; d.matrices(d.FlightCondition."
            "report_default()); print('sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == "False"


def test_generated_header_documents_itself():
    text = (ROOT / "rotornet_ctrl/dynamics/_generated.py").read_text()
    head = text[:3000]
    assert "GENERATED FILE -- do not edit" in head
    assert "derivations/derive_linear_model.py" in head and "sha256" in head
    assert "SymPy" in head and "rotornet derive" in head
    import hashlib

    digest = hashlib.sha256((ROOT / "derivations/derive_linear_model.py").read_bytes()).hexdigest()
    assert digest in head, "the script changed since the module was generated"


@pytest.mark.parametrize("rel", ["derivations/out/matrices.tex", "derivations/out/matrices.md"])
def test_latex_outputs_exist(rel):
    text = (ROOT / rel).read_text()
    assert "do not edit" in text
    for name in ("M", "G", "K_{\\mathrm{aero}}" if rel.endswith("tex") else "K_aero"):
        assert name in text
