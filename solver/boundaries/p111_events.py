"""P(1,1,1) events along one parameter: existence folds, admissibility and stability changes.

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
from ..orbits.flight import _Par
from . import conditions as C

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


def p111_line_events(al, lo, hi, deadline=None, wall_seconds=None):
    """P(1,1,1) events along ``al`` in [lo, hi] (module docstring), unsorted."""
    from .events import BudgetExceeded, Event

    cv = _Curve(al, lo, hi)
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


__all__ = ["p111_line_events", "MODEL_FIELDS"]
