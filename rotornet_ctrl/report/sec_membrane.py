"""Report section: the membrane net in the stability model, and net flutter (issue 13)."""

from rotornet_ctrl.report import Artifact
from rotornet_ctrl.report import save_figure as _save
from rotornet_ctrl.report import write_csv as _csv

TITLE = "Membrane net in the stability model; net flutter (beyond CR-247 Section IX)"
ORDER = 75


def build(outdir, quick):
    """Write the Fig 37 comparison and the flutter map/margin into ``outdir``."""
    import matplotlib.pyplot as plt
    import numpy as np

    from rotornet_ctrl import entry
    from rotornet_ctrl.dynamics import FlightCondition
    from rotornet_ctrl.dynamics.flutter import flutter_along, flutter_map
    from rotornet_ctrl.dynamics.membrane_study import boundary_table
    from rotornet_ctrl.flight_cases import case_trajectory
    from rotornet_ctrl.net import STANDARD_NET

    arts = []
    base = FlightCondition.report_default()
    cones = (15.0, 25.0) if quick else (10.0, 15.0, 20.0, 25.0, 30.0, 35.0)
    radii = (0.15,) if quick else (0.075, 0.15, 0.3)
    opts = dict(n_shapes=2, n_elements=12) if quick else {}
    rows = boundary_table(base, coning_deg=cones, hub_radii_over_R=radii, **opts)
    keys = list(rows[0])
    p = outdir / "membrane_vs_rigid_boundary.csv"
    _csv(p, keys, [[r[k] for k in keys] for r in rows])
    arts.append(Artifact(p, "Fig 37 (comparison)",
                         "critical cg height (first root faster than 0.1 1/s) and h = 0 growth, "
                         "membrane net (with the net's structural damping, and undamped) vs "
                         "rigid cone, report_default vehicle at its spin rate; each model at its "
                         "own equilibrium (membrane: the trajectory's)"))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for bR in radii:
        rr = [r for r in rows if r["b_over_R"] == bR]
        c = [r["coning_deg"] for r in rr]
        ax.plot(c, [r["h_violent_membrane_m"] for r in rr], "o-", label=f"membrane, b/R {bR}")
        ax.plot(c, [r["h_violent_membrane_undamped_m"] for r in rr], "^:",
                label=f"membrane, undamped net, b/R {bR}")
        ax.plot(c, [r["h_violent_rigid_m"] for r in rr], "s--", label=f"rigid cone, b/R {bR}")
    ax.set_xlabel("hub coning angle (deg)")
    ax.set_ylabel("critical cg height aft of hub plane (m)")
    ax.set_title("Divergence boundary: membrane net vs rigid cone")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    p = outdir / "membrane_vs_rigid_boundary.png"
    _save(fig, p)
    arts.append(Artifact(p, "Fig 37 (comparison)", "the table above as curves"))

    hs = (2, 3) if quick else (1, 2, 3, 4, 5)
    mus = (10.0, 40.0) if quick else (5.0, 10.0, 20.0, 40.0)
    fcones = (15.0, 25.0) if quick else (5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0)
    fm = flutter_map(fcones, mus, hs, n_shapes=2 if quick else 4)
    p = outdir / "net_flutter_map.csv"
    header = ["coning_deg", "loading_B", "advance_ratio"] + [f"growth_over_spin_n{n}" for n in hs]
    _csv(p, header, [[fm.coning_deg[i], fm.loading[i], fm.advance_ratio[j],
                      *fm.growth_over_spin[i, j]]
                     for i in range(len(fcones)) for j in range(len(mus))])
    arts.append(Artifact(p, "", "held coned net, Newtonian stiffness and damping: largest growth "
                                "rate over Omega per harmonic (> 0 unstable) over coning angle "
                                "(loading B) and advance ratio u/(Omega R)"))
    rotor = entry.load_case("cr247-fig17").rotor
    bR = rotor.hub_radius_over_R if rotor.hub_radius_over_R is not None \
        else STANDARD_NET.hub_radius_over_R
    import dataclasses

    design = dataclasses.replace(STANDARD_NET, hub_radius_over_R=float(bR))
    along = flutter_along(case_trajectory("cr247-fig17"), float(rotor.radius), hs, design,
                          n_points=3 if quick else 10, n_shapes=2 if quick else 4,
                          coning_step_deg=10.0 if quick else 2.5)
    p = outdir / "net_flutter_margin_cr247-fig17.csv"
    _csv(p, ["t_s", "coning_deg", "advance_ratio", "growth_over_spin", "critical_harmonic"],
         list(zip(along["t_s"], along["coning_deg"], along["advance_ratio"], along["margin"],
                  along["critical_harmonic"], strict=True)))
    arts.append(Artifact(p, "", "flutter margin along cr247-fig17 (largest growth over Omega over "
                                "the harmonics; > 0 unstable): "
                                + ("stable" if along["stable_throughout"] else "unstable")))
    arts += _critical_damping(outdir, quick, design)
    arts += _augmentation_comparison(outdir, quick)
    arts += _hub_moment_capability(outdir, quick)
    arts += _nutation_and_structural_damping(outdir, quick)
    arts += _mars_spinning_payload(outdir, quick)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k, n in enumerate(hs):
        ax.semilogy(fm.coning_deg, np.maximum(fm.growth_over_spin[:, 0, k], 1e-7), "o-",
                    label=f"n = {n}")
    ax.set_xlabel("hub coning angle (deg)")
    ax.set_ylabel(f"growth rate / Omega at u/(Omega R) = {mus[0]:g}")
    ax.set_title("Net flutter of the held coned net (Newtonian damping)")
    ax.grid(True, alpha=0.3, which="both")
    ax.legend(fontsize=8)
    p = outdir / "net_flutter_map.png"
    _save(fig, p)
    arts.append(Artifact(p, "", "growth rate over Omega of the least stable root per harmonic "
                                "against coning angle (clipped below at 1e-7)"))
    return arts


