"""Benchmark of the augmentation maps and tuning (plain script: ``python tests/benchmarks/bench_augmentation.py``).

Measures (medians of repeated runs):

* a 100 x 100 gain/phase map of the 8-DOF model at the report-default condition
  (stiff actuator; eigen-solves with eigenvectors + branch tracking), target < 5 s;
* the same map's bare eigenvalues (no tracking), and bare ``numpy.linalg.eigvals`` on
  the same stack, for the ratio;
* a full ``tune`` (coarse grid + minimax SLP from 3 starts + margins) over 20 flight
  conditions along the ``cr247-fig17`` trajectory, series actuator, target < 60 s;
* with ``--schedule``: the scheduled design that holds over the window
  (``verification.design_for_entry``: 24 samples at 3 cg heights, 4 nodes, up to 6
  exchange steps on the dense grid, dense check at 5x with two-axis disk margins, the
  in-between check), median wall and CPU (process) time of ``--schedule-repeat`` runs,
  target < 5 min.  The entry trajectory is flown once beforehand (cached in the
  process), so the timing is the tuning's.

``--plant reference`` runs the same on the closed-form test plant instead (no
dynamics model needed).  ``--net-model membrane`` runs the map, the tune and the
scheduled design on the membrane net (one cached build per coning angle: the
condition sets' first build is timed apart).  The machine is shared: the load average is printed.
"""

import argparse
import os
import time

import statistics

import numpy as np
from _timing import median_time as _median_time




def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plant", choices=("rotornet", "reference"), default="rotornet")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--schedule", action="store_true", help="also time the scheduled design")
    ap.add_argument("--schedule-repeat", type=int, default=3,
                    help="runs of the scheduled design (median)")
    ap.add_argument("--net-model", choices=("rigid", "membrane"), default="rigid")
    args = ap.parse_args(argv)

    from rotornet_ctrl.augmentation.loop import closed_loop_matrix, stack_plants
    from rotornet_ctrl.augmentation.maps import gain_phase_map
    from rotornet_ctrl.augmentation.tuning import TuningBounds, tune

    if args.plant == "rotornet":
        from rotornet_ctrl.augmentation import plant as ap_

        from rotornet_ctrl import flight_cases

        cond, _ = flight_cases.case_condition("default")
        one = ap_.loop_plant(cond, args.net_model)
        t0, c0 = time.perf_counter(), time.process_time()
        cset = ap_.condition_set("cr247-fig17", n_points=20, net_model=args.net_model)
        t_set, c_set = time.perf_counter() - t0, time.process_time() - c0
        many = cset.plant
        bounds = ap_.default_bounds(cset.condition)
        print(f"condition set ({args.net_model} net): {many.batch_shape[0]} conditions built in "
              f"{t_set:.2f} s wall, {c_set:.2f} s CPU (entry simulation, possibly cached by the "
              "entry package; membrane builds; not in the tune timing)")
    else:
        from rotornet_ctrl.augmentation.reference_plant import GyroTwoBodyPlant

        P = GyroTwoBodyPlant()
        one = P.loop_plant()
        many = stack_plants([P.replace(k_a=ka, H=H).loop_plant()
                             for ka in (1000.0, 2000.0, 4000.0, 8000.0)
                             for H in (300.0, 400.0, 600.0, 800.0, 1000.0)])
        bounds = TuningBounds.around(5.0e4, 100.0, gain_max=3.0)

    gains = np.linspace(0.0, 3.0, 100)
    phases = np.radians(np.linspace(-180.0, 180.0, 100, endpoint=False))
    t_map = _median_time(lambda: gain_phase_map(one, gains, phases), args.repeat)
    F, _ = closed_loop_matrix(one, gains[:, None], phases[None, :])
    t_build = _median_time(lambda: closed_loop_matrix(one, gains[:, None], phases[None, :]),
                           args.repeat)
    t_eig = _median_time(lambda: np.linalg.eigvals(F), args.repeat)
    t_tune = _median_time(lambda: tune(many, bounds, actuator="series"), args.repeat)
    c0 = time.process_time()
    res = tune(many, bounds, actuator="series")
    c_tune = time.process_time() - c0
    print(f"plant: {args.plant}; load average {os.getloadavg()[0]:.2f} "
          f"(2 cores shared with other developers: timings inflated)")
    print(f"100x100 gain/phase map (tracked, eigenvectors): median {t_map:.3f} s  (target < 5 s)")
    print(f"  closed-loop matrices for the map: {t_build:.3f} s; bare numpy eigvals on them: "
          f"{t_eig:.3f} s; map / bare eigvals = {t_map / t_eig:.1f}")
    print(f"tune over {many.batch_shape[0]} conditions (series): median {t_tune:.2f} s  (target < 60 s); "
          f"{res.n_evaluations} local evaluations; worst damping {res.worst_damping_ratio:.4f}; "
          f"CPU of one tune {c_tune:.2f} s")
    if args.schedule and args.plant == "rotornet":
        from rotornet_ctrl.augmentation.verification import design_for_entry

        from rotornet_ctrl import flight_cases

        flight_cases.case_trajectory("cr247-fig17")  # the trajectory, once (cached)
        wall, cpu = [], []
        for _ in range(args.schedule_repeat):
            t0, c0 = time.perf_counter(), time.process_time()
            ed = design_for_entry("cr247-fig17", net_model=args.net_model)
            wall.append(time.perf_counter() - t0)
            cpu.append(time.process_time() - c0)
        print(f"scheduled design over the cr247-fig17 window: median "
              f"{statistics.median(wall):.1f} s "
              f"wall over {len(wall)} runs ({', '.join(f'{t:.1f}' for t in wall)}), "
              f"median {statistics.median(cpu):.1f} s CPU (target < 300 s); "
              f"{ed.n_samples} samples after {ed.exchanges} exchange steps, dense check "
              f"{ed.n_dense} x {len(ed.check.cg_heights_m)} cg heights: worst damping "
              f"{ed.check.worst_damping_ratio:.4f}, {ed.check.n_unstable} unstable "
              f"(fixed set {ed.fixed_check.worst_damping_ratio:.4f}, "
              f"{ed.fixed_check.n_unstable} unstable); in between "
              f"{ed.between.worst_damping_ratio:.4f}, {ed.between.n_unstable} unstable; "
              f"fallback {ed.fallback}")


if __name__ == "__main__":
    main()
