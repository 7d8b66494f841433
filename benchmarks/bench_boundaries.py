"""Benchmarks of the design-space boundaries (issue 11), each beside a baseline run in the same
process. Plain script: ``python3 -m uv run --frozen python benchmarks/bench_boundaries.py``
(optionally a section name: ``events``, ``continuation``, ``curves``).

Sections (each a function in SECTIONS; other sections add theirs there):

- events: one-parameter events (PLC and every P(m,1,0), m_max = 4) along epsilon over
  [0, 1e-3] for 20 random pumps, one pump per call and all 20 in one batched call, beside the
  baseline "grid + bisection on flags": pm10_orbits on a 2000-point grid (geometric and linear
  halves), then every flag change (exists, both faces, stable, PLC) bisected 40 times; also the
  report's margins (9 design keys, up and down) of one design, and the P(1,1,1) events of the
  paper pump along epsilon (its continuation, seeded by three complete P(1,1,1) searches).

- continuation: a continuation of about 200 points of P(1,1,0) along epsilon through its existence fold
  (with its events located on their conditions), beside the baseline "grid + bisection on
  flags": pm10_orbits on a 200-point grid of the same range, then every flag change (exists,
  admissible in/out, stable in) bisected to 1e-10 relative.
- curves: the Fig. 4 diagram (delta, epsilon; m = 1, 2) traced by continuation, beside the
  baseline "grid + bisection on flags": for 60 rows of delta, every flag change along epsilon
  bisected to 1e-10 relative (vectorised over the rows).
"""

from __future__ import annotations

import sys
import time

import numpy as np

from solver.model import Model

PAPER = Model(1e-4, 1e3, 1e-4, 2e-5, 0.2, 0.0)


def _best(fn, repeat=5):
    best, out = np.inf, None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def _bisect_flags(models_at, flags_of, lo, hi, iters=40):
    """Vectorised bisection (in log) of every flag change between the grid values lo < hi."""
    a, b = np.log(lo), np.log(hi)
    fa = flags_of(models_at(np.exp(a)))
    for _ in range(iters):
        c = 0.5 * (a + b)
        fc = flags_of(models_at(np.exp(c)))
        same = fc == fa
        a, fa = np.where(same, c, a), np.where(same, fc, fa)
        b = np.where(same, b, c)
    return np.exp(0.5 * (a + b))


def continuation():
    from solver.boundaries.continuation import continue_orbit
    from solver.orbits import pm10_orbits

    rng = (1e-9, 1e-4)
    orbit = {"orbit": "P(m,1,0)", "m": 1, "phase": "in"}
    # `points` is a cap; 270 gives a branch of about 200 points here
    continue_orbit(PAPER, "epsilon", rng, orbit, points=270, switch=False)   # compile, warm

    def run():
        return continue_orbit(PAPER, "epsilon", rng, orbit, points=270, switch=False)

    def run_switch():
        return continue_orbit(PAPER, "epsilon", rng, orbit, points=270, switch=True)

    def models_at(e):
        return Model(PAPER.delta, PAPER.kappa, PAPER.beta, e, PAPER.eta, PAPER.zeta)

    def flags_of(mod):
        r = pm10_orbits(mod, m_max=1)
        return np.stack([r.exists[..., 0, 0], r.admissible[..., 0, 0], r.admissible[..., 0, 1],
                         r.stable[..., 0, 0]], axis=-1).astype(int) @ np.array([1, 2, 4, 8])

    def baseline():
        grid = np.geomspace(*rng, 200)
        r = pm10_orbits(models_at(grid), m_max=1)
        f = flags_of(models_at(grid))
        k = np.flatnonzero(f[1:] != f[:-1])
        return r, _bisect_flags(models_at, flags_of, grid[k], grid[k + 1])

    t, br = _best(run)
    t2, br2 = _best(run_switch, 3)
    tb, (_, ev) = _best(baseline)
    print(f"continuation, P(1,1,0) along epsilon {rng}: {len(br.values)} points, "
          f"{len(br.events)} events, reason {br.reason}: {t * 1e3:.0f} ms "
          f"({t / len(br.values) * 1e3:.2f} ms/point)")
    print(f"  with the switch to P(2,2,0) at the period doubling: {len(br2.values)} + "
          f"{sum(len(c.values) for c in br2.children)} points: {t2 * 1e3:.0f} ms")
    print(f"  baseline grid (200) + bisection on flags ({len(ev)} changes to 1e-10): "
          f"{tb * 1e3:.0f} ms; ratio baseline / continuation {tb / t:.2f}")


