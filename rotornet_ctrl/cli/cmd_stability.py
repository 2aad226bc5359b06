"""``rotornet stability CASE``: the modes of one flight condition.

The net model is ``--net-model`` (default
:data:`rotornet_ctrl.augmentation.DEFAULT_NET_MODEL`, the membrane net;
``rigid``: the 8-DOF model's rigid cone, the report's reading); the first output line
names the one used.

CASE fixes the flight condition through the case service
(:func:`rotornet_ctrl.flight_cases.case_condition`, the same for every command):

``default``
    ``dynamics.FlightCondition.report_default()``: the report's nominal vehicle
    and flight condition (see that constructor for its sources).
a built-in entry case (``cr247-fig17`` ...) or a ``.toml`` case file
    the case's entry (its own program, or ``--program``) is flown and the
    condition at ``--at`` (default the peak deceleration, the largest column load
    on the payload) is frozen with ``dynamics.FlightCondition.from_trajectory_point``:
    coning, spin and speed from the trajectory, dynamic pressure and deceleration
    from the linear model's own equilibrium (printed beside the trajectory's: they
    differ, another net model), the vehicle from the case (mass, net mass,
    radius) with report_default's assumptions scaled to it
    (:func:`rotornet_ctrl.flight_cases.case_vehicle`).

The options then change one field each (the rest held): ``--beta`` the coning
angle (deg), ``--spin`` the spin rate (rpm), ``--cg-height`` the payload cg height
above the hub plane and ``--hub-radius`` the hub radius, both as fractions of the
net radius R when bare numbers ("0.05") or as lengths with a unit ("3 ft", "1 m")
- the meaning every analysis command gives them (:mod:`rotornet_ctrl.cli._case_options`).

The verdict (``stable``, ``unstable_modes``) is :mod:`rotornet_ctrl.stability.verdict`'s:
every root but the ignorable lateral position's exact zero must have Re < 0.
``--fail-unstable`` makes an unstable verdict exit with status 3.

``--gains FILE`` closes the gyro/actuator augmentation loop of
:mod:`rotornet_ctrl.augmentation` with the gains of a TOML gains file
(:func:`rotornet_ctrl.augmentation.gains_file.read_gains`, as ``rotornet tune
--out`` writes it): the modes shown are then the closed-loop modes of the
augmented vehicle, each named after the open-loop mode it grows from as |A|
rises from 0 (:func:`rotornet_ctrl.augmentation.plant.closed_loop_modes`), with
the shape of the closed-loop eigenvector.  ``eigenvalues`` are then the roots of
the real augmented system (:func:`rotornet_ctrl.augmentation.plant.
augmented_state_space`), ``eigenvalues_complex_form`` those of the complex
closed loop, and ``open_loop_eigenvalues`` the real roots without the loop.
With the stiff actuator at zero gain the loop is not the open loop: the hub is
held on the payload (its tilt and rate are no states); with the series actuator
at zero gain and k_s, c_s equal to the vehicle's own hub spring and damper it is.

A case whose payload spins with the rotor (``[spin_control] payload_spins_with_rotor``,
``cr247-mars``) is analysed with ``--net-model membrane`` only, with the payload's
gyroscopic term (:mod:`rotornet_ctrl.flight_cases`); the rigid-net 8-DOF model (despun
payload) and ``--gains`` (the loop on a despun payload) refuse it (exit 2).

``--net-tilt {rigid,flap}`` picks the kinematics of the net's tilt mode
(``dynamics.FlightCondition.net_tilt``, ``derivations/README.md`` "Review"):
``rigid`` (default), the (nearly) rigid tilt of the cone relative to the hub that
CR-247 Section IX describes; ``flap``, generators flapping about their hinge
tangents only (the earlier model, for comparison).  The JSON records it.
"""

import math

from rotornet_ctrl.augmentation import DEFAULT_NET_MODEL

