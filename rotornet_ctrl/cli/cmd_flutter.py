"""``rotornet flutter``: net flutter of the coned spinning membrane (issue 13, beyond CR-247)."""

from rotornet_ctrl.cli._case_options import add_fail_unstable_argument, verdict_exit
from rotornet_ctrl.cli._common import emit_json

COMMAND = "flutter"
HELP = ("net flutter (hub held, Newtonian pressure and damping on the perturbed membrane): "
        "harmonics n >= 1 of the coned spinning net along an entry case, and a map over "
        "coning angle and advance ratio u/(Omega R)")


def add_arguments(p):
    """Register the options of ``rotornet flutter``."""
    p.add_argument("case", metavar="CASE",
                   help="a built-in entry case (cr247-fig17 ...) or a .toml case file: the "
                        "margin along its trajectory (its net's hub radius)")
    p.add_argument("--harmonics", default="1,2,3,4,5", metavar="N,N,...",
                   help="circumferential harmonics, integers >= 1 (default 1,2,3,4,5)")
    p.add_argument("--points", type=int, default=10, metavar="K",
                   help="trajectory samples on the coned part (default 10)")
    p.add_argument("--shapes", type=int, default=4, metavar="NS",
                   help="FE shapes per harmonic (default 4)")
    p.add_argument("--map-coning", default="5,15,25,35", metavar="DEG,...",
                   help="coning angles of the map (deg, default 5,15,25,35)")
    p.add_argument("--map-advance", default="10,20,40", metavar="MU,...",
                   help="advance ratios u/(Omega R) of the map (default 10,20,40)")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")
    add_fail_unstable_argument(p)


def _ints(text, name):
    try:
        vals = [int(t) for t in text.split(",") if t.strip()]
    except ValueError:
        raise ValueError(f"{name} = {text!r}: comma-separated integers required") from None
    if not vals:
        raise ValueError(f"{name} = {text!r}: at least one value required")
    return vals


def _floats(text, name):
    try:
        vals = [float(t) for t in text.split(",") if t.strip()]
    except ValueError:
        raise ValueError(f"{name} = {text!r}: comma-separated numbers required") from None
    if not vals:
        raise ValueError(f"{name} = {text!r}: at least one value required")
    return vals


def run(args):
    """Compute the flutter margins; print them (table or ``--json``)."""
    import dataclasses

    from rotornet_ctrl import entry
    from rotornet_ctrl.dynamics.flutter import flutter_along, flutter_map
    from rotornet_ctrl.flight_cases import case_trajectory, check_case
    from rotornet_ctrl.net import STANDARD_NET

    hs = _ints(args.harmonics, "--harmonics")
    cone = _floats(args.map_coning, "--map-coning")
    adv = _floats(args.map_advance, "--map-advance")
    if check_case(args.case) == "default":
        raise ValueError("CASE = 'default' has no trajectory; allowed: an entry case "
                         "(cr247-fig17 ...) or a .toml case file")
    rotor = entry.load_case(args.case).rotor
    bR = rotor.hub_radius_over_R if rotor.hub_radius_over_R is not None \
        else STANDARD_NET.hub_radius_over_R
    design = dataclasses.replace(STANDARD_NET, hub_radius_over_R=float(bR))
    res = case_trajectory(args.case)
    along = flutter_along(res, float(rotor.radius), hs, design, n_points=args.points,
                          n_shapes=args.shapes)
    fm = flutter_map(cone, adv, hs, design, n_shapes=args.shapes)
    out = {"case": args.case, "hub_radius_over_R": float(bR), "harmonics": hs,
           "pressure_model": "newtonian", "hub": "held", "along": along, "map": fm.as_dict()}
    if args.json:
        emit_json(out)
    else:
        print(f"net flutter, case {args.case} (b/R = {bR:.4g}, hub held, Newtonian pressure "
              f"and damping), harmonics {hs}")
        print(f"{'t (s)':>8} {'beta_b':>7} {'u/OmR':>7} {'growth/Omega':>13} {'n':>3}")
        for t, b, mu, g, n in zip(along["t_s"], along["coning_deg"], along["advance_ratio"],
                                  along["margin"], along["critical_harmonic"], strict=True):
            print(f"{t:>8.2f} {b:>7.2f} {mu:>7.2f} {g:>13.3e} {n:>3}")
        print("along the entry: " + ("stable" if along["stable_throughout"] else "UNSTABLE"))
        print("map: largest growth rate / Omega (rows coning deg, columns u/(Omega R))")
        print(f"{'':>8}" + "".join(f"{m:>12.4g}" for m in adv))
        for i, c in enumerate(cone):
            print(f"{c:>8.3g}" + "".join(f"{g:>12.3e}" for g in fm.margin[i]))
    return verdict_exit(args, along["stable_throughout"])
