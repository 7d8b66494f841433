"""Benchmarks of the operating envelope (issue 12), one section per part.

Run: ``.venv/bin/python benchmarks/bench_envelope.py [section ...]`` (default: every section).

Sections (each prints its figures beside a baseline measured in the same run):

- ``robust`` (solver.optimise.robust): a speed-robust mass redistribution (max_worst_case_margin
  over a speed range, exchange method + exact-envelope verification), target under 50 ms,
  beside the single-speed optimisation of solver.optimise.mass on the same design and
  constraints; below the mesh resonance and with the resonance inside the range.

The envelope's own sections (one envelope with its exact worst point beside a dense grid; an
envelope job over 10^5 designs) are added beside this one by the envelope module's owner.
"""

from __future__ import annotations

import statistics
import sys
import time

from solver.model import Design
from solver.optimise import optimise_mass


def _median_ms(fn, repeat: int = 15) -> float:
    fn()                                   # warm: NLPs built, kernels loaded
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1e3 * statistics.median(times)


def section_robust() -> None:
    print("== speed-robust mass redistribution (solver.optimise.robust)")
    pump = Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, 1e-6, 3000.0)
    box = {"max_removal_fraction_x": 0.2, "max_removal_fraction_y": 0.2,
           "max_addition_x": 0.02, "max_addition_y": 0.02}
    single = _median_ms(lambda: optimise_mass(pump, box, "max_epsilon_crit"))
    print(f"single-speed max_epsilon_crit (baseline):          {single:7.1f} ms")
    for label, rng, p in (("1000-6000 rpm, viscous drag", (1000.0, 6000.0), 0.0),
                          ("1000-30000 rpm, resonance inside", (1000.0, 30000.0), 0.0),
                          ("2000-25000 rpm, p = -1, resonance inside", (2000.0, 25000.0), -1.0)):
        res = optimise_mass(pump, box, "max_worst_case_margin", speed_rpm_range=rng,
                            drag_law={"exponent": p})
        ms = _median_ms(lambda: optimise_mass(pump, box, "max_worst_case_margin",
                                              speed_rpm_range=rng, drag_law={"exponent": p}))
        sr = res.speed_robust
        print(f"speed-robust {label:<40s} {ms:7.1f} ms  ({ms / single:4.1f}x single; target < 50 ms)"
              f"  status {res.status}, worst margin {sr['worst_margin_before']:.4g} -> "
              f"{sr['worst_margin_after']:.4g} at {sr['worst_speed_rpm_after']:.1f} rpm, "
              f"{res.solver.starts} IPOPT runs")


SECTIONS = {"robust": section_robust}


def main(argv: list[str]) -> None:
    names = argv or list(SECTIONS)
    for name in names:
        SECTIONS[name]()


if __name__ == "__main__":
    main(sys.argv[1:])
