"""Certified P(1,1,1) search (compiled, numba): every root of (25)-(30) in the unit square.

Structure of the problem (derived; tests/test_p111_certified.py checks each step)
-------------------------------------------------------------------------------
For impact times sigma_A = s and sigma_B = s + u the post-impact state (w, M) (relative shaft
speed, angular momentum; solver.orbits.flight) enters every flight and impact *linearly*, and s
enters only through the eccentric terms sin 2 pi sigma, cos 2 pi sigma. Hence the two arrival
residuals of (25), (26) are exactly

    F(s, u) = alpha(u) + eps [P(u) cos 2 pi s + Q(u) sin 2 pi s]                          (*)

with alpha, P, Q in R^2 functions of u alone (test_residual_is_a_sinusoid_in_sigma_a). In the
flight of duration t after an impact, with D(t) = 1 - exp(-lam t) (per shaft) and
C = ((1 - eta) D_X + (1 + eta) D_Y) / 2, G = ((1 + eta) D_X + (1 - eta) D_Y) / 2,
H = (D_Y - D_X) / 2:

    w(t) = (1 - C) w + H M + w0_X D_X,   M(t) = (1 - eta^2) H w + (1 - G) M + (1 + eta) w0_X D_X

and an impact at tau maps w -> -w + 4 pi eps sin 2 pi tau (M kept). The periodic state
X_A = (w_A, M_A) solves A X_A = b with (flight 1 of length u, flight 2 of length 1 - u)

    A11 = C1 + C2 (1 - C1) + (1 - eta^2) H1 H2,   A22 = G1 + G2 (1 - G1) + (1 - eta^2) H1 H2
    A12 = H2 (1 - G1) - H1 (1 - C2),              A21 = (1 - eta^2) (H2 (1 - C1) - H1 (1 - G2))
    det A = eta^2 (1 - e^{-lam_X})(1 - e^{-lam_Y})
            + (1 - eta^2) (1 - e^{-lam_X u - lam_Y (1 - u)}) (1 - e^{-lam_Y u - lam_X (1 - u)}) > 0

so the fixed point always exists (det A > 0 for every u in [0, 1] and delta > 0), and every
entry is a product of the small quantities D, C, G, H formed by expm1: nothing nearly equal is
subtracted, which the former finite-difference form (1 - a_ww) did at delta ~ 1e-12 (a zero
determinant: the ZeroDivisionError of issue 15).

Certificate
-----------
alpha, P, Q and their u-derivatives are enclosed over an interval of u by interval arithmetic on
first-order jets (value and derivative intervals, every operation rounded outwards by one ulp
plus the smallest subnormal; exp/expm1/sin/cos results by two more ulps). Over a box
S x U of (s, u) this encloses F and its Jacobian J (the s-dependence of (*) is exact: the ranges
of cos and sin over S). A box is

- excluded when 0 is outside the enclosure of F_1 or F_2 over it, or when the Krawczyk image
  K = c - Y F(c) + (I - Y J(box)) (box - c) (Y ~ J(c)^{-1}) misses the box (every root in the
  box lies in K);
- certified when K lies inside the box's interior: then the box holds exactly one root, which is
  simple (Krawczyk's theorem), and Newton from its centre converges to it;
- otherwise bisected; a box that reaches the resolution floor (half-width RES_FLOOR) without
  either is kept as *unresolved*: adjacent unresolved boxes form one near-degenerate (double or
  nearly double) root, reported with near_boundary.

Boxes are tested on their inflated copy (INFLATE) so that a root on a bisection edge is still
certified (by both neighbours, then counted once: a root's K lies inside the other's box).
u runs over [0, 1] (at u = 0, F_1 = 2 beta; at u = 1, F_2 = -2 beta: no root on the edges) and s
over one period.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

TWO_PI = 2.0 * math.pi
FOUR_PI = 4.0 * math.pi
_ULP = 2.0 ** -52
_TINY = 1e-300   # a normal number: subnormal operands take the slow path
#: Half-width [rev] below which a box that is neither excluded nor certified is unresolved.
RES_FLOOR = 2e-11
#: Boxes are tested on their copy inflated by this factor about the centre.
INFLATE = 1.25
#: Most boxes examined per design before the search gives up (ConvergenceError).
MAX_BOXES = 150000
#: Most roots reported per design.
MAX_ROOTS = 32

_INV_FACT = np.array([1.0 / math.factorial(k) for k in range(24)])


# ------------------------------------------------------------------------------------------
# Outward-rounded interval arithmetic on (lo, hi) and jets (vlo, vhi, dlo, dhi).

@nb.njit(cache=True)
def _dn(x):
    return x - abs(x) * _ULP - _TINY


@nb.njit(cache=True)
def _up(x):
    return x + abs(x) * _ULP + _TINY


@nb.njit(cache=True)
def _dn3(x):   # library functions: 3 ulps
    return x - abs(x) * (3 * _ULP) - _TINY


@nb.njit(cache=True)
def _up3(x):
    return x + abs(x) * (3 * _ULP) + _TINY


@nb.njit(cache=True)
def _imul(alo, ahi, blo, bhi):
    p1, p2, p3, p4 = alo * blo, alo * bhi, ahi * blo, ahi * bhi
    return _dn(min(min(p1, p2), min(p3, p4))), _up(max(max(p1, p2), max(p3, p4)))


@nb.njit(cache=True)
def _iadd(alo, ahi, blo, bhi):
    return _dn(alo + blo), _up(ahi + bhi)


@nb.njit(cache=True)
def j_add(a, b):
    v = _iadd(a[0], a[1], b[0], b[1])
    d = _iadd(a[2], a[3], b[2], b[3])
    return (v[0], v[1], d[0], d[1])


@nb.njit(cache=True)
def j_sub(a, b):
    v = _iadd(a[0], a[1], -b[1], -b[0])
    d = _iadd(a[2], a[3], -b[3], -b[2])
    return (v[0], v[1], d[0], d[1])


@nb.njit(cache=True)
def j_mul(a, b):
    v = _imul(a[0], a[1], b[0], b[1])
    d1 = _imul(a[2], a[3], b[0], b[1])
    d2 = _imul(a[0], a[1], b[2], b[3])
    d = _iadd(d1[0], d1[1], d2[0], d2[1])
    return (v[0], v[1], d[0], d[1])


@nb.njit(cache=True)
def j_scale(c, a):
    """c * a for a float constant c (exact input)."""
    v = _imul(c, c, a[0], a[1])
    d = _imul(c, c, a[2], a[3])
    return (v[0], v[1], d[0], d[1])


@nb.njit(cache=True)
def j_const(c):
    return (c, c, 0.0, 0.0)


@nb.njit(cache=True)
def j_div_pos(a, b):
    """a / b for a jet b whose value interval is > 0: (a/b)' = (a' - (a/b) b') / b."""
    rlo, rhi = _dn(1.0 / b[1]), _up(1.0 / b[0])
    q = _imul(a[0], a[1], rlo, rhi)
    t = _imul(q[0], q[1], b[2], b[3])
    num = _iadd(a[2], a[3], -t[1], -t[0])
    d = _imul(num[0], num[1], rlo, rhi)
    return (q[0], q[1], d[0], d[1])


