"""Files, paths and faults (issue 15): atomic writes, destination checks, report folders.

Every example of the issue was reproduced on the code before the fix (the commit message
and the closing note say how); each test here states the example it keeps fixed.  As root,
``chmod`` does not stop a write, so read-only and full file systems are real tmpfs mounts
inside a private mount namespace (``unshare -m``, skipped where that is not allowed), and
unreadable files, failing fsyncs and the like are monkeypatched ``OSError`` s; ``/dev/full``
gives a real ENOSPC.
"""

import errno
import json
import math
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from rotornet_ctrl import _io
from rotornet_ctrl.augmentation.gains_file import read_gains, write_gains
from rotornet_ctrl.augmentation.loop import AugmentationGains
from rotornet_ctrl.cli import main
from rotornet_ctrl.entry import load_case, simulate
from rotornet_ctrl.errors import ComputationError

ROOT = Path(__file__).resolve().parents[1]
FIG17 = open(load_case("cr247-fig17").source).read()
FIG19 = open(load_case("cr247-fig19").source).read()
GAINS = AugmentationGains(1.25, math.radians(92.5), 3.0e5, 4.0e3, 0.0)


def _cli(capsys, *argv):
    """Run the CLI in-process; return (code, stdout, stderr) and check the error contract."""
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    assert "Traceback" not in err
    if code != 0:
        assert len(err.strip().splitlines()) == 1, err
    return code, out, err