COMMAND = "stability"
HELP = (f"modes of a flight condition (--net-model, default {DEFAULT_NET_MODEL}; rigid: the "
        "8-DOF linear model): frequencies, damping, shapes, named spiral/nutation/net "
        "flapping/hub modes")


def add_arguments(p):
    """Register the subcommand's arguments on parser ``p``."""
    from rotornet_ctrl.cli import _case_options as co

    co.add_case_argument(p, "frozen at --at (default its peak deceleration)")
    co.add_point_argument(p, "peak-deceleration")
    co.add_program_argument(p)
    p.add_argument("--beta", metavar="DEG", default=None,
                   help="coning angle (deg); q and deceleration are rebalanced")
    p.add_argument("--spin", metavar="RPM", default=None, help="spin rate (rpm, or '30 rad/s')")
    co.add_vehicle_arguments(p)
    p.add_argument("--gains", metavar="FILE", default=None,
                   help="TOML gains file (rotornet tune --out): show the closed-loop modes "
                        "of the augmented vehicle (gyro -> gain -> hub-tilt actuator)")
    co.add_fail_unstable_argument(p)
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")


def condition_for(args):
    """Build the FlightCondition of the options (case service, then --beta/--spin).

    Changed coning or spin rate are rebalanced (``FlightCondition.rebalanced``): the
    dynamic pressure and deceleration are solved again for the new cone.

    Returns
    -------
    (FlightCondition, rotornet_ctrl.flight_cases.CaseSource, str)
        The condition, where it came from, and a note on the changes ("" if none).
    """
    from rotornet_ctrl import _validate as v
    from rotornet_ctrl import flight_cases
    from rotornet_ctrl import units as u
    from rotornet_ctrl.cli import _case_options as co

    cond, src = flight_cases.case_condition(args.case, at=co.point(args), program=args.program,
                                            net_tilt=args.net_tilt, net_model=co.net_model(args),
                                            **co.vehicle_changes(args))
    changes = {}
    if args.beta is not None:
        deg = v.check_range("beta", math.degrees(u.parse_quantity(args.beta, "deg", "rad",
                                                                  "beta")),
                            0.0, 60.0, "deg", lo_open=True)
        changes["coning"] = math.radians(deg)
    if args.spin is not None:
        changes["spin_rate"] = v.check_positive(
            "spin", u.parse_quantity(args.spin, "rpm", "rad/s", "spin"), "rad/s")
    note = ""
    if changes:
        cond = cond.rebalanced(**changes)
        note = " with " + ", ".join(sorted(changes)) + " changed (rebalanced)"
    return cond, src, note


def gains_dict(gains):
    """JSON-ready dict of the gains as read (|A| rad/rad, phase deg, k_s, c_s, lag s)."""
    ks = None if gains.ks is None else float(gains.ks)
    cs = None if gains.cs is None else float(gains.cs)
    return {"actuator": gains.actuator, "gain": float(gains.gain),
            "phase_deg": math.degrees(gains.phase), "ks": ks, "cs": cs,
            "ks_N_m_per_rad": ks, "cs_N_m_s_per_rad": cs, "gyro_lag_s": float(gains.gyro_lag)}


