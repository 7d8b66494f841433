"""P(1,1,1) events along epsilon: the exact graph (G) against the former seeded continuation and
a brute-force baseline, on the README example pump (and two more), each timed in this run; and
the same along the backlash (the graph at each value, solver/boundaries/p111_sweep.py).

- graph: ``solver.boundaries.p111_events.p111_line_events`` (method "auto": the graph (G) of
  solver/boundaries/p111_graph.py along epsilon);
- continuation: the same function with method "continuation" (pseudo-arclength from three
  complete searches; the path still used along the other parameters);
- baseline: the certified search (``p111_orbits_batch``) on a 2000-point epsilon grid plus 30
  bisection steps (each one certified search) of every cell where the sorted (admissible, stable)
  flags change: events to ~1e-12 of the range, without their kind.

Run: ``python3 -m uv run --frozen python benchmarks/bench_p111_events.py``
"""

import time

import numpy as np

from solver.boundaries.p111_events import p111_line_events
from solver.boundaries.params import along
from solver.errors import DomainError
from solver.model import Model
from solver.orbits import p111_orbits_batch

PUMPS = {"README example": Model(1e-4, 1e3, 1e-4, 2e-5, 0.2),
         "zeta 0.1": Model(2e-4, 1e3, 1.5e-4, 2e-5, 0.0, 0.1),
         "eta -0.3": Model(5e-5, 1e3, 8e-5, 2e-5, -0.3)}
LO, HI = 1e-5, 1e-4


def _best(fun, repeat):
    best, out = np.inf, None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fun()
        best = min(best, time.perf_counter() - t)
    return best, out


def _sig(os):
    return tuple(sorted((o["admissible"], o["stable"]) for o in os))


def baseline(m, name="epsilon", lo=LO, hi=HI):
    eps = np.linspace(lo, hi, 2000)

    def mods(e):
        f = {k: np.full(np.size(e), float(getattr(m, k))) for k in ("delta", "kappa", "beta", "epsilon", "eta", "zeta")}
        f[name] = np.asarray(e, float)
        return Model(f["delta"], f["kappa"], f["beta"], f["epsilon"], f["eta"], f["zeta"])
    res = p111_orbits_batch(mods(eps))
    sig = [_sig(r) for r in res]
    cells = [i for i in range(eps.size - 1) if sig[i] != sig[i + 1]]
    a, b = eps[cells], eps[np.array(cells) + 1]
    sa = [sig[i] for i in cells]
    for _ in range(30):
        mid = 0.5 * (a + b)
        try:
            r = p111_orbits_batch(mods(mid))
        except DomainError:   # the search refuses a near-double root: that cell is at its fold
            r = []
            for k, x in enumerate(mid):
                try:
                    r.append(p111_orbits_batch(mods([x]))[0])
                except DomainError:
                    a[k] = b[k] = x
                    r.append(None)
        same = np.array([x is None or _sig(x) == s for x, s in zip(r, sa)])
        a, b = np.where(same, mid, a), np.where(same, b, mid)
        a = np.where([x is None for x in r], b, a)
    return 0.5 * (a + b)


def main():
    for name, m in PUMPS.items():
        al = along(m, "epsilon")
        p111_line_events(al, LO, HI)                              # compile, warm
        p111_line_events(al, LO, HI, method="continuation")
        tg, eg = _best(lambda: p111_line_events(al, LO, HI), 3)
        tc, ec = _best(lambda: p111_line_events(al, LO, HI, method="continuation"), 1)
        tb, vb = _best(lambda: baseline(m), 1)
        print(f"{name}: graph {tg * 1e3:.0f} ms ({len(eg)} events), continuation {tc * 1e3:.0f} ms "
              f"({len(ec)} events), baseline grid 2000 + 30 bisections {tb * 1e3:.0f} ms "
              f"({len(vb)} flag changes); ratios continuation / graph {tc / tg:.1f}, "
              f"baseline / graph {tb / tg:.1f}")
        vg = sorted({e.value for e in eg})
        worst = max((min(abs(v / x - 1) for x in vg) for v in vb), default=0.0)
        print(f"  every baseline flag change within {worst:.1e} (relative) of a graph event")
    # along the backlash (the graph at each value, solver/boundaries/p111_sweep.py)
    m = Model(1e-4, 1e3, 1e-4, 7e-5, 0.2)
    lo, hi = 8e-5, 1.1e-4
    al = along(m, "beta")
    p111_line_events(al, lo, hi)
    tg, eg = _best(lambda: p111_line_events(al, lo, hi), 2)
    tc, ec = _best(lambda: p111_line_events(al, lo, hi, method="continuation"), 1)
    tb, vb = _best(lambda: baseline(m, "beta", lo, hi), 1)
    vg = sorted({e.value for e in eg})
    worst = max((min(abs(v / x - 1) for x in vg) for v in vb), default=0.0)
    print(f"README example at epsilon 7e-05 along beta in [8e-05, 1.1e-04]: graph per value "
          f"{tg * 1e3:.0f} ms ({len(eg)} events), continuation {tc * 1e3:.0f} ms ({len(ec)} events), "
          f"baseline grid 2000 + 30 bisections {tb * 1e3:.0f} ms ({len(vb)} flag changes, each within "
          f"{worst:.1e} of a graph event); ratio baseline / graph {tb / tg:.1f}")


if __name__ == "__main__":
    main()