def _write(tmp_path, text, name="case.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def _no_temp_files(folder):
    return [p.name for p in Path(folder).rglob("*") if p.name.startswith(".rotornet-tmp-")]


def _forbid_simulation(monkeypatch):
    """Make any entry run fail loudly: the checks must come before the computation."""
    import rotornet_ctrl.entry as entry

    def boom(*a, **k):
        raise AssertionError("simulated before checking the destination")
    monkeypatch.setattr(entry, "simulate", boom)


# --------------------------------------------------------------------- atomic writes

def test_atomic_write_replaces_or_leaves_the_old_file(tmp_path):
    p = tmp_path / "a.txt"
    p.write_text("old\n")
    with pytest.raises(RuntimeError):
        with _io.atomic_write(p) as fh:
            fh.write("half of the new")
            raise RuntimeError("interrupted mid-write")
    assert p.read_text() == "old\n" and _no_temp_files(tmp_path) == []
    with _io.atomic_write(p) as fh:
        fh.write("new\n")
    assert p.read_text() == "new\n" and _no_temp_files(tmp_path) == []
    # the umask decides the mode, as for open() (mkstemp alone would give 0600)
    assert p.stat().st_mode & 0o777 == 0o666 & ~_io._umask()


def test_atomic_write_on_a_full_device_keeps_the_old_file(tmp_path, monkeypatch):
    # /dev/full: every write fails with ENOSPC, as on a full disk.  Before: a truncated
    # CSV that looked complete.  Now: ComputationError, old file intact, no temp file.
    p = tmp_path / "h.csv"
    p.write_text("t [s]\n1\n")
    real = os.fdopen

    def to_dev_full(fd, mode="r", **kw):
        os.close(fd)
        return real(os.open("/dev/full", os.O_WRONLY), mode, **kw)
    monkeypatch.setattr(os, "fdopen", to_dev_full)
    with pytest.raises(ComputationError, match="No space left"):
        with _io.atomic_write(p, newline="") as fh:
            fh.write("x" * 100_000)
    assert p.read_text() == "t [s]\n1\n" and _no_temp_files(tmp_path) == []


def test_gains_file_stays_valid_when_the_write_fails(tmp_path, monkeypatch):
    # Before: a full disk replaced a valid gains file with invalid (truncated) TOML.
    p = write_gains(tmp_path / "gains.toml", GAINS, comment="first")
    before = p.read_text()

    def enospc(fd):
        raise OSError(errno.ENOSPC, "No space left on device")
    monkeypatch.setattr(os, "fsync", enospc)
    with pytest.raises(ComputationError, match="No space left"):
        write_gains(p, AugmentationGains(2.0, 0.1, 1e5, 1e3, 0.0))
    monkeypatch.undo()
    assert p.read_text() == before and read_gains(p) == GAINS
    assert _no_temp_files(tmp_path) == []


def test_gains_file_refuses_to_overwrite_another_kind_of_file(tmp_path):
    other = tmp_path / "notes.toml"
    other.write_text("important = 'not gains'\n")
    with pytest.raises(ValueError, match="refusing to overwrite"):
        write_gains(other, GAINS)
    assert other.read_text() == "important = 'not gains'\n"
    write_gains(other, GAINS, force=True)
    assert read_gains(other) == GAINS
    # a gains file is replaced without --force (same kind of output)
    write_gains(other, AugmentationGains(1.0, 0.0, 3e5, 4e3, 0.0))


def test_net_cache_save_leaves_no_temp_file(tmp_path, monkeypatch):
    from rotornet_ctrl.net import table as nt

    t = nt.coned_table(use_disk_cache=False)

    def fail(*a, **k):
        raise OSError(errno.ENOSPC, "No space left on device")
    monkeypatch.setattr(nt.np, "savez", fail)
    assert nt._save(tmp_path / "c" / "t.npz", "key", t) is False
    assert list((tmp_path / "c").iterdir()) == []


# --------------------------------------------------------------------- reading files

@pytest.mark.parametrize("make, expected", [
    (lambda d: d, "is a folder"),
    (lambda d: _touch(d / "empty.toml", b""), "is empty"),
    (lambda d: _touch(d / "latin1.toml", b"[augmentation]\n# \xe9\n"), "not UTF-8"),
    (lambda d: d / "missing.toml", "does not exist"),
])
def test_unreadable_gains_files_are_one_line_errors(tmp_path, capsys, make, expected):
    # Before: IsADirectoryError / an empty file / UnicodeDecodeError tracebacks.
    path = make(tmp_path)
    with pytest.raises(ValueError, match=expected):
        read_gains(path)
    code, out, err = _cli(capsys, "stability", "default", "--gains", path)
    assert code == 2 and expected in err and out == ""


def _touch(p, data):
    p.write_bytes(data)
    return p


def test_permission_denied_reading_a_case(tmp_path, monkeypatch, capsys):
    # chmod 000 does not stop root: the PermissionError is raised by a patched open()
    p = _write(tmp_path, FIG17)

    def denied(*a, **k):
        raise PermissionError(errno.EACCES, "Permission denied")
    monkeypatch.setattr(_io, "open", denied, raising=False)
    code, out, err = _cli(capsys, "simulate", p)
    assert code == 2 and "permission denied" in err


def test_malformed_schedule_is_refused_not_ignored(tmp_path):
    # Before: read_gains ignored a [schedule] table entirely, and a non-array "points"
    # raised TypeError.
    base = write_gains(tmp_path / "g.toml", GAINS).read_text()
    rest = ('gain = [1.0, 1.0]\nphase_deg = [0.0, 0.0]\nks_N_m_per_rad = [1.0, 1.0]\n'
            'cs_N_m_s_per_rad = [1.0, 1.0]\n')
    cases = [('[schedule]\nvariable = "speed_m_s"\npoints = 3\n' + rest, "points"),
             ("schedule = 5\n", "table"),
             ('[schedule]\nvariable = "speed_m_s"\npoints = [0.0, "a"]\n' + rest, r"points\[1\]"),
             ('[schedule]\nvariable = ""\npoints = [0.0, 1.0]\n' + rest, "variable"),
             ('[schedule]\nvariable = "speed_m_s"\npoints = [1.0, 0.0]\n' + rest, "increase")]
    for bad, msg in cases:
        p = tmp_path / "bad.toml"
        p.write_text(bad + base if bad.startswith("schedule =") else base + bad)
        with pytest.raises(ValueError, match=msg):
            read_gains(p)


# --------------------------------------------------------------------- output paths

def test_out_that_is_an_existing_file_is_refused_before_the_run(tmp_path, capsys, monkeypatch):
    # Before: FileExistsError traceback from mkdir, after the run.
    f = tmp_path / "results"
    f.write_text("keep me\n")
    _forbid_simulation(monkeypatch)
    code, out, err = _cli(capsys, "simulate", "cr247-fig17", "--out", f)
    assert code == 2 and "is an existing file" in err and out == ""
    assert f.read_text() == "keep me\n"


@pytest.mark.parametrize("out, expected", [
    ("", "is empty"),
    ("{tmp}/no/such/parent", "does not exist"),
])
def test_bad_out_paths_are_refused_before_the_run(tmp_path, capsys, monkeypatch, out, expected):
    _forbid_simulation(monkeypatch)
    code, _, err = _cli(capsys, "simulate", "cr247-fig17", "--out", out.format(tmp=tmp_path))
    assert code == 2 and expected in err
    code, _, err = _cli(capsys, "report", "--out", out.format(tmp=tmp_path), "--only", "net")
    assert code == 2 and expected in err


def test_out_will_not_overwrite_a_file_of_another_kind(tmp_path, capsys):
    (tmp_path / "cr247-table1_constant-cd.json").write_text("not json\n")
    code, _, err = _cli(capsys, "simulate", "cr247-table1", "--out", tmp_path, "--quiet")
    assert code == 2 and "--force" in err
    code, _, _ = _cli(capsys, "simulate", "cr247-table1", "--out", tmp_path, "--quiet",
                      "--force")
    assert code == 0
    summary = json.loads((tmp_path / "cr247-table1_constant-cd.json").read_text())
    assert summary["case"] == "cr247-table1"
    # the outputs of an earlier run are replaced without --force
    code, _, _ = _cli(capsys, "simulate", "cr247-table1", "--out", tmp_path, "--quiet")
    assert code == 0 and _no_temp_files(tmp_path) == []


@pytest.mark.parametrize("name", ["../../x", "/tmp/abs-x", "..", "a/../../b"])
def test_case_names_cannot_escape_the_output_folder(tmp_path, capsys, name):
    # Before: name = "../../x" wrote x_constant-cd.csv two folders above --out.
    text = FIG17.replace('name = "cr247-fig17"', f"name = {json.dumps(name)}").replace(
        'kind = "constant-margin"', 'kind = "constant-cd"')
    case = _write(tmp_path, text)
    out = tmp_path / "a" / "b" / "out"
    out.mkdir(parents=True)
    code, _, _ = _cli(capsys, "simulate", case, "--out", out, "--quiet")
    assert code == 0
    written = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*.csv"))
    assert len(written) == 1 and written[0].parent == Path("a/b/out"), written


def test_safe_name_and_inside(tmp_path):
    for text in ["../../x", "/etc/passwd", "..", ".", "a\\b", "x\x00y", "日本", "a" * 500]:
        s = _io.safe_name(text)
        assert "/" not in s and "\\" not in s and s not in (".", "..") and s
        assert not s.startswith(".") and len(s) <= 100
        assert _io.inside(tmp_path, s).parent == tmp_path
    with pytest.raises(ValueError, match="leaves the output folder"):
        _io.inside(tmp_path, "../x")


def _unshare_ok():
    if not sys.platform.startswith("linux") or shutil.which("unshare") is None:
        return False
    r = subprocess.run(["unshare", "-m", "sh", "-c", "mount -t tmpfs -o size=64k tmpfs /mnt"],
                       capture_output=True)
    return r.returncode == 0


needs_mounts = pytest.mark.skipif(not _unshare_ok(),
                                  reason="needs a private mount namespace (root, unshare -m)")


def _in_namespace(tmp_path, mount_opts, script):
    """Run a shell script with a tmpfs mounted (mount_opts) at tmp_path/mnt, privately."""
    mnt = tmp_path / "mnt"
    mnt.mkdir()
    env = dict(os.environ, PYTHONPATH=str(ROOT), MPLBACKEND="Agg")
    cmd = f"mount -t tmpfs -o {mount_opts} tmpfs {mnt} && cd {ROOT} && {script}"
    return subprocess.run(["unshare", "-m", "sh", "-c", cmd], capture_output=True, text=True,
                          env=env, timeout=300), mnt


@needs_mounts
def test_read_only_file_system_is_refused_before_the_run(tmp_path):
    # Before: OSError (EROFS) traceback after the run.  As root, only a real read-only
    # mount stops the write.
    r, _ = _in_namespace(tmp_path, "ro,size=64k", f"{sys.executable} -m rotornet_ctrl.cli "
                         f"simulate cr247-table1 --out {tmp_path}/mnt/x --quiet")
    assert r.returncode == 2, r.stderr
    assert "read-only file system" in r.stderr and "Traceback" not in r.stderr
    assert r.stdout == ""


@needs_mounts
def test_full_file_system_leaves_no_partial_files(tmp_path):
    # A 16 kB tmpfs: the history CSV (about 60 kB) does not fit.  Before: a truncated CSV
    # that looked complete; now exit 1, one line, nothing half-written in the folder.
    script = (f"{sys.executable} -m rotornet_ctrl.cli simulate cr247-table1 "
              f"--out {tmp_path}/mnt --quiet; echo rc=$?; ls -A {tmp_path}/mnt")
    r, _ = _in_namespace(tmp_path, "size=16k", script)
    lines = r.stdout.strip().splitlines()
    assert "rc=1" in lines, r.stdout + r.stderr
    assert lines[-1] == "rc=1", "files left behind: " + " ".join(lines[lines.index("rc=1") + 1:])
    assert "No space left" in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


@needs_mounts
def test_gains_file_on_a_full_file_system_stays_valid(tmp_path):
    # The atomicity test on a real full device: the old gains file is still read back.
    script = textwrap.dedent(f"""\
        {sys.executable} - <<'EOF'
        import math
        from rotornet_ctrl.augmentation.gains_file import read_gains, write_gains
        from rotornet_ctrl.augmentation.loop import AugmentationGains
        from rotornet_ctrl.errors import ComputationError
        g = AugmentationGains(1.25, math.radians(92.5), 3.0e5, 4.0e3, 0.0)
        p = write_gains("{tmp_path}/mnt/g.toml", g)
        try:
            with open("{tmp_path}/mnt/filler", "wb") as f:
                f.write(b"x" * 200000)
        except OSError:
            pass
        try:
            write_gains(p, g, comment="c" * 50000)
        except ComputationError as exc:
            print("refused:", exc)
        assert read_gains(p) == g
        import os
        print(sorted(os.listdir("{tmp_path}/mnt")))
        EOF""")
    r, _ = _in_namespace(tmp_path, "size=16k", script)
    assert r.returncode == 0, r.stderr
    assert "refused:" in r.stdout and "No space left" in r.stdout
    assert "['filler', 'g.toml']" in r.stdout


# --------------------------------------------------------------------- report folders

class _Fake:
    """A stand-in report section that writes small files (and can be interrupted)."""

    def __init__(self, name, order, files, fail=False):
        self.name, self.title, self.order = name, f"Section {name}", order
        self.files, self.fail = files, fail

    def build(self, outdir, quick):
        from rotornet_ctrl.report import Artifact

        arts = []
        for i, f in enumerate(self.files):
            p = Path(outdir) / f
            p.write_text(f"{self.name} {'quick' if quick else 'full'}\n")
            arts.append(Artifact(p, f"Fig {self.order}{i}", f"{f} of {self.name}"))
            if self.fail and i == 0:
                raise KeyboardInterrupt  # Ctrl-C in the middle of a section
        return arts


def _use_sections(monkeypatch, secs):
    import rotornet_ctrl.report as rep

    monkeypatch.setattr(rep, "sections", lambda: sorted(secs, key=lambda s: s.order))


def _snapshot(folder):
    return {str(p.relative_to(folder)): p.read_bytes() for p in Path(folder).rglob("*")
            if p.is_file()}


def _index(folder):
    return [line for line in (Path(folder) / "README.md").read_text().splitlines()
            if line.startswith("| [")]


def test_interrupted_report_leaves_the_previous_one(tmp_path, monkeypatch):
    # Before: an interrupted run left no README (and half the files of the new run).
    from rotornet_ctrl.report import build_report

    out = tmp_path / "reports"
    secs = [_Fake("a", 1, ["a1.csv", "a2.csv"]), _Fake("b", 2, ["b1.csv"])]
    _use_sections(monkeypatch, secs)
    build_report(out)
    before = _snapshot(out)
    assert len(_index(out)) == 3
    _use_sections(monkeypatch, [secs[0], _Fake("b", 2, ["b1.csv", "b2.csv"], fail=True)])
    with pytest.raises(KeyboardInterrupt):
        build_report(out, quick=True)
    assert _snapshot(out) == before
    assert [p.name for p in out.iterdir() if p.name.startswith(".staging-")] == []
    # into a new folder: nothing is left that claims to be a report
    with pytest.raises(KeyboardInterrupt):
        build_report(tmp_path / "new")
    assert not (tmp_path / "new").exists()


def test_a_killed_runs_staging_folder_is_swept(tmp_path, monkeypatch):
    from rotornet_ctrl.report import build_report

    out = tmp_path / "reports"
    _use_sections(monkeypatch, [_Fake("a", 1, ["a1.csv"])])
    build_report(out)
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True).stdout.strip()
    (out / f".staging-{dead}-abc").mkdir()
    (out / f".staging-{dead}-abc" / "half.csv").write_text("x")
    live = out / f".staging-{os.getpid()}-xyz"  # a run still going: left alone
    live.mkdir()
    build_report(out)
    assert not (out / f".staging-{dead}-abc").exists() and live.exists()


