"""The silent state along speed: drag law, the model at each speed, the exact worst point and the
exact rattle speeds, vectorised over designs.

Drag law and the model at speed N (derived from model.py's reduction)
---------------------------------------------------------------------
A design given at its own speed N0 = ``speed_rpm`` runs at N with T_p = 60/N and each drag
coefficient scaled as c_i(N) = c_i (N/N0)^p (p = 0 viscous drag, p = -1 constant drag torque,
p = 1 drag torque growing with N^2). With s = N/N0 and t = ln s::

    delta(N) = delta0 s^(p - 1),   kappa(N) = kappa0 s^-2,   beta, epsilon, eta, zeta unchanged

(zeta is unchanged because both drags scale alike; epsilon = e/r because the eccentricity e [m]
is a mounting offset). Checked against ``Design(...).to_model()`` at each speed in
tests/test_envelope_core.py::test_speed_models_match_the_design_at_that_speed.

The curve and its derivatives in t (derived: see tests/test_envelope_core.py::
test_log_derivatives_match_finite_differences and ::test_interval_enclosures_contain_the_curve)
-----------------------------------------------------------------------------------------------
From solver/plc.py's exact closed form, with w = 2 pi and D = delta^2::

    g = epsilon_crit^2 = (1 - zeta)^2 D / kappa^2 * S / (P Q)
    S = w^2 A^2 + 4 D C^2,  A = 2 kappa - w^2 (1 - eta^2) + D (1 - zeta^2),  C = kappa - w^2 (1 - eta zeta)
    P = w^2 (1 + eta)^2 + (1 + zeta)^2 D,  Q = w^2 (1 - eta)^2 + (1 - zeta)^2 D

S > 0 always (A = C = 0 would need w^2 ((eta - zeta)^2 + 1 - zeta^2) = -D (1 - zeta^2) < 0), so
g is analytic in t. With kappa' = -2 kappa, D' = 2 (p - 1) D::

    G  = d ln g / dt = 2 p + 2 + S'/S - 2 (p - 1) (u_x + u_y),   u_x = (1+zeta)^2 D / P, u_y = (1-zeta)^2 D / Q
    G' = S''/S - (S'/S)^2 - 4 (p - 1)^2 (u_x (1 - u_x) + u_y (1 - u_y))
    S'  = 2 w^2 A A1 + 8 (p - 1) D C^2 - 16 kappa D C,           A1 = A' = -4 kappa + 2 (p - 1) (1 - zeta^2) D
    S'' = 2 w^2 (A1^2 + A A2) + 16 (p-1)^2 D C^2 - 64 (p-1) kappa D C + 32 kappa D C + 32 kappa^2 D,
          A2 = A1' = 8 kappa + 4 (p - 1)^2 (1 - zeta^2) D

The dip: A = 0 (the mesh resonance 2 kappa = w^2 (1 - eta^2) - D (1 - zeta^2), i.e. kappa near
2 pi^2 (1 - eta^2)) leaves S = 4 D C^2, so epsilon_crit falls to O(delta^2) over a speed band of
relative width O(delta): a grid of speeds steps over it.

Exact global minimum and complete level crossings (the proof)
-------------------------------------------------------------
On a cell [t_a, t_b] of log-speed, kappa and D are monotone in t, so (kappa, D) lies in the box
[kappa(t_b), kappa(t_a)] x [min D, max D]. Interval arithmetic over that box (A is increasing in
both, every other operation is an interval sum, product, square or quotient by a positive
interval) encloses ln g, G and G' on the cell. Branch and bound over cells, all designs at once:

- minimum: a cell is dropped when its lower bound of ln g exceeds the best value already
  evaluated (no lower point inside), or when 0 is outside its G enclosure (g monotone: its
  minimum is an end, already evaluated). A cell whose G' enclosure excludes 0 holds at most one
  stationary point; if G < 0 < G at its ends that point is a local minimum and is located by a
  bracketed Newton-bisection on G to full precision. Every other cell is split. When no cell is
  left, every point of the range lies in a dropped cell or a located minimum, so the smallest
  candidate (range ends, located minima) is the global minimum.
- level crossings (margin = 1, i.e. ln g = 2 ln epsilon): a cell is dropped when the level is
  outside its ln g enclosure; a cell whose G enclosure excludes 0 is monotone and holds a crossing
  exactly when its ends straddle the level (located by bracketed Newton-bisection on
  ln g - level); every other cell is split. Every crossing is found.

Intervals are evaluated in floating point and widened by a relative 1e-12 (the rounding of a
dozen operations is ~1e-15). A cell narrower than ``T_MIN_WIDTH`` that still cannot be decided is
a degenerate point (a double root of G or a tangency of the level): its ends stand for it (the
value there differs from the cell's by O(width^3) at a double root).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import DomainError
from ..model import Design, Model, as_model
from ..plc import epsilon_crit
from . import kernel

W = 2.0 * np.pi
W2 = W * W
#: Accepted speeds [rpm] and drag exponents.
SPEED_RANGE = (1.0, 1e6)
EXPONENT_RANGE = (-3.0, 3.0)
#: Cells per design at the start of the branch and bound, and the split factor.
INITIAL_CELLS = 4
#: Split factors of a cell that cannot be decided: the minimum search (a few cells per design
#: reach the dip) and the crossing search (wide cells around each crossing; measured best).
SPLIT = 16
SPLIT_CROSSING = 4
#: Narrowest cell in t = ln(N/N0) before it counts as a degenerate point.
T_MIN_WIDTH = 1e-13
#: Relative widening of every interval enclosure (floating-point rounding).
PAD = 1e-12
MAX_LEVELS = 40


# ---------------------------------------------------------------------------------------------
# The drag law and the model at each speed.

def drag_scale(speed_rpm, design_speed_rpm, exponent):
    """c_i(N) / c_i = (N / N0)^p [-] (the drag law)."""
    return (np.asarray(speed_rpm, float) / np.asarray(design_speed_rpm, float)) ** np.asarray(exponent, float)


def design_at_speed(design: Design, speed_rpm, exponent: float = 0.0) -> Design:
    """The design run at ``speed_rpm`` with the drag law of ``exponent`` (vectorised over speeds)."""
    f = drag_scale(speed_rpm, design.speed_rpm, exponent)
    return design.replace(damping_x=np.asarray(design.damping_x) * f,
                          damping_y=np.asarray(design.damping_y) * f,
                          speed_rpm=np.asarray(speed_rpm, float))


def models_along_speed(design: Design, speed_rpm, exponent: float = 0.0) -> Model:
    """The paper's model at each speed [rpm] (array): T_p = 60/N, drag c_i (N/N0)^p."""
    return design_at_speed(design, speed_rpm, exponent).to_model()


