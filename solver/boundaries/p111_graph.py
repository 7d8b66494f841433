"""P(1,1,1) along epsilon as a graph over u_A: every orbit of every epsilon, in closed form per u_A.

Derived (tested in tests/test_p111_events_graph.py). With theta = sigma_A + u_A / 2 the two
arrival residuals of (25), (26) are exactly (solver.orbits.p111_kernel, (*))

    F(theta, u) = alpha(u) + eps [P(u) cos 2 pi theta + Q(u) sin 2 pi theta]

and alpha, P, Q do not depend on epsilon: the periodic post-impact state enters every flight and
impact linearly and epsilon only through the eccentric terms. So at fixed u the orbit condition
F = 0 is *linear* in the vector c = eps (cos 2 pi theta, sin 2 pi theta):

    M(u) c = -alpha(u),   M = [P | Q]   =>   c(u) = -M(u)^-1 alpha(u),
    eps = E(u) := |c(u)|,  theta(u) = arg c(u) / (2 pi)                               (G)

Every P(1,1,1) orbit of every epsilon is therefore the point (theta(u), u, E(u)) of one curve
parametrised by u in (0, 1), broken only where det M(u) = 0 (there |c| -> infinity: the curve
leaves every finite epsilon range). Consequences, each used below:

- the orbits at epsilon are exactly the roots u of E(u) = epsilon, nothing else: no curve can be
  born and die unseen between two parameter values (an isola along epsilon would need two
  different theta at one u, i.e. det M(u) = 0 with alpha(u) in the range of M(u));
- an existence fold is a critical point of E: E'(u) = 0, i.e. c . c' = 0 with
  c' = -M^-1 (alpha' + M' c) (local minimum: a pair is born as epsilon grows; maximum: a pair dies);
- a branch point (two orbit curves crossing, a pitchfork or transcritical point) needs two
  solutions theta at one (u, eps): only where det M(u) = 0 while c stays finite. Along epsilon it
  is not generic, and it is searched for explicitly (:func:`branch_candidates`);
- every other event (a face touched, a multiplier through -1 or +1) is a sign change of its
  condition along u, located in u on the condition itself and reported at eps = E(u).

The rows used are (F_1, G_2) with G_2 = c_2 F_1 - c_1 F_2 of the certified search (computed there
free of the O(eps / delta) cancellation of F_1, F_2), a non-singular combination while c_1 != 0.
A zero of c_1 would show as a pole of E that (F_1, F_2) do not have: on 30 random pumps the det M
of both row pairs changes sign at the same cells (test_graph_rows_have_the_same_poles), and
``rows=1`` selects (F_1, F_2). Known limit: within |u - 1/2| < 1e-6 the two row pairs give E
apart by up to ~1e-5 (relative) for small delta, because the kernel forms cos(pi u) from pi u
(relative rounding 1e-16 / |u - 1/2|); sin(pi (1/2 - u)), with 1/2 - u exact, would remove it.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from ..orbits import p111_kernel

TWO_PI = 2.0 * np.pi


# error_model="numpy": det M = 0 (the curve leaving every finite epsilon) gives inf/NaN, not
# a ZeroDivisionError (delta = 999999 in schemathesis)
@nb.njit(cache=True, error_model="numpy")
def _graph_kernel(eta, lx, ly, w0x, beta, u, out, rows):
    """out[i] = (c1, c2, dc1, dc2, detM) at u[i] (c = eps (cos, sin) 2 pi theta, (G))."""
    co = np.empty((16, 2))
    for i in range(u.size):
        p111_kernel.coef_point(eta, lx, ly, w0x, beta, u[i], co)
        r2 = 6 if rows == 0 else 1
        a1, a2 = co[0, 0], co[r2, 0]
        m11, m12 = co[2, 0], co[4, 0]
        if r2 == 6:
            m21, m22 = co[7, 0], co[8, 0]
            da2, dm21, dm22 = co[6, 1], co[7, 1], co[8, 1]
        else:
            m21, m22 = co[3, 0], co[5, 0]
            da2, dm21, dm22 = co[1, 1], co[3, 1], co[5, 1]
        det = m11 * m22 - m12 * m21
        c1 = -(m22 * a1 - m12 * a2) / det
        c2 = -(-m21 * a1 + m11 * a2) / det
        # M c = -alpha  =>  M c' = -(alpha' + M' c)
        r1 = -(co[0, 1] + co[2, 1] * c1 + co[4, 1] * c2)
        r2v = -(da2 + dm21 * c1 + dm22 * c2)
        d1 = (m22 * r1 - m12 * r2v) / det
        d2 = (-m21 * r1 + m11 * r2v) / det
        out[i, 0] = c1
        out[i, 1] = c2
        out[i, 2] = d1
        out[i, 3] = d2
        out[i, 4] = det / (abs(m11 * m22) + abs(m12 * m21) + 1e-300)


def constants(par) -> tuple:
    """(eta, lam_X, lam_Y, w0_X, beta) of one model's flight constants (solver.orbits.flight._Par)."""
    return tuple(float(np.ravel(getattr(par, f))[0]) for f in ("eta", "lam_x", "lam_y", "w0x", "beta"))


