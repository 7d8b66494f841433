"""P(1,1,1) events along any parameter x from the graph (G) at each x (solver.boundaries.p111_graph).

At every value x the P(1,1,1) orbits are exactly the roots u of h(u; x) = E(u; x) - eps(x), E the
graph of that model (its alpha, P, Q move with x). So along x:

- the roots of h(., x) are found completely at each node of an x grid (sign changes on the
  refined u grid; the same sampling the epsilon path checks against the certified search);
- two roots of h(., x) can only meet where h = dh/du = 0: an existence fold, which is where a
  critical value h(u_c(x); x) of h(., x) (u_c a critical point of E(., x)) changes sign. Between
  consecutive x nodes the critical points are matched by their order in u (they too can only
  meet where E has an inflection, d2E/du2 = 0); a sign change of a matched critical value is a
  fold, located by Illinois in x on that critical value, the critical point re-solved at each
  trial x (bisection of dE/du in u);
- away from folds the roots keep their order in u (they cannot cross), so the orbits at
  consecutive nodes are matched by order (with the pair born or dying at a fold taken out); a
  sign change of an orbit's face or multiplier condition is located by Illinois in x with the
  root re-solved in u at each trial x;
- a cell whose root or critical-point counts do not match is split (up to ``MAX_SPLIT`` times),
  so that every count change is explained by located folds; what stays unexplained is reported;
- an isola inside one cell (a critical value dipping through zero and back between nodes) is
  looked for by the parabola test of the P(m,1,0) events on the critical values at three
  neighbouring nodes (cells split up to ``HIDDEN_ROUNDS`` times); one that leaves no dip at the
  nodes can still be missed: the stated limit along parameters other than epsilon.
"""

from __future__ import annotations

import time

import numpy as np

from ..orbits.flight import _Par
from . import p111_graph as G

N_NODES = 33
MAX_SPLIT = 12
HIDDEN_ROUNDS = 4
#: At most this many slices per line (each a refined graph): beyond, a cell is left unexplained.
MAX_SLICES = 600


class _TooMany(Exception):
    pass


class _Slice:
    """The graph (G) at one parameter value: refined u grid, roots and critical points."""

    def __init__(self, sweep, x):
        self.x = float(x)
        self.model = sweep.models(np.array([x]))
        self.consts = G.constants(_Par.of(self.model))
        self.eps = float(np.ravel(self.model.epsilon)[0])
        self.u, self.g = G.refined_grid(self.consts, max(self.eps, 1e-300))
        e, det, slope = self.g["eps"], self.g["det"], self.g["slope"]
        fin = np.isfinite(e) & np.isfinite(slope) & (e < 4.0)
        self.cell_ok = fin[:-1] & fin[1:] & (np.sign(det[:-1]) == np.sign(det[1:]))
        h = e - self.eps
        k = np.nonzero(self.cell_ok & (np.sign(h[:-1]) * np.sign(h[1:]) < 0))[0]
        self.roots, _, _ = G.bisect_u(lambda z, i: self.h(z), self.u[k], self.u[k + 1], h[k], h[k + 1],
                                      iters=80)
        kc = np.nonzero(self.cell_ok & (np.sign(slope[:-1]) * np.sign(slope[1:]) < 0)
                        & (np.fmin(e[:-1], e[1:]) < 4.0))[0]
        self.crit, _, _ = G.bisect_u(lambda z, i: G.graph(self.consts, z)["slope"], self.u[kc],
                                     self.u[kc + 1], slope[kc], slope[kc + 1], iters=80)
        self.crit_min = slope[kc] < 0          # E falls then rises: a minimum
        self.crit_h = self.h(self.crit) if self.crit.size else np.zeros(0)

    def h(self, z):
        return G.graph(self.consts, z)["eps"] - self.eps


class Sweep:
    """The parameter line: normalised x in [0, 1] -> models (as p111_events._Curve)."""

    def __init__(self, curve):
        self.cv = curve

    def models(self, x):
        return self.cv.models(np.asarray(x, float))


def _window_root(fun, center, lo_lim, hi_lim):
    """A sign-change bracket of fun around ``center`` inside [lo_lim, hi_lim] (widening)."""
    w = max(1e-12, 1e-6 * (hi_lim - lo_lim))
    fc = fun(np.array([center]))[0]
    while True:
        a, b = max(lo_lim, center - w), min(hi_lim, center + w)
        fa, fb = fun(np.array([a, b]))
        if np.sign(fa) * np.sign(fb) < 0:
            return a, b, fa, fb
        if np.sign(fa) * np.sign(fc) < 0:
            return a, center, fa, fc
        if np.sign(fc) * np.sign(fb) < 0:
            return center, b, fc, fb
        if a == lo_lim and b == hi_lim:
            return None
        w *= 4.0


