"""Compiled scan for the exact extremes of Phi over many P(m,1,0) flights (numba).

The mathematics is that of :func:`solver.orbits.flight_extremes` (the numpy reference, kept and
cross-checked in tests/test_orbits.py), done per flight in a compiled loop so that only the
extrema that can matter are refined:

1. Psi and Psi' are tabulated on ``grid_per_rev`` points per revolution (Phi at the ends of
   bracketing cells only, its eccentric term from the tabulated cos 2 pi (tau0 + u)).
   A sign change of Psi across a cell brackets one extremum of Phi; a cell where Psi' changes
   sign while Psi heads for zero may hide a pair (split by locating the extremum of Psi).
2. Pruning (derived here): on a cell [a, b] of width h, |Phi''| = |Psi'| <= K with
   K = |a lam_X| + |q lam_Y| + 4 pi^2 eps (Theta'' is a sum of two decaying exponentials, so its
   terms are largest at u = 0), hence Phi >= min(Phi(a), Phi(b)) - K h^2 / 8 on the cell
   (Phi minus its chord is >= -K (x - a)(b - x) / 2). A bracket of a minimum whose lower bound is
   above the smallest minimum found so far cannot hold the flight's minimum and is not refined;
   likewise for the maxima. A grid value of a bracket of one minimum bounds that minimum from
   above, so the first threshold is already tight. A relative slack of 1e-12 on the bound covers
   rounding in the tabulated Phi (refining one bracket too many costs time, never accuracy).
3. Every surviving bracket is refined by safeguarded Newton (bisection fallback) on the exact
   flight, started from the root of the cubic Hermite interpolant of the tabulated Psi, Psi'
   and stopped once the correction just applied is <= XTOL; Phi is evaluated there with the
   cancellation-free forms of :mod:`solver.orbits` (phi2 by its series).

Flight (module docstring of :mod:`solver.orbits`), u = time since the impact at tau0::

    Psi(u)  = w + a (1 - e^{-lam_X u}) + q (1 - e^{-lam_Y u}) - 2 pi eps sin 2 pi (tau0 + u)
    Psi'(u) = a lam_X e^{-lam_X u} + q lam_Y e^{-lam_Y u} - 4 pi^2 eps cos 2 pi (tau0 + u)
    Phi(u)  = phi0 + w u + (a lam_X phi2(lam_X u) + q lam_Y phi2(lam_Y u)) u^2
              - 2 eps sin(pi (2 tau0 + u)) sin(pi u)

with p, q the shaft speeds after the impact and a = w0_X - p.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

TWO_PI = 2.0 * math.pi
#: Stop a root of Psi once the Newton correction just applied is below this [rev]: Newton is
#: quadratic there, so the root is then known to ~1e-13 and Phi, stationary at it, to ~K 1e-26.
XTOL = 1e-5
_INV_FACT = np.array([1.0 / math.factorial(k) for k in range(24)])


@nb.njit(cache=True)
def _phi2(z):
    """(e^{-z} - 1 + z) / z^2 (solver.orbits.phi2, scalar): series below |z| = 1."""
    az = abs(z)
    if az < 0.05:
        acc = 0.0
        for n in range(8, -1, -1):
            acc = acc * (-z) + _INV_FACT[n + 2]
        return acc
    if az < 1.0:
        acc = 0.0
        for n in range(18, -1, -1):
            acc = acc * (-z) + _INV_FACT[n + 2]
        return acc
    return (math.expm1(-z) + z) / (z * z)


@nb.njit(cache=True)
def _psi(u, w, a, q, lx, ly, e2, tau0):
    """(Psi, Psi') on the exact flight."""
    mx, my = math.expm1(-lx * u), math.expm1(-ly * u)
    arg = TWO_PI * (tau0 + u)
    psi = w - a * mx - q * my - e2 * math.sin(arg)
    dpsi = a * lx * (1.0 + mx) + q * ly * (1.0 + my) - TWO_PI * e2 * math.cos(arg)
    return psi, dpsi


@nb.njit(cache=True)
def _dpsi(u, a, q, lx, ly, e2, tau0):
    """(Psi', Psi'') on the exact flight."""
    ex, ey = math.exp(-lx * u), math.exp(-ly * u)
    arg = TWO_PI * (tau0 + u)
    d1 = a * lx * ex + q * ly * ey - TWO_PI * e2 * math.cos(arg)
    d2 = -a * lx * lx * ex - q * ly * ly * ey + TWO_PI * TWO_PI * e2 * math.sin(arg)
    return d1, d2


@nb.njit(cache=True)
def _phi(u, phi0, w, a, q, lx, ly, eps, tau0):
    """Phi on the exact flight (cancellation-free, as solver.orbits.phi_psi)."""
    dth = w * u + (a * lx * _phi2(lx * u) + q * ly * _phi2(ly * u)) * u * u
    ecc = -2.0 * eps * math.sin(math.pi * (2.0 * tau0 + u)) * math.sin(math.pi * u)
    return phi0 + dth + ecc


@nb.njit(cache=True)
def _hermite_start(lo, hi, f0, d0, f1, d1):
    """Root in (lo, hi) of the cubic Hermite interpolant of f from f and its derivative at both
    ends (f0, f1 of opposite signs), by a few Newton steps on the cubic from the secant point;
    NaN if they leave the cell. Only a starting point (error ~h^4 times the ratio of the fourth
    to the first derivative), it saves one exact evaluation in the refinement."""
    hh = hi - lo
    m0, m1 = d0 * hh, d1 * hh
    t = f0 / (f0 - f1)
    for _ in range(4):
        t2 = t * t
        t3 = t2 * t
        p = ((2 * t3 - 3 * t2 + 1) * f0 + (t3 - 2 * t2 + t) * m0 + (3 * t2 - 2 * t3) * f1
             + (t3 - t2) * m1)
        dp = ((6 * t2 - 6 * t) * f0 + (3 * t2 - 4 * t + 1) * m0 + (6 * t - 6 * t2) * f1
              + (3 * t2 - 2 * t) * m1)
        if dp == 0.0:
            return math.nan
        t -= p / dp
        if not 0.0 < t < 1.0:
            return math.nan
    return lo + t * hh


@nb.njit(cache=True)
def _refine(which, lo, hi, flo, fhi, w, a, q, lx, ly, e2, tau0, xtol, x0):
    """Root in [lo, hi] of Psi (which = 0) or Psi' (which = 1), f(lo), f(hi) of opposite signs:
    start at x0 if inside (else the secant point), Newton kept in the shrinking bracket,
    bisection when it leaves it; stops when the Newton correction just applied is <= xtol or the
    bracket <= 1e-13 (the rule of solver.orbits._refine_roots, which uses xtol = 1e-9)."""
    x = 0.5 * (lo + hi)
    if min(lo, hi) < x0 < max(lo, hi):
        x = x0
    elif fhi != flo:
        xs = lo - flo * (hi - lo) / (fhi - flo)
        if math.isfinite(xs) and min(lo, hi) < xs < max(lo, hi):
            x = xs
    la, ha, fla = lo, hi, flo
    for _ in range(60):
        if which == 0:
            fx, dfx = _psi(x, w, a, q, lx, ly, e2, tau0)
        else:
            fx, dfx = _dpsi(x, a, q, lx, ly, e2, tau0)
        if (fx > 0) == (fla > 0) and (fx < 0) == (fla < 0):
            la, fla = x, fx
        else:
            ha = x
        step = fx / dfx if dfx != 0.0 else math.inf
        xn = x - step
        lo_b, hi_b = min(la, ha), max(la, ha)
        if fx == 0.0:
            break
        if not math.isfinite(xn) or xn < lo_b or xn > hi_b:
            xn = 0.5 * (la + ha)   # bisection: not a converged step, whatever its size
            done = hi_b - lo_b <= 1e-13
        else:
            done = abs(step) <= xtol or hi_b - lo_b <= 1e-13
        x = xn
        if done:
            break
    return x


@nb.njit(cache=True)
def _extremes(eta, lx, ly, w0x, ep, f0, t0, wi, mom, d, n, stx, sty, ch, sh,
              us, ps, ds, fs, cos_, kind, lbm, ubm):
    """(min_phi, max_phi) of one flight on n grid points: the smallest interior local minimum of
    Phi (+inf if none) and the largest interior local maximum (-inf if none), with the step
    factors exp(-lam_X h), exp(-lam_Y h), cos 2 pi h, sin 2 pi h (h = d / (n - 1)) precomputed
    by the caller; us..ubm are work arrays."""
    p = 0.5 * (mom + (1 - eta) * wi)
    q = 0.5 * (mom - (1 + eta) * wi)
    a = w0x - p
    e2 = TWO_PI * ep
    kb = abs(a * lx) + abs(q * ly) + TWO_PI * TWO_PI * ep
    h = d / (n - 1)
    # tabulate Psi, Psi' by recurrences (exp and rotation by one step; the absolute error
    # grows ~k ulp, harmless for bracketing: every bracket is refined on the exact flight)
    ex, ey = 1.0, 1.0
    sn, cs = math.sin(TWO_PI * t0), math.cos(TWO_PI * t0)
    c0 = cs
    alx, qly, e22 = a * lx, q * ly, TWO_PI * e2
    for k in range(n):
        us[k] = h * k
        ps[k] = wi + a * (1.0 - ex) + q * (1.0 - ey) - e2 * sn
        ds[k] = alx * ex + qly * ey - e22 * cs
        fs[k] = math.nan
        cos_[k] = cs
        ex *= stx
        ey *= sty
        sn, cs = sn * ch + cs * sh, cs * ch - sn * sh
    us[n - 1] = d
    slack = 1e-12 * (abs(f0) + ep + abs(wi) * d + (abs(a * lx) + abs(q * ly)) * d * d)
    pad = kb * h * h / 8.0 + slack
    best_min = math.inf    # upper bound on (then value of) the smallest interior minimum
    best_max = -math.inf
    for c in range(n - 1):
        pa, pb = ps[c], ps[c + 1]
        na, nb_ = pa < 0, pb < 0
        if na and not nb_:
            kind[c] = 1
        elif nb_ and not na:
            kind[c] = 2
        elif ds[c] * ds[c + 1] < 0 and pa * ds[c] < 0:
            kind[c] = 3
        else:
            kind[c] = 0
            continue
        # Phi (exact form) only at the ends of bracketing cells
        for k in (c, c + 1):
            if math.isnan(fs[k]):
                u = us[k]
                fs[k] = (f0 + wi * u + (alx * _phi2(lx * u) + qly * _phi2(ly * u)) * u * u
                         + ep * (cos_[k] - c0))
        lo_f, hi_f = min(fs[c], fs[c + 1]), max(fs[c], fs[c + 1])
        lbm[c] = lo_f - pad
        ubm[c] = hi_f + pad
        if kind[c] == 1:
            best_min = min(best_min, lo_f)
        elif kind[c] == 2:
            best_max = max(best_max, hi_f)
    # refine the minima, most promising first, while a bracket can still beat the best
    found_min, found_max = math.inf, -math.inf
    for sign in (1.0, -1.0):
        while True:
            sel, key = -1, math.inf
            for c in range(n - 1):
                kc = kind[c]
                if sign > 0 and (kc == 1 or kc == 3):
                    b = lbm[c]
                    if b < key and b < best_min:
                        sel, key = c, b
                elif sign < 0 and (kc == 2 or kc == 3):
                    b = -ubm[c]
                    if b < key and -b > best_max:
                        sel, key = c, b
            if sel < 0:
                break
            c = sel
            lo, hi, pa, pb = us[c], us[c + 1], ps[c], ps[c + 1]
            kc = kind[c]
            if sign > 0:
                lbm[c] = math.inf
            else:
                ubm[c] = -math.inf
            if kc == 3:
                # a possible hidden pair: the extremum of Psi inside decides
                ext = _refine(1, lo, hi, ds[c], ds[c + 1], wi, a, q, lx, ly, e2, t0, XTOL, math.nan)
                pe = _psi(ext, wi, a, q, lx, ly, e2, t0)[0]
                if (pe > 0) == (pa > 0) and (pe < 0) == (pa < 0):
                    kind[c] = 0     # no sign change: no extremum of Phi in this cell
                    continue
                # - + - : a minimum in [lo, ext] and a maximum in [ext, hi]; + - + reverse
                want_first = (pa < 0) == (sign > 0)
                if want_first:
                    r = _refine(0, lo, ext, pa, pe, wi, a, q, lx, ly, e2, t0, XTOL, math.nan)
                else:
                    r = _refine(0, ext, hi, pe, pb, wi, a, q, lx, ly, e2, t0, XTOL, math.nan)
                if lbm[c] == math.inf and ubm[c] == -math.inf:
                    kind[c] = 0
            else:
                r = _refine(0, lo, hi, pa, pb, wi, a, q, lx, ly, e2, t0, XTOL,
                            _hermite_start(lo, hi, pa, ds[c], pb, ds[c + 1]))
            if 0.0 < r < d:
                val = _phi(r, f0, wi, a, q, lx, ly, ep, t0)
                if sign > 0:
                    found_min = min(found_min, val)
                    best_min = min(best_min, val)
                else:
                    found_max = max(found_max, val)
                    best_max = max(best_max, val)
    return found_min, found_max


@nb.njit(cache=True)
def _work(n):
    return (np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n),
            np.empty(n, np.int64), np.empty(n), np.empty(n))


