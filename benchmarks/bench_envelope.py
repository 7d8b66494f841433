"""Benchmarks of the operating envelope (issue 12), one section per part.

Run: ``.venv/bin/python benchmarks/bench_envelope.py [section ...] [--designs 100000] [--repeat 7]``
(default: every section). Each section prints its figures beside a baseline measured in the same
run; the load average is printed first (the machine is shared: envelope figures are the best of
``--repeat`` runs, the run least disturbed by other programs).

- ``envelope``: one envelope of the example pump of the README (resonance dip inside
  1000..30000 rpm, drag exponent 1). ``worst_point`` (branch and bound + Newton: the proven
  global minimum) and the whole ``envelope`` call (worst point, rattle crossings, 201-point
  curve, closed-form probability) beside the dense-grid baseline: eccentricity_crit on 10^5
  equally spaced speeds and its smallest value (one vectorised call), whose relative error
  against the exact minimum is printed (a grid does not find the dip's bottom). Target < 5 ms.
- ``job``: a Sobol sweep of ``--designs`` designs (inertia_x, damping_y, mesh_stiffness) with
  analysis ``envelope`` (points 0, outputs worst / rattle_speeds / probability_silent) through
  POST /v1/jobs on a TestClient app with the local executor, from submission to done (the best
  of ``--repeat`` // 2 jobs on one server, and the first one, which starts the workers); beside the
  vectorised solver call alone (``worst_point`` + ``level_crossings`` over all designs) and the
  dense-grid baseline of 2000 speeds per design (on a tenth of the designs, scaled). Target
  < 10 s for 10^5 designs.
- ``robust`` (solver.optimise.robust): a speed-robust mass redistribution (max_worst_case_margin
  over a speed range, exchange method + exact-envelope verification), target under 50 ms,
  beside the single-speed optimisation of solver.optimise.mass on the same design and
  constraints; below the mesh resonance and with the resonance inside the range.
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time

import numpy as np

from solver.envelope import (Distribution, eccentricity_crit_at, envelope, level_crossings,
                             worst_point)
from solver.model import Design
from solver.optimise import optimise_mass

PUMP = Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, 1e-6, 3000.0)
RANGE = (1000.0, 30000.0)
P = 1.0


def best_of(fn, repeat):
    out, times = None, []
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return min(times), out


def one_envelope(repeat: int) -> None:
    worst_point(PUMP, *RANGE, P)   # compile / warm
    n_inner = 20
    t_w, w = best_of(lambda: [worst_point(PUMP, *RANGE, P) for _ in range(n_inner)][-1], repeat)
    t_w /= n_inner
    dist = Distribution("rayleigh", scale=8e-7)
    t_e, _ = best_of(lambda: [envelope(PUMP, RANGE, P, 201, dist) for _ in range(n_inner)][-1], repeat)
    t_e /= n_inner
    grid = np.linspace(*RANGE, 100_000)
    t_g, ec = best_of(lambda: eccentricity_crit_at(PUMP, grid, P), repeat)
    exact = w.eccentricity_crit[0]
    print("one envelope (example pump, 1000..30000 rpm, p = 1, dip at the mesh resonance):")
    print(f"  exact worst point (branch and bound + Newton): {1e3 * t_w:8.3f} ms   "
          f"speed {w.speed_rpm[0]:.9g} rpm, eccentricity_crit {exact:.6e} m, "
          f"{w.cells[0]} cells")
    print(f"  whole envelope (worst, crossings, 201-point curve, probability): {1e3 * t_e:8.3f} ms")
    print(f"  dense-grid baseline, 10^5 speeds:             {1e3 * t_g:8.3f} ms   "
          f"grid minimum {ec.min():.6e} m (relative error {ec.min() / exact - 1:+.3e})")
    print(f"  ratio grid / exact worst point: {t_g / t_w:.1f}x")


def designs(n: int, seed: int = 1):
    from scipy.stats import qmc

    u = qmc.Sobol(3, scramble=True, seed=seed).random(n)
    cols = {k: np.full(n, v) for k, v in PUMP.as_dict().items()}
    cols["inertia_x"] = 0.03 + 0.06 * u[:, 0]
    cols["damping_y"] = 1.5e-4 + 2e-4 * u[:, 1]
    cols["mesh_stiffness"] = 2e7 + 6e7 * u[:, 2]
    return Design(**cols)


def job(n: int, repeat: int) -> None:
    from fastapi.testclient import TestClient

    from app.main import create_app
    from app.schemas import EXAMPLE_DESIGN
    from app.settings import Settings

    d = designs(n)
    worst_point(designs(64), *RANGE, P)   # warm

    def solver():
        w = worst_point(d, *RANGE, P)
        level_crossings(d, *RANGE, d.eccentricity, P, worst_eccentricity_crit=w.eccentricity_crit)
        return w
    t_s, w = best_of(solver, repeat)
    sub = designs(n // 10)
    grid = np.linspace(*RANGE, 2000)

    def grid_min():
        out = np.empty(sub.inertia_x.size)
        for a in range(0, out.size, 500):
            b = min(a + 500, out.size)
            cols = {k: np.asarray(v)[a:b, None] for k, v in sub.as_dict().items()}
            out[a:b] = eccentricity_crit_at(Design(**cols), grid[None, :], P).min(axis=1)
        return out
    t_g, gm = best_of(grid_min, max(1, repeat // 3))
    exact_sub = worst_point(sub, *RANGE, P).eccentricity_crit
    miss = np.mean(gm > exact_sub * 1.01)

    spec = {"kind": "sweep", "base": {"design": EXAMPLE_DESIGN}, "analysis": "envelope",
            "axes": {"inertia_x": {"start": 0.03, "stop": 0.09},
                     "damping_y": {"start": 1.5e-4, "stop": 3.5e-4},
                     "mesh_stiffness": {"start": 2e7, "stop": 8e7}},
            "sampling": "sobol", "samples": n, "seed": 1,
            "options": {"speed_rpm": list(RANGE), "drag_law": {"exponent": P}, "points": 0,
                        "eccentricity_distribution": {"kind": "rayleigh", "scale": 8e-7}},
            "outputs": ["worst", "rattle_speeds", "probability_silent"]}
    times = []
    with tempfile.TemporaryDirectory() as tmp:
        settings = Settings(db_path=os.path.join(tmp, "jobs.sqlite3"))
        with TestClient(create_app(settings)) as c:
            for _ in range(max(1, repeat // 2)):
                t = time.perf_counter()
                r = c.post("/v1/jobs", json=spec)
                assert r.status_code == 202, r.text
                jid = r.json()["id"]
                while True:
                    s = c.get(f"/v1/jobs/{jid}").json()
                    if s["status"] in ("done", "failed", "cancelled"):
                        break
                    time.sleep(0.02)
                times.append(time.perf_counter() - t)
                assert s["status"] == "done" and s["failed_items"] == 0, s
    t_j = min(times)
    print(f"\nenvelope job over {n} designs (Sobol sweep of inertia_x, damping_y, mesh_stiffness; "
          f"1000..30000 rpm, p = 1):")
    print(f"  job, submission to done (local executor):  {t_j:8.3f} s   "
          f"({1e6 * t_j / n:.1f} us per design; best of {len(times)} jobs on one server, whose "
          f"worker processes stay up; the first job, paying the workers' start: {times[0]:.3f} s)")
    print(f"  solver alone (worst_point + level_crossings, vectorised): {t_s:8.3f} s   "
          f"(job overhead {t_j / t_s:.2f}x)")
    print(f"  dense-grid baseline (2000 speeds per design, {n // 10} designs, scaled to {n}): "
          f"{10 * t_g:8.3f} s   (ratio grid / solver {10 * t_g / t_s:.1f}x; the grid misses the "
          f"exact worst margin by more than 1 % for {100 * miss:.1f} % of the designs)")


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


SECTIONS = ("envelope", "job", "robust")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("sections", nargs="*", help=f"any of {', '.join(SECTIONS)} (default: all)")
    ap.add_argument("--designs", type=int, default=100_000)
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    names = args.sections or list(SECTIONS)
    unknown = sorted(set(names) - set(SECTIONS))
    if unknown:
        ap.error(f"unknown section(s) {', '.join(unknown)}; choose from {', '.join(SECTIONS)}")
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    for name in names:
        if name == "envelope":
            one_envelope(args.repeat)
        elif name == "job":
            job(args.designs, args.repeat)
        else:
            section_robust()


if __name__ == "__main__":
    main()