@nb.njit(cache=True)
def _sin_range(a, b):
    """Enclosure of sin over the angle interval [a, b] (radians, |a|, |b| <= 8)."""
    sa, sb = math.sin(a), math.sin(b)
    lo, hi = min(sa, sb), max(sa, sb)
    # maxima at pi/2 + 2 k pi, minima at -pi/2 + 2 k pi
    k = math.ceil((a - 0.5 * math.pi) / TWO_PI)
    if 0.5 * math.pi + k * TWO_PI <= b:
        hi = 1.0
    k = math.ceil((a + 0.5 * math.pi) / TWO_PI)
    if -0.5 * math.pi + k * TWO_PI <= b:
        lo = -1.0
    # the rounded angle 2 pi x is off by <= 8 * 2^-52; sin itself by an ulp
    return max(-1.0, lo - 4e-15), min(1.0, hi + 4e-15)


@nb.njit(cache=True)
def _cos_range(a, b):
    return _sin_range(a + 0.5 * math.pi, b + 0.5 * math.pi)


@nb.njit(cache=True)
def _phi2(z):
    """(e^{-z} - 1 + z) / z^2 for z >= 0 (series below 1: relative error a few ulps; the
    omitted tail is below 2^-60 relative: z^7 / 9! < 1e-26 for z < 1e-3, z^11 / 13! < 1e-24
    for z < 0.05)."""
    if z < 1e-3:
        acc = 0.0
        for n in range(6, -1, -1):
            acc = acc * (-z) + _INV_FACT[n + 2]
        return acc
    if z < 0.05:
        acc = 0.0
        for n in range(10, -1, -1):
            acc = acc * (-z) + _INV_FACT[n + 2]
        return acc
    if z < 1.0:
        acc = 0.0
        for n in range(18, -1, -1):
            acc = acc * (-z) + _INV_FACT[n + 2]
        return acc
    return (math.expm1(-z) + z) / (z * z)


@nb.njit(cache=True)
def _decay_jets(lam, t_lo, t_hi, sign):
    """Jets in u of D(t) = 1 - e^{-lam t} and I(t) = int_0^t D = lam t^2 phi2(lam t), for
    t = u (sign = +1, t in [t_lo, t_hi]) or t = 1 - u (sign = -1). Both increase with t, with
    dD/dt = lam e^{-lam t} and dI/dt = D."""
    d_lo, d_hi = -math.expm1(-lam * t_lo), -math.expm1(-lam * t_hi)
    e_lo, e_hi = lam * math.exp(-lam * t_hi), lam * math.exp(-lam * t_lo)
    i_lo = lam * t_lo * t_lo * _phi2(lam * t_lo)
    i_hi = lam * t_hi * t_hi * _phi2(lam * t_hi)
    d_lo, d_hi = max(0.0, _dn3(d_lo)), _up3(d_hi)
    e_lo, e_hi = max(0.0, _dn3(e_lo)), _up3(e_hi)
    # phi2's series and the products: 8 ulps
    i_lo = max(0.0, i_lo - abs(i_lo) * 8 * _ULP - _TINY)
    i_hi = i_hi + abs(i_hi) * 8 * _ULP + _TINY
    if sign > 0:
        return (d_lo, d_hi, e_lo, e_hi), (i_lo, i_hi, d_lo, d_hi)
    return (d_lo, d_hi, -e_hi, -e_lo), (i_lo, i_hi, -d_hi, -d_lo)


