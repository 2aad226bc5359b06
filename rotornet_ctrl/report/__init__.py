"""``rotornet report``: regenerate the figures and tables of CR-247 into ``reports/``.

Each part of the package contributes a section module
``rotornet_ctrl/report/sec_<name>.py`` that defines::

    TITLE = "Net mechanics (Section III)"
    ORDER = 20                       # position in the report page
    def build(outdir, quick) -> list[Artifact]

``build`` writes its files into ``outdir`` (a :class:`pathlib.Path`) and returns
what it wrote; ``quick`` asks for coarser grids (for smoke tests).  The report
page ``reports/README.md`` lists every artifact beside the CR-247 figure or table
it rebuilds.  matplotlib is used with the Agg backend and every figure is closed.

The folder is consistent after any run or interrupt: the sections are built into a
staging folder inside the output folder and only moved into place when all of them
have been built; an interrupt or a failure removes the staging folder and leaves the
previous report as it was (a run killed outright leaves its staging folder, removed
by the next run).  A manifest (``.report-manifest.json``) records each
section's files, captions and mode (full or ``--quick``); a run with ``--only``
replaces those sections' entries (removing their files that the new build no longer
writes) and keeps the others, and ``README.md`` is always written from the whole
manifest, each section marked with the mode it was built in.
"""

import contextlib
import csv
import dataclasses
import importlib
import json
import os
import pkgutil
import re
import shutil
import signal
import tempfile
import threading
import time
from pathlib import Path

from rotornet_ctrl._io import atomic_write, check_output_dir, ensure_dir
from rotornet_ctrl._json import format_number

__all__ = ["Artifact", "Section", "sections", "build_report", "write_csv", "save_figure"]


@dataclasses.dataclass(frozen=True)
class Artifact:
    """One file written by a report section.

    Attributes
    ----------
    path : pathlib.Path
        File written (inside the output folder).
    rebuilds : str
        What of CR-247 it rebuilds, e.g. ``"Fig 11"``, ``"Table 1"``; ``""`` for
        figures that are ours alone.
    caption : str
        One line describing it (and how it differs from the report, if it does).
    """

    path: Path
    rebuilds: str
    caption: str