def _critical_damping(outdir, quick, design):
    """The structural damping the held net needs: over coning and hub radius, and along
    cr247-fig17 (the flutter boundary; zeta_s* scales as 1/mu, so mu zeta_s* is tabled)."""
    import dataclasses

    from rotornet_ctrl import entry
    from rotornet_ctrl.dynamics.flutter import critical_damping_along, critical_structural_damping
    from rotornet_ctrl.flight_cases import case_trajectory
    from rotornet_ctrl.net import STANDARD_NET

    arts = []
    hs = (2, 3) if quick else (1, 2, 3, 4, 8)
    cones = (25.0,) if quick else (5.0, 15.0, 25.0, 35.0)
    radii = (0.15,) if quick else (0.075, 0.15, 0.3)
    ns = 2 if quick else 4
    rows = []
    for bR in radii:
        d = dataclasses.replace(STANDARD_NET, hub_radius_over_R=bR)
        z = critical_structural_damping(cones, [1.0], hs, d, n_shapes=ns)
        for i, c in enumerate(cones):
            k = int(z[i, 0].argmax())
            rows.append([bR, c, float(z[i, 0, k]), hs[k]] + [float(x) for x in z[i, 0]])
    p = outdir / "net_flutter_critical_damping.csv"
    _csv(p, ["b_over_R", "coning_deg", "mu_times_zeta_s_critical", "critical_harmonic"]
         + [f"mu_times_zeta_s_n{n}" for n in hs], rows)
    arts.append(Artifact(p, "", "flutter boundary of the held net: the structural damping ratio "
                                "zeta_s* (stiffness-proportional, at 1/rev) above which no "
                                "harmonic grows, times the advance ratio u/(Omega R) (zeta_s* "
                                "is proportional to the Newtonian damping, 1/mu)"))
    rotor = entry.load_case("cr247-fig17").rotor
    cda = critical_damping_along(case_trajectory("cr247-fig17"), float(rotor.radius), hs, design,
                                 n_points=2 if quick else 10, n_shapes=ns)
    p = outdir / "net_flutter_critical_damping_cr247-fig17.csv"
    _csv(p, ["t_s", "coning_deg", "advance_ratio", "zeta_s_critical", "critical_harmonic"],
         list(zip(cda["t_s"], cda["coning_deg"], cda["advance_ratio"],
                  cda["critical_structural_damping"], cda["critical_harmonic"], strict=True)))
    arts.append(Artifact(p, "", "structural damping ratio the net needs along cr247-fig17 "
                                f"(largest {cda['max_critical_structural_damping']:.3g})"))
    return arts


