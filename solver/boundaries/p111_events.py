"""P(1,1,1) events along one parameter: existence folds, admissibility and stability changes.

Along epsilon (and the design's eccentricity, epsilon = e / r) every orbit of every epsilon lies
on one explicit curve over u_A (:mod:`solver.boundaries.p111_graph`, (G)); the events are found
on it by :func:`p111_eps_events` (critical points of E(u) for the folds, sign changes along u of
the face conditions and of the trace forms of the multiplier conditions,
:func:`multiplier_traces`), each solved to the last bit of u. Along any other parameter the
same graph is taken at each value (:mod:`solver.boundaries.p111_sweep`). The former path, kept as
``method="continuation"`` (benchmarks/bench_p111_events.py times it):

P(1,1,1) orbits are zeros of the two arrival residuals (25), (26) in (sigma_A, u_A)
(:func:`solver.boundaries.conditions.p111_residuals`). Along a parameter their zero set is a
union of curves in (sigma_A, u_A, x), x in [0, 1] the normalised parameter (geometric when the
range spans a decade or more and is positive, else linear). Each curve is followed by
pseudo-arclength continuation (tangent = cross product of the residual gradients, Newton
corrector on the residuals plus the arclength condition), so it passes through its folds.

- seeds: the orbits :func:`solver.orbits.p111_orbits` finds at ``SEEDS`` values of x; a seed
  already on a traced curve (matched at its own x by a Newton correction of the curve there) is
  not traced again. A curve born and dying between two seed values (an isola) is missed: this
  is the method's stated limit.
- ``existence``: the tangent's x component changes sign (a fold in the parameter); located by
  Newton on the 3 x 3 fold system (residual_1, residual_2, det d(residuals)/d(sigma_A, u_A)) = 0
  in (sigma_A, u_A, x) (:func:`solver.boundaries.conditions.p111_fold_system`); listed for both
  orbits that meet there.
- ``admissibility``, ``period_doubling``, ``fold``, ``torus``: a sign change of the face or
  multiplier condition (:func:`solver.boundaries.conditions.p111_conditions`) between two
  curve points; located by a bracketing solve in x of that condition on the orbit corrected onto
  the curve at each trial x (Newton in (sigma_A, u_A) at fixed x). The fold condition is not
  used in a segment that holds an existence fold (a multiplier is +1 there by construction).
"""

from __future__ import annotations

import time

import numpy as np

from ..model import MODEL_FIELDS, Model
from ..orbits import flight_scan, p111_orbits
from ..orbits import p111_kernel
from ..orbits.flight import TWO_PI, _Par, flight, flight_extremes, impact, map_jacobian, phi_psi
from . import conditions as C
from . import p111_graph as G

SEEDS = 3
DS_MAX = 0.02
DS_MIN = 1e-7
MAX_STEPS = 600
FD = 1e-7


class _Curve:
    def __init__(self, al, lo, hi):
        self.al, self.lo, self.hi = al, lo, hi
        self._cache = {}
        self._lines = None
        self.geo = lo > 0 and hi / lo >= 10.0

    def value(self, x):
        x = np.asarray(x, float)
        if self.geo:
            return self.lo * (self.hi / self.lo) ** x
        return self.lo + (self.hi - self.lo) * x

    def x_of(self, v):
        if self.geo:
            return np.log(v / self.lo) / np.log(self.hi / self.lo)
        return (v - self.lo) / (self.hi - self.lo)

    def models(self, x) -> Model:
        from .events import _Lines

        if self._lines is None:
            self._lines = _Lines([self.al], np.array([self.lo]), np.array([self.hi]), 1)
        v = np.atleast_1d(self.value(np.clip(x, 0.0, 1.0)))
        mm = self._lines.models(np.zeros(v.size, int), v)
        if np.ndim(x) == 0:
            mm = C._unchecked({k: float(getattr(mm, k)[0]) for k in MODEL_FIELDS})
        return mm

    def _consts(self, x):
        """Flight constants (solver.orbits.p111_constants order) and beta + eps at each x."""
        x = np.atleast_1d(np.asarray(x, float))
        key = tuple(x.tolist())
        hit = self._cache.get(key)
        if hit is not None:
            return hit
        par = _Par.of(self.models(x))
        cols = [np.broadcast_to(np.asarray(getattr(par, f), float), x.shape)
                for f in ("eta", "lam_x", "lam_y", "w0x", "eps", "beta")]
        out = (np.stack(cols, axis=-1), cols[5] + cols[4])
        if len(self._cache) > 4096:
            self._cache.clear()
        self._cache[key] = out
        return out

    def resid(self, y):
        """Scaled residuals at points y = (sa, ua, x), shape (n, 3) -> (n, 2), through the
        compiled cycle (solver.orbits.flight_scan.p111_cycle, equal to _p111_cycle, tested)."""
        y = np.atleast_2d(y)
        xs = np.unique(y[:, 2])
        consts, scale = self._consts(xs)
        out = np.empty((len(y), 2))
        for k, xv in enumerate(xs):
            sel = y[:, 2] == xv
            res = flight_scan.p111_cycle(*consts[k], np.ascontiguousarray(y[sel, 0]),
                                         np.ascontiguousarray(y[sel, 1]), 1.0)[1]
            out[sel] = res / scale[k]
        return out

    def jac(self, y):
        """d residuals / d(sa, ua, x), shape (n, 2, 3) (central differences, one stacked call)."""
        y = np.atleast_2d(y)
        n = len(y)
        steps = np.concatenate([np.eye(3), -np.eye(3)]) * FD
        r = self.resid((y[:, None, :] + steps[None, :, :]).reshape(-1, 3)).reshape(n, 6, 2)
        return np.transpose((r[:, :3] - r[:, 3:]) / (2 * FD), (0, 2, 1))

    def correct_at_x(self, sa, ua, x, iters=8):
        """Newton in (sa, ua) at fixed x; returns (sa, ua, ok)."""
        y = np.array([sa, ua, x], float)
        for _ in range(iters):
            r = self.resid(y)[0]
            j = self.jac(y)[0][:, :2]
            try:
                d = np.linalg.solve(j, r)
            except np.linalg.LinAlgError:
                return y[0], y[1], False
            y[:2] -= d
            if np.max(np.abs(d)) < 1e-13:
                break
        ok = bool(np.max(np.abs(self.resid(y)[0])) < 1e-10) and 0 < y[1] < 1
        return y[0], y[1], ok


