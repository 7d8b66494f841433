"""Pseudo-arclength continuation of periodic impacting orbits in one parameter, with the events
on the branch and the switch to the period-doubled branch.

Shooting problem on the impact map (derived; the orbit equations (14)-(16) and (25)-(29) written
for any number of impacts). An orbit with N impacts per period of m revolutions, impact i on the
face ``faces[i]`` (+1: Phi = +beta, -1: Phi = -beta), has the unknowns

    x_i = (tau_i, w_i, M_i),  i = 0..N-1:  time, relative shaft speed and momentum just after impact i

(the state of :mod:`solver.orbits.flight`), and the 3N conditions, for the flight i -> j = i + 1
(j = N means impact 0 one period later: tau_N = tau_0 + m)

    R1 = face_i beta + dTheta(u_i) + eps (cos 2 pi tau_j - cos 2 pi tau_i) - face_j beta = 0   arrival, (15), (25), (26)
    R2 = w_j - impact(tau_j, Theta'(u_i)) = 0                                             reversal, (27)
    R3 = M_j - M(u_i) = 0                                                                  momentum, (16), (28), (29)

with u_i = tau_j - tau_i. The forcing has period 1, so there is no phase freedom: with the
parameter p the solutions form curves, followed here by pseudo-arclength continuation (predictor
along the tangent, Newton corrector on the hyperplane orthogonal to it). The same code follows
P(m,1,0) (faces (+1,), period m), P(1,1,1) (faces (+1, -1), period 1) and the period-doubled
P(2m,2,0) (faces (+1, +1), period 2m). The Jacobian in x is analytic (derived from
:func:`solver.orbits.flight.flight`; checked against central differences in
tests/test_continuation.py::test_shooting_jacobian_matches_finite_differences); the column in p is
a central difference through :class:`solver.boundaries.params.Along`, so any model or design key
can be the parameter.

The multipliers are the eigenvalues of the product of the analytic impact-map Jacobians
(:func:`solver.orbits.flight.map_jacobian`) over the period. The arclength is measured in the
impact times [rev] and the parameter scaled by the width of the range (the shaft speeds follow
from them).

Events, each located by solving its own condition together with the orbit (the corrector at the
arclength s, with the condition's zero in s found by Brent's method to 1e-15 of the scaled
arclength):

- ``existence``: a fold of the branch in p (the parameter component of the tangent is zero);
  for P(m,1,0) this is where the in- and out-of-phase orbits meet ((18) with |arg| = 1);
- ``admissibility``: min Phi over a flight = -beta (face ``minus``: the minimum is the exact
  interior extremum, so Psi = 0 there: the tangency condition), or an interior maximum = +beta
  (face ``plus``);
- ``period_doubling``: det(J + I) = 0 (a real multiplier at -1); ``fold``: det(J - I) = 0 where
  the branch does not turn (a branch point); ``torus``: prod_{i<j} (lam_i lam_j - 1) = 0 with a
  complex pair on the unit circle (the bialternate-product test function).

A branch ends with a ``reason``: ``range`` (the parameter left the range; the last point sits
on its end), ``points`` (the point cap), ``budget`` (the wall-clock budget), ``grazing`` (an
impact velocity reached zero: the orbit grazes the face it impacts), ``singular`` (the
corrector failed at the smallest step), ``merged`` (a doubled branch that became the undoubled
orbit again, at a second period doubling).
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field

import numpy as np
from scipy import optimize

from ..errors import DomainError
from ..orbits.flight import TWO_PI, _Par, flight, flight_extremes, map_jacobian
from ..orbits.pm10 import M_MAX_LIMIT, pm10_initial_state, pm10_orbits
from .params import Along, along, check_range, parameter_range
from .shooting_kernel import approach_speeds, bordered_solve, shoot
from .shooting_kernel import monodromy as monodromy_compiled

#: Largest number of points of one branch.
MAX_POINTS = 2000
#: Newton iterations of one corrector step.
NEWTON_ITERS = 10
#: Smallest step, relative to the nominal one, before a branch ends as ``singular``.
H_MIN_FRACTION = 1e-7
#: Steps longer than this fraction of the nominal one may not cross a multiplier test's zero.
REFINE_FRACTION = 1.0 / 16.0


@dataclass(frozen=True)
class OrbitSpec:
    """The combinatorial type of a periodic impacting orbit.

    name : "P(m,1,0)", "P(1,1,1)", "P(2m,2,0)" or "P(2,2,2)" (the family); m : period [rev];
    faces : face of each impact in order (+1: +beta, -1: -beta); phase, index: the orbit asked for.
    """

    name: str
    m: int
    faces: tuple
    phase: str | None = None
    index: int | None = None

    @property
    def n(self) -> int:
        return len(self.faces)

    def doubled(self) -> "OrbitSpec":
        name = {"P(m,1,0)": "P(2m,2,0)", "P(1,1,1)": "P(2,2,2)"}.get(self.name, f"2x{self.name}")
        return OrbitSpec(name, 2 * self.m, self.faces * 2)


# ------------------------------------------------------------------------------------------
# The shooting problem.

def _legs(spec: OrbitSpec, x):
    """Start state, duration and arrival time of every flight of the period (x: (N, 3))."""
    tau, w, mom = x[:, 0], x[:, 1], x[:, 2]
    tau_next = np.roll(tau, -1).copy()
    tau_next[-1] += spec.m
    return tau, w, mom, tau_next - tau, tau_next


def residual(par: _Par, spec: OrbitSpec, x):
    """The 3N shooting conditions (module docstring), shape (N, 3) as (R1, R2, R3) per flight."""
    faces = np.asarray(spec.faces, float)
    tau, w, mom, u, t1 = _legs(spec, x)
    dth, thd, _, mom_u = flight(par, tau, w, mom, u)
    ecc = -2 * par.eps * np.sin(np.pi * (t1 + tau)) * np.sin(np.pi * u)
    r1 = (faces - np.roll(faces, -1)) * par.beta + dth + ecc
    r2 = np.roll(w, -1) + thd - 2 * TWO_PI * par.eps * np.sin(TWO_PI * t1)   # impact, r = 1
    r3 = np.roll(mom, -1) - mom_u
    return np.stack([r1, r2, r3], axis=-1)


def jacobian(par: _Par, spec: OrbitSpec, x):
    """Analytic d(residual)/dx, shape (3N, 3N) (derived from :func:`flight`; see the module
    docstring and test_shooting_jacobian_matches_finite_differences)."""
    n = spec.n
    eta = par.eta
    tau, w, mom, u, t1 = _legs(spec, x)
    p = 0.5 * (mom + (1 - eta) * w)
    q = 0.5 * (mom - (1 + eta) * w)
    a = par.w0x - p
    from ..orbits.flight import phi2
    zx, zy = par.lam_x * u, par.lam_y * u
    ex, ey = np.exp(-zx), np.exp(-zy)
    hx, hy = phi2(zx), phi2(zy)
    omx, omy = -np.expm1(-zx), -np.expm1(-zy)
    _, thd, thdd, _ = flight(par, tau, w, mom, u)
    pw, pm, qw, qm = 0.5 * (1 - eta), 0.5, -0.5 * (1 + eta), 0.5
    e = par.eps
    d1 = {  # derivatives of R1, R2, R3 with respect to (tau_i, w_i, M_i) and tau_j
        (0, "ti"): -thd + TWO_PI * e * np.sin(TWO_PI * tau),
        (0, "tj"): thd - TWO_PI * e * np.sin(TWO_PI * t1),
        (0, "w"): u + (-pw * par.lam_x * hx + qw * par.lam_y * hy) * u * u,
        (0, "m"): (-pm * par.lam_x * hx + qm * par.lam_y * hy) * u * u,
    }
    thd_w = 1 - pw * omx + qw * omy
    thd_m = -pm * omx + qm * omy
    mu_w = (1 + eta) * pw * ex + (1 - eta) * qw * ey
    mu_m = (1 + eta) * pm * ex + (1 - eta) * qm * ey
    mu_u = (1 + eta) * a * par.lam_x * ex - (1 - eta) * q * par.lam_y * ey
    d1[(1, "ti")] = -thdd
    d1[(1, "tj")] = thdd - 2 * TWO_PI**2 * e * np.cos(TWO_PI * t1)
    d1[(1, "w")] = thd_w
    d1[(1, "m")] = thd_m
    d1[(2, "ti")] = mu_u
    d1[(2, "tj")] = -mu_u
    d1[(2, "w")] = -mu_w
    d1[(2, "m")] = -mu_m
    jac = np.zeros((3 * n, 3 * n))
    for i in range(n):
        j = (i + 1) % n
        for k in range(3):
            row = 3 * i + k
            jac[row, 3 * i] += d1[(k, "ti")][i]
            jac[row, 3 * j] += d1[(k, "tj")][i]
            jac[row, 3 * i + 1] += d1[(k, "w")][i]
            jac[row, 3 * i + 2] += d1[(k, "m")][i]
        jac[3 * i + 1, 3 * j + 1] += 1.0
        jac[3 * i + 2, 3 * j + 2] += 1.0
    return jac


def monodromy(par: _Par, spec: OrbitSpec, x):
    """Product of the impact-map Jacobians over one period (state (tau, w, M) after impact 0)."""
    tau, w, mom, u, _ = _legs(spec, x)
    jac = map_jacobian(par, tau, w, mom, u)
    out = np.eye(3)
    for i in range(spec.n):
        out = jac[i] @ out
    return out


def _legs_jacobians(par, spec, x):
    tau, w, mom, u, _ = _legs(spec, x)
    return map_jacobian(par, tau, w, mom, u)


# ------------------------------------------------------------------------------------------
# Diagnostics of one orbit (vectorised over the points of a branch).

def _diagnostics(pars: list, spec: OrbitSpec, xs: np.ndarray):
    """min/max Phi, approach speeds, admissibility and multipliers of the orbits xs (K, N, 3)."""
    k, n = xs.shape[0], spec.n
    faces = np.asarray(spec.faces, float)
    # stack every flight of every point: flight arrays of length K*N
    cat = lambda f: np.repeat(np.array([getattr(p, f) for p in pars], float), n)  # noqa: E731
    big = _Par(*(cat(f) for f in ("eta", "zeta", "delta", "beta", "eps", "lam_x", "lam_y", "w0x")))
    tau, w, mom = xs[..., 0], xs[..., 1], xs[..., 2]
    tnext = np.roll(tau, -1, axis=1).copy()
    tnext[:, -1] += spec.m
    u = (tnext - tau).ravel()
    face0 = np.tile(faces, k) * big.beta
    _, thd, _, _ = flight(big, tau.ravel(), w.ravel(), mom.ravel(), u)
    psi_pre = thd - TWO_PI * big.eps * np.sin(TWO_PI * tnext.ravel())
    approach = (psi_pre * np.tile(np.roll(faces, -1), k)).reshape(k, n)   # > 0: a real impact
    mn, mx, umn, umx = flight_extremes(big, face0, tau.ravel(), w.ravel(), mom.ravel(), u)
    mn, mx, umn, umx = (a.reshape(k, n) for a in (mn, mx, umn, umx))
    beta = np.array([float(p.beta) for p in pars])
    g_minus = np.min(np.where(np.isfinite(mn), mn, 3 * beta[:, None]), axis=1) + beta
    g_plus = beta - np.max(np.where(np.isfinite(mx), mx, -3 * beta[:, None]), axis=1)
    g_approach = approach.min(axis=1)
    touched_lo = np.where(np.any(faces < 0), -beta, beta)
    min_phi = np.minimum(np.min(np.where(np.isfinite(mn), mn, np.inf), axis=1), touched_lo)
    max_phi = np.maximum(np.max(np.where(np.isfinite(mx), mx, -np.inf), axis=1), beta)
    admissible = (g_minus > 0) & (g_plus > 0) & (g_approach > 0)
    jl = map_jacobian(big, tau.ravel(), w.ravel(), mom.ravel(), u).reshape(k, n, 3, 3)
    mono = np.broadcast_to(np.eye(3), (k, 3, 3)).copy()
    for leg in range(n):
        mono = jl[:, leg] @ mono
    ev = np.linalg.eigvals(mono)
    mult = np.take_along_axis(ev, np.argsort(-np.abs(ev), axis=-1), axis=-1)
    tests = _stability_tests(mono)
    return {"min_phi": min_phi, "max_phi": max_phi, "admissible": admissible,
            "flight_min": mn, "flight_max": mx, "u_min": umn, "u_max": umx,
            "approach": approach, "g_minus": g_minus, "g_plus": g_plus, "g_approach": g_approach,
            "multipliers": mult, "pd": tests[:, 0], "fold": tests[:, 1], "torus": tests[:, 2]}


def _stability_tests(mono):
    """det(J + I), det(J - I) and the bialternate product prod_{i<j} (lam_i lam_j - 1) (real),
    for monodromy matrices (..., 3, 3)."""
    eye = np.eye(3)
    ev = np.linalg.eigvals(mono)
    bial = ((ev[..., 0] * ev[..., 1] - 1) * (ev[..., 0] * ev[..., 2] - 1)
            * (ev[..., 1] * ev[..., 2] - 1))
    return np.stack([np.linalg.det(mono + eye), np.linalg.det(mono - eye), bial.real], axis=-1)


# ------------------------------------------------------------------------------------------
# The continuation.

@dataclass
class Branch:
    """One followed branch.

    Attributes
    ----------
    spec : the orbit type followed
    values : parameter value of every point [parameter unit], (K,)
    states : (K, N, 3) post-impact states (tau, w, M) of every impact
    tangents : (K, 3N + 1) unit tangents (scaled coordinates) at the points
    diagnostics : dict of arrays (min_phi, max_phi, admissible, multipliers, ...)
    events : list of event dicts, in branch order
    reason : why the branch ends at its last point (module docstring)
    start_reason : why it ends at its first point (the branch is followed both ways from its start)
    children : branches switched to at period-doubling points
    """

    spec: OrbitSpec
    values: np.ndarray
    states: np.ndarray
    tangents: np.ndarray
    diagnostics: dict
    events: list = field(default_factory=list)
    reason: str = ""
    start_reason: str = ""
    children: list = field(default_factory=list)
    parent_event: int | None = None


class _OutsideDomain(Exception):
    """A corrector iterate left the parameter's accepted domain."""


