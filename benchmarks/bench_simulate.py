"""Benchmark of solver/simulate/ (plain script: prints figures, asserts nothing).

1. Finite-stiffness model, 10^4 revolutions at kappa = 1e3, delta = 1e-4 (beta = epsilon = 1e-4,
   3.2 x epsilon_crit, so the pump rattles), exact event-driven integration (compiled loop) on one
   core, beside scipy solve_ivp (DOP853, rtol 1e-11, events at +-beta, max_step = 1/20 mesh
   period) on the same case in the same run. solve_ivp runs over fewer revolutions and its time
   is scaled linearly (said so in the output); the impact times of both are compared over that
   stretch. The exact run is repeated (best and median printed, wall and CPU time).
2. Impacting model: basins of attraction on a 100 x 100 grid of initial (Phi, Psi) over 2000
   revolutions (1900 transient + 100 classified) with 2 workers, once on 2 threads (numba
   prange, the default) and once on 2 processes.
3. Finite-stiffness model (kappa = 1e3): the same basin map on 2 threads.
4. Basins that settle (issue 13): a 100 x 100 basins job (POST /v1/jobs, local executor with 2
   worker processes, polled until done, results read) for the report-``silent`` pump of the
   issue (delta = beta = 1e-2, epsilon = 1e-5) and a ``coexisting`` one (epsilon = 1e-3), budget
   2000 revolutions per start, beside the same map by a direct basins() call on 2 threads, and
   beside the previous path in the same run: the solver as it was before this change (commit
   b0897cd, extracted with ``git archive`` into a temporary directory and run in a subprocess,
   2 threads), which classified after the fixed transient (its ``other`` is what the new map
   calls ``unsettled`` or identifies).

The machine is shared: every figure is printed with its CPU time beside the wall time, and the
load average at the start of each part.

Run: ``.venv/bin/python benchmarks/bench_simulate.py [--quick] [--basins-job]`` (--quick: 20 x 20
basin grids; --basins-job: part 4 only).
"""

from __future__ import annotations

import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

import solver.simulate.basin_maps as simulate_module  # noqa: E402
from solver.model import Model  # noqa: E402
from solver.plc import epsilon_crit  # noqa: E402
from solver.simulate import basins, simulate  # noqa: E402
from solver.simulate.reference import reference_run  # noqa: E402
from solver.simulate.system import ShaftSystem  # noqa: E402


def _load() -> str:
    return "load average %.2f %.2f %.2f on %d cores" % (*os.getloadavg(), os.cpu_count())


def _timed(fn):
    """(result, wall [s], CPU of this process and of its reaped children [s])."""
    c0, w0 = os.times(), time.perf_counter()
    out = fn()
    w1, c1 = time.perf_counter(), os.times()
    cpu = (c1.user - c0.user + c1.system - c0.system
           + c1.children_user - c0.children_user + c1.children_system - c0.children_system)
    return out, w1 - w0, cpu


