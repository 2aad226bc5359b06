"""Report section: gyro/actuator stability augmentation (CR-247 Section IX, Figs 38-39).

Fig 38: the spiral mode's growth rate (and the least-damped other mode's) over the
magnitude and phase of the actuator gain A, stiff actuator, at the point of the
``cr247-fig17`` entry (the case service's vehicle and program) where the vehicle is
unstable through the spiral alone
(:func:`rotornet_ctrl.augmentation.plant.spiral_point`); root loci against |A| at several phases.  Fig 39: the same with
the series spring/damper compliance, and the (k_s, c_s) map at a gain that
destabilises a higher mode with the stiff actuator.  Then the loop tuned for the
worst case along the ``cr247-fig17`` entry: worst damping per condition, the
worst-case table, the tuned-gain loci, and the scheduled design that holds
(:func:`rotornet_ctrl.augmentation.verification.entry_answer`): its dense check
(nominal and dispersed cg heights, two-axis disk margins) and in-between check
against the fixed set, and the answer at the default vehicle
(``augmentation_entry_answer.json``, its statement in the caption).

Every number here reproduces CR-247 with the report's model, the rigid cone of
Section IX, whatever the package's default net model
(:data:`rotornet_ctrl.augmentation.DEFAULT_NET_MODEL`): each call passes
``net_model="rigid"``.  The membrane net's counterparts are in ``sec_membrane``.
"""

import math

import numpy as np

from rotornet_ctrl._io import atomic_write
from rotornet_ctrl._json import dumps
from rotornet_ctrl.report import Artifact, write_csv as _csv

TITLE = "Stability augmentation: gyro + hub-tilt actuator (Section IX, Figs 38-39)"
ORDER = 80

__all__ = ["TITLE", "ORDER", "build", "write_maps"]



def _map_csv(path, m):
    rows = []
    for i, g in enumerate(m.gains):
        for j, p in enumerate(m.phases):
            rows.append([float(g), math.degrees(p), float(m.spiral_growth[i, j]),
                         float(m.other_growth[i, j]), float(m.worst_damping_ratio[i, j]),
                         int(m.stable[i, j])])
    return _csv(path, ["gain", "phase_deg", "spiral_growth_per_s", "other_growth_per_s",
                       "worst_damping_ratio", "all_stable"], rows)


def _loci_csv(path, loci, names):
    rows = []
    for loc in loci:
        for i, g in enumerate(loc.gains):
            for j in range(loc.roots.shape[1]):
                z = loc.roots[i, j]
                rows.append([math.degrees(loc.phase), float(g), names[j], float(z.real),
                             float(z.imag)])
    return _csv(path, ["phase_deg", "gain", "branch", "re_per_s", "im_rad_s"], rows)