@nb.njit(cache=True)
def coef_jets(eta, lx, ly, w0x, beta, u_lo, u_hi, out):
    """Enclosures over u in [u_lo, u_hi] (0 <= u_lo <= u_hi <= 1) and of their u-derivatives,
    out[k] = (vlo, vhi, dlo, dhi), of: 0-5 alpha_1, alpha_2, P_1, P_2, Q_1, Q_2 of (*) in the
    theta = s + u/2 form; 6-8 alpha, P, Q of the search row G2; 9 c_1; 10-15 the periodic
    state's parts X0 (w, M), Xs (w, M), Xc (w, M): X_A = X0 + 4 pi eps (Xs sin + Xc cos)(2 pi theta)."""
    v_lo, v_hi = _dn(1.0 - u_hi), _up(1.0 - u_lo)
    v_lo = max(v_lo, 0.0)
    ju = (u_lo, u_hi, 1.0, 1.0)
    jv = (v_lo, v_hi, -1.0, -1.0)
    dx1, ix1 = _decay_jets(lx, u_lo, u_hi, 1.0)
    dy1, iy1 = _decay_jets(ly, u_lo, u_hi, 1.0)
    dx2, ix2 = _decay_jets(lx, v_lo, v_hi, -1.0)
    dy2, iy2 = _decay_jets(ly, v_lo, v_hi, -1.0)
    em, ep = 1.0 - eta, 1.0 + eta
    e2 = (1.0 - eta) * (1.0 + eta)
    one = j_const(1.0)
    c1 = j_scale(0.5, j_add(j_scale(em, dx1), j_scale(ep, dy1)))
    g1 = j_scale(0.5, j_add(j_scale(ep, dx1), j_scale(em, dy1)))
    h1 = j_scale(0.5, j_sub(dy1, dx1))
    c2 = j_scale(0.5, j_add(j_scale(em, dx2), j_scale(ep, dy2)))
    g2 = j_scale(0.5, j_add(j_scale(ep, dx2), j_scale(em, dy2)))
    h2 = j_scale(0.5, j_sub(dy2, dx2))
    c1m, g1m, c2m, g2m = j_sub(one, c1), j_sub(one, g1), j_sub(one, c2), j_sub(one, g2)
    hh = j_scale(e2, j_mul(h1, h2))
    a11 = j_add(j_add(c1, j_mul(c2, c1m)), hh)
    a22 = j_add(j_add(g1, j_mul(g2, g1m)), hh)
    a12 = j_sub(j_mul(h2, g1m), j_mul(h1, c2m))
    a21 = j_scale(e2, j_sub(j_mul(h2, c1m), j_mul(h1, g2m)))
    # det A in its positive closed form: exponents lam_X u + lam_Y (1 - u) are monotone in u
    dxt, dyt = -math.expm1(-lx), -math.expm1(-ly)
    k0 = _dn3(eta * eta * dxt * dyt)
    k0h = _up3(eta * eta * dxt * dyt)
    za_lo, za_hi = lx * u_lo + ly * (1.0 - u_lo), lx * u_hi + ly * (1.0 - u_hi)
    zb_lo, zb_hi = ly * u_lo + lx * (1.0 - u_lo), ly * u_hi + lx * (1.0 - u_hi)
    ea1, ea2 = -math.expm1(-za_lo), -math.expm1(-za_hi)
    eb1, eb2 = -math.expm1(-zb_lo), -math.expm1(-zb_hi)
    # d/du (1 - e^{-z}) = e^{-z} dz/du, dz/du = +-(lam_X - lam_Y)
    dl = lx - ly
    xa1, xa2 = math.exp(-za_lo) * dl, math.exp(-za_hi) * dl
    xb1, xb2 = -math.exp(-zb_lo) * dl, -math.exp(-zb_hi) * dl
    # exponent rounding: relative 4 ulps on z moves 1 - e^{-z} by <= 4 ulps relative
    pa = (_dn3(_dn3(min(ea1, ea2))), _up3(_up3(max(ea1, ea2))),
          _dn3(_dn3(min(xa1, xa2))) - abs(dl) * 1e-15, _up3(_up3(max(xa1, xa2))) + abs(dl) * 1e-15)
    pb = (_dn3(_dn3(min(eb1, eb2))), _up3(_up3(max(eb1, eb2))),
          _dn3(_dn3(min(xb1, xb2))) - abs(dl) * 1e-15, _up3(_up3(max(xb1, xb2))) + abs(dl) * 1e-15)
    det = j_add((k0, k0h, 0.0, 0.0), j_scale(e2, j_mul(pa, pb)))
    if det[0] <= 0.0:
        det = (min(det[1], 5e-324) if det[1] > 0 else 5e-324, max(det[1], 5e-324), det[2], det[3])
    # trigonometric factors of u: sin(pi u) >= 0 and cos(pi u) (decreasing) on [0, 1]
    sp_lo, sp_hi = _sin_range(math.pi * u_lo - 1e-15, math.pi * u_hi + 1e-15)
    cp_lo, cp_hi = _cos_range(math.pi * u_lo - 1e-15, math.pi * u_hi + 1e-15)
    j_sinp = (sp_lo, sp_hi, _dn(math.pi * cp_lo), _up(math.pi * cp_hi))
    j_cosp = (cp_lo, cp_hi, _dn(-math.pi * sp_hi), _up(-math.pi * sp_lo))
    # right-hand sides: b0 (no eccentricity) and the coefficients of 4 pi eps sin 2 pi theta
    # (bs) and 4 pi eps cos 2 pi theta (bc), theta = s + u / 2 the mid-time of flight 1:
    # sin 2 pi s_A - (1 - C2) sin 2 pi s_B = C2 cos(pi u) sin 2 pi theta - (2 - C2) sin(pi u) cos 2 pi theta
    b0w = j_scale(w0x, j_sub(j_mul(dx1, j_sub(c2m, j_scale(ep, h2))), dx2))
    b0m = j_scale(w0x, j_sub(j_scale(ep, j_add(j_mul(dx1, g2m), dx2)), j_scale(e2, j_mul(dx1, h2))))
    bsw = j_mul(c2, j_cosp)
    bsm = j_scale(e2, j_mul(h2, j_cosp))
    bcw = j_scale(-1.0, j_mul(j_add(one, c2m), j_sinp))
    bcm = j_scale(e2, j_mul(h2, j_sinp))
    # X = adj(A) b / det A
    x0w = j_div_pos(j_sub(j_mul(a22, b0w), j_mul(a12, b0m)), det)
    x0m = j_div_pos(j_sub(j_mul(a11, b0m), j_mul(a21, b0w)), det)
    xsw = j_div_pos(j_sub(j_mul(a22, bsw), j_mul(a12, bsm)), det)
    xsm = j_div_pos(j_sub(j_mul(a11, bsm), j_mul(a21, bsw)), det)
    xcw = j_div_pos(j_sub(j_mul(a22, bcw), j_mul(a12, bcm)), det)
    xcm = j_div_pos(j_sub(j_mul(a11, bcm), j_mul(a21, bcw)), det)
    # arrival at -beta after flight 1: L1 . X_A + w0x I_X1 + 2 beta + eccentric terms
    jc1 = j_scale(0.5, j_add(j_scale(em, ix1), j_scale(ep, iy1)))
    jh1 = j_scale(0.5, j_sub(iy1, ix1))
    l1w = j_sub(ju, jc1)
    al1 = j_add(j_add(j_const(2.0 * beta), j_add(j_mul(l1w, x0w), j_mul(jh1, x0m))),
                j_scale(w0x, ix1))
    # cos 2 pi s_B - cos 2 pi s_A = -2 sin(pi u) sin 2 pi theta
    p1 = j_scale(FOUR_PI, j_add(j_mul(l1w, xcw), j_mul(jh1, xcm)))
    q1 = j_sub(j_scale(FOUR_PI, j_add(j_mul(l1w, xsw), j_mul(jh1, xsm))), j_scale(2.0, j_sinp))
    # arrival at +beta after flight 2 from X_B = R Phi_1 X_A + R f_1 + 4 pi eps sin(2 pi s_B) e_1
    jc2 = j_scale(0.5, j_add(j_scale(em, ix2), j_scale(ep, iy2)))
    jh2 = j_scale(0.5, j_sub(iy2, ix2))
    l2w = j_sub(jv, jc2)
    k2w = j_add(j_scale(-1.0, j_mul(l2w, c1m)), j_scale(e2, j_mul(jh2, h1)))
    k2m = j_add(j_scale(-1.0, j_mul(l2w, h1)), j_mul(jh2, g1m))
    rf = j_scale(w0x, j_mul(dx1, j_sub(j_scale(ep, jh2), l2w)))
    al2 = j_add(j_add(j_const(-2.0 * beta), j_add(j_mul(k2w, x0w), j_mul(k2m, x0m))),
                j_add(rf, j_scale(w0x, ix2)))
    # sin 2 pi s_B = cos(pi u) sin 2 pi theta + sin(pi u) cos 2 pi theta
    p2 = j_add(j_scale(FOUR_PI, j_add(j_mul(k2w, xcw), j_mul(k2m, xcm))),
               j_scale(FOUR_PI, j_mul(l2w, j_sinp)))
    q2 = j_add(j_add(j_scale(FOUR_PI, j_add(j_mul(k2w, xsw), j_mul(k2m, xsm))),
                     j_scale(FOUR_PI, j_mul(l2w, j_cosp))), j_scale(2.0, j_sinp))
    # The second row of the search system, G2 = c2 F1 - c1 F2 with c_k = L_k . (A22, -A21)
    # (L_1 = (l1w, jh1), L_2 = (k2w, k2m)): X_A = adj(A) b / det enters F_k as
    # (b_w c_k + b_m d_k) / det, d_k = L_k . (-A12, A11), and c2 d1 - c1 d2 = Lambda det with
    # Lambda = k2w jh1 - k2m l1w (the 2x2 identity (x.a)(y.b) - (x.b)(y.a) = (x x y)(a x b)),
    # so every b_w term, in particular the O(eps / delta) part of X_A, cancels by
    # construction and nothing is divided:
    #   G2 = c2 (2 beta + w0x I_X1) - c1 (-2 beta + rf + w0x I_X2) + b0m Lambda
    #        + eps [P_G cos 2 pi theta + Q_G sin 2 pi theta]
    # (derived: test_search_rows_combine_to_the_residuals).
    cc1 = j_sub(j_mul(l1w, a22), j_mul(jh1, a21))
    cc2 = j_sub(j_mul(k2w, a22), j_mul(k2m, a21))
    lam = j_sub(j_mul(k2w, jh1), j_mul(k2m, l1w))
    ag2 = j_add(j_sub(j_mul(cc2, j_add(j_const(2.0 * beta), j_scale(w0x, ix1))),
                      j_mul(cc1, j_add(j_add(j_const(-2.0 * beta), rf), j_scale(w0x, ix2)))),
                j_mul(b0m, lam))
    pg2 = j_scale(FOUR_PI, j_sub(j_mul(bcm, lam), j_mul(cc1, j_mul(l2w, j_sinp))))
    qg2 = j_sub(j_sub(j_scale(FOUR_PI, j_mul(bsm, lam)), j_scale(2.0, j_mul(cc2, j_sinp))),
                j_mul(cc1, j_add(j_scale(FOUR_PI, j_mul(l2w, j_cosp)), j_scale(2.0, j_sinp))))
    for k, jt in enumerate((al1, al2, p1, p2, q1, q2, ag2, pg2, qg2, cc1,
                            x0w, x0m, xsw, xsm, xcw, xcm)):
        for i in range(4):
            out[k, i] = jt[i]