def eccentricity_crit_at(design: Design, speed_rpm, exponent: float = 0.0):
    """eccentricity_crit(N) = epsilon_crit(model(N)) r [m], exact (solver.plc), vectorised."""
    return epsilon_crit(models_along_speed(design, speed_rpm, exponent)) * np.asarray(design.pitch_radius)


def check_speed_range(lo, hi, field: str = "speed_rpm") -> None:
    """A speed range must be finite, lo < hi, inside [1, 1e6] rpm (vectorised)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    for name, v in ((f"{field}[0]", lo), (f"{field}[1]", hi)):
        bad = ~np.isfinite(v)
        if np.any(bad):
            raise DomainError(name, float(v[bad].flat[0]) if v.ndim else float(v), "must be a finite number")
    bad = ~(lo < hi)
    if np.any(bad):
        i = np.flatnonzero(np.broadcast_to(bad, np.broadcast(lo, hi).shape))[0]
        pair = [float(np.broadcast_to(lo, bad.shape).flat[i]), float(np.broadcast_to(hi, bad.shape).flat[i])]
        raise DomainError(field, pair, "must be increasing and non-empty: speed_rpm[0] < speed_rpm[1]")
    bad = ~((lo >= SPEED_RANGE[0]) & (hi <= SPEED_RANGE[1]))
    if np.any(bad):
        i = np.flatnonzero(np.broadcast_to(bad, np.broadcast(lo, hi).shape))[0]
        pair = [float(np.broadcast_to(lo, bad.shape).flat[i]), float(np.broadcast_to(hi, bad.shape).flat[i])]
        raise DomainError(field, pair, f"must lie in [{SPEED_RANGE[0]:g}, {SPEED_RANGE[1]:g}] rpm")


def check_exponent(p, field: str = "drag_law.exponent") -> None:
    p = np.asarray(p, float)
    bad = ~((p >= EXPONENT_RANGE[0]) & (p <= EXPONENT_RANGE[1]))
    if np.any(bad):
        raise DomainError(field, float(p[bad].flat[0]) if p.ndim else float(p),
                          f"must lie in [{EXPONENT_RANGE[0]:g}, {EXPONENT_RANGE[1]:g}]")


# ---------------------------------------------------------------------------------------------
# Per-design constants of the curve in t = ln(N / N0).

@dataclass(frozen=True)
class _Law:
    """Constants of ln g(t) per design (1-d arrays of one length)."""

    n0: np.ndarray      # design speed [rpm]
    p: np.ndarray       # drag exponent
    lk0: np.ndarray     # ln kappa0
    ld0: np.ndarray     # ln D0 = 2 ln delta0
    a1: np.ndarray      # w^2 (1 - eta^2)
    b1: np.ndarray      # 1 - zeta^2
    c1: np.ndarray      # w^2 (1 - eta zeta)
    px: np.ndarray      # w^2 (1 + eta)^2
    qx: np.ndarray      # (1 + zeta)^2
    py: np.ndarray      # w^2 (1 - eta)^2
    qy: np.ndarray      # (1 - zeta)^2
    lz: np.ndarray      # ln (1 - zeta)^2
    radius: np.ndarray  # pitch radius [m]

    @classmethod
    def of(cls, design: Design, exponent) -> "_Law":
        m = design.to_model()
        arrs = np.broadcast_arrays(*(np.atleast_1d(np.asarray(x, float)) for x in (
            design.speed_rpm, exponent, m.kappa, m.delta, m.eta, m.zeta, design.pitch_radius)))
        n0, p, k0, d0, eta, zeta, r = (a.ravel() for a in arrs)
        return cls(n0=n0, p=p, lk0=np.log(k0), ld0=2.0 * np.log(d0), a1=W2 * ((1 - eta) * (1 + eta)),
                   b1=(1 - zeta) * (1 + zeta), c1=W2 * (1 - eta * zeta), px=W2 * (1 + eta) ** 2,
                   qx=(1 + zeta) ** 2, py=W2 * (1 - eta) ** 2, qy=(1 - zeta) ** 2,
                   lz=2.0 * np.log1p(-zeta), radius=r)

    def take(self, idx) -> "_Law":
        return _Law(**{k: getattr(self, k)[idx] for k in self.__dataclass_fields__})


def _c(x):
    """A C-contiguous float64 array (one compiled signature per kernel, loaded from the cache)."""
    return np.ascontiguousarray(x, dtype=np.float64)


def _i(x):
    return np.ascontiguousarray(x, dtype=np.int64)


def _arrays(law: _Law) -> tuple:
    return tuple(_c(a) for a in (law.p, law.lk0, law.ld0, law.a1, law.b1, law.c1, law.px, law.qx,
                                 law.py, law.qy, law.lz))


def _pt(law: _Law, idx, t, second: bool = False):
    """(ln g, G[, G']) at t[i] of design idx[i]: the compiled form of :func:`_point`."""
    out = np.empty((idx.size, 3))
    kernel.points(_i(idx), _c(t), *_arrays(law), bool(second), out)
    return (out[:, 0], out[:, 1], out[:, 2]) if second else (out[:, 0], out[:, 1])


def _enc(law: _Law, idx, ta, tb, lga, lgb, second: bool = True):
    """Enclosures of ln g, G (and G') over the cells: the compiled form of :func:`_enclose`."""
    out = np.empty((idx.size, 6))
    kernel.enclose(_i(idx), _c(ta), _c(tb), _c(lga), _c(lgb), *_arrays(law), bool(second), out)
    return (out[:, 0], out[:, 1]), (out[:, 2], out[:, 3]), (out[:, 4], out[:, 5])


def _slope_bounds(fa, fb, w, slope):
    """Bounds of f over a cell of width w from its end values and an enclosure [L, U] of f'.

    For x in [0, w]: f(a + x) >= m(x) = max(fa + L x, fb - U (w - x)) and
    f(a + x) <= M(x) = min(fa + U x, fb - L (w - x)). m is convex and piecewise linear with one
    kink (where its lines cross), so its minimum over [0, w] is at 0, at w or at the kink;
    likewise the maximum of the concave M. Exact for a linear f; second order in w where the
    natural interval extension is first order.
    """
    lo_s, hi_s = slope
    ok = np.isfinite(lo_s) & np.isfinite(hi_s)
    L = np.where(ok, lo_s, 0.0)
    U = np.where(ok, hi_s, 0.0)

    def m(x):
        return np.maximum(fa + L * x, fb - U * (w - x))

    def M(x):
        return np.minimum(fa + U * x, fb - L * (w - x))
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        d = np.where(U > L, U - L, 1.0)
        x = np.clip((fa - fb + U * w) / d, 0.0, w)    # fa + L x = fb - U (w - x)
        y = np.clip((fb - fa - L * w) / d, 0.0, w)    # fa + U y = fb - L (w - y)
        zero = np.zeros_like(w)
        lo = np.minimum(np.minimum(m(zero), m(w)), m(x))
        hi = np.maximum(np.maximum(M(zero), M(w)), M(y))
    # widen by the rounding of the end values (relative 1e-12, as the natural enclosures)
    tol = 1e-12 * (np.abs(fa) + np.abs(fb) + np.abs(L * w) + np.abs(U * w))
    return np.where(ok, lo - tol, -np.inf), np.where(ok, hi + tol, np.inf)


def _tighten(law: _Law, idx, ta, tb, lga, ga, lgb, gb):
    """Enclosures of ln g, G, G' over the cells: the natural interval extensions intersected
    with the slope bounds from the exact end values (compiled: kernel.tighten; the numpy form
    is :func:`_tighten_reference`)."""
    out = np.empty((idx.size, 6))
    kernel.tighten(_i(idx), _c(ta), _c(tb), _c(lga), _c(ga), _c(lgb), _c(gb), *_arrays(law), out)
    return (out[:, 0], out[:, 1]), (out[:, 2], out[:, 3]), (out[:, 4], out[:, 5])


def _tighten_reference(law: _Law, idx, ta, tb, lga, ga, lgb, gb):
    """numpy form of :func:`_tighten` (the reference the compiled one is tested against)."""
    lgi, g1, g2 = _enc(law, idx, ta, tb, lga, lgb)
    w = tb - ta
    s_lo, s_hi = _slope_bounds(ga, gb, w, g2)
    g1 = (np.maximum(g1[0], s_lo), np.minimum(g1[1], s_hi))
    l_lo, l_hi = _slope_bounds(lga, lgb, w, g1)
    lgi = (np.maximum(lgi[0], np.minimum(l_lo, np.minimum(lga, lgb))),
           np.minimum(lgi[1], np.maximum(l_hi, np.maximum(lga, lgb))))
    return lgi, g1, g2


def _point(law: _Law, t, derivative: int = 1):
    """ln g, G = d ln g/dt and (derivative=2) G' at t (arrays aligned with law)."""
    pm1 = law.p - 1.0
    lk = law.lk0 - 2.0 * t
    ldd = law.ld0 + 2.0 * pm1 * t
    k, d = np.exp(lk), np.exp(ldd)
    a = (2.0 * k - law.a1) + law.b1 * d
    c = k - law.c1
    s = W2 * a * a + 4.0 * d * c * c
    pp = law.px + law.qx * d
    qq = law.py + law.qy * d
    lg = law.lz + ldd - 2.0 * lk + np.log(s) - np.log(pp) - np.log(qq)
    a1 = -4.0 * k + 2.0 * pm1 * law.b1 * d
    s1 = 2.0 * W2 * a * a1 + 8.0 * pm1 * d * c * c - 16.0 * k * d * c
    ux, uy = law.qx * d / pp, law.qy * d / qq
    r = s1 / s
    g1 = 2.0 * law.p + 2.0 + r - 2.0 * pm1 * (ux + uy)
    if derivative < 2:
        return lg, g1
    a2 = 8.0 * k + 4.0 * pm1 * pm1 * law.b1 * d
    s2 = (2.0 * W2 * (a1 * a1 + a * a2) + 16.0 * pm1 * pm1 * d * c * c - 64.0 * pm1 * k * d * c
          + 32.0 * k * d * c + 32.0 * k * k * d)
    g2 = s2 / s - r * r - 4.0 * pm1 * pm1 * (ux * (1 - ux) + uy * (1 - uy))
    return lg, g1, g2


# --- interval arithmetic on (lo, hi) pairs --------------------------------------------------

def _imul(a, b):
    p = (a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1])
    return np.minimum(np.minimum(p[0], p[1]), np.minimum(p[2], p[3])), \
        np.maximum(np.maximum(p[0], p[1]), np.maximum(p[2], p[3]))


def _isq(a):
    lo2, hi2 = a[0] * a[0], a[1] * a[1]
    return np.where((a[0] <= 0) & (a[1] >= 0), 0.0, np.minimum(lo2, hi2)), np.maximum(lo2, hi2)


def _iscale(c, a):
    x, y = c * a[0], c * a[1]
    return np.minimum(x, y), np.maximum(x, y)


def _iadd(*xs):
    return sum(x[0] for x in xs), sum(x[1] for x in xs)


def _idiv_pos(a, b):
    """a / b for b > 0."""
    q = (a[0] / b[0], a[0] / b[1], a[1] / b[0], a[1] / b[1])
    return np.minimum(np.minimum(q[0], q[1]), np.minimum(q[2], q[3])), \
        np.maximum(np.maximum(q[0], q[1]), np.maximum(q[2], q[3]))


def _pad(a):
    w = PAD * (np.abs(a[0]) + np.abs(a[1]))
    return a[0] - w, a[1] + w


def _enclose(law: _Law, ta, tb, lga, lgb):
    """Enclosures over [ta, tb] of ln g (lo, hi), G (lo, hi) and G' (lo, hi)."""
    pm1 = law.p - 1.0
    k = (np.exp(law.lk0 - 2.0 * tb), np.exp(law.lk0 - 2.0 * ta))
    da, db = np.exp(law.ld0 + 2.0 * pm1 * ta), np.exp(law.ld0 + 2.0 * pm1 * tb)
    d = (np.minimum(da, db), np.maximum(da, db))
    a = (2.0 * k[0] - law.a1 + law.b1 * d[0], 2.0 * k[1] - law.a1 + law.b1 * d[1])
    c = (k[0] - law.c1, k[1] - law.c1)
    a2_, c2_ = _isq(a), _isq(c)
    dc2 = (d[0] * c2_[0], d[1] * c2_[1])
    # S >= 0 term by term: widen it relatively, so that its lower bound stays >= 0
    s = ((W2 * a2_[0] + 4.0 * dc2[0]) * (1.0 - PAD), (W2 * a2_[1] + 4.0 * dc2[1]) * (1.0 + PAD))
    pp = (law.px + law.qx * d[0], law.px + law.qx * d[1])
    qq = (law.py + law.qy * d[0], law.py + law.qy * d[1])
    # ln D - 2 ln kappa is linear in t: its range is spanned by the ends
    lin_a = law.lz + (law.ld0 + 2.0 * pm1 * ta) - 2.0 * (law.lk0 - 2.0 * ta)
    lin_b = law.lz + (law.ld0 + 2.0 * pm1 * tb) - 2.0 * (law.lk0 - 2.0 * tb)
    with np.errstate(divide="ignore"):
        lg_lo = np.minimum(lin_a, lin_b) + np.log(s[0]) - np.log(pp[1]) - np.log(qq[1])
    lg_hi = np.maximum(lin_a, lin_b) + np.log(s[1]) - np.log(pp[0]) - np.log(qq[0])
    tol = 1e-12 * (1.0 + np.abs(lg_lo))
    lg_lo = np.minimum(lg_lo - tol, np.minimum(lga, lgb))
    lg_hi = np.maximum(lg_hi + tol, np.maximum(lga, lgb))
    a1 = _iadd(_iscale(-4.0, k), _iscale(2.0 * pm1 * law.b1, d))
    kd = (k[0] * d[0], k[1] * d[1])
    kdc = _imul(kd, c)
    s1 = _pad(_iadd(_iscale(2.0 * W2, _imul(a, a1)), _iscale(8.0 * pm1, dc2), _iscale(-16.0, kdc)))
    with np.errstate(divide="ignore", invalid="ignore"):
        r = _idiv_pos(s1, s)
    zero = ~(s[0] > 0)   # S's enclosure reaches 0: no bound on S'/S from this cell
    r = (np.where(zero, -np.inf, r[0]), np.where(zero, np.inf, r[1]))
    ux = (law.qx * d[0] / pp[0], law.qx * d[1] / pp[1])     # increasing in D
    uy = (law.qy * d[0] / qq[0], law.qy * d[1] / qq[1])
    g1 = _pad(_iadd(r, _iscale(-2.0 * pm1, _iadd(ux, uy))))
    g1 = (g1[0] + 2.0 * law.p + 2.0, g1[1] + 2.0 * law.p + 2.0)
    a2 = _iadd(_iscale(8.0, k), _iscale(4.0 * pm1 * pm1 * law.b1, d))
    s2 = _pad(_iadd(_iscale(2.0 * W2, _iadd(_isq(a1), _imul(a, a2))), _iscale(16.0 * pm1 * pm1, dc2),
                    _iscale(32.0 - 64.0 * pm1, kdc), _iscale(32.0, (k[0] * kd[0], k[1] * kd[1]))))

    def uu(u):  # u (1 - u), concave with its maximum 1/4 at u = 1/2
        f0, f1 = u[0] * (1 - u[0]), u[1] * (1 - u[1])
        return np.minimum(f0, f1), np.where((u[0] <= 0.5) & (u[1] >= 0.5), 0.25, np.maximum(f0, f1))

    rr = _isq(r)
    with np.errstate(divide="ignore", invalid="ignore"):
        s2s = _idiv_pos(s2, s)
    s2s = (np.where(zero, -np.inf, s2s[0]), np.where(zero, np.inf, s2s[1]))
    g2 = _pad(_iadd(s2s, (-rr[1], -rr[0]), _iscale(-4.0 * pm1 * pm1, _iadd(uu(ux), uu(uy)))))
    return (lg_lo, lg_hi), g1, g2


def _newton_bisect(f, a, b, fa, fb=None, iters: int = 100, xtol: float = 1e-15):
    """Roots of f in brackets [a, b] (arrays) with sign(f(a)) = sign(fa) != sign(f(b)).

    ``f(sel, x)`` gives (value, derivative) of the roots ``sel`` (indices) at ``x``. Newton steps
    that stay inside the bracket, bisection otherwise; started at the secant point when f(b) is
    given; each iteration evaluates only the roots not converged yet.
    """
    a, b = a.astype(float), b.astype(float)
    x = 0.5 * (a + b)
    if fb is not None:
        with np.errstate(divide="ignore", invalid="ignore"):
            xs = a - fa * (b - a) / (fb - fa)
        x = np.where(np.isfinite(xs) & (xs > a) & (xs < b), xs, x)
    sa = np.sign(fa)
    sel = np.arange(x.size)
    for _ in range(iters):
        xi, ai, bi = x[sel], a[sel], b[sel]
        fx, dfx = f(sel, xi)
        hit = fx == 0
        left = np.sign(fx) == sa[sel]
        ai = np.where(left | hit, xi, ai)
        bi = np.where(left & ~hit, bi, xi)
        with np.errstate(divide="ignore", invalid="ignore"):
            xn = xi - fx / dfx
        ok = np.isfinite(xn) & (xn > ai) & (xn < bi)
        xn = np.where(hit, xi, np.where(ok, xn, 0.5 * (ai + bi)))
        # converged: the bracket or a Newton step (quadratic: the next would be far smaller)
        small = xtol * (1.0 + np.abs(xi))
        done = hit | ((bi - ai) <= small) | (ok & (np.abs(xn - xi) <= 1e3 * small))
        x[sel], a[sel], b[sel] = xn, ai, bi
        sel = sel[~done]
        if sel.size == 0:
            break
    return x


def _split_cells(idx, ta, tb, k):
    """Each cell [ta, tb] into k equal cells (kept grouped by design)."""
    frac = np.arange(k + 1) / k
    edges = ta[:, None] + (tb - ta)[:, None] * frac[None, :]
    edges[:, -1] = tb
    return np.repeat(idx, k), edges[:, :-1].ravel(), edges[:, 1:].ravel()


#: Cell edges seeded around the predicted dip: t* +- width * SEED_RATIO^j, j < SEED_STEPS.
SEED_RATIO = 32.0
SEED_STEPS = 3


def _dip_estimate(law: _Law):
    """Predicted centre t* and half-width of the resonance dip (speeds the search only).

    A(t*) = 0 from 2 kappa0 e^(-2t) + (1 - zeta^2) D0 e^(2(p-1)t) = w^2 (1 - eta^2), started at the
    stiff-drag estimate kappa = w^2 (1 - eta^2)/2 with two Newton steps; half-width where
    w |A| = 2 delta |C|, |A| ~ |A1| |t - t*|.
    """
    pm1 = law.p - 1.0
    t = 0.5 * (law.lk0 - np.log(0.5 * law.a1))
    for _ in range(2):
        k, d = np.exp(law.lk0 - 2.0 * t), np.exp(law.ld0 + 2.0 * pm1 * t)
        a = (2.0 * k - law.a1) + law.b1 * d
        a1 = -4.0 * k + 2.0 * pm1 * law.b1 * d
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(a1 != 0, a / a1, 0.0)
        t = t - np.clip(np.nan_to_num(step), -1.0, 1.0)
    k, d = np.exp(law.lk0 - 2.0 * t), np.exp(law.ld0 + 2.0 * pm1 * t)
    a1 = -4.0 * k + 2.0 * pm1 * law.b1 * d
    with np.errstate(divide="ignore", invalid="ignore"):
        half = 2.0 * np.sqrt(d) * np.abs(k - law.c1) / (W * np.abs(a1))
    return t, np.where(np.isfinite(half) & (half > 0), half, 1e-3)


def _initial_cells(law: _Law, t_lo, t_hi, k, which=None):
    """k equal cells per design plus edges clustered geometrically around the predicted dip,
    with ln g and G at their ends: (idx, ta, tb, lga, ga, lgb, gb), cells grouped by design.

    ``which`` (design indices) restricts the cells to those designs. The seeding only makes the
    branch and bound shorter; completeness never depends on it.
    """
    which = np.arange(t_lo.size) if which is None else which
    lo, hi = t_lo[which], t_hi[which]
    frac = np.arange(k + 1) / k
    uniform = lo[:, None] + (hi - lo)[:, None] * frac[None, :]
    tc, half = _dip_estimate(law.take(which))
    steps = half[:, None] * SEED_RATIO ** np.arange(SEED_STEPS)[None, :]
    seeded = np.concatenate([tc[:, None] - steps, tc[:, None], tc[:, None] + steps], axis=1)
    edges = np.sort(np.concatenate([uniform, np.clip(seeded, lo[:, None], hi[:, None])], axis=1), axis=1)
    edges[:, 0], edges[:, -1] = lo, hi
    owner = np.broadcast_to(which[:, None], edges.shape)
    lg, g = _pt(law, owner.ravel(), edges.ravel())      # each edge once
    lg, g = lg.reshape(edges.shape), g.reshape(edges.shape)
    live = edges[:, 1:] > edges[:, :-1]
    return (owner[:, 1:][live], edges[:, :-1][live], edges[:, 1:][live],
            lg[:, :-1][live], g[:, :-1][live], lg[:, 1:][live], g[:, 1:][live])


# ---------------------------------------------------------------------------------------------
# The exact worst point and the exact rattle speeds.

@dataclass(frozen=True)
class WorstPoint:
    """Global minimum of eccentricity_crit (equivalently of the margin) over a speed range.

    Attributes (arrays over designs)
    ----------
    speed_rpm : speed of the minimum [rpm]
    eccentricity_crit : eccentricity_crit there [m] (solver.plc.epsilon_crit of that model times r)
    cells : cells the branch and bound examined (the certificate's size)
    stationary : number of interior local minima located
    """

    speed_rpm: np.ndarray
    eccentricity_crit: np.ndarray
    cells: np.ndarray
    stationary: np.ndarray


def _law_and_range(design: Design, speed_lo, speed_hi, exponent):
    check_speed_range(speed_lo, speed_hi)
    check_exponent(exponent)
    law = _Law.of(design, exponent)
    n = law.n0.size
    lo = np.broadcast_to(np.asarray(speed_lo, float), (n,)) if np.ndim(speed_lo) <= 1 else np.ravel(speed_lo)
    hi = np.broadcast_to(np.asarray(speed_hi, float), (n,)) if np.ndim(speed_hi) <= 1 else np.ravel(speed_hi)
    return law, np.log(lo / law.n0), np.log(hi / law.n0), lo, hi


def worst_point(design: Design, speed_lo, speed_hi, exponent=0.0, initial_cells: int = INITIAL_CELLS) -> WorstPoint:
    """The exact global minimum of eccentricity_crit(N) over [speed_lo, speed_hi] [rpm].

    Vectorised over designs: ``design`` may hold arrays (n designs), the range and ``exponent``
    broadcast against them. Proof of the global minimum: module docstring (branch and bound on
    interval enclosures of ln g, G and G', then Newton-bisection on G in cells with one
    stationary point).

    Returns a :class:`WorstPoint` of arrays of shape (n,) (a scalar design gives shape (1,)).
    """
    law, t_lo, t_hi, n_lo, n_hi = _law_and_range(design, speed_lo, speed_hi, exponent)
    n = law.n0.size
    every = np.arange(n)
    lg_lo_end = _pt(law, every, t_lo)[0]
    lg_hi_end = _pt(law, every, t_hi)[0]
    best = np.minimum(lg_lo_end, lg_hi_end)
    best_t = np.where(lg_lo_end <= lg_hi_end, t_lo, t_hi)
    tiny_idx, tiny_t, tiny_lg = [], [], []
    idx, ta, tb, lga, ga, lgb, gb = _initial_cells(law, t_lo, t_hi, initial_cells)
    cells = np.zeros(n, int)
    stationary = np.zeros(n, int)
    cand_idx, cand_a, cand_b, cand_fa, cand_fb = [], [], [], [], []
    for _level in range(MAX_LEVELS):
        if idx.size == 0:
            break
        np.add.at(cells, idx, 1)
        # every evaluated end bounds the minimum from above (the prune); the minimum itself is
        # at a range end or a stationary point, located below
        np.minimum.at(best, idx, np.minimum(lga, lgb))
        lgi, g1, g2 = _tighten(law, idx, ta, tb, lga, ga, lgb, gb)
        keep = (lgi[0] <= best[idx]) & (g1[0] <= 0) & (g1[1] >= 0)
        unique = keep & ((g2[0] > 0) | (g2[1] < 0))
        minimum = unique & (ga < 0) & (gb > 0)
        if np.any(minimum):
            cand_idx.append(idx[minimum]); cand_a.append(ta[minimum]); cand_b.append(tb[minimum])
            cand_fa.append(ga[minimum]); cand_fb.append(gb[minimum])
        wide = (tb - ta) > T_MIN_WIDTH * (1.0 + np.abs(ta))
        split = keep & ~unique & wide
        tiny = keep & ~unique & ~wide   # degenerate stationary point: its ends stand for it
        if np.any(tiny):
            for t_end, lg_end in ((ta[tiny], lga[tiny]), (tb[tiny], lgb[tiny])):
                tiny_idx.append(idx[tiny]); tiny_t.append(t_end); tiny_lg.append(lg_end)
        if not np.any(split):
            break
        idx, ta, tb = _split_cells(idx[split], ta[split], tb[split], SPLIT)
        # ends of the new cells: cell j's right end is cell j+1's left end within one parent
        lga, ga = _pt(law, idx, ta)
        lgb = np.empty_like(lga)
        gb = np.empty_like(ga)
        lgb[:-1], gb[:-1] = lga[1:], ga[1:]
        last = np.arange(SPLIT - 1, idx.size, SPLIT)
        lgb[last], gb[last] = _pt(law, idx[last], tb[last])
    # candidates: the range ends (above), the located stationary minima, degenerate cells' ends
    best = np.minimum(lg_lo_end, lg_hi_end)
    if cand_idx or tiny_idx:
        ci = np.concatenate(cand_idx) if cand_idx else np.zeros(0, int)
        if cand_idx:
            a, b, fa = np.concatenate(cand_a), np.concatenate(cand_b), np.concatenate(cand_fa)
            x = _newton_bisect(lambda sel, t: _pt(law, ci[sel], t, True)[1:], a, b, fa,
                               np.concatenate(cand_fb))
            v = _pt(law, ci, x)[0]
            np.add.at(stationary, ci, 1)
        else:
            x = v = np.zeros(0)
        if tiny_idx:
            ci = np.concatenate([ci] + tiny_idx)
            x = np.concatenate([x] + tiny_t)
            v = np.concatenate([v] + tiny_lg)
        order = np.lexsort((v, ci))
        first = np.ones(order.size, bool)
        first[1:] = ci[order][1:] != ci[order][:-1]
        j, vv, xx = ci[order][first], v[order][first], x[order][first]
        better = vv < best[j]
        best[j[better]], best_t[j[better]] = vv[better], xx[better]
    speed = np.where(best_t == t_lo, n_lo, np.where(best_t == t_hi, n_hi,
                                                    np.clip(law.n0 * np.exp(best_t), n_lo, n_hi)))
    ecc = _ecc_crit_at_speed(design, speed, law.p)
    return WorstPoint(speed_rpm=speed, eccentricity_crit=ecc, cells=cells, stationary=stationary)


def _ecc_crit_at_speed(design: Design, speed, p):
    """solver.plc's exact eccentricity_crit [m] of design i at speed[i] (arrays (n,))."""
    d = {k: np.ravel(np.broadcast_to(np.asarray(v, float), speed.shape)) for k, v in design.as_dict().items()}
    f = (speed / d["speed_rpm"]) ** p
    dd = Design(**{**d, "damping_x": d["damping_x"] * f, "damping_y": d["damping_y"] * f, "speed_rpm": speed})
    return epsilon_crit(dd.to_model()) * d["pitch_radius"]


def level_crossings(design: Design, speed_lo, speed_hi, eccentricity, exponent=0.0,
                    initial_cells: int = INITIAL_CELLS, worst_eccentricity_crit=None):
    """Every speed where eccentricity_crit(N) = eccentricity (margin = 1) in the range [rpm].

    Complete by the branch and bound of the module docstring; each crossing located by
    Newton-bisection on ln g - 2 ln(e / r) to full precision (far inside 1e-10 relative).
    ``worst_eccentricity_crit`` (the designs' exact minima, e.g. from :func:`worst_point`) skips
    the designs with e below it: there eccentricity_crit > e at every speed, no crossing.
    Returns (design index, speed [rpm], direction) arrays sorted by design then speed;
    direction +1 where the margin rises through 1 as speed increases, -1 where it falls.
    """
    law, t_lo, t_hi, n_lo, n_hi = _law_and_range(design, speed_lo, speed_hi, exponent)
    n = law.n0.size
    e = np.ravel(np.broadcast_to(np.asarray(eccentricity, float), (n,)))
    with np.errstate(divide="ignore"):
        level = 2.0 * np.log(e / law.radius)
    alive = np.isfinite(level)
    if worst_eccentricity_crit is not None:
        alive &= ~(e < np.ravel(worst_eccentricity_crit))
    idx, ta, tb, lga, ga, lgb, gb = _initial_cells(law, t_lo, t_hi, initial_cells, np.flatnonzero(alive))
    out_i, out_a, out_b, out_fa, out_fb = [], [], [], [], []
    for _level in range(MAX_LEVELS):
        if idx.size == 0:
            break
        lv = level[idx]
        lgi, g1, _ = _tighten(law, idx, ta, tb, lga, ga, lgb, gb)
        keep = (lgi[0] <= lv) & (lgi[1] >= lv)
        mono = keep & ((g1[0] > 0) | (g1[1] < 0))
        cross = mono & (np.sign(lga - lv) != np.sign(lgb - lv)) & (lga != lv)
        if np.any(cross):
            out_i.append(idx[cross]); out_a.append(ta[cross]); out_b.append(tb[cross])
            out_fa.append(lga[cross] - lv[cross]); out_fb.append(lgb[cross] - lv[cross])
        # an end exactly on the level is a crossing of the cell that starts there
        split = keep & ~mono & ((tb - ta) > T_MIN_WIDTH * (1.0 + np.abs(ta)))
        if not np.any(split):
            break
        idx, ta, tb = _split_cells(idx[split], ta[split], tb[split], SPLIT_CROSSING)
        lga, ga = _pt(law, idx, ta)
        lgb = np.empty_like(lga)
        gb = np.empty_like(ga)
        lgb[:-1], gb[:-1] = lga[1:], ga[1:]
        last = np.arange(SPLIT_CROSSING - 1, idx.size, SPLIT_CROSSING)
        lgb[last], gb[last] = _pt(law, idx[last], tb[last])
    if not out_i:
        return np.zeros(0, int), np.zeros(0), np.zeros(0, int)
    ci = np.concatenate(out_i)
    a, b, fa = np.concatenate(out_a), np.concatenate(out_b), np.concatenate(out_fa)
    lvc = level[ci]
    x = _newton_bisect(lambda sel, t: (lambda r: (r[0] - lvc[sel], r[1]))(_pt(law, ci[sel], t)),
                       a, b, fa, np.concatenate(out_fb))
    direction = np.where(fa < 0, 1, -1)
    order = np.lexsort((x, ci))
    return ci[order], (law.n0[ci] * np.exp(x))[order], direction[order]


def rattle_intervals(design: Design, speed_lo, speed_hi, eccentricity, exponent=0.0):
    """Speed intervals [rpm] of one design where margin < 1 (eccentricity_crit < eccentricity).

    Built from :func:`level_crossings` and the sign of the margin at the range's low end.
    Returns a list of [lo, hi] pairs, sorted.
    """
    _, speeds, direction = level_crossings(design, speed_lo, speed_hi, eccentricity, exponent)
    lo, hi = float(speed_lo), float(speed_hi)
    rattling = float(eccentricity_crit_at(design, lo, exponent)) < eccentricity
    return intervals_from_crossings(lo, hi, rattling, speeds, direction)


def intervals_from_crossings(lo, hi, rattling_at_lo: bool, speeds, direction) -> list:
    """[lo, hi] pairs where margin < 1 from the sorted crossings and the state at the low end."""
    out, start = [], (lo if rattling_at_lo else None)
    for s, dr in zip(speeds, direction):
        if dr < 0 and start is None:        # margin falls through 1: rattle starts
            start = float(s)
        elif dr > 0 and start is not None:  # margin rises through 1: rattle ends
            out.append([start, float(s)])
            start = None
    if start is not None:
        out.append([start, hi])
    return out
