"""Report section: entry trajectories and spin decay (CR-247 V-VI, Table 1, Figs 17, 19)."""

import csv

from rotornet_ctrl._json import dumps
from rotornet_ctrl.report import Artifact, save_figure as _save

TITLE = "Entry trajectories and spin decay (Sections V-VI)"
ORDER = 40



def build(outdir, quick):
    """Write Fig 17a/b, Fig 19 and the Table 1 comparison into ``outdir``; return artifacts.

    The runs take well under a second each, so ``quick`` changes nothing here.
    """
    from rotornet_ctrl import constants as c
    from rotornet_ctrl import sizing
    from rotornet_ctrl import units as un
    from rotornet_ctrl.entry import load_case, simulate, spin_decay_along
    from rotornet_ctrl.entry.table1 import table1_rows
    from rotornet_ctrl.plots.entry import (
        plot_rotor_response,
        plot_spin_decay_comparison,
        plot_table1,
        plot_vehicle_motion,
    )

    arts = []
    case = load_case("cr247-fig17")
    cm = simulate(case)
    p = outdir / "entry_fig17_constant_margin.csv"
    cm.to_csv(p)
    arts.append(Artifact(p, "Fig 17", "constant-margin trajectory, time histories (SI)"))
    p = outdir / "entry_fig17a_vehicle_motion.png"
    _save(plot_vehicle_motion(cm), p)
    arts.append(Artifact(p, "Fig 17a", "vehicle motion of the constant-margin trajectory "
                         "(2000 lb, W/A = 1 psf, 26,000 ft/s, 5 deg, 1962 atmosphere)"))
    p = outdir / "entry_fig17b_rotor_response.png"
    _save(plot_rotor_response(cm), p)
    arts.append(Artifact(p, "Fig 17b", "rotor response: spin rate, hub coning (peak 33 deg by "
                         "the one calibrated number, the glass strength scale), C_D, hub stress"))

    f19 = load_case("cr247-fig19")
    held = spin_decay_along(f19, cm, friction=f19.program.friction)
    coupled = simulate(f19, hold_trajectory=False)
    p = outdir / "entry_fig19_spin_decay_held.csv"
    held.to_csv(p)
    arts.append(Artifact(p, "Fig 19", "spin decay along the held Fig 17 trajectory (SI)"))
    p = outdir / "entry_fig19_spin_decay.png"
    _save(plot_spin_decay_comparison(cm, held, extra=coupled), p)
    arts.append(Artifact(p, "Fig 19", "spin rate and coning: constant margin vs spin decay from "
                         "the temperature-peak spin rate (trajectory held, as the report; and "
                         "coupled, ended by the 33 deg shock-detachment event)"))

    p = outdir / "entry_fig19_summary.json"
    p.write_text(dumps({"constant_margin": cm.summary(), "spin_decay_held": held.summary(),
                        "spin_decay_coupled": coupled.summary()}, indent=2) + "\n")
    arts.append(Artifact(p, "Fig 19", "peaks of the three programs (coning peak of the held "
                         "spin decay: max_coning_deg)"))

    rows = table1_rows(cm)
    t1 = load_case("cr247-table1")
    cd = simulate(t1)
    ideal = sizing.idealized_ballistic(t1.weight, t1.area, 1.75, t1.entry.velocity,
                                       t1.entry.angle, 18000 * un.FT)
    ideal_vals = {
        "max_temperature": un.K_to_degF(ideal.max_temperature),
        "velocity_at_max_temperature": ideal.velocity_at_max_temperature / un.FT,
        "deceleration_at_max_temperature": ideal.deceleration_at_max_temperature / c.G0,
        "max_deceleration": ideal.max_deceleration / c.G0,
        "temperature_at_max_deceleration": un.K_to_degF(ideal.temperature_at_max_deceleration),
        "velocity_at_max_deceleration": ideal.velocity_at_max_deceleration / un.FT,
    }
    cd_rows = {r.quantity: r.ours for r in table1_rows(cd)}
    header = ["quantity", "unit", "ours_constant_margin_1962", "report_computer",
              "difference_percent", "ours_constant_cd_1962", "ours_idealized_closed_form",
              "report_idealized"]
    table = []
    for r in rows:
        table.append([r.quantity, r.unit, r.ours, r.report_computer,
                      100 * r.relative_difference, cd_rows[r.quantity],
                      ideal_vals.get(r.quantity, ""), r.report_idealized])
    p = outdir / "entry_table1.csv"
    with open(p, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for row in table:
            w.writerow([f"{x:.6g}" if isinstance(x, float) else x for x in row])
    arts.append(Artifact(p, "Table 1", "computer column from our constant-margin run beside "
                         "the report's; our constant-C_D run and the idealized closed forms"))
    p = outdir / "entry_table1.json"
    p.write_text(dumps({"rows": [dict(zip(header, row, strict=True)) for row in table],
                        "run": cm.summary(),
                        "calibrated_strength_scale": case.rotor.strength_scale},
                       indent=2, default=float) + "\n")
    arts.append(Artifact(p, "Table 1", "the same as JSON, with the run's summary"))
    p = outdir / "entry_table1.png"
    _save(plot_table1(rows), p)
    arts.append(Artifact(p, "Table 1", "relative difference of our computer column"))
    return arts
