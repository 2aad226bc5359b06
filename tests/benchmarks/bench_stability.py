"""Benchmark: eigen-analysis of a 200 x 200 grid of flight conditions (40,000 x 16 x 16).

Run with ``python tests/benchmarks/bench_stability.py [--n 200] [--repeat 5]``.

Measures, in one run and on the same stack of state matrices:

* ``numpy.linalg.eigvals`` on the (200, 200, 16, 16) stack (the bare floor),
* :func:`rotornet_ctrl.stability.modes.eigenvalues` (checks + sorted output),
* :func:`rotornet_ctrl.stability.modes.max_real_part` (the boundary indicator),
* building the stack from flight conditions (``dynamics.first_order`` on a
  vectorised :class:`~rotornet_ctrl.dynamics.FlightCondition`) and the whole
  build + solve of the grid,

and prints the medians and the ratio to the bare eigvals.  Target (issue 5):
the whole grid under 5 s and the analysis within 2x of bare eigvals.

If ``rotornet_ctrl.dynamics`` is not importable, the stack is a 16-state
two-plane spinning column (the closed-form test system of
``tests/test_stability_generic.py``, four coordinates per plane) so the
eigen-solve timings still mean the same thing; the script says which it used.
"""

import argparse
import os
import statistics
import time

import numpy as np

from rotornet_ctrl.stability import modes


def _model_stack(n):
    from rotornet_ctrl import dynamics

    base = dynamics.FlightCondition.report_default()
    R = float(base.net_radius)
    beta = np.radians(np.linspace(5.0, 35.0, n))[:, None]
    h = (np.linspace(-0.25, 0.45, n) * R)[None, :]
    beta, h = np.broadcast_arrays(beta, h)

    def build():
        # the Fig 37 plane: every point rebalanced (from_equilibrium), then 16 states
        cond = base.rebalanced(coning=beta, cg_height=h)
        A, _, _ = dynamics.first_order(cond)
        return np.asarray(A)

    return build, ("dynamics.first_order on a rebalanced FlightCondition grid "
                   "(coning 5-35 deg x cg height -0.25..0.45 R)")


def _generic_stack(n):
    J = np.array([[0.0, 1.0], [-1.0, 0.0]])
    rng = np.random.default_rng(1)
    Ms = rng.uniform(0.5, 2.0, size=4)
    M1 = np.diag(Ms)
    K1 = np.array([[3.0, -1.0, 0, 0], [-1.0, 2.0, -1.0, 0],
                   [0, -1.0, 2.0, -1.0], [0, 0, -1.0, 1.0]])

    def build():
        p = np.linspace(0.0, 0.8, n)[:, None, None, None]
        om = np.linspace(1.0, 20.0, n)[None, :, None, None]
        K = np.kron(np.eye(2), K1) - p * np.eye(8)
        G = om * np.kron(J, np.diag([0.0, 0.1, 0.3, 1.0]))
        M = np.kron(np.eye(2), M1)
        D = 0.02 * np.eye(8)
        shape = (n, n, 8, 8)
        return modes.first_order_form(np.broadcast_to(M, shape), np.broadcast_to(D, shape),
                                      np.broadcast_to(K, shape), np.broadcast_to(G, shape))

    return build, "generic 16-state two-plane spinning column (dynamics not importable)"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=200, help="grid points per axis")
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    try:
        build, what = _model_stack(args.n)
        build()
    except ImportError:
        build, what = _generic_stack(args.n)
    A = build()
    print(f"stack: {A.shape} {A.dtype}  ({what})")
    print(f"load: {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f} {os.getloadavg()[2]:.2f} "
          f"(1/5/15 min) on {os.cpu_count()} cores")
    steps = [
        ("bare numpy.linalg.eigvals", lambda: np.linalg.eigvals(A)),
        ("stability.modes.eigenvalues", lambda: modes.eigenvalues(A)),
        ("stability.modes.max_real_part", lambda: modes.max_real_part(A)),
        ("build stack (first_order)", build),
        ("build + max_real_part", lambda: modes.max_real_part(build())),
    ]
    # Round-robin: every repeat times every step once, so that load changes from the
    # other users of the machine hit all the steps alike.
    times = {name: [] for name, _ in steps}
    for _ in range(args.repeat):
        for name, fn in steps:
            t0 = time.perf_counter()
            fn()
            times[name].append(time.perf_counter() - t0)
    bare_med = statistics.median(times["bare numpy.linalg.eigvals"])
    bare_min = min(times["bare numpy.linalg.eigvals"])
    print(f"{'step':34s} {'median s':>9s} {'min s':>8s} {'ratio med':>10s} {'ratio min':>10s}")
    for name, ts in times.items():
        med, mn = statistics.median(ts), min(ts)
        print(f"{name:34s} {med:9.3f} {mn:8.3f} {med / bare_med:10.2f} {mn / bare_min:10.2f}")
    n_solves = A.shape[0] * A.shape[1]
    print(f"{n_solves} eigen-solves; per solve (bare): {1e6 * bare_med / n_solves:.1f} us (median)")


if __name__ == "__main__":
    main()