def write_maps(outdir, cond, quick=False, net_model=None):
    """Write the Fig 38/39 maps and loci for one flight condition.

    Parameters
    ----------
    outdir : pathlib.Path
        Output folder.
    cond : rotornet_ctrl.dynamics.FlightCondition
        The flight condition.
    quick : bool
        Coarse grids.
    net_model : {"rigid", "membrane"} or None
        Net model of the plant (``augmentation.plant.loop_plant``); None:
        :data:`~rotornet_ctrl.augmentation.DEFAULT_NET_MODEL`, the membrane net.

    Returns
    -------
    (list of Artifact, dict)
        Files written and a summary of the findings (JSON-ready).
    """
    import matplotlib.pyplot as plt

    from rotornet_ctrl.augmentation import plant as ap
    from rotornet_ctrl.augmentation.findings import measure_findings
    from rotornet_ctrl.augmentation.maps import tilt_gain_locus, gain_phase_map
    from rotornet_ctrl.plots import augmentation as pa
    from rotornet_ctrl.plots._axes import deg

    net_model = ap.resolve_net_model(net_model)
    plant = ap.loop_plant(cond, net_model)
    _, _, names = ap.open_loop_names(cond, plant)
    si = names.index("spiral") if "spiral" in names else None
    bounds = ap.default_bounds(cond)
    model = "the rigid-cone model" if net_model == "rigid" else f"the {net_model} net model"
    nG, nP = (31, 36) if quick else (101, 120)
    phases = np.radians(np.linspace(-180.0, 180.0, nP, endpoint=False))
    # The map's gain range: up to 8 x the least gain that stabilises the spiral
    # (found on a geometric pre-scan), so that the stable region is resolved.
    pre = np.concatenate([[0.0], np.geomspace(1e-4, bounds.gain_max, 60)])
    pm = gain_phase_map(plant, pre, phases[:: max(1, nP // 36)], spiral_index=si)
    ok = pm.spiral_growth < 0
    g_least = float(pre[np.argmax(ok.any(axis=1))]) if ok.any() else bounds.gain_max
    # (a spiral already stable without augmentation: the whole gain range)
    g_top = min(bounds.gain_max, 8.0 * g_least) if g_least > 0 else bounds.gain_max
    gains = np.linspace(0.0, g_top, nG)
    nk = 6 if quick else 24
    ks = np.geomspace(*bounds.ks_range, nk)
    cs = np.geomspace(*bounds.cs_range, nk)
    arts = []

    f = measure_findings(plant, gains, phases, ks, cs, spiral_index=si, branch_names=names)
    m = gain_phase_map(plant, gains, phases, spiral_index=si)
    fig = pa.plot_gain_phase_map(m, title="Fig 38: spiral and least-damped other mode, stiff actuator")
    p = outdir / "fig38_gain_phase_map.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    arts.append(Artifact(p, "Fig 38", "spiral growth (left) and least-damped other mode (right) "
                         f"over |A| and phase, stiff actuator ({model}); hatched: that mode "
                         "stable, "
                         "cross-hatched: every root stable (the panels say when none is)"))
    arts.append(Artifact(_map_csv(outdir / "fig38_gain_phase_map.csv", m), "Fig 38",
                         "the map's numbers"))

    loc_phases = [90.0, 45.0, 135.0, 0.0]
    if f.best_phase is not None and abs(math.degrees(f.best_phase) - 90.0) > 5.0:
        loc_phases[1] = round(math.degrees(f.best_phase), 1)
    lg = np.linspace(0.0, g_top, 41 if quick else 151)
    loci = [tilt_gain_locus(plant, lg, math.radians(d), spiral_index=si) for d in loc_phases]
    fig = pa.plot_gain_loci(loci, branch_names=names,
                            title="Fig 38: roots against |A| (stiff actuator)")
    p = outdir / "fig38_gain_loci.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    arts.append(Artifact(p, "Fig 38", "root loci against |A| at several phases; the spiral "
                         "(red) and any mode the gain destabilises (orange)"))
    arts.append(Artifact(_loci_csv(outdir / "fig38_gain_loci.csv", loci, names), "Fig 38",
                         "the loci's roots"))

    from rotornet_ctrl.augmentation.maps import compliance_map

    g_rel = f.relief_gain if f.relief_gain is not None else float(bounds.gain_max)
    ph_rel = f.best_phase if f.best_phase is not None else math.pi / 2
    cm = compliance_map(plant, ks, cs, g_rel, ph_rel, spiral_index=si)
    fig = pa.plot_compliance_map(cm)
    p = outdir / "fig39_compliance_map.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    arts.append(Artifact(p, "Fig 39", f"growth over the series compliance (k_s, c_s) at |A| = "
                         f"{g_rel:.3g}, phase {deg(math.degrees(ph_rel))} deg, against the stiff "
                         "actuator's"))
    rows = [[float(ks[i]), float(cs[j]), float(cm.spiral_growth[i, j]), float(cm.max_growth[i, j]),
             int(cm.stable[i, j])] for i in range(len(ks)) for j in range(len(cs))]
    arts.append(Artifact(_csv(outdir / "fig39_compliance_map.csv",
                              ["ks_N_m_per_rad", "cs_N_m_s_per_rad", "spiral_growth_per_s",
                               "max_growth_per_s", "all_stable"], rows), "Fig 39",
                         "the compliance map's numbers"))
    i, j = np.unravel_index(np.argmin(cm.max_growth), cm.max_growth.shape)
    k_best, c_best = float(ks[i]), float(cs[j])
    _, _, snames = ap.open_loop_names(cond, plant, ks=k_best, cs=c_best)
    ssi = snames.index("spiral") if "spiral" in snames else None
    ms = gain_phase_map(plant, gains, phases, ks=k_best, cs=c_best, spiral_index=ssi)
    fig = pa.plot_gain_phase_map(ms, title=(f"Fig 39: series compliance k_s {k_best:.3g} N m/rad, "
                                            f"c_s {c_best:.3g} N m s/rad"))
    p = outdir / "fig39_gain_phase_map_series.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    arts.append(Artifact(p, "Fig 39", "the Fig 38 map with the best series compliance of the "
                         "(k_s, c_s) map"))
    sloci = [tilt_gain_locus(plant, lg, math.radians(d), ks=k_best, cs=c_best, spiral_index=ssi)
             for d in loc_phases[:2]]
    fig = pa.plot_gain_loci(sloci, branch_names=snames,
                            title="Fig 39: roots against |A| with the series compliance")
    p = outdir / "fig39_gain_loci_series.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    arts.append(Artifact(p, "Fig 39", "root loci with the series compliance"))
    summary = {"findings": f.as_dict(), "branch_names": list(names),
               "series_map_best_ks_N_m_per_rad": k_best, "series_map_best_cs_N_m_s_per_rad": c_best}
    p = outdir / "augmentation_findings.json"
    with atomic_write(p) as fh:
        fh.write(dumps(summary, nonfinite="null", indent=2))
    arts.append(Artifact(p, "Figs 38-39", "the report's three findings measured on the model "
                         f"(crossing gains resolved to {f.crossing_resolution:g} rad/rad inside "
                         f"the map's |A| grid of step {float(np.max(np.diff(gains))):.3g}; "
                         f"phase grid {360.0 / nP:.3g} deg; (k_s, c_s) grid {nk} x {nk})"))
    return arts, summary


