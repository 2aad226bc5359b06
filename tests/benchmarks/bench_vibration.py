"""Benchmark: net vibration modes at the default mesh (plain script; prints medians).

    python tests/benchmarks/bench_vibration.py [--repeat N]

Times ``net_modes`` for the flat isotensoid, the flat standard net and the 30 deg
coned standard net (with and without the coned equilibrium solve), and the parts
(assembly, eigen solve) of one coned case, at the default 48 quadratic elements.
The machine is shared: the load average is printed beside the timings.
"""

import argparse
import math
import os

from rotornet_ctrl.net import STANDARD_NET, solve_coned_at_beta
from rotornet_ctrl.vibration import DEFAULT_N_ELEMENTS, net_modes
from rotornet_ctrl.vibration import modes as vm
from rotornet_ctrl.vibration.fem import assemble, build_mesh, solve_quadratic
from _timing import median_time




def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    rep = args.repeat
    print(f"load average before: {os.getloadavg()}")
    print(f"n_elements = {DEFAULT_N_ELEMENTS}, repeats = {rep}")
    sol = solve_coned_at_beta(math.radians(30.0), STANDARD_NET)
    regions = vm._coned_regions(sol, DEFAULT_N_ELEMENTS, vm.DEFAULT_MODULUS_OVER_STRESS)
    mesh = build_mesh(regions)
    mats = assemble(regions, mesh, 1)
    rows = [
        ("flat isotensoid, net_modes", lambda: net_modes("isotensoid", 0.15)),
        ("flat standard, net_modes", lambda: net_modes("standard", 0.15)),
        ("coned 30 deg, net_modes (incl. coned BVP)",
         lambda: net_modes("standard", 0.15, coning_deg=30.0)),
        ("coned 30 deg: coned BVP only",
         lambda: solve_coned_at_beta(math.radians(30.0), STANDARD_NET)),
        ("coned 30 deg: FE assembly only", lambda: assemble(regions, mesh, 1)),
        ("coned 30 deg: eigen, dense QZ (all modes)",
         lambda: solve_quadratic(mats.M, mats.H, mats.K)),
        ("coned 30 deg: eigen, shift-invert (8 modes)",
         lambda: solve_quadratic(mats.M, mats.H, mats.K, n_wanted=8)),
    ]
    res = {}
    for name, fn in rows:
        fn()  # warm-up
        res[name] = median_time(fn, rep)
        print(f"{name:<45s} median {res[name] * 1e3:9.1f} ms")
    tot = res["coned 30 deg, net_modes (incl. coned BVP)"]
    bvp = res["coned 30 deg: coned BVP only"]
    print(f"ratio coned BVP / coned net_modes total: {bvp / tot:.2f}")
    dense = res["coned 30 deg: eigen, dense QZ (all modes)"]
    arn = res["coned 30 deg: eigen, shift-invert (8 modes)"]
    print(f"ratio dense QZ / shift-invert eigen solve: {dense / arn:.1f}")
    print(f"free DOFs (coned): {mats.M.shape[0]}, state size {2 * mats.M.shape[0]}")
    print(f"load average after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