def curves():
    from solver.boundaries import conditions as cond
    from solver.boundaries.curves import boundary_curves

    rect = ("delta", (1e-5, 3e-3), "epsilon", (1e-10, 5e-4))
    boundary_curves(PAPER, *rect, ms=(1, 2))   # compile, warm

    def run():
        return boundary_curves(PAPER, *rect, ms=(1, 2), wall_seconds=60)

    deltas = np.geomspace(1e-5, 3e-3, 60)
    eps = np.geomspace(1e-10, 5e-4, 200)

    def flags_of(mod):
        pm = cond.pm10_conditions(mod, 2)
        plc = cond.plc(mod) > 0
        bits = [plc] + [pm.exists[..., m, 0] for m in range(2)]
        for m in range(2):
            for k in range(2):
                bits += [pm.admissible[..., m, k], pm.period_doubling[..., m, k] > 0]
        return np.stack(bits, axis=-1).astype(int) @ (2 ** np.arange(len(bits)))

    def baseline():
        dd, ee = np.meshgrid(deltas, eps, indexing="ij")
        f = flags_of(Model(dd, PAPER.kappa, PAPER.beta, ee, PAPER.eta, PAPER.zeta))
        i, j = np.nonzero(f[:, 1:] != f[:, :-1])
        d = deltas[i]
        return _bisect_flags(lambda e: Model(d, PAPER.kappa, PAPER.beta, e, PAPER.eta, PAPER.zeta),
                             flags_of, eps[j], eps[j + 1])

    t, res = _best(run, 3)
    tb, pts = _best(baseline, 3)
    nv = sum(len(c["values"]) for c in res["curves"])
    print(f"curves, Fig. 4 (delta, epsilon), m = 1, 2: {len(res['curves'])} curves, {nv} vertices, "
          f"{res['reason']}: {t * 1e3:.0f} ms")
    print(f"  baseline 60 x 200 grid + bisection on flags ({len(pts)} boundary points to 1e-10): "
          f"{tb * 1e3:.0f} ms; ratio baseline / curves {tb / t:.2f}")


def events():
    from solver.boundaries.events import lines_events, one_parameter_events
    from solver.boundaries.margins import pump_margins
    from solver.model import Design
    from solver.orbits import pm10_orbits
    from solver.plc import epsilon_crit

    rng = np.random.default_rng(0)
    pumps = [Model(10 ** rng.uniform(-4.5, -3), 10 ** rng.uniform(2, 5), 10 ** rng.uniform(-4.5, -3),
                   1e-5, rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)) for _ in range(20)]
    lo, hi = 0.0, 1e-3
    one_parameter_events(pumps[0], "epsilon", lo, hi, 4, p111=False)   # compile, warm

    def run_each():
        return [one_parameter_events(p, "epsilon", lo, hi, 4, p111=False) for p in pumps]

    def run_batched():
        return lines_events([(p, "epsilon", lo, hi) for p in pumps], m_max=4)

    def flags_of(p, e):
        mod = Model(p.delta, p.kappa, p.beta, e, p.eta, p.zeta)
        r = pm10_orbits(mod, m_max=4)
        beta = np.asarray(mod.beta)
        bits = [np.asarray(epsilon_crit(mod) > e).reshape(-1, 1)]
        bits += [r.exists[..., 0].reshape(-1, 4),
                 (r.exists & (r.min_phi > -beta)).reshape(-1, 8),
                 (r.exists & (r.max_phi <= beta)).reshape(-1, 8),
                 (r.exists & np.all(np.abs(r.multipliers) < 1, axis=-1)).reshape(-1, 8)]
        return np.concatenate(bits, axis=-1)

    def baseline():
        out = []
        for p in pumps:
            grid = np.unique(np.concatenate([np.linspace(lo, hi, 1000), np.geomspace(hi * 1e-10, hi, 1000)]))
            f = flags_of(p, grid)
            k, c = np.nonzero(f[1:] != f[:-1])
            a, b = grid[k], grid[k + 1]
            fa = f[k, c]
            for _ in range(40):
                mid = 0.5 * (a + b)
                same = flags_of(p, mid)[np.arange(mid.size), c] == fa
                a, b = np.where(same, mid, a), np.where(same, b, mid)
            out.append(0.5 * (a + b))
        return out

    def cpu(fn, repeat=3):
        best = np.inf
        for _ in range(repeat):
            c = time.process_time()
            fn()
            best = min(best, time.process_time() - c)
        return best

    t1, ev = _best(run_each, 3)
    t2, _ = _best(run_batched, 3)
    tb, ref = _best(baseline, 1)
    c1, cb = cpu(run_each), cpu(baseline, 1)
    n_ev = sum(len(e) for e in ev)
    print(f"events, m_max = 4, epsilon in [0, 1e-3], 20 random pumps ({n_ev} events): "
          f"{t1 / 20 * 1e3:.1f} ms per pump one call each, {t2 / 20 * 1e3:.1f} ms per pump batched "
          f"(wall clock); process CPU time {c1 / 20 * 1e3:.1f} ms per pump")
    print(f"  baseline 2000-point grid + 40 bisections on flags ({sum(len(r) for r in ref)} "
          f"changes): {tb / 20 * 1e3:.0f} ms per pump wall, {cb / 20 * 1e3:.0f} ms CPU; "
          f"ratio baseline / events {tb / t1:.1f}")
    d = Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, 1e-6, 3000.0)
    pump_margins(d)
    tm, ms = _best(lambda: pump_margins(d), 3)
    print(f"  report margins of one design (9 design keys, up and down, {len(ms)} margins): "
          f"{tm * 1e3:.0f} ms")
    tp, evp = _best(lambda: one_parameter_events(PAPER, "epsilon", 1e-5, 1e-4, 1, p111=True), 1)
    n111 = sum(e.orbit == "P(1,1,1)" for e in evp)
    print(f"  with P(1,1,1) (paper pump, epsilon in [1e-5, 1e-4], {n111} P(1,1,1) events): "
          f"{tp * 1e3:.0f} ms")


SECTIONS = {"events": events, "continuation": continuation, "curves": curves}

if __name__ == "__main__":
    for name in sys.argv[1:] or list(SECTIONS):
        SECTIONS[name]()
