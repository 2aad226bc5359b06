"""Report section: mechanics of the filamentary disk (CR-247 Section III, Figs 4-12)."""

import math

import numpy as np

from rotornet_ctrl.report import Artifact, write_csv as _csv, save_figure as _save

TITLE = "Net mechanics (Section III)"
ORDER = 20




def build(outdir, quick):
    """Write Figs 4-12 (PNG + CSV) of the net into ``outdir``; return the artifacts."""
    from rotornet_ctrl.net import (
        STANDARD_NET,
        coned_table,
        cylinder_development,
        fibre_path,
        rim_stress_from_tip_mass_ratio,
        solve_coned,
        truncated_disk_stress,
        uniform_tip_mass_ratio,
    )
    from rotornet_ctrl.plots import net as pn

    d = STANDARD_NET
    arts = []

    def add(stem, rebuilds, caption, fig, header, rows):
        png, csvp = outdir / f"{stem}.png", outdir / f"{stem}.csv"
        _save(fig, png)
        _csv(csvp, header, rows)
        arts.append(Artifact(png, rebuilds, caption))
        arts.append(Artifact(csvp, rebuilds, f"data of {png.name}"))

    # Fig 4: fibre pattern
    x, y = fibre_path(1.0, d.gamma_tip)
    add("fig04_fibre_pattern", "Fig 4",
        "Flat fibre pattern of the standard net: circular-arc fibres through the origin "
        "(sin gamma = r/R_ref), truncated at gamma_tip = 70 deg (a = 0.94 R_ref), tabs to "
        f"R = {d.effective_radius_over_Rref():.4f} R_ref, hub ring b = {d.hub_radius_over_R:g} R "
        "(a ring diameter of 15 % of the disk's, Sections II and X)",
        pn.plot_fibre_pattern(d), ["x_over_Rref", "y_over_Rref"], zip(x, y))

    # Fig 5: cylinder development
    c = cylinder_development()
    add("fig05_cylinder_development", "Fig 5",
        "Cylindrical geodesic development of the isotensoid disk (square pattern, 45 deg "
        f"helices): circumference {c.circumference_over_Rref:.4f} R_ref, length "
        f"{c.length_over_Rref:.4f} R_ref, area (pi/2) pi R_ref^2 (eq 47)",
        pn.plot_cylinder_development(c),
        ["quantity", "value_over_Rref_power"],
        [("radius", c.radius_over_Rref), ("length", c.length_over_Rref),
         ("circumference", c.circumference_over_Rref), ("area", c.area_over_Rref2),
         ("helix_angle_deg", math.degrees(c.helix_angle))])

    # Fig 6: truncated disk stress for several tip masses
    g = d.gamma_tip
    mu = uniform_tip_mass_ratio(g)
    ratios = [0.0, 0.5 * mu, 0.75 * mu, mu, 1.5 * mu]
    sas = [rim_stress_from_tip_mass_ratio(r, g) for r in ratios]
    sas.append(d.rim_stress_over_sref())
    labels = [f"point tips, mass ratio {r:.3f}" + (" (uniform)" if abs(r - mu) < 1e-12 else "")
              for r in ratios] + [f"standard tabs (ratio {d.tab_mass_ratio():.3f})"]
    xs = np.linspace(0, math.sin(g), 60)
    cols = [truncated_disk_stress(xs, g, sa) for sa in sas]
    add("fig06_truncated_stress", "Fig 6",
        "Fibre stress along the flat truncated disk (gamma_tip = 70 deg) for several tip "
        "masses (ratio to the truncated fibre mass), closed form: uniform at the tip force of "
        "the truncated fibre, higher at the rim for heavier tips, lower for lighter",
        pn.plot_truncated_stress(g, sas, labels),
        ["r_over_Rref"] + [f"s_over_sref_sa{sa:.3f}" for sa in sas],
        zip(xs, *cols))

    # coned table and solutions
    tab = coned_table(d)
    betas = [0, 10, 20, 30, 40, 50] if not quick else [0, 20, 40]
    sols = [solve_coned(float(tab.loading_from_beta_hub(math.radians(b))), d) for b in betas]

    def dist_rows(attr):
        n = len(sols[0].l)
        idx = np.linspace(0, n - 1, 81 if not quick else 21).astype(int)
        return [[float(sols[0].l[i])]
                + sum(([float(s.r[i]), float(getattr(s, attr)[i])] for s in sols), [])
                for i in idx]

    def hdr(name):
        return ["l_over_R"] + sum(([f"r_over_R_B{s.loading:.4g}", f"{name}_B{s.loading:.4g}"]
                                   for s in sols), [])
    add("fig07_coned_shapes", "Fig 7",
        "Coned meridian shapes z(r) of the standard net under Newtonian pressure for several "
        "loading parameters B (tabs dashed); BVP of the pinned-net membrane, clamped at b",
        pn.plot_coned_shapes(sols), hdr("z_over_R"), dist_rows("z"))
    add("fig08_coning_angle", "Fig 8",
        "Local coning angle beta along the coned net for the same B values",
        pn.plot_coning_angle(sols), hdr("beta_rad"), dist_rows("beta"))
    add("fig09_tension", "Fig 9",
        "Fibre stress s/s_ref along the fibre for the same B values (B = 0: Fig 6's standard-"
        "tab curve)", pn.plot_tension(sols), hdr("s_over_sref"), dist_rows("tension"))

    rows = list(zip(tab.loading, tab.beta_hub, tab.cos_gamma_hub, tab.hub_stress_over_sref,
                    np.sin(tab.beta_hub) * tab.cos_gamma_hub, tab.drag_coefficient_net,
                    tab.drag_coefficient_pressure, tab.drag_coefficient_eq7))
    add("fig10_hub_force", "Fig 10",
        "Hub force balance vs B: eq (6) F_b = s_b a_f sin(beta_b) cos(gamma_b) against the "
        "integrated Newtonian pressure (identical to solver tolerance) and eq (7) (drops "
        f"cos gamma_b: {100 * (1 / math.cos(d.hub_fibre_angle()) - 1):.1f} % high at "
        f"b = {d.hub_radius_over_R:g} R)",
        pn.plot_hub_force(tab),
        ["B", "beta_hub_rad", "cos_gamma_hub", "hub_stress_over_sref", "Fb_over_sb_af_eq6",
         "CD_net_hub_force", "CD_net_pressure", "CD_net_eq7"], rows)
    add("fig11_drag_coefficient", "Fig 11",
        "C_D (referred to pi R^2) vs hub coning angle: net + tabs + flat hub cap (flat "
        "limit 2), and the net alone from hub force and from pressure (flat limit "
        "2(1-(b/R)^2))",
        pn.plot_drag_coefficient(tab),
        ["beta_hub_deg", "CD_total", "CD_net_hub_force", "CD_net_pressure"],
        zip(np.degrees(tab.beta_hub), tab.drag_coefficient, tab.drag_coefficient_net,
            tab.drag_coefficient_pressure))
    add("fig12_hub_angle", "Fig 12",
        "Hub coning angle beta_b vs loading parameter B (eq 5, m_R the actual net + tab mass)",
        pn.plot_hub_angle(tab), ["B", "beta_hub_deg"],
        zip(tab.loading, np.degrees(tab.beta_hub)))
    add("net_coned_radius_inertia", "eqs 21-23",
        "Coned radius R_c/R and spin inertia I_c/I vs beta_b: I_c from integral r^2 dm of the "
        "solution against eq (22)'s (R_c/R)^2 (erratum E3)",
        pn.plot_coned_radius_inertia(tab),
        ["beta_hub_deg", "Rc_over_R", "Ic_over_I", "Ic_over_I_eq22", "dRc_over_R_dbeta"],
        zip(np.degrees(tab.beta_hub), tab.rc_over_r, tab.ic_over_i, tab.ic_over_i_eq22,
            tab.d_rc_over_r_d_beta(tab.beta_hub)))
    return arts
