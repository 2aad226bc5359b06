"""Benchmark of the membrane-net model and net flutter (plain script: ``python tests/benchmarks/bench_membrane.py``).

Measures (medians of repeated runs; the machine is shared, the load average is printed):

* the CPU time of one membrane build (the flight model's: n = 1, 6 shapes, 24
  elements) from nothing (every cache cleared: coned equilibrium, FE shapes,
  linearisation), median over ``--builds`` coning angles in 8-35 deg;
* membrane-model eigenvalues at 10,000 conditions: 10 coning angles (one build each,
  cached after the first call, timed separately) x 1000 (cg height, spin rate,
  speed) conditions, assembled vectorised from the builds; target < 10 s;
* the same 10,000 conditions with the rigid 8-DOF model, for the ratio;
* a flutter map: 4 coning angles x 3 advance ratios x harmonics 1-5; target < 60 s
  (first call, builds included);
* ``--convergence``: the slow whirl roots against retained shapes and FE mesh
  (the table in the notes);
* ``--flutter-convergence``: the held net's growth rate per harmonic n = 1..20 at
  25 deg, u/(Omega R) = 10, against shapes per harmonic and FE mesh, and the critical
  structural damping per harmonic (the notes' table).
"""

import argparse
import dataclasses
import math
import os
import statistics
import time

import numpy as np
from _timing import median_time as _median_time




def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--builds", type=int, default=7,
                    help="coning angles of the build CPU median")
    ap.add_argument("--convergence", action="store_true")
    ap.add_argument("--flutter-convergence", action="store_true")
    args = ap.parse_args(argv)

    from rotornet_ctrl.dynamics import FlightCondition, complex_form
    from rotornet_ctrl.dynamics.flutter import flutter_map
    from rotornet_ctrl.dynamics.membrane import (complex_eigenvalues, membrane_build,
                                                 membrane_matrices, vehicle_arguments)

    print(f"load average {os.getloadavg()}")
    base = FlightCondition.report_default()
    bR = 0.15
    R = float(base.net_radius)
    design = dataclasses.replace(base.design, hub_radius_over_R=bR)
    from rotornet_ctrl.dynamics import membrane as mb

    def clear_caches():
        for name in ("_build_cached", "_shape_stage", "_coned_cached"):
            if hasattr(mb, name):
                getattr(mb, name).cache_clear()

    build_cpu = []
    for c in np.linspace(8.0, 35.0, args.builds) + 0.123:   # off the grid below
        clear_caches()
        c0 = time.process_time()
        membrane_build(float(c), design)
        build_cpu.append(time.process_time() - c0)
    clear_caches()
    print(f"one membrane build from nothing: CPU median {statistics.median(build_cpu):.3f} s over "
          f"{len(build_cpu)} coning angles (min {min(build_cpu):.3f}, max {max(build_cpu):.3f})")
    cones = np.linspace(8.0, 35.0, 10)
    t0 = time.perf_counter()
    builds = [membrane_build(float(c), design) for c in cones]
    t_build = time.perf_counter() - t0
    rng = np.random.default_rng(1)
    n = 1000
    h = rng.uniform(0.0, 0.3 * R, n)
    om = rng.uniform(20.0, 60.0, n)
    u = rng.uniform(2000.0, 7000.0, n)
    # the vehicle, its hub as hub_body (the net inside the ring moves with the hub)
    veh = vehicle_arguments(base.rebalanced(hub_radius=bR * R))
    for k in ("spin_rate", "speed", "cg_height"):
        del veh[k]

    def membrane_all():
        out = []
        for b in builds:
            lm = membrane_matrices(b, spin_rate=om, speed=u, cg_height=h, **veh)
            out.append(complex_eigenvalues(lm))
        return out

    rigid_conds = [base.rebalanced(coning=math.radians(float(c)), hub_radius=bR * R)
                   for c in cones]

    def rigid_all():
        out = []
        for c in rigid_conds:
            cc = c.rebalanced(spin_rate=om, speed=u, cg_height=h)
            out.append(complex_form(cc).eigenvalues())
        return out

    t_mem = _median_time(membrane_all, args.repeat)
    t_rig = _median_time(rigid_all, args.repeat)
    # CPU time of one run of each (the machine is shared: wall time grows with the load)
    c0 = time.process_time()
    membrane_all()
    c_mem = time.process_time() - c0
    c0 = time.process_time()
    rigid_all()
    c_rig = time.process_time() - c0
    nc = builds[0].n_shapes + 3
    print(f"builds (10 coning angles, first call): {t_build:.2f} s")
    print(f"membrane eigenvalues, 10,000 conditions ({nc} complex coordinates): "
          f"{t_mem:.2f} s (target < 10 s)")
    print(f"rigid 8-DOF eigenvalues, same conditions: {t_rig:.2f} s; ratio {t_mem / t_rig:.2f}")
    print(f"CPU time of one run: membrane {c_mem:.2f} s, rigid {c_rig:.2f} s")

    t0 = time.perf_counter()
    c0 = time.process_time()
    fm = flutter_map([5.0, 15.0, 25.0, 35.0], [10.0, 20.0, 40.0], harmonics=(1, 2, 3, 4, 5))
    t_fl = time.perf_counter() - t0
    c_fl = time.process_time() - c0
    print(f"flutter map 4 x 3 x 5 harmonics (builds included): {t_fl:.1f} s wall, "
          f"{c_fl:.1f} s CPU (target < 60 s)")
    print("margin (growth/Omega):", np.array2string(fm.margin, precision=3))

    if args.convergence:
        c = base.rebalanced(coning=math.radians(25.0), hub_radius=bR * R)
        kw = dict(spin_rate=c.spin_rate, speed=c.speed, cg_height=0.0, **veh)
        print("convergence, 25 deg, b/R 0.15, h = 0: slowest non-zero complex roots (1/s)")
        for ns, ne in ((2, 24), (4, 24), (6, 24), (8, 24), (6, 12), (6, 48)):
            b = membrane_build(25.0, design, n_shapes=ns, n_elements=ne)
            ev = complex_eigenvalues(membrane_matrices(b, **kw))
            slow = ev[np.argsort(np.abs(ev))][1:5]
            print(f"  shapes {ns}, elements {ne}: " + ", ".join(f"{z:.4f}" for z in slow))

    if args.flutter_convergence:
        from rotornet_ctrl.dynamics.flutter import critical_structural_damping

        hs = tuple(range(1, 13)) + (16, 20)
        print("held net, 25 deg, b/R 0.15, u/(Omega R) = 10: growth/Omega per harmonic n")
        print("  n:            " + "".join(f"{n:>9d}" for n in hs))
        for ns, ne in ((4, 24), (8, 24), (4, 48)):
            fm = flutter_map([25.0], [10.0], hs, n_shapes=ns, n_elements=ne)
            print(f"  shapes {ns}, el {ne}: " + "".join(f"{g:>9.2e}" for g in
                                                      fm.growth_over_spin[0, 0]))
        print(f"  fixed-frame frequency/Omega: " + "".join(
            f"{f:>9.3f}" for f in fm.frequency_over_spin[0, 0]))
        for ns in (4, 8):
            z = critical_structural_damping([25.0], [10.0], hs, n_shapes=ns)[0, 0]
            print(f"  zeta_s* shapes {ns}: " + "".join(f"{x:>9.5f}" for x in z))


if __name__ == "__main__":
    main()