def run(args):
    """Run the subcommand; return the exit code (3: unstable with --fail-unstable)."""
    from rotornet_ctrl.cli import _case_options as co
    from rotornet_ctrl.cli._common import emit_json
    from rotornet_ctrl.stability import rotornet as rn

    gains = None
    if args.gains is not None:
        from rotornet_ctrl.augmentation.gains_file import read_gains

        # read first: a bad file is bad input (ValueError, exit 2) before any work
        gains = read_gains(args.gains)
        from rotornet_ctrl.flight_cases import check_loop_case

        check_loop_case(args.case)   # the loop is modelled on a despun payload
    cond, src, note = condition_for(args)
    scheduled = False
    if gains is not None:
        from rotornet_ctrl.augmentation.tuning import GainSchedule, gains_at

        # a scheduled gains file: its gains at this condition (one function, gains_at)
        scheduled = isinstance(gains, GainSchedule)
        gains = gains_at(gains, cond)
    if co.net_model(args) == "membrane":
        from rotornet_ctrl.cli._membrane_stability import run_membrane

        return run_membrane(args, cond, src, note, gains)
    res = rn.analyse(cond)
    out = {"case": args.case, "net_model": "rigid"}
    co.condition_json(out, cond, src)
    out["condition_source"] += note

    def pairs(zs):
        return [[float(z.real), float(z.imag)] for z in zs]

    if gains is None:
        eig, eig_c, modes, agree = (res.eigenvalues, res.eigenvalues_complex_form, res.modes,
                                    res.forms_agree)
        verdict = res.verdict
        unstable = [m.name for m in res.unstable]
    else:
        from rotornet_ctrl.augmentation.analysis import closed_loop_analysis

        cla = closed_loop_analysis(cond, gains, net_model="rigid")
        eig, eig_c, modes, agree = (cla["eigenvalues"], cla["eigenvalues_complex_form"],
                                    cla["modes"], cla["forms_agree"])
        # the one verdict (stability.verdict), from the closed-loop roots; the modes
        # of the growing roots are listed by root, whatever their label
        verdict = cla["closed_loop"].verdict
        unstable = [m.name for m in cla["closed_loop"].unstable]
        out["gains_file"] = str(args.gains)
        out["gains"] = gains_dict(gains)
        out["gains_scheduled"] = scheduled
    out["eigenvalues"] = pairs(eig)
    out["eigenvalues_complex_form"] = pairs(eig_c)
    out["forms_agree_per_s"] = agree
    out["modes"] = [m.as_dict() for m in modes]
    out["unstable_modes"] = unstable
    out["stable"] = verdict.stable
    out["max_growth_rate_per_s"] = verdict.max_growth_rate_per_s
    if gains is not None:
        out["open_loop_eigenvalues"] = pairs(res.eigenvalues)
        out["open_loop_eigenvalues_complex_form"] = pairs(res.eigenvalues_complex_form)
        out["open_loop_unstable_modes"] = [m.name for m in res.unstable]
        out["open_loop_stable"] = res.stable
        out["closed_loop_stable"] = verdict.stable
    code = co.verdict_exit(args, verdict.stable)
    if args.json:
        emit_json(out)
        return code
    print(f"Rotornet modes, {co.model_words('rigid')}: {args.case}")
    for line in co.condition_lines(out):
        print(line)
    if gains is not None:
        extra = ("" if gains.ks is None else
                 f", k_s {gains.ks:.4g} N m/rad, c_s {gains.cs:.4g} N m s/rad")
        print(f"  closed loop ({args.gains}): {gains.actuator} actuator, |A| {gains.gain:.4g} "
              f"rad/rad, phase {out['gains']['phase_deg']:.2f} deg{extra}, gyro lag "
              f"{gains.gyro_lag:.3g} s")
        print("  open loop unstable: " + (", ".join(out["open_loop_unstable_modes"]) or "none"))
    print(f"  {'mode':28s} {'growth 1/s':>11s} {'freq /rev':>10s} {'freq rad/s':>11s} "
          f"{'zeta':>8s} {'whirl':>9s}  t2 or t1/2 (s)")
    for m in modes:
        t = (f"doubles {m.time_to_double_s:.3g}" if m.time_to_double_s
             else (f"halves {m.time_to_half_s:.3g}" if m.time_to_half_s else "neutral"))
        fpr = "-" if m.frequency_per_rev is None else f"{m.frequency_per_rev:.4f}"
        print(f"  {m.name:28s} {m.growth_rate_per_s:11.4g} {fpr:>10s} {m.frequency_rad_s:11.4g} "
              f"{m.damping_ratio:8.4f} {m.whirl:>9s}  {t}")
    print(("  stable" if verdict.stable else "  UNSTABLE: " + ", ".join(unstable))
          + f" (largest growth rate {verdict.max_growth_rate_per_s:.4g} 1/s, the ignorable "
            "lateral position's zero left out)")
    return code