class _Problem:
    """The scaled shooting problem of one orbit type along one parameter."""

    def __init__(self, al: Along, spec: OrbitSpec, lo: float, hi: float):
        self.al, self.spec, self.lo, self.hi = al, spec, float(lo), float(hi)
        self.width = self.hi - self.lo
        # parameters swept over decades are continued in log p (lo > 0, hi / lo > 20)
        self.log = self.lo > 0 and self.hi / self.lo > 20
        self.lwidth = np.log(self.hi / self.lo) if self.log else 0.0
        self.n = spec.n
        self.faces = np.asarray(spec.faces, float)
        self._cache = {}
        self._last = None
        self._scale_cache = None
        self._prange = parameter_range(al.parameter)
        self._base = ({f: float(getattr(al.model, f)) for f in ("delta", "kappa", "beta",
                      "epsilon", "eta", "zeta")} if al.design is None or al.parameter in
                      ("delta", "kappa", "beta", "epsilon", "eta", "zeta") else {})
        # arclength weights: impact times and the scaled parameter (the speeds follow them)
        wts = np.zeros(3 * spec.n + 1)
        wts[0:3 * spec.n:3] = 1.0
        wts[-1] = 1.0
        self.wts = wts

    def par(self, p):
        """The flight constants (_Par) of the model at p."""
        c = self._consts(p)
        if c[1] is None:
            f = lambda v: np.asarray(float(v))  # noqa: E731
            d = c[2]
            c[1] = _Par(eta=f(d["eta"]), zeta=f(d["zeta"]), delta=f(d["delta"]), beta=f(d["beta"]),
                        eps=f(d["epsilon"]), lam_x=f(c[0][1]), lam_y=f(c[0][2]), w0x=f(c[0][3]))
        return c[1]

    def _entry(self, p):
        return (None, self._consts(p)[0])

    def _consts(self, p):
        """[kernel constants (eta, lam_x, lam_y, w0x, eps, beta), _Par or None, model dict] of the
        model at p (cached). A model key moves that quantity alone, without the Model's array
        validation (the formulas of _Par.of); a design key goes through the design's model."""
        key = float(p)
        got = self._cache.get(key)
        if got is None:
            name = self.al.parameter
            if name in self._base:
                lo, hi, open_ = self._prange
                if not ((lo < key < hi) if open_ else (lo <= key <= hi)):
                    raise _OutsideDomain(f"{name} = {key}")
                d = dict(self._base)
                d[name] = key
            else:
                try:
                    d = {k: float(v) for k, v in self.al.models(key).as_dict().items()}
                except DomainError as exc:
                    raise _OutsideDomain(str(exc)) from exc
            eta, zeta, dl = d["eta"], d["zeta"], d["delta"]
            consts = (eta, dl * (1 + zeta) / (1 + eta), dl * (1 - zeta) / (1 - eta),
                      2 * TWO_PI / (1 + zeta), d["epsilon"], d["beta"])
            got = [consts, None, d]
            if len(self._cache) > 256:
                self._cache.clear()
            self._cache[key] = got
        return got

    def _shoot(self, p, x, want_jac):
        return shoot(*self._entry(p)[1], self.faces, float(self.spec.m), x, want_jac)

    def multiplier_tests(self, y):
        """(det(J + I), det(J - I)) of the orbit y, from the compiled monodromy."""
        x = np.ascontiguousarray(y[:-1].reshape(self.n, 3))
        mono = monodromy_compiled(*self._entry(self.value(y))[1], self.faces,
                                  float(self.spec.m), x)
        eye = np.eye(3)
        return np.array([np.linalg.det(mono + eye), np.linalg.det(mono - eye)])

    def value(self, y):
        return self.value_of(y[-1])

    def value_of(self, big_p):
        """p from the scaled P: lo + width P, or lo (hi/lo)^P in log scaling."""
        if self.log:
            return float(self.lo * np.exp(self.lwidth * big_p))
        return float(self.lo + self.width * big_p)

    def scaled(self, p):
        return float(np.log(p / self.lo) / self.lwidth) if self.log else float((p - self.lo) / self.width)

    def dp_dP(self, p):
        return p * self.lwidth if self.log else self.width

    def f(self, y):
        x = y[:-1].reshape(self.n, 3)
        return self._shoot(self.value(y), x, False)[0]

    def jac(self, y, p_column=None):
        """[F_x | F_P] in the scaled parameter P (the P-column by central differences, or the
        one given)."""
        x = y[:-1].reshape(self.n, 3)
        p = self.value(y)
        f, jx = self._shoot(p, x, True)
        jp = self.p_column(y) if p_column is None else p_column
        return f, np.column_stack([jx, jp])

    def p_column(self, y):
        x = y[:-1].reshape(self.n, 3)
        p = self.value(y)
        h = 1e-6 * max(abs(p), self.width * 1e-3)
        lo_b, hi_b = self.al_domain()
        pa, pb = max(p - h, lo_b), min(p + h, hi_b)
        fa = self._shoot(pa, x, False)[0]
        fb = self._shoot(pb, x, False)[0]
        return (fb - fa) / (pb - pa) * self.dp_dP(p)

    def al_domain(self):
        plo, phi_, open_ = parameter_range(self.al.parameter)
        if open_:
            span = phi_ - plo
            return plo + 1e-12 * span, phi_ - 1e-12 * span
        return plo, phi_

    def tangent(self, y, prev=None, last=False):
        """Unit tangent at y (oriented along prev); ``last`` reuses the Jacobian of the last
        corrector iteration (1e-11 away from y: the tangent moves by as little)."""
        if last and prev is not None and self._last is not None:
            jx, jp = self._last
            try:
                t = bordered_solve(jx, jp, self.wts * prev, np.zeros(jx.shape[0]), 1.0)
            except Exception:
                t = None
            if t is not None and np.all(np.isfinite(t)):
                t = t / np.sqrt(np.sum(self.wts * t * t))
                return -t if np.sum(self.wts * t * prev) < 0 else t
        a = self.jac(y)[1]
        if prev is None:
            t = np.linalg.svd(a)[2][-1]
        else:
            border = np.vstack([a, (self.wts * prev)[None, :]])
            rhs = np.zeros(a.shape[0] + 1)
            rhs[-1] = 1.0
            try:
                t = np.linalg.solve(border, rhs)
            except np.linalg.LinAlgError:
                t = np.linalg.svd(a)[2][-1]
        t = t / np.sqrt(np.sum(self.wts * t * t))
        if prev is not None and np.sum(self.wts * t * prev) < 0:
            t = -t
        return t

    def correct(self, y0, t, s_target=None, fix_p=None, y_ref=None):
        """Newton on F = 0 with the arclength row <W t, y - y_ref> = s (or P = fix_p)."""
        try:
            return self._correct(y0, t, s_target, fix_p, y_ref)
        except _OutsideDomain:
            return None, 0

    def _correct(self, y0, t, s_target, fix_p, y_ref):
        y = y0.copy()
        scale = self._scale(y)
        jp = self.p_column(y)       # chord in the parameter column: it varies slowly
        if fix_p is None:
            row = self.wts * t
        else:
            row = np.zeros_like(y)
            row[-1] = 1.0
        n3 = 3 * self.n
        self._last = None
        for it in range(NEWTON_ITERS):
            f, jx = self._shoot(self.value(y), y[:-1].reshape(self.n, 3), True)
            self._last = (jx, jp)
            g = float(np.dot(row, y - y_ref) - s_target) if fix_p is None else y[-1] - fix_p
            try:
                dy = bordered_solve(jx, jp, row, f, g)
            except Exception:   # a singular matrix (numba raises a plain exception)
                return None, it
            if not np.all(np.isfinite(dy)):
                return None, it
            y = y - dy
            # Newton in x (the p-column a chord): an update of 1e-11 leaves an error ~1e-14
            if np.max(np.abs(dy) / scale) < 1e-11:
                return y, it + 1
        del n3
        f = self.f(y)
        return (y, NEWTON_ITERS) if np.all(np.abs(f) <= 1e-11 * self._fscale(y)) else (None, NEWTON_ITERS)

    def _scale(self, y):
        if self._scale_cache is None:   # the speeds' scales of the first orbit: they hardly move
            self._scale_cache = self._scale_of(y)
        return self._scale_cache

    def _scale_of(self, y):
        s = np.ones_like(y)
        x = y[:-1].reshape(self.n, 3)
        s[1:-1:3] = np.maximum(np.max(np.abs(x[:, 1])), 1e-30)
        s[2:-1:3] = np.maximum(np.max(np.abs(x[:, 2])), 1e-30)
        return s

    def _fscale(self, y):
        x = y[:-1].reshape(self.n, 3)
        par = self.par(self.value(y))
        a = float(par.beta + par.eps) + np.max(np.abs(x[:, 1])) * self.spec.m
        b = np.max(np.abs(x[:, 1])) + float(par.eps) * TWO_PI
        c = np.max(np.abs(x[:, 2]))
        return np.tile([a, b, c], self.n)


