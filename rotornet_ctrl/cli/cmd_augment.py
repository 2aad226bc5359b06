"""``rotornet augment CASE --gain G --phase DEG [--ks K --cs C]``: closed-loop modes.

CASE fixes the flight condition through the case service, as for every analysis
command (:func:`rotornet_ctrl.flight_cases.case_condition`): ``default`` is
``dynamics.FlightCondition.report_default()``; an entry case (built-in or ``.toml``)
is flown (its own program, or ``--program``) with its own vehicle and frozen at
``--at``: its peak deceleration (default), ``spiral`` (the report's spiral-only point,
where the rigid cone finds it unstable through the spiral alone, whichever
``--net-model`` analyses it) or a time in s.  ``--cg-height``/``--hub-radius`` change the
vehicle (bare: fraction of the net radius; or a length with a unit).  The loop:
attitude gyro -> A = |A| e^{i phi} -> actuator tilting the hub relative to the
payload; stiff actuator by default, the series spring/damper compliance (Fig 39)
with --ks/--cs (bare N*m/rad, N*m*s/rad).  Phase is positive in the spin direction
(+90 deg: the hub tilted 90 deg ahead of the error in the sense of the spin).
--gains FILE reads the loop from a gains file written by ``rotornet tune``.
``--net-tilt {rigid,flap}`` picks the net-tilt kinematics (default rigid);
``--net-model`` picks the model the loop closes on (``augmentation.plant.loop_plant``):
the membrane net by default (:data:`rotornet_ctrl.augmentation.DEFAULT_NET_MODEL`),
``rigid`` the report's rigid cone.  The
verdict is :mod:`rotornet_ctrl.stability.verdict`'s; ``--fail-unstable`` exits 3
when it is unstable.  Option meanings: :mod:`rotornet_ctrl.cli._case_options`.
"""

import math

COMMAND = "augment"
HELP = "closed-loop modes with the gyro/actuator stability augmentation (Figs 38-39)"


def add_arguments(p):
    """Register the options."""
    from rotornet_ctrl.cli import _case_options as co

    co.add_case_argument(p, "frozen at --at (default its peak deceleration)")
    co.add_loop_arguments(p)
    co.add_point_argument(p, "peak-deceleration")
    co.add_program_argument(p)
    co.add_vehicle_arguments(p)
    co.add_fail_unstable_argument(p)
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")


def gains_json(out, g):
    """Add the gain keys (both unit systems) to a JSON dict."""
    from rotornet_ctrl import units as u

    out["actuator"] = g.actuator
    out["gain"] = g.gain
    out["phase_deg"] = math.degrees(g.phase)
    out["phase_rad"] = g.phase
    out["ks"] = g.ks
    out["cs"] = g.cs
    if g.ks is not None:
        out["ks_N_m_per_rad"] = g.ks
        out["ks_ft_lbf_per_rad"] = g.ks / (u.LBF * u.FT)
        out["cs_N_m_s_per_rad"] = g.cs
        out["cs_ft_lbf_s_per_rad"] = g.cs / (u.LBF * u.FT)
    out["gyro_lag_s"] = g.gyro_lag
    out["servo_lag_s"] = g.servo_lag
    return out


def run(args):
    """Print the closed-loop modes; return the exit code (3: unstable with --fail-unstable)."""
    from rotornet_ctrl import flight_cases
    from rotornet_ctrl.augmentation import plant as ap
    from rotornet_ctrl.cli import _case_options as co
    from rotornet_ctrl.cli._common import emit_json

    g = co.gains_from_args(args)
    flight_cases.check_loop_case(args.case)   # the loop is modelled on a despun payload
    cond, src = flight_cases.case_condition(args.case, at=co.point(args), program=args.program,
                                            net_tilt=args.net_tilt, net_model=co.net_model(args),
                                            **co.vehicle_changes(args))
    from rotornet_ctrl.augmentation.tuning import gains_at

    g = gains_at(g, cond)  # a scheduled gains file: its gains at this condition
    model = co.net_model(args)
    res = ap.closed_loop_modes(cond, g, net_model=model)
    out = {"case": args.case}
    co.condition_json(out, cond, src)
    out["net_model"] = model
    if model == "membrane":
        from rotornet_ctrl.cli._membrane_stability import membrane_condition_json

        membrane_condition_json(out, cond)
    gains_json(out, g)
    out["stable"] = res.stable
    out["unstable_modes"] = [m.name for m in res.unstable]
    out["worst_damping_ratio"] = res.worst_damping_ratio
    out["max_growth_rate_per_s"] = res.max_growth_rate
    out["open_loop_max_growth_rate_per_s"] = res.open_loop_max_growth_rate
    ol = ap.open_loop(cond, model)
    out["open_loop_stable"] = ol.stable
    out["open_loop_eigenvalues_complex_form"] = [[float(z.real), float(z.imag)]
                                                 for z in ol.eigenvalues_complex_form]
    out["eigenvalues_complex_form"] = [[float(z.real), float(z.imag)] for z in res.eigenvalues]
    out["modes"] = [m.as_dict() for m in res.modes]
    code = co.verdict_exit(args, res.stable)
    if args.json:
        emit_json(out)
        return code
    print(f"Augmented Rotornet, {co.model_words(model)}: {args.case}")
    for line in co.condition_lines(out):
        print(line)
    extra = "" if g.ks is None else f", k_s {g.ks:.4g} N m/rad, c_s {g.cs:.4g} N m s/rad"
    print(f"  {g.actuator} actuator, |A| {g.gain:.4g}, phase {math.degrees(g.phase):.2f} deg"
          f"{extra}, gyro lag {g.gyro_lag:.3g} s")
    print(f"  {'mode (from open loop)':30s} {'growth 1/s':>11s} {'freq rad/s':>11s} "
          f"{'freq /rev':>10s} {'zeta':>8s}")
    for m in res.modes:
        print(f"  {m.name:30s} {m.growth_rate_per_s:11.4g} {m.frequency_rad_s:11.4g} "
              f"{m.frequency_per_rev:10.4f} {m.damping_ratio:8.4f}")
    verdict = "stable" if res.stable else "UNSTABLE: " + ", ".join(out["unstable_modes"])
    print(f"  {verdict}; worst damping ratio {res.worst_damping_ratio:.4f}, largest growth "
          f"{res.max_growth_rate:.4g} 1/s (open loop {res.open_loop_max_growth_rate:.4g} 1/s)")
    return code
