"""Benchmark of quantity parsing (``PYTHONPATH=. python tests/benchmarks/bench_parse.py``).

(Without ``PYTHONPATH=.`` a plain script imports the installed package, not this tree.)

Measures (medians of repeated runs):

* the number/unit splitter (:func:`rotornet_ctrl.units._split_number_unit`) on texts of
  1 k, 10 k and 100 k characters, and the ratio of the times per character (linear:
  ~1; the old longest-prefix ``float()`` search, reproduced here for comparison, grows
  with the length: quadratic);
* the whole refusal of a 100 kB command-line argument (``rotornet size --weight``,
  in-process ``cli.main``), which the length limit makes independent of the size;
* ``parse_quantity("2000 lb", ...)`` for scale.

The machine is shared: the load average is printed.
"""

import contextlib
import io
import os
from _timing import median_time as _median_time




def _old_split(text):
    # the splitter before issue 15: longest leading substring that parses as a float
    text = text.strip()
    for j in range(len(text), 0, -1):
        try:
            return float(text[:j]), text[j:].strip()
        except ValueError:
            continue
    return None, text


def main():
    from rotornet_ctrl import units as u
    from rotornet_ctrl.cli import main as cli_main

    print(f"load average: {os.getloadavg()}")
    sizes = (1_000, 10_000, 100_000)
    new, old = {}, {}
    for n in sizes:
        text = "1" * (n - 3) + " lb"  # a number, then a unit: the splitter's worst case
        bad = "x" * n  # no number at all: the old search tried every prefix
        new[n] = _median_time(lambda: (u._split_number_unit(text), u._split_number_unit(bad)), 7)
        if n <= 10_000:
            old[n] = _median_time(lambda: _old_split(bad), 3)
        print(f"n = {n:>7}: splitter {new[n] * 1e6:9.1f} us ({new[n] / n * 1e9:6.2f} ns/char)"
              + (f", old {old[n] * 1e3:8.1f} ms" if n in old else ""))
    print(f"per-character time ratio 100k/1k (linear ~1): {new[100_000] / 100 / new[1_000]:.2f}")
    print(f"old search, time ratio 10k/1k (quadratic ~100): {old[10_000] / old[1_000]:.0f}")

    argv = ["size", "--weight", "1" * 100_000 + " lb", "--velocity", "26000", "--load-factor",
            "10", "--temperature", "1000", "--material", "x37b-glass", "--safety-factor", "2"]

    def refuse():
        with contextlib.redirect_stderr(io.StringIO()):
            assert cli_main(argv) == 2

    refuse()  # imports
    print(f"refusing a 100 kB --weight through cli.main: {_median_time(refuse, 5) * 1e3:.1f} ms")
    u.parse_quantity("2000 lb", "lbf", "N", "weight")
    t = _median_time(lambda: u.parse_quantity("2000 lb", "lbf", "N", "weight"), 51)
    print(f"parse_quantity('2000 lb'): {t * 1e6:.0f} us")


if __name__ == "__main__":
    main()
