"""Compiled loops over speed cells of many designs: the same point values and interval enclosures
as :func:`solver.envelope.core._point` and :func:`solver.envelope.core._enclose` (the numpy
reference, whose formulas and derivation the core module's docstring gives), fused per cell so
that 10^5 designs x 30 cells cost no array temporaries. tests/test_envelope_core.py::
test_compiled_kernels_equal_the_numpy_reference checks them against each other (rel. 1e-13).

No fastmath: the enclosures rely on IEEE arithmetic as written.
"""

from __future__ import annotations

import math

import numba
import numpy as np

W2 = (2.0 * math.pi) ** 2
PAD = 1e-12


@numba.njit(cache=True, inline="always")
def _mul(alo, ahi, blo, bhi):
    p0, p1, p2, p3 = alo * blo, alo * bhi, ahi * blo, ahi * bhi
    return min(min(p0, p1), min(p2, p3)), max(max(p0, p1), max(p2, p3))


@numba.njit(cache=True, inline="always")
def _sq(alo, ahi):
    lo2, hi2 = alo * alo, ahi * ahi
    if alo <= 0.0 <= ahi:
        return 0.0, max(lo2, hi2)
    return min(lo2, hi2), max(lo2, hi2)


@numba.njit(cache=True, inline="always")
def _scale(c, alo, ahi):
    x, y = c * alo, c * ahi
    return min(x, y), max(x, y)


@numba.njit(cache=True, inline="always")
def _pad(lo, hi):
    w = PAD * (abs(lo) + abs(hi))
    return lo - w, hi + w


@numba.njit(cache=True, inline="always")
def _div_pos(alo, ahi, blo, bhi):
    q0, q1, q2, q3 = alo / blo, alo / bhi, ahi / blo, ahi / bhi
    return min(min(q0, q1), min(q2, q3)), max(max(q0, q1), max(q2, q3))


@numba.njit(cache=True, inline="always")
def _uu(ulo, uhi):
    f0, f1 = ulo * (1.0 - ulo), uhi * (1.0 - uhi)
    hi = 0.25 if (ulo <= 0.5 <= uhi) else max(f0, f1)
    return min(f0, f1), hi


@numba.njit(cache=True, inline="always")
def _slope(fa, fb, w, L, U):
    """core._slope_bounds for one cell (lo, hi); (-inf, inf) when [L, U] is not finite."""
    if not (math.isfinite(L) and math.isfinite(U)):
        return -np.inf, np.inf
    d = U - L if U > L else 1.0
    x = min(max((fa - fb + U * w) / d, 0.0), w)
    y = min(max((fb - fa - L * w) / d, 0.0), w)
    lo = min(min(max(fa, fb - U * w), max(fa + L * w, fb)), max(fa + L * x, fb - U * (w - x)))
    hi = max(max(min(fa, fb - L * w), min(fa + U * w, fb)), min(fa + U * y, fb - L * (w - y)))
    tol = 1e-12 * (abs(fa) + abs(fb) + abs(L * w) + abs(U * w))
    return lo - tol, hi + tol


@numba.njit(cache=True)
def tighten(idx, ta, tb, lga, ga, lgb, gb, p, lk0, ld0, a1c, b1, c1, px, qx, py, qy, lz, out):
    """core._tighten: the natural enclosures of :func:`enclose` intersected with the slope
    bounds from the end values, into out[i, 0:6]."""
    enclose(idx, ta, tb, lga, lgb, p, lk0, ld0, a1c, b1, c1, px, qx, py, qy, lz, True, out)
    for i in range(idx.size):
        w = tb[i] - ta[i]
        s0, s1 = _slope(ga[i], gb[i], w, out[i, 4], out[i, 5])
        g0, g1 = max(out[i, 2], s0), min(out[i, 3], s1)
        out[i, 2], out[i, 3] = g0, g1
        l0, l1 = _slope(lga[i], lgb[i], w, g0, g1)
        out[i, 0] = max(out[i, 0], min(l0, min(lga[i], lgb[i])))
        out[i, 1] = min(out[i, 1], max(l1, max(lga[i], lgb[i])))


@numba.njit(cache=True)
def points(idx, t, p, lk0, ld0, a1c, b1, c1, px, qx, py, qy, lz, second, out):
    """ln g, G (and G' when ``second``) at t[i] of design idx[i] into out[i, 0:3]."""
    for i in range(idx.size):
        j = idx[i]
        pm1 = p[j] - 1.0
        lk = lk0[j] - 2.0 * t[i]
        ldd = ld0[j] + 2.0 * pm1 * t[i]
        k, d = math.exp(lk), math.exp(ldd)
        a = (2.0 * k - a1c[j]) + b1[j] * d
        c = k - c1[j]
        s = W2 * a * a + 4.0 * d * c * c
        pp = px[j] + qx[j] * d
        qq = py[j] + qy[j] * d
        out[i, 0] = lz[j] + ldd - 2.0 * lk + math.log(s) - math.log(pp) - math.log(qq)
        a1 = -4.0 * k + 2.0 * pm1 * b1[j] * d
        s1 = 2.0 * W2 * a * a1 + 8.0 * pm1 * d * c * c - 16.0 * k * d * c
        ux, uy = qx[j] * d / pp, qy[j] * d / qq
        r = s1 / s
        out[i, 1] = 2.0 * p[j] + 2.0 + r - 2.0 * pm1 * (ux + uy)
        if second:
            a2 = 8.0 * k + 4.0 * pm1 * pm1 * b1[j] * d
            s2 = (2.0 * W2 * (a1 * a1 + a * a2) + 16.0 * pm1 * pm1 * d * c * c
                  - 64.0 * pm1 * k * d * c + 32.0 * k * d * c + 32.0 * k * k * d)
            out[i, 2] = s2 / s - r * r - 4.0 * pm1 * pm1 * (ux * (1 - ux) + uy * (1 - uy))


