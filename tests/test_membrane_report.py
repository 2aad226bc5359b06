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
    # the unaugmented vehicle's nutation along cr247-fig17: decays with an undamped net
    # (the Newtonian damping alone), grows with the flight model's structural damping
    # (dissipation on the spinning net: the dual-spin energy sink), more with more
    from rotornet_ctrl.dynamics.membrane import DEFAULT_STRUCTURAL_DAMPING

    assert "membrane_nutation_structural_damping.csv" in names
    nut = list(csv.DictReader(open(tmp_path / "membrane_nutation_structural_damping.csv")))
    by_t = {}
    for r in nut:
        by_t.setdefault(r["t_s"], []).append((float(r["structural_damping_zeta_s"]),
                                              float(r["nutation_growth_per_s"])))
    assert len(by_t) == 3
    for pts in by_t.values():
        pts.sort()
        z, g = zip(*pts)
        assert z[0] == 0.0 and g[0] < 0
        assert z[-1] == DEFAULT_STRUCTURAL_DAMPING and g[-1] > 0
        assert all(b > a for a, b in zip(g, g[1:]))
    # the Mars probe along its entry: the payload spins (C_P > 0), and each verdict is
    # its roots' (stable exactly when the largest growth is negative)
    mars = list(csv.DictReader(open(tmp_path / "membrane_mars_spinning_payload.csv")))
    assert len(mars) == 3
    for r in mars:
        assert float(r["payload_spin_inertia_kg_m2"]) > 0
        for k in ("spinning", "spinning_undamped_mount", "despun"):
            assert (r[f"stable_{k}"] == "True") == (float(r[f"max_growth_per_s_{k}"]) < 0)
