"""``rotornet materials``: the fibre strength tables (CR-247 Section VIII, Figs 31-32).

The report's own curves are not in its text; these tables are approximations,
each with its source and confidence tag (see :mod:`rotornet_ctrl.materials`).
"""

COMMAND = "materials"
HELP = ("list the fibre materials: density, zero-strength temperature, optimum of the "
        "temperature-weight parameter, sources")


def add_arguments(p):
    from rotornet_ctrl.cli._common import bounded_quantity

    p.add_argument("--temperature", default=None,
                   type=bounded_quantity("degF", "K", "temperature", -459.67, 1e5, lo_open=True),
                   help="also give each strength at this temperature (bare number: degF)")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")


def run(args):
    from rotornet_ctrl.cli._common import check_result, emit_json
    from rotornet_ctrl.units import both_units
    from rotornet_ctrl.materials import MATERIALS

    items = []
    for m in MATERIALS.values():
        t_opt = m.optimum_temperature()
        d = {"name": m.name, "density_kg_m3": m.density}
        both_units(d, "zero_strength_temperature", m.zero_strength_temperature, "K", "degF")
        both_units(d, "optimum_temperature", t_opt, "K", "degF")
        both_units(d, "ultimate_strength_at_optimum", m.ultimate_strength(t_opt), "Pa", "ksi")
        both_units(d, "ultimate_strength_room", m.ultimate_strength(m.table_start_temperature),
                   "Pa", "ksi")
        if args.temperature is not None:
            if args.temperature <= m.zero_strength_temperature:
                both_units(d, "ultimate_strength", m.ultimate_strength(args.temperature), "Pa",
                           "ksi")
            else:
                d["ultimate_strength_Pa"] = 0.0
                d["ultimate_strength_ksi"] = 0.0
                d["above_zero_strength_temperature"] = True
        d["source"] = m.source
        items.append(d)
    if args.json:
        emit_json({"materials": items})
        return 0
    check_result(items, "materials")
    print(f"{'material':<12s} {'density':>8s} {'zero str.':>10s} {'optimum':>9s} "
          f"{'s_ult(opt)':>11s}" + (f" {'s_ult(T)':>9s}" if args.temperature else ""))
    print(f"{'':<12s} {'kg/m^3':>8s} {'degF':>10s} {'degF':>9s} {'ksi':>11s}"
          + (f" {'ksi':>9s}" if args.temperature else ""))
    for d in items:
        line = (f"{d['name']:<12s} {d['density_kg_m3']:>8.0f} "
                f"{d['zero_strength_temperature_degF']:>10.0f} "
                f"{d['optimum_temperature_degF']:>9.0f} "
                f"{d['ultimate_strength_at_optimum_ksi']:>11.1f}")
        if args.temperature is not None:
            line += f" {d['ultimate_strength_ksi']:>9.1f}"
        print(line)
    return 0