def _tangent(j):
    t = np.cross(j[0], j[1])
    n = np.linalg.norm(t)
    return t / n if n > 0 else t


def _trace(cv: _Curve, y0, direction, deadline, seeds_x, seeds):
    """Points of the curve through y0 in one direction, until it leaves x in [0, 1], u_A leaves
    (0, 1), closes on itself, or MAX_STEPS. Marks seeds met on the way (by their index)."""
    pts = [np.array(y0, float)]
    t = _tangent(cv.jac(y0)[0]) * direction
    if t[2] == 0 and direction < 0:
        t = -t
    ds = DS_MAX / 4
    met = set()
    for _ in range(MAX_STEPS):
        if deadline is not None and time.monotonic() > deadline:
            raise TimeoutError
        y = pts[-1]
        ok = False
        while ds >= DS_MIN:
            yp = y + ds * t
            z = yp.copy()
            for it in range(8):
                r = cv.resid(z)[0]
                j = cv.jac(z)[0]
                a = np.vstack([j, t])
                rhs = np.concatenate([r, [t @ (z - yp)]])
                try:
                    d = np.linalg.solve(a, rhs)
                except np.linalg.LinAlgError:
                    break
                z = z - d
                if np.max(np.abs(d)) < 1e-12:
                    ok = np.max(np.abs(cv.resid(z)[0])) < 1e-10
                    break
            if ok and np.linalg.norm(z - y) < 3 * ds:
                break
            ok = False
            ds *= 0.5
        if not ok:
            break
        tn = _tangent(cv.jac(z)[0])
        if tn @ t < 0:
            tn = -tn
        t = tn
        pts.append(z)
        ds = min(DS_MAX, ds * (1.5 if it <= 3 else 1.0))
        # seeds met: the segment crosses a seed's x; correct there and compare
        xa, xb = y[2], z[2]
        for si, (sx, (ssa, sua)) in enumerate(zip(seeds_x, seeds)):
            if si in met or not (min(xa, xb) <= sx <= max(xa, xb)) or xa == xb:
                continue
            f = (sx - xa) / (xb - xa)
            sa_i, ua_i, good = cv.correct_at_x(y[0] + f * (z[0] - y[0]), y[1] + f * (z[1] - y[1]), sx)
            dsa = abs(((sa_i - ssa + 0.5) % 1.0) - 0.5)
            if good and dsa < 1e-7 and abs(ua_i - sua) < 1e-7:
                met.add(si)
        if not (0.0 <= z[2] <= 1.0) or not (1e-6 < z[1] < 1 - 1e-6):
            break
        if len(pts) > 10 and np.linalg.norm((pts[0] - z)[1:]) < ds and abs(
                ((pts[0][0] - z[0] + 0.5) % 1.0) - 0.5) < ds:
            break
    return np.array(pts), met


def _curves(cv: _Curve, deadline):
    """Every curve through the seeds, as arrays of points ordered along the curve."""
    xs = np.linspace(0.0, 1.0, SEEDS)
    seeds, seeds_x = [], []
    for x in xs:
        if deadline is not None and time.monotonic() > deadline:
            raise TimeoutError
        for o in p111_orbits(cv.models(x)):
            seeds.append((o["sigma_a"], (o["sigma_b"] - o["sigma_a"]) % 1.0))
            seeds_x.append(float(x))
    done = set()
    curves = []
    for si, (sx, (sa, ua)) in enumerate(zip(seeds_x, seeds)):
        if si in done:
            continue
        done.add(si)
        y0 = np.array([sa, ua, sx])
        back, met_b = _trace(cv, y0, -1.0, deadline, seeds_x, seeds)
        fwd, met_f = _trace(cv, y0, 1.0, deadline, seeds_x, seeds)
        done |= met_b | met_f
        curves.append(np.concatenate([back[::-1], fwd[1:]]))
    return curves


def _fold_det(cv: _Curve, y):
    """det d(residuals)/d(sigma_A, u_A) at y: the x component of the curve's tangent."""
    j = cv.jac(y)[0]
    return j[0, 0] * j[1, 1] - j[0, 1] * j[1, 0]


def _on_curve(cv: _Curve, y0, t0, s):
    """The curve point at pseudo-arclength s from y0 along tangent t0 (Newton corrector)."""
    yp = y0 + s * t0
    z = yp.copy()
    for _ in range(10):
        r = cv.resid(z)[0]
        a = np.vstack([cv.jac(z)[0], t0])
        try:
            d = np.linalg.solve(a, np.concatenate([r, [t0 @ (z - yp)]]))
        except np.linalg.LinAlgError:   # the chord is tangent to the curve: no corrected point
            return None
        z = z - d
        if np.max(np.abs(d)) < 1e-13:
            break
    return z