@nb.njit(cache=True)
def coef_point(eta, lx, ly, w0x, beta, u, out):
    """alpha, P, Q and their u-derivatives at one u (midpoints of the degenerate enclosures,
    out[k] = (value, derivative)); the enclosure's width bounds the rounding error."""
    tmp = np.empty((16, 4))
    coef_jets(eta, lx, ly, w0x, beta, u, u, tmp)
    for k in range(16):
        out[k, 0] = 0.5 * (tmp[k, 0] + tmp[k, 1])
        out[k, 1] = 0.5 * (tmp[k, 2] + tmp[k, 3])


# ------------------------------------------------------------------------------------------
# The box search.

@nb.njit(cache=True)
def _tighten(cj, pt, p, lo, hi, k0, k1):
    """Intersect the value enclosures of rows k0..k1-1 of cj (over u in [lo, hi]) with their
    mean-value form about a point p of [lo, hi]: f(u) in f(p) + f'([lo, hi]) (u - p), with the
    point enclosure pt[k] of f(p) and cj's derivative enclosure (mean value theorem; derived:
    test_tightened_enclosures_contain_sampled_values). Naive interval evaluation of the long
    expressions for alpha, P, Q overestimates their range 4-14 times at every width (dependency);
    this form is exact to first order, so the search excludes boxes several levels sooner."""
    if not (lo <= p <= hi):
        return
    dl, dh = _dn(lo - p), _up(hi - p)
    dl, dh = min(dl, 0.0), max(dh, 0.0)
    for k in range(k0, k1):
        t = _imul(cj[k, 2], cj[k, 3], dl, dh)
        v = _iadd(pt[k, 0], pt[k, 1], t[0], t[1])
        if v[0] > cj[k, 0]:
            cj[k, 0] = v[0]
        if v[1] < cj[k, 1]:
            cj[k, 1] = v[1]


@nb.njit(cache=True)
def _normalise_row(cj):
    """Rows 16-18: the first search row divided by P_1, G1 = F1 / P_1 = alpha_1 / P_1
    + eps (cos 2 pi theta + (Q_1 / P_1) sin 2 pi theta), when P_1's enclosure excludes 0.
    P_1 carries the O(1 / delta) part of F1, so G1's u-derivative no longer holds it (the
    Krawczyk test then works on boxes far wider than delta / eps). Returns whether it applies."""
    plo, phi = cj[2, 0], cj[2, 1]
    if plo > 0.0:
        sgn = 1.0
    elif phi < 0.0:
        sgn = -1.0
    else:
        return False
    pden = (sgn * cj[2, 0], sgn * cj[2, 1], sgn * cj[2, 2], sgn * cj[2, 3])
    if sgn < 0:
        pden = (pden[1], pden[0], pden[3], pden[2])
    a = (sgn * cj[0, 0], sgn * cj[0, 1], sgn * cj[0, 2], sgn * cj[0, 3])
    q = (sgn * cj[4, 0], sgn * cj[4, 1], sgn * cj[4, 2], sgn * cj[4, 3])
    if sgn < 0:
        a = (a[1], a[0], a[3], a[2])
        q = (q[1], q[0], q[3], q[2])
    ra = j_div_pos(a, pden)
    rq = j_div_pos(q, pden)
    for i in range(4):
        cj[16, i] = ra[i]
        cj[18, i] = rq[i]
    cj[17, 0], cj[17, 1], cj[17, 2], cj[17, 3] = 1.0, 1.0, 0.0, 0.0
    return True

@nb.njit(cache=True)
def _trig_box(s_lo, s_hi):
    c = _cos_range(TWO_PI * s_lo - 1e-15, TWO_PI * s_hi + 1e-15)
    s = _sin_range(TWO_PI * s_lo - 1e-15, TWO_PI * s_hi + 1e-15)
    return c, s


@nb.njit(cache=True)
def _trig_point(s):
    """_trig_box(s, s) from one sin and one cos: the rounded angle 2 pi s is off by <= 1e-15
    and |sin'|, |cos'| <= 1, so +-(1e-15 + 4e-15) covers the angle and the library's rounding."""
    x = TWO_PI * s
    c, sn = math.cos(x), math.sin(x)
    return ((max(-1.0, c - 5e-15), min(1.0, c + 5e-15)),
            (max(-1.0, sn - 5e-15), min(1.0, sn + 5e-15)))


@nb.njit(cache=True)
def _trig_widen(r, d):
    """Enclosure of sin (or cos) over an angle interval widened by d >= 0 on each side, from
    its enclosure r over the interval (|sin'| <= 1)."""
    return max(-1.0, _dn(r[0] - d)), min(1.0, _up(r[1] + d))


@nb.njit(cache=True)
def _f_enclosure(cj, ia, ip, iq, eps, cr, sr):
    """Enclosure of alpha + eps (P cos + Q sin) (rows ia, ip, iq of cj) from value intervals."""
    a = cj[ia, 0], cj[ia, 1]
    pc = _imul(cj[ip, 0], cj[ip, 1], cr[0], cr[1])
    qs = _imul(cj[iq, 0], cj[iq, 1], sr[0], sr[1])
    t = _iadd(pc[0], pc[1], qs[0], qs[1])
    t = _imul(eps, eps, t[0], t[1])
    return _iadd(a[0], a[1], t[0], t[1])


