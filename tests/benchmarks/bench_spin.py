"""Benchmark of the spin-rate control (plain script: ``python tests/benchmarks/bench_spin.py``).

Measures (medians of repeated runs, CPU time beside wall time: the machine is shared):

* one closed-loop cr247-fig19 trajectory for each actuator (hub motor, rim rockets,
  vanes, each at its default authority, constraint mode), against the open-loop
  constant-margin run of the same case and the open-loop coupled spin-decay run;
  issue 10's target: closed loop <= 2x the constant-margin run.  The hub motor's
  ratio is also printed for a cold run that pays for the case's reference runs too
  (the constant-margin run and the held spin decay that give the starting spin rate,
  once per case); the others have the references done, as in every run after the
  first for a case;
* the number of right-hand-side evaluations of each run (load-independent: the
  step count is what the ratio is made of), by the solvers and in all (with the
  switching guards located on the dense output and the runner's stiff-phase checks);
* the same closed loop with on/off rim rockets flown pulse by pulse, and in
  program-tracking mode;
* ``spin-trade`` over 20 rotor masses (hub motor), target < 60 s.
"""

import argparse
import dataclasses
import itertools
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


def _rhs_calls(fn):
    """(right-hand-side calls by the solvers, all evaluations of the system's rates).

    The second also counts the evaluations outside the solvers: the switching guards
    located on the dense output (on/off pulses, the drive loop's modes) and the runner's
    stiff-phase checks.
    """
    from rotornet_ctrl.entry import runner

    orig, orig_ev = runner.EntrySystem.rhs, runner.EntrySystem.evaluate
    n = [0, 0]

    def counted(self, t, x):
        n[0] += 1
        return orig(self, t, x)

    def counted_ev(self, t, x):
        n[1] += 1
        return orig_ev(self, t, x)

    runner.EntrySystem.rhs = counted
    runner.EntrySystem.evaluate = counted_ev
    try:
        fn()
    finally:
        runner.EntrySystem.rhs = orig
        runner.EntrySystem.evaluate = orig_ev
    return n


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--skip-trade", action="store_true")
    ap.add_argument("--skip-program", action="store_true")
    args = ap.parse_args(argv)

    from rotornet_ctrl.actuators import PulsedRimRockets, make_actuator
    from rotornet_ctrl.entry import load_case, simulate
    from rotornet_ctrl.guidance import modulator as md
    from rotornet_ctrl.guidance import spin as sp
    from rotornet_ctrl.guidance.trade import spin_trade

    print(f"load average: {os.getloadavg()}")
    case = load_case("cr247-fig19")
    w0 = sp.initial_spin_rate(case)
    act = make_actuator("hub-motor", case.radius)
    rockets = make_actuator("rim-rockets", case.radius)
    vanes = make_actuator("vanes", case.radius)
    pulsed = PulsedRimRockets(case.radius, 150.0)
    simulate(case, "constant-margin")  # warm the net table
    fresh = (dataclasses.replace(case, name=f"bench-{i}") for i in itertools.count())
    runs = {
        "constant-margin (open loop)": lambda: simulate(case, "constant-margin"),
        "spin decay coupled (open)": lambda: simulate(case, "spin-decay", hold_trajectory=False,
                                                      initial_spin_rate=w0),
        "closed loop, constraint": lambda: sp.run_closed_loop(case, act),
        "closed loop, rim rockets": lambda: sp.run_closed_loop(case, rockets),
        "closed loop, vanes": lambda: sp.run_closed_loop(case, vanes),
        "closed loop, cold (+refs)": lambda: sp.run_closed_loop(next(fresh), act),
        "pulsed rim rockets": lambda: md.fly_pulsed(case, pulsed, 0.02),
    }
    if not args.skip_program:
        big = make_actuator("hub-motor", case.radius, max_torque=1e7, max_payload_spin=1e6)
        runs["closed loop, program"] = lambda: sp.run_closed_loop(case, big, mode="program")
    cm = None
    for name, fn in runs.items():
        wall, cpu = _median_time(fn, args.repeat)
        calls, evals = (_rhs_calls(runs[name]) if "cold" not in name
                        else (float("nan"), float("nan")))
        if cm is None:
            cm = (cpu, calls, evals)
        print(f"{name:30s} wall {wall:7.3f} s  cpu {cpu:7.3f} s  ratio {cpu / cm[0]:5.1f}x  "
              f"rhs calls {calls:6.0f} ({calls / cm[1]:4.1f}x)  evaluations {evals:6.0f} "
              f"({evals / cm[2]:4.1f}x)")
    print("issue 10's target: a closed-loop trajectory <= 2x the constant-margin run")
    if not args.skip_trade:
        tt = _median_time(lambda: spin_trade(case, "hub-motor", n=20), 1)
        print(f"spin-trade, 20 rotor masses   wall {tt[0]:7.1f} s  cpu {tt[1]:7.1f} s  "
              "(target < 60 s)")


if __name__ == "__main__":
    main()
