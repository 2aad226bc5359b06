"""Benchmark: the SymPy derivation + code generation, and vectorised matrix builds.

Run: ``python tests/benchmarks/bench_dynamics.py [--repeat N] [--skip-derive]``.
Prints medians (and the load average: the machine is shared, timings are inflated).
Targets (issue 4): derivation + code generation < 2 min; matrices for 10 000
parameter points < 1 s.
"""

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]


def _median(fn, repeat):
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts), ts


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--derive-repeat", type=int, default=3)
    ap.add_argument("--skip-derive", action="store_true")
    args = ap.parse_args(argv)
    print(f"load average: {os.getloadavg()}")
    from rotornet_ctrl import dynamics as dyn

    base = dyn.FlightCondition.report_default()
    rng = np.random.default_rng(0)
    n = 10_000
    cond = base.replace(cg_height=rng.uniform(-1, 2, n),
                        hub_radius=rng.uniform(0.3, 2.0, n),
                        coning=rng.uniform(0.1, 0.6, n))
    args_gen = cond.generated_arguments()  # net moments evaluated once (np.unique over b/R)
    from rotornet_ctrl.dynamics.model import _assemble, _complex_from, _first_order_from

    t_mat, _ = _median(lambda: _assemble(args_gen, base.net_tilt), args.repeat)
    t_flap, _ = _median(lambda: _assemble(args_gen, "flap"), args.repeat)
    t_cond, _ = _median(lambda: dyn.matrices(cond), args.repeat)
    lm = _assemble(args_gen, base.net_tilt)
    t_first, _ = _median(lambda: _first_order_from(lm), args.repeat)
    t_cx, _ = _median(lambda: _complex_from(lm), args.repeat)
    cm = _complex_from(lm)
    t_eig, _ = _median(lambda: cm.eigenvalues(), max(1, args.repeat // 2))
    print(f"matrices, {n} points, generated code only : median {t_mat:.4f} s (target < 1 s, "
          f"ratio {t_mat / 1.0:.3f}; net_tilt={base.net_tilt!r}, the default)")
    print(f"  the same, net_tilt='flap'                : median {t_flap:.4f} s (rigid/flap "
          f"{t_mat / t_flap:.2f})")
    print(f"matrices(cond), {n} points incl. net moments: median {t_cond:.4f} s")
    print(f"first_order (16-state) from matrices      : median {t_first:.4f} s")
    print(f"complex form from matrices                 : median {t_cx:.4f} s")
    print(f"complex eigenvalues, {n} points            : median {t_eig:.4f} s")
    if not args.skip_derive:
        import subprocess

        # a fresh interpreter each time (SymPy's cache would flatter in-process repeats);
        # --check derives, renders and generates everything, then compares
        cmd = [sys.executable, str(ROOT / "derivations" / "derive_linear_model.py"), "--check"]
        t_der, ts = _median(lambda: subprocess.run(cmd, check=True, cwd=ROOT),
                            args.derive_repeat)
        print(f"derivation + LaTeX + code generation       : median {t_der:.1f} s over "
              f"{len(ts)} fresh runs {['%.1f' % t for t in ts]} (target < 120 s, ratio "
              f"{t_der / 120:.3f})")
    print(f"load average: {os.getloadavg()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