def test_interrupt_through_the_cli_exits_130_and_keeps_the_folder(tmp_path, monkeypatch,
                                                                    capsys):
    from rotornet_ctrl.report import build_report

    out = tmp_path / "reports"
    _use_sections(monkeypatch, [_Fake("a", 1, ["a1.csv"])])
    build_report(out)
    before = _snapshot(out)
    _use_sections(monkeypatch, [_Fake("a", 1, ["a1.csv"], fail=True)])
    code, _, err = _cli(capsys, "report", "--out", out, "--quiet")
    assert code == 130 and _snapshot(out) == before


def test_only_keeps_the_other_sections_in_the_index(tmp_path, monkeypatch):
    # Before: --only rewrote the README from the sections built this time (110 -> 20).
    from rotornet_ctrl.report import build_report

    out = tmp_path / "reports"
    _use_sections(monkeypatch, [_Fake("a", 1, ["a1.csv", "a2.csv"]), _Fake("b", 2, ["b1.csv"]),
                                _Fake("c", 3, ["c1.csv"])])
    build_report(out)
    assert len(_index(out)) == 4
    # b now writes a different file: its old one goes, a's and c's stay (files and index)
    _use_sections(monkeypatch, [_Fake("a", 1, ["a1.csv", "a2.csv"]), _Fake("b", 2, ["b9.csv"]),
                                _Fake("c", 3, ["c1.csv"])])
    arts = build_report(out, only=["b"])
    assert [a.path.name for a in arts] == ["b9.csv"] and arts[0].path.parent == out
    idx = _index(out)
    assert len(idx) == 4 and any("b9.csv" in r for r in idx)
    assert not (out / "b1.csv").exists() and (out / "a1.csv").exists()
    titles = [ln for ln in (out / "README.md").read_text().splitlines() if ln.startswith("## ")]
    assert titles == ["## Section a", "## Section b", "## Section c"]


