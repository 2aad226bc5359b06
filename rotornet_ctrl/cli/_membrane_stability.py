"""``rotornet stability --net-model membrane``: the roots of the membrane-net model."""

from rotornet_ctrl.cli import _case_options as co
from rotornet_ctrl.cli._common import emit_json
from rotornet_ctrl.constants import G0


def run_membrane(args, cond, src, note, gains):
    """Analyse the case condition with the membrane net; print roots and the verdict."""
    from rotornet_ctrl.flight_cases import membrane_point

    if gains is not None:
        raise ValueError("--gains with --net-model membrane: the augmentation loop is closed "
                         "on the 8-DOF model only so far; allowed: --net-model rigid")
    mp = membrane_point(cond)
    out = {"case": args.case}
    co.condition_json(out, cond, src)
    out["condition_source"] += note
    out.update(mp.as_dict())
    code = co.verdict_exit(args, mp.verdict.stable)
    if args.json:
        emit_json(out)
        return code
    print(f"Rotornet membrane-net model: {args.case}")
    for line in co.condition_lines(out)[:2]:
        print(line)
    traj = out.get("trajectory_deceleration_g")
    line = (f"  analysed (the coned membrane equilibrium): q {mp.dynamic_pressure:.1f} Pa, "
            f"{mp.deceleration / G0:.2f} g")
    if traj is not None:
        line += (f"; the trajectory has q {out['trajectory_dynamic_pressure_Pa']:.1f} Pa, "
                 f"{traj:.2f} g")
    print(line)
    print(f"  {mp.n_shapes} retained n = 1 net shapes; roots of the complex form "
          "(the real system has these and their conjugates):")
    omega = float(cond.spin_rate)
    print(f"  {'growth (1/s)':>14} {'freq (rad/s)':>14} {'freq/Omega':>11}")
    for z in mp.eigenvalues_complex_form:
        print(f"  {z.real:>14.5g} {z.imag:>14.5g} {z.imag / omega:>11.4f}")
    print(f"verdict: {'stable' if mp.verdict.stable else 'UNSTABLE'} (largest growth "
          f"{mp.verdict.max_growth_rate_per_s:.4g} 1/s)")
    return code