def _illinois(fun, a, b, fa, fb, check_time, iters=80):
    """The last finite evaluation (x, f(x), *extras) of an Illinois regula falsi on [a, b]
    (fa fb < 0; bisection where the step leaves the bracket) for ``fun(x) -> (f, *extras)``,
    stopped at 4 ulp of the bracket or an exact zero; None if no evaluation was finite."""
    last = None
    for _ in range(iters):
        check_time()
        x = b - fb * (b - a) / (fb - fa)
        if not (min(a, b) < x < max(a, b)):
            x = 0.5 * (a + b)
        fx, *extras = fun(x)
        if not np.isfinite(fx):
            break
        last = (x, fx, *extras)
        if np.sign(fx) == np.sign(fa):
            a, fa, fb = x, fx, 0.5 * fb
        else:
            b, fb, fa = x, fx, 0.5 * fa
        if abs(b - a) <= 4e-16 * max(1.0, abs(a)) or fx == 0:
            break
    return last


def sweep_events(curve, deadline=None):
    """Raw P(1,1,1) events along the curve's parameter: list of (x, kind, face, u, sa, up) with
    kind "existence" (up: +1 born as x grows, -1 dying) or a condition name (up: the slice side
    of x where the state above is read), and the list of cells left unexplained."""
    from .p111_events import orbit_conditions

    sw = Sweep(curve)

    def check_time():
        if deadline is not None and time.monotonic() > deadline:
            raise TimeoutError

    xs = list(np.linspace(0.0, 1.0, N_NODES))
    slices = {}

    def sl(x):
        if x not in slices:
            if len(slices) >= MAX_SLICES:
                raise _TooMany
            check_time()
            slices[x] = _Slice(sw, x)
        return slices[x]

    def conds(s):
        if not hasattr(s, "c"):
            gr = G.graph(s.consts, s.roots)
            s.sa = gr["sigma_a"]
            s.c = orbit_conditions(s.model, s.sa, s.roots) if s.roots.size else None
        return s.c

    # an isola born and dying inside one cell: a critical value that dips towards zero at a node
    # (same sign at three neighbours, smallest in the middle, the parabola through them reaching
    # zero or within a quarter of it) has its two cells split, up to HIDDEN_ROUNDS times
    for _ in range(HIDDEN_ROUNDS):
        new = set()
        for i in range(1, len(xs) - 1):
            try:
                S = [sl(xs[i - 1]), sl(xs[i]), sl(xs[i + 1])]
            except _TooMany:
                break
            if not (S[0].crit.size == S[1].crit.size == S[2].crit.size) or not (
                    np.all(S[0].crit_min == S[1].crit_min) and np.all(S[1].crit_min == S[2].crit_min)):
                continue
            for j in range(S[1].crit.size):
                h = np.array([S[0].crit_h[j], S[1].crit_h[j], S[2].crit_h[j]])
                if not (np.all(np.sign(h) == np.sign(h[1])) and abs(h[1]) < abs(h[0])
                        and abs(h[1]) < abs(h[2])):
                    continue
                x3 = np.array(xs[i - 1:i + 2])
                d01, d12 = (h[1] - h[0]) / (x3[1] - x3[0]), (h[2] - h[1]) / (x3[2] - x3[1])
                a2 = (d12 - d01) / (x3[2] - x3[0])
                xv = 0.5 * (x3[0] + x3[1]) - d01 / (2 * a2) if a2 != 0 else x3[1]
                fv = h[1] + d01 * (xv - x3[1]) + a2 * (xv - x3[0]) * (xv - x3[1])
                if np.sign(fv) != np.sign(h[1]) or abs(fv) < 0.25 * abs(h[1]):
                    new |= {0.5 * (x3[0] + x3[1]), 0.5 * (x3[1] + x3[2])}
        if not new:
            break
        xs = sorted(set(xs) | new)
    out, unexplained = [], []
    stack = [(xs[i], xs[i + 1], 0) for i in range(len(xs) - 1)]
    while stack:
        xa, xb, depth = stack.pop()
        try:
            A, B = sl(xa), sl(xb)
        except _TooMany:
            unexplained.append((xa, xb))
            continue
        folds = []
        if A.crit.size == B.crit.size and np.all(A.crit_min == B.crit_min):
            for j in np.nonzero(np.sign(A.crit_h) * np.sign(B.crit_h) < 0)[0]:
                folds.append(j)
        elif depth < MAX_SPLIT:
            xm = 0.5 * (xa + xb)
            stack += [(xa, xm, depth + 1), (xm, xb, depth + 1)]
            continue
        n_change = B.roots.size - A.roots.size
        if abs(n_change) > 2 * len(folds) or (n_change - 2 * len(folds)) % 2:
            if depth < MAX_SPLIT:
                xm = 0.5 * (xa + xb)
                stack += [(xa, xm, depth + 1), (xm, xb, depth + 1)]
                continue
            unexplained.append((xa, xb))
            continue
        # --- folds: the critical value of critical point j changes sign in (xa, xb)
        fold_u = []
        for j in folds:
            ua_, ub_ = A.crit[j], B.crit[j]

            def crit_value(x, ua_=ua_, ub_=ub_, xa=xa, xb=xb):
                s = _Slice.__new__(_Slice)
                s.model = sw.models(np.array([x]))
                s.consts = G.constants(_Par.of(s.model))
                s.eps = float(np.ravel(s.model.epsilon)[0])
                t = (x - xa) / (xb - xa)
                uc0 = ua_ + t * (ub_ - ua_)
                br = _window_root(lambda z: G.graph(s.consts, z)["slope"], uc0,
                                  min(ua_, ub_) - abs(ub_ - ua_) - 1e-9, max(ua_, ub_) + abs(ub_ - ua_) + 1e-9)
                if br is None:
                    return np.nan, uc0
                uc = G.section_u(lambda z: G.graph(s.consts, z)["slope"], br[0], br[1], br[2])
                return float(s.h(np.array([uc]))[0]), float(uc)
            last = _illinois(crit_value, xa, xb, A.crit_h[j], B.crit_h[j], check_time)
            if last is None:
                unexplained.append((xa, xb))
                continue
            xf, _, uf = last
            # a minimum of E going below eps (or a maximum above it): a pair is born
            born = (A.crit_min[j] and B.crit_h[j] < 0) or (not A.crit_min[j] and B.crit_h[j] > 0)
            out.append((xf, "existence", None, uf, None, 1.0 if born else -1.0))
            fold_u.append((uf, born))
        # --- conditions on matched roots (order in u, the fold pairs taken out)
        ra, rb = list(A.roots), list(B.roots)
        for uf, born in fold_u:
            side = rb if born else ra
            for _ in range(min(2, len(side))):
                side.pop(int(np.argmin(np.abs(np.array(side) - uf))))
        if len(ra) != len(rb):
            unexplained.append((xa, xb))
            continue
        if not ra:
            continue
        ca, cb = conds(A), conds(B)
        ia = [int(np.argmin(np.abs(A.roots - r))) for r in ra]
        ib = [int(np.argmin(np.abs(B.roots - r))) for r in rb]
        for name in ("minus_face", "plus_face", "period_doubling", "fold"):
            for pa, pb in zip(ia, ib):
                ga, gb = ca[name][pa], cb[name][pb]
                if not (np.isfinite(ga) and np.isfinite(gb) and np.sign(ga) * np.sign(gb) < 0):
                    continue
                if name == "fold" and fold_u:
                    continue
                ua_, ub_ = A.roots[pa], B.roots[pb]
                lo_u = min(ua_, ub_) - 2 * abs(ub_ - ua_) - 1e-12
                hi_u = max(ua_, ub_) + 2 * abs(ub_ - ua_) + 1e-12

                def cond_at(x, name=name, ua_=ua_, ub_=ub_, xa=xa, xb=xb, lo_u=lo_u, hi_u=hi_u):
                    mod = sw.models(np.array([x]))
                    consts = G.constants(_Par.of(mod))
                    eps = float(np.ravel(mod.epsilon)[0])
                    hh = lambda z: G.graph(consts, z)["eps"] - eps  # noqa: E731
                    t = (x - xa) / (xb - xa)
                    br = _window_root(hh, ua_ + t * (ub_ - ua_), lo_u, hi_u)
                    if br is None:
                        return np.nan, np.nan, np.nan
                    ur = np.array([G.section_u(hh, br[0], br[1], br[2])])
                    sa = G.graph(consts, ur)["sigma_a"]
                    c = orbit_conditions(mod, sa, ur, faces=name.endswith("_face"))
                    return float(c[name][0]), float(ur[0]), float(sa[0])
                res = _illinois(cond_at, xa, xb, ga, gb, check_time)
                if res is None or not abs(res[1]) <= 1e-6 * (abs(ga) + abs(gb)):
                    continue   # a pole (an impact speed through zero), not a zero
                out.append((res[0], name, None, res[2], res[3], 1.0))
    return out, unexplained
