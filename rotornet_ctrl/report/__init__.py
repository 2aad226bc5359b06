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
"""

import csv
import dataclasses
import importlib
import pkgutil
import time
from pathlib import Path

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
    with open(path, "w", newline="") as fh:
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
    with matplotlib.rc_context({"svg.hashsalt": "rotornet_ctrl"}):
        fig.savefig(path, dpi=dpi, metadata=FIGURE_METADATA.get(fmt))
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


def build_report(outdir, quick=False, only=None, log=None):
    """Build every section into ``outdir`` and write ``outdir/README.md``.

    Parameters
    ----------
    outdir : str or pathlib.Path
        Output folder (created if missing).
    quick : bool, optional
        Coarser grids, for a fast smoke run.
    only : list of str, optional
        Section names to build (default: all).
    log : callable, optional
        Called with a progress line per section.

    Returns
    -------
    list of Artifact
        Everything written.
    """
    import matplotlib

    matplotlib.use("Agg")
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    secs = sections()
    if only:
        known = {s.name for s in secs}
        unknown = sorted(set(only) - known)
        if unknown:
            raise ValueError(
                f"section = {unknown[0]!r} is not one of {', '.join(sorted(known))}"
            )
        secs = [s for s in secs if s.name in only]
    done = []
    for sec in secs:
        t0 = time.perf_counter()
        arts = list(sec.build(outdir, quick))
        done.append((sec, arts, time.perf_counter() - t0))
        if log:
            log(f"{sec.title}: {len(arts)} file(s) in {time.perf_counter() - t0:.1f} s")
    _write_page(outdir, done, quick)
    return [a for _, arts, _ in done for a in arts]


def _write_page(outdir, done, quick):
    lines = [
        "# rotornet_ctrl report: CR-247 regenerated",
        "",
        "Written by `rotornet report`" + (" --quick (coarse grids)" if quick else "") + ".",
        "Each file is listed beside the figure or table of NASA CR-247 (Kyser 1965) that it",
        "rebuilds. The report's figures are not in its text, so every figure here is",
        "recomputed from the models in `rotornet_ctrl`, not traced.",
        "",
    ]
    for sec, arts, _secs in done:
        lines += [f"## {sec.title}", "", "| file | rebuilds | what it shows |", "| --- | --- | --- |"]
        for a in arts:
            rel = Path(a.path).relative_to(outdir)
            lines.append(f"| [{rel}]({rel}) | {a.rebuilds or '-'} | {a.caption} |")
        lines.append("")
    (outdir / "README.md").write_text("\n".join(lines))
