"""``rotornet stability --net-model membrane``: the roots of the membrane-net model.

With ``--gains`` the augmentation loop is closed on the membrane model
(:func:`rotornet_ctrl.augmentation.analysis.closed_loop_analysis` with
``net_model="membrane"``); the verdict is then the closed loop's.
"""

import numpy as np

from rotornet_ctrl.cli import _case_options as co
from rotornet_ctrl.cli._common import emit_json
from rotornet_ctrl.constants import G0


def membrane_condition_json(out, cond):
    """Add the membrane equilibrium's q (Pa) and deceleration (m/s^2, g) to a JSON dict."""
    from rotornet_ctrl.dynamics import membrane

    _, q, a = membrane.condition_model(cond)
    out["membrane_dynamic_pressure_Pa"] = float(q)
    out["membrane_deceleration_m_s2"] = float(a)
    out["membrane_deceleration_g"] = float(a) / G0
    return out


def run_membrane(args, cond, src, note, gains):
    """Analyse the case condition with the membrane net; print roots and the verdict."""
    from rotornet_ctrl.augmentation import plant as ap
    from rotornet_ctrl.flight_cases import membrane_point

    mp = membrane_point(cond)
    out = {"case": args.case}
    co.condition_json(out, cond, src)
    out["condition_source"] += note
    out.update(mp.as_dict())
    modes = ap.rn_modes(cond, "membrane")
    out["modes"] = [m.as_dict() for m in modes]
    # the modes of the roots the verdict finds growing, chosen by root (as the rigid
    # path's stability.rotornet ModalAnalysis.unstable), fastest first
    w = np.asarray(mp.eigenvalues_complex_form)
    out["unstable_modes"] = [
        modes[int(np.argmin([abs(m.eigenvalue - w[i]) for m in modes]))].name
        for i in mp.verdict.unstable]
    verdict = mp.verdict
    cla = None
    if gains is not None:
        from rotornet_ctrl.augmentation.analysis import closed_loop_analysis
        from rotornet_ctrl.cli.cmd_stability import gains_dict

        cla = closed_loop_analysis(cond, gains, net_model="membrane")
        verdict = cla["closed_loop"].verdict
        out["gains_file"] = str(args.gains)
        out["gains"] = gains_dict(gains)
        out["open_loop_eigenvalues_complex_form"] = out["eigenvalues_complex_form"]
        out["open_loop_stable"] = mp.verdict.stable
        out["eigenvalues_complex_form"] = [[float(z.real), float(z.imag)]
                                           for z in cla["eigenvalues_complex_form"]]
        out["forms_agree_per_s"] = cla["forms_agree"]
        out["modes"] = [m.as_dict() for m in cla["modes"]]
        out["unstable_modes"] = [m.name for m in cla["closed_loop"].unstable]
        out["stable"] = out["closed_loop_stable"] = verdict.stable
        out["max_growth_rate_per_s"] = verdict.max_growth_rate_per_s
    code = co.verdict_exit(args, verdict.stable)
    if args.json:
        emit_json(out)
        return code
    print(f"Rotornet modes, {co.model_words('membrane')}: {args.case}")
    for line in co.condition_lines(out)[:2]:
        print(line)
    traj = out.get("trajectory_deceleration_g")
    line = (f"  analysed (the coned membrane equilibrium): q {mp.dynamic_pressure:.1f} Pa, "
            f"{mp.deceleration / G0:.2f} g")
    if traj is not None:
        line += (f"; the trajectory has q {out['trajectory_dynamic_pressure_Pa']:.1f} Pa, "
                 f"{traj:.2f} g")
    print(line)
    if out["payload_spins_with_rotor"]:
        print(f"  payload spinning with the rotor: polar inertia C_P "
              f"{out['payload_spin_inertia_kg_m2']:.4g} kg m^2 (its gyroscopic term C_P Omega "
              "on the payload tilt)")
    else:
        print("  payload despun (on its bearing)")
    omega = float(cond.spin_rate)
    if cla is not None:
        print(f"  closed loop ({args.gains}): {gains.actuator} actuator, |A| {gains.gain:.4g} "
              f"rad/rad, phase {out['gains']['phase_deg']:.2f} deg; open loop "
              f"{'stable' if mp.verdict.stable else 'UNSTABLE'}")
        shown = cla["modes"]
    else:
        shown = modes
    print(f"  {mp.n_shapes} retained n = 1 net shapes, net structural damping zeta_s "
          f"{mb_default_damping():g}; roots of the complex form "
          "(the real system has these and their conjugates):")
    print(f"  {'mode':28s} {'growth (1/s)':>14} {'freq (rad/s)':>14} {'freq/Omega':>11}")
    for m in shown:
        z = m.eigenvalue
        print(f"  {m.name:28s} {z.real:>14.5g} {z.imag:>14.5g} {z.imag / omega:>11.4f}")
    names = ", ".join(out["unstable_modes"])
    print(f"verdict: {'stable' if verdict.stable else 'UNSTABLE: ' + names} (largest growth "
          f"{verdict.max_growth_rate_per_s:.4g} 1/s)")
    return code


def mb_default_damping():
    """The net's structural damping of the flight-condition path (dimensionless)."""
    from rotornet_ctrl.dynamics import membrane

    return membrane.DEFAULT_STRUCTURAL_DAMPING