@nb.njit(cache=True)
def _f_excluded(cj, eps, cr, sr):
    """Whether the enclosure of F1, F2 or G2 (rows of cj) over the box misses 0 (no root)."""
    f1 = _f_enclosure(cj, 0, 2, 4, eps, cr, sr)
    if f1[0] > 0.0 or f1[1] < 0.0:
        return True
    f2 = _f_enclosure(cj, 1, 3, 5, eps, cr, sr)
    if f2[0] > 0.0 or f2[1] < 0.0:
        return True
    g2 = _f_enclosure(cj, 6, 7, 8, eps, cr, sr)
    return (g2[0] > 0.0 or g2[1] < 0.0) and cj[9, 0] > 0.0


@nb.njit(cache=True)
def _jac_enclosure(cj, ia, ip, iq, eps, cr, sr):
    """Enclosures of d/dtheta = 2 pi eps (Q cos - P sin) and d/du = alpha' + eps (P' cos + Q' sin)
    of alpha + eps (P cos + Q sin) (rows ia, ip, iq of cj) from the jets."""
    qc = _imul(cj[iq, 0], cj[iq, 1], cr[0], cr[1])
    ps = _imul(cj[ip, 0], cj[ip, 1], sr[0], sr[1])
    ds = _iadd(qc[0], qc[1], -ps[1], -ps[0])
    ds = _imul(TWO_PI * eps, TWO_PI * eps, ds[0], ds[1])
    ds = (_dn(ds[0]), _up(ds[1]))   # TWO_PI * eps rounded
    pc = _imul(cj[ip, 2], cj[ip, 3], cr[0], cr[1])
    qs = _imul(cj[iq, 2], cj[iq, 3], sr[0], sr[1])
    t = _iadd(pc[0], pc[1], qs[0], qs[1])
    t = _imul(eps, eps, t[0], t[1])
    du = _iadd(cj[ia, 2], cj[ia, 3], t[0], t[1])
    return ds, du


@nb.njit(cache=True)
def _k_rows(y11, y12, y21, y22, pf1, pf2, d1s, d1u, d2s, d2u, tc, ucc, xs_lo, xs_hi, xu_lo, xu_hi):
    """Krawczyk image K = c - Y F(c) + (I - Y J(box)) (box - c), every product enclosed, for the
    centre c = (tc, ucc), the search rows' enclosure F(c) = (pf1, pf2), their Jacobian's
    enclosure over the box (d1s, d1u; d2s, d2u), the preconditioner Y and the box's offsets
    from c, box - c = [xs_lo, xs_hi] x [xu_lo, xu_hi]. Returns (theta_lo, theta_hi, u_lo, u_hi,
    w_s, w_u) with w_s, w_u the summed widths of the columns of I - Y J."""
    k0 = 0.0
    k1 = 0.0
    k2 = 0.0
    k3 = 0.0
    w_s = 0.0
    w_u = 0.0
    for row in range(2):
        ya, yb = (y11, y12) if row == 0 else (y21, y22)
        t1 = _imul(ya, ya, pf1[0], pf1[1])
        t2 = _imul(yb, yb, pf2[0], pf2[1])
        yf = _iadd(t1[0], t1[1], t2[0], t2[1])
        # M = I - Y J(box): row entries for ds and du
        ms1 = _imul(ya, ya, d1s[0], d1s[1])
        ms2 = _imul(yb, yb, d2s[0], d2s[1])
        ms = _iadd(ms1[0], ms1[1], ms2[0], ms2[1])
        mu1 = _imul(ya, ya, d1u[0], d1u[1])
        mu2 = _imul(yb, yb, d2u[0], d2u[1])
        mu = _iadd(mu1[0], mu1[1], mu2[0], mu2[1])
        if row == 0:
            ms = (_dn(1.0 - ms[1]), _up(1.0 - ms[0]))
            mu = (-mu[1], -mu[0])
        else:
            ms = (-ms[1], -ms[0])
            mu = (_dn(1.0 - mu[1]), _up(1.0 - mu[0]))
        w_s += ms[1] - ms[0]
        w_u += mu[1] - mu[0]
        es = _imul(ms[0], ms[1], xs_lo, xs_hi)
        eu = _imul(mu[0], mu[1], xu_lo, xu_hi)
        e = _iadd(es[0], es[1], eu[0], eu[1])
        ctr = tc if row == 0 else ucc
        lo = _dn(_dn(ctr - yf[1]) + e[0])
        hi = _up(_up(ctr - yf[0]) + e[1])
        if row == 0:
            k0, k1 = lo, hi
        else:
            k2, k3 = lo, hi
    return k0, k1, k2, k3, w_s, w_u


@nb.njit(cache=True)
def _point_eval(eta, lx, ly, w0x, beta, eps, s, u, pj):
    """Enclosures of the search rows (F1, G2) at (theta, u) and their Jacobian (midpoints)."""
    coef_jets(eta, lx, ly, w0x, beta, u, u, pj)
    return _point_from(pj, eps, s, 0)


@nb.njit(cache=True)
def _point_from(pj, eps, s, r0):
    """_point_eval from the point jets pj at u (they do not depend on theta); the first row
    from rows r0, r0 + 2, r0 + 4 (0: F1, 16: F1 / P_1)."""
    cr, sr = _trig_point(s)
    f1 = _f_enclosure(pj, r0, r0 + 2 if r0 == 0 else r0 + 1, r0 + 4 if r0 == 0 else r0 + 2,
                      eps, cr, sr)
    f2 = _f_enclosure(pj, 6, 7, 8, eps, cr, sr)
    d1s, d1u = _jac_enclosure(pj, r0, r0 + 2 if r0 == 0 else r0 + 1,
                              r0 + 4 if r0 == 0 else r0 + 2, eps, cr, sr)
    d2s, d2u = _jac_enclosure(pj, 6, 7, 8, eps, cr, sr)
    return (f1, f2, 0.5 * (d1s[0] + d1s[1]), 0.5 * (d1u[0] + d1u[1]),
            0.5 * (d2s[0] + d2s[1]), 0.5 * (d2u[0] + d2u[1]))


@nb.njit(cache=True)
def _k_excluded_parent(cjp, pp, eps, cr, sr, tc, p, t_lo, t_hi, u_lo, u_hi):
    """Whether the Krawczyk image about c = (tc, p) misses the box [t_lo, t_hi] x [u_lo, u_hi],
    from the parent box's jets cjp (their derivative enclosures hold over this sub-box) and the
    point jets pp at u = p (a point of the box): no root in the box then."""
    if not (u_lo <= p <= u_hi and t_lo <= tc <= t_hi):
        return False
    norm = not math.isnan(cjp[16, 0])
    r0, r1, r2 = (16, 17, 18) if norm else (0, 2, 4)
    d1s, d1u = _jac_enclosure(cjp, r0, r1, r2, eps, cr, sr)
    d2s, d2u = _jac_enclosure(cjp, 6, 7, 8, eps, cr, sr)
    pf1, pf2, a, b, c, d = _point_from(pp, eps, tc, r0)
    det = a * d - b * c
    if det == 0.0 or not math.isfinite(det):
        return False
    k0, k1, k2, k3, _, _ = _k_rows(d / det, -b / det, -c / det, a / det, pf1, pf2,
                                   d1s, d1u, d2s, d2u, tc, p, _dn(t_lo - tc), _up(t_hi - tc),
                                   _dn(u_lo - p), _up(u_hi - p))
    return k1 < t_lo or k0 > t_hi or k3 < u_lo or k2 > u_hi