def _march(prob: _Problem, y0, t0, max_points: int, h_nom: float, deadline: float,
           stop_test=None):
    """Follow the branch from y0 along +t0: points, tangents, the step to the next, reason."""
    ys, ts = [y0], [t0]
    h = 0.5 * h_nom
    h_min = H_MIN_FRACTION * h_nom
    reason = "points"
    tests = prob.multiplier_tests(y0)   # of the last accepted point
    while len(ys) < max_points:
        if time.monotonic() > deadline:
            reason = "budget"
            break
        y, t = ys[-1], ts[-1]
        yp = y + h * t
        if not (0.0 <= yp[-1] <= 1.0) and abs(t[-1]) > 0.1:
            # the predictor leaves the range: end on the range's end
            end = 0.0 if yp[-1] < 0 else 1.0
            ye, _ = prob.correct(y + (end - y[-1]) / (yp[-1] - y[-1]) * (yp - y), t, fix_p=end)
            if ye is not None:
                ys.append(ye)
                ts.append(prob.tangent(ye, t))
                reason = "range"
                break
        yn, its = prob.correct(yp, t, s_target=h, y_ref=y)
        ok = yn is not None
        tests_n = None
        if ok:
            tn = prob.tangent(yn, t, last=True)
            cos = float(np.sum(prob.wts * tn * t))
            ok = cos > 0.95 or h <= 4 * h_min
        if ok and h > REFINE_FRACTION * h_nom:
            # a multiplier test (det(I + J), det(I - J)) that changes sign across a long step is
            # crossed again with shorter steps: near an imperfect branch point two sheets of
            # orbits lie closer than a nominal step, and a long step's corrector can land on
            # the other one (the example's P(2,2,0) near 6.4e-05: tests/test_p220_branch.py);
            # a genuine crossing is then simply resolved in short steps
            tests_n = prob.multiplier_tests(yn)
            ok = not np.any(np.sign(tests) * np.sign(tests_n) < 0)
        if not ok:
            h *= 0.5
            if h < h_min:
                reason = "singular"
                break
            continue
        if not (0.0 <= yn[-1] <= 1.0):
            # left the range: the last point sits on its end (corrector with p fixed)
            end = 0.0 if yn[-1] < 0 else 1.0
            frac = (end - y[-1]) / (yn[-1] - y[-1])
            ye, _ = prob.correct(y + frac * (yn - y), t, fix_p=end)
            if ye is not None:
                ys.append(ye)
                ts.append(prob.tangent(ye, t))
            reason = "range"
            break
        if stop_test is not None:
            stop = stop_test(y, yn)
            if stop is not None:
                if stop[1] is not None:
                    ys.append(stop[1])
                    ts.append(prob.tangent(stop[1], t))
                reason = stop[0]
                break
        ys.append(yn)
        ts.append(tn)
        tests = prob.multiplier_tests(yn) if tests_n is None else tests_n
        if its <= 4:
            h = min(1.5 * h, h_nom)
    return ys, ts, reason


