"""Report section: heating and materials (CR-247 Sections IV and VIII; Figs 13, 31, 32)."""


import numpy as np

from rotornet_ctrl._json import dumps
from rotornet_ctrl.report import Artifact, write_csv as _csv, save_figure as _save

TITLE = "Heating and materials (Sections IV, VIII)"
ORDER = 25




def build(outdir, quick):
    """Write Figs 13, 31, 32 and the heating constants into ``outdir``; return the artifacts."""
    from rotornet_ctrl import aerothermal as at
    from rotornet_ctrl import constants as c
    from rotornet_ctrl import units as u
    from rotornet_ctrl.materials import MATERIALS
    from rotornet_ctrl.plots import thermal as pt

    arts = []
    n = 25 if quick else 200
    q_eng = u.BTU / u.FT**2
    twp_eng = q_eng ** (2.0 / 3.0) * u.FT

    # Fig 13
    q = np.logspace(-1, 2.5, n) * q_eng
    eps = (1.0, 1.4, 1.8, 2.0)
    png = outdir / "fig13_equilibrium_temperature.png"
    csvp = outdir / "fig13_equilibrium_temperature.csv"
    _save(pt.plot_equilibrium_temperature(q, eps), png)
    _csv(csvp, ["q_btu_ft2_s", "q_W_m2"] + [f"T_degF_epsVF_{e:g}" for e in eps],
         [[qi / q_eng, qi] + [u.K_to_degF(at.radiative_equilibrium_temperature(qi, e))
                              for e in eps] for qi in q])
    arts += [Artifact(png, "Fig 13", "Radiative-equilibrium temperature vs heating rate (eq 8, "
                      "report's sigma), eps(VF) = 1.0, 1.4 (eq 9, bold), 1.8, 2.0"),
             Artifact(csvp, "Fig 13", f"data of {png.name}")]

    # Heating constants of Section IV
    ratios = {
        "lees_sphere_coefficient_english": c.LEES_SPHERE_COEFF_ENGLISH,
        "rim_to_sphere_ratio": c.RIM_TO_SPHERE_RATIO,
        "disk_stagnation_to_sphere_ratio": c.DISK_STAGNATION_TO_SPHERE_RATIO,
        "rim_coefficient_exact_english": c.RIM_TO_SPHERE_RATIO * c.LEES_SPHERE_COEFF_ENGLISH,
        "rim_coefficient_report_english": c.RIM_HEATING_COEFF_ENGLISH,
        "rim_coefficient_si": c.lees_coefficient_si(c.RIM_HEATING_COEFF_ENGLISH),
        "stefan_boltzmann_report_W_m2_K4": c.STEFAN_BOLTZMANN,
        "stefan_boltzmann_codata_W_m2_K4": c.STEFAN_BOLTZMANN_CODATA,
        "eps_vf": c.EPS_VF_REPORT,
        "sutherland_beta": at.SUTHERLAND_BETA,
        "sutherland_S_K": at.SUTHERLAND_S,
        "air_cp_J_kg_K": at.AIR_CP,
    }
    jp = outdir / "heating_constants.json"
    jp.write_text(dumps(ratios, indent=2) + "\n")
    arts.append(Artifact(jp, "eqs 8-12, 25", "Heating constants used: Lees 22e-9, rim 0.82 "
                         "(18e-9 as printed, 18.04e-9 exact), disk stagnation 0.56, sigma, "
                         "eps(VF), Sutherland and cp of air for the friction torque"))

    mats = list(MATERIALS.values())
    # Fig 31
    png, csvp = outdir / "fig31_strength.png", outdir / "fig31_strength.csv"
    _save(pt.plot_strength(mats, n=n), png)
    rows = []
    for m in mats:
        for t in np.linspace(m.table_start_temperature, m.zero_strength_temperature, n):
            rows.append([m.name, u.K_to_degF(t), t, m.ultimate_strength(t) / u.KSI,
                         m.ultimate_strength(t)])
    _csv(csvp, ["material", "T_degF", "T_K", "s_ult_ksi", "s_ult_Pa"], rows)
    arts += [Artifact(png, "Fig 31", "Strength vs temperature: approximate tables (the "
                      "report's curves are not in its text); sources and confidence per "
                      "material in materials.json; dots are table points"),
             Artifact(csvp, "Fig 31", f"data of {png.name}")]

    # Fig 32
    png, csvp = outdir / "fig32_temperature_weight.png", outdir / "fig32_temperature_weight.csv"
    _save(pt.plot_temperature_weight(mats, n=n), png)
    rows = []
    for m in mats:
        for t in np.linspace(m.table_start_temperature, m.zero_strength_temperature, n):
            rows.append([m.name, u.K_to_degF(t), m.temperature_weight_parameter(t) / twp_eng])
    _csv(csvp, ["material", "T_degF", "twp_btu_ft2_s_2_3_ft"], rows)
    arts += [Artifact(png, "Fig 32", "Temperature-weight parameter (sigma tau^4)^(2/3) "
                      "lambda_ult vs temperature, optimum marked (eps(VF) = 1, SF = 1)"),
             Artifact(csvp, "Fig 32", f"data of {png.name}")]

    info = {}
    for m in mats:
        t_opt = m.optimum_temperature()
        info[m.name] = {
            "density_kg_m3": m.density,
            "zero_strength_temperature_K": m.zero_strength_temperature,
            "zero_strength_temperature_degF": u.K_to_degF(m.zero_strength_temperature),
            "optimum_temperature_K": t_opt,
            "optimum_temperature_degF": u.K_to_degF(t_opt),
            "ultimate_strength_at_optimum_ksi": m.ultimate_strength(t_opt) / u.KSI,
            "table_T_K_s_Pa": [list(p) for p in m.table],
            "source": m.source,
        }
    jp = outdir / "materials.json"
    jp.write_text(dumps(info, indent=2) + "\n")
    arts.append(Artifact(jp, "Fig 31-32", "Material tables with sources, densities, "
                         "zero-strength and optimum temperatures"))
    return arts