def _solve_fold(cv: _Curve, ya, yb):
    """The existence fold between curve points ya and yb, where det d(R)/d(sigma_A, u_A) changes
    sign: the point of the curve (R = 0, corrected at every trial) where the determinant is zero,
    located by Illinois regula falsi in the pseudo-arclength from ya. Together that is the
    3 x 3 fold system (residual_1, residual_2, det) = 0 in (sigma_A, u_A, x)."""
    t0 = yb - ya
    L = float(np.linalg.norm(t0))
    t0 = t0 / L
    a, b = 0.0, L
    fa, fb = _fold_det(cv, ya), _fold_det(cv, yb)
    if not fa * fb < 0:
        return None
    z = ya
    for _ in range(60):
        s = b - fb * (b - a) / (fb - fa)
        if not (min(a, b) < s < max(a, b)):
            s = 0.5 * (a + b)
        z = _on_curve(cv, ya, t0, s)
        if z is None:   # the fold is not located (reported as not found, never a wrong root)
            return None
        f = _fold_det(cv, z)
        if np.sign(f) == np.sign(fa):
            a, fa = s, f
            fb *= 0.5
        else:
            b, fb = s, f
            fa *= 0.5
        if abs(b - a) <= 1e-13 * L or f == 0:
            break
    ok = np.max(np.abs(cv.resid(z)[0])) < 1e-10 and 0 <= z[2] <= 1
    return z if ok else None


def _cond(cv: _Curve, y, name):
    c = C.p111_conditions(cv.models(y[:, 2]), y[:, 0], y[:, 1])
    return c[name], c


def _root_on_segment(cv: _Curve, ya, yb, name, fa, fb):
    """x of the zero of condition ``name`` between curve points ya, yb (no fold between), or
    None when the sign change is a pole (the multipliers pass through infinity where an impact
    speed passes through zero, at a grazing point) rather than a zero."""
    xa, xb = ya[2], yb[2]
    f_scale = abs(fa) + abs(fb)
    a, b, ga, gb = xa, xb, fa, fb
    sa, ua = ya[0], ya[1]
    for _ in range(80):
        x = b - gb * (b - a) / (gb - ga) if gb != ga else 0.5 * (a + b)
        if not (min(a, b) < x < max(a, b)):
            x = 0.5 * (a + b)
        f = (x - xa) / (xb - xa)
        s0, u0 = ya[0] + f * (yb[0] - ya[0]), ya[1] + f * (yb[1] - ya[1])
        sa, ua, ok = cv.correct_at_x(s0, u0, x)
        if not ok:
            return None
        g = float(_cond(cv, np.array([[sa, ua, x]]), name)[0][0])
        if np.sign(g) == np.sign(ga):
            a, ga = x, g
            gb *= 0.5          # Illinois
        else:
            b, gb = x, g
            ga *= 0.5
        if abs(b - a) <= 1e-13 * max(1.0, abs(a)) or g == 0:
            break
    if not abs(g) <= 1e-6 * f_scale:
        return None
    return x, sa, ua


def p111_line_events(al, lo, hi, deadline=None, wall_seconds=None, method="auto"):
    """P(1,1,1) events along ``al`` in [lo, hi] (module docstring), unsorted. Along epsilon or
    the eccentricity (``method`` "auto") from the exact graph (:func:`p111_eps_events`); along
    any other parameter (or with ``method`` "continuation") by continuation from seeds."""
    from .events import BudgetExceeded, Event, _eps_only_factor

    fac = _eps_only_factor(al)
    if fac is not None and method == "auto":
        try:
            return p111_eps_events(al, lo, hi, fac, deadline)[0]
        except TimeoutError:
            raise BudgetExceeded(wall_seconds if wall_seconds is not None else 0.0) from None
    cv = _Curve(al, lo, hi)
    if method == "auto":
        try:
            return _sweep_line_events(cv, lo, hi, deadline)
        except TimeoutError:
            raise BudgetExceeded(wall_seconds if wall_seconds is not None else 0.0) from None
    try:
        curves = _curves(cv, deadline)
        raw = []   # (x, kind, face, becomes, sa, ua, y_above)
        for pts in curves:
            if len(pts) < 2:
                continue
            if deadline is not None and time.monotonic() > deadline:
                raise TimeoutError
            inside = (pts[:, 2] >= 0) & (pts[:, 2] <= 1)
            tx = np.diff(pts[:, 2])
            conds = C.p111_conditions(cv.models(pts[:, 2]), pts[:, 0], pts[:, 1])
            # existence folds: x turns
            turn = np.nonzero(tx[:-1] * tx[1:] < 0)[0] + 1
            fold_segments = set()
            dets = np.array([_fold_det(cv, p) for p in pts]) if len(turn) else None
            for k in turn:
                fold_segments |= {k - 1, k}
                j = k - 1 if dets[k - 1] * dets[k] < 0 else k
                yf = _solve_fold(cv, pts[j], pts[j + 1]) if j + 1 < len(pts) else None
                if yf is None:
                    continue
                above = tx[k - 1] < 0      # x decreased into the turn: the curve lies above it
                raw.append((yf[2], "existence", None, "exists" if above else "gone", yf[0], yf[1],
                            (pts[k - 1], pts[k + 1])))
            for name, kind in (("minus_face", "admissibility"), ("plus_face", "admissibility"),
                               ("period_doubling", "period_doubling"), ("fold", "fold"),
                               ("torus", "torus")):
                g = conds[name]
                ch = np.nonzero((np.sign(g[:-1]) * np.sign(g[1:]) < 0) & inside[:-1] & inside[1:])[0]
                for k in ch:
                    if k in fold_segments:
                        continue
                    r = _root_on_segment(cv, pts[k], pts[k + 1], name, g[k], g[k + 1])
                    if r is None:
                        continue
                    x, sa, ua = r
                    y_up = pts[k + 1] if pts[k + 1][2] > pts[k][2] else pts[k]
                    g_up = g[k + 1] if pts[k + 1][2] > pts[k][2] else g[k]
                    if kind == "torus":
                        lam = C.p111_conditions(cv.models(x), np.array([sa]), np.array([ua]))["multipliers"][0]
                        if not np.any((np.abs(lam.imag) > 1e-9) & (np.abs(np.abs(lam) - 1) < 1e-6)):
                            continue
                    face = {"minus_face": "minus", "plus_face": "plus"}.get(name)
                    if kind == "admissibility":
                        becomes = "admissible" if g_up > 0 else "inadmissible"
                    else:
                        becomes = None
                    raw.append((x, kind, face, becomes, sa, ua, y_up))
    except TimeoutError:
        raise BudgetExceeded(wall_seconds if wall_seconds is not None else 0.0) from None
    out = []
    seen = []
    for x, kind, face, becomes, sa, ua, y_up in sorted(raw, key=lambda r: r[0]):
        if any(k == kind and f == face and abs(x - xx) <= 1e-9 and abs(((sa - ss + 0.5) % 1) - 0.5) < 1e-6
               for xx, k, f, ss in seen):
            continue
        seen.append((x, kind, face, sa))
        v = float(cv.value(x))
        if not (lo <= v <= hi):
            continue
        if kind == "existence":
            # the two orbits born (or dying) together: each one's state on its own branch, next
            # to the fold (the curve points either side of the turn)
            ranks = []
            for yb in y_up:
                c = C.p111_conditions(cv.models(yb[2]), np.array([yb[0]]), np.array([yb[1]]))
                ranks.append((float(np.mod(yb[0], 1.0)), bool(c["admissible"][0]), bool(c["stable"][0])))
            # the pair's two orbits straddle the fold's sigma_A just beside it: the lower one's
            # rank is the number of orbits below the fold's sigma_A, minus that lower orbit
            i0 = max(0, _index(cv, curves, x, sa, above=(becomes != "gone")) - 1)
            for j, (_, adm, st) in enumerate(sorted(ranks)):
                out.append(Event("P(1,1,1)", 1, None, i0 + j, kind, v, becomes, None,
                                 adm if becomes != "gone" else None,
                                 st if becomes != "gone" else None, float(np.mod(sa, 1.0)), float(ua)))
            continue
        c = C.p111_conditions(cv.models(y_up[2]), np.array([y_up[0]]), np.array([y_up[1]]))
        adm, st = bool(c["admissible"][0]), bool(c["stable"][0])
        if becomes is None:
            becomes = "stable" if st else "unstable"
        idx = _index(cv, curves, x, sa, above=(becomes != "gone"))
        out.append(Event("P(1,1,1)", 1, None, idx, kind, v, becomes, face, adm, st,
                         float(np.mod(sa, 1.0)), float(ua)))
    return out