def bench_finite(revs: int = 10_000, ref_revs: int = 50, repeat: int = 5) -> None:
    model = Model(delta=1e-4, kappa=1e3, beta=1e-4, epsilon=1e-4)
    start = {"phi": 0.0, "psi": 0.0}
    print(f"[finite] kappa=1e3 delta=1e-4 beta=1e-4 epsilon=1e-4 "
          f"(epsilon/epsilon_crit = {model.epsilon / epsilon_crit(model):.2f}), start {start}; {_load()}")
    _, w_first, _ = _timed(lambda: simulate(model, "finite", start, periods=1, points=2))
    print(f"  first call (loads the compiled loop from numba's cache, or compiles it): {w_first:.2f} s")
    walls, cpus = [], []
    for _ in range(repeat):
        res, w, c = _timed(lambda: simulate(model, "finite", start, periods=revs, points=1000,
                                            wall_seconds=600))
        walls.append(w)
        cpus.append(c)
    t_exact = min(walls)
    print(f"  exact:     {revs} revolutions in {t_exact:.3f} s wall (best of {repeat}; median "
          f"{np.median(walls):.3f} s; CPU best {min(cpus):.3f} s) on one core, "
          f"{res.impact_times.size} impacts, {res.attractor.impacts_per_revolution:.3f} per rev, "
          f"attractor {res.attractor.type}; target <= 0.5 s")
    sysm = ShaftSystem.from_model(model)
    (t_ref, reg_ref, _, _), t_ivp, c_ivp = _timed(
        lambda: reference_run(sysm, 0.0, (0.0, 0.0, 4 * np.pi), float(ref_revs), rtol=1e-11))
    short = simulate(model, "finite", start, periods=ref_revs, points=2)
    # entries into contact from freeplay are the impacts; every non-zero regime entered is one
    imp_ref = t_ref[(reg_ref != 0)]
    n = min(imp_ref.size, short.impact_times.size)
    dt = np.abs(imp_ref[:n] - short.impact_times[:n])
    agree = int(np.argmax(dt > 1e-8)) if np.any(dt > 1e-8) else n
    scaled = t_ivp * revs / ref_revs
    print(f"  solve_ivp: {ref_revs} revolutions in {t_ivp:.3f} s wall (CPU {c_ivp:.3f} s) -> scaled "
          f"linearly to {revs}: {scaled:.1f} s (solve_ivp run over {ref_revs} revolutions only, then scaled)")
    print(f"  same impacts: the first {agree} impact times agree to 1e-8 (max |dt| "
          f"{dt[:agree].max() if agree else float('nan'):.1e} rev, up to tau = "
          f"{short.impact_times[max(agree - 1, 0)]:.2f}); after that the rattle is chaotic and the "
          f"reference's ~1e-12 step errors grow ~5x per impact (dt at the next ones: "
          f"{', '.join(f'{x:.0e}' for x in dt[agree:agree + 3])})")
    print(f"  speed-up exact vs solve_ivp: {scaled / t_exact:.0f}x wall, "
          f"{c_ivp * revs / ref_revs / min(cpus):.0f}x CPU (target >= 50)")


def _basins(model, n, stiffness, workers, mode):
    simulate_module.BASIN_PARALLEL = mode
    return _timed(lambda: basins(model, n_phi=n, n_psi=n, periods=100, transient_periods=1900,
                                 period_tol=1e-5, workers=workers, wall_seconds=1800,
                                 stiffness=stiffness))


def bench_basins(n: int = 100) -> None:
    model = Model(delta=0.02, kappa=1e3, beta=0.02, epsilon=2e-3)
    ratio = model.epsilon / epsilon_crit(model)
    # warm-up: load (or compile) the serial and the prange loops outside the timings
    for mode in ("threads", "processes"):
        _basins(model, 2, "impact", 2, mode)
    _basins(model, 2, "finite", 2, "threads")
    extra = "" if n == 100 else (f"; NOTE: {n} x {n} grid only, x {(100 * 100) / (n * n):.0f} "
                                 f"starts for 100 x 100")
    for stiffness, modes in (("impact", ("threads", "processes")), ("finite", ("threads",))):
        label = "impacting model" if stiffness == "impact" else "finite-stiffness model, kappa=1e3"
        print(f"[basins] {label}, delta=0.02 beta=0.02 epsilon=2e-3 (epsilon/epsilon_crit = "
              f"{ratio:.2f}), r = 1, {n} x {n} grid, 2000 revolutions, 2 workers; {_load()}")
        for mode in modes:
            b, wall, cpu = _basins(model, n, stiffness, 2, mode)
            target = " (target <= 60 s for 100 x 100)" if stiffness == "impact" else ""
            print(f"  2 {mode}: {n * n} starts x 2000 revolutions in {wall:.1f} s wall, "
                  f"CPU {cpu:.1f} s{target}{extra}")
        print(f"  basin stability (fraction silent) = {b.basin_stability:.3f}; attractors {b.counts}; "
              f"chatter {int(b.chatter.sum())}")


#: the solver before basins settled (issue 13): the previous path of part 4
PREVIOUS = "b0897cd"
_PREVIOUS_SCRIPT = """
import json, os, sys, time
sys.path.insert(0, sys.argv[1])
from solver.model import Model
from solver.simulate import basins
m = Model(**json.loads(sys.argv[2]))
n = int(sys.argv[3])
kw = dict(periods=100, transient_periods=1900, workers=2, wall_seconds=3600)
basins(m, n_phi=2, n_psi=2, **kw)                      # compile / load the kernels first
c0, w0 = os.times(), time.perf_counter()
b = basins(m, n_phi=n, n_psi=n, **kw)
w1, c1 = time.perf_counter(), os.times()
print(json.dumps({"wall": w1 - w0, "cpu": c1.user - c0.user + c1.system - c0.system,
                  "counts": b.counts}))
"""