def test_full_report_over_a_quick_one_does_not_mix(tmp_path, monkeypatch):
    # Before: a full run over a quick one kept the quick run's extra files.
    from rotornet_ctrl.report import build_report

    out = tmp_path / "reports"
    _use_sections(monkeypatch, [_Fake("a", 1, ["a1.csv", "a_quick_only.csv"]),
                                _Fake("b", 2, ["b1.csv"])])
    build_report(out, quick=True)
    assert "--quick" in (out / "README.md").read_text()
    _use_sections(monkeypatch, [_Fake("a", 1, ["a1.csv"]), _Fake("b", 2, ["b1.csv"])])
    build_report(out)
    assert sorted(p.name for p in out.iterdir() if not p.name.startswith(".")) == \
        ["README.md", "a1.csv", "b1.csv"]
    assert (out / "a1.csv").read_text() == "a full\n"
    assert "quick" not in (out / "README.md").read_text()
    # --only in another mode: the README says which section is which
    build_report(out, quick=True, only=["b"])
    text = (out / "README.md").read_text()
    assert "Built with `--quick`" in text and "Built in full." in text


def test_report_refuses_a_foreign_folder(tmp_path, monkeypatch, capsys):
    _use_sections(monkeypatch, [_Fake("a", 1, ["a1.csv"])])
    (tmp_path / "thesis.tex").write_text("mine\n")
    code, _, err = _cli(capsys, "report", "--out", tmp_path, "--quiet")
    assert code == 2 and "--force" in err and not (tmp_path / "README.md").exists()
    code, _, _ = _cli(capsys, "report", "--out", tmp_path, "--quiet", "--force")
    assert code == 0 and (tmp_path / "thesis.tex").read_text() == "mine\n"