def _start_pm10(al: Along, lo, hi, m, phase, p_hint):
    """(p, x) of a P(m,1,0) orbit of the asked phase at the first range value where it exists."""
    k = 0 if phase == "in" else 1
    cands = [lo] + ([p_hint] if lo < p_hint < hi else []) + list(np.linspace(lo, hi, 257)[1:])
    vals = np.array(cands)
    res = pm10_orbits(al.models(vals), m_max=m, stability=False)
    ok = np.flatnonzero(res.exists[:, m - 1, k])
    if ok.size == 0:
        raise DomainError("orbit", f"P({m},1,0) {phase}",
                          f"does not exist anywhere in the range ((18): |arcsin argument| > 1 "
                          f"at {len(vals)} values)")
    p = float(vals[ok[0]])
    mod = al.models(p)
    st = pm10_initial_state(mod, m, phase)
    w = st["theta_x_dot"] - st["theta_y_dot"]
    mom = (1 + mod.eta) * st["theta_x_dot"] + (1 - mod.eta) * st["theta_y_dot"]
    return p, np.array([[st["tau"], w, mom]])


def _start_p111(al: Along, lo, hi, index, p_hint):
    from ..orbits.p111 import p111_orbits
    from ..orbits.flight import flight as _fl
    cands = [lo] + ([p_hint] if lo < p_hint < hi else []) + list(np.linspace(lo, hi, 9)[1:])
    for p in cands:
        mod = al.models(float(p))
        found = p111_orbits(mod)
        if index < len(found):
            o = found[index]
            sa = o["state_a"]
            par = _Par.of(mod)
            ua = (o["sigma_b"] - o["sigma_a"]) % 1.0
            _, thd, _, mom_b = _fl(par, sa["tau"], sa["w"], sa["mom"], ua)
            tb = sa["tau"] + ua
            wb = -thd + 2 * TWO_PI * float(par.eps) * np.sin(TWO_PI * tb)
            return float(p), np.array([[sa["tau"], sa["w"], sa["mom"]], [tb, float(wb), float(mom_b)]])
    raise DomainError("orbit", f"P(1,1,1) index {index}",
                      f"no such P(1,1,1) orbit at the {len(cands)} range values tried")