@numba.njit(cache=True)
def enclose(idx, ta, tb, lga, lgb, p, lk0, ld0, a1c, b1, c1, px, qx, py, qy, lz, second, out):
    """Enclosures over [ta[i], tb[i]] of ln g, G (and G' when ``second``) into out[i, 0:6]
    (lo, hi pairs); exactly the operations of core._enclose."""
    inf = np.inf
    for i in range(idx.size):
        j = idx[i]
        pm1 = p[j] - 1.0
        klo, khi = math.exp(lk0[j] - 2.0 * tb[i]), math.exp(lk0[j] - 2.0 * ta[i])
        da, db = math.exp(ld0[j] + 2.0 * pm1 * ta[i]), math.exp(ld0[j] + 2.0 * pm1 * tb[i])
        dlo, dhi = min(da, db), max(da, db)
        alo = 2.0 * klo - a1c[j] + b1[j] * dlo
        ahi = 2.0 * khi - a1c[j] + b1[j] * dhi
        clo, chi = klo - c1[j], khi - c1[j]
        a2lo, a2hi = _sq(alo, ahi)
        c2lo, c2hi = _sq(clo, chi)
        dc2lo, dc2hi = dlo * c2lo, dhi * c2hi
        slo = (W2 * a2lo + 4.0 * dc2lo) * (1.0 - PAD)
        shi = (W2 * a2hi + 4.0 * dc2hi) * (1.0 + PAD)
        pplo, pphi = px[j] + qx[j] * dlo, px[j] + qx[j] * dhi
        qqlo, qqhi = py[j] + qy[j] * dlo, py[j] + qy[j] * dhi
        lin_a = lz[j] + (ld0[j] + 2.0 * pm1 * ta[i]) - 2.0 * (lk0[j] - 2.0 * ta[i])
        lin_b = lz[j] + (ld0[j] + 2.0 * pm1 * tb[i]) - 2.0 * (lk0[j] - 2.0 * tb[i])
        lg_lo = (min(lin_a, lin_b) + (math.log(slo) if slo > 0.0 else -inf)
                 - math.log(pphi) - math.log(qqhi))
        lg_hi = max(lin_a, lin_b) + math.log(shi) - math.log(pplo) - math.log(qqlo)
        tol = 1e-12 * (1.0 + abs(lg_lo))
        out[i, 0] = min(lg_lo - tol, min(lga[i], lgb[i]))
        out[i, 1] = max(lg_hi + tol, max(lga[i], lgb[i]))
        # G
        x0, x1 = _scale(-4.0, klo, khi)
        y0, y1 = _scale(2.0 * pm1 * b1[j], dlo, dhi)
        a1lo, a1hi = x0 + y0, x1 + y1
        kdlo, kdhi = klo * dlo, khi * dhi
        kdclo, kdchi = _mul(kdlo, kdhi, clo, chi)
        m0, m1 = _mul(alo, ahi, a1lo, a1hi)
        u0, u1 = _scale(2.0 * W2, m0, m1)
        v0, v1 = _scale(8.0 * pm1, dc2lo, dc2hi)
        w0, w1 = _scale(-16.0, kdclo, kdchi)
        s1lo, s1hi = _pad(u0 + v0 + w0, u1 + v1 + w1)
        zero = not (slo > 0.0)
        if zero:
            rlo, rhi = -inf, inf
        else:
            rlo, rhi = _div_pos(s1lo, s1hi, slo, shi)
        uxlo, uxhi = qx[j] * dlo / pplo, qx[j] * dhi / pphi
        uylo, uyhi = qy[j] * dlo / qqlo, qy[j] * dhi / qqhi
        e0, e1 = _scale(-2.0 * pm1, uxlo + uylo, uxhi + uyhi)
        g0, g1 = _pad(rlo + e0, rhi + e1)
        out[i, 2] = g0 + 2.0 * p[j] + 2.0
        out[i, 3] = g1 + 2.0 * p[j] + 2.0
        if not second:
            continue
        # G'
        x0, x1 = _scale(8.0, klo, khi)
        y0, y1 = _scale(4.0 * pm1 * pm1 * b1[j], dlo, dhi)
        a2lo_, a2hi_ = x0 + y0, x1 + y1
        q0, q1 = _sq(a1lo, a1hi)
        n0, n1 = _mul(alo, ahi, a2lo_, a2hi_)
        t0, t1 = _scale(2.0 * W2, q0 + n0, q1 + n1)
        v0, v1 = _scale(16.0 * pm1 * pm1, dc2lo, dc2hi)
        w0, w1 = _scale(32.0 - 64.0 * pm1, kdclo, kdchi)
        z0, z1 = _scale(32.0, klo * kdlo, khi * kdhi)
        s2lo, s2hi = _pad(t0 + v0 + w0 + z0, t1 + v1 + w1 + z1)
        if zero:
            sslo, sshi = -inf, inf
        else:
            sslo, sshi = _div_pos(s2lo, s2hi, slo, shi)
        rr0, rr1 = _sq(rlo, rhi)
        f0, f1 = _uu(uxlo, uxhi)
        h0, h1 = _uu(uylo, uyhi)
        e0, e1 = _scale(-4.0 * pm1 * pm1, f0 + h0, f1 + h1)
        out[i, 4], out[i, 5] = _pad(sslo - rr1 + e0, sshi - rr0 + e1)
