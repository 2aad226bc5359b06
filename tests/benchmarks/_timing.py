"""Timing for the benchmark scripts (one place): repeated wall-clock (and CPU) times.

Run the scripts from a checkout as ``PYTHONPATH=. python tests/benchmarks/bench_*.py``;
they report medians (and ratios), never a single timing.
"""

import statistics
import time

__all__ = ["times", "median_time"]


def times(fn, repeat, number=1, clock=time.perf_counter):
    """Times (s) of ``repeat`` runs of ``number`` calls of ``fn``, each divided by ``number``."""
    out = []
    for _ in range(repeat):
        t0 = clock()
        for _ in range(number):
            fn()
        out.append((clock() - t0) / number)
    return out


def median_time(fn, repeat, number=1):
    """Median wall-clock time (s) of one call of ``fn`` over ``repeat`` runs."""
    return statistics.median(times(fn, repeat, number))
