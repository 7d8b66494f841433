"""Solver throughput: exact epsilon_crit (PLC) and P(m,1,0) existence/admissibility.

Plain script, prints figures; nothing is asserted. Run: python benchmarks/bench_solver.py
CPU time (time.process_time) is reported beside wall time: on a shared 2-core machine it is the
fairer one-core figure. Baselines are measured in the same run.
"""

from __future__ import annotations

import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")  # one core: no threaded BLAS in the baseline

import numpy as np  # noqa: E402

from solver import orbits, plc  # noqa: E402
from solver.model import Model  # noqa: E402


def timed(fn, *args, repeat=1, **kw):
    """Best of `repeat` runs (the first touches fresh memory): (result, wall s, cpu s)."""
    best = (np.inf, np.inf)
    for _ in range(repeat):
        w, c = time.perf_counter(), time.process_time()
        out = fn(*args, **kw)
        best = min(best, (time.process_time() - c, time.perf_counter() - w))
    return out, best[1], best[0]


def random_models(n, rng):
    """Typical pumps: delta, beta ~ 1e-5..1e-3, epsilon ~ 1e-6..1e-3, kappa ~ 3e2..1e4."""
    return Model(10 ** rng.uniform(-5, -3, n), 10 ** rng.uniform(2.5, 4, n), 10 ** rng.uniform(-5, -3, n),
                 10 ** rng.uniform(-6, -3, n), rng.uniform(-0.5, 0.5, n), rng.uniform(-0.5, 0.5, n))


def main():
    rng = np.random.default_rng(2026)
    n = 10**6
    models = random_models(n, rng)
    plc.epsilon_crit(random_models(1000, rng))  # warm-up
    ec, wall, cpu = timed(plc.epsilon_crit, models, repeat=5)
    rate = n / cpu
    print(f"PLC epsilon_crit, {n:.0e} designs in one call (best of 5): wall {wall:.3f} s, cpu {cpu:.3f} s, "
          f"{rate:.3g} designs/s (target >= 5e6)")
    k = 2000
    sub = [Model(models.delta[i], models.kappa[i], models.beta[i], models.epsilon[i], models.eta[i],
                 models.zeta[i]) for i in range(k)]
    ref, wl, cl = timed(lambda: [plc.epsilon_crit_linear_solve(m) for m in sub])
    loop_rate = k / cl
    err = max(abs(r / ec[i] - 1) for i, r in enumerate(ref))
    print(f"  per-design Python loop over numpy.linalg.solve: {loop_rate:.3g} designs/s; "
          f"vectorised closed form is {rate / loop_rate:.0f}x faster; max rel. difference {err:.1e}")

    n2 = 10**5
    m2 = random_models(n2, rng)
    orbits.pm10_orbits(random_models(100, rng), m_max=4)  # warm-up
    res, wall, cpu = timed(orbits.pm10_orbits, m2, m_max=4, stability=False)
    print(f"P(m,1,0) existence + exact admissibility, m_max = 4, {n2:.0e} designs: wall {wall:.2f} s, "
          f"cpu {cpu:.2f} s, {n2 / cpu:.3g} designs/s (target >= 1e5); "
          f"{res.exists.mean():.1%} of orbits exist, {res.admissible.mean():.1%} admissible")
    res, wall, cpu = timed(orbits.pm10_orbits, m2, m_max=4, stability=True)
    print(f"  with stability (multipliers of every orbit): cpu {cpu:.2f} s, {n2 / cpu:.3g} designs/s")
    k2 = 300
    one = [Model(m2.delta[i], m2.kappa[i], m2.beta[i], m2.epsilon[i], m2.eta[i], m2.zeta[i]) for i in range(k2)]
    _, wl, cl = timed(lambda: [orbits.pm10_orbits(m, m_max=4, stability=False) for m in one])
    print(f"  per-design loop over the same solver: {k2 / cl:.3g} designs/s "
          f"(vectorised is {(n2 / cpu) / (k2 / cl):.0f}x faster)")

    # the whole rattle analysis of one design (P(m,1,0) m <= 4 and the P(1,1,1) root search),
    # as /v1/rattle and /v1/report run it, beside the numpy cycle it replaced in the search
    one_model = Model(1e-4, 1e3, 2e-4, 2e-5, 0.2)
    orbits.rattle_orbits(one_model)
    _, wl, cl = timed(orbits.rattle_orbits, one_model, repeat=5)
    par = orbits._Par.of(one_model)
    pts = np.random.default_rng(1).uniform(0.01, 0.99, (20000, 2))
    consts = orbits.p111_constants(par)
    _, _, c_nb = timed(orbits.flight_scan.p111_cycle, *consts, pts[:, 0].copy(), pts[:, 1].copy(), 1.0,
                       repeat=3)
    _, _, c_np = timed(orbits._p111_cycle, par, pts[:, 0], pts[:, 1], repeat=3)
    print(f"rattle analysis of one design (P(m,1,0), m <= 4, and the P(1,1,1) search): cpu {cl * 1e3:.0f} ms; "
          f"P(1,1,1) cycle residuals at 2e4 points: compiled {c_nb * 1e3:.1f} ms, numpy {c_np * 1e3:.1f} ms "
          f"({c_np / c_nb:.1f}x)")

    # the complete rattle analysis (issue 13): P(m,1,0) m <= 4 both phases with stability and the
    # certified P(1,1,1) search, vectorised over designs, beside the former per-design path (the
    # grid + Newton + deflation search of tests/support/p111_reference.py, one design at a time)
    import sys
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
    from tests.support.p111_reference import p111_orbits_reference  # noqa: E402
    n3 = 2000
    m3 = random_models(n3, rng)
    orbits.rattle_orbits_batch(random_models(20, rng))  # warm-up
    res3, w3, c3 = timed(orbits.rattle_orbits_batch, m3, m_max=4)
    rate3 = n3 / c3
    k3 = 20
    ones = [Model(m3.delta[i], m3.kappa[i], m3.beta[i], m3.epsilon[i], m3.eta[i], m3.zeta[i]) for i in range(k3)]
    _, _, c_old = timed(lambda: [(orbits.pm10_orbits(m, m_max=4), p111_orbits_reference(m)) for m in ones])
    old_rate = k3 / c_old
    _, _, c_one = timed(lambda: [orbits.rattle_orbits(m, m_max=4) for m in ones])
    n_p111 = sum(o.type == "P(1,1,1)" for r in res3 for o in r)
    print(f"complete rattle analysis (P(m,1,0) m <= 4 + stability, certified P(1,1,1)), {n3} designs "
          f"vectorised: cpu {c3:.2f} s, {rate3:.0f} designs/s (target >= 1000); {n_p111} P(1,1,1) roots")
    print(f"  former per-design path (P(m,1,0) + grid/Newton/deflation P(1,1,1)): {old_rate:.1f} designs/s "
          f"(vectorised is {rate3 / old_rate:.0f}x faster); new path one design at a time: "
          f"{k3 / c_one:.0f} designs/s")


if __name__ == "__main__":
    main()