@nb.njit(cache=True)
def _xcothx_minus_1(x):
    """g(x) = x coth x - 1 (solver.orbits.xcothx_minus_1, scalar): the series of
    (x cosh x - sinh x) / sinh x below |x| = 1, all of whose terms are positive."""
    ax = abs(x)
    if ax == 0.0:
        return 0.0
    if ax >= 1.0:
        return ax / math.tanh(ax) - 1.0
    x2 = ax * ax
    term = ax * x2 / 3.0
    num = term
    for n in range(2, 14):
        term = term * x2 * (2 * n) / ((2 * n - 2) * (2 * n) * (2 * n + 1))
        num += term
    return num / math.sinh(ax)


@nb.njit(cache=True)
def pm10_table(delta, beta, eps, eta, zeta, m_max, grid_per_rev):
    """Every P(m,1,0) orbit, m = 1..m_max, of each model: the arithmetic of
    solver.orbits.pm10_orbits (whose docstrings derive it), one compiled pass per model.

    Returns arg, sigma (..., 2: in, out phase; NaN where it does not exist), v, w_post,
    mom_post (per m) and min_phi, max_phi (..., 2) as solver.orbits.flight_extremes defines them.
    """
    nm = delta.size
    arg = np.empty((nm, m_max))
    sigma = np.full((nm, m_max, 2), np.nan)
    vel = np.empty((nm, m_max))
    w_post = np.empty((nm, m_max))
    mom_post = np.empty((nm, m_max))
    mn = np.full((nm, m_max, 2), np.nan)
    mx = np.full((nm, m_max, 2), np.nan)
    us, ps, ds, fs, cos_, kind, lbm, ubm = _work(int(math.ceil(m_max * grid_per_rev)) + 1)
    # every period m has the same grid step h = m / (ceil(m g) + 1 - 1) (= 1/g for integer g)
    ns = np.empty(m_max, np.int64)
    hs = np.empty(m_max)
    for j in range(m_max):
        ns[j] = int(math.ceil((j + 1.0) * grid_per_rev)) + 1
        hs[j] = (j + 1.0) / (ns[j] - 1)
    for i in range(nm):
        d, b, ep, et, ze = delta[i], beta[i], eps[i], eta[i], zeta[i]
        lx, ly = d * (1 + ze) / (1 + et), d * (1 - ze) / (1 - et)
        w0x = 2 * TWO_PI / (1 + ze)
        h_prev, stx, sty, ch, sh = -1.0, 1.0, 1.0, 1.0, 0.0
        for j in range(m_max):
            m = j + 1.0
            rhs = -((1 - ze) * _xcothx_minus_1(0.5 * lx * m)
                    + (1 + ze) * _xcothx_minus_1(0.5 * ly * m)) / (1 + ze)
            ar = rhs / ep if ep > 0 else -math.inf
            v = TWO_PI * m * d * (1 - ze) / (1 - et * et)
            kk = -TWO_PI * m * d * (1 - ze)
            p = w0x + kk / (-math.expm1(-lx * m) * (1 + et))
            q = -kk / ((1 - et) * -math.expm1(-ly * m))
            arg[i, j] = ar
            vel[i, j] = v
            w_post[i, j] = -v + TWO_PI * rhs
            mom_post[i, j] = (1 + et) * p + (1 - et) * q
            if not abs(ar) <= 1.0:
                continue
            asn = math.asin(ar) / TWO_PI
            s_in = asn - math.floor(asn)
            if s_in >= 1.0:
                s_in -= 1.0
            s_out = 0.5 - asn
            sigma[i, j, 0] = s_in
            sigma[i, j, 1] = s_out
            h = hs[j]
            if h != h_prev:
                h_prev = h
                stx, sty = math.exp(-lx * h), math.exp(-ly * h)
                ch, sh = math.cos(TWO_PI * h), math.sin(TWO_PI * h)
            for k in range(2):
                mn[i, j, k], mx[i, j, k] = _extremes(
                    et, lx, ly, w0x, ep, b, sigma[i, j, k], w_post[i, j], mom_post[i, j], m,
                    ns[j], stx, sty, ch, sh, us, ps, ds, fs, cos_, kind, lbm, ubm)
    return arg, sigma, vel, w_post, mom_post, mn, mx


