"""``rotornet size``: Rotornet radius, weight fraction and thickness (CR-247 eqs 35-61).

Programs: ``constant-margin`` (eqs 41-45, beta_tau = 25 deg), ``constant-stress``
(eqs 50-53, beta_N = 30 deg) and ``glide`` (equilibrium glide, eqs 54-58, beta =
30 deg unless ``--coning-angle``).  Bare numbers are in the report's units (lb,
ft/s, degF); units may be written ("4000 lb", "13.7 km/s", "1172 K").
"""

import math

COMMAND = "size"
HELP = ("size a Rotornet (Section VII): radius, rotor weight fraction, thickness, for "
        "constant-margin, constant-stress or equilibrium-glide operation")


def add_arguments(p):
    from rotornet_ctrl.cli._common import bounded_quantity, quantity, real
    from rotornet_ctrl.materials import MATERIALS
    from rotornet_ctrl.sizing import PROGRAMS

    p.add_argument("--weight", required=True, type=quantity("lbf", "N", "weight"),
                   help="payload weight W (bare number: lb)")
    p.add_argument("--velocity", required=True, type=quantity("ft/s", "m/s", "velocity"),
                   help="entry velocity u_i, or the glide speed (bare number: ft/s)")
    p.add_argument("--load-factor", required=True, type=real("load_factor", 0.0, 1e4, lo_open=True),
                   help="maximum load factor N_N (ballistic) or N (glide), in g")
    p.add_argument("--temperature", required=True,
                   type=bounded_quantity("degF", "K", "temperature", -459.67, 1e5, lo_open=True),
                   help="maximum rim temperature (bare number: degF)")
    p.add_argument("--material", required=True,
                   help=f"fibre: one of {', '.join(MATERIALS)}")
    p.add_argument("--safety-factor", required=True, type=real("safety_factor", 1.0, 100.0),
                   help="safety factor on the ultimate strength (>= 1)")
    p.add_argument("--program", default="constant-margin", choices=PROGRAMS,
                   help="operating program (default constant-margin)")
    p.add_argument("--cd", type=real("cd", 0.0, 100.0, lo_open=True),
                   default=1.75, help="drag coefficient (default 1.75)")
    p.add_argument("--eps-vf", type=real("eps_vf", 0.0, 100.0, lo_open=True), default=1.4,
                   help="emissivity times view factor (default 1.4)")
    p.add_argument("--coning-angle", default=None,
                   type=bounded_quantity("deg", "deg", "coning_angle", 0.0, 90.0, lo_open=True,
                                         hi_open=True),
                   help="hub coning at the design point (deg; defaults 25/30/30 by program)")
    p.add_argument("--material-temperature",
                   type=bounded_quantity("degF", "K", "material_temperature", -459.67, 1e5,
                                         lo_open=True),
                   default=None,
                   help="temperature of the working stress if not --temperature (degF)")
    p.add_argument("--scale-height", type=quantity("ft", "m", "scale_height"), default=None,
                   help="scale height, for the ballistic entry angle (eq 32) (bare number: ft)")
    p.add_argument("--surface-density", type=quantity("slug/ft^3", "kg/m^3", "surface_density"),
                   default=None, help="surface density, for the altitude (bare number: slug/ft^3)")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")