@nb.njit(cache=True)
def _krawczyk_image(eta, lx, ly, w0x, beta, eps, t_lo, t_hi, u_lo, u_hi, cj, pj):
    """The Krawczyk image of the box [t_lo, t_hi] x [u_lo, u_hi] (no inflation): every root in
    the box lies in it. Returns (ok, theta_lo, theta_hi, u_lo, u_hi)."""
    coef_jets(eta, lx, ly, w0x, beta, u_lo, u_hi, cj)
    cj[16, 0] = math.nan
    norm = _normalise_row(cj)
    r0 = 16 if norm else 0
    r1, r2 = (17, 18) if norm else (2, 4)
    cr, sr = _trig_box(t_lo, t_hi)
    d1s, d1u = _jac_enclosure(cj, r0, r1, r2, eps, cr, sr)
    d2s, d2u = _jac_enclosure(cj, 6, 7, 8, eps, cr, sr)
    tc, uc = 0.5 * (t_lo + t_hi), 0.5 * (u_lo + u_hi)
    coef_jets(eta, lx, ly, w0x, beta, uc, uc, pj)
    if norm and not _normalise_row(pj):
        return False, t_lo, t_hi, u_lo, u_hi
    pf1, pf2, a, b, c, d = _point_from(pj, eps, tc, r0)
    det = a * d - b * c
    if det == 0.0 or not math.isfinite(det):
        return False, t_lo, t_hi, u_lo, u_hi
    k0, k1, k2, k3, _, _ = _k_rows(d / det, -b / det, -c / det, a / det, pf1, pf2, d1s, d1u,
                                   d2s, d2u, tc, uc, -(tc - t_lo), t_hi - tc, -(uc - u_lo), u_hi - uc)
    return True, k0, k1, k2, k3


@nb.njit(cache=True)
def _newton_polish(eta, lx, ly, w0x, beta, eps, s, u, s_lo, s_hi, u_lo, u_hi, pj):
    """Newton from (s, u) kept inside the box; returns the last point and its residual size."""
    for _ in range(8):
        f1, f2, a, b, c, d = _point_eval(eta, lx, ly, w0x, beta, eps, s, u, pj)
        det = a * d - b * c
        if det == 0.0 or not math.isfinite(det):
            break
        r1, r2 = 0.5 * (f1[0] + f1[1]), 0.5 * (f2[0] + f2[1])
        ds = (d * r1 - b * r2) / det
        du = (a * r2 - c * r1) / det
        sn, un = min(max(s - ds, s_lo), s_hi), min(max(u - du, u_lo), u_hi)
        if sn == s and un == u:
            break
        s, u = sn, un
    return s, u


