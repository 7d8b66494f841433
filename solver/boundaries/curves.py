"""Two-parameter boundary curves: every boundary of :mod:`solver.boundaries.conditions` over a
rectangle of two parameters, traced as a polyline by continuing its defining condition F = 0.

Method (pseudo-arclength on a scalar F(p1, p2) = 0, derived; checked in
tests/test_curves.py). Coordinates are scaled to the unit square (log p for a parameter whose
range spans more than a factor 20). The tangent is the gradient of F turned by 90 degrees (the
gradient by central differences of step 1e-7); a step is predicted along it and corrected by
Newton on (F = 0, <t, z - z_pred> = 0), so fold points of the curve (where it turns back in
either parameter) are passed like any other point. Steps halve when the corrector fails or the
tangent turns by more than 25 degrees; a curve ends on the rectangle's edge (the last vertex
corrected on the edge itself), where its condition stops being defined (a face or stability
condition at the existence fold of its orbit), or closes on itself.

Starts: a seed grid of the rectangle (its outer cells are the rectangle's edges) is searched for
sign changes of every condition on every cell edge; each is located on its edge by the Illinois
method. Rounds of tracing follow: each round traces, per condition, one start not yet explained
by a traced curve (a crossing is explained when a curve segment of the same condition crosses
the same grid edge), until every crossing is explained. All the tracers of a round advance in
lockstep, so that one vectorised evaluation of every condition serves them all.

Every vertex satisfies its condition to |F| <= 1e-11 (F is O(1) by construction) or its
corrector did not converge and the vertex is dropped.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..errors import DomainError
from ..model import DESIGN_FIELDS, MODEL_FIELDS, Design, Model
from . import conditions as cond
from .params import UNITS, along, check_range

H_MAX = 0.04
H_MIN = 2e-6
FD = 1e-7
F_TOL = 1e-11
MAX_TURN_COS = np.cos(np.radians(25.0))


@dataclass(frozen=True)
class Condition:
    """One boundary condition: ``name`` (e.g. "admissibility P(2,1,0) out minus"), the event
    ``kind``, orbit fields and a column index into the evaluated conditions."""

    name: str
    kind: str
    orbit: str | None
    m: int | None
    phase: str | None
    face: str | None
    column: int


def condition_list(ms) -> list[Condition]:
    """PLC, then per period m: existence fold, both faces and period doubling and torus of both
    phases. (det(I - J) is left out: its zero on a P(m,1,0) branch is the existence fold.)"""
    out = [Condition("plc", "plc", "PLC", None, None, None, 0)]
    for m in ms:
        out.append(Condition(f"existence P({m},1,0)", "existence", "P(m,1,0)", m, None, None, 0))
        for ph in ("in", "out"):
            for face in ("minus", "plus"):
                out.append(Condition(f"admissibility P({m},1,0) {ph} {face}", "admissibility",
                                     "P(m,1,0)", m, ph, face, 0))
            out.append(Condition(f"period_doubling P({m},1,0) {ph}", "period_doubling",
                                 "P(m,1,0)", m, ph, None, 0))
            out.append(Condition(f"torus P({m},1,0) {ph}", "torus", "P(m,1,0)", m, ph, None, 0))
    return [Condition(c.name, c.kind, c.orbit, c.m, c.phase, c.face, i) for i, c in enumerate(out)]


class Plane:
    """The pump moved in two parameters over a rectangle, in scaled coordinates z in [0, 1]^2."""

    def __init__(self, pump, p1: str, r1, p2: str, r2, ms):
        if p1 == p2:
            raise DomainError("parameters", [p1, p2], "must be two different parameters")
        check_range(p1, *r1)
        check_range(p2, *r2)
        self.al1, self.al2 = along(pump, p1), along(pump, p2)
        self.names = (p1, p2)
        self.ranges = (tuple(map(float, r1)), tuple(map(float, r2)))
        self.log = tuple(lo > 0 and hi / lo > 20 for lo, hi in self.ranges)
        self.ms = tuple(int(m) for m in ms)
        self.conds = condition_list(self.ms)
        self.evaluations = 0

    def values(self, z):
        """Parameter values (v1, v2) of scaled points z (..., 2)."""
        z = np.asarray(z, float)
        out = []
        for k in range(2):
            lo, hi = self.ranges[k]
            if self.log[k]:
                out.append(lo * np.exp(np.log(hi / lo) * z[..., k]))
            else:
                out.append(lo + (hi - lo) * z[..., k])
        return out

    def scaled(self, v1, v2):
        out = []
        for k, v in enumerate((v1, v2)):
            lo, hi = self.ranges[k]
            v = np.asarray(v, float)
            out.append(np.log(v / lo) / np.log(hi / lo) if self.log[k] else (v - lo) / (hi - lo))
        return np.stack(out, axis=-1)

    def models(self, z) -> Model:
        v1, v2 = self.values(z)
        pump = self.al1
        if all(n in MODEL_FIELDS for n in self.names):
            fields = {f: getattr(pump.model, f) for f in MODEL_FIELDS}
            fields[self.names[0]], fields[self.names[1]] = v1, v2
            return Model(**fields)
        if pump.design is None:
            raise DomainError("parameters", list(self.names),
                              "design parameters need the pump as a design")
        d = pump.design.as_dict()
        base = None
        for name, v in zip(self.names, (v1, v2)):
            if name in DESIGN_FIELDS:
                d[name] = v
        mod = Design(**d).to_model()
        fields = mod.as_dict()
        for name, v in zip(self.names, (v1, v2)):
            if name in MODEL_FIELDS:
                fields[name] = v
        del base
        return Model(**fields)

    def evaluate(self, z):
        """Every condition at the scaled points z (K, 2) -> (K, ncond); NaN where undefined."""
        z = np.clip(np.asarray(z, float), 0.0, 1.0)
        self.evaluations += 1
        with np.errstate(all="ignore"):
            mod = self.models(z)
            cols = [np.broadcast_to(cond.plc(mod), z.shape[:1])]
            pm = cond.pm10_conditions(mod, max(self.ms))
        for c in self.conds[1:]:
            if c.kind == "existence":
                cols.append(pm.existence[:, c.m - 1])
                continue
            k = 0 if c.phase == "in" else 1
            if c.kind == "admissibility":
                cols.append((pm.minus_face if c.face == "minus" else pm.plus_face)[:, c.m - 1, k])
            elif c.kind == "period_doubling":
                cols.append(pm.period_doubling[:, c.m - 1, k])
            else:   # torus: only where a complex pair exists (a real reciprocal pair is no event)
                mult = pm.multipliers[:, c.m - 1, k]
                cplx = np.any(np.abs(mult.imag) > 1e-12, axis=-1)
                cols.append(np.where(cplx, pm.torus[:, c.m - 1, k], np.nan))
        return np.column_stack(cols)


def _grad(plane: Plane, z, col):
    """F and its gradient at z (K, 2) for condition columns col (K,): one vectorised call."""
    k = len(z)
    pts = np.concatenate([z, z + [FD, 0], z - [FD, 0], z + [0, FD], z - [0, FD]])
    f = plane.evaluate(pts)
    idx = np.tile(col, 5)
    v = f[np.arange(5 * k), idx].reshape(5, k)
    # one-sided at the square's edges (evaluate clips to it)
    hx = np.minimum(z[:, 0] + FD, 1) - np.maximum(z[:, 0] - FD, 0)
    hy = np.minimum(z[:, 1] + FD, 1) - np.maximum(z[:, 1] - FD, 0)
    g = np.stack([(v[1] - v[2]) / hx, (v[3] - v[4]) / hy], axis=-1)
    return v[0], g


def _illinois(plane, a, b, fa, fb, col, iters=12):
    """Roots of F_col on the segments [a, b] (F(a), F(b) of opposite signs), vectorised."""
    a, b, fa, fb = a.copy(), b.copy(), fa.copy(), fb.copy()
    side = np.zeros(len(a))
    for _ in range(iters):
        w = fa / (fa - fb)
        c = a + (b - a) * w[:, None]
        fc = plane.evaluate(c)[np.arange(len(c)), col]
        bad = ~np.isfinite(fc)
        left = np.sign(fc) == np.sign(fa)
        a = np.where((left & ~bad)[:, None], c, a)
        fa = np.where(left & ~bad, fc, fa)
        b = np.where((~left & ~bad)[:, None], c, b)
        fb = np.where(~left & ~bad, fc, fb)
        # Illinois: halve the stale end's value
        fb = np.where(left & (side == 1), fb / 2, fb)
        fa = np.where(~left & (side == -1), fa / 2, fa)
        side = np.where(left, 1, -1)
        if np.all(np.abs(b - a).max(axis=1) < 1e-9) or np.all(np.abs(fc[~bad]) < 1e-12):
            break
    w = fa / (fa - fb)
    return a + (b - a) * np.where(np.isfinite(w), w, 0.5)[:, None]


def _crossings(plane: Plane, n: int):
    """Sign changes of every condition on the edges of an n x n grid: (a, b, col) per crossing."""
    g = np.linspace(0, 1, n)
    X, Y = np.meshgrid(g, g, indexing="ij")
    z = np.column_stack([X.ravel(), Y.ravel()])
    f = plane.evaluate(z).reshape(n, n, -1)
    zz = z.reshape(n, n, 2)
    out_a, out_b, out_c, out_fa, out_fb = [], [], [], [], []
    for (sa, sb) in (((slice(None, -1), slice(None)), (slice(1, None), slice(None))),
                     ((slice(None), slice(None, -1)), (slice(None), slice(1, None)))):
        fa, fb = f[sa], f[sb]
        ch = np.isfinite(fa) & np.isfinite(fb) & (fa * fb < 0)
        i, j, c = np.nonzero(ch)
        out_a.append(zz[sa][i, j])
        out_b.append(zz[sb][i, j])
        out_c.append(c)
        out_fa.append(fa[i, j, c])
        out_fb.append(fb[i, j, c])
    return (np.concatenate(out_a), np.concatenate(out_b), np.concatenate(out_c),
            np.concatenate(out_fa), np.concatenate(out_fb))


def _segments_cross(p, q, a, b, tol=1e-12):
    """Does segment pq (M, 2) cross segment ab (2,)? Vectorised over the segments pq."""
    def orient(u, v, w):
        return (v[..., 0] - u[..., 0]) * (w[..., 1] - u[..., 1]) - (v[..., 1] - u[..., 1]) * (w[..., 0] - u[..., 0])
    d1, d2 = orient(a, b, p), orient(a, b, q)
    d3, d4 = orient(p, q, a), orient(p, q, b)
    return (d1 * d2 <= tol) & (d3 * d4 <= tol)


#: A crossing whose root lies this close (scaled) to a curve of its condition is explained by it:
#: the chord of a step of at most H_MAX that turns by at most 25 degrees is within
#: H_MAX tan(25/4 deg) / 2 < 2.2e-3 of the curve, so a grid point that close to a curve may sit
#: on the other side of the chord.
SAGITTA = 2.5e-3


def _point_segment_distance(x, p, q):
    d = q - p
    L = np.maximum(np.sum(d * d, axis=1), 1e-300)
    s = np.clip(np.sum((x - p) * d, axis=1) / L, 0, 1)
    return np.hypot(*(p + s[:, None] * d - x).T)


def explained(curves, a, b, col, fa=None, fb=None):
    """For every crossing (a, b, col): does a traced curve of that condition cross its edge, or
    pass within SAGITTA of its (linearly interpolated) root?"""
    out = np.zeros(len(a), bool)
    by_col = {}
    for c in curves:
        by_col.setdefault(c["column"], []).append(c["z"])
    if fa is not None:
        w = np.clip(fa / (fa - fb), 0, 1)
        root = a + (b - a) * w[:, None]
    for i in range(len(a)):
        for zc in by_col.get(int(col[i]), []):
            if len(zc) < 2:
                continue
            if np.any(_segments_cross(zc[:-1], zc[1:], a[i], b[i])) or (
                    fa is not None and _point_segment_distance(root[i], zc[:-1], zc[1:]).min() < SAGITTA):
                out[i] = True
                break
    return out


def _trace(plane: Plane, starts, cols, deadline, max_vertices=2000):
    """Trace every start (K, 2) both ways at once (tracers i and i + K are partners), in lockstep.

    Returns (vertices, ends) per tracer; a tracer that meets its partner closes the curve
    (ends "closed" for both)."""
    k0 = len(starts)
    # the starts themselves corrected onto F = 0 (normal to the gradient through the start)
    f, g = _grad(plane, starts, cols)
    z0 = starts - (f / np.maximum(np.sum(g * g, axis=1), 1e-300))[:, None] * g
    f, g = _grad(plane, z0, cols)
    z0 = z0 - (f / np.maximum(np.sum(g * g, axis=1), 1e-300))[:, None] * g
    z = np.concatenate([z0, z0])
    cols = np.concatenate([cols, cols])
    g = np.concatenate([g, g])
    k = 2 * k0
    partner = np.concatenate([np.arange(k0) + k0, np.arange(k0)])
    t = np.stack([-g[:, 1], g[:, 0]], axis=-1)
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    t[k0:] *= -1
    h = np.full(k, 0.5 * H_MAX)
    verts = [[z[i].copy()] for i in range(k)]
    travel = np.zeros(k)
    ends = [""] * k
    active = np.all(np.isfinite(t), axis=1)
    for i in np.flatnonzero(~active):
        ends[i] = "singular"
    nan_seen = np.zeros(k, bool)
    while active.any():
        if time.monotonic() > deadline:
            for i in np.flatnonzero(active):
                ends[i] = "budget"
            break
        ia = np.flatnonzero(active)
        zp = z[ia] + h[ia, None] * t[ia]
        # a predictor that leaves the square is pulled back onto its edge: corrected there
        out = (zp < 0) | (zp > 1)
        on_edge = out.any(axis=1)
        frac = np.ones(len(ia))
        fix_axis = np.zeros(len(ia), int)
        for j in np.flatnonzero(on_edge):
            best = 1.0
            for ax in range(2):
                if out[j, ax]:
                    bound = 0.0 if zp[j, ax] < 0 else 1.0
                    fr = (bound - z[ia[j], ax]) / (zp[j, ax] - z[ia[j], ax])
                    if fr < best:
                        best, fix_axis[j] = fr, ax
            frac[j] = best
        zp = z[ia] + (h[ia] * frac)[:, None] * t[ia]
        zc = zp.copy()
        ok = np.zeros(len(ia), bool)
        fail = np.zeros(len(ia), bool)
        glast = np.zeros((len(ia), 2))
        for _ in range(8):
            live = ~ok & ~fail
            if not live.any():
                break
            jl = np.flatnonzero(live)
            fv, gv = _grad(plane, zc[jl], cols[ia[jl]])
            bad = ~np.isfinite(fv) | ~np.all(np.isfinite(gv), axis=1)
            nan_seen[ia[jl[bad]]] = True
            fail[jl[bad]] = True
            jl, fv, gv = jl[~bad], fv[~bad], gv[~bad]
            if not len(jl):
                continue
            glast[jl] = gv
            # constraint row: the tangent (arclength) or the edge's normal (edge step)
            row = t[ia[jl]].copy()
            edge = on_edge[jl]
            row[edge] = 0.0
            row[edge, fix_axis[jl[edge]]] = 1.0
            rhs2 = np.einsum("ij,ij->i", row, zc[jl] - zp[jl])
            det = gv[:, 0] * row[:, 1] - gv[:, 1] * row[:, 0]
            with np.errstate(all="ignore"):
                dx = (fv * row[:, 1] - gv[:, 1] * rhs2) / det
                dy = (gv[:, 0] * rhs2 - fv * row[:, 0]) / det
            step = np.stack([dx, dy], axis=-1)
            badstep = ~np.all(np.isfinite(step), axis=1) | (np.abs(step).max(axis=1) > 4 * h[ia[jl]] + 1e-9)
            fail[jl[badstep]] = True
            jl, step, fv = jl[~badstep], step[~badstep], fv[~badstep]
            zc[jl] -= step
            conv = (np.abs(step).max(axis=1) < 1e-12) & (np.abs(fv) < 1e3 * F_TOL)
            ok[jl[conv]] = True
        # accept: converged and the tangent (from the last gradient, 1e-12 away) has not
        # turned too far; the residual of every vertex is evaluated again at the end
        for j in np.flatnonzero(ok):
            i = ia[j]
            tn = np.array([-glast[j, 1], glast[j, 0]])
            nrm = np.linalg.norm(tn)
            if not nrm > 0:
                ok[j] = False
                continue
            tn /= nrm
            cosang = float(tn @ t[i])
            if cosang < 0:
                tn, cosang = -tn, -cosang
            inside = np.all((zc[j] >= -1e-12) & (zc[j] <= 1 + 1e-12))
            if not inside or (cosang < MAX_TURN_COS and h[i] > 8 * H_MIN):
                ok[j] = False
                continue
            znew = np.clip(zc[j], 0, 1)
            travel[i] += np.linalg.norm(znew - z[i])
            z[i], t[i] = znew, tn
            verts[i].append(znew.copy())
            h[i] = min(1.5 * h[i], H_MAX)
            pi_ = partner[i]
            if on_edge[j]:
                active[i], ends[i] = False, "edge"
            elif active[pi_] and travel[i] + travel[pi_] > 3 * H_MAX and \
                    np.linalg.norm(z[i] - z[pi_]) < 0.75 * max(h[i], h[pi_]):
                verts[i].append(z[pi_].copy())   # met its partner: a closed curve
                active[i] = active[pi_] = False
                ends[i] = ends[pi_] = "closed"
            elif len(verts[i]) >= max_vertices:
                active[i], ends[i] = False, "vertices"
        for j in np.flatnonzero(~ok):
            i = ia[j]
            if not active[i]:
                continue
            h[i] *= 0.5
            if h[i] < H_MIN:
                active[i] = False
                ends[i] = "undefined" if nan_seen[i] else "singular"
    return verts, ends, k0


def boundary_curves(pump, p1: str, r1, p2: str, r2, ms=(1, 2), seed: int = 24,
                    wall_seconds: float = 10.0, plane: Plane | None = None) -> dict:
    """Every boundary of conditions ``condition_list(ms)`` over the rectangle r1 x r2 of the two
    parameters, as polylines (module docstring).

    Returns {"curves": [...], "parameters", "ranges", "reason"}; each curve has ``name``, ``kind``,
    ``orbit``, ``m``, ``phase``, ``face``, ``values`` (V, 2) [the parameters' units], ``closed``,
    ``ends`` (why each end stops), ``max_residual`` (max |F| at its vertices) and ``z`` (scaled).
    """
    deadline = time.monotonic() + float(wall_seconds)
    if not (isinstance(seed, (int, np.integer)) and 4 <= seed <= 200):
        raise DomainError("seed", seed, "must be an integer in [4, 200]")
    plane = plane or Plane(pump, p1, r1, p2, r2, ms)
    a, b, col, fa, fb = _crossings(plane, seed)
    x = _illinois(plane, a, b, fa, fb, col) if len(a) else np.zeros((0, 2))
    curves = []
    reason = "complete"
    for _ in range(12):
        if len(a) == 0:
            break
        left = ~explained(curves, a, b, col, fa, fb)
        if not left.any():
            break
        if time.monotonic() > deadline:
            reason = "budget"
            break
        # one start per condition this round (edge crossings first: open curves start there)
        picks = []
        for c in np.unique(col[left]):
            cand = np.flatnonzero(left & (col == c))
            on_rim = np.any((x[cand] <= 1e-12) | (x[cand] >= 1 - 1e-12), axis=1) | np.any(
                (a[cand] == 0) & (b[cand] == 0) | (a[cand] == 1) & (b[cand] == 1), axis=1)
            picks.append(cand[np.argmax(on_rim)] if on_rim.any() else cand[0])
        picks = np.array(picks)
        st, cc = x[picks], col[picks]
        verts, ends, k0 = _trace(plane, st, cc, deadline)
        for i in range(k0):
            zs = np.array(verts[i + k0][::-1] + verts[i][1:])
            closed = ends[i] == "closed"
            c = plane.conds[int(cc[i])]
            curves.append({"column": c.column, "z": zs, "closed": closed,
                           "ends": [ends[i + k0], ends[i]]})
    # the residual of every vertex (one call) and the values
    out = []
    for c in curves:
        cd = plane.conds[c["column"]]
        v1, v2 = plane.values(c["z"])
        fz = plane.evaluate(c["z"])[:, c["column"]]
        keep = np.abs(fz) <= F_TOL            # every returned vertex satisfies its condition
        if keep.sum() < 2:
            continue
        c["z"], v1, v2, fz = c["z"][keep], v1[keep], v2[keep], fz[keep]
        out.append({"name": cd.name, "kind": cd.kind, "orbit": cd.orbit, "m": cd.m,
                    "phase": cd.phase, "face": cd.face, "column": cd.column,
                    "values": np.column_stack([v1, v2]), "z": c["z"], "closed": c["closed"],
                    "ends": c["ends"], "max_residual": float(np.nanmax(np.abs(fz)))})
    return {"parameters": list(plane.names), "ranges": [list(r) for r in plane.ranges],
            "units": [UNITS[n] for n in plane.names], "curves": out, "reason": reason,
            "evaluations": plane.evaluations}
