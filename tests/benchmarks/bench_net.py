"""Benchmark: the coned-net table from a cold cache, and cached lookups.

Run ``python tests/benchmarks/bench_net.py [--repeats N]``.  Prints medians over
repeats, and the machine load (``os.getloadavg``): the machine is shared, so the
timings are inflated by whatever else runs.  Target (issue 2): the full table
(>= 40 B values) from a cold cache in under 10 s on 2 cores; a cached lookup in
microseconds.
"""

import argparse
import math
import os
import statistics
import tempfile

import numpy as np

from rotornet_ctrl.net import STANDARD_NET, coned_table
from rotornet_ctrl.net import table as table_mod
from _timing import times


def _median_time(fn, repeats):
    ts = times(fn, repeats)
    return statistics.median(ts), min(ts)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=5)
    args = p.parse_args(argv)
    print(f"load average (1, 5, 15 min): {os.getloadavg()}  cores: {os.cpu_count()}")
    with tempfile.TemporaryDirectory() as tmp:
        os.environ["ROTORNET_CACHE"] = tmp

        def cold():
            table_mod._cached.cache_clear()
            for f in os.listdir(tmp):
                os.remove(os.path.join(tmp, f))
            return coned_table(STANDARD_NET)

        med, best = _median_time(cold, args.repeats)
        n = len(coned_table(STANDARD_NET).loading)
        print(f"cold cache, full table ({n} B values, 0-50 deg): median {med:.3f} s, "
              f"best {best:.3f} s (target < 10 s): ratio to target {med / 10:.3f}")

        def disk():
            table_mod._cached.cache_clear()
            return coned_table(STANDARD_NET)

        med_d, _ = _median_time(disk, args.repeats * 4)
        print(f"warm disk cache (load + checks + PCHIP set-up): median {med_d * 1e3:.2f} ms")

        tab = coned_table(STANDARD_NET)
        med_m, _ = _median_time(lambda: coned_table(STANDARD_NET), 2000)
        print(f"in-memory coned_table() call: median {med_m * 1e6:.2f} us")
        b = math.radians(27.3)
        med_l, _ = _median_time(lambda: tab.drag_coefficient_at(b), 2000)
        print(f"scalar lookup drag_coefficient_at: median {med_l * 1e6:.2f} us")
        med_bb, _ = _median_time(lambda: tab.beta_hub_from_loading(0.2), 2000)
        print(f"scalar lookup beta_hub_from_loading: median {med_bb * 1e6:.2f} us")
        arr = np.linspace(0, tab.beta_max, 1000)
        med_v, _ = _median_time(lambda: tab.drag_coefficient_at(arr), 500)
        print(f"vector lookup, 1000 angles: median {med_v * 1e6:.2f} us "
              f"({med_v * 1e9 / 1000:.1f} ns per angle)")
        print(f"ratio cold table / scalar lookup: {med / med_l:.3g}")


if __name__ == "__main__":
    main()
