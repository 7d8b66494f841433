"""Benchmark of solver/simulate.py (plain script: prints figures, asserts nothing).

1. Finite-stiffness model, 10^4 revolutions at kappa = 1e3, delta = 1e-4 (beta = epsilon = 1e-4,
   3.2 x epsilon_crit, so the pump rattles), exact event-driven integration on one core, beside
   scipy solve_ivp (DOP853, rtol 1e-11, events at +-beta, max_step = 1/20 mesh period) on the
   same case in the same run. solve_ivp runs over fewer revolutions and its time is scaled
   linearly (said so in the output); the impact times of both are compared over that stretch.
2. Impacting model: basins of attraction on a 100 x 100 grid of initial (Phi, Psi) over 2000
   revolutions (1900 transient + 100 classified) on 2 worker processes.

Run: ``.venv/bin/python benchmarks/bench_simulate.py [--quick]`` (--quick: 20 x 20 basin grid).
"""

from __future__ import annotations

import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

from solver.model import Model  # noqa: E402
from solver.plc import epsilon_crit  # noqa: E402
from solver.simulate import basins, simulate  # noqa: E402
from solver.simulate_reference import reference_run  # noqa: E402
from solver.simulate_system import ShaftSystem  # noqa: E402


def bench_finite(revs: int = 10_000, ref_revs: int = 50) -> None:
    model = Model(delta=1e-4, kappa=1e3, beta=1e-4, epsilon=1e-4)
    start = {"phi": 0.0, "psi": 0.0}
    print(f"[finite] kappa=1e3 delta=1e-4 beta=1e-4 epsilon=1e-4 "
          f"(epsilon/epsilon_crit = {model.epsilon / epsilon_crit(model):.2f}), start {start}")
    t0 = time.perf_counter()
    res = simulate(model, "finite", start, periods=revs, points=1000, wall_seconds=600)
    t_exact = time.perf_counter() - t0
    print(f"  exact:     {revs} revolutions in {t_exact:.3f} s (one core), "
          f"{res.impact_times.size} impacts, {res.attractor.impacts_per_revolution:.3f} per rev, "
          f"attractor {res.attractor.type}; target <= 0.5 s")
    sysm = ShaftSystem.from_model(model)
    t0 = time.perf_counter()
    t_ref, reg_ref, _, _ = reference_run(sysm, 0.0, (0.0, 0.0, 4 * np.pi), float(ref_revs), rtol=1e-11)
    t_ivp = time.perf_counter() - t0
    short = simulate(model, "finite", start, periods=ref_revs, points=2)
    # entries into contact from freeplay are the impacts; every non-zero regime entered is one
    imp_ref = t_ref[(reg_ref != 0)]
    n = min(imp_ref.size, short.impact_times.size)
    dt = np.abs(imp_ref[:n] - short.impact_times[:n])
    agree = int(np.argmax(dt > 1e-8)) if np.any(dt > 1e-8) else n
    scaled = t_ivp * revs / ref_revs
    print(f"  solve_ivp: {ref_revs} revolutions in {t_ivp:.3f} s -> scaled linearly to {revs}: "
          f"{scaled:.1f} s (solve_ivp run over {ref_revs} revolutions only, then scaled)")
    print(f"  same impacts: the first {agree} impact times agree to 1e-8 (max |dt| "
          f"{dt[:agree].max() if agree else float('nan'):.1e} rev, up to tau = "
          f"{short.impact_times[max(agree - 1, 0)]:.2f}); after that the rattle is chaotic and the "
          f"reference's ~1e-12 step errors grow ~5x per impact (dt at the next ones: "
          f"{', '.join(f'{x:.0e}' for x in dt[agree:agree + 3])})")
    print(f"  speed-up exact vs solve_ivp: {scaled / t_exact:.0f}x (target >= 50)")


def bench_basins(n: int = 100) -> None:
    model = Model(delta=0.02, kappa=1e3, beta=0.02, epsilon=2e-3)
    print(f"[basins] impacting model, delta=0.02 beta=0.02 epsilon=2e-3 (epsilon/epsilon_crit = "
          f"{model.epsilon / epsilon_crit(model):.2f}), r = 1, {n} x {n} grid, 2000 revolutions, 2 workers")
    t0 = time.perf_counter()
    b = basins(model, n_phi=n, n_psi=n, periods=100, transient_periods=1900, period_tol=1e-5,
               workers=2, wall_seconds=1800)
    wall = time.perf_counter() - t0
    print(f"  {n * n} starts x 2000 revolutions in {wall:.1f} s (target <= 60 s for 100 x 100)")
    if n != 100:
        print(f"  NOTE: {n} x {n} grid only; extrapolated linearly in starts to 100 x 100: "
              f"{wall * (100 * 100) / (n * n):.0f} s (lockstep cost is sub-linear in starts, so "
              f"this overestimates)")
    print(f"  basin stability (fraction silent) = {b.basin_stability:.3f}; attractors {b.counts}; "
          f"chatter {int(b.chatter.sum())}")


if __name__ == "__main__":
    quick = "--quick" in sys.argv
    bench_finite()
    bench_basins(20 if quick else 100)