def orbit_spec(orbit: dict) -> OrbitSpec:
    """The :class:`OrbitSpec` of an orbit request {"orbit": "P(m,1,0)", "m", "phase"} or
    {"orbit": "P(1,1,1)", "index"}."""
    kind = orbit.get("orbit")
    if kind == "P(m,1,0)":
        m = orbit.get("m", 1)
        if not (isinstance(m, (int, np.integer)) and 1 <= m <= M_MAX_LIMIT):
            raise DomainError("orbit.m", m, f"must be an integer in [1, {M_MAX_LIMIT}]")
        phase = orbit.get("phase", "in")
        if phase not in ("in", "out"):
            raise DomainError("orbit.phase", phase, 'must be "in" or "out"')
        return OrbitSpec("P(m,1,0)", int(m), (1,), phase=phase)
    if kind == "P(1,1,1)":
        index = orbit.get("index", 0)
        if not (isinstance(index, (int, np.integer)) and index >= 0):
            raise DomainError("orbit.index", index, "must be a non-negative integer")
        return OrbitSpec("P(1,1,1)", 1, (1, -1), index=int(index))
    raise DomainError("orbit.orbit", kind, 'must be "P(m,1,0)" or "P(1,1,1)"')


_COMPILE_LOCK = threading.Lock()
_compiled = False


def ensure_compiled() -> None:
    """Load (or compile) the numba kernels of a continuation once per process, before any budget
    starts: ``wall_seconds`` bounds the computation, not numba's one-time compile (about 1 s from
    the on-disk cache on a quiet machine, several times that under load, ~20 s cold). Without
    this the first request after a server start could end with reason ``budget`` after one point
    (test_first_continuation_after_import_is_not_cut_by_the_compile)."""
    global _compiled
    if _compiled:
        return
    with _COMPILE_LOCK:
        if _compiled:
            return
        _compiled = True
        from ..model import Model
        continue_orbit(Model(1e-2, 1e3, 5e-2, 1e-3), "epsilon", (1e-3, 1.2e-3),
                       {"orbit": "P(m,1,0)", "m": 1, "phase": "in"}, points=4, wall_seconds=600)