# ------------------------------------------------------------------------------------------
# P(1,1,1): the cycle of solver.orbits._p111_cycle, compiled (that numpy form is the reference).

@nb.njit(cache=True)
def _flight(eta, lx, ly, w0x, w, mom, u):
    """solver.orbits.flight, scalar: (dTheta, Theta', M) at time u after an impact."""
    p = 0.5 * (mom + (1 - eta) * w)
    q = 0.5 * (mom - (1 + eta) * w)
    a = w0x - p
    zx, zy = lx * u, ly * u
    ex, ey = math.exp(-zx), math.exp(-zy)
    dth = w * u + (a * lx * _phi2(zx) + q * ly * _phi2(zy)) * u * u
    # (1 - e^-z) / z with its limit 1 at z = 0 (solver.orbits.phi1)
    p1x = -math.expm1(-zx) / zx if zx != 0.0 else 1.0
    p1y = -math.expm1(-zy) / zy if zy != 0.0 else 1.0
    thd = w + (a * lx * p1x + q * ly * p1y) * u
    mom_u = (1 + eta) * (w0x - a * ex) + (1 - eta) * q * ey
    return dth, thd, mom_u


@nb.njit(cache=True)
def _impact(eps, tau, w_pre, r):
    """solver.orbits.impact: Psi_post = -r Psi_pre, in the relative shaft speed."""
    edot = -TWO_PI * eps * math.sin(TWO_PI * tau)
    return -r * w_pre - (1 + r) * edot