@nb.njit(cache=True)
def p111_search_one(eta, lx, ly, w0x, beta, eps, roots, n_s0, n_u0, trace):
    """Every root of (*) with s in [0, 1), u in [0, 1] for one model.

    roots[j] = (s, u, kind, radius, K (theta_lo, theta_hi, u_lo, u_hi), box (the same)): kind 1
    certified (unique
    root in the Krawczyk box K, s, u its Newton-polished point), kind 2 unresolved at the
    resolution floor (a near-degenerate root or pair, s, u the centre of the cluster), radius
    the half-width of the certifying box. Returns (number of roots, number of boxes examined);
    a negative count means the box budget ran out (the search is then incomplete)."""
    cap = 4096
    # box, how its jets are known (0 compute, 1 the parent's (a theta split: same u-range),
    # 2 compute and tighten with the parent's point jets c_pj at u = column 5 (a u split)), and
    # the slot of c_cj, c_pj holding the parent's jets (one copy for both halves: the second half
    # and its subtree only write slots above the first half's)
    stack = np.empty((cap, 7))
    # a box split in theta hands its u-jets (box and centre) to both halves
    c_cj = np.empty((cap, 19, 4))
    c_pj = np.empty((cap, 19, 4))
    top = 0
    for i in range(n_s0):
        for j in range(n_u0):
            stack[top, 0], stack[top, 1] = i / n_s0, (i + 1) / n_s0
            stack[top, 2], stack[top, 3] = j / n_u0, (j + 1) / n_u0
            stack[top, 4] = 0.0
            stack[top, 6] = 0.0
            top += 1
    cj = np.empty((19, 4))
    pj = np.empty((19, 4))
    pp = np.empty((19, 4))
    cx = np.empty((19, 4))
    unres = np.empty((1024, 4))
    n_unres = 0
    n_roots = 0
    boxes = 0
    s_only = eps == 0.0   # F does not depend on s: bisect u only
    while top > 0:
        top -= 1
        s_lo, s_hi, u_lo, u_hi = stack[top, 0], stack[top, 1], stack[top, 2], stack[top, 3]
        boxes += 1
        if boxes <= trace.shape[0]:
            trace[boxes - 1, 0], trace[boxes - 1, 1] = s_lo, s_hi
            trace[boxes - 1, 2], trace[boxes - 1, 3] = u_lo, u_hi
        if boxes > MAX_BOXES:
            return -1, boxes
        sc, uc = 0.5 * (s_lo + s_hi), 0.5 * (u_lo + u_hi)
        rs, ru = 0.5 * (s_hi - s_lo) * INFLATE, 0.5 * (u_hi - u_lo) * INFLATE
        # the inflated box (u kept in [0, 1], where the formulas hold)
        bs_lo, bs_hi = sc - rs, sc + rs
        bu_lo, bu_hi = max(0.0, uc - ru), min(1.0, uc + ru)
        how = stack[top, 4]
        slot = int(stack[top, 6])
        cached = how == 1.0
        tight = how == 2.0
        # Exclusion is tested on the box itself (the boxes tile the square), certification on
        # its inflated copy; both enclosures hold over either.
        cr0, sr0 = _trig_box(s_lo, s_hi)
        if cached:
            cj[:, :] = c_cj[slot]
        else:
            if tight:
                pp[:, :] = c_pj[slot]
                # a first test without new jets: the parent's derivative enclosures hold over
                # this half too, so its mean-value form about the parent's centre encloses F here
                cj[:, :] = c_cj[slot]
                _tighten(cj, pp, stack[top, 5], u_lo, u_hi, 0, 9)
                if _f_excluded(cj, eps, cr0, sr0):
                    continue
                # and the Krawczyk exclusion with the parent's Jacobian enclosure, centred at
                # (sc, parent's centre) where the parent's point jets give F
                if not s_only and _k_excluded_parent(cj, pp, eps, cr0, sr0, sc, stack[top, 5],
                                                     s_lo, s_hi, u_lo, u_hi):
                    continue
            coef_jets(eta, lx, ly, w0x, beta, bu_lo, bu_hi, cj)
            if tight:
                _tighten(cj, pp, stack[top, 5], bu_lo, bu_hi, 0, 10)
            cj[16, 0] = math.nan
            if not s_only:
                if _normalise_row(cj) and tight and _normalise_row(pp):
                    _tighten(cj, pp, stack[top, 5], bu_lo, bu_hi, 16, 19)
        norm = not math.isnan(cj[16, 0])
        r0, r1, r2 = (16, 17, 18) if norm else (0, 2, 4)
        if tight:
            cx[:10, :] = cj[:10, :]
            _tighten(cx, pp, stack[top, 5], u_lo, u_hi, 0, 9)
            if _f_excluded(cx, eps, cr0, sr0):
                continue
        elif _f_excluded(cj, eps, cr0, sr0):
            continue
        # the inflated box's ranges from the box's: its angles reach 2 pi (rs - half-width) further
        dth = _up(TWO_PI * _up(rs - 0.5 * (s_hi - s_lo))) + 1e-15
        cr, sr = _trig_widen(cr0, dth), _trig_widen(sr0, dth)
        excluded = False
        certified = False
        k_box = (0.0, 0.0, 0.0, 0.0)
        split_s = (not s_only) and 0.5 * (s_hi - s_lo) >= 0.5 * (u_hi - u_lo)
        if not s_only:
            d1s, d1u = _jac_enclosure(cj, r0, r1, r2, eps, cr, sr)
            d2s, d2u = _jac_enclosure(cj, 6, 7, 8, eps, cr, sr)
            # bisect the direction in which F varies most over the box
            ws = (abs(d1s[0] + d1s[1]) + abs(d2s[0] + d2s[1])) * (s_hi - s_lo)
            wu = (abs(d1u[0] + d1u[1]) + abs(d2u[0] + d2u[1])) * (u_hi - u_lo)
            split_s = ws >= wu
            if cached:
                pj[:, :] = c_pj[slot]
            else:
                coef_jets(eta, lx, ly, w0x, beta, uc, uc, pj)
                if norm and not _normalise_row(pj):
                    norm = False   # cannot happen: the centre lies in the box
            pf1, pf2, a, b, c, d = _point_from(pj, eps, sc, r0 if norm else 0)
            det = a * d - b * c
            if det != 0.0 and math.isfinite(det):
                y11, y12, y21, y22 = d / det, -b / det, -c / det, a / det
                k0, k1, k2, k3, w_s, w_u = _k_rows(
                    y11, y12, y21, y22, pf1, pf2, d1s, d1u, d2s, d2u, sc, uc,
                    -rs, rs, -(uc - bu_lo), bu_hi - uc)
                ks, ku = (k0, k1), (k2, k3)
                col_s, col_u = w_s * rs, w_u * ru
                # bisect the direction that widens the Krawczyk image most
                split_s = col_s >= col_u
                # exclusion: the image of the box itself misses it
                e0, e1, e2, e3, _, _ = _k_rows(
                    y11, y12, y21, y22, pf1, pf2, d1s, d1u, d2s, d2u, sc, uc,
                    _dn(s_lo - sc), _up(s_hi - sc), _dn(u_lo - uc), _up(u_hi - uc))
                if e1 < s_lo or e0 > s_hi or e3 < u_lo or e2 > u_hi:
                    excluded = True
                elif bs_lo < ks[0] and ks[1] < bs_hi and bu_lo < ku[0] and ku[1] < bu_hi and cj[9, 0] > 0.0 \
                        and (bu_lo > 0.0 or ku[0] > 0.0) and (bu_hi < 1.0 or ku[1] < 1.0):
                    certified = True
                    k_box = (ks[0], ks[1], ku[0], ku[1])
        if excluded:
            continue
        if certified:
            # the same root certified by a neighbour: its K inside our inflated box (mod 1 in s)
            dup = False
            for r in range(n_roots):
                for shift in (-1.0, 0.0, 1.0):
                    # K_old inside our box, or our K inside the old root's box: the same root
                    old_in_new = (bs_lo < roots[r, 4] + shift and roots[r, 5] + shift < bs_hi
                                  and bu_lo <= roots[r, 6] and roots[r, 7] <= bu_hi)
                    new_in_old = (roots[r, 8] + shift < k_box[0] and k_box[1] < roots[r, 9] + shift
                                  and roots[r, 10] <= k_box[2] and k_box[3] <= roots[r, 11])
                    if old_in_new or new_in_old:
                        dup = True
                        roots[r, 3] = max(roots[r, 3], max(rs, ru))
            if not dup:
                # tighten K: the image of K contains the (unique) root, so K <- K(K) cap K
                for _ in range(3):
                    ok, a0, a1, b0, b1 = _krawczyk_image(eta, lx, ly, w0x, beta, eps, k_box[0],
                                                         k_box[1], k_box[2], k_box[3], cj, pj)
                    if not ok:
                        break
                    nk = (max(a0, k_box[0]), min(a1, k_box[1]), max(b0, k_box[2]), min(b1, k_box[3]))
                    if nk[0] > nk[1] or nk[2] > nk[3]:
                        break
                    k_box = nk
                for r in range(n_roots):
                    for shift in (-1.0, 0.0, 1.0):
                        if (bs_lo < roots[r, 4] + shift and roots[r, 5] + shift < bs_hi
                                and bu_lo <= roots[r, 6] and roots[r, 7] <= bu_hi):
                            dup = True
                        if (roots[r, 8] + shift < k_box[0] and k_box[1] < roots[r, 9] + shift
                                and roots[r, 10] <= k_box[2] and k_box[3] <= roots[r, 11]):
                            dup = True
            if dup:
                continue
            if n_roots >= roots.shape[0]:
                return -2, boxes
            s0, u0 = 0.5 * (k_box[0] + k_box[1]), 0.5 * (k_box[2] + k_box[3])
            s1, u1 = _newton_polish(eta, lx, ly, w0x, beta, eps, s0, u0,
                                    k_box[0], k_box[1], k_box[2], k_box[3], pj)
            roots[n_roots, 0], roots[n_roots, 1] = s1, u1
            roots[n_roots, 2], roots[n_roots, 3] = 1.0, max(rs, ru)
            for q in range(4):
                roots[n_roots, 4 + q] = k_box[q]
            roots[n_roots, 8], roots[n_roots, 9] = bs_lo, bs_hi
            roots[n_roots, 10], roots[n_roots, 11] = bu_lo, bu_hi
            n_roots += 1
            continue
        half_s, half_u = 0.5 * (s_hi - s_lo), 0.5 * (u_hi - u_lo)
        if half_s <= RES_FLOOR and not s_only:
            split_s = False
        if half_u <= RES_FLOOR:
            split_s = not s_only
        if (s_only or half_s <= RES_FLOOR) and half_u <= RES_FLOOR:
            if n_unres >= unres.shape[0]:
                return -3, boxes
            unres[n_unres, 0], unres[n_unres, 1] = s_lo, s_hi
            unres[n_unres, 2], unres[n_unres, 3] = u_lo, u_hi
            n_unres += 1
            continue
        if top + 2 > cap:
            return -4, boxes
        if split_s:
            stack[top, 0], stack[top, 1], stack[top, 2], stack[top, 3] = s_lo, sc, u_lo, u_hi
            stack[top + 1, 0], stack[top + 1, 1] = sc, s_hi
            stack[top + 1, 2], stack[top + 1, 3] = u_lo, u_hi
            if s_only:
                stack[top, 4] = stack[top + 1, 4] = 0.0
            else:
                stack[top, 4] = stack[top + 1, 4] = 1.0
                c_cj[top] = cj
                c_pj[top] = pj
                stack[top, 6] = stack[top + 1, 6] = top
        else:
            stack[top, 0], stack[top, 1], stack[top, 2], stack[top, 3] = s_lo, s_hi, u_lo, uc
            stack[top + 1, 0], stack[top + 1, 1] = s_lo, s_hi
            stack[top + 1, 2], stack[top + 1, 3] = uc, u_hi
            if s_only:
                stack[top, 4] = stack[top + 1, 4] = 0.0
            else:
                # pj holds the point jets at uc, an end of both halves
                stack[top, 4] = stack[top + 1, 4] = 2.0
                stack[top, 5] = stack[top + 1, 5] = uc
                c_pj[top] = pj
                c_cj[top] = cj
                stack[top, 6] = stack[top + 1, 6] = top
        top += 2
    # unresolved boxes: drop those inside a certified root's isolating box (that root is the
    # only one there), cluster the rest (touching, mod 1 in s) into near-degenerate roots
    keep = np.ones(n_unres, np.bool_)
    for i in range(n_unres):
        for r in range(n_roots):
            rad = roots[r, 3]
            for shift in (-1.0, 0.0, 1.0):
                if (abs(unres[i, 0] + shift - roots[r, 0]) < rad and abs(unres[i, 1] + shift - roots[r, 0]) < rad
                        and abs(unres[i, 2] - roots[r, 1]) < rad and abs(unres[i, 3] - roots[r, 1]) < rad):
                    keep[i] = False
    # union-find over touching pairs (O(n^2))
    parent = np.arange(n_unres)
    gap = 4 * RES_FLOOR
    for i in range(n_unres):
        if not keep[i]:
            continue
        for j in range(i + 1, n_unres):
            if not keep[j]:
                continue
            touch = False
            for shift in (-1.0, 0.0, 1.0):
                if (unres[j, 0] + shift <= unres[i, 1] + gap and unres[i, 0] <= unres[j, 1] + shift + gap
                        and unres[j, 2] <= unres[i, 3] + gap and unres[i, 2] <= unres[j, 3] + gap):
                    touch = True
            if touch:
                ri, rj = i, j
                while parent[ri] != ri:
                    ri = parent[ri]
                while parent[rj] != rj:
                    rj = parent[rj]
                if ri != rj:
                    parent[max(ri, rj)] = min(ri, rj)
    label = -np.ones(n_unres, np.int64)
    n_lab = 0
    for i in range(n_unres):
        if not keep[i]:
            continue
        ri = i
        while parent[ri] != ri:
            ri = parent[ri]
        if label[ri] < 0:
            label[ri] = n_lab
            n_lab += 1
        label[i] = label[ri]
    for lab in range(n_lab):
        if n_roots >= roots.shape[0]:
            return -2, boxes
        ss = 0.0
        su = 0.0
        cnt = 0
        ref = -1.0
        for i in range(n_unres):
            if label[i] == lab:
                sm = 0.5 * (unres[i, 0] + unres[i, 1])
                if ref < 0:
                    ref = sm
                sm -= round(sm - ref)   # unwrap across s = 0
                ss += sm
                su += 0.5 * (unres[i, 2] + unres[i, 3])
                cnt += 1
        s0, u0 = ss / cnt, su / cnt
        roots[n_roots, 0], roots[n_roots, 1] = s0, u0
        roots[n_roots, 2], roots[n_roots, 3] = 2.0, RES_FLOOR
        roots[n_roots, 4], roots[n_roots, 5] = s0 - RES_FLOOR, s0 + RES_FLOOR
        roots[n_roots, 6], roots[n_roots, 7] = u0 - RES_FLOOR, u0 + RES_FLOOR
        for q in range(4):
            roots[n_roots, 8 + q] = roots[n_roots, 4 + q]
        n_roots += 1
    for r in range(n_roots):
        # theta = s + u / 2 -> s
        sa = roots[r, 0] - 0.5 * roots[r, 1]
        sa -= math.floor(sa)
        roots[r, 0] = sa if sa < 1.0 else 0.0   # -1e-17 - floor(-1e-17) rounds to 1
    return n_roots, boxes


