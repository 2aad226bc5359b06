"""Benchmark: the cr247-fig17 entry flown with attitude dynamics (rotornet fly), medians.

Plain script: ``python tests/benchmarks/bench_flight.py [repeats] [cg_height_m]``.
Flies the nonlinear payload / hub / net model from 1 g to the end of the entry
(2 deg, 0.5 deg/s initial error, open loop) at a cg height inside the divergence
boundary over the whole entry (default 0.3 m), and times one right-hand side and
one closed-loop Jacobian.  Prints the machine load (``os.getloadavg``): the
machine is shared, so the timings are inflated by whatever else runs.  Target
(issue 12): a full entry under 60 s on one core.
"""

import os
import statistics
import sys
import time

import numpy as np


def main(repeats=3, cg_height=0.3):
    """Time the runs and print medians (s)."""
    from rotornet_ctrl.cli.cmd_fly import flight_setup
    from rotornet_ctrl.flight import NonlinearModel, Vehicle, fly

    cond, schedule = flight_setup("cr247-fig17", cg_height=cg_height)   # warms caches
    print(f"load average (1, 5, 15 min): {os.getloadavg()}, cores: {os.cpu_count()}")
    model = NonlinearModel(Vehicle.from_condition(cond))
    x0 = model.steady_state(float(cond.coning), float(cond.spin_rate))
    params = dict(dynamic_pressure=float(cond.dynamic_pressure), speed=float(cond.speed))
    n = 300
    t0 = time.perf_counter()
    for _ in range(n):
        model.rhs(0.0, x0, np.zeros(3), params)
    per = (time.perf_counter() - t0) / n
    print(f"nonlinear model RHS evaluation: {per * 1e3:.3f} ms")
    times, runs = [], []
    for _ in range(repeats):
        t0 = time.perf_counter()
        res = fly(cond, schedule, None)
        times.append(time.perf_counter() - t0)
        runs.append(res)
    res = runs[-1]
    med = statistics.median(times)
    print(f"full entry, {res.t[0]:.1f}-{res.t[-1]:.1f} s ({res.termination}), cg {cg_height} m, "
          f"{res.method}: median {med:.1f} s, best {min(times):.1f} s over {repeats}; "
          f"{res.n_rhs} RHS + {res.n_jac} Jacobians; ratio run / RHS {med / per:.0f}")
    print(f"  {res.summary()}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 3,
         float(sys.argv[2]) if len(sys.argv) > 2 else 0.3)