def continue_orbit(pump, parameter: str, value_range, orbit: dict, points: int = 200,
                   wall_seconds: float = 5.0, switch: bool = True) -> Branch:
    """Follow one orbit branch through ``value_range`` of ``parameter`` (module docstring).

    Parameters
    ----------
    pump : Model, Design or dict (see :func:`solver.boundaries.params.along`)
    parameter : any model or design key
    value_range : (lo, hi) in the parameter's unit
    orbit : {"orbit": "P(m,1,0)", "m", "phase"} or {"orbit": "P(1,1,1)", "index"}
    points : largest number of points of the branch (2..MAX_POINTS); the nominal step is set so
        that the range is crossed in about this many points
    wall_seconds : compute budget; a branch cut by it ends with reason ``budget``
    switch : at each period doubling, follow the doubled branch too (as a child branch)

    Returns
    -------
    Branch (children: the doubled branches)
    """
    ensure_compiled()
    deadline = time.monotonic() + float(wall_seconds)
    lo, hi = float(value_range[0]), float(value_range[1])
    check_range(parameter, lo, hi)
    if not (isinstance(points, (int, np.integer)) and 2 <= points <= MAX_POINTS):
        raise DomainError("points", points, f"must be an integer in [2, {MAX_POINTS}]")
    al = along(pump, parameter)
    spec = orbit_spec(orbit)
    if spec.name == "P(m,1,0)":
        p0, x0 = _start_pm10(al, lo, hi, spec.m, spec.phase, al.value)
    else:
        p0, x0 = _start_p111(al, lo, hi, spec.index, al.value)
    prob = _Problem(al, spec, lo, hi)
    y0 = np.concatenate([x0.ravel(), [prob.scaled(p0)]])
    y0, _ = prob.correct(y0, None, fix_p=y0[-1])
    if y0 is None:
        raise DomainError("orbit", orbit, "the start orbit does not converge (singular)")
    t0 = prob.tangent(y0)
    if t0[-1] < 0 or (t0[-1] == 0 and t0[0] < 0):
        t0 = -t0
    graze = _grazing_stop(prob)
    h_nom = 3.0 / points
    for _ in range(2):   # a branch longer than the nominal one is retried with longer steps
        if y0[-1] <= 0.0:
            back, bt, breason = [y0], [-t0], "range"
        else:
            back, bt, breason = _march(prob, y0, -t0, points, h_nom, deadline, graze)
        if len(back) >= points:
            fwd, ft, freason = [y0], [t0], "points"
        else:
            fwd, ft, freason = _march(prob, y0, t0, points - len(back) + 1, h_nom, deadline,
                                      graze)
        if "points" not in (breason, freason) or time.monotonic() > deadline:
            break
        h_nom *= 2.0
    ys = back[::-1] + fwd[1:]
    ts = [-t for t in bt[::-1]] + ft[1:]
    branch = _finish(prob, ys, ts, freason, breason, deadline)
    if switch:
        for ei, ev in enumerate(branch.events):
            if ev["kind"] == "period_doubling" and spec.name != "P(2m,2,0)" and time.monotonic() < deadline:
                child = _switch(prob, ev, deadline, points)
                if child is not None:
                    child.parent_event = ei
                    branch.children.append(child)
    return branch


def _grazing_stop(prob: _Problem):
    """Stop test: an impact velocity through zero ends the branch at the located grazing point."""
    def test(y_a, y_b):
        ga, gb = _approach(prob, y_a), _approach(prob, y_b)
        if ga > 0 >= gb:
            y_g = _locate_between(prob, y_a, y_b, lambda y: _approach(prob, y))
            y_g = None if y_g is None else np.asarray(y_g, float)
            return "grazing", y_g
        return None
    return test


def _approach(prob, y):
    x = y[:-1].reshape(prob.n, 3)
    c = prob._entry(prob.value(y))[1]
    return float(np.min(approach_speeds(*c[:5], prob.faces, float(prob.spec.m), x)))


class _Unlocated(np.ndarray):
    """A branch point near an event whose condition could not be solved to convergence."""

    def __new__(cls, y):
        return np.asarray(y, float).view(cls)


def _locate_between(prob, y_a, y_b, g, t=None):
    """Point of the branch between y_a and y_b where g = 0 (corrector at arclength s; Brent on s)."""
    t = prob.tangent(y_a) if t is None else t
    if np.sum(prob.wts * t * (y_b - y_a)) < 0:
        t = -t
    s_b = float(np.sum(prob.wts * t * (y_b - y_a)))
    memo = {}

    def at(s):
        got = memo.get(s)
        if got is None:
            frac = s / s_b if s_b else 0.0
            guess = y_a + frac * (y_b - y_a)
            got, _ = prob.correct(guess, t, s_target=s, y_ref=y_a)
            # a corrector that jumped away from this piece of the branch is a failure
            if got is not None and np.sqrt(np.sum(prob.wts * (got - guess) ** 2)) > abs(s_b):
                got = None
            memo[s] = got
        return got

    failed, good = [], [(0.0, None), (s_b, None)]

    def gs(s):
        y = at(s)
        v = np.nan if y is None else g(y)
        if not np.isfinite(v):
            failed.append(s)     # the corrector failed here (e.g. next to a branch point)
            return 0.0
        good.append((s, v))
        return v

    ga, gb = g(y_a), g(y_b)
    if not (np.isfinite(ga) and np.isfinite(gb)) or np.sign(ga) == np.sign(gb):
        return None
    try:
        s = optimize.brentq(gs, 0.0, s_b, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=200)
    except (ValueError, RuntimeError):
        return None
    y = at(s)
    # a root only if the corrector converged throughout and the condition vanishes there
    if not failed and y is not None and abs(g(y)) <= 1e-6 * max(abs(ga), abs(gb)):
        return y
    # otherwise (a singular corrector near a branch point): the narrowest bracket the converged
    # corrections give, interpolated; the caller reports the event as not located
    good[0], good[1] = (0.0, ga), (s_b, gb)
    lo = max((p for p in good if np.sign(p[1]) == np.sign(ga)), key=lambda p: p[0])
    hi = min((p for p in good if np.sign(p[1]) == np.sign(gb)), key=lambda p: p[0])
    if hi[0] <= lo[0]:
        return None
    s_i = lo[0] + (hi[0] - lo[0]) * lo[1] / (lo[1] - hi[1])
    y = at(s_i)
    if y is None:
        y = at(lo[0]) if lo[0] > 0 else y_a
    return _Unlocated(y)


def _point_tests(prob, y, kind):
    x = y[:-1].reshape(prob.n, 3)
    par = prob.par(prob.value(y))
    if kind in ("pd", "fold", "torus"):
        t = _stability_tests(monodromy(par, prob.spec, x))
        return float(t[("pd", "fold", "torus").index(kind)])
    d = _diagnostics([par], prob.spec, x[None])
    return float(d[kind][0])