def _augmentation_comparison(outdir, quick):
    """Figs 38-39's findings with each net model at cr247-fig17's spiral-only point."""
    import numpy as np

    from rotornet_ctrl import flight_cases
    from rotornet_ctrl.augmentation import plant as ap
    from rotornet_ctrl.augmentation.findings import measure_findings
    from rotornet_ctrl.constants import G0
    from rotornet_ctrl.dynamics import membrane

    rows = []
    radii = (0.15,) if quick else (0.15, 0.075)
    gains = np.linspace(0.0, 0.3, 31 if quick else 151)
    phases = np.radians(np.arange(-180.0, 180.0, 30.0 if quick else 5.0))
    nk = 4 if quick else 12
    for bR in radii:
        veh, _ = flight_cases.case_vehicle("cr247-fig17")
        cond, _ = flight_cases.case_condition("cr247-fig17", at="spiral",
                                              hub_radius=bR * float(veh.net_radius))
        for model in ap.NET_MODELS:
            plant = ap.loop_plant(cond, model)
            _, _, names = ap.open_loop_names(cond, plant)
            si = names.index("spiral") if "spiral" in names else None
            b = ap.default_bounds(cond)
            ks = np.geomspace(*b.ks_range, nk)
            cs = np.geomspace(*b.cs_range, nk)
            f = measure_findings(plant, gains, phases, ks, cs, spiral_index=si,
                                 branch_names=names).as_dict()
            first = sorted(f["destabilised_modes"], key=lambda d: d["first_unstable_gain"])
            decel = (float(membrane.condition_model(cond)[2]) if model == "membrane"
                     else float(cond.deceleration)) / G0
            rows.append([bR, model, float(np.degrees(cond.coning)), decel,
                         f["open_loop_spiral_per_s"][0], f["best_phase_deg"],
                         f["least_stabilising_gain"],
                         first[0]["name"] if first else "",
                         first[0]["first_unstable_gain"] if first else float("nan"),
                         ";".join(d["name"] for d in first),
                         f["relief_gain"], f["stiff_max_growth_at_relief_gain_per_s"],
                         f["series_max_growth_at_relief_gain_per_s"],
                         f["relief_ks_N_m_per_rad"], f["relief_cs_N_m_s_per_rad"]])
    p = outdir / "membrane_vs_rigid_augmentation.csv"
    _csv(p, ["b_over_R", "net_model", "coning_deg", "analysed_deceleration_g",
             "open_loop_spiral_per_s", "best_phase_deg", "least_stabilising_gain",
             "first_destabilised_mode", "its_first_unstable_gain", "destabilised_modes",
             "relief_gain", "stiff_max_growth_per_s", "series_max_growth_per_s",
             "relief_ks_N_m_per_rad", "relief_cs_N_m_s_per_rad"], rows)
    return [Artifact(p, "Figs 38-39 (comparison)",
                     "the gyro/actuator findings at cr247-fig17's spiral-only point with the "
                     "membrane net and the rigid cone: the spiral, the least gain that "
                     "stabilises it, the modes the stiff actuator destabilises, and the series "
                     "compliance's relief")]


