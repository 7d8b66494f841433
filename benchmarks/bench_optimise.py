"""Benchmark of solver.optimise (CasADi + IPOPT) beside scipy SLSQP on the same problems.

Run: ``.venv/bin/python benchmarks/bench_optimise.py [n_designs]``

Prints: one max_epsilon_crit solve after warm-up (target <= 5 ms) and a batch of 1000 designs
(target <= 2 s), each beside scipy.optimize SLSQP (finite-difference gradients of the same
numpy closed form, started at dI = 0, bounds and constraints as in the NLP) in the same run, with
the time ratio and how often the two agree on epsilon_crit (1e-6 relative); then 1000 pure
redistributions, where the problem has two local maxima and a single local start can miss the
better one.
"""

from __future__ import annotations

import math
import statistics
import sys
import time

import numpy as np
from scipy.optimize import minimize

from solver.model import Design
from solver.optimise import MassConstraints, _log_epsilon_crit, optimise_mass, optimise_mass_batch


def design_from(delta, kappa, eta, zeta, ibar=0.05, rpm=3000.0, r=0.05, beta=1e-3, eps=2e-4):
    tp = 60.0 / rpm
    cbar = delta * ibar / tp
    return Design(inertia_x=ibar * (1 + eta), inertia_y=ibar * (1 - eta),
                  damping_x=cbar * (1 + zeta), damping_y=cbar * (1 - zeta),
                  mesh_stiffness=kappa * ibar / (r**2 * tp**2), pitch_radius=r,
                  backlash=2 * r * beta, eccentricity=r * eps, speed_rpm=rpm)


def constraints_for(d: Design) -> MassConstraints:
    return MassConstraints(max_removal_fraction_x=0.2, max_removal_fraction_y=0.2,
                           max_addition_x=0.1 * d.inertia_x, max_addition_y=0.1 * d.inertia_y,
                           total_change_min=-0.05 * (d.inertia_x + d.inertia_y),
                           total_change_max=0.0)


def slsqp(d: Design, c: MassConstraints):
    """scipy SLSQP on the same NLP (x = dI / I0, objective -log epsilon_crit), start dI = 0."""
    ix0, iy0, cx, cy = d.inertia_x, d.inertia_y, d.damping_x, d.damping_y
    tp = float(d.period)
    kt = d.mesh_stiffness * d.pitch_radius**2 * tp**2

    def f(x):
        return -_log_epsilon_crit(ix0 * (1 + x[0]), iy0 * (1 + x[1]), cx, cy, kt, tp, np)

    s = lambda x: ix0 * x[0] + iy0 * x[1]  # noqa: E731
    if c.total_change_min == c.total_change_max:
        cons = [{"type": "eq", "fun": lambda x: (s(x) - c.total_change_min) / ix0}]
    else:
        cons = [{"type": "ineq", "fun": lambda x: (s(x) - c.total_change_min) / ix0},
                {"type": "ineq", "fun": lambda x: (c.total_change_max - s(x)) / ix0}]
    top = 99.0   # solver.optimise.MAX_INERTIA_FACTOR - 1 when no addition limit is given
    bounds = [(-c.max_removal_fraction_x,
               top if c.max_addition_x is None else c.max_addition_x / ix0),
              (-c.max_removal_fraction_y,
               top if c.max_addition_y is None else c.max_addition_y / iy0)]
    r = minimize(f, np.zeros(2), method="SLSQP", bounds=bounds, constraints=cons,
                 options={"ftol": 1e-12, "maxiter": 200})
    return math.exp(-r.fun) if r.success else float("nan")


