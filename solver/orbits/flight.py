"""Free flight and impact of the impacting model (kappa -> infinity, section 3), in the
(tau, w, M) state, and the exact extremes of Phi over a flight.

Used by every rattle orbit (P(m,1,0) in :mod:`solver.orbits.pm10`, P(1,1,1) in
:mod:`solver.orbits.p111`); the model, the state and the generalised (18) are described in
:mod:`solver.orbits`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model import Model

TWO_PI = 2.0 * np.pi
#: Grid points per revolution used to bracket the extrema of Phi in a flight (then refined).
GRID_PER_REV = 6


# ------------------------------------------------------------------------------------------
# Cancellation-free elementary functions (derived; tested against mpmath in test_orbits.py).

def xcothx_minus_1(x):
    """g(x) = x coth x - 1, accurate for small x (series of (x cosh x - sinh x), all terms > 0)."""
    x = np.asarray(x, dtype=float)
    ax = np.abs(x)
    small = ax < 1.0
    xs = np.where(small, ax, 0.5)
    x2 = xs * xs
    term = xs**3 / 3.0           # n = 1 term of sum_{n>=1} 2n x^{2n+1} / (2n+1)!
    num = term.copy()
    for n in range(2, 14):
        term = term * x2 * (2 * n) / ((2 * n - 2) * (2 * n) * (2 * n + 1))
        num = num + term
    with np.errstate(divide="ignore", invalid="ignore"):
        series = np.where(xs > 0, num / np.sinh(np.where(xs > 0, xs, 1.0)), 0.0)
        direct = np.where(small, 0.0, ax / np.tanh(np.where(small, 1.0, ax)) - 1.0)
    return np.where(small, series, direct)


def phi1(z):
    """(1 - exp(-z)) / z, with its limit 1 at z = 0."""
    z = np.asarray(z, dtype=float)
    zz = np.where(z == 0, 1.0, z)
    return np.where(z == 0, 1.0, -np.expm1(-zz) / zz)


def phi2(z):
    """(exp(-z) - 1 + z) / z^2 = sum (-z)^n / (n+2)!, with its limit 1/2 at z = 0.

    Horner form of the series: 9 terms for |z| < 0.05 (truncation < 1e-18), 19 for |z| < 1,
    the direct form (no cancellation there) beyond.
    """
    z = np.asarray(z, dtype=float)
    az = np.abs(z)
    if az.size and az.max() < 0.05:
        acc = np.zeros_like(z)
        for n in range(8, -1, -1):
            acc = acc * (-z) + _INV_FACT[n + 2]
        return acc
    small = az < 1.0
    zs = np.where(small, z, 0.0)
    acc = np.zeros_like(zs)
    for n in range(18, -1, -1):
        acc = acc * (-zs) + _INV_FACT[n + 2]
    zl = np.where(small, 1.0, z)
    direct = (np.expm1(-zl) + zl) / (zl * zl)
    return np.where(small, acc, direct)


_INV_FACT = [1.0 / float(np.prod(np.arange(1, k + 1))) for k in range(0, 24)]


# ------------------------------------------------------------------------------------------
# Free flight and impact in the (tau, w, M) state.

@dataclass(frozen=True)
class _Par:
    """Flight constants of a model (arrays broadcast together)."""

    eta: np.ndarray
    zeta: np.ndarray
    delta: np.ndarray
    beta: np.ndarray
    eps: np.ndarray
    lam_x: np.ndarray
    lam_y: np.ndarray
    w0x: np.ndarray

    @classmethod
    def of(cls, m: Model) -> "_Par":
        eta, zeta, d = np.asarray(m.eta, float), np.asarray(m.zeta, float), np.asarray(m.delta, float)
        return cls(eta=eta, zeta=zeta, delta=d, beta=np.asarray(m.beta, float),
                   eps=np.asarray(m.epsilon, float),
                   lam_x=d * (1 + zeta) / (1 + eta), lam_y=d * (1 - zeta) / (1 - eta),
                   w0x=2 * TWO_PI / (1 + zeta))

    def map(self, fn) -> "_Par":
        """Apply fn to every field (indexing, broadcasting, adding axes)."""
        return _Par(*(fn(np.asarray(getattr(self, f))) for f in _PAR_FIELDS))


_PAR_FIELDS = ("eta", "zeta", "delta", "beta", "eps", "lam_x", "lam_y", "w0x")


def _speeds(par: _Par, w, mom):
    """Shaft speeds (p, q) from relative speed w and momentum M."""
    p = 0.5 * (mom + (1 - par.eta) * w)
    q = 0.5 * (mom - (1 + par.eta) * w)
    return p, q


def flight(par: _Par, tau0, w, mom, u):
    """Exact free flight after an impact: returns (dTheta, Theta', Theta'', M) at time tau0 + u.

    dTheta = Theta(u) - Theta(0) with Theta = theta_X - theta_Y (Phi = Theta + eps cos 2 pi tau).
    Derived from the decoupled shaft equations (module docstring); a = w0_X - p.
    """
    p, q = _speeds(par, w, mom)
    a = par.w0x - p
    zx, zy = par.lam_x * u, par.lam_y * u
    ex, ey = np.exp(-zx), np.exp(-zy)
    dtheta = w * u + (a * par.lam_x * phi2(zx) + q * par.lam_y * phi2(zy)) * u * u
    dtheta_dot = w + (a * par.lam_x * phi1(zx) + q * par.lam_y * phi1(zy)) * u
    dtheta_ddot = a * par.lam_x * ex + q * par.lam_y * ey
    mom_u = (1 + par.eta) * (par.w0x - a * ex) + (1 - par.eta) * q * ey
    return dtheta, dtheta_dot, dtheta_ddot, mom_u


def phi_psi(par: _Par, phi0, tau0, w, mom, u):
    """Phi, Psi = Phi', Psi' during the flight that left face phi0 at tau0 (e = eps cos 2 pi tau)."""
    dth, thd, thdd, _ = flight(par, tau0, w, mom, u)
    t = tau0 + u
    # cos(2 pi t) - cos(2 pi tau0) written as a product so that small u loses nothing
    ecc = -2 * par.eps * np.sin(np.pi * (t + tau0)) * np.sin(np.pi * u)
    phi = phi0 + dth + ecc
    psi = thd - TWO_PI * par.eps * np.sin(TWO_PI * t)
    dpsi = thdd - TWO_PI**2 * par.eps * np.cos(TWO_PI * t)
    return phi, psi, dpsi


def psi_dpsi(par: _Par, tau0, w, mom, u):
    """Psi and Psi' only (cheaper than :func:`phi_psi`: no phi2), for locating extrema."""
    p, q = _speeds(par, w, mom)
    a = par.w0x - p
    ex, ey = np.exp(-par.lam_x * u), np.exp(-par.lam_y * u)
    thd = w + a * (-np.expm1(-par.lam_x * u)) + q * (-np.expm1(-par.lam_y * u))
    thdd = a * par.lam_x * ex + q * par.lam_y * ey
    arg = TWO_PI * (tau0 + u)
    return thd - TWO_PI * par.eps * np.sin(arg), thdd - TWO_PI**2 * par.eps * np.cos(arg)


def dpsi_d2psi(par: _Par, tau0, w, mom, u):
    """Psi' and Psi'' of a flight (to locate the extrema of Psi)."""
    p, q = _speeds(par, w, mom)
    a = par.w0x - p
    ex, ey = np.exp(-par.lam_x * u), np.exp(-par.lam_y * u)
    th2 = a * par.lam_x * ex + q * par.lam_y * ey
    th3 = -a * par.lam_x**2 * ex - q * par.lam_y**2 * ey
    arg = TWO_PI * (tau0 + u)
    return th2 - TWO_PI**2 * par.eps * np.cos(arg), th3 + TWO_PI**3 * par.eps * np.sin(arg)


def impact(par: _Par, tau, w_pre, restitution=1.0):
    """Relative shaft speed after an impact at time tau: Psi_post = -r Psi_pre ((27) for r = 1)."""
    edot = -TWO_PI * par.eps * np.sin(TWO_PI * tau)
    return -restitution * w_pre - (1 + restitution) * edot


def map_jacobian(par: _Par, tau0, w0, mom0, u, restitution=1.0):
    """Jacobian d(tau1, w1, M1)/d(tau0, w0, M0) of one flight-plus-impact (derived by the
    implicit function theorem on Phi(tau1) = face; see test_map_jacobian_matches_mpmath)."""
    eta, r = par.eta, restitution
    p, q = _speeds(par, w0, mom0)
    a = par.w0x - p
    zx, zy = par.lam_x * u, par.lam_y * u
    ex, ey = np.exp(-zx), np.exp(-zy)
    hx, hy = phi2(zx), phi2(zy)
    omx, omy = -np.expm1(-zx), -np.expm1(-zy)
    tau1 = tau0 + u
    _, thd, thdd, _ = flight(par, tau0, w0, mom0, u)
    psi_pre = thd - TWO_PI * par.eps * np.sin(TWO_PI * tau1)
    # partials of p, q (a = w0x - p) with respect to w0 and M0
    pw, pm = 0.5 * (1 - eta), 0.5
    qw, qm = -0.5 * (1 + eta), 0.5
    g_w = u + (-pw * par.lam_x * hx + qw * par.lam_y * hy) * u * u
    g_m = (-pm * par.lam_x * hx + qm * par.lam_y * hy) * u * u
    g_t0 = -thd + TWO_PI * par.eps * np.sin(TWO_PI * tau0)
    dt1_t0, dt1_w, dt1_m = -g_t0 / psi_pre, -g_w / psi_pre, -g_m / psi_pre
    du_t0, du_w, du_m = dt1_t0 - 1.0, dt1_w, dt1_m
    thd_w = 1 - pw * omx + qw * omy
    thd_m = -pm * omx + qm * omy
    mu_w = (1 + eta) * pw * ex + (1 - eta) * qw * ey
    mu_m = (1 + eta) * pm * ex + (1 - eta) * qm * ey
    mu_u = (1 + eta) * a * par.lam_x * ex - (1 - eta) * q * par.lam_y * ey
    dedot = -(TWO_PI**2) * par.eps * np.cos(TWO_PI * tau1)  # d(edot)/d tau1
    row_t = np.stack([dt1_t0, dt1_w, dt1_m], axis=-1)
    wpre = np.stack([thdd * du_t0, thd_w + thdd * du_w, thd_m + thdd * du_m], axis=-1)
    row_w = -r * wpre - (1 + r) * dedot[..., None] * row_t
    row_m = np.stack([mu_u * du_t0, mu_w + mu_u * du_w, mu_m + mu_u * du_m], axis=-1)
    return np.stack([row_t, row_w, row_m], axis=-2)


def _refine_roots(f, lo, hi, iters=60, f_lo=None, f_hi=None):
    """Safeguarded Newton (bisection fallback) on brackets [lo, hi] where f changes sign; f(x, idx)
    returns (value, derivative) for the brackets idx. Vectorised; converged brackets drop out."""
    lo, hi = np.array(lo, float), np.array(hi, float)
    flo = f(lo, np.arange(lo.size))[0] if f_lo is None else np.array(f_lo, float)
    if f_hi is None:
        x = 0.5 * (lo + hi)
    else:  # secant start from the bracket's end values: Newton then needs ~3 steps
        with np.errstate(divide="ignore", invalid="ignore"):
            x = lo - flo * (hi - lo) / (np.asarray(f_hi) - flo)
        x = np.where(np.isfinite(x) & (x > np.minimum(lo, hi)) & (x < np.maximum(lo, hi)), x,
                     0.5 * (lo + hi))
    act = np.arange(lo.size)
    for _ in range(iters):
        if act.size == 0:
            break
        xa, la, ha, fla = x[act], lo[act], hi[act], flo[act]
        fx, dfx = f(xa, act)
        same = np.sign(fx) == np.sign(fla)
        la, ha = np.where(same, xa, la), np.where(same, ha, xa)
        fla = np.where(same, fx, fla)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = fx / dfx
        xn = xa - step
        lo_b, hi_b = np.minimum(la, ha), np.maximum(la, ha)
        # converged: the Newton correction just applied is below 1e-9 in time (Newton is
        # quadratic here, so the remaining error is ~1e-18; an extremum's value is moreover
        # second-order insensitive to its location), or the bracket is that narrow
        bad = ~np.isfinite(xn) | (xn < lo_b) | (xn > hi_b)
        # a Newton step that leaves the bracket is replaced by bisection: not converged then
        done = ((np.abs(step) <= 1e-9) & ~bad) | (hi_b - lo_b <= 1e-13) | (fx == 0)
        xn = np.where(fx == 0, xa, xn)
        xn = np.where(bad, 0.5 * (la + ha), np.clip(xn, lo_b, hi_b))
        x[act], lo[act], hi[act], flo[act] = xn, la, ha, fla
        act = act[~done]
    return x


def _psi_grid(par: _Par, tau0, w, mom, duration, s, chunk=2048):
    """Psi and Psi' on the grid u = duration * s for many flights, only to bracket roots.

    Cheap forms suffice because every bracket is then refined on the exact flight, and an
    extremum's value is second-order insensitive to its location: 1 - exp(-z) is formed
    directly (absolute error ~1e-16) and sin, cos(2 pi (tau0 + u)) by the angle-sum rule.
    """
    psi = np.empty((len(duration), len(s)))
    dpsi = np.empty_like(psi)
    p, q = _speeds(par, w, mom)
    a = par.w0x - p
    lx, ly = par.lam_x, par.lam_y
    for i in range(0, len(duration), chunk):
        sl = slice(i, i + chunk)
        dur = duration[sl]
        u = dur[:, None] * s[None, :]
        ex, ey = np.exp(-lx[sl, None] * u), np.exp(-ly[sl, None] * u)
        th = w[sl, None] + a[sl, None] * (1.0 - ex) + q[sl, None] * (1.0 - ey)
        th2 = (a[sl] * lx[sl])[:, None] * ex + (q[sl] * ly[sl])[:, None] * ey
        s0, c0 = np.sin(TWO_PI * tau0[sl]), np.cos(TWO_PI * tau0[sl])
        if np.all(dur == dur[0]):   # one period per chunk: tabulate sin, cos once
            ang = TWO_PI * u[0]
            sa, ca = np.sin(ang)[None, :], np.cos(ang)[None, :]
            sn = s0[:, None] * ca + c0[:, None] * sa
            cs = c0[:, None] * ca - s0[:, None] * sa
        else:
            sn, cs = np.sin(TWO_PI * (tau0[sl, None] + u)), np.cos(TWO_PI * (tau0[sl, None] + u))
        e2 = (TWO_PI * par.eps[sl])[:, None]
        psi[sl] = th - e2 * sn
        dpsi[sl] = th2 - TWO_PI * e2 * cs
    return psi, dpsi


def flight_extremes(par: _Par, phi0, tau0, w, mom, duration, grid_per_rev=GRID_PER_REV):
    """Exact min and max of Phi over the open flight (0, duration), vectorised over flights.

    Extrema are the roots of Psi. They are bracketed on a grid of ``grid_per_rev`` points per
    revolution: a sign change of Psi across a cell brackets one root; a cell whose ends have the
    same sign but where Psi' changes sign while Psi heads for zero may hide two roots, so the
    extremum of Psi inside it is located (root of Psi', refined with Psi'') and, if Psi changes
    sign there, the cell is split in two brackets. Psi'' = Theta''' + 8 pi^3 eps sin(...) changes
    sign about twice a revolution, so a cell of 1/6 revolution holds at most one extremum of Psi.
    Every bracket is refined by safeguarded Newton on the exact flight solution. Returns
    (min_phi, max_phi, u_min, u_max): the smallest interior local minimum (+inf if none) and the
    largest interior local maximum (-inf if none), with their times since the flight's start.
    """
    n = int(np.ceil(np.max(duration) * grid_per_rev)) + 1
    s = np.linspace(0.0, 1.0, n)
    nf = len(duration)
    dur = np.asarray(duration, float)
    u = dur[:, None] * s[None, :]
    par = par.map(lambda a: np.broadcast_to(a, (nf,)))
    phi0, tau0, w, mom = (np.broadcast_to(np.asarray(a, float), (nf,)) for a in (phi0, tau0, w, mom))
    psi, dpsi = _psi_grid(par, tau0, w, mom, dur, s)
    neg = psi < 0
    up = neg[:, :-1] & ~neg[:, 1:]      # Psi - -> + : a local minimum of Phi in the cell
    down = ~neg[:, :-1] & neg[:, 1:]    # Psi + -> - : a local maximum
    brackets = []
    for mask in (up, down):
        r, c = np.nonzero(mask)
        brackets.append([r, u[r, c], u[r, c + 1], psi[r, c], psi[r, c + 1]])
    # cells that may hide a pair of roots: Psi' changes sign and Psi heads for zero at the start
    turn = ((dpsi[:, :-1] * dpsi[:, 1:] < 0) & (psi[:, :-1] * dpsi[:, :-1] < 0) & ~(up | down))
    tr, tc = np.nonzero(turn)
    if tr.size:
        pp = par.map(lambda a: a[tr])
        t0, ww, mm = tau0[tr], w[tr], mom[tr]

        def g(x, k):
            return dpsi_d2psi(pp.map(lambda a: a[k]), t0[k], ww[k], mm[k], x)

        lo, hi = u[tr, tc], u[tr, tc + 1]
        ext = _refine_roots(g, lo, hi, f_lo=dpsi[tr, tc], f_hi=dpsi[tr, tc + 1])
        pe = psi_dpsi(pp, t0, ww, mm, ext)[0]
        pa, pb = psi[tr, tc], psi[tr, tc + 1]
        split = np.sign(pe) != np.sign(pa)
        r, lo, hi, ext, pe, pa, pb = (x[split] for x in (tr, lo, hi, ext, pe, pa, pb))
        first_up = pa < 0   # - + - : a minimum, then a maximum; + - + : the reverse
        for kind, first, second in ((0, first_up, ~first_up), (1, ~first_up, first_up)):
            add = [np.concatenate([r[first], r[second]]),
                   np.concatenate([lo[first], ext[second]]),
                   np.concatenate([ext[first], hi[second]]),
                   np.concatenate([pa[first], pe[second]]),
                   np.concatenate([pe[first], pb[second]])]
            brackets[kind] = [np.concatenate([x, y]) for x, y in zip(brackets[kind], add)]
    min_phi, max_phi = np.full(nf, np.inf), np.full(nf, -np.inf)
    u_min, u_max = np.full(nf, np.nan), np.full(nf, np.nan)
    for (rows, lo, hi, flo, fhi), out, uout, sign in ((brackets[0], min_phi, u_min, 1.0),
                                                      (brackets[1], max_phi, u_max, -1.0)):
        if rows.size == 0:
            continue
        order = np.argsort(rows, kind="stable")
        rows, lo, hi, flo, fhi = rows[order], lo[order], hi[order], flo[order], fhi[order]
        pr = par.map(lambda a, rows=rows: a[rows])
        args = (phi0[rows], tau0[rows], w[rows], mom[rows])

        def f(x, k, pr=pr, args=args):
            return psi_dpsi(pr.map(lambda a: a[k]), args[1][k], args[2][k], args[3][k], x)

        root = _refine_roots(f, lo, hi, f_lo=flo, f_hi=fhi)
        val = phi_psi(pr, args[0], args[1], args[2], args[3], root)[0]
        inside = (root > 0) & (root < dur[rows])          # roots strictly inside the flight
        key = np.where(inside, sign * val, np.inf)
        starts = np.flatnonzero(np.r_[True, rows[1:] != rows[:-1]])
        best = np.minimum.reduceat(key, starts)
        pos = np.flatnonzero(key == np.repeat(best, np.diff(np.r_[starts, rows.size])))
        first = pos[np.r_[True, rows[pos][1:] != rows[pos][:-1]]]
        out[rows[starts]] = sign * best
        uout[rows[first]] = root[first]
    return min_phi, max_phi, u_min, u_max


