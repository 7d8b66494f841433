"""One-parameter boundaries: every event where the state of the pump changes as one parameter
moves up through a range, each located by solving its own defining condition.

:func:`one_parameter_events` (one pump, one parameter) and :func:`lines_events` (many pumps or
parameters at once, one vectorised pass) return :class:`Event` lists sorted by value. The
conditions are those of :mod:`solver.boundaries.conditions` (F > 0 on the good side, F = 0 at
the event); every event is the root of one of them, found by a bracketing solver on F itself
(Anderson-Bjorck regula falsi with a bisection safeguard, vectorised over all brackets; stopped
at 1e-12 relative width), not by bisection on a flag.

Closed forms where they exist (derived; tests/test_boundaries_events.py):

- along epsilon (and along the design's eccentricity, epsilon = e / r, nothing else moves), the
  P(m,1,0) existence fold is explicit, epsilon = |rhs_m| of the generalised (18), and the PLC
  event is explicit, epsilon = epsilon_crit (neither depends on epsilon).

Completeness (why no event is missed). Every condition is sampled on a grid of the parameter:
``GRID_LINEAR`` evenly spaced points plus, when the range is positive, ``GRID_GEOMETRIC``
geometrically spaced points (when lo = 0, from hi 1e-9), plus the explicit folds and, for each
P(m,1,0) existence fold v*, nodes just beside it on the existing side (v* nudged by 1e-12
relative, then 10 points closing in geometrically from the neighbouring grid node, because
near a fold the orbit moves like sqrt(v - v*)). A sign change between neighbouring nodes
brackets an odd number of roots (one, generically). An even number of roots inside one cell
leaves no sign change; it shows in the samples as a local extremum of F heading for zero at a
node (|F| smaller there than at both neighbours). Every such node is examined by successive
parabolic interpolation on its two cells (up to ``HIDDEN_ITERATIONS`` steps): if F changes sign
at the interpolated extremum the pair is split into two brackets. A pair is missed only when
F turns twice within one cell without its samples showing it: the grid is chosen fine against
the scales on which the conditions vary (the O(1) scale of the parameter's own range, or a
decade on the geometric part), and the test suite checks the events along epsilon against
fine-grid flag bisection on random pumps. An orbit's face and multiplier conditions exist only
where it exists: their brackets are cells where both ends exist, the cell next to the fold
ending at the nudged fold node.

Kinds (api.md, "Design-space boundaries"): ``plc``, ``existence``, ``admissibility`` (with
``face``), ``period_doubling`` (det(I + J) = 0), ``fold`` (det(I - J) = 0 away from an existence
fold: for P(m,1,0) (18) has exactly two solutions, so a multiplier +1 occurs only at the
existence fold, where both orbits meet and the event is ``existence``), ``torus``
(prod_{i<j}(1 - l_i l_j) = 0 with the pair complex; a real reciprocal pair is discarded).
Stability events are listed for every existing orbit, admissible or not (``admissible`` says
which); ``becomes`` is the state just above the value: for ``admissibility`` whether the orbit is
clear of that face, for stability kinds whether every multiplier is inside the unit circle.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from ..errors import DomainError, SolverError
from ..model import DESIGN_FIELDS, MODEL_FIELDS, Design, Model
from ..orbits.pm10 import M_MAX_LIMIT
from . import conditions as C
from .params import Along, along, check_range

GRID_LINEAR = 64
#: Geometric grid: GRID_PER_DECADE points per decade of the range, at least GRID_GEOMETRIC.
GRID_GEOMETRIC = 48
GRID_PER_DECADE = 32
HIDDEN_ITERATIONS = 8
#: Relative bracket width at which a root is accepted.
XTOL_REL = 1e-12
M_MAX_EVENTS = 20


class BudgetExceeded(SolverError):
    """The P(1,1,1) search passed its wall-clock budget; no partial result is returned."""

    def __init__(self, seconds: float):
        self.seconds = seconds
        super().__init__(f"P(1,1,1) events need more than the {seconds:g} s compute budget")


@dataclass(frozen=True)
class Event:
    """One event along a parameter (api.md keys, plus the state above it).

    Attributes
    ----------
    orbit : "PLC", "P(m,1,0)" or "P(1,1,1)"
    m : period [revolutions] (None for PLC)
    phase : "in" or "out" (P(m,1,0)), else None
    index : P(1,1,1) orbit index (by sigma_A among the orbits existing beside the event), else None
    kind : "plc", "existence", "admissibility", "period_doubling", "fold" or "torus"
    value : parameter value, in the parameter's own unit
    becomes : the state just above the value (module docstring)
    face : "minus" or "plus" for admissibility events, else None
    admissible : the orbit is admissible just above the value (None for PLC or where it is gone)
    stable : every multiplier of the orbit inside the unit circle just above (None as above)
    sigma_a, u_a : P(1,1,1) only: its impact phase at +beta and the time to the -beta impact
        [revolutions] at the event (at a fold, where the two orbits meet)
    """

    orbit: str
    m: int | None
    phase: str | None
    index: int | None
    kind: str
    value: float
    becomes: str
    face: str | None = None
    admissible: bool | None = None
    stable: bool | None = None
    sigma_a: float | None = None
    u_a: float | None = None

    def as_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


# ------------------------------------------------------------------------------------------
# Evaluation of every P(m,1,0) and PLC condition at (line, value) pairs, in one call.

_STAB = ("period_doubling", "fold", "torus")
_FACES = ("minus_face", "plus_face")


@dataclass
class _Lines:
    alongs: list
    lo: np.ndarray
    hi: np.ndarray
    m_max: int
    eps_factor: list = field(default_factory=list)   # d epsilon / d value when only epsilon moves

    def fields(self, line, values) -> dict:
        """Model fields (1-d arrays) at (line, value) pairs: model keys move without re-validation
        (the range was checked), design keys through one reduction of all their designs."""
        line = np.asarray(line, int)
        values = np.asarray(values, float)
        parts = {f: np.empty(values.size) for f in MODEL_FIELDS}
        dsel = np.zeros(values.size, bool)
        dparts = {f: np.empty(values.size) for f in DESIGN_FIELDS}
        for li in np.unique(line):
            sel = line == li
            al = self.alongs[li]
            if al.parameter in MODEL_FIELDS:
                for f in MODEL_FIELDS:
                    parts[f][sel] = values[sel] if f == al.parameter else float(getattr(al.model, f))
                continue
            if al.parameter not in DESIGN_FIELDS or al.design is None:
                raise DomainError("parameter", al.parameter, "unknown parameter")
            moved = getattr(al, "design_fields", None)
            if moved is not None:  # a pump moved along its own path (solver.envelope: speed with a drag law)
                dsel |= sel
                for f, v in moved(values[sel]).items():
                    dparts[f][sel] = v
                continue
            dsel |= sel
            for f in DESIGN_FIELDS:
                dparts[f][sel] = values[sel] if f == al.parameter else float(getattr(al.design, f))
        if dsel.any():
            mm = Design(**{f: dparts[f][dsel] for f in DESIGN_FIELDS}).to_model().broadcast()
            for f in MODEL_FIELDS:
                parts[f][dsel] = np.ravel(getattr(mm, f))
        return parts

    def models(self, line, values) -> Model:
        return C._unchecked(self.fields(line, values))


def _columns(m_max):
    """Column descriptors of the condition matrix: (kind, m, phase, name)."""
    cols = [("plc", None, None, "plc")]
    cols += [("existence", m, None, "existence") for m in range(1, m_max + 1)]
    for name in _FACES + _STAB:
        for m in range(1, m_max + 1):
            for k, ph in enumerate(("in", "out")):
                kind = "admissibility" if name in _FACES else name
                cols.append((kind, m, ph, name))
    return cols


def _matrix(lines: _Lines, line, values, multipliers=True, cols=None):
    """Condition matrix (n, K) in :func:`_columns` order, and the PM10Conditions. With ``cols``
    (one column per value), only the multipliers that column needs are computed."""
    f = lines.fields(line, values)
    n = np.size(values)
    mask = None
    if cols is not None and multipliers:
        allc = _columns(lines.m_max)
        mask = np.zeros((n, lines.m_max, 2), bool)
        for i, c in enumerate(np.asarray(cols)):
            kind, m, ph, _ = allc[c]
            if m is not None and ph is not None:
                mask[i, m - 1, 0 if ph == "in" else 1] = True
    pc = C.pm10_conditions_flat(f, lines.m_max, multipliers=multipliers, orbit_mask=mask)
    blocks = [C.plc(C._unchecked(f)).reshape(n, 1), pc.existence.reshape(n, -1)]
    for name in _FACES + _STAB:
        blocks.append(getattr(pc, name).reshape(n, -1))
    return np.concatenate(blocks, axis=1), pc


def _cheap(lines: _Lines, line, values):
    """PLC and existence columns only (no orbit solve)."""
    mods = lines.models(line, values)
    n = np.size(values)
    return np.concatenate([C.plc(mods).reshape(n, 1), C.pm10_existence(mods, lines.m_max).reshape(n, -1)],
                          axis=1)


# ------------------------------------------------------------------------------------------
# Bracketing and root finding, vectorised over brackets.

def _solve_brackets(fun, a, b, fa, fb):
    """Roots of fun(x, idx) (values of bracket idx at x) in [a, b] with fa fb < 0, vectorised.

    ITP (interpolate, truncate, project; Oliveira and Takahashi, ACM TOMS 47, 2021): never more
    evaluations than bisection plus one, superlinear on smooth functions. Stopped once the bracket
    is narrower than 2 XTOL_REL |root|. Returns (root, a, b, fa, fb) with the final bracket,
    oriented so that a < b.
    """
    a, b, fa, fb = (np.array(x, float) for x in (a, b, fa, fb))
    swap = a > b
    a[swap], b[swap], fa[swap], fb[swap] = b[swap], a[swap], fb[swap], fa[swap]
    sgn = np.where(fa < 0, 1.0, -1.0)          # sgn * f goes from - at a to + at b
    ga, gb = sgn * fa, sgn * fb
    eps = 0.5 * XTOL_REL * np.maximum(np.abs(a), np.abs(b)) + 1e-300
    w0 = b - a
    k1 = 0.1 / w0
    n_max = np.ceil(np.log2(np.maximum(w0 / (2 * eps), 1.0))) + 1
    j = 0
    act = np.nonzero(b - a > 2 * eps)[0]
    while act.size and j < 1100:
        aa, bb, gaa, gbb = a[act], b[act], ga[act], gb[act]
        half = 0.5 * (aa + bb)
        r = eps[act] * 2.0 ** (n_max[act] - j) - 0.5 * (bb - aa)
        # truncation at least eps, so that the far end of the bracket closes in once the
        # interpolation has found the root (k1 (b - a)^2 alone underflows below it)
        dl = np.maximum(k1[act] * (bb - aa) ** 2, eps[act])
        with np.errstate(divide="ignore", invalid="ignore"):
            xf = (bb * gaa - aa * gbb) / (gaa - gbb)
        xf = np.where(np.isfinite(xf), xf, half)
        sg = np.sign(half - xf)
        xt = np.where(dl <= np.abs(half - xf), xf + sg * dl, half)
        x = np.where(np.abs(xt - half) <= r, xt, half - sg * r)
        x = np.clip(x, aa, bb)
        gx = sgn[act] * fun(x, act)
        pos, neg = gx > 0, gx < 0
        b[act] = np.where(pos, x, bb)
        gb[act] = np.where(pos, gx, gbb)
        a[act] = np.where(neg, x, aa)
        ga[act] = np.where(neg, gx, gaa)
        zero = gx == 0
        a[act[zero]] = b[act[zero]] = x[zero]
        j += 1
        act = act[(b[act] - a[act]) > 2 * eps[act]]
    with np.errstate(divide="ignore", invalid="ignore"):
        root = (b * ga - a * gb) / (ga - gb)
    root = np.where(np.isfinite(root) & (root >= a) & (root <= b), root, 0.5 * (a + b))
    return root, a, b, sgn * ga, sgn * gb


def _sign_brackets(vals, G):
    """Cells (i, col) of sorted values where column col of G changes sign (both ends finite)."""
    s = np.sign(G)
    ok = np.isfinite(G[:-1]) & np.isfinite(G[1:])
    ch = ok & (s[:-1] * s[1:] < 0)
    i, col = np.nonzero(ch)
    return i, col


def _vertex(x, f):
    """Vertex (abscissa, value) of the parabola through three points per row."""
    x0, x1, x2 = x[:, 0], x[:, 1], x[:, 2]
    f0, f1, f2 = f[:, 0], f[:, 1], f[:, 2]
    d01, d12 = (f1 - f0) / (x1 - x0), (f2 - f1) / (x2 - x1)
    a2 = (d12 - d01) / (x2 - x0)
    with np.errstate(divide="ignore", invalid="ignore"):
        xv = 0.5 * (x0 + x1) - d01 / (2 * a2)
        fv = f1 + d01 * (xv - x1) + a2 * (xv - x0) * (xv - x1)
    return xv, fv


def _hidden_pairs(vals, G, fun_line):
    """Brackets of root pairs hidden inside a cell (module docstring): returns list of
    (col, a, b, fa, fb).

    A node where |F| dips below both neighbours (same sign) is a candidate when the parabola
    through the three samples reaches zero or comes within a quarter of the node's |F| of it
    (a smooth F whose minimum is well clear of zero is left alone). Each candidate is followed
    by successive parabolic interpolation until F changes sign (a split) or the interpolated
    minimum is clearly away from zero.
    """
    out = []
    if len(vals) < 3:
        return out
    g0, g1, g2 = G[:-2], G[1:-1], G[2:]
    fin = np.isfinite(g0) & np.isfinite(g1) & np.isfinite(g2)
    same = fin & (np.sign(g0) == np.sign(g1)) & (np.sign(g1) == np.sign(g2)) & (g1 != 0)
    dip = same & (np.abs(g1) < np.abs(g0)) & (np.abs(g1) < np.abs(g2))
    k, col = np.nonzero(dip)
    if k.size == 0:
        return out
    x = np.stack([vals[k], vals[k + 1], vals[k + 2]], axis=1)
    f = np.stack([g0[k, col], g1[k, col], g2[k, col]], axis=1)
    sgn = np.sign(f[:, 1])
    xv, fv = _vertex(x, f)
    live = np.isfinite(fv) & ((np.sign(fv) != sgn) | (np.abs(fv) < 0.25 * np.abs(f[:, 1])))
    found = np.zeros(k.size, bool)
    xs, fs = np.full(k.size, np.nan), np.full(k.size, np.nan)
    for _ in range(HIDDEN_ITERATIONS):
        if not live.any():
            break
        xv, _ = _vertex(x, f)
        bad = ~np.isfinite(xv) | (xv <= x[:, 0]) | (xv >= x[:, 2]) | (xv == x[:, 1])
        mid = np.where(x[:, 2] - x[:, 1] > x[:, 1] - x[:, 0], 0.5 * (x[:, 1] + x[:, 2]),
                       0.5 * (x[:, 0] + x[:, 1]))
        xv = np.where(bad, mid, xv)
        li = np.nonzero(live)[0]
        fx = fun_line(xv[li], col[li])
        flip = np.isfinite(fx) & (np.sign(fx) != sgn[li])
        xs[li[flip]], fs[li[flip]] = xv[li[flip]], fx[flip]
        found[li[flip]] = True
        live[li[flip]] = False
        live[li[~np.isfinite(fx)]] = False
        # keep the three points around the smallest |F| among the four
        up = li[~flip & np.isfinite(fx)]
        fx_up = fx[~flip & np.isfinite(fx)]
        if up.size:
            X = np.concatenate([x[up], xv[up, None]], axis=1)
            F = np.concatenate([f[up], fx_up[:, None]], axis=1)
            o = np.argsort(X, axis=1)
            X, F = np.take_along_axis(X, o, 1), np.take_along_axis(F, o, 1)
            c = np.clip(np.argmin(np.abs(F), axis=1), 1, 2)
            rows = np.arange(up.size)[:, None]
            sel = c[:, None] + np.array([-1, 0, 1])[None, :]
            x[up], f[up] = X[rows, sel], F[rows, sel]
            _, fvp = _vertex(x[up], f[up])
            clear = np.isfinite(fvp) & (np.sign(fvp) == sgn[up]) & (
                np.abs(fvp) >= 0.5 * np.min(np.abs(f[up]), axis=1))
            live[up[clear]] = False
    for j in np.nonzero(found)[0]:
        out.append((int(col[j]), float(x[j, 0]), float(xs[j]), float(f[j, 0]), float(fs[j])))
        out.append((int(col[j]), float(xs[j]), float(x[j, 2]), float(fs[j]), float(f[j, 2])))
    return out


# ------------------------------------------------------------------------------------------

def _grid(lo, hi, extra=()):
    g = [np.linspace(lo, hi, GRID_LINEAR)]
    glo = lo if lo > 0 else hi * 1e-9
    if hi > 0 and glo < hi and hi / glo > 1.5:
        n = max(GRID_GEOMETRIC, int(np.ceil(GRID_PER_DECADE * np.log10(hi / glo))))
        g.append(np.geomspace(glo, hi, n))
    pts = np.concatenate(g + [np.asarray(list(extra), float)])
    pts = pts[(pts >= lo) & (pts <= hi)]
    return np.unique(pts)


def _eps_only_factor(al: Along):
    """d epsilon / d value when the parameter moves epsilon alone, linearly; else None."""
    if al.parameter == "epsilon":
        return 1.0
    if al.parameter == "eccentricity":
        return 1.0 / float(al.design.pitch_radius)
    return None


def lines_events(specs, m_max: int = 4, p111: bool = False,
                 wall_seconds: float | None = None) -> list[list[Event]]:
    """Events along many (pump, parameter, lo, hi) lines at once (one vectorised pass).

    ``specs``: iterable of (pump, parameter, lo, hi) or (Along, lo, hi). Returns one sorted event
    list per line. ``p111`` adds the P(1,1,1) events (slower; :mod:`.p111_events`), within
    ``wall_seconds`` (None: unbounded) or :class:`BudgetExceeded`.
    """
    deadline = None if wall_seconds is None else time.monotonic() + wall_seconds
    if not (isinstance(m_max, (int, np.integer)) and 1 <= m_max <= min(M_MAX_EVENTS, M_MAX_LIMIT)):
        raise DomainError("m_max", m_max, f"must be an integer in [1, {M_MAX_EVENTS}]")
    alongs, los, his = [], [], []
    for spec in specs:
        if isinstance(spec[0], Along):
            al, lo, hi = spec
        else:
            pump, parameter, lo, hi = spec
            al = along(pump, parameter)
        check_range(al.parameter, float(lo), float(hi))
        alongs.append(al)
        los.append(float(lo))
        his.append(float(hi))
    L = _Lines(alongs, np.array(los), np.array(his), int(m_max))
    L.eps_factor = [_eps_only_factor(a) for a in alongs]
    cols = _columns(m_max)
    ncol = len(cols)
    n_cheap = 1 + m_max
    results = []
    # --- pass 1: PLC and existence (cheap columns), explicit where possible
    raw = [[] for _ in alongs]    # (col, value, upper-side sign) per line
    cheap_br = []
    node_extra = [[] for _ in alongs]
    for li, al in enumerate(alongs):
        lo, hi = L.lo[li], L.hi[li]
        fac = L.eps_factor[li]
        if fac is not None:
            base = al.models(0.5 * (lo + hi))
            ec = float(np.asarray(C.epsilon_crit(base))) / fac
            if lo < ec < hi:
                raw[li].append((0, ec, -1.0))
            folds = np.asarray(C.pm10_fold_epsilon(base, m_max)).ravel() / fac
            for j, v in enumerate(folds):
                if lo < v < hi:
                    raw[li].append((1 + j, float(v), 1.0))
            continue
        vals = _grid(lo, hi)
        G = _cheap(L, np.full(vals.size, li), vals)
        i, col = _sign_brackets(vals, G)
        br = [(int(c), vals[k], vals[k + 1], G[k, c], G[k + 1, c]) for k, c in zip(i, col)]
        br += _hidden_pairs(vals, G, lambda x, c, li=li: _cheap(L, np.full(np.size(x), li), x)[
            np.arange(np.size(x)), c])
        cheap_br.extend((li,) + b for b in br)
    if cheap_br:
        bl = np.array([b[0] for b in cheap_br])
        bc = np.array([b[1] for b in cheap_br])

        def fun_cheap(x, idx):
            return _cheap(L, bl[idx], x)[np.arange(np.size(idx)), bc[idx]]

        root, _, _, _, fb = _solve_brackets(fun_cheap, *(np.array([b[k] for b in cheap_br])
                                                        for k in (2, 3, 4, 5)))
        for j in range(root.size):
            raw[bl[j]].append((int(bc[j]), float(root[j]), float(np.sign(fb[j]))))
    # --- pass 2: face and multiplier conditions on grids with the folds as nodes
    all_line, all_val = [], []
    fold_zone = [[] for _ in alongs]   # (m, lo, hi): the cells closing in on an existence fold
    for li in range(len(alongs)):
        lo, hi = L.lo[li], L.hi[li]
        folds = [v for c, v, _ in raw[li] if 1 <= c <= m_max]
        extra = list(folds)
        base = _grid(lo, hi)
        for v in folds:
            for s in (1 + 1e-12, 1 - 1e-12):
                extra.append(v * s)
            # close in on the fold from both neighbouring nodes
            below, above = base[base < v], base[base > v]
            c_m = [c for c, vv, _ in raw[li] if vv == v and 1 <= c <= m_max]
            fold_zone[li].append((c_m[0], below[-1] if below.size else v, above[0] if above.size else v))
            for nb in ((below[-1],) if below.size else ()) + ((above[0],) if above.size else ()):
                extra.extend(v + (nb - v) * 2.0 ** -np.arange(1, 11))
        vals = _grid(lo, hi, extra)
        all_line.append(np.full(vals.size, li))
        all_val.append(vals)
    lines_idx = np.concatenate(all_line)
    vals_all = np.concatenate(all_val)
    G_all, pc_all = _matrix(L, lines_idx, vals_all)
    # a complex multiplier at a node, per orbit (a torus needs a complex pair on the circle)
    cplx_all = np.any(np.abs(pc_all.multipliers.imag) > 1e-12, axis=-1)
    brackets = []   # (line, col, a, b, fa, fb)
    for li in range(len(alongs)):
        sel = lines_idx == li
        vals, G = vals_all[sel], G_all[sel][:, n_cheap:]
        cplx = cplx_all[sel]
        i, col = _sign_brackets(vals, G)
        for k, c in zip(i, col):
            kind, m, ph, _ = cols[int(c) + n_cheap]
            # prod(1 - l_i l_j) also changes sign where a real pair's product passes 1 (a
            # neutral saddle, next to every existence fold): not a torus unless a complex pair
            # is there at one end of the cell
            if kind == "torus" and not (cplx[k, m - 1, 0 if ph == "in" else 1]
                                        or cplx[k + 1, m - 1, 0 if ph == "in" else 1]):
                continue
            # a multiplier +1 of P(m,1,0) occurs only at its existence fold (module docstring):
            # the fold condition's approach to zero there is that fold, not a new event
            if kind == "fold" and any(zc == m and zlo <= vals[k] and vals[k + 1] <= zhi
                                      for zc, zlo, zhi in fold_zone[li]):
                continue
            brackets.append((li, int(c) + n_cheap, vals[k], vals[k + 1], G[k, c], G[k + 1, c]))

        def fl(x, c, li=li):
            Gx, _ = _matrix(L, np.full(np.size(x), li), x, cols=np.asarray(c) + n_cheap)
            return Gx[np.arange(np.size(x)), np.asarray(c) + n_cheap]
        for c, a, b, fa, fb in _hidden_pairs(vals, G, fl):
            brackets.append((li, c + n_cheap, a, b, fa, fb))
    if brackets:
        bl = np.array([b[0] for b in brackets])
        bc = np.array([b[1] for b in brackets])
        need_mult = np.array([cols[c][0] in _STAB for c in bc])

        def fun(x, idx):
            out = np.empty(np.size(idx))
            for mult in (False, True):
                s = need_mult[idx] == mult
                if s.any():
                    Gx, _ = _matrix(L, bl[idx][s], x[s], multipliers=mult, cols=bc[idx][s])
                    out[s] = Gx[np.arange(s.sum()), bc[idx][s]]
            return out

        root, a, b, fa, fb = _solve_brackets(fun, [x[2] for x in brackets], [x[3] for x in brackets],
                                             [x[4] for x in brackets], [x[5] for x in brackets])
        upper = np.sign(fb)   # the bracket is oriented a < b
        # torus: keep only a complex pair on the unit circle
        keep = np.ones(root.size, bool)
        tor = np.array([cols[c][0] == "torus" for c in bc])
        if tor.any():
            _, pc = _matrix(L, bl[tor], root[tor])
            cidx = bc[tor]
            for j, (ti, c) in enumerate(zip(np.nonzero(tor)[0], cidx)):
                kind, m, ph, _ = cols[c]
                lam = pc.multipliers[j, m - 1, 0 if ph == "in" else 1]
                cplx = np.abs(lam.imag) > 1e-9
                keep[ti] = bool(np.any(cplx & (np.abs(np.abs(lam) - 1) < 1e-6)))
        for j in np.nonzero(keep)[0]:
            raw[bl[j]].append((int(bc[j]), float(root[j]), float(upper[j])))
    # --- state above each event: flags at the midpoints between consecutive events
    for li, al in enumerate(alongs):
        ev = sorted(raw[li], key=lambda t: t[1])
        vs = np.array([e[1] for e in ev] + [L.hi[li]])
        mids = 0.5 * (vs[:-1] + vs[1:]) if len(ev) else np.zeros(0)
        mids = np.where(mids > vs[:-1], mids, vs[:-1])
        out = []
        if len(ev):
            _, pc = _matrix(L, np.full(mids.size, li), mids)
            plc_up = C.plc(L.models(np.full(mids.size, li), mids)) > 0
        for j, (c, v, up) in enumerate(ev):
            kind, m, ph, name = cols[c]
            if kind == "plc":
                out.append(Event("PLC", None, None, None, "plc", v,
                                 "silent" if bool(plc_up[j]) else "rattle"))
                continue
            phases = (ph,) if ph else ("in", "out")
            for p in phases:
                k = 0 if p == "in" else 1
                ex = bool(pc.exists[j, m - 1, k])
                adm = bool(pc.admissible[j, m - 1, k]) if ex else None
                st = bool(pc.stable[j, m - 1, k]) if ex else None
                if kind == "existence":
                    becomes = "exists" if ex else "gone"
                    face = None
                elif kind == "admissibility":
                    face = "minus" if name == "minus_face" else "plus"
                    becomes = "admissible" if up > 0 else "inadmissible"
                else:
                    face = None
                    becomes = "stable" if st else "unstable"
                out.append(Event("P(m,1,0)", m, p, None, kind, v, becomes, face, adm, st))
        if p111:
            from .p111_events import p111_line_events
            out.extend(p111_line_events(al, L.lo[li], L.hi[li], deadline=deadline,
                                        wall_seconds=wall_seconds))
        out.sort(key=lambda e: (e.value, e.orbit, e.m or 0, e.phase or "", e.kind))
        results.append(out)
    return results


def one_parameter_events(pump, parameter: str, lo: float, hi: float, m_max: int = 4,
                         p111: bool = True, wall_seconds: float | None = None) -> list[Event]:
    """Every event along ``parameter`` in [lo, hi] for ``pump`` (module docstring), sorted.

    ``wall_seconds`` bounds the P(1,1,1) search (:class:`BudgetExceeded` beyond it).
    """
    return lines_events([(pump, parameter, lo, hi)], m_max=m_max, p111=p111,
                        wall_seconds=wall_seconds)[0]
