"""Benchmark: guided lifting entry against the ballistic one; aero table build and cache.

Plain script: ``python tests/benchmarks/bench_aero.py [repeats]``.  Targets (issue 11):
a guided entry costs at most 3x a ballistic one; the aerodynamic table builds in under
30 s and is cached.  Prints medians, their ratio and the machine load (the machine is
shared, so timings are inflated by whatever else runs): wall medians, then CPU medians
with the ballistic and guided runs alternating (a change of load falls on both) and the
median of the paired ratios, the right-hand sides and history rows of each run (counted
in a pass of their own, outside the timings) and the CPU per evaluation (the run's CPU
over its right-hand sides plus rows: each row evaluates the system once more).
"""

import os
import statistics
import sys
import tempfile
import time

from _timing import median_time as _median
from _timing import times as _times


def _cpu(fn, repeats):
    """Median CPU time (s): on the shared machine wall time is inflated by the others."""
    return statistics.median(_times(fn, repeats, clock=time.process_time))



def main(repeats=5):
    """Time the runs and print medians (s)."""
    os.environ["ROTORNET_CACHE"] = tempfile.mkdtemp(prefix="bench_aero_")
    from rotornet_ctrl.aero import table as tb
    from rotornet_ctrl.entry import load_case, simulate
    from rotornet_ctrl.guidance.glide import fly_case

    print(f"load average (1, 5, 15 min): {os.getloadavg()}, cores: {os.cpu_count()}")
    t0 = time.perf_counter()
    tb.aero_table()  # cold: coned net solved on the grid, integrated, written
    build = time.perf_counter() - t0
    tb._cached.cache_clear()
    t0 = time.perf_counter()
    tb.aero_table()  # from disk
    load = time.perf_counter() - t0
    print(f"aero table: build {build:.2f} s (target < 30 s), load from cache {load * 1e3:.1f} ms")
    from rotornet_ctrl.entry import lifting, runner

    def counted(fn):
        """(right-hand sides, history rows) of one run of ``fn``: rhs/record counted."""
        calls = {"n": 0, "rec": 0}
        saved = [(cls, cls.rhs, cls.record) for cls in (lifting.LiftingSystem, runner.EntrySystem)]
        for cls, orig, orig_rec in saved:
            def rhs(self, t, x, orig=orig):
                calls["n"] += 1
                return orig(self, t, x)

            def record(self, t, x, orig_rec=orig_rec):
                calls["rec"] += 1
                return orig_rec(self, t, x)
            cls.rhs, cls.record = rhs, record
        try:
            fn()
        finally:  # the timings below run the unwrapped methods
            for cls, orig, orig_rec in saved:
                cls.rhs, cls.record = orig, orig_rec
        return calls["n"], calls["rec"]

    for name in ("cr247-table1-lift", "cr247-glide"):
        case = load_case(name)
        t0 = time.process_time()
        fly_case(case)  # the first flight of a case also computes its attitude time constant
        first = time.process_time() - t0
        n_ball, r_ball = counted(lambda case=case: simulate(case))
        n_guided, r_guided = counted(lambda case=case: fly_case(case))
        ball = _median(lambda case=case: simulate(case), repeats)
        guided = _median(lambda case=case: fly_case(case), repeats)
        print(f"{name}: ballistic planar {ball * 1e3:.0f} ms ({n_ball} RHS, {r_ball} "
              f"history rows), guided 3-DOF {guided * 1e3:.0f} ms ({n_guided} RHS, "
              f"{r_guided} rows), wall ratio {guided / ball:.2f} (target <= 3), RHS ratio "
              f"{n_guided / n_ball:.2f}")
        # CPU: on the shared machine the others inflate wall time; the two runs alternate,
        # so that a change of the machine's load falls on both; the minimum over the
        # repeats is the least disturbed, the median the typical
        tb, tg = [], []
        for _ in range(repeats):
            tb += _times(lambda case=case: simulate(case), 1, clock=time.process_time)
            tg += _times(lambda case=case: fly_case(case), 1, clock=time.process_time)
        mb, mg = statistics.median(tb), statistics.median(tg)
        print(f"{name}: CPU ballistic median {mb * 1e3:.1f} ms (min "
              f"{min(tb) * 1e3:.1f}), guided median {mg * 1e3:.1f} ms (min "
              f"{min(tg) * 1e3:.1f}; first flight of the case {first * 1e3:.0f} ms), ratio of "
              f"medians {mg / mb:.2f}, of minima {min(tg) / min(tb):.2f}, median of the "
              f"paired ratios {statistics.median(g / b for g, b in zip(tg, tb, strict=True)):.2f}")
        # per evaluation: the run's CPU over its right-hand sides plus history rows (each
        # row evaluates the system once more), integrator and bookkeeping included
        print(f"{name}: CPU per evaluation (RHS + rows) ballistic "
              f"{mb / (n_ball + r_ball) * 1e6:.1f} us, guided "
              f"{mg / (n_guided + r_guided) * 1e6:.1f} us")
    print("(cr247-glide's unguided entry at 46,000 ft/s skips out at once: its ratio is not "
          "a cost comparison)")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
