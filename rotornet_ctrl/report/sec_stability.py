"""Report section: flight stability of the 8-DOF model (CR-247 Section IX, Fig 37).

Writes the Fig 37 divergence boundary (PNG, CSV, JSON) with the static estimate,
the modes at the report's default condition and at a stable low-coning one, the
root locus against the actuator gain, parameter loci (coning, spin, cg height,
hub radius), a Campbell diagram, the spiral mode against the same parameters,
the other (backward-whirl) instability found, and the frozen-time modes along
the cr247-fig17 constant-margin entry.
"""

import csv
import math

import numpy as np

from rotornet_ctrl._json import dumps
from rotornet_ctrl.report import Artifact

TITLE = "Flight stability: modes, loci, the divergence boundary (Section IX, Fig 37)"
ORDER = 70

_RPM = 2.0 * math.pi / 60.0


def _save(fig, path):
    import matplotlib.pyplot as plt

    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _modes_rows(res):
    rows = []
    for m in res.modes:
        rows.append({
            "name": m.name,
            "growth_rate_per_s": m.growth_rate_per_s,
            "frequency_rad_s": m.frequency_rad_s,
            "frequency_per_rev": m.frequency_per_rev,
            "damping_ratio": m.damping_ratio,
            "whirl": m.whirl,
            "time_to_double_s": m.time_to_double_s or "",
            "time_to_half_s": m.time_to_half_s or "",
            **{f"energy_{e.coordinate}": e.energy_fraction for e in m.shape},
            **{f"phase_deg_{e.coordinate}": e.phase_deg for e in m.shape},
        })
    return rows


def _write_csv(path, rows):
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    return path