def _index(cv, curves, x, sa, above=True):
    """Rank of sigma_A = sa among the P(1,1,1) orbits at x (just above or below it)."""
    dx = 1e-9 if above else -1e-9
    xq = x + dx
    vals = []
    for pts in curves:
        xs = pts[:, 2]
        for k in np.nonzero((np.minimum(xs[:-1], xs[1:]) <= xq) & (np.maximum(xs[:-1], xs[1:]) > xq))[0]:
            f = (xq - xs[k]) / (xs[k + 1] - xs[k])
            vals.append(float(np.mod(pts[k, 0] + f * (pts[k + 1, 0] - pts[k, 0]), 1.0)))
    vals.sort()
    s = float(np.mod(sa, 1.0))
    return int(np.searchsorted(np.array(vals), s - 1e-9)) if vals else 0


# ------------------------------------------------------------------------------------------
# Along epsilon (or the design's eccentricity): the graph (G) of solver.boundaries.p111_graph.

_COND_KINDS = (("minus_face", "admissibility", "minus"), ("plus_face", "admissibility", "plus"),
               ("period_doubling", "period_doubling", None), ("fold", "fold", None),
               ("torus", "torus", None))


class _Graph:
    """The P(1,1,1) curve (G) of one pump along epsilon, with the model at any epsilon."""

    def __init__(self, al, lo, hi, fac):
        from .events import _Lines

        self.fac = fac
        self.lines = _Lines([al], np.array([lo]), np.array([hi]), 1)
        mid = self.lines.models(np.zeros(1, int), np.array([0.5 * (lo + hi)]))
        self.base = {k: float(np.ravel(getattr(mid, k))[0]) for k in MODEL_FIELDS}
        self.consts = G.constants(_Par.of(mid))

    def models(self, eps):
        eps = np.atleast_1d(np.asarray(eps, float))
        return C._unchecked({k: (eps if k == "epsilon" else np.full(eps.size, self.base[k]))
                             for k in MODEL_FIELDS})

    def at(self, u):
        return G.graph(self.consts, u)

    deadline = None

    def conditions(self, u):
        if self.deadline is not None and time.monotonic() > self.deadline:
            raise TimeoutError
        g = self.at(u)
        u = np.atleast_1d(np.asarray(u, float))
        return g, orbit_conditions(self.models(g["eps"]), g["sigma_a"], u)


