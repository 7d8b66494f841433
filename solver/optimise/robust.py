"""Speed-robust mass redistribution: silent at every speed of a range, for a production spread.

The problem (a semi-infinite program). A pump runs at any speed N in [N_lo, N_hi] [rpm], each
shaft's drag following the envelope's law c_i(N) = c_i (N / N_d)^p (``solver.envelope``). With
x = (dI_X / I_X0, dI_Y / I_Y0) the relative inertia changes of :mod:`.mass`, let
L(x, N) = log epsilon_crit(x, N) (the exact closed form of ``solver.plc`` at speed N, the same
CasADi expression as :mod:`.mass`). The objectives are

* ``max_worst_case_margin``: maximise min_N epsilon_crit(x, N) / epsilon_max, epsilon_max the top of
  ``epsilon_range`` when given (the margin falls with epsilon, so the band's worst end is its top),
  else the design's epsilon: max t s.t. L(x, N) - log epsilon_max >= log t for every N;
* ``min_modification``: least |dI_X| + |dI_Y| s.t. L(x, N) >= log(target_margin epsilon) for every N;
* ``max_probability_silent``: maximise P(silent at every speed) = P(e < e_crit_worst(x)) for an
  eccentricity e [m] drawn from a distribution with CDF F, e_crit_worst(x) = r min_N
  epsilon_crit(x, N). With one distributed quantity this is F(e_crit_worst(x)), and F is
  non-decreasing, so every maximiser of the worst eccentricity_crit maximises the probability:
  the problem is solved as the worst-case one and F is evaluated at its answer (where F is flat,
  e.g. a uniform law whose top lies below e_crit_worst, other maximisers tie with it);
* the chance constraint P(silent at every speed) >= p, usable with each objective, is by the same
  monotonicity the semi-infinite constraint r epsilon_crit(x, N) >= F^-1(p) for every N.

Exchange method. Every objective is an epigraph (max t) or a threshold over infinitely many N;
CasADi/IPOPT solves it on a finite speed set {N_j} (one constraint row per speed, up to
MAX_SPEEDS rows, built once per structure with the speeds as parameters ``p`` and unused rows
left unbounded). Starting from the range ends and the design's own worst speed, each round
solves the finite NLP, then finds the exact worst speed N_w of its answer with
``solver.envelope.worst_point`` (a proven global minimum over the range). If the answer's
constraint already holds at N_w to EXCHANGE_RTOL, the worst speed is on the set and the finite
answer is the semi-infinite one; otherwise N_w joins the set and the NLP is re-solved from the
last answer. The final design is verified by the exact envelope (its worst speed and margin are
what the response reports, never the finite set's). The finite problem relaxes the
semi-infinite one, so its optimum bounds the true optimum from above (max) or below (min); at
termination the answer is feasible for the semi-infinite problem to EXCHANGE_RTOL, so it is
optimal to that tolerance (for the non-convex problem: the best of the starts, as in :mod:`.mass`).
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..errors import DomainError
from ..model import Design
from . import mass as _m

#: speed rows of the finite NLP (the exchange set can grow to this)
MAX_SPEEDS = 24
#: NLP sizes built (fixed speed rows): the smallest that holds the set is used
ROW_SIZES = (4, 12, MAX_SPEEDS)
#: relative tolerance of "the worst speed is on the set" (on epsilon_crit)
EXCHANGE_RTOL = 1e-9
#: moving (local-reduction) speed variables of the finite NLP, and their bracket [ln N]
MAX_MOVING = 1
#: the dip variable's range [dip widths], and how near the resonance a worst speed is a dip
DIP_RANGE = 20.0
#: exchange rounds before giving up (status not_converged)
MAX_ROUNDS = 20

_KIND_MAX, _KIND_MIN = "max", "min"
#: IPOPT settings beyond mass.py's
_IPOPT_EXTRA = {"ipopt.tol": 1e-9, "ipopt.max_iter": 300}


# ---------------------------------------------------------------------------------------------
# Eccentricity distributions (one distributed quantity: the envelope's closed-form CDF)


def as_distribution(d):
    """The envelope's :class:`solver.envelope.production.Distribution` of the eccentricity [m]
    (rayleigh ``scale``, normal truncated at 0 ``mean``/``sd``, uniform ``lo``/``hi``), from a dict;
    errors name ``eccentricity_distribution.<parameter>``."""
    from ..envelope.production import Distribution
    if d is None or isinstance(d, Distribution):
        return d
    unknown = set(d) - set(Distribution.__dataclass_fields__)
    if unknown:
        k = sorted(unknown)[0]
        raise DomainError(f"eccentricity_distribution.{k}", d[k], "is not a known parameter")
    try:
        return Distribution(**d)
    except DomainError as exc:
        raise DomainError(f"eccentricity_distribution.{exc.quantity}", exc.value, exc.rule) from exc


def _quantile(dist, q: float) -> float:
    """F^-1(q) [m] of the eccentricity distribution."""
    return float(dist.ppf(q))


# ---------------------------------------------------------------------------------------------
# The exact worst speed of a design (solver.envelope)


def worst_over_speed(design: Design, lo: float, hi: float, exponent: float):
    """(speed_rpm, eccentricity_crit [m]) of the exact global minimum over [lo, hi]."""
    if lo == hi:
        from ..envelope import eccentricity_crit_at
        return lo, float(np.ravel(eccentricity_crit_at(design, lo, exponent))[0])
    from ..envelope import worst_point
    w = worst_point(design, lo, hi, exponent)
    return float(w.speed_rpm[0]), float(w.eccentricity_crit[0])


def check_speed_range(speed_rpm_range, field="speed_rpm_range"):
    from ..envelope import check_speed_range as check
    if len(speed_rpm_range) != 2:
        raise DomainError(field, list(speed_rpm_range), "must be [lo, hi] [rpm]")
    lo, hi = (float(v) for v in speed_rpm_range)
    check(lo, hi, field)
    return lo, hi


def check_exponent(p, field="drag_law.exponent") -> float:
    from ..envelope import check_exponent as check
    p = float(p)
    if not math.isfinite(p):
        raise DomainError(field, p, "must be a finite number")
    check(p, field)
    return p


# ---------------------------------------------------------------------------------------------
# The finite NLP over a speed set, built once per structure

# parameters: design values, then per fixed speed row (period T_j [s], drag scale
# (N_j / N_d)^p), then per moving speed (the bracket is in the variable bounds)
_P_HEAD = ("inertia_x", "inertia_y", "damping_x", "damping_y", "k_r2", "log_ref", "inertia_ref",
           "period_d", "exponent", "s_lo", "s_hi")
_NH = len(_P_HEAD)


class _Built:
    """IPOPT on the finite problem: max t (kind "max") or min modification (kind "min").

    Fixed rows: L(x, N_j) >= t (or >= threshold) at MAX_SPEEDS parameter speeds. Moving rows
    (local reduction of the mesh-resonance dip, which a fixed set only blocks point by point as
    it moves with the design): the dip's speed is a variable a, in dip widths from the resonance
    s_res(x) (:func:`_dip`), held at the dip's minimum by dL/da = 0 (the dip is one well over
    |a| <= DIP_RANGE, so its stationary point is its minimum), with L(x, s) >= t there."""

    def __init__(self, kind: str, scale_damping: bool, total_row: bool, nrows: int):
        self.lock = threading.Lock()
        self.nrows = nrows
        p = ca.SX.sym("p", _NH + 2 * nrows)
        pv = {n: p[i] for i, n in enumerate(_P_HEAD)}
        ncore = 4 if kind == _KIND_MIN else 3
        z = ca.SX.sym("z", ncore + MAX_MOVING)
        if kind == _KIND_MIN:                         # a_X, a_Y, b_X, b_Y >= 0; x = a - b
            xx, xy = z[0] - z[2], z[1] - z[3]
            f = (pv["inertia_x"] * (z[0] + z[2]) + pv["inertia_y"] * (z[1] + z[3])) \
                / pv["inertia_ref"]
        else:                                         # x_X, x_Y, tau = log worst eps_crit - ref
            xx, xy = z[0], z[1]
            f = -z[2]
        ix, iy, cx, cy = _m._modified(pv["inertia_x"], pv["inertia_y"], pv["damping_x"],
                                      pv["damping_y"], xx, xy, scale_damping)

        def ell(tp, ds):   # derived: mass.py's exact log epsilon_crit at speed 60/tp
            return _m._log_epsilon_crit(ix, iy, cx * ds, cy * ds, pv["k_r2"] * tp**2, tp, ca) \
                - pv["log_ref"]

        rows = []
        if total_row:
            rows.append((pv["inertia_x"] * xx + pv["inertia_y"] * xy) / pv["inertia_ref"])
        for j in range(nrows):
            lj = ell(p[_NH + 2 * j], p[_NH + 2 * j + 1])
            rows.append(lj - z[2] if kind == _KIND_MAX else lj)
        w2 = (2.0 * math.pi) ** 2
        sres, wid = _dip(ix, iy, cx, cy, pv["k_r2"], pv["period_d"], pv["exponent"], ca)
        for k in range(MAX_MOVING):
            # the dip's speed, in dip widths, clamped to the range: a dip the design moves out
            # of the range leaves the range end as its worst speed there (the end rows), and
            # the clamped stationarity row is then 0 identically
            sk = ca.fmin(ca.fmax(sres + wid * z[ncore + k], pv["s_lo"]), pv["s_hi"])
            lk = ell(pv["period_d"] * ca.exp(-sk), ca.exp(pv["exponent"] * sk))
            rows.append(ca.gradient(lk, z[ncore + k]))   # stationarity across the dip
            rows.append(lk - z[2] if kind == _KIND_MAX else lk)
        del w2
        self.nz, self.ncore, self.total_row = z.numel(), ncore, total_row
        self.solver = ca.nlpsol(f"robust_{kind}_{nrows}", "ipopt",
                                {"x": z, "p": p, "f": f, "g": ca.vertcat(*rows)},
                                {**_m._IPOPT_OPTIONS, **_IPOPT_EXTRA})

    def solve(self, **kw):
        with self.lock:     # one IPOPT object called from two threads at once crashes
            out = self.solver(**kw)
            st = self.solver.stats()
        return ({k: np.asarray(v, float).ravel() for k, v in out.items()},
                {"return_status": st.get("return_status", "unknown"),
                 "success": bool(st.get("success", False)),
                 "iter_count": int(st.get("iter_count", -1))})


def _dip(ix, iy, cx, cy, k_r2, period_d, exponent, lib):
    """Log speed s_res = ln(N_res / N_d) of the mesh resonance A = 0 (kappa(N) = kappa_d e^-2s,
    2 kappa = w^2 (1 - eta^2), the D term of A dropped: it moves s_res by O(delta^2)) and the dip's
    width in s, delta(N_res) / (2 pi) (derived from S = w^2 A^2 + 4 D C^2 of
    solver.envelope.core: the A^2 term rises over |A| ~ 2 delta |C| / w, dA/ds = -4 kappa)."""
    ibar = 0.5 * (ix + iy)
    kap_d = k_r2 * period_d**2 / ibar
    ome2 = 4.0 * ix * iy / (ix + iy) ** 2
    sres = 0.5 * lib.log(2.0 * kap_d / ((2.0 * math.pi) ** 2 * ome2))
    delta_d = 0.5 * (cx + cy) * period_d / ibar
    return sres, delta_d * lib.exp((exponent - 1.0) * sres) / (2.0 * math.pi)


_SOLVERS: dict = {}
_SOLVERS_LOCK = threading.Lock()


def _solver_for(kind, scale_damping, total_row, nspeeds) -> _Built:
    nrows = next(n for n in ROW_SIZES if n >= nspeeds)
    key = (kind, bool(scale_damping), bool(total_row), nrows)
    with _SOLVERS_LOCK:
        if key not in _SOLVERS:
            _SOLVERS[key] = _Built(*key)
        return _SOLVERS[key]


# ---------------------------------------------------------------------------------------------
# One problem


class _Problem:
    def __init__(self, design, cons, kind, lo, hi, p, eps_top, thr_log, scale_damping):
        self.design, self.cons, self.kind = design, cons, kind
        self.lo, self.hi, self.p = lo, hi, p
        self.scale_damping = scale_damping
        # box, linear row and guards exactly as in mass.py
        self.inst = _m._Instance(design, cons, "min_modification" if kind == _KIND_MIN
                                 else "max_epsilon_crit", 1.0, None, scale_damping)
        d = design
        self.n_d = float(d.speed_rpm)
        self.kr2 = float(d.mesh_stiffness) * float(d.pitch_radius) ** 2
        self.r = float(d.pitch_radius)
        self.eps_top = eps_top          # epsilon of the worst-case margin [rad] (None: none)
        self.thr_log = thr_log          # log epsilon_crit each speed must reach (None: none)
        self.total_row = self.inst.s_lo is not None or self.inst.s_hi is not None
        self.ncore = 4 if kind == _KIND_MIN else 3
        self._cache: dict = {}
        self.worst0 = self.worsts([(0.0, 0.0)])[0]
        self.log_ref = math.log(self.worst0[1] / self.r)

    # numpy evaluation of L(x, N) - log_ref on arrays (x broadcast against speeds)
    def logs(self, xx, xy, speeds):
        i = self.inst
        n = np.asarray(speeds, float)
        tp = 60.0 / n
        ds = (n / self.n_d) ** self.p
        ix, iy, cx, cy = _m._modified(i.ix0, i.iy0, i.cx0, i.cy0, np.asarray(xx)[..., None],
                                      np.asarray(xy)[..., None], self.scale_damping)
        with np.errstate(all="ignore"):
            return _m._log_epsilon_crit(ix, iy, cx * ds, cy * ds, self.kr2 * tp**2, tp, np) \
                - self.log_ref

    def design_at(self, xx, xy) -> Design:
        return self.inst.design_at(xx, xy)

    def worsts(self, xs):
        """Exact worst (speed [rpm], eccentricity_crit [m]) of the designs at each x, in one
        vectorised envelope call (cached: the verification reuses the last round's)."""
        todo = [x for x in dict.fromkeys(xs) if x not in self._cache]
        if todo:
            xx = np.array([x[0] for x in todo])
            xy = np.array([x[1] for x in todo])
            d = self.design_at(xx, xy)
            if self.lo == self.hi:
                from ..envelope import eccentricity_crit_at
                e = np.ravel(eccentricity_crit_at(d, self.lo, self.p))
                n = np.full(e.shape, self.lo)
            else:
                from ..envelope import worst_point
                w = worst_point(d, self.lo, self.hi, self.p)
                n, e = w.speed_rpm, w.eccentricity_crit
            for x, ni, ei in zip(todo, np.ravel(n), np.ravel(e)):
                self._cache[x] = (float(ni), float(ei))
        return [self._cache[x] for x in xs]

    def params(self, speeds):
        i = self.inst
        nrows = next(n for n in ROW_SIZES if n >= len(speeds))
        p = np.zeros(_NH + 2 * nrows)
        p[:_NH] = (i.ix0, i.iy0, i.cx0, i.cy0, self.kr2, self.log_ref, i.iref,
                   60.0 / self.n_d, self.p, math.log(self.lo / self.n_d),
                   math.log(self.hi / self.n_d))
        for j in range(nrows):
            n = speeds[min(j, len(speeds) - 1)]
            p[_NH + 2 * j] = 60.0 / n
            p[_NH + 2 * j + 1] = (n / self.n_d) ** self.p
        return p

    def bounds(self, speeds, moving):
        """Variable and row bounds; ``moving`` are the bracket centres s_k = ln(N_k / N_d)."""
        i = self.inst
        if self.kind == _KIND_MIN:
            lbx, ubx = np.zeros(4), np.concatenate([i.x_hi, -i.x_lo])
            row_lb = self.thr_log - self.log_ref
        else:
            lo_tau = -np.inf if self.thr_log is None else self.thr_log - self.log_ref
            lbx = np.concatenate([i.x_lo, [lo_tau]])
            ubx = np.concatenate([i.x_hi, [np.inf]])
            row_lb = 0.0
        mlo, mhi = np.zeros(MAX_MOVING), np.zeros(MAX_MOVING)
        mlo[:len(moving)], mhi[:len(moving)] = -DIP_RANGE, DIP_RANGE
        lbx, ubx = np.concatenate([lbx, mlo]), np.concatenate([ubx, mhi])
        lbg, ubg = [], []
        if self.total_row:
            lbg.append(-np.inf if i.s_lo is None else i.s_lo[1] / i.iref)
            ubg.append(np.inf if i.s_hi is None else i.s_hi[1] / i.iref)
        for j in range(next(n for n in ROW_SIZES if n >= len(speeds))):
            lbg.append(row_lb if j < len(speeds) else -np.inf)
            ubg.append(np.inf)
        for k in range(MAX_MOVING):
            on = k < len(moving)
            lbg += [0.0 if on else -np.inf, row_lb if on else -np.inf]
            ubg += [0.0 if on else np.inf, np.inf]
        return lbx, ubx, np.array(lbg), np.array(ubg)

    def z0(self, xx, xy, speeds, moving=()):
        s = np.zeros(MAX_MOVING)
        s[:len(moving)] = moving
        if self.kind == _KIND_MIN:
            core = [max(xx, 0), max(xy, 0), max(-xx, 0), max(-xy, 0)]
        else:
            pts = list(speeds) + [self.dip_speed(xx, xy, a) for a in moving]
            core = [xx, xy, float(np.min(self.logs(xx, xy, pts)))]
        return np.concatenate([core, s])

    def grid_worst(self, gx, gy, speeds, n_log=64):
        """Approximate worst L over the range on arrays of x (for ranking starts only): the
        given speeds, a log grid of n_log speeds and each design's own resonance dip floor
        (its analytic speed, :func:`_dip`, clamped to the range)."""
        pts = np.unique(np.concatenate([np.asarray(speeds, float),
                                        np.geomspace(self.lo, self.hi, n_log)]))
        w = np.min(self.logs(gx, gy, pts), axis=-1)
        sres, _ = self.dip(gx, gy)
        n_res = np.clip(self.n_d * np.exp(sres), self.lo, self.hi)
        i = self.inst
        ix, iy, cx, cy = _m._modified(i.ix0, i.iy0, i.cx0, i.cy0, gx, gy, self.scale_damping)
        tp = 60.0 / n_res
        ds = (n_res / self.n_d) ** self.p
        with np.errstate(all="ignore"):
            at_dip = _m._log_epsilon_crit(ix, iy, cx * ds, cy * ds, self.kr2 * tp**2, tp, np) \
                - self.log_ref
        return np.minimum(w, np.where(np.isfinite(at_dip), at_dip, w))

    def dip(self, xx, xy):
        """(s_res, width) of :func:`_dip` for the design at x."""
        i = self.inst
        ix, iy, cx, cy = _m._modified(i.ix0, i.iy0, i.cx0, i.cy0, xx, xy, self.scale_damping)
        return _dip(ix, iy, cx, cy, self.kr2, 60.0 / self.n_d, self.p, np)

    def dip_speed(self, xx, xy, a):
        sres, wid = self.dip(xx, xy)
        return self.n_d * math.exp(sres + wid * a)

    def dip_offset(self, xx, xy, n):
        """The speed n [rpm] in dip widths from the resonance, or None if it is not in the dip."""
        sres, wid = self.dip(xx, xy)
        a = (math.log(n / self.n_d) - sres) / wid
        return a if abs(a) < 0.5 * DIP_RANGE else None

    def x_of(self, z):
        if self.kind == _KIND_MIN:
            return float(z[0] - z[2]), float(z[1] - z[3])
        return float(z[0]), float(z[1])

    def starts(self, speeds, n_starts, n_grid=17):
        """Best grid point of each distinct basin of the finite problem (as mass.py's starts)."""
        i = self.inst
        hi = np.minimum(i.x_hi, _m.GRID_ADDITION_CAP)
        equality = (i.s_lo is not None and i.s_hi is not None
                    and i.s_hi[1] - i.s_lo[1] <= 1e-12 * i.iref)
        if equality:
            s = i.s_lo[1]
            lo_x = max(i.x_lo[0], (s - i.iy0 * hi[1]) / i.ix0)
            hi_x = min(hi[0], (s - i.iy0 * i.x_lo[1]) / i.ix0)
            if lo_x > hi_x:
                return [(0.0, 0.0)]
            gx = np.linspace(lo_x, hi_x, 8 * n_grid + 1)
            gy = np.clip((s - i.ix0 * gx) / i.iy0, i.x_lo[1], hi[1])
        else:
            axes = [np.unique(np.concatenate([np.linspace(a, b, n_grid), [0.0] if a <= 0 <= b else []]))
                    for a, b in zip(i.x_lo, hi)]
            gx, gy = np.meshgrid(*axes, indexing="ij")
        worst = self.grid_worst(gx, gy, speeds)
        viol = i.violation(gx, gy) if not self.kind == _KIND_MIN else self._lin_violation(gx, gy)
        if self.kind == _KIND_MIN:
            viol = np.maximum(viol, self.thr_log - self.log_ref - worst)
            merit = (i.ix0 * np.abs(gx) + i.iy0 * np.abs(gy)) / i.iref
        else:
            if self.thr_log is not None:
                viol = np.maximum(viol, self.thr_log - self.log_ref - worst)
            merit = -worst
        viol = np.where(np.isfinite(merit), viol, np.inf)
        feasible = viol <= (1e-12 if equality else 0.0)
        score = np.where(feasible, merit, np.inf) if feasible.any() else viol
        minima, spread = _m._grid_minima(score)
        flat, fx, fy = score.ravel(), gx.ravel(), gy.ravel()
        picks, seen = [], []
        best = flat[minima[0]] if minima.size else 0.0
        for k in minima:
            # a further basin only if its grid value, less the largest change to a grid
            # neighbour (a bound on how much better its minimum can be), beats the best
            if len(picks) == n_starts or (picks and flat[k] - spread[k] >= best):
                break
            if any(abs(flat[k] - v) <= 1e-12 * max(1.0, abs(v)) for v in seen):
                continue
            seen.append(flat[k])
            picks.append((float(fx[k]), float(fy[k])))
        return picks or [(0.0, 0.0)]

    def _lin_violation(self, xx, xy):
        i = self.inst
        v = np.zeros(np.broadcast(xx, xy).shape)
        s = (i.ix0 * xx + i.iy0 * xy) / i.iref
        if i.s_lo is not None:
            v = np.maximum(v, i.s_lo[1] / i.iref - s)
        if i.s_hi is not None:
            v = np.maximum(v, s - i.s_hi[1] / i.iref)
        return v

    def run(self, z0, speeds, moving):
        lbx, ubx, lbg, ubg = self.bounds(speeds, moving)
        built = _solver_for(self.kind, self.scale_damping, self.total_row, len(speeds))
        try:
            return built.solve(x0=np.clip(z0, lbx, ubx), p=self.params(speeds), lbx=lbx,
                                    ubx=ubx, lbg=lbg, ubg=ubg)
        except RuntimeError as exc:
            return None, {"return_status": f"error: {exc}", "success": False, "iter_count": 0}


#: IPOPT statuses taken as converged. "Acceptable" (KKT to IPOPT's acceptable_tol 1e-6) occurs
#: at extreme resonance dips (eccentricity_crit ~ 1e-17 m, dip width ~ 1e-8 in ln N), where the
#: 1e-9 tolerance is below the problem's rounding; the answer is still verified by the exact
#: envelope before it is reported
_CONVERGED = ("Solve_Succeeded", "Solved_To_Acceptable_Level")


def _ok(out, st):
    return out is not None and st["success"] and st["return_status"] in _CONVERGED


def optimise_mass_robust(design: Design, constraints=None, objective="max_worst_case_margin", *,
                         speed_rpm_range=None, drag_law=None, target_margin=None,
                         epsilon_range=None, eccentricity_distribution=None,
                         min_probability_silent=None, scale_damping=False, n_starts=2):
    """Speed-robust (and chance-constrained) mass redistribution: see the module docstring.

    Parameters
    ----------
    design : Design
    constraints : MassConstraints or dict (rattle_m_max and kappa_avoid_band are not available
        here: a DomainError)
    objective : "max_worst_case_margin", "max_epsilon_crit" (the same problem over a speed range:
        the worst epsilon_crit), "min_modification" or "max_probability_silent"
    speed_rpm_range : [lo, hi] [rpm] in [1, 1e6], lo < hi; absent: the design speed alone
    drag_law : {"exponent": p} or p, p in [-3, 3] (default 0)
    target_margin : min_modification's margin [-] at every speed
    epsilon_range : [epsilon_min, epsilon_max] [rad]: worst-case margins over the band too
    eccentricity_distribution : dict or solver.envelope.production.Distribution
        (max_probability_silent and the
        chance constraint)
    min_probability_silent : p in (0, 1): the chance constraint P(silent at every speed) >= p

    Returns
    -------
    MassOptimisation, with ``speed_robust`` holding the worst speeds and exact worst
    eccentricity_crit [m] before and after, the final speed set and the exchange rounds.
    """
    t0 = time.perf_counter()
    if not isinstance(design, Design):
        design = Design(**design)
    cons = _m._as_constraints(constraints)
    if cons.rattle_m_max is not None:
        raise DomainError("constraints.rattle_m_max", cons.rattle_m_max,
                          "is not available with speed_rpm_range, eccentricity_distribution or "
                          "min_probability_silent")
    if cons.kappa_avoid_band is not None:
        raise DomainError("constraints.kappa_avoid_band", list(cons.kappa_avoid_band),
                          "is not available with speed_rpm_range, eccentricity_distribution or "
                          "min_probability_silent")
    if objective not in _m.OBJECTIVES:
        raise DomainError("objective", objective, f"must be one of {', '.join(_m.OBJECTIVES)}")
    if speed_rpm_range is None:
        lo = hi = float(design.speed_rpm)
    else:
        lo, hi = check_speed_range(speed_rpm_range)
    if isinstance(drag_law, dict):
        unknown = set(drag_law) - {"exponent"}
        if unknown:
            k = sorted(unknown)[0]
            raise DomainError(f"drag_law.{k}", drag_law[k], "is not a known key (exponent)")
        drag_law = drag_law.get("exponent", 0.0)
    p = check_exponent(0.0 if drag_law is None else drag_law)
    dist = as_distribution(eccentricity_distribution)
    if min_probability_silent is not None:
        q = float(min_probability_silent)
        if not (math.isfinite(q) and 0.0 < q < 1.0):
            raise DomainError("min_probability_silent", min_probability_silent,
                              "must lie in the open interval (0, 1)")
        if dist is None:
            raise DomainError("eccentricity_distribution", None,
                              "is required with min_probability_silent")
    if objective == "max_probability_silent" and dist is None:
        raise DomainError("eccentricity_distribution", None,
                          "is required for max_probability_silent")
    if objective == "min_modification":
        if target_margin is None:
            raise DomainError("target_margin", None, "is required for min_modification")
        if not (math.isfinite(target_margin) and target_margin > 0):
            raise DomainError("target_margin", target_margin, "must be a finite number > 0")
    if epsilon_range is not None:
        _m._check_objective("max_worst_case_margin", None, epsilon_range)
    r = float(design.pitch_radius)
    eps = float(design.eccentricity) / r
    eps_top = float(epsilon_range[1]) if epsilon_range is not None else (eps if eps > 0 else None)
    kind = _KIND_MIN if objective == "min_modification" else _KIND_MAX
    thr = []
    if objective == "min_modification" and eps > 0:
        thr.append(math.log(target_margin * eps))
    if min_probability_silent is not None:
        thr.append(math.log(_quantile(dist, float(min_probability_silent)) / r))
    thr_log = max(thr) if thr else None
    prob = _Problem(design, cons, kind, lo, hi, p, eps_top, thr_log, scale_damping)
    if kind == _KIND_MIN and thr_log is None:     # epsilon = 0: every design meets the target
        return _result(prob, objective, dist, epsilon_range, t0, "optimal", (0.0, 0.0), [lo],
                       0, 0, 0, "Solve_Succeeded", "", min_probability_silent)

    reason = _m._linear_infeasibility(prob.inst)
    if reason:
        return _result(prob, objective, dist, epsilon_range, t0, "infeasible", None, [lo], 0, 0,
                       0, "", reason, min_probability_silent)
    speeds = sorted({lo, hi})
    starts = prob.starts(speeds + [prob.worst0[0]], n_starts)
    start_worst = dict(zip(starts, prob.worsts(starts)))
    best, iters_total, rounds, runs = None, 0, 0, 0
    last_status = ""
    attempts = [(st_, True) for st_ in starts] + [(st_, False) for st_ in starts]
    for start, use_moving in attempts:
        if best is not None and not use_moving:
            break            # the fixed-set exchange is the fallback when local reduction fails
        sp, mv = list(speeds), []
        if use_moving:       # the start design's own worst speed, when it is the resonance dip
            n_s, _ = start_worst[start]
            a = prob.dip_offset(*start, n_s) if lo < n_s < hi else None
            mv = [] if a is None else [a]
        z = prob.z0(*start, sp, mv)
        for rounds_here in range(1, MAX_ROUNDS + 1):
            out, st = prob.run(z, sp, mv)
            runs += 1
            iters_total += max(st["iter_count"], 0)
            last_status = st["return_status"]
            if not _ok(out, st):
                break
            z = out["x"]
            xx, xy = prob.x_of(z)
            mv = [float(c) for c in z[prob.ncore:prob.ncore + len(mv)]]
            n_w, e_w = prob.worsts([(xx, xy)])[0]
            need = (z[2] + prob.log_ref) if kind == _KIND_MAX else thr_log
            done = math.log(e_w / r) >= need - EXCHANGE_RTOL
            if done or len(sp) >= MAX_SPEEDS:
                if done and (best is None or float(out["f"][0]) < best[0]):
                    best = (float(out["f"][0]), (xx, xy),
                            sp + [prob.dip_speed(xx, xy, a) for a in mv], st, rounds_here)
                break
            # exchange: the worst speed joins the set (the resonance dip as the moving speed)
            a = prob.dip_offset(xx, xy, n_w) if (use_moving and lo < n_w < hi) else None
            if a is not None and mv:
                mv[0] = a
            elif a is not None:
                mv.append(a)
            else:
                sp = sorted(set(sp) | {n_w})
            z = np.concatenate([z[:prob.ncore], mv, np.zeros(MAX_MOVING - len(mv))])
        rounds = max(rounds, rounds_here)
    if best is None:
        if last_status == "Infeasible_Problem_Detected":
            return _result(prob, objective, dist, epsilon_range, t0, "infeasible", None, speeds,
                           rounds, iters_total, runs, last_status,
                           "no feasible point: IPOPT found none on the speed set (a relaxation "
                           "of the speed range), from every start", min_probability_silent)
        if thr_log is not None:
            # a threshold (target margin or chance constraint) that IPOPT could not meet: the
            # largest worst eccentricity_crit any point reaches is the optimum of the
            # worst-case problem without it; below the threshold, no point meets it
            relaxed = optimise_mass_robust(design, cons, "max_worst_case_margin",
                                           speed_rpm_range=[lo, hi] if lo < hi else None,
                                           drag_law=p, scale_damping=scale_damping,
                                           n_starts=n_starts)
            best_e = relaxed.speed_robust["worst_eccentricity_crit_after"]
            if relaxed.status == "optimal" and math.log(best_e / r) < thr_log - EXCHANGE_RTOL:
                return _result(prob, objective, dist, epsilon_range, t0, "infeasible", None,
                               speeds, rounds, iters_total, runs, last_status,
                               f"no feasible point: the largest worst eccentricity_crit these "
                               f"constraints allow is {best_e:.6g} m < the required "
                               f"{math.exp(thr_log) * r:.6g} m", min_probability_silent)
            if relaxed.status == "unbounded" and kind == _KIND_MAX:
                return _result(prob, objective, dist, epsilon_range, t0, "unbounded", None,
                               speeds, rounds, iters_total, runs, last_status,
                               relaxed.solver.message, min_probability_silent,
                               missing=relaxed.solver.missing_limits)
        return _result(prob, objective, dist, epsilon_range, t0, "not_converged", None, speeds,
                       rounds, iters_total, runs, last_status,
                       "IPOPT or the exchange method did not converge from any start",
                       min_probability_silent)
    _, (xx, xy), sp, st, rounds_best = best
    inst = prob.inst
    for k, ax in enumerate("xy"):
        xi = (xx, xy)[k]
        if inst.guard_lo[k] and xi <= inst.x_lo[k] + 1e-6:
            return _result(prob, objective, dist, epsilon_range, t0, "unbounded", None, sp,
                           rounds_best, iters_total, runs, st["return_status"],
                           f"unbounded: the optimum strips shaft {ax.upper()} to the domain guard "
                           f"I >= {_m.MIN_INERTIA_FRACTION} I0; give max_removal_fraction_{ax}",
                           min_probability_silent, missing=(f"max_removal_fraction_{ax}",))
        if inst.guard_hi[k] and xi >= inst.x_hi[k] * (1 - 1e-6):
            return _result(prob, objective, dist, epsilon_range, t0, "unbounded", None, sp,
                           rounds_best, iters_total, runs, st["return_status"],
                           f"unbounded: the optimum makes shaft {ax.upper()} heavier without "
                           f"limit (guard I <= {_m.MAX_INERTIA_FACTOR:g} I0); give "
                           f"max_addition_{ax}", min_probability_silent,
                           missing=(f"max_addition_{ax}",))
    return _result(prob, objective, dist, epsilon_range, t0, "optimal", (xx, xy), sp,
                   rounds_best, iters_total, runs, st["return_status"], "", min_probability_silent,
                   iterations=st["iter_count"])


def _result(prob: _Problem, objective, dist, epsilon_range, t0, status, x, speeds, rounds,
            iters_total, runs, ret, msg, min_probability_silent, iterations=0, missing=()):
    d, r = prob.design, prob.r
    eps = float(d.eccentricity) / r
    ec0 = math.exp(prob.inst.log_ec0)
    n0, e0 = prob.worst0
    top = prob.eps_top
    wc0 = (e0 / r) / top if top else None
    robust = {
        "speed_rpm_range": [prob.lo, prob.hi], "drag_law": {"exponent": prob.p},
        "worst_speed_rpm_before": n0, "worst_eccentricity_crit_before": e0,
        "worst_margin_before": wc0,
        "worst_speed_rpm_after": None, "worst_eccentricity_crit_after": None,
        "worst_margin_after": None, "verified": False, "speeds": [float(s) for s in speeds],
        "exchange_rounds": int(rounds), "probability_silent_before": None,
        "probability_silent_after": None, "min_probability_silent": min_probability_silent,
    }
    if dist is not None:
        robust["probability_silent_before"] = float(dist.cdf(e0))
    after = {}
    if x is not None:
        opt = prob.design_at(*x)
        n1, e1 = prob.worsts([tuple(x)])[0]   # the exact verification (envelope of the optimum)
        ec1 = math.exp(float(prob.inst.log_ratio(*x)) + prob.inst.log_ec0)
        wc1 = (e1 / r) / top if top else None
        robust.update(worst_speed_rpm_after=n1, worst_eccentricity_crit_after=e1,
                      worst_margin_after=wc1, verified=True)
        if dist is not None:
            robust["probability_silent_after"] = float(dist.cdf(e1))
        if objective == "min_modification":
            value = abs(float(opt.inertia_x) - prob.inst.ix0) + abs(float(opt.inertia_y) - prob.inst.iy0)
        elif objective == "max_probability_silent":
            value = robust["probability_silent_after"]
        elif objective == "max_epsilon_crit":
            value = e1 / r
        else:
            value = wc1 if wc1 is not None else e1 / r
        after = dict(design_optimised=opt,
                     delta_inertia_x=float(opt.inertia_x) - prob.inst.ix0,
                     delta_inertia_y=float(opt.inertia_y) - prob.inst.iy0,
                     epsilon_crit_after=ec1, eccentricity_crit_after=ec1 * r,
                     margin_after=ec1 / eps if eps > 0 else math.inf,
                     worst_case_margin_after=wc1, objective_value=value)
    info = _m.SolverInfo(status, int(iterations), int(iters_total), time.perf_counter() - t0,
                         int(runs), ret, msg, 1, tuple(missing))
    base = dict(status=status, objective=objective, design=d, design_optimised=None,
                delta_inertia_x=None, delta_inertia_y=None, epsilon_crit_before=ec0,
                epsilon_crit_after=None, eccentricity_crit_before=ec0 * r,
                eccentricity_crit_after=None, margin_before=ec0 / eps if eps > 0 else math.inf,
                margin_after=None, worst_case_margin_before=wc0, worst_case_margin_after=None,
                objective_value=None, active_constraints=(), rattle_check=None, solver=info,
                speed_robust=robust)
    base.update(after)
    return _m.MassOptimisation(**base)
