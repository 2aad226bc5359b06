"""``rotornet tune CASE [--out gains.toml] [--json]``: tune the augmentation loop.

The flight conditions are points of CASE's entry (the case service,
:func:`rotornet_ctrl.flight_cases.case_condition_set`: the case's vehicle and its own
program unless ``--program``; ``cr247-fig17`` in the report) from the rise of the
deceleration to the end of the critical heating and deceleration
(:func:`rotornet_ctrl.flight_cases.trajectory_window`); ``default`` tunes for the
single report-default condition.
The loop (stiff, or series spring/damper with ``--actuator series``, the default)
is tuned to maximise the worst damping ratio over every mode of every condition
within the stated bounds, and written to a gains TOML file that
``rotornet augment --gains`` and the simulator read.  ``--net-tilt {rigid,flap}``
picks the net-tilt kinematics (default rigid); the JSON records it.  ``--net-model``
is the model tuned on (default :data:`rotornet_ctrl.augmentation.DEFAULT_NET_MODEL`, the
membrane net; ``rigid`` the report's rigid cone, which the report's delivered design
uses and ``rotornet fly`` flies); the JSON and the gains file's comment name it.  ``--schedule N``
alone tunes the schedule on the samples and is guaranteed only there (never worse than
the fixed set on them); the JSON's ``schedule.between_samples`` states what it does at
the midpoints between them at the nominal and +-20 % cg heights (it can overfit: worse
than the fixed set there).  ``--hold`` tunes it
along the window at the nominal and +-20 % cg heights with exchange steps on a dense
grid and delivers it only if it dominates the fixed set there
(:func:`rotornet_ctrl.augmentation.verification.design_for_entry`).  The verdict
(``all_stable``, :mod:`rotornet_ctrl.stability.verdict` at every condition) does not
change the exit status unless ``--fail-unstable`` is given: then a result that is not
stable at every condition exits with status 3 (the gains file is still written).
Option meanings (bare ``--moment-authority`` in N*m/rad, ``--cg-height`` as h/R):
:mod:`rotornet_ctrl.cli._case_options`.
"""

import math

import numpy as np

COMMAND = "tune"
HELP = "tune |A|, phase, k_s, c_s for the worst-case damping along an entry; write gains.toml"


def add_arguments(p):
    """Register the options."""
    from rotornet_ctrl.cli._common import integer, quantity, real

    from rotornet_ctrl.cli import _case_options as co

    co.add_case_argument(p, "tuned over --points conditions along its entry")
    p.add_argument("--out", default=None, help="gains file to write (e.g. gains.toml)")
    p.add_argument("--actuator", choices=("series", "stiff"), default="series")
    p.add_argument("--objective", choices=("damping", "real_part"), default="damping")
    p.add_argument("--points", type=integer("points", 1, 500),
                   default=None, help="flight conditions along the entry, 1..500 (default 12; "
                                      "refused with CASE 'default')")
    p.add_argument("--gain-max", type=real("gain_max", 0.0, 1e3, lo_open=True),
                   default=None, help="largest |A| (rad/rad)")
    p.add_argument("--moment-authority", type=quantity("N*m/radian", "N*m/radian",
                                                       "moment_authority"),
                   default=None, help="largest |A| k_s: bare N*m per rad of error (or with a "
                                      "unit, '1e5 ft*lbf/rad')")
    p.add_argument("--gyro-lag", type=quantity("s", "s", "gyro_lag"), default=0.0,
                   help="gyro lag time constant (s)")
    p.add_argument("--servo-lag", type=quantity("s", "s", "servo_lag"), default=0.0,
                   help="actuator servo time constant the design assumes (s; default 0: an "
                        "ideal servo; rotornet fly's servo is 0.02 s unless the gains file "
                        "states one; written to the gains file as servo_lag_s)")
    p.add_argument("--gain-tolerance", type=real("gain_tolerance", 1.0, 10.0), default=1.0,
                   help="robustness: score each design also at |A| x/÷ this factor (default 1: none)")
    p.add_argument("--phase-tolerance", type=quantity("deg", "rad", "phase_tolerance"), default=0.0,
                   help="robustness: score each design also at phase +- this (deg; default 0)")
    p.add_argument("--mild-only", action="store_true",
                   help="keep only the conditions whose hub-locked open loop doubles slower "
                        "than 3.5 s (drops the violent divergence, a design constraint: Fig 37)")
    p.add_argument("--schedule", type=integer("schedule", 0, 50), default=0, metavar="N",
                   help="also tune a schedule at N nodes (all together, from the fixed "
                        "optimum), compare it with the fixed set and write it")
    p.add_argument("--schedule-variable", default="speed_m_s",
                   choices=("speed_m_s", "dynamic_pressure_Pa", "coning_deg", "spin_rate_rad_s"),
                   help="scheduling variable read from the flight condition (default speed: "
                        "q, coning and spin all turn round inside the entry window)")
    p.add_argument("--hold", action="store_true",
                   help="with --schedule: tune at the nominal and +-20%% cg heights, add the "
                        "dense grid's conditions where the schedule does worse and re-tune, "
                        "deliver it only if it dominates the fixed set on the dense check "
                        "(else the fixed set), and check it in between "
                        "(verification.design_for_entry)")
    p.add_argument("--dense-check", type=integer("dense_check", 0, 100), default=0, metavar="K",
                   help="check the design (schedule if any, else the fixed set) on K x --points "
                        "conditions (K >= 5) at the nominal and +-20%% cg heights")
    co.add_program_argument(p)
    co.add_vehicle_arguments(p)
    co.add_fail_unstable_argument(p)
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")