def _extremum_test(prob, y, leg, u0, face):
    """beta + min Phi (face "minus") or beta - max Phi (face "plus") at the interior extremum of
    flight ``leg`` near u0: Newton on Psi(u) = 0 (the tangency condition) on the exact flight."""
    from ..orbits.flight import phi_psi, psi_dpsi
    x = y[:-1].reshape(prob.n, 3)
    par = prob.par(prob.value(y))
    tau, w, mom, dur, _ = _legs(prob.spec, x)
    t0, w0, m0 = tau[leg], w[leg], mom[leg]
    u = float(u0)
    for _ in range(40):
        psi, dpsi = psi_dpsi(par, t0, w0, m0, u)
        du = float(psi / dpsi)
        u -= du
        if abs(du) < 1e-15 * max(1.0, abs(u)):
            break
    if not (0 < u < dur[leg]) or not np.isfinite(u):
        return np.nan
    phi = float(phi_psi(par, prob.faces[leg] * float(par.beta), t0, w0, m0, u)[0])
    return float(par.beta) + phi if face == "minus" else float(par.beta) - phi


def _finish(prob: _Problem, ys, ts, reason, start_reason, deadline=np.inf) -> Branch:
    ys_a, ts_a = np.array(ys), np.array(ts)
    values = np.array([prob.value_of(v) for v in ys_a[:, -1]])
    states = ys_a[:, :-1].reshape(len(ys), prob.n, 3)
    pars = [prob.par(v) for v in values]
    diag = _diagnostics(pars, prob.spec, states)
    diag["_pars"] = pars
    br = Branch(prob.spec, values, states, ts_a, diag, reason=reason, start_reason=start_reason)
    events = _events(prob, br, ys_a, ts_a, deadline)
    # a branch that ends grazing: the orbit touches the face it arrives at with zero speed
    # (located by Brent on the approach speed); the admissibility event is at that end
    for end, why in ((len(ys) - 1, reason), (0, start_reason)):
        if why != "grazing":
            continue
        x = states[end]
        faces = np.asarray(prob.spec.faces, float)
        j = int(np.argmin(np.abs(diag["approach"][end])))
        near = [e for e in events if e["kind"] == "admissibility" and abs(e["position"] - end) <= 1]
        for e in near:
            events.remove(e)
        events.append({"orbit": prob.spec.name, "m": prob.spec.m, "phase": _phase_of(prob.spec, x),
                       "index": prob.spec.index, "value": float(values[end]), "located": True,
                       "position": float(end), "_y": ys_a[end], "kind": "admissibility",
                       "face": "plus" if faces[j] > 0 else "minus", "becomes": "inadmissible"
                       if ys_a[end][-1] >= ys_a[end - 1 if end else 1][-1] else "admissible"})
    br.events = sorted(events, key=lambda e: e["position"])
    return br


def _phase_of(spec, x):
    if spec.name != "P(m,1,0)":
        return None
    return "in" if np.cos(TWO_PI * x[0, 0]) > 0 else "out"


def _events(prob: _Problem, br: Branch, ys, ts, deadline=np.inf) -> list:
    """Every sign change of a test function between consecutive points, located exactly."""
    d = br.diagnostics
    tests = {
        "existence": lambda y: float(prob.tangent(y, t_ref[0])[-1]),
        "admissibility_minus": lambda y: _point_tests(prob, y, "g_minus"),
        "admissibility_plus": lambda y: _point_tests(prob, y, "g_plus"),
        "period_doubling": lambda y: _point_tests(prob, y, "pd"),
        "fold": lambda y: _point_tests(prob, y, "fold"),
        "torus": lambda y: _point_tests(prob, y, "torus"),
    }
    series = {
        "existence": ts[:, -1],
        "admissibility_minus": d["g_minus"],
        "admissibility_plus": d["g_plus"],
        "period_doubling": d["pd"],
        "fold": d["fold"],
        "torus": d["torus"],
    }
    events = []
    t_ref = [None]
    turn_steps = set(np.flatnonzero(np.sign(ts[1:, -1]) != np.sign(ts[:-1, -1])))
    for k in range(len(ys) - 1):
        for kind, g in series.items():
            if not (np.isfinite(g[k]) and np.isfinite(g[k + 1])) or not g[k] * g[k + 1] < 0:
                continue
            if kind == "fold" and (k in turn_steps or (k - 1) in turn_steps or (k + 1) in turn_steps):
                continue   # det(J - I) changes sign at every turning point: reported as existence
            t_ref[0] = ts[k]
            test = tests[kind]
            if kind.startswith("admissibility"):
                # the extremum that touches, followed by Newton on its own tangency condition
                face = kind.split("_")[1]
                arr, uarr = (d["flight_min"], d["u_min"]) if face == "minus" else (d["flight_max"], d["u_max"])
                vals = np.where(np.isfinite(arr[k]), arr[k], np.inf if face == "minus" else -np.inf)
                leg = int(np.argmin(vals) if face == "minus" else np.argmax(vals))
                if np.isfinite(uarr[k, leg]):
                    local = (lambda y, leg=leg, u0=uarr[k, leg], face=face:
                             _extremum_test(prob, y, leg, u0, face))
                    la, lb = local(ys[k]), local(ys[k + 1])
                    if np.isfinite(la) and np.isfinite(lb) and la * lb < 0:
                        test = local
            # past the budget an event is bracketed only (interpolated, located: false)
            y_e = (_locate_between(prob, ys[k], ys[k + 1], test, t=ts[k])
                   if time.monotonic() < deadline else None)
            located = y_e is not None and not isinstance(y_e, _Unlocated)
            if y_e is None:
                y_e = ys[k] + (ys[k + 1] - ys[k]) * (g[k] / (g[k] - g[k + 1]))
            y_e = np.asarray(y_e, float)
            ev = _event_record(prob, br, k, kind, y_e, located, ys, ts)
            if ev is not None:
                events.extend(ev)
    return events


