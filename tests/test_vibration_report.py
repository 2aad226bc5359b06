"""The net-vibration report section (Figs 33-36, eq 62) builds its files in quick mode."""

import json

from rotornet_ctrl.report import sec_vibration


def test_section_builds_quick(tmp_path):
    arts = sec_vibration.build(tmp_path, quick=True)
    names = {a.path.name for a in arts}
    for stem in ("fig33_out_of_plane_mode", "fig34_in_plane_mode", "fig35_coned_flapping_mode",
                 "fig36_coned_tangential_mode", "eq62_first_mode_vs_hub_radius"):
        assert f"{stem}.png" in names and f"{stem}.csv" in names
    for a in arts:
        assert a.path.exists() and a.path.stat().st_size > 0
    data = json.loads((tmp_path / "vibration_modes.json").read_text())
    # Fig 35: the coned net's first flapping mode is below 1/rev
    flap = [m["frequency_per_rev"] for m in data["coned_standard_30deg"]["modes"]
            if m["kind"] == "flapping"]
    assert min(flap) < 1.0
    # the hub radius that gives 1.26/rev lies beyond the report's hub sizes
    assert data["fig33_caption_1_26_per_rev"]["hub_radius_over_R_standard"] > 0.15
    assert sec_vibration.ORDER == 60