def _between_samples(args, cset, schedule, fixed, changes):
    """The schedule and the fixed set at the midpoints in time of the tuning samples.

    A schedule tuned on samples alone (no ``--hold``) is only guaranteed on them; this
    is what it does between them, at the nominal cg height and the +-20 % ones
    (:data:`~rotornet_ctrl.augmentation.verification.CG_DISPERSION`), stated in the JSON.
    """
    from rotornet_ctrl.augmentation.verification import dense_check, dominates

    t = np.asarray(cset.points, float)
    mid = 0.5 * (t[:-1] + t[1:])
    kw = {"program": args.program, "net_tilt": args.net_tilt, "margins": False, "times": mid,
          "net_model": cset.plant.net_model}
    cs_ = dense_check(schedule, args.case, mid.size, **kw, **changes)
    cf_ = dense_check(fixed, args.case, mid.size, **kw, **changes)
    return {"n_conditions": int(mid.size), "t_s": [float(x) for x in mid],
            "cg_heights_m": list(cs_.cg_heights_m),
            "worst_damping_ratio_scheduled": cs_.worst_damping_ratio,
            "worst_damping_ratio_fixed": cf_.worst_damping_ratio,
            "worst_by_cg_scheduled": [float(z) for z in cs_.damping_ratio.min(axis=1)],
            "worst_by_cg_fixed": [float(z) for z in cf_.damping_ratio.min(axis=1)],
            "n_unstable_scheduled": cs_.n_unstable, "n_unstable_fixed": cf_.n_unstable,
            "schedule_dominates": dominates(cs_, cf_)}


def _where(detail):
    """One line for a condition's details (time and the analysed deceleration)."""
    if "t_s" not in detail:
        return f"condition {detail['index']} ({detail['deceleration_g']:.2f} g)"
    return (f"t = {detail['t_s']:.1f} s ({detail['deceleration_g']:.2f} g analysed, "
            f"{detail['trajectory_deceleration_g']:.2f} g on the trajectory)")


