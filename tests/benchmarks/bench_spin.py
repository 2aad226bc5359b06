"""Benchmark of the spin-rate control (plain script: ``python tests/benchmarks/bench_spin.py``).

Measures (medians of repeated runs, CPU time beside wall time: the machine is shared):

* one closed-loop cr247-fig19 trajectory (hub motor at its default authority,
  constraint mode), against the open-loop constant-margin run of the same case and
  the open-loop coupled spin-decay run; issue 10's target: closed loop <= 2x the
  constant-margin run;
* the same in program-tracking mode;
* ``spin-trade`` over 20 rotor masses (hub motor), target < 60 s.
"""

import argparse
import os
import statistics
import time


def _median_time(fn, repeat):
    wall, cpu = [], []
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        fn()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return statistics.median(wall), statistics.median(cpu)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--skip-trade", action="store_true")
    args = ap.parse_args(argv)

    from rotornet_ctrl.actuators import make_actuator
    from rotornet_ctrl.entry import load_case, simulate
    from rotornet_ctrl.guidance import spin as sp
    from rotornet_ctrl.guidance.trade import spin_trade

    print(f"load average: {os.getloadavg()}")
    case = load_case("cr247-fig19")
    w0 = sp.initial_spin_rate(case)
    act = make_actuator("hub-motor", case.radius)
    simulate(case, "constant-margin")  # warm the net table
    cm = _median_time(lambda: simulate(case, "constant-margin"), args.repeat)
    sd = _median_time(lambda: simulate(case, "spin-decay", hold_trajectory=False,
                                       initial_spin_rate=w0), args.repeat)
    cl = _median_time(lambda: sp.run_closed_loop(case, act, omega0=w0), args.repeat)
    pr = _median_time(lambda: sp.run_closed_loop(
        case, make_actuator("hub-motor", case.radius, max_torque=1e7, max_payload_spin=1e6),
        mode="program"), args.repeat)
    print(f"constant-margin (open loop)   wall {cm[0]:7.3f} s  cpu {cm[1]:7.3f} s")
    print(f"spin decay coupled (open)     wall {sd[0]:7.3f} s  cpu {sd[1]:7.3f} s")
    print(f"closed loop, constraint       wall {cl[0]:7.3f} s  cpu {cl[1]:7.3f} s  "
          f"ratio to constant margin {cl[1] / cm[1]:6.1f}x (target <= 2x), "
          f"to spin decay {cl[1] / sd[1]:5.1f}x")
    print(f"closed loop, program tracking wall {pr[0]:7.3f} s  cpu {pr[1]:7.3f} s  "
          f"ratio to constant margin {pr[1] / cm[1]:6.1f}x")
    if not args.skip_trade:
        tt = _median_time(lambda: spin_trade(case, "hub-motor", n=20), 1)
        print(f"spin-trade, 20 rotor masses   wall {tt[0]:7.1f} s  cpu {tt[1]:7.1f} s  "
              "(target < 60 s)")


if __name__ == "__main__":
    main()