def main(n: int = 1000) -> None:
    d0 = design_from(8e-4, 4e3, 0.1, 0.15)
    c0 = constraints_for(d0)
    for _ in range(20):
        optimise_mass(d0, c0)
        slsqp(d0, c0)
    reps = 200
    t_ip, t_sq = [], []
    for _ in range(reps):
        t = time.perf_counter()
        res = optimise_mass(d0, c0)
        t_ip.append(time.perf_counter() - t)
        t = time.perf_counter()
        ec_sq = slsqp(d0, c0)
        t_sq.append(time.perf_counter() - t)
    ip_ms, sq_ms = statistics.median(t_ip) * 1e3, statistics.median(t_sq) * 1e3
    print(f"single solve (median of {reps}, after warm-up): CasADi/IPOPT {ip_ms:.2f} ms "
          f"[{res.solver.starts} start(s), {res.solver.iterations} iterations] | scipy SLSQP "
          f"{sq_ms:.2f} ms | ratio IPOPT/SLSQP {ip_ms / sq_ms:.2f} | target <= 5 ms: "
          f"{'met' if ip_ms <= 5 else 'NOT met'}")
    print(f"  epsilon_crit IPOPT {res.epsilon_crit_after:.12e}, SLSQP {ec_sq:.12e}")

    rng = np.random.default_rng(2026)
    designs = [design_from(10 ** rng.uniform(-4, -2.5), 10 ** rng.uniform(2, 4.5),
                           rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3),
                           ibar=10 ** rng.uniform(-3, 0)) for _ in range(n)]
    cons = [constraints_for(d) for d in designs]
    t = time.perf_counter()
    optimise_mass_batch(designs, cons)   # first call also builds the block-diagonal NLPs
    t_cold = time.perf_counter() - t
    t = time.perf_counter()
    batch = optimise_mass_batch(designs, cons)   # one problem structure: NLPs reused
    t_batch = time.perf_counter() - t
    t = time.perf_counter()
    ref = [slsqp(d, c) for d, c in zip(designs, cons)]
    t_ref = time.perf_counter() - t
    ok = sum(r.status == "optimal" for r in batch)
    ec = np.array([r.epsilon_crit_after if r.status == "optimal" else np.nan for r in batch])
    ref = np.array(ref)
    agree = np.sum(np.abs(ec / ref - 1) <= 1e-6)
    better = np.sum(ec > ref * (1 + 1e-6))
    worse = np.sum(ec < ref * (1 - 1e-6))
    starts = sum(r.solver.starts for r in batch)
    print(f"{n} designs: CasADi/IPOPT {t_batch:.3f} s (first call incl. NLP build "
          f"{t_cold:.3f} s; {ok} optimal, {starts} IPOPT starts) | "
          f"scipy SLSQP {t_ref:.3f} s | ratio IPOPT/SLSQP {t_batch / t_ref:.2f} | "
          f"target <= 2 s (for 1000): {'met' if t_batch * 1000 / n <= 2 else 'NOT met'}")
    print(f"  epsilon_crit agreement (1e-6 rel): {agree}/{n}; IPOPT better {better} "
          f"(SLSQP from dI = 0 stuck in another basin or failed), IPOPT worse {worse}")


def redistribution_for(d: Design) -> MassConstraints:
    """Pure redistribution (dI_X + dI_Y = 0): two local maxima, one per shaft to lighten."""
    return MassConstraints(max_removal_fraction_x=0.3, max_removal_fraction_y=0.3,
                           total_change_min=0.0, total_change_max=0.0)


def non_convex(n: int) -> None:
    rng = np.random.default_rng(7)
    designs = [design_from(10 ** rng.uniform(-4, -2.5), 10 ** rng.uniform(2, 4.5),
                           rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3),
                           ibar=10 ** rng.uniform(-3, 0)) for _ in range(n)]
    cons = [redistribution_for(d) for d in designs]
    optimise_mass_batch(designs[:8], cons[:8])
    t = time.perf_counter()
    batch = optimise_mass_batch(designs, cons)
    t_batch = time.perf_counter() - t
    t = time.perf_counter()
    ref = np.array([slsqp(d, c) for d, c in zip(designs, cons)])
    t_ref = time.perf_counter() - t
    ec = np.array([r.epsilon_crit_after if r.status == "optimal" else np.nan for r in batch])
    better = int(np.sum(ec > ref * (1 + 1e-6)))
    worse = int(np.sum(ec < ref * (1 - 1e-6)))
    starts = sum(r.solver.starts for r in batch)
    print(f"{n} designs, pure redistribution (non-convex): CasADi/IPOPT {t_batch:.3f} s "
          f"({starts} IPOPT starts) | scipy SLSQP from dI = 0 {t_ref:.3f} s | ratio "
          f"{t_batch / t_ref:.2f} | IPOPT better on {better} (SLSQP in the other basin), "
          f"worse on {worse}")


if __name__ == "__main__":
    n_designs = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    main(n_designs)
    non_convex(n_designs)
