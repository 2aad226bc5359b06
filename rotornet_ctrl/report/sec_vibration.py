"""Report section: vibration modes of the spinning net (CR-247 Section IX, Figs 33-36, eq 62)."""

import math

from rotornet_ctrl._json import dumps
from rotornet_ctrl.report import Artifact, write_csv as _csv, save_figure as _save

TITLE = "Net vibration (Section IX, Figs 33-36, eq 62)"
ORDER = 60

def _hub():
    """Hub radius b/R of the mode-shape figures: the standard net's clamp ring (0.15)."""
    from rotornet_ctrl.net import STANDARD_NET

    return STANDARD_NET.hub_radius_over_R




def _mode_figure(modes, index, view):
    import matplotlib.pyplot as plt

    from rotornet_ctrl.plots import vibration as pv

    fig = plt.figure(figsize=(12, 4.8))
    ax1 = fig.add_subplot(1, 2, 1)
    ax2 = fig.add_subplot(1, 2, 2, projection="3d" if view == "3d" else None)
    pv.plot_mode_shape(modes, index, ax=ax1)
    pv.plot_mode_view(modes, index, ax=ax2, view=view, n_fibres=16,
                      scale=0.3 if view == "top" else 0.15)
    return fig


def _mode_rows(modes, index):
    U, V, W = modes.shapes[index]
    return [(float(r), float(z), bool(t), float(u), float(v), float(w))
            for r, z, t, u, v, w in zip(modes.r_over_R, modes.z_over_R, modes.on_tab, U, V, W,
                                        strict=True)]


def _modes_json(m):
    return {
        "net": m.net, "hub_radius_over_R": m.hub_radius_over_R, "coning_deg": m.coning_deg,
        "loading_B": m.loading, "harmonic": m.harmonic, "n_elements": m.n_elements,
        "modulus_over_stress": m.modulus_over_stress, "pressure_model": m.pressure_model,
        "modes": [{"frequency_per_rev": float(f), "kind": k, "direction": d,
                   "normal_fraction": float(nf)}
                  for f, k, d, nf in zip(m.frequencies_per_rev, m.kinds, m.directions,
                                         m.normal_fraction, strict=True)],
    }