def test_only_over_a_report_without_manifest_keeps_its_index(tmp_path):
    # A folder written before the manifest existed: its README index is read back.
    from rotornet_ctrl.report import MANIFEST, build_report, sections

    out = tmp_path / "reports"
    build_report(out, quick=True, only=["thermal", "net"])
    n = len(_index(out))
    (out / MANIFEST).unlink()
    build_report(out, quick=True, only=["thermal"])
    assert len(_index(out)) == n
    net = next(s for s in sections() if s.name == "net")
    assert f"## {net.title}" in (out / "README.md").read_text()


# --------------------------------------------------------------------- ignored inputs

@pytest.mark.parametrize("key, line", [
    ("lift_to_drag", "lift_to_drag = 0.3"),
    ("drag_coefficient", "drag_coefficient = 1.5"),
    ("hub_stress", 'hub_stress = "100 ksi"'),
    ("initial_spin_rate", 'initial_spin_rate = "100 rpm"'),
    ("friction", "friction = false"),
    ("trajectory", 'trajectory = "held"'),
])
def test_program_keys_of_another_program_are_refused(tmp_path, key, line):
    # Issue 9: lift_to_drag in a constant-margin case was accepted and ignored.
    text = FIG17.replace('kind = "constant-margin"', f'kind = "constant-margin"\n{line}')
    with pytest.raises(ValueError, match=rf"program\.{key}: not used by program "
                                         "'constant-margin'"):
        load_case(_write(tmp_path, text))