def orbit_conditions(models, sa, ua, faces=True):
    """Face and multiplier conditions of P(1,1,1) orbits at (sigma_A, u_A) (1-d arrays), as
    :func:`solver.boundaries.conditions.p111_conditions` (same keys and signs), with two
    differences: the periodic state comes from the closed form (*) of the certified search
    (solver.orbits.p111_kernel.p111_points, free of the O(eps / delta) cancellation of the cycle
    map), and period_doubling / fold are the trace forms of :func:`multiplier_traces`. With
    ``faces`` false the flight extremes are skipped (faces and admissible then NaN / False)."""
    sa, ua = np.atleast_1d(np.asarray(sa, float)), np.atleast_1d(np.asarray(ua, float))
    n = sa.size
    par = C._par_of(models, sa.shape)
    cc = lambda a: np.ascontiguousarray(np.broadcast_to(np.asarray(a, float), (n,)))  # noqa: E731
    with np.errstate(all="ignore"):
        w_a, m_a, _, _, _ = p111_kernel.p111_points(cc(par.eta), cc(par.lam_x), cc(par.lam_y),
                                                    cc(par.w0x), cc(par.beta), cc(par.eps),
                                                    cc(sa), cc(ua))
        sb, ub = sa + ua, 1.0 - ua
        _, thd_a, _, m_b = flight(par, sa, w_a, m_a, ua)
        w_b = impact(par, sb, thd_a)
        _, psi_b_pre, _ = phi_psi(par, par.beta, sa, w_a, m_a, ua)
        _, psi_a_pre, _ = phi_psi(par, -par.beta, sb, w_b, m_b, ub)
        two = lambda x, y: np.concatenate([cc(x), cc(y)])  # noqa: E731
        pp = par.map(lambda x: np.concatenate([cc(x), cc(x)]))
        if faces:
            mn, mx, _, _ = flight_extremes(pp, two(par.beta, -par.beta), two(sa, sb),
                                           two(w_a, w_b), two(m_a, m_b), two(ua, ub))
        else:   # multiplier conditions only (root finding on them): no flight extremes
            mn = mx = np.full(2 * n, np.nan)
        beta = cc(par.beta)
        vscale = TWO_PI * cc(par.delta) + np.abs(psi_a_pre) + np.abs(psi_b_pre)
        minus = np.minimum(np.minimum(mn[:n], mn[n:]) + beta, 2.0 * beta) / beta
        minus = np.minimum(minus, -psi_b_pre / vscale)
        mxx = np.maximum(mx[:n], mx[n:])
        plus = np.where(np.isfinite(mxx), (beta - mxx) / beta, C.NO_MAXIMUM)
        plus = np.minimum(plus, psi_a_pre / vscale)
        ja = map_jacobian(par, sa, w_a, m_a, ua)
        jb = map_jacobian(par, sb, w_b, m_b, ub)
        j = jb @ ja
        ev = np.linalg.eigvals(j)
    ev = np.take_along_axis(ev, np.argsort(-np.abs(ev), axis=-1), axis=-1)
    out = {"minus_face": minus, "plus_face": plus, "multipliers": ev,
           "admissible": (minus > 0) & (plus > 0)}
    out.update(C.multiplier_conditions(ev))
    out.update(multiplier_traces(par, j))
    # stable (every multiplier inside the unit circle, as p111_conditions and Event.stable; not
    # tied to admissibility): the third multiplier is exp(-delta) < 1, and the other two (sum s,
    # product p < 1) lie inside the unit circle iff |s| < 1 + p: both trace conditions positive
    out["stable"] = (out["period_doubling"] > 0) & (out["fold"] > 0)
    return out


def multiplier_traces(par, j):
    """period_doubling and fold conditions of P(1,1,1) from the trace of its one-revolution map J.

    Identities (checked on every orbit of random pumps: test_p111_multiplier_identities): one
    multiplier is exp(-delta) and det J = exp(-(lam_X + lam_Y)), so the other two, l1 and l2,
    have l1 + l2 = s := tr J - exp(-delta) and l1 l2 = p := exp(delta - lam_X - lam_Y), and
    (1 + l1)(1 + l2) = 1 + s + p, (1 - l1)(1 - l2) = 1 - s + p carry the signs of det(I + J) and
    det(I - J) (the third factor 1 -+ exp(-delta) is positive). The trace is accurate to the
    rounding of J's entries, while eigenvalues near a double root (where the complex pair of a
    stable orbit meets the real axis just before a period doubling) carry the square root of it
    (~1e-5 here). Since p < 1 for |zeta| < 1 (lam_X + lam_Y - delta = delta (1 + (eta - zeta)^2
    - zeta^2) / (1 - eta^2) > 0), a complex pair has modulus sqrt(p) < 1: P(1,1,1) never meets a
    torus bifurcation."""
    tr = np.trace(j, axis1=-2, axis2=-1)
    s = tr - np.exp(-par.delta)
    p = np.exp(par.delta - par.lam_x - par.lam_y)
    return {"period_doubling": 1.0 + s + p, "fold": 1.0 - s + p}


#: Safety factor on the rounding gauge of E at a fold (:func:`_resolved_folds`).
FOLD_NOISE = 16.0