def graph(consts, u, rows=0):
    """The curve (G) at u (array in (0, 1)): dict of ``eps`` = E(u), ``sigma_a`` in [0, 1),
    ``slope`` = c . c' / (|c| |c'|) (sign of dE/du; zero at an existence fold), ``det`` (relative
    det M: a sign change without |c| -> infinity is a branch point candidate)."""
    u = np.ascontiguousarray(np.atleast_1d(np.asarray(u, float)))
    out = np.empty((u.size, 5))
    with np.errstate(all="ignore"):
        _graph_kernel(*consts, u, out, rows)
        c1, c2, d1, d2, det = out.T
        eps = np.hypot(c1, c2)
        theta = np.arctan2(c2, c1) / TWO_PI
        sa = np.mod(theta - 0.5 * u, 1.0)
        sa = np.where(sa < 1.0, sa, 0.0)
        slope = (c1 * d1 + c2 * d2) / (eps * np.hypot(d1, d2))
    return {"eps": eps, "sigma_a": sa, "slope": slope, "det": det}


def u_grid(n_uniform=2000, per_decade=48, depth=13):
    """Nodes in (0, 1): uniform, plus geometric layers closing in on u = 0, 1/2 and 1, where
    P, Q are singular (u = 1/2 at eta = 0 and nearby otherwise) and the curve's structure is
    thin (widths down to ~1e-9 in the README example)."""
    g = [np.linspace(0.0, 1.0, n_uniform + 2)[1:-1]]
    k = np.geomspace(10.0 ** -depth, 0.25, per_decade * depth)
    g += [k, 1.0 - k, 0.5 - k, 0.5 + k]
    u = np.unique(np.concatenate(g))
    return u[(u > 0) & (u < 1)]


