"""Benchmark: the SymPy derivation + code generation, and vectorised matrix builds.

Run: ``python tests/benchmarks/bench_dynamics.py [--repeat N] [--skip-derive]``.
Prints medians (and the load average: the machine is shared, timings are inflated).
Targets: derivation + code generation < 15 s (issue 9; < 2 min in issue 4); the build
of a 200 x 200 stability map at most 0.3x its eigen-solve (issue 9, medians); matrices
for 10 000 parameter points < 1 s (issue 4).
"""

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from _timing import times

ROOT = Path(__file__).resolve().parents[2]


def _median(fn, repeat):
    ts = times(fn, repeat)
    return statistics.median(ts), ts


def _map_build_vs_eig(n, repeat):
    """Build of an n x n stability map (batched FlightCondition) against its eigen-solve.

    The Fig 37 plane of ``bench_stability.py``: coning 5-35 deg x cg height -0.25..0.45 R,
    every point rebalanced (``FlightCondition.rebalanced``), then the real 16-state form
    (``dynamics.first_order``) and, separately, the complex 8-state form
    (``dynamics.complex_form``).  Round-robin repeats, so load changes from the other
    users of the machine hit every step alike.  Returns {step: [seconds]}.
    """
    from rotornet_ctrl import dynamics as dyn

    base = dyn.FlightCondition.report_default()
    R = float(base.net_radius)
    beta, h = np.broadcast_arrays(np.radians(np.linspace(5.0, 35.0, n))[:, None],
                                  (np.linspace(-0.25, 0.45, n) * R)[None, :])

    def build_real():
        return dyn.first_order(base.rebalanced(coning=beta, cg_height=h))[0]

    def build_complex():
        return dyn.complex_form(base.rebalanced(coning=beta, cg_height=h)).A

    A16 = build_real()
    A8 = build_complex()
    steps = [("build real 16-state (rebalanced + first_order)", build_real),
             ("eigvals real 16-state", lambda: np.linalg.eigvals(A16)),
             ("build complex 8-state (rebalanced + complex_form)", build_complex),
             ("eigvals complex 8-state", lambda: np.linalg.eigvals(A8))]
    times = {name: [] for name, _ in steps}
    for _ in range(repeat):
        for name, fn in steps:
            t0 = time.perf_counter()
            fn()
            times[name].append(time.perf_counter() - t0)
    return times


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--derive-repeat", type=int, default=3)
    ap.add_argument("--skip-derive", action="store_true")
    ap.add_argument("--map-n", type=int, default=200, help="stability map points per axis")
    args = ap.parse_args(argv)
    print(f"load average: {os.getloadavg()}")
    times = _map_build_vs_eig(args.map_n, args.repeat)
    med = {k: statistics.median(v) for k, v in times.items()}
    for k, v in med.items():
        print(f"{k:52s}: median {v:.3f} s over {len(times[k])}")
    r16 = med["build real 16-state (rebalanced + first_order)"] / med["eigvals real 16-state"]
    r8 = (med["build complex 8-state (rebalanced + complex_form)"]
          / med["eigvals complex 8-state"])
    print(f"{args.map_n} x {args.map_n} map, build / eigen-solve (medians): real 16-state "
          f"{r16:.3f}, complex 8-state {r8:.3f} (target <= 0.3)")
    from rotornet_ctrl import dynamics as dyn

    base = dyn.FlightCondition.report_default()
    rng = np.random.default_rng(0)
    n = 10_000
    cond = base.replace(cg_height=rng.uniform(-1, 2, n),
                        hub_radius=rng.uniform(0.3, 2.0, n),
                        coning=rng.uniform(0.1, 0.6, n))
    args_gen = cond.generated_arguments()  # net moments evaluated once (np.unique over b/R)
    flap_args = cond.replace(net_tilt="flap").generated_arguments()
    from rotornet_ctrl.dynamics.model import _assemble

    t_mat, _ = _median(lambda: _assemble(args_gen), args.repeat)
    t_flap, _ = _median(lambda: _assemble(flap_args), args.repeat)
    t_cond, _ = _median(lambda: dyn.matrices(cond), args.repeat)
    t_first, _ = _median(lambda: dyn.first_order(cond), args.repeat)
    t_cx, _ = _median(lambda: dyn.complex_form(cond), args.repeat)
    cm = dyn.complex_form(cond)
    t_eig, _ = _median(lambda: cm.eigenvalues(), max(1, args.repeat // 2))
    print(f"matrices, {n} points, generated code only : median {t_mat:.4f} s (target < 1 s, "
          f"ratio {t_mat / 1.0:.3f}; net_tilt={base.net_tilt!r}, the default)")
    print(f"  the same, net_tilt='flap'                : median {t_flap:.4f} s (rigid/flap "
          f"{t_mat / t_flap:.2f})")
    print(f"matrices(cond), {n} points incl. net moments: median {t_cond:.4f} s")
    print(f"first_order(cond) (16-state)               : median {t_first:.4f} s")
    print(f"complex_form(cond)                         : median {t_cx:.4f} s")
    print(f"complex eigenvalues, {n} points            : median {t_eig:.4f} s")
    if not args.skip_derive:
        import subprocess

        # a fresh interpreter each time (SymPy's cache would flatter in-process repeats);
        # --check derives, renders and generates everything, then compares
        cmd = [sys.executable, str(ROOT / "derivations" / "derive_linear_model.py"), "--check"]
        t_der, ts = _median(lambda: subprocess.run(cmd, check=True, cwd=ROOT),
                            args.derive_repeat)
        print(f"derivation + LaTeX + code generation       : median {t_der:.1f} s over "
              f"{len(ts)} fresh runs {['%.1f' % t for t in ts]} (target < 15 s, ratio "
              f"{t_der / 15:.3f})")
    print(f"load average: {os.getloadavg()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