def _resolved_folds(gr, u, e, cell_ok, fold_br, uf, ef):
    """Mask of the existence folds (critical points of E at ``uf``, values ``ef``) that stand
    above the rounding of E: next to u = 1/2 the kernel's cos(pi u) carries a relative rounding
    ~1e-16 / |u - 1/2| (module docstring of p111_graph), and where E is flat there to that
    level (a Y shaft without drag, lam_Y -> 0: E(u) -> e* on both sides of u = 1/2) its sign of
    dE/du is noise and gives hundreds of spurious fold pairs. The rounding of E at each fold is
    gauged by the other row pair of (G) (``rows=1``: the same E from (F_1, F_2), rounded
    differently), at the fold and at its cell's nodes, times FOLD_NOISE; then, as in a
    persistence simplification, adjacent folds (no pole between) whose values differ by no more
    than their two gauges are cancelled in pairs (a minimum and a maximum: what remains still
    alternates), smallest difference first. A real fold pair shallower than the rounding of E
    cannot be resolved in double precision either way; the pair removed has the same count of
    orbits on both sides of it. Checked in tests/test_p111_fix.py against the certified search.

    Returns (keep, band): ``band[j]`` is, for a kept fold with cancelled folds beside it (those
    nearer to it than to any other kept fold, in its piece of the curve), the range of epsilon
    their noise spans (values -+ gauges); NaN otherwise. Outside that band no root of E = eps
    lies in the noisy stretch, so the fold's orbits are ranked at a level outside it."""
    n = len(fold_br)
    keep = np.ones(n, bool)
    band = np.full((n, 2), np.nan)
    if n < 2:
        return keep, band
    kc = np.array([b[0] for b in fold_br], int)
    pts = np.concatenate([uf, u[kc], u[kc + 1]])
    e0 = np.concatenate([ef, e[kc], e[kc + 1]])
    e1 = G.graph(gr.consts, pts, rows=1)["eps"]
    with np.errstate(invalid="ignore"):
        d = np.abs(e1 - e0).reshape(3, n)
    d = np.where(np.isfinite(d), d, 0.0)   # no gauge where the other rows have a pole
    gauge = FOLD_NOISE * np.max(d, axis=0)
    order = np.argsort(uf)
    bad_before = np.concatenate([[0], np.cumsum(~cell_ok)])   # bad cells before node k
    alive = list(order)
    while len(alive) >= 2:
        best, bj = None, -1
        for j in range(len(alive) - 1):
            a, b = alive[j], alive[j + 1]
            lo_k, hi_k = sorted((kc[a], kc[b]))
            if bad_before[hi_k] - bad_before[lo_k + 1] > 0:
                continue   # a pole or bad cell between: not one piece of the curve
            diff = abs(ef[a] - ef[b])
            if diff <= gauge[a] + gauge[b] and (best is None or diff < best):
                best, bj = diff, j
        if best is None:
            break
        keep[alive[bj]] = keep[alive[bj + 1]] = False
        del alive[bj:bj + 2]
    kept = np.nonzero(keep)[0]
    if kept.size and not keep.all():
        piece = bad_before[kc + 1]                  # pole-free piece of each fold's cell
        for c in np.nonzero(~keep)[0]:
            same = kept[piece[kept] == piece[c]]
            if same.size == 0:
                continue
            j = int(same[np.argmin(np.abs(uf[same] - uf[c]))])
            lo_, hi_ = ef[c] - gauge[c], ef[c] + gauge[c]
            if np.isnan(band[j, 0]):
                band[j] = (ef[j] - gauge[j], ef[j] + gauge[j])
            band[j] = (min(band[j, 0], lo_), max(band[j, 1], hi_))
    return keep, band


def _crossings(u, e, ok, level):
    """Cells of the grid where E - level changes sign (orbits at that epsilon)."""
    r = e - level
    return np.nonzero(ok[:-1] & ok[1:] & (np.sign(r[:-1]) * np.sign(r[1:]) < 0))[0]


