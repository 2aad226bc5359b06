"""``rotornet net``: the filamentary net's geometry and coned equilibrium (CR-247 Section III).

Without ``--loading`` prints the design and the coned-net table over the loading
parameter B (Figs 11-12); with ``--loading B`` solves that one equilibrium.
C_D is referred to the flat-disk area pi R^2 and includes the flat hub cap
(flat limit 2); ``drag_coefficient_net`` is the net and tabs alone (flat limit
2 (1 - (b/R)^2)).
"""

import math

from rotornet_ctrl import _validate as v
from rotornet_ctrl.cli._common import real

COMMAND = "net"
HELP = ("filamentary net: truncation, tabs, coned equilibrium under Newtonian load "
        "(beta_b, C_D, R_c/R, I_c/I, hub stress) for one B or as a table over B")


def add_arguments(p):
    p.add_argument("--tip-mass-ratio", type=real("tip_mass_ratio", 0.0, 100.0),
                   default=None, metavar="X",
                   help="tip-tab mass over truncated-fibre mass (default: tabs of the net's "
                        "areal density at the truncation radius, the standard net)")
    p.add_argument("--gamma-tip", type=real("gamma_tip", 0.0, 90.0, lo_open=True, hi_open=True),
                   default=70.0, metavar="DEG",
                   help="fibre angle at the truncation radius, degrees in (0, 90) (default 70)")
    p.add_argument("--hub-radius", type=real("hub_radius_over_R", 0.0, 1.0, hi_open=True),
                   default=None, metavar="B_OVER_R",
                   help="hub clamp-ring radius over the effective radius R (default 0.15, the "
                        "standard net's: a ring of 15 %% of the disk diameter, Sections II "
                        "and X)")
    p.add_argument("--tab-radius-increase", type=real("tab_radius_increase", 0.0, 1.0),
                   default=0.05, metavar="FRACTION",
                   help="radial extent of the tip tabs over the truncation radius (default 0.05)")
    p.add_argument("--loading", type=real("loading", 0.0, 1e6), default=None, metavar="B",
                   help="loading parameter B of eq (5), >= 0: solve this one equilibrium")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")


def _row(beta, B, cd, cd_net, cd_p, cd7, rc, ic, ic22, sb, cgb):
    return {
        "loading": B,
        "beta_hub_rad": beta,
        "beta_hub_deg": math.degrees(beta),
        "drag_coefficient": cd,
        "drag_coefficient_net": cd_net,
        "drag_coefficient_pressure": cd_p,
        "drag_coefficient_eq7": cd7,
        "Rc_over_R": rc,
        "Ic_over_I": ic,
        "Ic_over_I_eq22": ic22,
        "hub_stress_over_sref": sb,
        "cos_gamma_hub": cgb,
    }


def run(args):
    from rotornet_ctrl.cli._common import check_result, emit_json
    from rotornet_ctrl.net import STANDARD_NET, NetDesign, coned_table, solve_coned

    g = v.check_range("gamma_tip", args.gamma_tip, 0.0, 90.0, "deg", lo_open=True, hi_open=True)
    b = STANDARD_NET.hub_radius_over_R if args.hub_radius is None else \
        v.check_finite("hub_radius", args.hub_radius)
    t = v.check_finite("tab_radius_increase", args.tab_radius_increase)
    x = None if args.tip_mass_ratio is None else v.check_positive("tip_mass_ratio",
                                                                  args.tip_mass_ratio)
    design = NetDesign(gamma_tip=math.radians(g), tab_radius_increase=t, hub_radius_over_R=b,
                       tip_mass_ratio=x)
    out = {
        "gamma_tip_deg": g,
        "gamma_tip_rad": design.gamma_tip,
        "truncation_radius_over_Rref": design.truncation_radius_over_Rref(),
        "effective_radius_over_Rref": design.effective_radius_over_Rref(),
        "hub_radius_over_R": design.hub_radius_over_R,
        "tab_radius_increase": design.tab_radius_increase,
        "tab_mass_ratio": design.tab_mass_ratio(),
        "rim_stress_flat_over_sref": design.rim_stress_over_sref(),
        "mass_over_eq2_mass": 1.0 / design.eq2_mass_ratio(),
        "hub_cap_in_drag_coefficient": True,
        "hub_cap_drag_coefficient": 2.0 * design.hub_radius_over_R**2,
    }
    if args.loading is not None:
        B = v.check_nonnegative("loading", args.loading)
        s = solve_coned(B, design)
        out.update(_row(s.beta_hub, s.loading, s.drag_coefficient, s.drag_coefficient_net,
                        s.drag_coefficient_pressure, s.drag_coefficient_eq7, s.rc_over_r,
                        s.ic_over_i, s.ic_over_i_eq22, s.hub_stress_over_sref,
                        s.cos_gamma_hub))
        out["beta_rim_deg"] = math.degrees(s.beta_rim)
        out["beta_rim_rad"] = s.beta_rim
        out["rim_stress_over_sref"] = s.rim_stress_over_sref
    else:
        tab = coned_table(design)
        out["table"] = [
            _row(*vals) for vals in zip(
                tab.beta_hub, tab.loading, tab.drag_coefficient, tab.drag_coefficient_net,
                tab.drag_coefficient_pressure, tab.drag_coefficient_eq7, tab.rc_over_r,
                tab.ic_over_i, tab.ic_over_i_eq22, tab.hub_stress_over_sref, tab.cos_gamma_hub)
        ]
    if args.json:
        emit_json(out)
        return 0
    _print_human(check_result(out))
    return 0


def _print_human(out):
    print(f"net: gamma_tip = {out['gamma_tip_deg']:.4g} deg, a/R_ref = "
          f"{out['truncation_radius_over_Rref']:.4f}, R/R_ref = "
          f"{out['effective_radius_over_Rref']:.4f}, b/R = {out['hub_radius_over_R']:.4g}")
    print(f"     tab mass / truncated fibre mass = {out['tab_mass_ratio']:.3f}, flat rim stress "
          f"s_a/s_ref = {out['rim_stress_flat_over_sref']:.3f}")
    print("     C_D referred to pi R^2, hub cap included (flat limit 2); "
          "C_D net = net + tabs only")
    head = (f"{'B':>9} {'beta_b deg':>10} {'C_D':>7} {'C_D net':>7} {'C_D eq7':>7} "
            f"{'Rc/R':>7} {'Ic/I':>7} {'(Rc/R)^2':>8} {'s_b/s_ref':>9}")
    rows = out.get("table", [out] if "loading" in out else [])
    print(head)
    for r in rows:
        print(f"{r['loading']:9.5f} {r['beta_hub_deg']:10.3f} {r['drag_coefficient']:7.4f} "
              f"{r['drag_coefficient_net']:7.4f} {r['drag_coefficient_eq7']:7.4f} "
              f"{r['Rc_over_R']:7.4f} {r['Ic_over_I']:7.4f} {r['Ic_over_I_eq22']:8.4f} "
              f"{r['hub_stress_over_sref']:9.4f}")
