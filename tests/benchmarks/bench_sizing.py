"""Benchmark of the closed-form heating, materials and sizing calls (plain script).

Run: ``python tests/benchmarks/bench_sizing.py``.  Prints the median of repeated
timings for the scalar calls the entry simulator makes every step, and for one
vectorised call over 1e5 points, with the per-point ratio.  Timings depend on the
machine's load (printed at the end); nothing here is asserted.
"""

import os
import statistics

import numpy as np

from rotornet_ctrl import aerothermal as at
from rotornet_ctrl import sizing as sz
from rotornet_ctrl.materials import get_material
from _timing import times


def median_time(fn, repeat=7, number=200):
    return statistics.median(times(fn, repeat, number))


def main():
    m = get_material("x37b-glass")
    n = 100_000
    rho = np.full(n, 1e-5)
    vel = np.linspace(3000.0, 8000.0, n)
    temps = np.linspace(300.0, 1000.0, n)
    cases = [
        ("rim_temperature scalar", lambda: at.rim_temperature(1e-5, 7000.0, 10.0), None),
        ("working_stress scalar", lambda: m.working_stress(900.0, safety_factor=2.0), None),
        ("friction_torque scalar", lambda: at.friction_torque(1e-5, 7000.0, 3.0, 10.0, 900.0),
         None),
        ("idealized_ballistic scalar",
         lambda: sz.idealized_ballistic(9000.0, 190.0, 1.75, 7900.0, 0.087, 5500.0), None),
        ("size_rotor scalar",
         lambda: sz.size_rotor(44482.0, 11000.0, 10.0, 1144.0, "silica", 5.0), None),
        ("rim_temperature 1e5", lambda: at.rim_temperature(rho, vel, 10.0), n),
        ("working_stress 1e5", lambda: m.working_stress(temps, safety_factor=2.0), n),
        ("size_rotor 1e5",
         lambda: sz.size_rotor(44482.0, vel * 1.5, 10.0, temps + 300.0, "silica", 5.0), n),
    ]
    scalar = {}
    for name, fn, count in cases:
        t = median_time(fn, number=200 if count is None else 5)
        if count is None:
            scalar[name.split()[0]] = t
            print(f"{name:<30s} median {t * 1e6:9.2f} us")
        else:
            per = t / count
            base = scalar.get(name.split()[0])
            ratio = f"  ({base / per:6.0f}x faster per point than scalar)" if base else ""
            print(f"{name:<30s} median {t * 1e3:9.2f} ms  = {per * 1e9:7.1f} ns/point{ratio}")
    print("load average (1, 5, 15 min):", " ".join(f"{x:.2f}" for x in os.getloadavg()),
          f"on {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
