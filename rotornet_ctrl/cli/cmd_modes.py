"""``rotornet modes``: vibration modes of the spinning net (CR-247 Section IX, Figs 33-36)."""

import math

from rotornet_ctrl.cli._common import bounded_quantity, check_result, emit_json, integer, real

COMMAND = "modes"
HELP = ("net vibration modes of one circumferential harmonic (cycles/rev, rotating frame): "
        "flat out-of-plane/in-plane or coned flapping/tangential, vs eq (62)")


def add_arguments(p):
    """Register the options of ``rotornet modes``."""
    p.add_argument("--net", choices=("standard", "isotensoid"), default="standard",
                   help="standard: truncated 70 deg net with 5 %% tip tabs (Section III); "
                        "isotensoid: flat untruncated disk, no tips (default: standard)")
    p.add_argument("--hub-radius", type=real("hub_radius_over_R", 0.0, 1.0, hi_open=True),
                   default=None, metavar="B",
                   help="hub clamp-ring radius as b/R (default 0.15: a ring of 15 %% of the disk "
                        "diameter, Sections II and X)")
    p.add_argument("--coning", type=bounded_quantity("deg", "rad", "coning", 0.0, 45.0),
                   default=0.0, metavar="DEG",
                   help="hub coning angle of the coned equilibrium (deg; '0.5 rad' accepted); "
                        "0 = flat net (default); 0..45 deg")
    p.add_argument("--harmonic", type=integer("harmonic", 0, 100), default=1, metavar="N",
                   help="circumferential harmonic n, 0..100 (default 1, the tilting family)")
    p.add_argument("--modes", type=integer("modes", 1, 100), default=4, metavar="K",
                   help="modes listed, 1..100 (flat: of each kind; coned: in all; default 4)")
    p.add_argument("--elements", type=integer("elements", 4, 400), default=None, metavar="NE",
                   help="quadratic elements along the net, 4..400 (default 48)")
    p.add_argument("--pressure", choices=("follower", "newtonian"), default="follower",
                   help="coned net: static pressure as a fixed-magnitude follower preload "
                        "(default, Section IX) or with the Newtonian cos^2 stiffness added")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")


def _result_dict(m):
    from rotornet_ctrl.vibration import eq62_frequency_per_rev

    out = {
        "net": m.net,
        "hub_radius_over_R": m.hub_radius_over_R,
        "coning_deg": m.coning_deg,
        "coning_rad": math.radians(m.coning_deg),
        "loading_B": m.loading,
        "harmonic": m.harmonic,
        "coned": m.coned,
        "n_elements": m.n_elements,
        "modulus_over_stress": m.modulus_over_stress,
        "pressure_model": m.pressure_model,
        "eq62_per_rev": eq62_frequency_per_rev(m.hub_radius_over_R),
    }
    if m.coned:
        out["first_flapping_per_rev"] = m.first_flapping_per_rev
        out["first_tangential_per_rev"] = m.first_tangential_per_rev
    else:
        out["first_out_of_plane_per_rev"] = m.first_out_of_plane_per_rev
        out["first_in_plane_per_rev"] = m.first_in_plane_per_rev
    out["modes"] = [
        {"frequency_per_rev": f, "frequency_nonrotating_per_rev": _nonrot(f, d, m.harmonic),
         "kind": k, "direction": d, "growth_over_spin": g, "normal_fraction": nf}
        for f, k, d, g, nf in zip(m.frequencies_per_rev, m.kinds, m.directions,
                                  m.growth_over_spin, m.normal_fraction, strict=True)
    ]
    out["shapes"] = {
        "r_over_R": m.r_over_R,
        "z_over_R": m.z_over_R,
        "on_tab": m.on_tab,
        "modes": [{"U_radial": s[0], "V_tangential": s[1], "W_axial": s[2]} for s in m.shapes],
    }
    return out


def _nonrot(f, direction, n):
    # A pattern cos(n theta_rot + lambda t) with theta_rot = theta - omega t is seen
    # from the nonrotating frame at |lambda - n omega| (backward, lambda > 0) or
    # |lambda + n omega| (forward, lambda < 0); a standing mode at both: the lower.
    if direction == "backward":
        return abs(f - n)
    if direction == "forward":
        return f + n
    return abs(f - n)


def run(args):
    """Compute the modes and print them (table or ``--json``); return 0."""
    from rotornet_ctrl.vibration import DEFAULT_N_ELEMENTS, net_modes

    m = net_modes(args.net, args.hub_radius, coning_deg=math.degrees(args.coning),
                  harmonic=args.harmonic, n_modes=args.modes,
                  n_elements=DEFAULT_N_ELEMENTS if args.elements is None else args.elements,
                  pressure_model=args.pressure)
    res = _result_dict(m)
    if args.json:
        emit_json(res)
        return 0
    check_result(res)
    shape = f"coned, beta_b = {m.coning_deg:.2f} deg, B = {m.loading:.4g}" if m.coned else "flat"
    print(f"net {m.net} ({shape}), b/R = {m.hub_radius_over_R:.4g}, harmonic n = {m.harmonic}")
    print(f"eq (62): 1 + b/(pi R) = {res['eq62_per_rev']:.5f} cycles/rev")
    if m.coned:
        print(f"first flapping: {m.first_flapping_per_rev:.5f} cycles/rev (rotating frame)")
    else:
        print(f"first out-of-plane: {m.first_out_of_plane_per_rev:.5f}, first in-plane: "
              f"{m.first_in_plane_per_rev:.5f} cycles/rev (rotating frame)")
    print(f"{'#':>3} {'cycles/rev':>11} {'nonrot.':>9}  {'kind':<13}{'direction':<10}"
          f"{'normal KE':>9}  shape peak at r/R")
    for i, mode in enumerate(res["modes"]):
        s = m.shapes[i]
        peak = m.r_over_R[abs(s).max(axis=0).argmax()]
        print(f"{i + 1:>3} {mode['frequency_per_rev']:>11.5f} "
              f"{mode['frequency_nonrotating_per_rev']:>9.5f}  {mode['kind']:<13}"
              f"{mode['direction']:<10}{mode['normal_fraction']:>9.3f}  {peak:.3f}")
    return 0
