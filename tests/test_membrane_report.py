"""The membrane/flutter report section builds its files in quick mode."""

import csv

from rotornet_ctrl.report import sec_membrane


def test_section_builds_quick(tmp_path):
    arts = sec_membrane.build(tmp_path, quick=True)
    names = {a.path.name for a in arts}
    for n in ("membrane_vs_rigid_boundary.csv", "membrane_vs_rigid_boundary.png",
              "net_flutter_map.csv", "net_flutter_margin_cr247-fig17.csv"):
        assert n in names
    for a in arts:
        assert a.path.exists() and a.path.stat().st_size > 0
    rows = list(csv.DictReader(open(tmp_path / "membrane_vs_rigid_boundary.csv")))
    # the analysed dynamic pressure of the membrane is about half the rigid cone's
    # (the rigid cone needs ~2x the loading at one hub angle, derivations/README.md)
    for r in rows:
        ratio = float(r["qbar_membrane_Pa"]) / float(r["qbar_rigid_Pa"])
        assert 0.4 < ratio < 0.6