def build(outdir, quick):
    """Write the section's figures and tables into ``outdir``; return the artifacts."""
    import matplotlib.pyplot as plt

    from rotornet_ctrl import dynamics
    from rotornet_ctrl.plots import stability as pst
    from rotornet_ctrl.stability import boundary as bd
    from rotornet_ctrl import flight_cases
    from rotornet_ctrl.stability import rotornet as rn
    from rotornet_ctrl.stability import fig37
    from rotornet_ctrl.stability import naming
    from rotornet_ctrl.stability import sweeps
    from rotornet_ctrl.stability import trajectory as tr

    arts = []
    base = dynamics.FlightCondition.report_default()
    R = float(base.net_radius)
    stable = base.rebalanced(coning=math.radians(10.0), cg_height=0.0)

    # -- Fig 37 ---------------------------------------------------------------------
    boundaries = fig37.divergence_boundaries(base, (0.05, 0.075, 0.10, 0.15), quick=quick)
    for p in pst.write_divergence_boundary_files(boundaries, outdir):
        arts.append(Artifact(p, "Fig 37", (
            "divergence boundary: critical payload cg height aft of the hub plane (h/R) vs "
            "coning, per hub radius b/R (solid), static column-load estimate (dashed); "
            f"tolerance {boundaries.coning_tol_deg} deg / {boundaries.cg_tol_over_R} R; spin held at "
            "report_default's, q and N g rebalanced at each coning angle; net tilt "
            f"{base.net_tilt}")))

    # -- modes at two conditions ------------------------------------------------------
    h0 = float(base.cg_height)
    for tag, cond, what in (("default", base, f"report_default (25 deg, h = {h0:.2f} m = "
                                              f"{h0 / R:.3f} R aft, {base.net_tilt} net tilt)"),
                            ("stable", stable, "10 deg coning, cg on the hub plane")):
        res = rn.analyse(cond)
        p = _write_csv(outdir / f"stability_modes_{tag}.csv", _modes_rows(res))
        arts.append(Artifact(p, "", f"all modes at {what}: named by shape, growth, "
                                    "cycles/rev, damping, whirl, energy shares and phases"))

    # -- hub-moment locus (not Fig 38) --------------------------------------------------
    gains = np.linspace(0.0, 2.0e5 if quick else 4.0e5, 21 if quick else 81)
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
    ol_modes = rn.analyse(stable)  # names the branches by the mode they start from
    for ax, ph in zip(axes, (0.0, 90.0, -90.0), strict=True):
        rl = sweeps.hub_moment_locus(stable, gains, math.radians(ph))
        pst.plot_root_locus(rl, ax=ax, xlim=(-2.0, 2.0), ylim=(-12, 12), modes=ol_modes,
                            title=f"gyro -> hub moment, phase {ph:g} deg, "
                                  f"k 0-{gains[-1]:.0e} N m/rad")
    fig.tight_layout()
    arts.append(Artifact(_save(fig, outdir / "stability_root_locus_gain.png"), "",
                         "hub-moment locus (not Fig 38, whose gain |A| is a hub tilt per "
                         "attitude error: see the augmentation section): root locus of the "
                         "attitude-gyro -> hub-moment loop (k in N m/rad) at the stable "
                         "10 deg condition (slow roots; crosses: open loop at k = 0)"))

    # -- parameter loci -----------------------------------------------------------------
    n = 9 if quick else 31
    sweep_values = {
        "coning": np.linspace(4.0, 30.0, n),
        "spin": np.linspace(300.0, 900.0, n),
        "cg_height": np.linspace(-0.15, 0.25, n),
        "hub_radius": np.linspace(0.03, 0.2, n),
    }
    fig, axes = plt.subplots(2, 2, figsize=(11, 9))
    for ax, (par, vals) in zip(axes.ravel(), sweep_values.items(), strict=False):
        pl = sweeps.parameter_sweep(stable, par, vals)
        pst.plot_parameter_locus(pl, ax=ax, xlim=(-3, 3), ylim=(-25, 25),
                                 skip=(naming.NEUTRAL,))
    fig.tight_layout()
    arts.append(Artifact(_save(fig, outdir / "stability_parameter_loci.png"), "",
                         "slow roots of the complex form against coning (deg), spin (rpm), "
                         "cg height (h/R), hub radius (b/R) about the stable 10 deg condition; "
                         "circle = first value, square = last; + Im = forward whirl"))

    # -- Campbell -----------------------------------------------------------------------
    cl = sweeps.campbell_sweep(stable, np.linspace(250.0, 1000.0, 12 if quick else 46))
    fig = pst.plot_campbell(cl, x_label="spin rate (rpm)", skip=(naming.NEUTRAL, naming.PATH))
    arts.append(Artifact(_save(fig, outdir / "stability_campbell.png"), "",
                         "Campbell diagram at 10 deg coning: frequency (cycles/rev, signed by "
                         "whirl) and damping ratio of every mode against spin rate"))

    # -- spiral ---------------------------------------------------------------------------
    spiral = {"default": [], "stable": []}
    rows = []
    sp_vals = {
        "coning": np.linspace(4.0, 35.0, 9 if quick else 32),
        "spin": np.linspace(250.0, 900.0, 9 if quick else 27),
        "cg_height": np.linspace(-0.2, 0.3, 9 if quick else 26),
        "hub_radius": np.linspace(0.03, 0.2, 9 if quick else 18),
    }
    for cond, tag in ((base, "default"), (stable, "stable")):
        for par, vals in sp_vals.items():
            sw = sweeps.mode_sweep(cond, par, vals, "spiral")
            spiral[tag].append(sw)
            for v_, g, f in zip(sw.values, sw.growth_rate_per_s, sw.frequency_per_rev,
                                strict=True):
                rows.append({"base": tag, "parameter": par, "unit": sw.unit, "value": float(v_),
                             "growth_rate_per_s": float(g), "frequency_per_rev": float(f)})
    arts.append(Artifact(_write_csv(outdir / "stability_spiral.csv", rows), "",
                         "spiral-mode growth rate (1/s) and frequency (cycles/rev) against "
                         "coning, spin, cg height, hub radius about report_default and the "
                         "stable 10 deg condition"))
    fig = pst.plot_spiral(spiral["default"])
    arts.append(Artifact(_save(fig, outdir / "stability_spiral.png"), "",
                         "spiral mode about report_default (dotted: nominal value): growth "
                         "rate against each parameter (> 0 diverges)"))
    fig = pst.plot_spiral(spiral["stable"])
    arts.append(Artifact(_save(fig, outdir / "stability_spiral_low_coning.png"), "",
                         "spiral mode about the 10 deg, cg-on-hub-plane condition: growth "
                         "rate against each parameter (> 0 diverges; with rigid net tilt "
                         "mildly unstable, ~+0.003 1/s, below ~7 deg coning)"))

    # -- other instability: backward whirl -----------------------------------------------
    other = []
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    for bR in (0.05, 0.075, 0.10, 0.15):
        def ind(x, y, bR=bR):
            c = base.rebalanced(coning=np.radians(x), cg_height=y * R,
                                hub_radius=np.full(np.shape(x), bR * R))
            return fig37.whirl_growth(c, "backward")

        res = bd.find_boundary(ind, np.arange(3.0, 40.01, 2.5 if quick else 1.0),
                               np.arange(-0.25, 0.45 + 1e-9, 0.02 if quick else 0.005),
                               0.1, 0.001, "coning", "cg height", "deg", "h/R", lines="y")
        ax.plot(res.x, res.y, ".", ms=4, label=f"b/R = {bR:g}")
        for x, y, up in zip(res.x, res.y, res.unstable_above, strict=False):
            other.append({"hub_radius_over_R": bR, "coning_deg": float(x),
                          "cg_height_over_R": float(y),
                          "unstable_side": "larger h" if up else "smaller h"})
    ax.set_xlabel("coning angle (deg)")
    ax.set_ylabel("cg height aft of hub plane, h/R")
    ax.set_title("backward-whirl instability boundary points (growth > "
                 f"{float(naming.divergence_threshold(base.spin_rate)):.3g} 1/s)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    if not other:
        found = "none found in the plane searched"
    elif len(other) <= 3:
        found = "only at " + "; ".join(
            f"b/R {o['hub_radius_over_R']:g}, {o['coning_deg']:.1f} deg, h/R "
            f"{o['cg_height_over_R']:.3f}" for o in other)
    else:
        found = f"{len(other)} boundary points"
    arts.append(Artifact(_save(fig, outdir / "stability_backward_whirl.png"), "",
                         f"backward-whirl instability ({base.net_tilt} net tilt): {found}. "
                         "The flap-only model has one (precession coalescing with the "
                         "spiral) with the cg forward of the hub plane at 15-25 deg coning "
                         "and small hub radius; with rigid net tilt there is none with the "
                         "cg forward, and a point at 3 deg near h/R 0.45 is the Fig 37 "
                         "divergence just past its onset, its root drifting backward "
                         "(|Im| > 0.5 Re)"))
    if other:
        arts.append(Artifact(_write_csv(outdir / "stability_backward_whirl.csv", other), "",
                             "points of the backward-whirl boundary (0.001 R in h)"))

    # -- along the entry --------------------------------------------------------------------
    res = flight_cases.case_trajectory("cr247-fig17")
    veh, _ = flight_cases.case_vehicle("cr247-fig17")
    ts = tr.trajectory_modes(res, n_points=25 if quick else 120, vehicle=veh)
    for against in ("time", "altitude"):
        fig = pst.plot_trajectory_stability(ts, against=against,
                                            skip=(naming.NEUTRAL, naming.PATH, "hub tilt forward",
                                                  "hub tilt backward"))
        arts.append(Artifact(_save(fig, outdir / f"stability_trajectory_{against}.png"), "",
                             "frozen-time growth rates and frequencies of the modes along the "
                             f"cr247-fig17 constant-margin entry, against {against} "
                             "(the case's vehicle, report_default's assumptions: h = "
                             f"{float(veh.cg_height / veh.net_radius):.3f} R aft, "
                             f"{veh.net_tilt} net tilt); star: least stable point"))
    veh0 = veh.replace(cg_height=0.0)
    ts0 = tr.trajectory_modes(res, n_points=25 if quick else 120, vehicle=veh0)
    fig = pst.plot_trajectory_stability(ts0, against="time",
                                        skip=(naming.NEUTRAL, naming.PATH, "hub tilt forward",
                                              "hub tilt backward"))
    g0 = float(np.max(ts0.max_growth_rate_per_s))
    arts.append(Artifact(_save(fig, outdir / "stability_trajectory_time_cg0.png"), "",
                         "the same entry with the payload cg on the hub plane (h = 0): "
                         f"largest growth {g0:.3g} 1/s at t = "
                         f"{float(ts0.t[ts0.least_stable_index]):.1f} s "
                         f"({ts0.least_stable_mode}; with rigid net tilt no divergence, the "
                         "spiral alone at low coning late in the entry)"))
    p = outdir / "stability_trajectory.json"
    p.write_text(dumps(ts.as_dict(), indent=1) + "\n")
    arts.append(Artifact(p, "", "the frozen-time mode series along the entry (JSON)"))
    return arts