@nb.njit(cache=True)
def _cycle(eta, lx, ly, w0x, eps, sa, ua, w, mom, r):
    sb, ub = sa + ua, 1.0 - ua
    _, thd, mb = _flight(eta, lx, ly, w0x, w, mom, ua)
    wb = _impact(eps, sb, thd, r)
    _, thd2, ma = _flight(eta, lx, ly, w0x, wb, mb, ub)
    return _impact(eps, sa + 1.0, thd2, r), ma


@nb.njit(cache=True)
def p111_cycle(eta, lx, ly, w0x, eps, beta, sa, ua, r):
    """solver.orbits._p111_cycle for one model (scalars) over arrays sa, ua: the periodic
    post-impact states (w_a, m_a, w_b, m_b) and the residuals of (25), (26), shape (n, 2)."""
    n = sa.size
    st = np.empty((4, n))
    res = np.empty((n, 2))
    for i in range(n):
        s, u = sa[i], ua[i]
        w00, m00 = 0.0, 4 * math.pi
        c_w, c_m = _cycle(eta, lx, ly, w0x, eps, s, u, w00, m00, r)
        x_w, x_m = _cycle(eta, lx, ly, w0x, eps, s, u, w00 + 1.0, m00, r)
        y_w, y_m = _cycle(eta, lx, ly, w0x, eps, s, u, w00, m00 + 1.0, r)
        a_ww, a_mw = x_w - c_w, x_m - c_m
        a_wm, a_mm = y_w - c_w, y_m - c_m
        rw = c_w - a_wm * m00
        rm = c_m - a_mm * m00
        det = (1 - a_ww) * (1 - a_mm) - a_wm * a_mw
        w_a = ((1 - a_mm) * rw + a_wm * rm) / det
        m_a = (a_mw * rw + (1 - a_ww) * rm) / det
        sb = s + u
        dth_a, thd_a, m_b = _flight(eta, lx, ly, w0x, w_a, m_a, u)
        w_b = _impact(eps, sb, thd_a, r)
        dth_b, _, _ = _flight(eta, lx, ly, w0x, w_b, m_b, 1.0 - u)
        dc = math.cos(TWO_PI * sb) - math.cos(TWO_PI * s)
        st[0, i], st[1, i], st[2, i], st[3, i] = w_a, m_a, w_b, m_b
        res[i, 0] = 2 * beta + dth_a + eps * dc
        res[i, 1] = -2 * beta + dth_b - eps * dc
    return st, res


