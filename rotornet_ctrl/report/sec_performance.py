"""Report section: performance relations (CR-247 Section VII; Tables 1-2, Figs 18, 20-30)."""

import math

import numpy as np

from rotornet_ctrl._json import dumps
from rotornet_ctrl.report import Artifact, write_csv as _csv, save_figure as _save

TITLE = "Performance relations (Section VII)"
ORDER = 30

# Table 1, both columns, as printed (cr247.toml [table1.computer] / [table1.idealized]).
_TABLE1_REPORT = [
    ("max_temperature_degF", 1308, 1310),
    ("velocity_at_max_temperature_ft_s", 21500, 22000),
    ("deceleration_at_max_temperature_g", 11.9, 12.2),
    ("max_deceleration_g", 18.7, 18.7),
    ("temperature_at_max_deceleration_degF", 1065, 1120),
    ("velocity_at_max_deceleration_ft_s", 14700, 15800),
]




def _size_csv(path, xname, x, s):
    from rotornet_ctrl import units as u

    _csv(path, [xname, "radius_ft", "weight_fraction", "rotor_weight_lb", "thickness_mil"],
         zip(np.asarray(x, float), s.radius / u.FT, s.weight_fraction, s.rotor_weight / u.LBF,
             s.thickness / u.INCH * 1000))