def p111_eps_events(al, lo, hi, fac, deadline=None):
    """P(1,1,1) events along epsilon = fac * value over [lo, hi] from the graph (G), unsorted.

    Every orbit of every epsilon lies on (G) (solver.boundaries.p111_graph), so the events are
    the critical points of E(u) in range (existence folds) and the sign changes along u of each
    face and multiplier condition, each solved on its own condition to the last bit of u.
    Returns (events, check): ``check`` lists, at lo, the middle and hi, the number of orbits of
    the certified search and the number of roots of E(u) = epsilon on the grid (equal: the grid
    resolves every orbit there)."""
    from .events import Event, _hidden_pairs

    gr = _Graph(al, lo, hi, fac)
    gr.deadline = deadline
    e_lo, e_hi = fac * lo, fac * hi
    u, g = G.refined_grid(gr.consts, e_hi)
    e, slope, det = g["eps"], g["slope"], g["det"]
    # a cell where det M changes sign holds a pole of E (|c| -> infinity): not part of a curve
    fin = np.isfinite(e) & np.isfinite(slope) & (e < 4.0)
    cell_ok = fin[:-1] & fin[1:] & (np.sign(det[:-1]) == np.sign(det[1:]))
    node_ok = fin.copy()
    # --- existence folds: sign changes of dE/du (and pairs hidden inside one cell)
    fold_br = [(k, u[k], u[k + 1], slope[k], slope[k + 1]) for k in
               np.nonzero(cell_ok & (np.sign(slope[:-1]) * np.sign(slope[1:]) < 0))[0]]
    sl = np.where(np.r_[cell_ok, False] | np.r_[False, cell_ok], slope, np.nan)[:, None]
    for _, a, b, fa, fb in _hidden_pairs(u, sl, lambda x, c: gr.at(x)["slope"]):
        fold_br.append((int(np.searchsorted(u, a, "right") - 1), a, b, fa, fb))
    events = []   # (eps, kind, face, becomes, u, sa, above_u)
    noise_band = {}   # index in events of a fold -> epsilon range of the rounding noise cancelled beside it
    if fold_br:
        fb_ = np.array([b[1:] for b in fold_br])
        uf, _, _ = G.bisect_u(lambda x, idx: gr.at(x)["slope"], *fb_.T)
        gf = gr.at(uf)
        keep, band = _resolved_folds(gr, u, e, cell_ok, fold_br, uf, gf["eps"])
        for j, (k, a, b, fa, fb) in enumerate(fold_br):
            if not keep[j]:
                continue
            ef = float(gf["eps"][j])
            if not (e_lo <= ef <= e_hi):
                continue
            born = fa < 0 < fb or (fa < 0 and fb > 0)   # E falls then rises: a minimum
            h = 1e-4 * (b - a)   # clear of the rounding noise of the multipliers at the fold
            if np.isfinite(band[j, 0]):
                noise_band[len(events)] = (float(band[j, 0]), float(band[j, 1]))
            events.append((ef, "existence", None, "exists" if born else "gone", float(uf[j]),
                           float(gf["sigma_a"][j]), (float(uf[j]) - h, float(uf[j]) + h)))
    # --- face and multiplier conditions along u, on the nodes whose epsilon can reach the range
    near = node_ok & (e <= e_hi * 4 + 1e-300) & (e >= e_lo * 0.25)
    near = near | np.r_[near[1:], False] | np.r_[False, near[:-1]]
    near &= node_ok
    idx = np.nonzero(near)[0]
    if idx.size >= 2:
        if deadline is not None and time.monotonic() > deadline:
            raise TimeoutError
        cnd = orbit_conditions(gr.models(e[idx]), g["sigma_a"][idx], u[idx])
        cplx = np.any(np.abs(cnd["multipliers"].imag) > 1e-12, axis=-1)
        pos = np.full(u.size, -1)
        pos[idx] = np.arange(idx.size)
        k = idx[:-1][(np.diff(idx) == 1)]
        k = k[cell_ok[k]]
        fold_cells = {fb[0] for fb in fold_br} | {fb[0] + 1 for fb in fold_br} | {
            fb[0] - 1 for fb in fold_br}
        br = []
        for name, kind, face in _COND_KINDS:
            col = cnd[name]
            ga, gb = col[pos[k]], col[pos[k + 1]]
            ch = np.nonzero(np.isfinite(ga) & np.isfinite(gb) & (np.sign(ga) * np.sign(gb) < 0))[0]
            for c in ch:
                kc = int(k[c])
                if name == "torus" and not (cplx[pos[kc]] or cplx[pos[kc + 1]]):
                    continue
                # det(I - J) vanishes at every existence fold (a multiplier +1 there): that
                # zero is the fold itself, not a second event
                if name == "fold" and kc in fold_cells:
                    continue
                br.append((name, kind, face, kc, u[kc], u[kc + 1], ga[c], gb[c]))
        # a root pair of a condition hidden inside one cell (a dip of |F| at a node whose parabola
        # reaches zero: events._hidden_pairs, as for P(m,1,0)), on runs of adjacent good cells
        run_ok = np.zeros(u.size, bool)
        run_ok[k] = True
        run_ok[k + 1] = True
        sel = idx[run_ok[idx]]
        if sel.size >= 3:
            names5 = [nm for nm, _, _ in _COND_KINDS if nm != "torus"]
            Gm = np.stack([cnd[nm][pos[sel]] for nm in names5], axis=1)
            # break the runs: a node next to a bad cell or a fold cell splits them
            brk = ~(np.r_[cell_ok, False][sel] & np.isin(sel + 1, sel))
            Gm[np.r_[False, brk[:-1]] & brk] = np.nan

            def fun_line(x, col):
                _, cc = gr.conditions(np.asarray(x, float))
                return np.array([cc[names5[c]][j] for j, c in enumerate(np.atleast_1d(col))])
            for c, a, b, fa, fb in _hidden_pairs(u[sel], Gm, fun_line):
                name = names5[c]
                kc = int(np.searchsorted(u, a, "right") - 1)
                if name == "fold" and (kc in fold_cells or kc + 1 in fold_cells):
                    continue
                kind = "admissibility" if name.endswith("_face") else name
                face = {"minus_face": "minus", "plus_face": "plus"}.get(name)
                br.append((name, kind, face, kc, a, b, fa, fb))
        if br:
            names = np.array([b[0] for b in br])

            def fun(x, ii):
                _, cc = gr.conditions(x)
                return np.array([cc[names[i]][j] for j, i in enumerate(ii)])
            arr = np.array([b[4:] for b in br], float)
            ur, ua_, ub_ = G.bisect_u(fun, *arr.T)
            gg, cc = gr.conditions(ur)
            for j, (name, kind, face, kc, a, b, fa, fb) in enumerate(br):
                val = cc[name][j]
                if not (np.isfinite(val) and abs(val) <= 1e-6 * (abs(fa) + abs(fb))):
                    continue   # a pole (an impact speed through zero), not a zero
                ev = float(gg["eps"][j])
                if not (e_lo <= ev <= e_hi):
                    continue
                if kind == "torus":
                    lam = cc["multipliers"][j]
                    if not np.any((np.abs(lam.imag) > 1e-9) & (np.abs(np.abs(lam) - 1) < 1e-6)):
                        continue
                up = 1.0 if gg["slope"][j] > 0 else -1.0      # direction of u where eps grows
                h = 1e-4 * (b - a)   # the state above, clear of the conditions' rounding noise
                events.append((ev, kind, face, None, float(ur[j]), float(gg["sigma_a"][j]),
                               float(ur[j] + up * h)))
    # --- completeness check against the certified search at lo, middle and hi
    check = []
    levels = np.array([e_lo, 0.5 * (e_lo + e_hi), e_hi])
    from ..errors import DomainError
    from ..orbits import p111_orbits_batch
    try:
        found = [len(os) for os in p111_orbits_batch(gr.models(levels))]
    except DomainError:   # the certified search refuses (far corners of the domain): no check
        found = [None] * levels.size
    for lv, n_found in zip(levels, found):
        n_graph = len(_crossings(u, e, np.r_[cell_ok, True] & node_ok, lv)) if lv > 0 else None
        check.append((float(lv / fac), n_found, n_graph))
    # --- the events, with the state above each
    out = []
    for i_ev, (ev, kind, face, becomes, uu, sa, above) in enumerate(events):
        sa, uu = _polish(gr, ev, sa, uu)
        v = float(ev / fac)
        v = min(max(v, lo), hi)
        if kind == "existence":
            gp, cp = gr.conditions(np.array(above))
            pair = sorted(zip(gp["sigma_a"], cp["admissible"], cp["stable"]))
            kk = int(np.clip(np.searchsorted(u, uu), 1, u.size - 2))
            nb = noise_band.get(i_ev)
            if nb is None:
                i0 = _rank(gr, u, e, cell_ok & node_ok[:-1] & node_ok[1:],
                           ev * (1 + 1e-9) if becomes == "exists" else ev * (1 - 1e-9), sa,
                           exclude=(uu, 1.01 * (u[kk + 1] - u[kk - 1])))
            else:   # ranked on the side of the noise band where the pair does not exist
                i0 = _rank(gr, u, e, cell_ok & node_ok[:-1] & node_ok[1:],
                           nb[0] * (1 - 1e-9) if becomes == "exists" else nb[1] * (1 + 1e-9), sa,
                           exclude=(uu, 0.0))
            for jj, (_, adm, st) in enumerate(pair):
                out.append(Event("P(1,1,1)", 1, None, i0 + jj, kind, v, becomes, None,
                                 bool(adm) if becomes == "exists" else None,
                                 bool(st) if becomes == "exists" else None, float(sa), float(uu)))
            continue
        gp, cp = gr.conditions(np.array([above]))
        adm, st = bool(cp["admissible"][0]), bool(cp["stable"][0])
        if kind == "admissibility":
            becomes = "admissible" if cp[face + "_face"][0] > 0 else "inadmissible"
        else:
            becomes = "stable" if st else "unstable"
        idx_ = _rank(gr, u, e, cell_ok & node_ok[:-1] & node_ok[1:], float(gp["eps"][0]), sa,
                     own=above)
        out.append(Event("P(1,1,1)", 1, None, idx_, kind, v, becomes, face, adm, st, float(sa), float(uu)))
    return out, check


