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
                         "membrane net vs rigid cone, report_default vehicle at its spin rate; "
                         "each model at its own equilibrium (membrane: the trajectory's)"))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for bR in radii:
        rr = [r for r in rows if r["b_over_R"] == bR]
        c = [r["coning_deg"] for r in rr]
        ax.plot(c, [r["h_violent_membrane_m"] for r in rr], "o-", label=f"membrane, b/R {bR}")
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