def test_held_spin_decay_refuses_an_initial_spin_rate(tmp_path, capsys):
    text = FIG19.replace('kind = "spin-decay"', 'kind = "spin-decay"\ninitial_spin_rate = 90')
    with pytest.raises(ValueError, match="program.initial_spin_rate: not used with trajectory"):
        load_case(_write(tmp_path, text))


@pytest.mark.parametrize("argv, expected", [
    (["cr247-fig17", "--hold-trajectory"], "--hold-trajectory: only the spin-decay"),
    (["cr247-fig19", "--program", "constant-cd", "--coupled"], "--coupled: only the spin-decay"),
])
def test_trajectory_options_that_change_nothing_are_refused(capsys, monkeypatch, argv,
                                                            expected):
    _forbid_simulation(monkeypatch)
    code, out, err = _cli(capsys, "simulate", *argv)
    assert code == 2 and expected in err and out == ""


# ------------------------------------------------------------ physically impossible

def test_spin_decay_at_a_million_rpm_fails_at_entry(tmp_path, capsys):
    # Before: "end speed reached" with a margin of safety of -0.99999 all the way down.
    text = FIG19.replace('kind = "spin-decay"', 'kind = "spin-decay"\n'
                         'initial_spin_rate = "1e6 rpm"').replace('trajectory = "held"',
                                                                  'trajectory = "coupled"')
    res = simulate(load_case(_write(tmp_path, text)))
    assert res.termination_kind == "hub-stress-ultimate" and "at entry" in res.termination
    assert res.margin[0] < -0.99 and res.t[-1] == 0.0
    code, _, err = _cli(capsys, "simulate", tmp_path / "case.toml", "--fail-on-event", "--json")
    assert code == 3 and "hub stress reached the ultimate strength" in err


