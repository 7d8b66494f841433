"""Compile (or load from numba's on-disk cache) every compiled kernel of the solver once.

The kernels are compiled on their first call (a few seconds each when no cache exists yet);
run this where that cost should be paid up front: ``python -m solver.warmup`` in an image build,
or in a server's start-up. Each call goes through the public analyses on tiny inputs, so it also
checks that they run. Prints what it warmed and how long it took.
"""

from __future__ import annotations

import time

import numpy as np

from .model import Model


def warm() -> dict[str, float]:
    """Run every compiled path once; returns seconds per step."""
    from . import orbits, simulate

    model = Model(1e-3, 1e3, 1e-2, 1e-3)
    steps = {
        "P(m,1,0) table": lambda: orbits.pm10_orbits(Model(np.array([1e-4, 1e-3]), 1e3, 1e-3, 1e-4),
                                                     m_max=2),
        "P(1,1,1) search": lambda: orbits.p111_orbits(model),
        "simulate, impacting": lambda: simulate.simulate(model, "impact", {"phi": 0.0, "psi": 0.0},
                                                         periods=2, points=2),
        "simulate, finite": lambda: simulate.simulate(model, "finite", "plc", periods=2, points=2),
        "basins, impacting": lambda: simulate.basins(model, n_phi=2, n_psi=2, periods=2,
                                                     transient_periods=2),
        "basins, finite": lambda: simulate.basins(model, n_phi=2, n_psi=2, periods=2,
                                                  transient_periods=2, stiffness="finite"),
        "basins, threaded": lambda: simulate.basins(model, n_phi=2, n_psi=2, periods=2,
                                                    transient_periods=2, workers=2),
        "ramp (run-up / run-down)": _warm_ramp,
        "continuation": _warm_continuation,
        "envelope (worst point, crossings)": _warm_envelope,
    }
    took = {}
    for name, fn in steps.items():
        t0 = time.perf_counter()
        fn()
        took[name] = time.perf_counter() - t0
    return took


def _warm_ramp():
    from .model import Design
    from .simulate.ramp import Ramp, simulate_ramp
    simulate_ramp(Design(0.06, 0.04, 0.025, 0.025, 5e7, 0.05, 1.5e-3, 1.2e-4, 3000.0),
                  Ramp(3000.0, 3100.0, 0.05, back=False))


def _warm_envelope():
    from .envelope import level_crossings, worst_point
    from .model import Design
    d = Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, 1e-6, 3000.0)
    worst_point(d, 1000.0, 30000.0, 1.0)
    level_crossings(d, 1000.0, 30000.0, 1e-6, 1.0)


def _warm_continuation():
    from .boundaries.continuation import ensure_compiled
    ensure_compiled()


def main() -> None:
    for name, sec in warm().items():
        print(f"{name}: {sec:.2f} s")


if __name__ == "__main__":
    main()
