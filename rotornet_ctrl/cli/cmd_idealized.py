"""``rotornet idealized``: Table 2's idealized ballistic entry (CR-247 eqs 29-34).

Allen-Eggers closed forms: exponential atmosphere, constant C_D and flight-path
angle, no gravity or curvature; rim heating K = 18e-9 (eq 12) and
eps(VF) = 1.4 (eq 9) unless changed.  Bare numbers are in the report's units
(lb, ft^2, ft/s, deg, ft); units may be written ("8900 N", "7.9 km/s").
"""

import math

from rotornet_ctrl import _validate as v

COMMAND = "idealized"
HELP = ("idealized ballistic entry (Table 2): temperature, velocity and deceleration at "
        "maximum temperature and at maximum deceleration")


def add_arguments(p):
    from rotornet_ctrl.cli._common import bounded_quantity, quantity, real

    p.add_argument("--weight", required=True, type=quantity("lbf", "N", "weight"),
                   help="vehicle weight W (bare number: lb)")
    p.add_argument("--area", required=True, type=quantity("ft^2", "m^2", "area"),
                   help="flat-disk area A (bare number: ft^2)")
    p.add_argument("--cd", required=True,
                   type=real("cd", 0.0, 100.0, lo_open=True), help="constant drag coefficient C_D")
    p.add_argument("--velocity", required=True, type=quantity("ft/s", "m/s", "velocity"),
                   help="entry velocity u_i (bare number: ft/s)")
    p.add_argument("--angle", required=True,
                   type=bounded_quantity("deg", "deg", "angle", 0.0, 90.0, lo_open=True),
                   help="entry angle below the horizontal, (0, 90] (bare number: deg)")
    p.add_argument("--scale-height", required=True,
                   type=quantity("ft", "m", "scale_height"),
                   help="atmospheric scale height h_s (bare number: ft)")
    p.add_argument("--radius", type=quantity("ft", "m", "radius"), default=None,
                   help="radius in the heating law (default sqrt(A/pi); bare number: ft)")
    p.add_argument("--eps-vf", type=real("eps_vf", 0.0, 100.0, lo_open=True), default=1.4,
                   help="emissivity times view factor (default 1.4, eq 9)")
    p.add_argument("--surface-density", type=quantity("slug/ft^3", "kg/m^3", "surface_density"),
                   default=None,
                   help="surface density of the exponential atmosphere, for altitudes "
                        "(bare number: slug/ft^3)")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")


def run(args):
    from rotornet_ctrl.cli._common import check_result, emit_json
    from rotornet_ctrl.sizing import idealized_ballistic, idealized_summary

    angle = v.check_range("angle", args.angle, 0.0, 90.0, "deg", lo_open=True)
    cd = v.check_positive("cd", args.cd)
    r = idealized_ballistic(args.weight, args.area, cd, args.velocity, math.radians(angle),
                            args.scale_height, radius=args.radius, eps_vf=args.eps_vf,
                            surface_density=args.surface_density)
    out = idealized_summary(r, args.weight, args.area, cd, args.velocity, math.radians(angle),
                            args.scale_height, args.eps_vf)
    if args.json:
        emit_json(out)
        return 0
    check_result(out)
    print("Idealized ballistic entry (CR-247 Table 2; exponential atmosphere, constant C_D)")
    rows = [
        ("max temperature", "max_temperature", "degF", "K"),
        ("  velocity", "velocity_at_max_temperature", "ft_s", "m_s"),
        ("  deceleration", "deceleration_at_max_temperature", "g", "m_s2"),
        ("  heating rate", "max_heating_rate", "btu_ft2_s", "W_m2"),
        ("  density", "density_at_max_temperature", "slug_ft3", "kg_m3"),
        ("max deceleration", "max_deceleration", "g", "m_s2"),
        ("  velocity", "velocity_at_max_deceleration", "ft_s", "m_s"),
        ("  temperature", "temperature_at_max_deceleration", "degF", "K"),
        ("  density", "density_at_max_deceleration", "slug_ft3", "kg_m3"),
    ]
    if "altitude_at_max_temperature_ft" in out:
        rows.insert(5, ("  altitude", "altitude_at_max_temperature", "ft", "m"))
        rows.append(("  altitude", "altitude_at_max_deceleration", "ft", "m"))
    for label, key, ru, su in rows:
        a, b = out[f"{key}_{ru}"], out[f"{key}_{su}"]
        print(f"{label:<20s} {a:>12.5g} {ru:<10s} {b:>12.5g} {su}")
    return 0