def write_csv(path, header, rows):
    """Write ``rows`` under ``header`` to ``path`` (floats to 10 significant digits).

    Floats, numpy floats included, are written to 10 significant digits (the
    package's one number-formatting policy, :mod:`rotornet_ctrl._json`), so a
    rerun that differs in the last bits writes the same file.

    Returns
    -------
    pathlib.Path or str
        ``path``, for chaining into an :class:`Artifact`.
    """
    with atomic_write(path, newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for r in rows:
            w.writerow([format_number(x) for x in r])
    return path


#: Metadata written into every figure file: no software version or date, so that a
#: rebuilt report is byte-identical where its numbers are (PNG "Software" key, SVG
#: "Date"; matplotlib writes no creation date into PNGs).
FIGURE_METADATA = {"png": {"Software": None}, "svg": {"Date": None}, "pdf": {"CreationDate": None}}


def save_figure(fig, path, dpi=110):
    """Lay out, save and close a matplotlib figure; return ``path``.

    The file has no version or date metadata (:data:`FIGURE_METADATA`) and SVG
    ids are salted with a fixed string, so the file depends on the figure only.
    """
    import matplotlib
    import matplotlib.pyplot as plt

    fmt = Path(path).suffix.lstrip(".").lower() or "png"
    fig.tight_layout()
    try:
        with matplotlib.rc_context({"svg.hashsalt": "rotornet_ctrl"}), \
                atomic_write(path, binary=True) as fh:
            fig.savefig(fh, dpi=dpi, format=fmt, metadata=FIGURE_METADATA.get(fmt))
    finally:
        plt.close(fig)
    return path


@dataclasses.dataclass(frozen=True)
class Section:
    """A report section module found in ``rotornet_ctrl.report``."""

    name: str
    title: str
    order: int
    build: object


def sections():
    """Return the report sections, in report order."""
    import rotornet_ctrl.report as pkg

    found = []
    for info in pkgutil.iter_modules(pkg.__path__):
        if info.name.startswith("sec_"):
            mod = importlib.import_module(f"{pkg.__name__}.{info.name}")
            found.append(Section(info.name[4:], mod.TITLE, mod.ORDER, mod.build))
    return sorted(found, key=lambda s: (s.order, s.name))


MANIFEST = ".report-manifest.json"
_TITLE = "# rotornet_ctrl report: CR-247 regenerated"
_STAGING = ".staging-"


def build_report(outdir, quick=False, only=None, log=None, force=False):
    """Build sections into ``outdir`` and write ``outdir/README.md`` (consistent on interrupt).

    Parameters
    ----------
    outdir : str or pathlib.Path
        Output folder (its parent must exist; the folder is created if missing).
    quick : bool, optional
        Coarser grids, for a fast smoke run.
    only : list of str, optional
        Section names to build (default: all); the other sections' entries of an
        earlier run are kept in the index.
    log : callable, optional
        Called with a progress line per section.
    force : bool, optional
        Write into a non-empty folder that holds no rotornet report (refused otherwise).

    Returns
    -------
    list of Artifact
        Everything written (paths inside ``outdir``).

    Raises
    ------
    ValueError
        An unknown section, or an output folder that cannot be used (checked before
        any section is built).
    """
    import matplotlib

    matplotlib.use("Agg")
    outdir = check_output_dir(outdir)
    secs = sections()
    if only is not None:
        known = {s.name for s in secs}
        if not only:
            raise ValueError("--only needs at least one section name")
        unknown = sorted(set(only) - known)
        if unknown:
            raise ValueError(
                f"section = {unknown[0]!r} is not one of {', '.join(sorted(known))}"
            )
        secs = [s for s in secs if s.name in only]
    if outdir.is_dir() and not force and not _is_report_folder(outdir):
        raise ValueError(f"--out = {str(outdir)[:80]!r} is a non-empty folder that holds no "
                         "rotornet report (no README.md or manifest of one); refusing to write "
                         "into it (use --force)")
    created = not outdir.exists()
    ensure_dir(outdir)
    _sweep_stale_staging(outdir)
    staging = Path(tempfile.mkdtemp(prefix=f"{_STAGING}{os.getpid()}-", dir=outdir))
    committed = False
    try:
        done, seen = [], set()
        for sec in secs:
            t0 = time.perf_counter()
            arts = list(sec.build(staging, quick))
            # the section owns what appeared in the staging folder while it was built
            now = {str(p.relative_to(staging)) for p in staging.rglob("*") if p.is_file()}
            done.append((sec, arts, sorted(now - seen)))
            seen = now
            if log:
                log(f"{sec.title}: {len(arts)} file(s) in {time.perf_counter() - t0:.1f} s")
        with _no_interrupt():
            arts = _commit(outdir, staging, done, quick, full=only is None)
            committed = True
            return arts
    finally:
        shutil.rmtree(staging, ignore_errors=True)
        if created and not committed:
            with contextlib.suppress(OSError):
                outdir.rmdir()  # only if still empty


def _sweep_stale_staging(outdir):
    """Remove staging folders left by a run that was killed (its process is gone)."""
    for d in outdir.glob(f"{_STAGING}*"):
        try:
            pid = int(d.name[len(_STAGING):].split("-", 1)[0])
            os.kill(pid, 0)
        except ProcessLookupError:
            shutil.rmtree(d, ignore_errors=True)
        except (ValueError, OSError):
            pass  # not ours, or a live process (perhaps another user's run): leave it


def _is_report_folder(outdir):
    """An empty folder, or one that holds a report written by :func:`build_report`."""
    entries = [p for p in outdir.iterdir() if not p.name.startswith(_STAGING)]
    if not entries or (outdir / MANIFEST).is_file():
        return True
    readme = outdir / "README.md"
    try:
        return readme.is_file() and readme.read_text(errors="replace").startswith(_TITLE)
    except OSError:
        return False


@contextlib.contextmanager
def _no_interrupt():
    """Defer Ctrl-C while the staged files are moved into place (a few renames)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught = []
    old = signal.signal(signal.SIGINT, lambda *a: caught.append(a))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)
        if caught:
            raise KeyboardInterrupt


def _load_manifest(outdir):
    """Return {section name: entry} of the folder's report (empty if none)."""
    try:
        data = json.loads((outdir / MANIFEST).read_text())
        if isinstance(data, dict) and isinstance(data.get("sections"), dict):
            return data["sections"]
    except (OSError, ValueError):
        pass
    return _legacy_index(outdir)


_ROW = re.compile(r"^\| \[(?P<rel>[^\]]+)\]\([^)]*\) \| (?P<reb>.*?) \| (?P<cap>.*) \|$")


def _legacy_index(outdir):
    """Read the index of a README.md written before the manifest existed."""
    try:
        text = (outdir / "README.md").read_text(errors="replace")
    except OSError:
        return {}
    if not text.startswith(_TITLE):
        return {}
    by_title = {s.title: s for s in sections()}
    mode = "quick" if "--quick" in text.split("\n## ", 1)[0] else "full"
    out, cur = {}, None
    for line in text.splitlines():
        if line.startswith("## "):
            sec = by_title.get(line[3:].strip())
            cur = None if sec is None else out.setdefault(
                sec.name, {"title": sec.title, "order": sec.order, "mode": mode,
                           "artifacts": [], "files": []})
        elif cur is not None and (m := _ROW.match(line)):
            reb = m["reb"]
            cur["artifacts"].append([m["rel"], "" if reb == "-" else reb, m["cap"]])
            cur["files"].append(m["rel"])
    return out


def _commit(outdir, staging, done, quick, full):
    """Move the staged files into ``outdir``, merge the manifest, write README.md."""
    old = _load_manifest(outdir)
    new = {} if full else {k: v for k, v in old.items() if k in {s.name for s in sections()}}
    for sec, arts, files in done:
        new[sec.name] = {"title": sec.title, "order": sec.order,
                         "mode": "quick" if quick else "full",
                         "artifacts": [[str(Path(a.path).resolve().relative_to(
                             staging.resolve())), a.rebuilds, a.caption] for a in arts],
                         "files": files}
    # files of the rebuilt (or, in a full run, of every earlier) section no longer written
    keep = {f for e in new.values() for f in e["files"]}
    stale = {f for name, e in old.items() if full or name in new for f in e.get("files", [])}
    for sec, _, files in done:
        for rel in files:
            dest = outdir / rel
            dest.parent.mkdir(parents=True, exist_ok=True)
            os.replace(staging / rel, dest)
    for rel in sorted(stale - keep):
        p = outdir / rel
        if p.resolve().is_relative_to(outdir.resolve()) and p.is_file():
            p.unlink()
    order = sorted(new, key=lambda k: (new[k]["order"], k))
    manifest = {"sections": {k: new[k] for k in order}}
    with atomic_write(outdir / MANIFEST) as fh:
        fh.write(json.dumps(manifest, indent=1) + "\n")
    _write_page(outdir, [new[k] for k in order])
    return [Artifact(outdir / rel, reb, cap) for sec, _, _ in done
            for rel, reb, cap in new[sec.name]["artifacts"]]


def _write_page(outdir, entries):
    modes = {e["mode"] for e in entries}
    lines = [
        _TITLE,
        "",
        "Written by `rotornet report`" + (" --quick (coarse grids)" if modes == {"quick"} else "")
        + ("; sections built in different runs, each marked with its mode"
           if len(modes) > 1 else "") + ".",
        "Each file is listed beside the figure or table of NASA CR-247 (Kyser 1965) that it",
        "rebuilds. The report's figures are not in its text, so every figure here is",
        "recomputed from the models in `rotornet_ctrl`, not traced.",
        "",
    ]
    for e in entries:
        lines += [f"## {e['title']}", ""]
        if len(modes) > 1:
            lines += ["Built with `--quick` (coarse grids)." if e["mode"] == "quick"
                      else "Built in full.", ""]
        lines += ["| file | rebuilds | what it shows |", "| --- | --- | --- |"]
        for rel, reb, cap in e["artifacts"]:
            lines.append(f"| [{rel}]({rel}) | {reb or '-'} | {cap} |")
        lines.append("")
    with atomic_write(outdir / "README.md") as fh:
        fh.write("\n".join(lines))
