"""Independent reference for one-parameter events: bisection on the exact orbit solver's flags.

The P(m,1,0) flags of ``solver.orbits.pm10_orbits`` (exists, min_phi > -beta, max_phi < beta)
and its multipliers (whether a real multiplier is below -1 or above +1 or a complex pair is
outside the unit circle) and the PLC flag (``solver.plc.epsilon_crit > epsilon``) are sampled on a
fine grid of the parameter; every change between neighbours is bisected on the flag itself to
1e-13 relative, and classified: a stability change by the multiplier found on the unit circle
there (real -1: period doubling, real +1: fold, complex: torus; none: a collision of two
multipliers away from the circle, not an event).
"""

from __future__ import annotations

import numpy as np

from solver.boundaries.params import along
from solver.model import MODEL_FIELDS, Model
from solver.orbits import pm10_orbits
from solver.plc import epsilon_crit


def _flags(al, values, m_max):
    mm = al.models(values).broadcast()
    r = pm10_orbits(mm, m_max=m_max)
    beta = np.asarray(mm.beta)[:, None, None]
    lam = r.multipliers
    real = np.abs(lam.imag) <= 1e-12 * np.maximum(1, np.abs(lam))
    with np.errstate(invalid="ignore"):
        fl = {
            "plc": (epsilon_crit(mm) > mm.epsilon)[:, None, None] * np.ones((1, m_max, 2), bool),
            "existence": r.exists,
            "minus": r.exists & (r.min_phi > -beta),
            # pm10_orbits reports max_phi = beta where the flight has no interior maximum
            "plus": r.exists & (r.max_phi <= beta),
            "pd": r.exists & (np.sum(real & (lam.real < -1), axis=-1) % 2 == 1),
            "fold": r.exists & (np.sum(real & (lam.real > 1), axis=-1) % 2 == 1),
            "torus": r.exists & np.any(~real & (np.abs(lam) > 1), axis=-1),
        }
    return fl, r


def reference_events(pump, parameter, lo, hi, m_max=4, n=20000):
    """[(orbit, m, phase, kind, face, value)] along ``parameter`` in [lo, hi] (module docstring)."""
    al = along(pump, parameter)
    grid = [np.linspace(lo, hi, n)]
    glo = lo if lo > 0 else hi * 1e-10
    grid.append(np.geomspace(glo, hi, n))
    vals = np.unique(np.concatenate(grid))
    fl, _ = _flags(al, vals, m_max)
    events = []
    for name, f in fl.items():
        ch = f[:-1] != f[1:]
        idx = np.argwhere(ch)
        if name == "plc":
            idx = idx[(idx[:, 1] == 0) & (idx[:, 2] == 0)]
        if name == "existence":
            idx = idx[idx[:, 2] == 0]
        if not len(idx):
            continue
        a, b = vals[idx[:, 0]], vals[idx[:, 0] + 1]
        fa = f[idx[:, 0], idx[:, 1], idx[:, 2]]
        for _ in range(60):
            mid = 0.5 * (a + b)
            fm, _ = _flags(al, mid, m_max)
            fmv = fm[name][np.arange(len(mid)), idx[:, 1], idx[:, 2]]
            same = fmv == fa
            a, b = np.where(same, mid, a), np.where(same, b, mid)
            if np.all(b - a <= 1e-13 * np.maximum(abs(a), abs(b))):
                break
        root = 0.5 * (a + b)
        if name in ("pd", "fold", "torus"):
            _, r = _flags(al, root, m_max)
        for j, (k, i, p) in enumerate(idx):
            m, phase = int(i) + 1, ("in", "out")[int(p)]
            if name == "plc":
                events.append(("PLC", None, None, "plc", None, float(root[j])))
            elif name == "existence":
                for ph in ("in", "out"):
                    events.append(("P(m,1,0)", m, ph, "existence", None, float(root[j])))
            elif name in ("minus", "plus"):
                # at an existence fold the face flag changes with existence: not a face event
                if not (f[k, i, p] and f[k + 1, i, p]) and not (fl["existence"][k, i, p] and fl["existence"][k + 1, i, p]):
                    continue
                events.append(("P(m,1,0)", m, phase, "admissibility", name, float(root[j])))
            else:
                if not (fl["existence"][k, i, p] and fl["existence"][k + 1, i, p]):
                    continue
                lam = r.multipliers[j, i, p]
                on = np.abs(np.abs(lam) - 1) < 1e-6
                if not on.any():
                    continue
                l0 = lam[on][0]
                kind = "torus" if abs(l0.imag) > 1e-9 else ("period_doubling" if l0.real < 0 else "fold")
                events.append(("P(m,1,0)", m, phase, kind, None, float(root[j])))
    return sorted(events, key=lambda e: e[-1])