def run(args):
    """Tune, report and write the gains file; return the exit code."""
    from rotornet_ctrl import _validate as v
    from rotornet_ctrl._json import finite_or_null
    from rotornet_ctrl.augmentation import plant as ap
    from rotornet_ctrl.augmentation.gains_file import write_gains
    from rotornet_ctrl.augmentation.tuning import (
        compare_schedule,
        schedule_values,
        tune,
        tune_schedule,
    )
    from rotornet_ctrl.cli._common import emit_json
    from rotornet_ctrl.cli.cmd_augment import gains_json

    from rotornet_ctrl.cli import _case_options as co

    if args.dense_check:
        v.check_range("dense_check", args.dense_check, 5, 100)
    if args.hold and not args.schedule:
        raise ValueError("--hold tunes a schedule: give --schedule N (N >= 2) with it")
    from rotornet_ctrl.flight_cases import check_loop_case

    check_loop_case(args.case)   # the loop is modelled on a despun payload
    cset = ap.condition_set(args.case, n_points=args.points, program=args.program,
                            net_tilt=args.net_tilt, net_model=co.net_model(args),
                            **co.vehicle_changes(args))
    n_points = 12 if args.points is None else args.points  # the service's default
    if args.mild_only:
        cset = cset.mild_only()
    bounds = ap.default_bounds(cset.condition, gain_max=args.gain_max,
                               moment_authority=args.moment_authority, gyro_lag=args.gyro_lag,
                               servo_lag=args.servo_lag)
    res = tune(cset.plant, bounds, actuator=args.actuator, objective=args.objective,
               gain_tolerance=args.gain_tolerance, phase_tolerance=args.phase_tolerance)
    out = {"case": args.case, "condition_source": cset.description,
           "net_tilt": str(cset.condition.net_tilt), "net_model": cset.plant.net_model}
    out.update(cset.source.as_dict())
    gains_json(out, res.gains)
    out["worst_damping_ratio"] = res.worst_damping_ratio
    out["worst_condition"] = cset.label(res.worst_condition)
    out["all_stable"] = res.all_stable
    out["coarse_worst_damping_ratio"] = res.coarse_worst_damping_ratio
    out["score"] = res.score
    out["coarse_score"] = res.coarse_score
    out["conditions"] = [
        {**cset.label(i), "worst_damping_ratio": float(res.damping_ratio[i]),
         "max_growth_rate_per_s": float(res.growth_rate[i])}
        for i in range(len(res.damping_ratio))
    ]
    m = res.margins
    if m is not None:
        out["margins"] = {
            "gain_up_factor": finite_or_null(m.gain_up),
            "gain_down_factor": finite_or_null(m.gain_down),
            "gain_up_dB": finite_or_null(m.gain_up_db),
            "gain_down_dB": finite_or_null(m.gain_down_db),
            "phase_lead_deg": math.degrees(m.phase_lead),
            "phase_lag_deg": math.degrees(m.phase_lag),
        }
    else:
        out["margins"] = None
    out["bounds"] = {"gain_max": bounds.gain_max,
                     "ks_range_N_m_per_rad": list(bounds.ks_range),
                     "cs_range_N_m_s_per_rad": list(bounds.cs_range),
                     "moment_authority_N_m_per_rad": finite_or_null(bounds.moment_authority)}
    schedule = None
    if args.schedule:
        n = len(res.damping_ratio)
        v.check_range("schedule", args.schedule, 2, max(n, 2))
        x = np.atleast_1d(schedule_values(cset.condition, args.schedule_variable))
        nodes = np.unique(np.quantile(x, np.linspace(0.0, 1.0, args.schedule)))
        if args.hold:
            from rotornet_ctrl.augmentation.verification import design_for_entry

            ed = design_for_entry(args.case, n_samples=n_points, n_nodes=args.schedule,
                                  variable=args.schedule_variable, program=args.program,
                                  net_tilt=args.net_tilt, actuator=args.actuator,
                                  objective=args.objective, bounds=bounds,
                                  gain_tolerance=args.gain_tolerance,
                                  phase_tolerance=args.phase_tolerance,
                                  net_model=co.net_model(args), **co.vehicle_changes(args))
            sres, schedule = ed.schedule, ed.design

            def _summary(c):
                return {k: x for k, x in c.as_dict().items() if k != "conditions"}

            out["entry_design"] = {"n_samples": ed.n_samples, "exchanges": ed.exchanges,
                                   "fallback_to_fixed": ed.fallback,
                                   "dominates_fixed": ed.dominates,
                                   "dominates_fixed_between": ed.dominates_between,
                                   "fixed_dense_check": _summary(ed.fixed_check),
                                   "between_check": _summary(ed.between),
                                   "fixed_between_check": _summary(ed.fixed_between)}
            if not args.dense_check:
                out["dense_check"] = ed.check.as_dict()
        else:
            sres = tune_schedule(cset.plant, x, nodes, bounds, variable=args.schedule_variable,
                                 fixed=res, actuator=args.actuator, objective=args.objective,
                                 gain_tolerance=args.gain_tolerance,
                                 phase_tolerance=args.phase_tolerance)
            schedule = sres.schedule
        cmp = compare_schedule(cset.plant, cset.condition, schedule, res.gains)
        out["schedule"] = {
            "variable": schedule.variable, "points": list(map(float, schedule.points)),
            "outside": schedule.outside,
            "worst_damping_ratio_scheduled": float(cmp.scheduled_damping_ratio.min()),
            "worst_damping_ratio_fixed": float(cmp.fixed_damping_ratio.min()),
            "score_scheduled": sres.score, "score_fixed": sres.fixed_score,
            "all_stable_scheduled": sres.all_stable,
            "nodes": [],
        }
        for g_node in schedule.gains:
            node = {}
            gains_json(node, g_node)
            out["schedule"]["nodes"].append(node)
        if args.case != "default" and len(cset.points) >= 2:
            out["schedule"]["between_samples"] = _between_samples(
                args, cset, schedule, res.gains, co.vehicle_changes(args))
    if args.dense_check:
        from rotornet_ctrl.augmentation.verification import dense_check

        design = schedule if schedule is not None else res.gains
        dc = dense_check(design, args.case, args.dense_check * n_points, program=args.program,
                         net_tilt=args.net_tilt, net_model=co.net_model(args),
                         **co.vehicle_changes(args))
        out["dense_check"] = dc.as_dict()
    if args.out:
        # the [augmentation] table: the schedule's own fixed set (its warm start) if any
        fixed_out = res.gains if schedule is None or schedule.fixed is None else schedule.fixed
        write_gains(args.out, fixed_out, schedule=schedule,
                    comment=f"rotornet tune {args.case} (net tilt {args.net_tilt}, "
                            f"{cset.plant.net_model} net model): worst damping ratio "
                            f"{res.worst_damping_ratio:.4f} over {len(res.damping_ratio)} conditions")
        out["gains_file"] = str(args.out)
    out["n_unstable_conditions"] = int(np.sum(np.asarray(res.growth_rate) >= 0))
    code = co.verdict_exit(args, res.all_stable)
    if args.json:
        emit_json(out)
        return code
    g = res.gains
    print(f"Tuned augmentation, {co.model_words(cset.plant.net_model)}: {args.case} "
          f"({cset.description})")
    extra = "" if g.ks is None else f", k_s {g.ks:.4g} N m/rad, c_s {g.cs:.4g} N m s/rad"
    print(f"  {g.actuator}: |A| {g.gain:.4g}, phase {math.degrees(g.phase):.2f} deg{extra}")
    print(f"  worst damping ratio {res.worst_damping_ratio:.4f} at {_where(out['worst_condition'])}"
          f" (coarse grid best {res.coarse_worst_damping_ratio:.4f}); all stable: {res.all_stable}"
          f" ({out['n_unstable_conditions']} of {len(res.growth_rate)} conditions unstable)")
    if m is not None:
        print(f"  margins: gain x{m.gain_up:.3g} / /{m.gain_down:.3g}, phase +{math.degrees(m.phase_lead):.1f}"
              f" / -{math.degrees(m.phase_lag):.1f} deg")
    if "schedule" in out:
        s = out["schedule"]
        print(f"  schedule ({len(s['points'])} nodes on {s['variable']}): worst damping "
              f"{s['worst_damping_ratio_scheduled']:.4f} against fixed "
              f"{s['worst_damping_ratio_fixed']:.4f} on the tuning samples")
        b = s.get("between_samples")
        if b is not None:
            hs = ", ".join(f"{h:.3g}" for h in b["cg_heights_m"])
            print(f"  between the samples ({b['n_conditions']} midpoints x cg {hs} m): worst "
                  f"damping {b['worst_damping_ratio_scheduled']:.4f} against fixed "
                  f"{b['worst_damping_ratio_fixed']:.4f}, {b['n_unstable_scheduled']} unstable"
                  + ("" if b["schedule_dominates"] else
                     " - the schedule is worse than the fixed set there (tuned on the samples "
                     "only); --hold gives one checked to dominate it on a dense grid"))
    if "dense_check" in out:
        d = out["dense_check"]
        alpha = d["min_disk_margin_alpha"]
        print(f"  dense check ({d['n_conditions']} conditions x cg {d['cg_heights_m']} m): "
              f"worst damping {d['worst_damping_ratio']:.4f}, {d['n_unstable']} unstable"
              + ("" if alpha is None else f", smallest disk margin alpha {alpha:.3g}"))
    if args.out:
        print(f"  wrote {args.out}")
    return code