def bisect_u(fun, a, b, fa, fb, iters=200):
    """Roots in u of fun(u, idx) on brackets [a, b] with fa fb < 0, vectorised (Illinois regula
    falsi, bisection where its step leaves the bracket or the bracket stalls), to the last bit of u: events near u = 1/2 sit in
    layers ~1e-9 wide where E changes fast, so u is resolved to ~2 ulps, not to a relative 1e-12."""
    a, b, fa, fb = (np.array(x, float) for x in (a, b, fa, fb))
    act = np.arange(a.size)
    width = np.abs(b - a)
    for it in range(iters):
        act = act[np.abs(b[act] - a[act]) > 2.0 * np.spacing(np.maximum(np.abs(a[act]), np.abs(b[act])))]
        if act.size == 0:
            break
        aa, bb, ga, gb = a[act], b[act], fa[act], fb[act]
        with np.errstate(divide="ignore", invalid="ignore"):
            x = bb - gb * (bb - aa) / (gb - ga)
        mid = 0.5 * (aa + bb)
        stall = np.abs(bb - aa) > 0.5 * width[act]
        bad = ~np.isfinite(x) | (x <= np.minimum(aa, bb)) | (x >= np.maximum(aa, bb)) | (
            stall & (it % 4 == 3))
        if it % 4 == 3:
            width[act] = np.abs(bb - aa)
        x = np.where(bad, mid, x)
        gx = fun(x, act)
        gx = np.where(np.isfinite(gx), gx, 0.0)   # a non-finite value: treat as a split point
        left = np.sign(gx) == np.sign(ga)
        # Illinois: halve the stale end's value
        a[act] = np.where(left, x, aa)
        fa[act] = np.where(left, gx, np.where(~left, 0.5 * ga, ga))
        b[act] = np.where(left, bb, x)
        fb[act] = np.where(left, 0.5 * gb, gx)
        z = gx == 0
        a[act[z]] = b[act[z]] = x[z]
    return 0.5 * (a + b), a, b


#: A grid cell is split while sigma_A turns by more than this [rev] or E changes by more than
#: this factor across it, so that consecutive nodes resolve the curve (the count check of
#: solver.boundaries.p111_events confirms it at three values against the certified search).
MAX_TURN = 0.01
MAX_RATIO = 1.05
MAX_NODES = 200000


def refined_grid(consts, e_hi, u=None, rounds=40):
    """Nodes in (0, 1) (:func:`u_grid`) split until every cell whose epsilon reaches below
    4 e_hi, or that holds a minimum of E, has sigma_A turning by at most MAX_TURN and E changing
    by at most MAX_RATIO; returns (u, graph at u)."""
    u = u_grid() if u is None else u
    g = graph(consts, u)
    for _ in range(rounds):
        e, sa = g["eps"], g["sigma_a"]
        turn = np.abs((sa[1:] - sa[:-1] + 0.5) % 1.0 - 0.5)
        with np.errstate(all="ignore"):
            ratio = np.maximum(e[1:], e[:-1]) / np.minimum(e[1:], e[:-1])
            # a cell reaching the range, or holding a minimum of E (which may dip into it)
            low = (np.fmin(e[1:], e[:-1]) <= 4.0 * e_hi) | (
                (g["slope"][:-1] < 0) & (g["slope"][1:] > 0) & (np.fmin(e[1:], e[:-1]) < 1.0))
        same = np.sign(g["det"][1:]) == np.sign(g["det"][:-1])
        split = low & same & ((turn > MAX_TURN) | ~(ratio <= MAX_RATIO)) & (
            (u[1:] - u[:-1]) > 4.0 * np.spacing(u[1:]))
        k = np.nonzero(split)[0]
        if k.size == 0 or u.size + k.size > MAX_NODES:
            break
        um = 0.5 * (u[k] + u[k + 1])
        gm = graph(consts, um)
        order = np.argsort(np.concatenate([u, um]), kind="stable")
        u = np.concatenate([u, um])[order]
        g = {key: np.concatenate([g[key], gm[key]])[order] for key in g}
    return u, g


def section_u(fun, a, b, fa, points=48):
    """One root in u of the vectorised fun on [a, b] (fun(a) = fa, a sign change inside), by
    repeated k-section: each round evaluates ``points`` interior nodes in one call and keeps the
    first cell with a sign change, down to ~2 ulps (a scalar bisection would call fun ~60 times,
    this ~8)."""
    for _ in range(20):
        if abs(b - a) <= 2.0 * np.spacing(max(abs(a), abs(b))):
            break
        x = np.linspace(a, b, points + 2)[1:-1]
        fx = fun(x)
        s = np.sign(fx) != np.sign(fa)
        if not s.any():
            a = x[-1]
            fa = fx[-1]
            continue
        k = int(np.argmax(s))
        b = x[k]
        if k > 0:
            a, fa = x[k - 1], fx[k - 1]
    return 0.5 * (a + b)