def _nutation_and_structural_damping(outdir, quick):
    """The free vehicle's nutation against the net's structural damping along cr247-fig17.

    Hub on its own spring and damper (no augmentation), the membrane net at the
    trajectory's own state; the net's Kelvin-Voigt damping zeta_s
    (``membrane_matrices(structural_damping=)``) from 0 to twice the flight model's
    default.  The nutation (the forward whirl between 0.1 and 1 times the spin) is
    driven by the dissipation on the spinning net (the dual-spin energy sink: its
    whirl is slower than the spin), the net shapes are damped by it.
    """
    import numpy as np

    from rotornet_ctrl import flight_cases
    from rotornet_ctrl.dynamics import membrane as mb

    res = flight_cases.case_trajectory("cr247-fig17")
    i0, i1 = flight_cases.trajectory_window(res)
    times = np.linspace(float(res.t[i0]), float(res.t[i1]), 3 if quick else 7)
    zetas = (0.0, 0.001, mb.DEFAULT_STRUCTURAL_DAMPING) if quick else \
        (0.0, 0.0005, 0.001, 0.002, mb.DEFAULT_STRUCTURAL_DAMPING,
         2 * mb.DEFAULT_STRUCTURAL_DAMPING)
    rows = []
    for t in times:
        cond, src = flight_cases.case_condition("cr247-fig17", at=float(t),
                                                net_model="membrane")
        build = mb._condition_build(cond)
        Om = float(cond.spin_rate)
        for zs in zetas:
            kw = mb.vehicle_arguments(cond)
            kw["structural_damping"] = zs
            w = mb.complex_eigenvalues(mb.membrane_matrices(build, **kw))
            w = w[np.abs(w) > 1e-9 * np.abs(w).max()]   # the lateral position's zero
            nut = w[(w.imag > 0.1 * Om) & (w.imag < Om)]
            z = nut[np.argmax(nut.real)] if nut.size else complex("nan")
            net = w[np.abs(w) > 2 * Om]
            rows.append([float(src.as_dict()["trajectory_t_s"]),
                         float(np.degrees(cond.coning)), zs, float(w.real.max()),
                         float(z.real), float(z.imag / Om),
                         float((-net.real / np.abs(net)).min())])
    p = outdir / "membrane_nutation_structural_damping.csv"
    _csv(p, ["t_s", "coning_deg", "structural_damping_zeta_s", "max_growth_per_s",
             "nutation_growth_per_s", "nutation_freq_per_rev",
             "least_net_shape_damping_ratio"], rows)
    return [Artifact(p, "beyond Section IX",
                     "the unaugmented vehicle with the membrane net along cr247-fig17 against "
                     "the net's structural damping: the nutation's growth (driven by the "
                     "dissipation on the spinning net, the dual-spin energy sink) and the "
                     "least damping ratio of the net shapes above 2/rev")]


def _mars_spinning_payload(outdir, quick):
    """The Mars probe (cr247-mars, payload spinning with the rotor) along its entry.

    The membrane model at evenly spaced points of the trajectory window, the payload
    spinning (the case service's C_P; the hub mount turns with it, so its damper acts
    on the rotating-frame rate), the same with an undamped mount (c_h = 0: what the
    dissipation on the spinning body does) and the same vehicle despun (C_P = 0); the
    verdicts from the roots (``flight_cases.membrane_point``), the least stable root's
    name the namer's (``augmentation.plant.rn_modes``).
    """
    import numpy as np

    from rotornet_ctrl import flight_cases
    from rotornet_ctrl.augmentation.plant import rn_modes
    from rotornet_ctrl.constants import G0

    res = flight_cases.case_trajectory("cr247-mars")
    i0, i1 = flight_cases.trajectory_window(res)
    rows = []
    for t in np.linspace(float(res.t[i0]), float(res.t[i1]), 3 if quick else 8):
        cond, src = flight_cases.case_condition("cr247-mars", at=float(t), net_model="membrane")
        Om = float(cond.spin_rate)
        row = [src.t_s, float(np.degrees(cond.coning)), Om * 30 / np.pi,
               src.trajectory_deceleration_m_s2 / G0, float(cond.payload_spin_inertia)]
        for c in (cond, cond.replace(hub_damping=0.0), cond.replace(payload_spin_inertia=0.0)):
            mp = flight_cases.membrane_point(c)
            modes = rn_modes(c, "membrane")
            big = max(abs(m.eigenvalue) for m in modes)
            top = max((m for m in modes if abs(m.eigenvalue) > 1e-9 * big),  # not the x_p zero
                      key=lambda m: m.eigenvalue.real)
            row += [mp.verdict.stable, mp.verdict.max_growth_rate_per_s,
                    top.eigenvalue.imag / Om, top.name]
        rows.append(row)
    p = outdir / "membrane_mars_spinning_payload.csv"
    head = ["t_s", "coning_deg", "spin_rpm", "trajectory_deceleration_g",
            "payload_spin_inertia_kg_m2"]
    for k in ("spinning", "spinning_undamped_mount", "despun"):
        head += [f"stable_{k}", f"max_growth_per_s_{k}", f"least_stable_freq_per_rev_{k}",
                 f"least_stable_mode_{k}"]
    _csv(p, head, rows)
    return [Artifact(p, "Section XI (beyond)",
                     "the Mars probe along its entry with the membrane net, unaugmented: the "
                     "payload spinning with the rotor (the report's design), the same with an "
                     "undamped hub mount, and the same vehicle despun; verdict and largest "
                     "growth from the roots")]