def build(outdir, quick):
    """Write Tables 1-2 and Figs 18, 20-30 into ``outdir``; return the artifacts."""
    from rotornet_ctrl import constants as c
    from rotornet_ctrl import sizing as sz
    from rotornet_ctrl import units as u
    from rotornet_ctrl.plots import performance as pp

    arts = []
    n = 15 if quick else 120
    hs = 18000 * u.FT

    # Table 1 idealized column and Table 2
    r = sz.idealized_ballistic(2000 * u.LBF, 2000 * u.FT**2, 1.75, 26000 * u.FT, 5 * u.DEG, hs)

    ours = sz.idealized_summary(r, 2000 * u.LBF, 2000 * u.FT**2, 1.75, 26000 * u.FT,
                                5 * u.DEG, hs, 1.4)
    csvp, jp = outdir / "table1_idealized.csv", outdir / "table1_idealized.json"
    rows = [[k, comp, ideal, ours[k]] for k, comp, ideal in _TABLE1_REPORT]
    _csv(csvp, ["quantity", "report_computer", "report_idealized", "rotornet_ctrl_idealized"],
         rows)
    jp.write_text(dumps({"inputs": {"weight_lb": 2000, "area_ft2": 2000,
                                    "drag_coefficient": 1.75, "entry_velocity_ft_s": 26000,
                                    "entry_angle_deg": 5, "scale_height_ft": 18000},
                         "rows": [dict(zip(["quantity", "report_computer",
                                            "report_idealized", "ours"], x)) for x in rows],
                         "ours_full": ours}, indent=2) + "\n")
    cap = ("Table 1 idealized column recomputed (Table 2 formulas, erratum E4, K = 18e-9): "
           f"{ours['max_temperature_degF']:.0f} degF vs 1310 printed")
    arts += [Artifact(csvp, "Table 1", cap), Artifact(jp, "Table 1", "same, with every field")]

    t2 = [
        ("rho_at_max_T_over_m_sin_theta_per_hs_CD_A", 1 / 3, None, "eq 29"),
        ("u_at_max_T_over_u_i", sz.VELOCITY_RATIO_MAX_TEMPERATURE, 0.85, "eq 31"),
        ("u_at_max_N_over_u_i", sz.VELOCITY_RATIO_MAX_DECELERATION, 0.61, "eq 31"),
        ("N_at_max_T_over_N_N", sz.LOAD_FACTOR_RATIO_MAX_TEMPERATURE, 0.65, "eq 32"),
        ("k_at_max_T", sz.K_MAX_TEMPERATURE, 3, "eq 33 (E4)"),
        ("k_at_max_N", sz.K_MAX_DECELERATION, math.e**2, "eq 33 (E4)"),
        ("tau_at_max_N_over_tau_T", sz.TEMPERATURE_RATIO_MAX_DECELERATION, 0.89, "eq 34"),
    ]
    csvp, jp = outdir / "table2.csv", outdir / "table2.json"
    _csv(csvp, ["factor", "exact", "report", "equation"],
         [[a, b, "" if cc is None else cc, d] for a, b, cc, d in t2])
    jp.write_text(dumps({a: {"exact": b, "report": cc, "equation": d}
                         for a, b, cc, d in t2}, indent=2) + "\n")
    arts += [Artifact(csvp, "Table 2", "Idealized-trajectory factors, exact vs printed"),
             Artifact(jp, "Table 2", "same as JSON")]

    # Fig 18
    p = np.logspace(0, 5, n) * (u.FT**3 / u.LBF)
    vels = [26000 * u.FT, 36000 * u.FT, 46000 * u.FT]
    png, csvp = outdir / "fig18_max_temperature_heating_parameter.png", \
        outdir / "fig18_max_temperature_heating_parameter.csv"
    _save(pp.plot_max_temperature_vs_heating_parameter(p, vels, hs, points=[r]), png)
    _csv(csvp, ["parameter_ft3_lb"] + [f"T_max_degF_u_{v / u.FT:.0f}" for v in vels],
         [[pi / (u.FT**3 / u.LBF)] + [u.K_to_degF(sz.max_temperature_from_heating_parameter(
             pi, v, hs)) for v in vels] for pi in p])
    arts += [Artifact(png, "Fig 18", "Maximum temperature vs pi R^3 C_D/(W sin theta) for "
                      "the idealized entry (C_D 1.75, h_s 18,000 ft); dot: Table 1 case"),
             Artifact(csvp, "Fig 18", f"data of {png.name}")]

    # Figs 20, 21, 25: vs vehicle weight for several (u_i, N_N) at 1600 degF
    w = np.logspace(3, 5, n) * u.LBF
    t1600 = u.degF_to_K(1600.0)
    cases = [(26000, 10), (36000, 10), (46000, 10), (26000, 20), (36000, 20), (46000, 20)]
    for stem, rebuilds, mat, sf, qty, what in [
        ("fig20_radius", "Fig 20", "silica", 5.0, "radius", "Rotornet radius (any material)"),
        ("fig21_weight_fraction_silica", "Fig 21", "silica", 5.0, "weight_fraction",
         "Weight fraction, silica SF 5"),
        ("fig25_weight_fraction_rene41", "Fig 25", "rene41", 2.5, "weight_fraction",
         "Weight fraction, Rene 41 SF 2.5"),
    ]:
        sizes = {f"{ui:,} ft/s, {nn} g": sz.size_rotor(w, ui * u.FT, nn, t1600, mat, sf)
                 for ui, nn in cases}
        fig = pp.plot_size_map(w, sizes, qty)
        fig.axes[0].set_title(f"{rebuilds}: {what}, constant margin, 1600 degF")
        png, csvp = outdir / f"{stem}.png", outdir / f"{stem}.csv"
        _save(fig, png)
        _csv(csvp, ["weight_lb"] + list(sizes),
             zip(w / u.LBF, *[(s.radius / u.FT if qty == "radius" else s.weight_fraction)
                              for s in sizes.values()]))
        arts += [Artifact(png, rebuilds, f"{what} for ballistic entry vs vehicle weight "
                          "(eqs 41, 44), 1600 degF, u_i 26/36/46 kft/s, 10 and 20 g"),
                 Artifact(csvp, rebuilds, f"data of {png.name}")]

    # Figs 22-24 (silica SF 5), 26-28 (Rene 41 SF 2.5), 10,000 lb vehicle
    w10 = 10000 * u.LBF
    ui_x = np.linspace(20000, 46000, n)
    n_x = np.linspace(2, 20, n)
    t_x = np.linspace(1000, 2000, n)
    for mat, sf, figs in [("silica", 5.0, (22, 23, 24)), ("rene41", 2.5, (26, 27, 28))]:
        label = "Silica, SF=5" if mat == "silica" else "Rene' 41, SF=2.5"
        for num, (xs, xlabel, kw, cond) in zip(figs, [
            (ui_x, "initial velocity u_i (ft/s)", dict(entry_velocity=ui_x * u.FT),
             "10 g's, 1600 degF"),
            (n_x, "maximum load factor N_N (g)", dict(load_factor=n_x), "36,000 ft/s, 1600 degF"),
            (t_x, "maximum temperature (degF)", dict(temperature=u.degF_to_K(t_x)),
             "36,000 ft/s, 10 g's"),
        ]):
            args = dict(weight=w10, entry_velocity=36000 * u.FT, load_factor=10.0,
                        temperature=t1600, material=mat, safety_factor=sf)
            args.update(kw)
            s = sz.size_rotor(**args)
            fig = pp.plot_size_vs(xs, s, xlabel)
            fig.axes[0].set_title(f"Fig {num}: 10,000 lb vehicle ({cond}, {label})")
            stem = f"fig{num}_size_{mat}_" + ["velocity", "load_factor", "temperature"][
                figs.index(num)]
            png, csvp = outdir / f"{stem}.png", outdir / f"{stem}.csv"
            _save(fig, png)
            _size_csv(csvp, xlabel.split(" (")[0].replace(" ", "_"), xs, s)
            arts += [Artifact(png, f"Fig {num}", f"Rotornet size vs {xlabel.split(' (')[0]} "
                              f"for a 10,000 lb vehicle ({cond}, {label}); constant margin"),
                     Artifact(csvp, f"Fig {num}", f"data of {png.name}")]

    # Fig 29
    ratio = np.linspace(0.5, 2.0, n)
    png, csvp = outdir / "fig29_glide_conditions.png", outdir / "fig29_glide_conditions.csv"
    nl = (5.0, 10.0, 20.0)
    _save(pp.plot_glide_conditions(ratio, nl), png)
    _csv(csvp, ["u_over_U"] + [f"L_over_D_N_{x:g}" for x in nl],
         [[x] + [sz.glide_lift_to_drag(x * c.ORBIT_VELOCITY_REPORT, nn) for nn in nl]
          for x in ratio])
    arts += [Artifact(png, "Fig 29", "Equilibrium glide: L/D = (1 - n)/N needed at u = "
                      "sqrt(n) U (eqs 54-55)"),
             Artifact(csvp, "Fig 29", f"data of {png.name}")]

    # Fig 30
    ld = np.logspace(-3, 0.5, n) * (u.LBF / u.FT**3)
    vl = [15000 * u.FT, 22000 * u.FT, 30000 * u.FT, 40000 * u.FT]
    png, csvp = outdir / "fig30_load_density.png", outdir / "fig30_load_density.csv"
    _save(pp.plot_load_density(ld, vl), png)
    _csv(csvp, ["load_density_lb_ft3"] + [f"T_degF_u_{v / u.FT:.0f}" for v in vl],
         [[x / (u.LBF / u.FT**3)] + [u.K_to_degF(sz.temperature_from_load_density(x, v))
                                     for v in vl] for x in ld])
    arts += [Artifact(png, "Fig 30", "Temperature vs load density N W/(C_D pi R^3) (eq 59) "
                      "for several local speeds"),
             Artifact(csvp, "Fig 30", f"data of {png.name}")]

    # The section's numbers
    glide = sz.size_rotor(4000 * u.LBF, 45000 * u.FT, 10.0, u.degF_to_K(1650.0), "silica", 5.0,
                          program="glide")
    glide_hot = sz.size_rotor(4000 * u.LBF, 45000 * u.FT, 10.0, u.degF_to_K(1650.0), "silica",
                              5.0, program="glide", material_temperature=u.degF_to_K(1800.0))
    orbit = sz.size_rotor(10000 * u.LBF, 26000 * u.FT, 10.0, t1600, "silica", 5.0)
    from scipy.optimize import brentq

    from rotornet_ctrl.atmosphere import US1962

    def _alt_1962(rho):
        return brentq(lambda z: math.log(US1962.density(z) / rho), 40e3, 120e3, xtol=1e-3)

    numbers = {
        "table1_peaks_in_us1962": {
            "altitude_of_max_temperature_ft": {
                "ours": _alt_1962(r.density_at_max_temperature) / u.FT,
                "report_fig17": 265000},
            "altitude_of_max_deceleration_ft": {
                "ours": _alt_1962(r.density_at_max_deceleration) / u.FT,
                "report_fig17": 243000},
        },
        "eq42_constant": {"ours": sz.weight_fraction_constant(), "report": 6.5e-6},
        "eq45_constant": {"ours": sz.radius_constant(), "report": 2.8e-6},
        "constant_stress_penalty": {"ours": sz.constant_stress_penalty(), "report": 1.30},
        "constant_stress_beta_tau_deg": {
            "ours": math.degrees(sz.constant_stress_coning_at_max_temperature()), "report": 19},
        "eq49_coefficient_in": {
            "ours": 8 / (math.pi**2 * 0.080) / 144.0, "report": 0.070},
        "glide_example": {
            "radius_ft": {"ours": glide.radius / u.FT, "report": 49},
            "density_slug_ft3": {"ours": glide.density / u.SLUG_PER_FT3, "report": 3e-9},
            "convective_heating_btu_ft2_s": {"ours": glide.heating_rate / (u.BTU / u.FT**2),
                                             "report": 13},
            "weight_fraction_strength_at_1650F": glide.weight_fraction,
            "weight_fraction_strength_at_1800F": glide_hot.weight_fraction,
            "weight_fraction_report": 0.037,
        },
        "abstract_example_10g_orbit_10000lb_silica_sf5_1600F": {
            "rotor_weight_lb": orbit.rotor_weight / u.LBF, "report": "~200 lb"},
    }
    jp = outdir / "performance_numbers.json"
    jp.write_text(dumps(numbers, indent=2) + "\n")
    arts.append(Artifact(jp, "eqs 42, 45, 49, 53; Section VII.D",
                         "Section VII's numbers recomputed beside the printed ones"))
    return arts