#: Servo time constant of the delivered design (s).  CR-247 gives no actuator data (Section
#: IX, Figs 38-39 give gain, phase and the series spring/damper only); with the servo's lag in
#: the loop the scheduled design holds the cr247-fig17 window (dense and in-between checks)
#: at 2 ms and not at 3 ms (one in-between condition at cg 1.08 m, t ~ 64 s) nor at fly's
#: 20 ms fallback: 2 ms is the requirement the model sets on the actuator.
DESIGN_SERVO_LAG = 0.002


def build(outdir, quick):
    """Build the section (see the module docstring)."""
    import matplotlib.pyplot as plt

    from rotornet_ctrl.augmentation import plant as ap
    from rotornet_ctrl.augmentation.gains_file import write_gains
    from rotornet_ctrl.augmentation.maps import tilt_gain_locus
    from rotornet_ctrl.augmentation.tuning import tune
    from rotornet_ctrl.plots import augmentation as pa

    from rotornet_ctrl import flight_cases

    # the report's model throughout (module docstring)
    cond, _ = flight_cases.case_condition("cr247-fig17", at="spiral", net_model="rigid")
    arts, _ = write_maps(outdir, cond, quick, net_model="rigid")

    # Tuned over the whole entry window from 1 g to the end of the critical phase,
    # the violent divergence near peak coning included: with rigid net tilt (the
    # default, b/R = 0.15) a bounded loop stabilises it (package docstring of
    # rotornet_ctrl.augmentation), so leaving it out (mild_only, needed with the
    # flap-only tilt, where no bounded gain touches it) would hide the worst case.
    cset = ap.condition_set("cr247-fig17", n_points=6 if quick else 16, net_model="rigid")
    bounds = ap.default_bounds(cset.condition)
    coarse = (4, 8, 3, 3) if quick else (9, 16, 7, 7)
    res = tune(cset.plant, bounds, actuator="series", coarse=coarse)
    fig = pa.plot_tuning(res, cset.points, xlabel="time along cr247-fig17 (s)")
    p = outdir / "augmentation_tuned_damping.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    # what the tuned gains achieve, by the one verdict (stability.verdict: every
    # closed-loop root Re < 0; res.growth_rate is its max_growth_rate per condition)
    n_cond = len(res.damping_ratio)
    n_unstable = int(np.sum(np.asarray(res.growth_rate) >= 0))
    achieved = (f"the tuned gains leave {n_unstable} of the {n_cond} conditions unstable"
                if n_unstable else f"the tuned gains make all {n_cond} conditions stable")
    arts.append(Artifact(p, "", "tuned loop (series actuator): smallest damping ratio at each "
                         "flight condition along the cr247-fig17 entry (the rigid-cone model, "
                         f"{cset.condition.net_tilt} net tilt, {cset.source.vehicle}; "
                         f"{achieved}; worst damping {res.worst_damping_ratio:.4g}, largest "
                         f"growth {float(np.max(res.growth_rate)):.3g} 1/s)"))
    rows = []
    for i in range(n_cond):
        d = cset.label(i)
        rows.append([d.get("t_s", 0.0), d.get("altitude_ft", 0.0), d.get("speed_ft_s", 0.0),
                     d.get("trajectory_deceleration_g", 0.0), d.get("deceleration_g", 0.0),
                     float(res.damping_ratio[i]), float(res.growth_rate[i]),
                     int(res.growth_rate[i] < 0), "worst" if i == res.worst_condition else ""])
    arts.append(Artifact(_csv(outdir / "augmentation_worst_case.csv",
                              ["t_s", "altitude_ft", "speed_ft_s", "trajectory_deceleration_g",
                               "analysed_deceleration_g", "worst_damping_ratio",
                               "max_growth_per_s", "stable", "note"], rows), "",
                         f"worst-case table: damping, growth and verdict per condition with the "
                         f"tuned gains ({achieved}; trajectory and analysed (linear-model "
                         "equilibrium) decelerations)"))
    p = write_gains(outdir / "augmentation_fixed_gains.toml", res.gains,
                    comment=f"one fixed set tuned by rotornet report over {cset.description} "
                            "(ideal servo); the delivered design is augmentation_gains.toml")
    arts.append(Artifact(p, "", "the fixed set tuned over the window with an ideal servo (the "
                         "comparison; the design to fly is augmentation_gains.toml)"))

    worst = cset.plant.take(res.worst_condition)
    g = res.gains
    _, _, wnames = ap.open_loop_names(cset.condition.take(res.worst_condition), worst, g.ks, g.cs,
                                      g.gyro_lag, g.servo_lag)
    wsi = wnames.index("spiral") if "spiral" in wnames else None
    tl = [tilt_gain_locus(worst, np.linspace(0.0, max(2.0 * g.gain, 1e-3), 41 if quick else 121),
                     g.phase, ks=g.ks, cs=g.cs, spiral_index=wsi)]
    t_w = cset.label(res.worst_condition).get("t_s", 0.0)
    fig = pa.plot_gain_loci(tl, branch_names=wnames,
                            title=f"tuned loop, worst condition t = {t_w:.1f} s")
    p = outdir / "augmentation_tuned_loci.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    arts.append(Artifact(p, "", "tuned-gain root locus at the worst condition, |A| from 0 to twice "
                         "the tuned value at the tuned phase and compliance"))

    # the scheduled design that holds (augmentation.verification): tuned at the
    # nominal and dispersed cg heights with exchange steps on the dense grid, delivered
    # only if it dominates the fixed set there, checked also in between; the answer
    from rotornet_ctrl.augmentation.verification import entry_answer

    # with the servo the design states (DESIGN_SERVO_LAG): the same actuator model as
    # rotornet fly flies (augmentation.loop's lag chain)
    bounds_servo = ap.default_bounds(cset.condition, servo_lag=DESIGN_SERVO_LAG)
    ans = entry_answer("cr247-fig17", n_samples=6 if quick else 24,
                       n_nodes=3 if quick else 4, exchange_steps=1 if quick else 6,
                       margins=not quick, bounds=bounds_servo, starts=3 if quick else 12,
                       net_model="rigid")
    ed = ans.design
    chk, btw = ed.check, ed.between
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for a, h in enumerate(chk.cg_heights_m):
        line, = ax.plot(chk.t_s, chk.damping_ratio[a], "-", label=f"design, cg {h:.2f} m")
        ax.plot(ed.fixed_check.t_s, ed.fixed_check.damping_ratio[a], ":", color=line.get_color(),
                label=f"fixed set, cg {h:.2f} m")
    for a, h in enumerate(btw.cg_heights_m):
        ax.plot(btw.t_s, btw.damping_ratio[a], ".", ms=2,
                label=f"design in between, cg {h:.2f} m" if a >= len(chk.cg_heights_m) or
                a == 0 else None)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_yscale("symlog", linthresh=1e-3)
    ax.set_xlabel("time along cr247-fig17 (s)")
    ax.set_ylabel("worst damping ratio")
    ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    p = outdir / "augmentation_dense_check.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)

    def _state(c):
        return (f"stable at all {c.stable.size}, worst damping {c.worst_damping_ratio:.4g}"
                if c.all_stable else f"{c.n_unstable} of {c.stable.size} unstable, worst "
                f"damping {c.worst_damping_ratio:.4g}")

    extra_h = ", ".join(f"{h:.2f}" for h in btw.cg_heights_m[len(chk.cg_heights_m):])
    what = ("the fixed set at every node (no tuned schedule dominated it)" if ed.fallback else
            f"{len(ed.design.points)} nodes on {ed.design.variable}")
    arts.append(Artifact(p, "", f"dense check of the delivered design ({what}; tuned on "
                         f"{ed.n_samples} samples, {ed.exchanges} exchange steps; {ed.n_dense} "
                         f"times x cg {', '.join(f'{h:.2f}' for h in chk.cg_heights_m)} m): "
                         f"{_state(chk)}; the fixed set: {_state(ed.fixed_check)}; in between "
                         f"(dots: a quarter of the way between dense times, and cg "
                         f"{extra_h} m): {_state(btw)}"))
    rows = []
    for grid, c, fc in (("dense", chk, ed.fixed_check), ("between", btw, ed.fixed_between)):
        for r in c.as_dict()["conditions"]:
            a = c.cg_heights_m.index(r["cg_height_m"])
            i = int(np.argmin(np.abs(c.t_s - r["t_s"])))
            rows.append([grid, r["cg_height_m"], r["t_s"], r["worst_damping_ratio"],
                         r["max_growth_rate_per_s"], int(r["stable"]), r["disk_margin_alpha"],
                         r["disk_gain_margin_factor"], r["disk_phase_margin_deg"],
                         float(fc.damping_ratio[a, i])])
    arts.append(Artifact(_csv(outdir / "augmentation_dense_check.csv",
                              ["grid", "cg_height_m", "t_s", "worst_damping_ratio",
                               "max_growth_per_s", "stable", "disk_margin_alpha",
                               "disk_gain_margin_factor", "disk_phase_margin_deg",
                               "fixed_set_worst_damping_ratio"], rows),
                         "", "dense check per condition (grid 'dense': 5x the samples; "
                             "'between': a quarter of the way between them, and intermediate "
                             "cg heights): the "
                             "verdict, damping, the two-axis disk margin at the actuator "
                             "(dense grid; empty where unstable), and the fixed set's damping"))
    p = write_gains(outdir / "augmentation_gains.toml", ed.fixed.gains,
                    schedule=None if ed.fallback else ed.design,
                    comment=f"delivered design over {ed.description}, servo "
                            f"{DESIGN_SERVO_LAG * 1e3:g} ms (rotornet tune cr247-fig17 "
                            f"--net-model rigid --points 24 --schedule 4 --hold --servo-lag "
                            f"{DESIGN_SERVO_LAG:g} gives the same design)")
    arts.append(Artifact(p, "", "the delivered gains file: the dense-checked design (rigid-cone "
                         "model) with its "
                         f"{DESIGN_SERVO_LAG * 1e3:g} ms servo (rotornet stability/augment/fly "
                         "--gains read it; gains_at gives the gains at a condition)"))
    d = ans.as_dict()
    p = outdir / "augmentation_entry_answer.json"
    with atomic_write(p) as fh:
        fh.write(dumps(d, nonfinite="null", indent=2))
    arts.append(Artifact(p, "", "the answer at the default vehicle "
                         "(rotornet_ctrl.entry_answer): " + ans.statement()))
    return arts