def _hub_moment_capability(outdir, quick):
    """Eq 62's increment above 1/rev: the held-hub first flapping frequency in each model."""
    import numpy as np

    from rotornet_ctrl.vibration.modes import eq62_frequency_per_rev, net_modes

    rows = []
    cones = (0.0, 25.0) if quick else (0.0, 4.3, 15.0, 25.0, 35.0)
    radii = (0.15,) if quick else (0.075, 0.15)
    for bR in radii:
        for c in cones:
            if c == 0.0:
                mem = net_modes(hub_radius_over_R=bR, coning_deg=0.0).first_flapping_per_rev
                memn = mem
            else:
                mem = net_modes(hub_radius_over_R=bR, coning_deg=c).first_flapping_per_rev
                memn = net_modes(hub_radius_over_R=bR, coning_deg=c,
                                 pressure_model="newtonian").first_flapping_per_rev
            rig = _rigid_flap_per_rev(bR, c)
            rows.append([bR, c, float(eq62_frequency_per_rev(bR)), float(mem), float(memn),
                         rig, float(memn) ** 2 - 1.0, rig ** 2 - 1.0])
    p = outdir / "hub_moment_capability.csv"
    _csv(p, ["b_over_R", "coning_deg", "eq62_per_rev", "membrane_follower_per_rev",
             "membrane_newtonian_per_rev", "rigid_flap_per_rev",
             "membrane_newtonian_nu2_minus_1", "rigid_flap_nu2_minus_1"], rows)
    return [Artifact(p, "eq 62 (comparison)",
                     "held-hub first flapping frequency (rotating frame, /rev) and the hub "
                     "moment capability nu^2 - 1 (moment per unit net tilt at 1/rev, in units "
                     "of the net's centrifugal stiffness): the membrane net (vibration model, "
                     "follower and Newtonian pressure) against the rigid cone's flap-only "
                     "generators at their own equilibrium; the rigid-tilt cone is a gimbal on "
                     "the hub (nu = 1, no capability)")]


def _rigid_flap_per_rev(b_over_R, coning_deg):
    """The 8-DOF model's flap-only net on a held hub: rotating-frame frequency (/rev).

    The complex eta coordinate alone (payload and hub held) at the rigid cone's own
    equilibrium (its centrifugal, column-load and Newtonian terms, as the membrane's
    Newtonian column has its pressure): its progressive root is (1 + nu) Omega in the
    fixed frame.  The flat net (0 deg) is taken at 0.5 deg (the cone needs a coning).
    """
    import math

    import numpy as np

    from rotornet_ctrl.dynamics import COMPLEX_COORDINATES, FlightCondition, complex_form

    base = FlightCondition.report_default(net_tilt="flap")
    c = base.rebalanced(coning=math.radians(max(coning_deg, 0.5)),
                        hub_radius=b_over_R * float(base.net_radius))
    cm = complex_form(c)
    i = list(COMPLEX_COORDINATES).index("H")
    roots = np.roots([cm.M[i, i], cm.D[i, i], cm.K[i, i]])
    return float(roots.imag.max() / float(c.spin_rate) - 1.0)