def result_dict(res, weight):
    """Both-unit dictionary of a :class:`~rotornet_ctrl.sizing.RotorSize`."""
    from rotornet_ctrl import units as u
    from rotornet_ctrl.units import both_units

    out = {"program": res.program, "material": res.material,
           "safety_factor": res.safety_factor}
    both_units(out, "weight", weight, "N", "lb")
    both_units(out, "temperature", res.temperature, "K", "degF")
    both_units(out, "material_temperature", res.material_temperature, "K", "degF")
    both_units(out, "radius", res.radius, "m", "ft")
    out["weight_fraction"] = float(res.weight_fraction)
    both_units(out, "rotor_weight", res.rotor_weight, "N", "lb")
    both_units(out, "thickness", res.thickness, "m", "in")
    both_units(out, "effective_thickness", res.effective_thickness, "m", "in")
    out["fibre_area_m2"] = float(res.fibre_area)
    out["fibre_area_in2"] = float(res.fibre_area / u.INCH**2)
    both_units(out, "working_stress", res.working_stress, "Pa", "ksi")
    both_units(out, "specific_strength", res.specific_strength, "m", "ft")
    both_units(out, "coning_angle", res.coning_angle, "rad", "deg")
    both_units(out, "coning_angle_at_max_temperature", res.coning_angle_at_max_temperature,
               "rad", "deg")
    if res.coning_angle_at_max_deceleration is not None:
        both_units(out, "coning_angle_at_max_deceleration",
                   res.coning_angle_at_max_deceleration, "rad", "deg")
    out["load_factor_g"] = float(res.load_factor)
    out["load_factor_at_max_temperature_g"] = float(res.load_factor_at_max_temperature)
    both_units(out, "heating_rate", res.heating_rate, "W_m2", "btu_ft2_s")
    both_units(out, "density", res.density, "kg_m3", "slug_ft3")
    both_units(out, "velocity_at_max_temperature", res.velocity_at_max_temperature, "m_s",
               "ft_s")
    out["load_density_N_m3"] = float(res.load_density)
    out["load_density_lb_ft3"] = float(res.load_density * u.FT**3 / u.LBF)
    both_units(out, "rope_length", res.rope_length, "m", "ft")
    if res.lift_to_drag is not None:
        out["lift_to_drag"] = float(res.lift_to_drag)
        out["velocity_ratio_squared"] = float(res.velocity_ratio_squared)
    if res.entry_angle is not None:
        both_units(out, "entry_angle", res.entry_angle, "rad", "deg")
    if res.altitude is not None:
        both_units(out, "altitude", res.altitude, "m", "ft")
    return out


def run(args):
    from rotornet_ctrl.cli._common import check_result, emit_json
    from rotornet_ctrl.sizing import size_rotor

    beta = None if args.coning_angle is None else math.radians(args.coning_angle)
    res = size_rotor(args.weight, args.velocity, args.load_factor, args.temperature,
                     args.material, args.safety_factor, program=args.program,
                     drag_coefficient=args.cd, eps_vf=args.eps_vf, coning_angle=beta,
                     scale_height=args.scale_height, surface_density=args.surface_density,
                     material_temperature=args.material_temperature)
    if res.outside_model:
        from rotornet_ctrl.errors import ComputationError

        raise ComputationError(res.outside_model)
    out = result_dict(res, args.weight)
    if args.json:
        emit_json(out)
        return 0
    check_result(out)
    print(f"Rotornet sizing, {res.program} (CR-247 Section VII), {res.material} SF "
          f"{res.safety_factor:g}")
    rows = [
        ("radius", "radius", "ft", "m"),
        ("rotor weight", "rotor_weight", "lb", "N"),
        ("thickness (sq. pack)", "thickness", "in", "m"),
        ("working stress", "working_stress", "ksi", "Pa"),
        ("coning at max temp", "coning_angle_at_max_temperature", "deg", "rad"),
        ("heating rate", "heating_rate", "btu_ft2_s", "W_m2"),
        ("density", "density", "slug_ft3", "kg_m3"),
        ("rope length (eq 61)", "rope_length", "ft", "m"),
    ]
    print(f"{'weight fraction':<22s} {out['weight_fraction']:>12.5g}")
    for label, key, ru, su in rows:
        a, b = out[f"{key}_{ru}"], out[f"{key}_{su}"]
        print(f"{label:<22s} {a:>12.5g} {ru:<10s} {b:>12.5g} {su}")
    if "lift_to_drag" in out:
        print(f"{'L/D (eq 55)':<22s} {out['lift_to_drag']:>12.5g}")
    if "altitude_ft" in out:
        a, b = out["altitude_ft"], out["altitude_m"]
        print(f"{'altitude':<22s} {a:>12.5g} {'ft':<10s} {b:>12.5g} m")
    return 0