def test_hub_stress_event_applies_to_the_held_spin_decay():
    # The held (Fig 19) run integrates eq (20) outside the stepper: it stops where the hub
    # stress reaches the ultimate strength too.  Started at 1.5 times the constant-margin
    # spin rate (M.S. = 1: 2.25 times the working stress, above the ultimate at the start).
    from rotornet_ctrl.entry.runner import spin_decay_along

    case = load_case("cr247-fig19")
    cm = simulate(case, "constant-margin")
    res = spin_decay_along(case, cm, omega_start=1.5 * cm.max_temperature.omega)
    assert res.termination_kind == "hub-stress-ultimate" and res.t[-1] < cm.t[-1]
    assert res.hub_stress[-1] >= res.ultimate_strength[-1]
    assert (res.hub_stress[:-1] < res.ultimate_strength[:-1]).all()


@pytest.mark.parametrize("edit, key, expected", [
    (('velocity = "26000 ft/s"', 'velocity = "1e6 ft/s"'), "entry.velocity", "Sun"),
    (('weight = "60 lb"', 'weight = "1995.36 lb"'), "rotor.weight", "times the payload"),
    (('kind = "constant-margin"', 'kind = "constant-margin"\nmax_coning = "89.9 deg"'),
     "program.max_coning", "never act"),
])
def test_physically_impossible_cases_are_refused(tmp_path, edit, key, expected):
    text = FIG17.replace(*edit)
    assert text != FIG17
    with pytest.raises(ValueError, match=rf"{key}: .*{expected}"):
        load_case(_write(tmp_path, text))


def test_entry_speed_bound_is_the_sun_bound_maximum():
    # Independent check of the bound: 72.8 km/s at Earth for circular orbits is the
    # textbook meteor maximum (42.1 + 29.8 km/s heliocentric, plus Earth's escape speed);
    # the perihelion values make the bound a little higher, never lower.
    from rotornet_ctrl.entry.case import max_entry_speed
    from rotornet_ctrl.entry.dynamics import EARTH, MARS

    v_circ = math.hypot(math.sqrt(2 * 1.32712440018e20 / 149.598e9)
                        + math.sqrt(1.32712440018e20 / 149.598e9), 11.18e3)
    assert v_circ == pytest.approx(72.8e3, rel=2e-3)
    assert v_circ < max_entry_speed("earth", EARTH) < 1.02 * v_circ
    # the report's fastest case (46,000 ft/s, Figs 20-21) is well inside
    assert 46000 * 0.3048 < max_entry_speed("mars", MARS) < max_entry_speed("earth", EARTH)


