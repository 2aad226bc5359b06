"""Benchmark: one constant-margin entry trajectory (cr247-fig17), median over repeats.

Plain script: ``python tests/benchmarks/bench_entry.py [repeats]``.  Prints the
medians and the machine load (``os.getloadavg``): the machine is shared, so the
timings are inflated by whatever else runs.
"""

import os
import statistics
import sys
import time
from _timing import times


def _median(fn, repeats):
    ts = times(fn, repeats)
    return statistics.median(ts), min(ts)


def main(repeats=15):
    """Time the runs and print medians (s)."""
    from rotornet_ctrl.entry import RotorModel, load_case, simulate, spin_decay_along
    from rotornet_ctrl.entry.runner import build_system

    fig17 = load_case("cr247-fig17")
    cm = simulate(fig17)  # warm the net-table cache and imports
    print(f"load average (1, 5, 15 min): {os.getloadavg()}, cores: {os.cpu_count()}")
    med, best = _median(lambda: simulate(fig17), repeats)
    print(f"constant-margin trajectory (cr247-fig17): median {med * 1e3:.1f} ms, "
          f"best {best * 1e3:.1f} ms, {cm.t.size} history points")
    med_cd, _ = _median(lambda: simulate(load_case("cr247-table1")), repeats)
    print(f"constant-C_D trajectory (cr247-table1, incl. case load): median {med_cd * 1e3:.1f} ms")
    rotor = RotorModel(fig17.rotor)
    med_h, _ = _median(lambda: spin_decay_along(fig17, cm, rotor=rotor), max(3, repeats // 3))
    print(f"spin decay along the held trajectory (Fig 19): median {med_h * 1e3:.1f} ms")
    med_r, _ = _median(lambda: RotorModel(fig17.rotor), max(3, repeats // 3))
    print(f"rotor model set-up (table resampling): median {med_r * 1e3:.1f} ms")
    system = build_system(fig17, "constant-margin", rotor)
    x = [cm.u[50], cm.theta[50], cm.h[50], cm.range[50]]
    n = 20000
    t0 = time.perf_counter()
    for _ in range(n):
        system.rhs(0.0, x)
    per = (time.perf_counter() - t0) / n
    print(f"closed-loop RHS evaluation: {per * 1e6:.1f} us")
    print(f"ratio trajectory / RHS: {med / per:.0f} RHS-equivalents")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 15)