@nb.njit(cache=True)
def flight_extremes_many(eta, lx, ly, w0x, eps, phi0, tau0, w, mom, dur, grid_per_rev):
    """(min_phi, max_phi) of arbitrary flights (arrays, one flight per entry) by the compiled
    scan of pm10_table (same grid rule: ceil(d g) + 1 points, pruning, exact refinement); the
    semantics of solver.orbits.flight_extremes: +inf / -inf when there is no interior extremum."""
    n = phi0.size
    mn = np.empty(n)
    mx = np.empty(n)
    nmax = 2
    for i in range(n):
        nmax = max(nmax, int(math.ceil(dur[i] * grid_per_rev)) + 1)
    us, ps, ds, fs, cos_, kind, lbm, ubm = _work(nmax)
    for i in range(n):
        ni = max(2, int(math.ceil(dur[i] * grid_per_rev)) + 1)
        h = dur[i] / (ni - 1)
        stx, sty = math.exp(-lx[i] * h), math.exp(-ly[i] * h)
        ch, sh = math.cos(TWO_PI * h), math.sin(TWO_PI * h)
        mn[i], mx[i] = _extremes(eta[i], lx[i], ly[i], w0x[i], eps[i], phi0[i], tau0[i], w[i],
                                 mom[i], dur[i], ni, stx, sty, ch, sh, us, ps, ds, fs, cos_, kind,
                                 lbm, ubm)
    return mn, mx