def _event_record(prob, br, k, kind, y_e, located, ys, ts):
    spec = br.spec
    value = float(prob.value(y_e))
    x = y_e[:-1].reshape(prob.n, 3)
    par = prob.par(value)
    mono = monodromy(par, spec, x)
    ev = np.linalg.eigvals(mono)
    rising = ys[k + 1][-1] > ys[k][-1]        # the branch runs towards larger p here
    d = br.diagnostics
    before, after = k, k + 1
    hi_side = after if rising else before    # the point on the larger-p side of the event
    base = {"orbit": spec.name, "m": spec.m, "phase": _phase_of(spec, x),
            "index": spec.index, "value": value, "located": located,
            "position": float(k + _frac(ys[k], ys[k + 1], y_e, prob.wts)), "_y": y_e}
    if kind == "existence":
        # a turning point: the branch exists above the value if the fold is a minimum of p
        p_k, p_k1 = ys[k][-1], ys[k + 1][-1]
        above = p_k > y_e[-1] - 1e-15 and p_k1 > y_e[-1] - 1e-15
        out = []
        phases = ("in", "out") if spec.name == "P(m,1,0)" else (None,)
        for ph in phases:
            out.append({**base, "phase": ph, "kind": "existence",
                        "becomes": "exists" if above else "gone"})
        return out
    if kind.startswith("admissibility"):
        return [{**base, "kind": "admissibility", "face": kind.split("_")[1],
                 "becomes": "admissible" if d["admissible"][hi_side] else "inadmissible"}]
    spectral = bool(np.all(np.abs(d["multipliers"][hi_side]) < 1))
    if kind == "torus":
        # a complex pair through the unit circle: complex at both ends, one inside, one outside
        # (otherwise a real pair with lam_i lam_j = 1, a neutral saddle: no bifurcation)
        mods = []
        for j in (before, after):
            z = d["multipliers"][j]
            cp = z[np.abs(z.imag) > 1e-9 * np.maximum(1.0, np.abs(z))]
            mods.append(np.abs(cp[0]) if len(cp) else np.nan)
        if not (np.isfinite(mods[0]) and np.isfinite(mods[1]) and (mods[0] - 1) * (mods[1] - 1) < 0):
            return None
    return [{**base, "kind": kind, "becomes": "stable" if spectral else "unstable",
             "multipliers": [complex(z) for z in ev[np.argsort(-np.abs(ev))]]}]


def _frac(ya, yb, ye, wts):
    den = np.sum(wts * (yb - ya) ** 2)
    return float(np.clip(np.sum(wts * (ye - ya) * (yb - ya)) / den, 0, 1)) if den > 0 else 0.0


# ------------------------------------------------------------------------------------------
# Branch switching at a period doubling.

def _switch(prob: _Problem, ev: dict, deadline: float, points: int) -> Branch | None:
    """Follow the doubled branch born at the period doubling ``ev`` (module docstring)."""
    spec = prob.spec
    p = ev["value"]
    # the event point again (it was located on the parent branch)
    yk = ev["_y"]
    x = yk[:-1].reshape(spec.n, 3)
    par = prob.par(p)
    legs = _legs_jacobians(par, spec, x)
    mono = np.eye(3)
    for leg in legs:
        mono = leg @ mono
    lam, vec = np.linalg.eig(mono)
    i = int(np.argmin(np.abs(lam + 1)))
    v = np.real(vec[:, i])
    dspec = spec.doubled()
    xd = np.concatenate([x, x + np.array([spec.m, 0.0, 0.0])])
    # the perturbation of every impact state: v after impact 0, propagated, and -v one period on
    dx = [v]
    for leg in legs[:-1]:
        dx.append(leg @ dx[-1])
    dx = np.array(dx)
    direction = np.concatenate([dx, -dx]).ravel()
    dprob = _Problem(prob.al, dspec, prob.lo, prob.hi)
    y0 = np.concatenate([xd.ravel(), [yk[-1]]])
    d = np.concatenate([direction, [0.0]])
    d = d / np.sqrt(np.sum(dprob.wts * d * d))
    h_nom = 3.0 / points
    y1 = None
    for h in (0.5 * h_nom, 0.1 * h_nom, 0.02 * h_nom, 0.004 * h_nom):
        y1, _ = dprob.correct(y0 + h * d, d, s_target=h, y_ref=y0)
        if y1 is not None and np.max(np.abs(_asym(dspec, y1))) > 1e-3 * h:
            break
        y1 = None
    if y1 is None:
        return None
    t1 = dprob.tangent(y1, d)
    graze = _grazing_stop(dprob)

    def stop(y_a, y_b):
        got = graze(y_a, y_b)
        if got is not None:
            return got
        # back on the undoubled orbit (a second period doubling closes the bubble)
        if np.dot(_asym(dspec, y_a), _asym(dspec, y_b)) < 0:
            y_m = _locate_between(dprob, y_a, y_b, lambda y: _asym(dspec, y)[0])
            return "merged", None if y_m is None else np.asarray(y_m, float)
        return None

    ys, ts, reason = _march(dprob, y1, t1, max(2, points), h_nom, deadline, stop)
    return _finish(dprob, [y0] + ys, [d] + ts, reason, "period_doubling", deadline)


def _asym(dspec, y):
    n = dspec.n // 2
    x = y[:-1].reshape(dspec.n, 3)
    return (x[n:, 0] - x[:n, 0] - dspec.m / 2)


def start_state(branch: Branch, i: int) -> dict:
    """State {phi, psi, z} at the first integer time after impact 0 of the orbit at point i of
    ``branch``, to start a simulation on it (as :func:`solver.orbits.orbit_start`), with the
    model there. Z = M - eta w (from the definitions of w and M)."""
    from ..orbits.flight import phi_psi
    spec = branch.spec
    x = branch.states[i]
    par = branch.diagnostics["_pars"][i]
    tau, w, mom = (float(v) for v in x[0])
    face = float(spec.faces[0]) * float(par.beta)
    u_next = (x[1, 0] if spec.n > 1 else tau + spec.m) - tau
    u = float(np.ceil(tau) - tau)
    k = 0
    while u > u_next and k + 1 < spec.n:   # a later impact comes before the integer time
        _, thd, _, mom = flight(par, tau, w, mom, u_next)
        t1 = float(x[k + 1, 0])
        w, mom, tau = float(x[k + 1, 1]), float(mom), t1
        k += 1
        face = float(spec.faces[k]) * float(par.beta)
        u = float(np.ceil(tau) - tau)
        u_next = (x[k + 1, 0] if k + 1 < spec.n else x[0, 0] + spec.m) - tau
    phi, psi, _ = phi_psi(par, face, tau, w, mom, u)
    _, thd, _, mom_u = flight(par, tau, w, mom, u)
    return {"phi": float(phi), "psi": float(psi), "z": float(mom_u - par.eta * thd)}