def _previous_basins(tmp: str, model: dict, n: int) -> dict:
    """The previous path: basins() of the solver at PREVIOUS, in a subprocess."""
    import json
    import subprocess

    repo = os.path.join(os.path.dirname(__file__), "..")
    src = os.path.join(tmp, "previous")
    if not os.path.isdir(src):
        os.makedirs(src)
        archive = subprocess.run(["git", "-C", repo, "archive", PREVIOUS, "solver"], check=True,
                                 capture_output=True).stdout
        subprocess.run(["tar", "-x", "-C", src], input=archive, check=True)
    out = subprocess.run([sys.executable, "-c", _PREVIOUS_SCRIPT, src, json.dumps(model), str(n)],
                         check=True, capture_output=True, text=True,
                         env={**os.environ, "NUMBA_CACHE_DIR": os.path.join(tmp, "numba")})
    return json.loads(out.stdout.strip().splitlines()[-1])


def _job_basins(client, model: dict, n: int):
    """A basins job end to end: submit, poll until done, read every row."""
    spec = {"kind": "basins", "model": model, "n_phi": n, "n_psi": n, "periods": 100,
            "transient_periods": 1900}

    def run():
        job = client.post("/v1/jobs", json=spec).json()
        while True:
            st = client.get(f"/v1/jobs/{job['id']}").json()
            if st["status"] in ("done", "failed", "cancelled"):
                break
            time.sleep(0.2)
        rows = client.get(f"/v1/jobs/{job['id']}/results", params={"limit": n}).json()["results"]
        return st, rows

    return _timed(run)


def bench_basins_job(n: int = 100) -> None:
    import tempfile
    from collections import Counter

    from fastapi.testclient import TestClient

    from app.main import create_app
    from app.settings import Settings

    pumps = {"silent": {"delta": 1e-2, "kappa": 1e3, "beta": 1e-2, "epsilon": 1e-5},
             "coexisting": {"delta": 1e-2, "kappa": 1e3, "beta": 1e-2, "epsilon": 1e-3}}
    with tempfile.TemporaryDirectory() as tmp:
        settings = Settings(db_path=os.path.join(tmp, "jobs.sqlite3"), jobs_workers=2)
        with TestClient(create_app(settings)) as client:
            _job_basins(client, pumps["silent"], 2)          # worker processes up, kernels loaded
            basins(Model(**pumps["silent"]), n_phi=2, n_psi=2, workers=2)
            for verdict, model in pumps.items():
                print(f"[basins job] report verdict {verdict}: {model}, {n} x {n} starts, "
                      f"budget 2000 revolutions per start (1900 + 100); {_load()}")
                prev = _previous_basins(tmp, model, n)
                print(f"  previous path (solver {PREVIOUS}, fixed transient, direct call, 2 "
                      f"threads): {prev['wall']:.1f} s wall, CPU {prev['cpu']:.1f} s; "
                      f"{prev['counts']}")
                b, w_dir, c_dir = _timed(lambda: basins(Model(**model), n_phi=n, n_psi=n,
                                                        periods=100, transient_periods=1900,
                                                        workers=2, wall_seconds=3600))
                print(f"  basins() now (direct call, 2 threads): {w_dir:.1f} s wall, CPU "
                      f"{c_dir:.1f} s; {b.counts}; identified by tau = "
                      f"{np.nanmax(b.identified_at):.0f} at the latest "
                      f"(median {np.nanmedian(b.identified_at):.0f})")
                (st, rows), w_job, _ = _job_basins(client, model, n)
                counts = Counter(t for r in rows for t in r.get("types", []))
                same = [r["types"] for r in rows] == b.types.astype(str).tolist()
                print(f"  basins job now (POST /v1/jobs, 2 worker processes, end to end): "
                      f"{w_job:.1f} s wall, status {st['status']}, {dict(sorted(counts.items()))}; "
                      f"rows equal the direct map: {same}")
                print(f"  ratios: job / previous path {w_job / prev['wall']:.2f}, "
                      f"direct now / previous path {w_dir / prev['wall']:.2f}")


if __name__ == "__main__":
    quick = "--quick" in sys.argv
    if "--basins-job" in sys.argv:
        bench_basins_job(20 if quick else 100)
        sys.exit(0)
    bench_finite()
    bench_basins(20 if quick else 100)
    bench_basins_job(20 if quick else 100)
