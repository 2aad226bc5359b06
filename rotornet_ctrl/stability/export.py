"""CSV and JSON files of the Fig 37 divergence boundary (CR-247 Section IX).

The library side of ``rotornet boundary --out`` and of the report's stability
section: both call these writers (and :func:`rotornet_ctrl.plots.stability.
write_divergence_boundary_files` for the PNG beside them), so the files do not
depend on the command line.  No matplotlib here.
"""

import csv
from pathlib import Path

from rotornet_ctrl._io import atomic_write
from rotornet_ctrl._json import dumps

__all__ = ["write_boundary_csv", "write_boundary_json"]


def write_boundary_csv(res, path):
    """Write a divergence boundary as CSV, one row per point.

    Parameters
    ----------
    res : rotornet_ctrl.stability.fig37.DivergenceBoundaries
        The Fig 37 family.
    path : str or pathlib.Path
        File to write.

    Returns
    -------
    pathlib.Path
        The file written.  Columns ``hub_radius_over_R`` (b/R), ``kind``
        (``8-dof`` the model's boundary, ``static-estimate`` the model-stiffness
        estimate, ``half-b-cot-beta`` the closed form), ``coning_deg`` (deg),
        ``cg_height_over_R`` (h/R, unstable above).
    """
    path = Path(path)
    with atomic_write(path, newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["hub_radius_over_R", "kind", "coning_deg", "cg_height_over_R"])
        for c in res.curves:
            for kind, xs, ys in (
                    ("8-dof", c.coning_deg, c.cg_height_over_R),
                    ("static-estimate", c.static_coning_deg, c.static_cg_height_over_R),
                    ("half-b-cot-beta", c.formula_coning_deg, c.formula_cg_height_over_R)):
                for a, h in zip(xs, ys, strict=False):
                    w.writerow([c.hub_radius_over_R, kind, f"{a:.6g}", f"{h:.6g}"])
    return path


def write_boundary_json(res, path):
    """Write a divergence boundary as JSON (``res.as_dict()``, the ``rotornet boundary`` keys).

    Parameters
    ----------
    res : rotornet_ctrl.stability.fig37.DivergenceBoundaries
        The Fig 37 family.
    path : str or pathlib.Path
        File to write.

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    ValueError
        If the result holds a non-finite number.
    """
    path = Path(path)
    text = dumps(res.as_dict())
    with atomic_write(path) as fh:
        fh.write(text)
    return path