# ------------------------------------------------------------------ exit 3 on events

def test_fail_on_event_exits_3_and_keeps_the_json(capsys):
    # Issue 9: a run that ends on a failure event exited 0.  With --fail-on-event it exits
    # 3 after the same output; without the flag nothing changes.
    code0, out0, _ = _cli(capsys, "simulate", "cr247-fig19", "--coupled", "--json", "--quiet")
    code3, out3, err3 = _cli(capsys, "simulate", "cr247-fig19", "--coupled", "--json",
                             "--quiet", "--fail-on-event")
    assert code0 == 0 and code3 == 3 and out0 == out3
    assert json.loads(out3)["termination_kind"] == "shock-detachment"
    assert "shock-detachment limit" in err3
    # the held Fig 19 run continues past the limit (as the report draws it) but is flagged
    code, _, err = _cli(capsys, "simulate", "cr247-fig19", "--fail-on-event", "--quiet")
    assert code == 3 and "passed the shock-detachment limit" in err
    # a run that ends where it should: exit 0
    code, _, _ = _cli(capsys, "simulate", "cr247-table1", "--fail-on-event", "--quiet")
    assert code == 0


# ------------------------------------------------------- sizing: impossible designs

_SIZE = ["size", "--weight", "10000", "--load-factor", "10", "--temperature", "1600",
         "--material", "silica", "--safety-factor", "5"]


@pytest.mark.parametrize("extra, code, expected", [
    # Before: a glide coned to 90 deg sized "normally" (W_R/W_P = 1.7 %).
    # (90 deg itself is now refused by the option's own range (0, 90) deg)
    (["--velocity", "36000", "--program", "glide", "--coning-angle", "89"], 2,
     "shock-detachment limit"),
    (["--velocity", "36000", "--coning-angle", "34"], 2, "shock-detachment limit"),
    # Before: 1e6 ft/s (305 km/s) sized, with a rotor 1.5 times its payload.
    (["--velocity", "1e6"], 2, "above any Earth entry"),
    # Before: a 1000 g entry gave a rotor 8.3 times its payload, printed as a design.
    (["--velocity", "36000", "--load-factor", "1000"], 1, "times its payload"),
])
def test_size_refuses_impossible_designs(capsys, extra, code, expected):
    got, out, err = _cli(capsys, *_SIZE[:3], *_SIZE[5:], *extra,
                         *([] if "--load-factor" in extra else _SIZE[3:5]))
    assert got == code and expected in err and out == ""


def test_idealized_refuses_an_entry_faster_than_any(capsys):
    code, out, err = _cli(capsys, "idealized", "--weight", "2000", "--area", "2000", "--cd",
                          "1.75", "--velocity", "1e6", "--angle", "5", "--scale-height", "23000")
    assert code == 2 and "above any Earth entry" in err and out == ""


def test_size_flags_a_rotor_heavier_than_its_payload_in_the_library():
    # the closed form is still evaluated (its scaling is algebra), and says it left the model
    from rotornet_ctrl import sizing as sz
    from rotornet_ctrl import units as u

    ok = sz.size_rotor(10000 * u.LBF, 36000 * u.FT, 10.0, (1600 + 459.67) / 1.8, "silica", 5.0)
    assert ok.outside_model is None and ok.weight_fraction < 0.1
    big = sz.size_rotor(10000 * u.LBF, 36000 * u.FT, 1000.0, (1600 + 459.67) / 1.8, "silica",
                        5.0)
    # W_R/W_P ~ N^(4/3) (eq 41): 100 times the load factor, 464 times the fraction
    assert big.weight_fraction == pytest.approx(ok.weight_fraction * 100 ** (4 / 3), rel=1e-9)
    assert "times its payload" in big.outside_model