@nb.njit(cache=True)
def p111_search(eta, lx, ly, w0x, beta, eps, n_s0, n_u0):
    """p111_search_one over arrays of models: (roots (n, MAX_ROOTS, 12), counts, boxes)."""
    n = eta.size
    roots = np.full((n, MAX_ROOTS, 12), np.nan)
    counts = np.empty(n, np.int64)
    boxes = np.empty(n, np.int64)
    for i in range(n):
        counts[i], boxes[i] = p111_search_one(eta[i], lx[i], ly[i], w0x[i], beta[i], eps[i],
                                              roots[i], n_s0, n_u0, np.empty((0, 4)))
    return roots, counts, boxes


@nb.njit(cache=True)
def p111_points(eta, lx, ly, w0x, beta, eps, sa, ua):
    """At roots (sigma_A, u_A) of models (arrays, one root per entry): the periodic post-impact
    state (w_A, M_A), the residuals F (n, 2) and their Jacobian in (theta, u) with its scale
    |alpha| + eps (|P| + |Q|) per row, from the closed form (*). Returns (wa, ma, f, jac, scale)."""
    n = sa.size
    wa = np.empty(n)
    ma = np.empty(n)
    f = np.empty((n, 2))
    jac = np.empty((n, 2, 2))
    scale = np.empty((n, 2))
    pt = np.empty((16, 2))
    for i in range(n):
        u = ua[i]
        th = sa[i] + 0.5 * u
        coef_point(eta[i], lx[i], ly[i], w0x[i], beta[i], u, pt)
        c, s = math.cos(TWO_PI * th), math.sin(TWO_PI * th)
        e = eps[i]
        wa[i] = pt[10, 0] + FOUR_PI * e * (pt[12, 0] * s + pt[14, 0] * c)
        ma[i] = pt[11, 0] + FOUR_PI * e * (pt[13, 0] * s + pt[15, 0] * c)
        for k in range(2):
            a, p, q = pt[k, 0], pt[2 + k, 0], pt[4 + k, 0]
            f[i, k] = a + e * (p * c + q * s)
            jac[i, k, 0] = TWO_PI * e * (q * c - p * s)
            jac[i, k, 1] = pt[k, 1] + e * (pt[2 + k, 1] * c + pt[4 + k, 1] * s)
            scale[i, k] = abs(a) + e * (abs(p) + abs(q))
    return wa, ma, f, jac, scale