def build(outdir, quick):
    """Write Figs 33-36, the eq (62) comparison and the coning sweep into ``outdir``."""
    import numpy as np

    from rotornet_ctrl.plots import vibration as pv
    from rotornet_ctrl.vibration import (
        coning_sweep,
        eq62_frequency_per_rev,
        hub_radius_for_frequency,
        hub_radius_sweep,
        isotensoid_out_of_plane_exact,
        net_modes,
    )

    from rotornet_ctrl.vibration import fig33_caption_comparison

    _B = _hub()
    ne = 16 if quick else 48
    arts = []
    header = ["r_over_R", "z_over_R", "on_tab", "U_radial", "V_tangential", "W_axial"]

    def add_mode(stem, rebuilds, caption, modes, index, view):
        png, csvp = outdir / f"{stem}.png", outdir / f"{stem}.csv"
        _save(_mode_figure(modes, index, view), png)
        _csv(csvp, header, _mode_rows(modes, index))
        arts.append(Artifact(png, rebuilds, caption))
        arts.append(Artifact(csvp, rebuilds, f"shape data of {png.name} (normalised amplitudes)"))

    flat = net_modes("standard", _B, n_modes=4, n_elements=ne)
    coned = net_modes("standard", _B, coning_deg=30.0, n_modes=8, n_elements=ne)
    coned_newt = net_modes("standard", _B, coning_deg=30.0, n_modes=8, n_elements=ne,
                           pressure_model="newtonian")
    b126_std = hub_radius_for_frequency(1.26, "standard", n_elements=ne,
                                        tol=1e-3 if quick else 1e-5)
    from scipy.optimize import brentq

    b126_iso = brentq(lambda b: isotensoid_out_of_plane_exact(b) - 1.26, 0.0, 0.9, xtol=1e-10)

    cmp126 = fig33_caption_comparison(_B, n_elements=ne, tol=1e-3 if quick else 1e-6)
    i = flat.index_of_first("out-of-plane")
    f33 = flat.frequencies_per_rev[i]
    add_mode("fig33_out_of_plane_mode", "Fig 33",
             f"First out-of-plane mode (n = 1) of the flat standard net, b/R = {_B:g}: "
             f"{f33:.4f} cycles/rev in the rotating frame (flat isotensoid, exact: "
             f"{cmp126['isotensoid']['out_of_plane_per_rev']:.4f}; eq 62: "
             f"{eq62_frequency_per_rev(_B):.4f}). The transcription's caption reads 1.26: this "
             f"mode does not depend on the fibre modulus and reaches 1.26 only at b/R = "
             f"{b126_std:.3f} (standard net) or {b126_iso:.3f} (isotensoid); in the nonrotating "
             f"frame it is at {abs(f33 - 1):.2f} and {f33 + 1:.2f}/rev",
             flat, i, "3d")
    i = flat.index_of_first("in-plane")
    add_mode("fig34_in_plane_mode", "Fig 34",
             f"First in-plane mode (n = 1) of the flat standard net, b/R = {_B:g}: "
             f"{flat.frequencies_per_rev[i]:.4f} cycles/rev ({flat.directions[i]} wave), top view; "
             "the shear concentrates near the hub where the fibres are nearly radial "
             f"(trellis freedom; E/s_ref = {flat.modulus_over_stress:g}; the flat isotensoid's: "
             f"{cmp126['isotensoid']['in_plane_per_rev']:.4f}). This mode scales with the fibre "
             f"modulus, which the report does not give: the caption's 1.26 would be it at "
             f"E/s_ref = {cmp126['standard']['modulus_over_stress_for_in_plane']:.0f} (standard) "
             f"or {cmp126['isotensoid']['modulus_over_stress_for_in_plane']:.0f} (isotensoid)",
             flat, i, "top")
    i = coned.index_of_first("flapping")
    f35 = coned.frequencies_per_rev[i]
    add_mode("fig35_coned_flapping_mode", "Fig 35",
             f"First flapping mode of the standard net (b/R = {_B:g}) coned to "
             f"{coned.coning_deg:.1f} deg at the hub (B = {coned.loading:.4f}): {f35:.4f} "
             f"cycles/rev ({coned.directions[i]} wave), "
             f"{'below 1/rev as the report says' if f35 < 1 else 'NOT below 1/rev (the report: below)'}; coupled "
             f"(normal share of kinetic energy {coned.normal_fraction[i]:.2f}); pressure a "
             f"fixed-magnitude follower preload (with the Newtonian cos^2 stiffness added: "
             f"{coned_newt.first_flapping_per_rev:.4f})",
             coned, i, "3d")
    i = coned.index_of_first("tangential")
    add_mode("fig36_coned_tangential_mode", "Fig 36",
             f"First mostly in-surface mode of the 30 deg coned standard net: "
             f"{coned.frequencies_per_rev[i]:.4f} cycles/rev ({coned.directions[i]} wave), "
             f"normal share {coned.normal_fraction[i]:.2f}",
             coned, i, "3d")

    # eq (62) beside the model
    bs = np.array([0.0, 0.03, 0.075, 0.15]) if quick else np.array(
        [0.0, 0.01, 0.02, 0.03, 0.05, 0.075, 0.1, 0.125, 0.15, 0.2])
    sw = hub_radius_sweep(bs, n_elements=ne)
    stem = "eq62_first_mode_vs_hub_radius"
    png, csvp = outdir / f"{stem}.png", outdir / f"{stem}.csv"
    _save(pv.plot_hub_sweep(sw), png)
    _csv(csvp, ["hub_radius_over_R", "eq62_per_rev", "isotensoid_exact_per_rev",
                "isotensoid_out_of_plane_per_rev", "standard_out_of_plane_per_rev",
                "isotensoid_in_plane_per_rev", "standard_in_plane_per_rev"],
         [tuple(float(x) for x in row) for row in zip(
             sw.hub_radius_over_R, sw.eq62_per_rev, sw.isotensoid_exact_per_rev,
             sw.isotensoid_out_of_plane_per_rev, sw.standard_out_of_plane_per_rev,
             sw.isotensoid_in_plane_per_rev, sw.standard_in_plane_per_rev, strict=True)])
    arts.append(Artifact(png, "eq 62",
                         "First out-of-plane frequency against hub radius: eq (62) beside this "
                         "model's exact flat-isotensoid result (slope 1/pi at b -> 0, then faster) "
                         "and the standard truncated, tabbed net (faster still); right: first "
                         "in-plane mode"))
    arts.append(Artifact(csvp, "eq 62", f"data of {png.name}"))

    cds = np.array([0.0, 15.0, 30.0]) if quick else np.arange(0.0, 31.0, 5.0)
    cs = coning_sweep(cds, _B, n_elements=ne)
    png, csvp = outdir / "vibration_vs_coning.png", outdir / "vibration_vs_coning.csv"
    _save(pv.plot_coning_sweep(cs), png)
    _csv(csvp, ["coning_deg", "loading_B", "flapping_backward_per_rev", "flapping_forward_per_rev",
                "tangential_per_rev"],
         [tuple(float(x) for x in row) for row in zip(
             cs.coning_deg, cs.loading, cs.flapping_backward_per_rev, cs.flapping_forward_per_rev,
             cs.tangential_per_rev, strict=True)])
    below = [name for name, f in (("backward", cs.flapping_backward_per_rev[-1]),
                                  ("forward", cs.flapping_forward_per_rev[-1])) if f < 1.0]
    arts.append(Artifact(png, "Figs 35-36",
                         f"First modes of the standard net (b/R = {_B:g}) against hub coning: the "
                         "Coriolis coupling splits the flapping wave into a backward and a forward "
                         f"one; at {cs.coning_deg[-1]:g} deg the "
                         f"{' and '.join(below) if below else 'no'} flapping wave"
                         f"{'s are' if len(below) > 1 else ' is'} below 1/rev "
                         f"(backward {cs.flapping_backward_per_rev[-1]:.3f}, forward "
                         f"{cs.flapping_forward_per_rev[-1]:.3f}, first tangential "
                         f"{cs.tangential_per_rev[-1]:.3f})"))
    arts.append(Artifact(csvp, "Figs 35-36", f"data of {png.name}"))

    summary = {
        "flat_standard": _modes_json(flat),
        "coned_standard_30deg": _modes_json(coned),
        "coned_standard_30deg_newtonian_pressure": _modes_json(coned_newt),
        "eq62_table": [{"hub_radius_over_R": float(b), "eq62_per_rev": float(e),
                        "isotensoid_per_rev": float(x), "standard_per_rev": float(s)}
                       for b, e, x, s in zip(sw.hub_radius_over_R, sw.eq62_per_rev,
                                             sw.isotensoid_out_of_plane_per_rev,
                                             sw.standard_out_of_plane_per_rev, strict=True)],
        "fig33_caption_1_26_per_rev": {
            "hub_radius_over_R_standard": b126_std,
            "hub_radius_over_R_isotensoid": b126_iso,
            "hub_radius_over_R_eq62": 0.26 * math.pi,
            "at_report_hub_radius": cmp126,
        },
    }
    jp = outdir / "vibration_modes.json"
    jp.write_text(dumps(summary, indent=2))
    arts.append(Artifact(jp, "Figs 33-36, eq 62",
                         "mode lists (flat and 30 deg coned standard net), eq (62) table and the "
                         "hub radius that would give the Fig 33 caption's 1.26 cycles/rev"))
    return arts