def _sweep_line_events(cv, lo, hi, deadline):
    """P(1,1,1) events along any parameter from the graph at each value
    (:mod:`solver.boundaries.p111_sweep`), with the state above each one."""
    from .events import Event
    from .p111_sweep import Sweep, _Slice, sweep_events

    raw, _ = sweep_events(cv, deadline)
    sw = Sweep(cv)
    kinds = {"minus_face": ("admissibility", "minus"), "plus_face": ("admissibility", "plus"),
             "period_doubling": ("period_doubling", None), "fold": ("fold", None)}
    out, seen = [], []
    for x, name, _, u, sa, up in sorted(raw, key=lambda r: r[0]):
        if any(abs(x - xx) <= 1e-12 and nn == name and abs(u - uu) < 1e-9 for xx, nn, uu in seen):
            continue
        seen.append((x, name, u))
        v = float(cv.value(x))
        if not (lo <= v <= hi):
            continue
        dx = 1e-7
        gone = name == "existence" and up < 0
        s = _Slice(sw, min(1.0, x + dx) if not gone else max(0.0, x - dx))
        if s.roots.size == 0:
            continue
        sa_all = G.graph(s.consts, s.roots)["sigma_a"]
        c = orbit_conditions(s.model, sa_all, s.roots)
        order = np.argsort(sa_all)
        rank = np.empty(order.size, int)
        rank[order] = np.arange(order.size)
        if name == "existence":
            near = np.argsort(np.abs(s.roots - u))[:2]
            m = cv.models(np.array([x]))
            sa_f = float(G.graph(G.constants(_Par.of(m)), np.array([u]))["sigma_a"][0])
            for k in sorted(near, key=lambda k: rank[k]):
                out.append(Event("P(1,1,1)", 1, None, int(rank[k]), "existence", v,
                                 "gone" if gone else "exists", None,
                                 None if gone else bool(c["admissible"][k]),
                                 None if gone else bool(c["stable"][k]), sa_f, float(u)))
            continue
        k = int(np.argmin(np.abs(s.roots - u)))
        kind, face = kinds[name]
        adm, st = bool(c["admissible"][k]), bool(c["stable"][k])
        if kind == "admissibility":
            becomes = "admissible" if c[name][k] > 0 else "inadmissible"
        else:
            becomes = "stable" if st else "unstable"
        out.append(Event("P(1,1,1)", 1, None, int(rank[k]), kind, v, becomes, face, adm, st,
                         float(np.mod(sa, 1.0)), float(u)))
    return out


def _polish(gr, eps, sa, ua):
    """(sigma_A, u_A) of a reported event polished on the residuals (25), (26) themselves at its
    epsilon (least-squares Newton steps, well defined at a fold where their Jacobian is singular):
    the graph's point agrees with the residuals to their rounding, this removes the last digits."""
    m = gr.models(np.array([eps]))
    y = np.array([sa, ua], float)
    best = (np.max(np.abs(C.p111_residuals(m, y[0], y[1]))), y.copy())
    for _ in range(3):
        r = C.p111_residuals(m, y[0], y[1]).ravel()
        j = C.p111_jacobian(m, y[0], y[1]).reshape(2, 2)
        y = y - np.linalg.lstsq(j, r, rcond=1e-10)[0]
        rn = np.max(np.abs(C.p111_residuals(m, y[0], y[1])))
        if rn < best[0]:
            best = (rn, y.copy())
    return float(np.mod(best[1][0], 1.0)), float(best[1][1])


def _rank(gr, u, e, cells, level, sa, exclude=(0.0, 0.0), own=None):
    """Rank of an orbit by sigma_A among the orbits at epsilon = level (roots of E(u) = level):
    the orbit on the curve at u = ``own`` (its crossing is the one nearest to it), or, for a fold
    pair, sigma_A = sa among the crossings farther than exclude[1] from exclude[0]."""
    k = _crossings(u, e, np.r_[cells, True], level)
    if k.size == 0:
        return 0
    # each crossing solved on E(u) = level (sigma_A moves fast with u in the thin layers)
    uc, _, _ = G.bisect_u(lambda x, i: gr.at(x)["eps"] - level, u[k], u[k + 1], e[k] - level,
                          e[k + 1] - level, iters=80)
    s_all = gr.at(uc)["sigma_a"]
    if own is not None:
        mine = int(np.argmin(np.abs(uc - own)))
        return int(np.sum(np.delete(s_all, mine) < s_all[mine]))
    s_all = s_all[np.abs(uc - exclude[0]) > exclude[1]]
    return int(np.sum(s_all < float(np.mod(sa, 1.0))))

__all__ = ["p111_line_events", "p111_eps_events", "MODEL_FIELDS"]
