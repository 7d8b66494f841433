"""Rattle orbits of the impacting model (section 3): P(m,1,0), P(1,1,1) and their stability.

Impacting model (kappa -> infinity, as in the paper's section 3). In free flight |Phi| < beta the
shafts decouple (model.py's shaft equations with B = 0)::

    theta_X' = w0_X + (p - w0_X) exp(-lam_X u),   w0_X = 4 pi / (1 + zeta),  lam_X = delta_X / (1 + eta)
    theta_Y' = q exp(-lam_Y u),                                               lam_Y = delta_Y / (1 - eta)

(u = time since the last impact, p, q = shaft speeds just after it). For zeta = 0 the rates are the
paper's lambda_+- = delta / (1 +- eta) of (17). At Phi = +-beta the impact reverses the relative
velocity Psi with restitution r (Newtonian, r = 1 in the paper, (27)) and conserves the angular
momentum (1 + eta) theta_X' + (1 - eta) theta_Y' ((16), (28), (29): Z + eta Psi is conserved).

State between impacts: the impact time tau, the relative shaft speed w = theta_X' - theta_Y'
and the momentum M = (1 + eta) theta_X' + (1 - eta) theta_Y'. Carrying w itself (not p - q) keeps
the O(delta) relative motion free of cancellation against the O(4 pi) shaft speeds.

P(m,1,0), generalised here to unequal damping (derived: periodicity of the shaft speeds over m
revolutions, zero net relative rotation, momentum conservation and velocity reversal; see
tests/test_orbits.py::test_pm10_condition_reduces_to_eq18 and the simulation tests)::

    epsilon sin(2 pi sigma) = -[(1 - zeta) g(x_X) + (1 + zeta) g(x_Y)] / (1 + zeta)
    x_X = lam_X m / 2,  x_Y = lam_Y m / 2,  g(x) = x coth x - 1
    v   = 2 pi m delta (1 - zeta) / (1 - eta^2)             (impact velocity, any sigma)

For zeta = 0 the first line is (18) exactly (2 - x coth x - ... with x = delta m / (2 (1 -+ eta))),
written through g so that the ~1e-9 right-hand side is not the difference of numbers ~1.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import optimize

from . import flight_scan
from .errors import DomainError
from .model import Model, as_model

TWO_PI = 2.0 * np.pi
#: Grid points per revolution used to bracket the extrema of Phi in a flight (then refined).
GRID_PER_REV = 6
M_MAX_LIMIT = 64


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


# ------------------------------------------------------------------------------------------
# P(m,1,0): exact condition, flight extremes, stability (vectorised over models).

@dataclass(frozen=True)
class PM10:
    """P(m,1,0) orbits for an array of models: every array has shape model_shape + (m_max, 2);
    the last axis is the phase (0 = in phase, sigma near 0; 1 = out of phase, sigma near 1/2).

    Attributes
    ----------
    m : period [revolutions]
    arg : the arcsin argument of (18), epsilon sin(2 pi sigma) / epsilon
    exists : |arg| <= 1
    sigma : impact phase in [0, 1) (NaN where not existing)
    impact_velocity : v = 2 pi m delta (1 - zeta) / (1 - eta^2) [rad per revolution]
    min_phi, max_phi : exact extremes of Phi over the open flight (0, m) [rad]; max_phi is the
        largest interior local maximum (beta when Phi has none)
    admissible : exists, min_phi > -beta and max_phi < beta
    multipliers : eigenvalues of the linearised impact map, shape (..., 3), complex (NaN where
        not existing)
    stable : admissible and every |multiplier| < 1
    sigma_asymptotic : (19) [-]
    admissible_asymptotic, min_phi_asymptotic : (22), (23) as printed
    """

    m: np.ndarray
    arg: np.ndarray
    exists: np.ndarray
    sigma: np.ndarray
    impact_velocity: np.ndarray
    min_phi: np.ndarray
    max_phi: np.ndarray
    admissible: np.ndarray
    multipliers: np.ndarray
    stable: np.ndarray
    sigma_asymptotic: np.ndarray
    admissible_asymptotic: np.ndarray
    min_phi_asymptotic: np.ndarray


def pm10_rhs(model, m):
    """epsilon sin(2 pi sigma) from the generalised (18) (module docstring), for period m."""
    par = _Par.of(as_model(model))
    m = np.asarray(m, float)
    gx = xcothx_minus_1(0.5 * par.lam_x * m)
    gy = xcothx_minus_1(0.5 * par.lam_y * m)
    return -((1 - par.zeta) * gx + (1 + par.zeta) * gy) / (1 + par.zeta)


def eq18_printed(model, m):
    """The arcsin argument of (18) evaluated as printed (zeta = 0 only)."""
    mm = as_model(model)
    d, e = np.asarray(mm.delta), np.asarray(mm.eta)
    a, b = d * m / (2 * (1 - e)), d * m / (2 * (1 + e))
    return (2 - a / np.tanh(a) - b / np.tanh(b)) / mm.epsilon


def eq19_sigma(model, m):
    """(19): sigma to O(delta^2), (in, out); generalised to zeta (derived from the series of g)."""
    par = _Par.of(as_model(model))
    m = np.asarray(m, float)
    s2 = -(par.delta**2 * m**2 * (1 - par.zeta) / 12) * (
        (1 + par.zeta) / (1 + par.eta) ** 2 + (1 - par.zeta) / (1 - par.eta) ** 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = s2 / (TWO_PI * par.eps)
    return np.mod(s, 1.0), 0.5 - s


def eq20_bound(model, m):
    """Existence threshold on epsilon from (18) to leading order: P(m,1,0) exists for
    epsilon >= delta^2 m^2 (1 + eta^2) / (6 (1 - eta^2)^2) (zeta = 0).

    The paper's (20) prints (1 - eta^2) to the first power and the inequality the other way
    round; see the README and tests/test_orbits.py::test_eq20_as_printed_is_inconsistent.
    """
    mm = as_model(model)
    d, e = np.asarray(mm.delta), np.asarray(mm.eta)
    return d**2 * m**2 * (1 + e**2) / (6 * (1 - e**2) ** 2)


def eq20_printed(model, m):
    """(20) as printed: delta^2 m^2 (1 + eta^2) / (6 (1 - eta^2))."""
    mm = as_model(model)
    d, e = np.asarray(mm.delta), np.asarray(mm.eta)
    return d**2 * m**2 * (1 + e**2) / (6 * (1 - e**2))


def eq22_23_min_phi(model, m):
    """Leading-order minimum of Phi behind (22), (23) as printed: (in, out) phase.

    beta - pi m^2 delta_Y / (2 (1 - eta^2)) -+ 2 eps [m odd], delta_Y = delta (1 - zeta): the
    extremum near tau_hat = sigma + m/2 of (21) only. min_phi > -beta is (22), (23) exactly for
    zeta = 0 (the delta_Y generalisation is derived: the leading drift is
    D(u) = 2 pi delta_Y u (u - m) / (1 - eta^2)).
    """
    par = _Par.of(as_model(model))
    m = np.asarray(m)
    drift = np.pi * m**2 * par.delta * (1 - par.zeta) / (2 * (1 - par.eta**2))
    odd = (m % 2) == 1
    ecc = np.where(odd, 2 * par.eps, 0.0)
    return par.beta - drift - ecc, par.beta - drift + ecc


def min_phi_leading_order(model, m, grid_per_rev=512):
    """Leading-order minimum of Phi over the whole P(m,1,0) flight: (in, out) phase.

    Derived here: Phi - beta = L(u) + O(delta^2, eps delta) with
    L(u) = c u (u - m) -+ 2 eps sin^2(pi u), c = 2 pi delta_Y / (1 - eta^2) (sigma ~ 0 in phase,
    ~ 1/2 out of phase). (21)-(23) expand about u = m/2 only. That is the minimum of L for odd m
    in phase and even m out of phase; for even m in phase and odd m out of phase it is not once
    eps is comparable with c: the eccentric dip then sits half a revolution (or less) away.
    L is minimised here on a fine grid (this is a diagnostic, not the exact check).
    """
    par = _Par.of(as_model(model))
    m = np.asarray(m, float)
    c = TWO_PI * par.delta * (1 - par.zeta) / (1 - par.eta**2)
    s = np.linspace(0.0, 1.0, int(grid_per_rev * np.max(m)) + 1)
    u = np.asarray(m)[..., None] * s
    drift = np.asarray(c)[..., None] * u * (u - np.asarray(m)[..., None])
    dip = 2 * np.asarray(par.eps)[..., None] * np.sin(np.pi * u) ** 2
    return par.beta + (drift - dip).min(axis=-1), par.beta + (drift + dip).min(axis=-1)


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


def pm10_orbits(model, m_max: int = 4, stability: bool = True) -> PM10:
    """All P(m,1,0) orbits, m = 1..m_max, both phases, for a model or an array of models.

    Exact: sigma from the generalised (18), the flight checked on the exact solution, the
    multipliers of the analytic Jacobian of the impact map. Vectorised: one call for many models.
    """
    if not (isinstance(m_max, (int, np.integer)) and 1 <= m_max <= M_MAX_LIMIT):
        raise DomainError("m_max", m_max, f"must be an integer in [1, {M_MAX_LIMIT}]")
    mod = as_model(model).broadcast()
    shape = np.shape(mod.delta)
    flat = Model(*(np.ravel(getattr(mod, f)) for f in ("delta", "kappa", "beta", "epsilon", "eta", "zeta")))
    nmod = flat.delta.size
    ms = np.arange(1, m_max + 1)
    # owned copies: numba warns on the read-only views broadcast_to returns
    c = lambda a: np.array(np.broadcast_to(np.asarray(a, float), (nmod,)))  # noqa: E731
    # one compiled pass (solver.flight_scan.pm10_table): the generalised (18), the post-impact
    # state and the exact flight extremes of every orbit; tested against the numpy forms here
    arg, sigma, v, w_post, mom_post, min_phi, max_phi = flight_scan.pm10_table(
        c(flat.delta), c(flat.beta), c(flat.epsilon), c(flat.eta), c(flat.zeta), int(m_max),
        int(GRID_PER_REV))
    exists = np.abs(arg) <= 1.0
    beta = np.asarray(flat.beta, float).reshape(-1, 1, 1)
    # no interior maximum (max_phi = -inf) means Phi stays below beta inside the flight
    ex2 = exists[..., None]
    admissible = ex2 & (min_phi > -beta) & (max_phi < beta)
    max_phi = np.where(ex2 & ~np.isfinite(max_phi), beta, max_phi)

    mult = np.full((nmod, m_max, 2, 3), np.nan + 0j)
    if stability and exists.any():
        ii, jj = np.nonzero(exists)
        par = _Par.of(flat).map(lambda a: np.broadcast_to(a, (nmod,))[ii])
        mj = ms[jj].astype(float)
        for k in range(2):
            jac = map_jacobian(par, sigma[ii, jj, k], w_post[ii, jj], mom_post[ii, jj], mj)
            ev = np.linalg.eigvals(jac)
            mult[ii, jj, k] = ev[np.arange(len(ev))[:, None], np.argsort(-np.abs(ev), axis=-1)]
    stable = admissible & np.all(np.abs(mult) < 1.0, axis=-1)

    # the paper's asymptotic forms beside the exact values (per model and m: no phase axis)
    asym_model = Model(flat.delta[:, None], 1.0, flat.beta[:, None], flat.epsilon[:, None],
                       flat.eta[:, None], flat.zeta[:, None])
    eps_safe = np.where(flat.epsilon > 0, flat.epsilon, 1.0)[:, None]
    s_in, s_out = eq19_sigma(Model(flat.delta[:, None], 1.0, flat.beta[:, None], eps_safe,
                                   flat.eta[:, None], flat.zeta[:, None]), ms[None, :].astype(float))
    sig_as = np.stack(np.broadcast_arrays(s_in, s_out), axis=-1)
    mn_in, mn_out = eq22_23_min_phi(asym_model, ms[None, :])
    min_as = np.stack(np.broadcast_arrays(mn_in, mn_out), axis=-1)
    adm_as = ex2 & (min_as > -beta)
    v2 = np.broadcast_to(v[..., None], (nmod, m_max, 2))
    ex2 = np.broadcast_to(ex2, (nmod, m_max, 2))
    arg2 = np.broadcast_to(arg[..., None], (nmod, m_max, 2))
    m_all = np.broadcast_to(ms[None, :, None], (nmod, m_max, 2))

    rs = lambda a: a.reshape(shape + a.shape[1:])  # noqa: E731
    return PM10(
        m=rs(m_all), arg=rs(arg2), exists=rs(ex2), sigma=rs(sigma), impact_velocity=rs(v2),
        min_phi=rs(min_phi), max_phi=rs(max_phi), admissible=rs(admissible), multipliers=rs(mult),
        stable=rs(stable), sigma_asymptotic=rs(sig_as), admissible_asymptotic=rs(adm_as),
        min_phi_asymptotic=rs(min_as),
    )


def pm10_initial_state(model, m: int, phase: str):
    """Post-impact state (tau, Phi, Psi, Z, theta_X', theta_Y') of the P(m,1,0) orbit, for
    starting a simulation on it. Raises DomainError when the orbit does not exist."""
    res = pm10_orbits(model, m_max=m, stability=False)
    k = 0 if phase == "in" else 1
    if not bool(res.exists[m - 1, k]):
        raise DomainError("orbit", f"P({m},1,0) {phase}", "does not exist for this model ((18))")
    mod = as_model(model)
    par = _Par.of(mod)
    sigma = float(res.sigma[m - 1, k])
    v = float(res.impact_velocity[m - 1, k])
    kk = -TWO_PI * m * par.delta * (1 - par.zeta)
    p = float(par.w0x + kk / (-np.expm1(-par.lam_x * m) * (1 + par.eta)))
    q = float(-kk / ((1 - par.eta) * -np.expm1(-par.lam_y * m)))
    z = p + q
    return {"tau": sigma, "phi": float(mod.beta), "psi": -v, "z": z, "theta_x_dot": p,
            "theta_y_dot": q}


# ------------------------------------------------------------------------------------------
# P(1,1,1): impacts at +beta (sigma_A) and -beta (sigma_B) every revolution, (24)-(30).

def _p111_cycle(par: _Par, sa, ua, r=1.0):
    """For impact times sigma_A and sigma_B = sigma_A + u_A (arrays), the periodic post-impact
    state at A (the cycle map (w, M) -> (w', M') is affine: its fixed point is solved exactly)
    and the two arrival residuals of (25), (26). Vectorised over (sa, ua)."""
    sa, ua = np.asarray(sa, float), np.asarray(ua, float)
    sb, ub = sa + ua, 1.0 - ua

    def cycle(w, mom):
        _, thd, _, mb = flight(par, sa, w, mom, ua)
        wb = impact(par, sb, thd, r)
        _, thd2, _, ma = flight(par, sb, wb, mb, ub)
        return impact(par, sa + 1.0, thd2, r), ma

    w00, m00 = np.zeros_like(sa), np.full_like(sa, 4 * np.pi)
    c_w, c_m = cycle(w00, m00)
    a_ww, a_mw = (x - y for x, y in zip(cycle(w00 + 1.0, m00), (c_w, c_m)))
    a_wm, a_mm = (x - y for x, y in zip(cycle(w00, m00 + 1.0), (c_w, c_m)))
    # fixed point of x -> c + A (x - x00): (I - A) x = c - A x00
    rw = c_w - a_wm * m00
    rm = c_m - a_mm * m00
    det = (1 - a_ww) * (1 - a_mm) - a_wm * a_mw
    w_a = ((1 - a_mm) * rw + a_wm * rm) / det
    m_a = (a_mw * rw + (1 - a_ww) * rm) / det
    dth_a, thd_a, _, m_b = flight(par, sa, w_a, m_a, ua)
    w_b = impact(par, sb, thd_a, r)
    dth_b, _, _, _ = flight(par, sb, w_b, m_b, ub)
    e = par.eps
    res1 = 2 * par.beta + dth_a + e * (np.cos(TWO_PI * sb) - np.cos(TWO_PI * sa))   # (25)
    res2 = -2 * par.beta + dth_b + e * (np.cos(TWO_PI * sa) - np.cos(TWO_PI * sb))  # (26)
    return (w_a, m_a, w_b, m_b), np.stack([res1, res2], axis=-1)


def p111_constants(par: _Par) -> tuple:
    """The scalar flight constants solver.flight_scan.p111_cycle takes, in its order."""
    return tuple(float(getattr(par, f)) for f in ("eta", "lam_x", "lam_y", "w0x", "eps", "beta"))


def _scalar_cycle(par, sa, ua):
    (w_a, m_a, w_b, m_b), res = _p111_cycle(par, np.array([sa]), np.array([ua]))
    return (float(w_a[0]), float(m_a[0]), float(w_b[0]), float(m_b[0])), res[0]


def _unique_roots(x, tol=1e-9):
    """Distinct (sigma_A mod 1, u_A) rows, to tol."""
    if not len(x):
        return np.zeros((0, 2))
    x = np.column_stack([np.mod(x[:, 0], 1.0), x[:, 1]])
    x = x[np.lexsort((x[:, 1], x[:, 0]))]
    keep = [0]
    for i in range(1, len(x)):
        d = np.abs(x[keep] - x[i])
        d[:, 0] = np.minimum(d[:, 0], 1 - d[:, 0])
        if np.all(np.max(d, axis=1) > tol):
            keep.append(i)
    return x[keep]


def _newton2(fun, x, iters=40, h=1e-7):
    """Damped Newton for many 2-d systems at once (finite-difference Jacobian)."""
    for _ in range(iters):
        f = fun(x)
        j0 = (fun(x + [h, 0.0]) - f) / h
        j1 = (fun(x + [0.0, h]) - f) / h
        det = j0[:, 0] * j1[:, 1] - j1[:, 0] * j0[:, 1]
        with np.errstate(divide="ignore", invalid="ignore"):
            dx0 = (f[:, 0] * j1[:, 1] - j1[:, 0] * f[:, 1]) / det
            dx1 = (j0[:, 0] * f[:, 1] - f[:, 0] * j0[:, 1]) / det
        step = np.stack([dx0, dx1], axis=-1)
        step = np.where(np.isfinite(step), step, 0.0)
        # keep u_A in (0, 1) and steps modest
        scale = np.minimum(1.0, 0.1 / np.maximum(np.abs(step).max(axis=1), 1e-300))
        x = x - step * scale[:, None]
        x[:, 1] = np.clip(x[:, 1], 1e-7, 1 - 1e-7)
    return x


def p111_orbits(model, n_starts: int = 64) -> list[dict]:
    """All P(1,1,1) orbits found by root finding on (25)-(30), started from the cells of an
    n_starts x n_starts grid of (sigma_A, u_A = sigma_B - sigma_A) where both residuals change
    sign, with admissibility and stability. Scalar model only."""
    mod = as_model(model)
    par = _Par.of(mod)
    scale = float(par.beta + par.eps)
    consts = p111_constants(par)

    def resid(x):
        # compiled _p111_cycle (solver.flight_scan.p111_cycle; equal to it, tested)
        x = np.asarray(x, float)
        return flight_scan.p111_cycle(*consts, np.ascontiguousarray(x[:, 0]),
                                      np.ascontiguousarray(x[:, 1]), 1.0)[1] / scale
    # Candidate cells of a (sigma_A, u_A) grid where both residuals change sign at the corners
    # (robust where the zero curves are steep), u_A also log-spaced towards 0 and 1; Newton from
    # each candidate cell's centre and corners.
    near = np.logspace(-6, np.log10(0.5 / n_starts), 8)
    starts = []
    for shift in (0.0, 0.5 / n_starts):   # a second grid, offset by half a cell
        sg = np.linspace(0.0, 1.0, n_starts + 1) + shift
        ug = np.unique(np.concatenate([near, np.linspace(0, 1, n_starts + 1)[1:-1] + shift, 1 - near]))
        ug = ug[(ug > 0) & (ug < 1)]
        S, U = np.meshgrid(sg, ug, indexing="ij")
        r = resid(np.column_stack([S.ravel(), U.ravel()])).reshape(S.shape + (2,))
        # a corner within 1e-3 of zero counts as both signs
        pos, neg = r > -1e-3, r < 1e-3
        change = np.ones(S[:-1, :-1].shape, bool)
        for k in range(2):
            cp = pos[:-1, :-1, k] | pos[1:, :-1, k] | pos[:-1, 1:, k] | pos[1:, 1:, k]
            cn = neg[:-1, :-1, k] | neg[1:, :-1, k] | neg[:-1, 1:, k] | neg[1:, 1:, k]
            change &= cp & cn
        ci, cj = np.nonzero(change)
        starts.append(np.column_stack([(S[ci, cj] + S[ci + 1, cj]) / 2, (U[ci, cj] + U[ci, cj + 1]) / 2]))
        for di, dj in ((0, 0), (1, 0), (0, 1), (1, 1)):
            starts.append(np.column_stack([S[ci + di, cj + dj], U[ci + di, cj + dj]]))
    x0 = np.concatenate(starts)
    def converged(x):
        return np.all(np.abs(resid(x)) < 1e-9, axis=1) & (x[:, 1] > 1e-7) & (x[:, 1] < 1 - 1e-7)

    x = _newton2(resid, x0, iters=60)
    roots = _unique_roots(x[converged(x)])
    # orbits are born in pairs (saddle-node bifurcations) and a twin can sit 1e-6 away from a
    # root already found: deflated Newton, R(x) (1 + 1/|x - x*|^2), from small offsets finds it
    for _ in range(2):
        if not len(roots):
            break
        offs = np.array([[a * r, b * r] for r in (1e-6, 1e-5, 1e-4, 1e-3)
                         for a, b in ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (-1, -1), (1, -1), (-1, 1))])
        anchors = np.repeat(roots, len(offs), axis=0)
        x1 = anchors + np.tile(offs, (len(roots), 1))

        def deflated(x, anchors=anchors):
            d2 = np.sum((x - anchors) ** 2, axis=1)
            return resid(x) * (1.0 + 1e-12 / np.maximum(d2, 1e-300))[:, None]

        x1 = _newton2(deflated, x1, iters=40)
        new = _unique_roots(x1[converged(x1)])
        merged = _unique_roots(np.concatenate([roots, new]))
        if len(merged) == len(roots):
            break
        roots = merged
    cand = roots
    found = []
    for sa, ua in cand:
        sol = optimize.root(lambda y: resid(np.array([y]))[0], [sa, ua], method="hybr",
                            options={"xtol": 1e-15})
        if sol.success:
            sa, ua = float(np.mod(sol.x[0], 1.0)), float(sol.x[1])
        # scaled by beta + eps: 1e-10 is the rounding floor of the O(4 pi) terms in the cycle
        if not (0 < ua < 1) or np.max(np.abs(resid(np.array([[sa, ua]])))) > 1e-10:
            continue
        if any(abs(((sa - f["sigma_a"] + 0.5) % 1.0) - 0.5) < 1e-8 and abs(ua - f["_ua"]) < 1e-8
               for f in found):
            continue
        found.append({"sigma_a": float(sa), "_ua": float(ua)})
    out = []
    for f in sorted(found, key=lambda d: d["sigma_a"]):
        sa, ua = f["sigma_a"], f["_ua"]
        (w_a, m_a, w_b, m_b), _ = _scalar_cycle(par, sa, ua)
        sb = sa + ua
        # approach velocities: at B Psi_pre < 0 (moving to -beta), at A (end of leg B) Psi_pre > 0
        _, psi_b_pre, _ = phi_psi(par, par.beta, sa, w_a, m_a, ua)
        _, psi_a_pre, _ = phi_psi(par, -par.beta, sb, w_b, m_b, 1.0 - ua)
        ext = flight_extremes(par, np.array([par.beta, -par.beta]), np.array([sa, sb]),
                              np.array([w_a, w_b]), np.array([m_a, m_b]), np.array([ua, 1.0 - ua]))
        mn_a, mn_b = ext[0]
        mx_a, mx_b = ext[1]
        psi_a_post = -psi_a_pre
        adm = bool(psi_b_pre < 0 and psi_a_pre > 0 and mn_a > -par.beta and mx_a < par.beta
                   and mn_b > -par.beta and mx_b < par.beta)
        ja = map_jacobian(par, sa, w_a, m_a, ua)
        jb = map_jacobian(par, sb, w_b, m_b, 1.0 - ua)
        mult = np.linalg.eigvals(jb @ ja)
        mult = mult[np.argsort(-np.abs(mult))]
        out.append({
            "sigma_a": sa, "sigma_b": float(np.mod(sb, 1.0)), "impact_velocity": float(abs(psi_a_pre)),
            "impact_velocity_b": float(abs(psi_b_pre)), "exists": True, "admissible": adm,
            "min_phi": float(min(mn_a, mn_b, -par.beta)), "max_phi": float(max(mx_a, mx_b, par.beta)),
            "multipliers": mult, "stable": bool(adm and np.all(np.abs(mult) < 1)),
            "state_a": {"tau": sa, "w": float(w_a), "mom": float(m_a), "psi_post": float(psi_a_post)},
        })
    return out


# ------------------------------------------------------------------------------------------
# Public scalar interface.

@dataclass(frozen=True)
class Orbit:
    """One periodic impacting orbit (scalar model).

    Attributes
    ----------
    type : "P(m,1,0)" or "P(1,1,1)"
    m : period in revolutions
    phase : "in" or "out" for P(m,1,0); None for P(1,1,1)
    exists : the defining equations have a solution ((18): |arcsin argument| <= 1)
    admissible : the solution stays inside the freeplay band between its impacts
    sigma : impact phase in [0, 1) (P(m,1,0)); None otherwise
    sigma_a, sigma_b : impact phases at +beta and -beta (P(1,1,1)); None otherwise
    impact_velocity : relative velocity |Psi| at the +beta impact [rad per revolution]
    impact_velocity_b : |Psi| at the -beta impact (P(1,1,1)); None otherwise
    min_phi, max_phi : extremes of Phi over the flight(s) [rad]
    stable : all multipliers inside the unit circle (None when not admissible)
    multipliers : eigenvalues of the linearised impact-to-impact map (complex), empty if n/a
    asymptotic : the paper's asymptotic values ((19), (22)/(23)) evaluated beside the exact ones
    """

    type: str
    m: int
    phase: str | None
    exists: bool
    admissible: bool
    sigma: float | None = None
    sigma_a: float | None = None
    sigma_b: float | None = None
    impact_velocity: float | None = None
    impact_velocity_b: float | None = None
    min_phi: float | None = None
    max_phi: float | None = None
    stable: bool | None = None
    multipliers: tuple = ()
    asymptotic: dict = field(default_factory=dict)


def rattle_orbits(model, m_max: int = 4, p111: bool = True) -> list[Orbit]:
    """Every P(m,1,0) orbit for m = 1..m_max, both phases (existing or not), then P(1,1,1) orbits."""
    mod = as_model(model)
    if np.ndim(mod.delta) or np.ndim(mod.epsilon):
        raise DomainError("model", "array", "rattle_orbits takes one model; use pm10_orbits for arrays")
    res = pm10_orbits(mod, m_max=m_max)
    out = []
    f = lambda x: None if not np.isfinite(x) else float(x)  # noqa: E731
    for i in range(m_max):
        for k, phase in enumerate(("in", "out")):
            ex = bool(res.exists[i, k])
            adm = bool(res.admissible[i, k])
            out.append(Orbit(
                type="P(m,1,0)", m=i + 1, phase=phase, exists=ex, admissible=adm,
                sigma=f(res.sigma[i, k]) if ex else None,
                impact_velocity=float(res.impact_velocity[i, k]) if ex else None,
                min_phi=f(res.min_phi[i, k]) if ex else None,
                max_phi=f(res.max_phi[i, k]) if ex else None,
                stable=bool(res.stable[i, k]) if adm else None,
                multipliers=tuple(complex(z) for z in res.multipliers[i, k]) if ex else (),
                asymptotic={"sigma_eq19": f(res.sigma_asymptotic[i, k]),
                            "min_phi_eq22_23": f(res.min_phi_asymptotic[i, k]),
                            "admissible_eq22_23": bool(res.admissible_asymptotic[i, k]),
                            "arcsin_argument_eq18": f(res.arg[i, k])},
            ))
    if p111:
        for o in p111_orbits(mod):
            out.append(Orbit(
                type="P(1,1,1)", m=1, phase=None, exists=True, admissible=o["admissible"],
                sigma_a=o["sigma_a"], sigma_b=o["sigma_b"], impact_velocity=o["impact_velocity"],
                impact_velocity_b=o["impact_velocity_b"], min_phi=o["min_phi"], max_phi=o["max_phi"],
                stable=o["stable"] if o["admissible"] else None,
                multipliers=tuple(complex(z) for z in o["multipliers"]),
            ))
    return out


def orbit_start(model, orbit: str = "P(m,1,0)", m: int = 1, phase: str = "in", index: int = 0):
    """State (phi, psi, z) at an integer time on a rattle orbit, to start a simulation on it.

    The orbit's post-impact state is carried along its exact flight to the first integer time
    at or after its impact (the forcing has period 1, so that state is the orbit's state at
    tau = 0 too). ``orbit`` is "P(m,1,0)" (with ``m`` and ``phase``) or "P(1,1,1)" (``index``
    into :func:`p111_orbits`, in its order). Z = theta_X' + theta_Y' = M - eta w (derived from
    the definitions of w and M). Raises DomainError when the orbit does not exist.
    """
    mod = as_model(model)
    par = _Par.of(mod)
    if orbit == "P(m,1,0)":
        if not (isinstance(m, (int, np.integer)) and 1 <= m <= M_MAX_LIMIT):
            raise DomainError("initial.m", m, f"must be an integer in [1, {M_MAX_LIMIT}]")
        if phase not in ("in", "out"):
            raise DomainError("initial.phase", phase, 'must be "in" or "out"')
        try:
            st = pm10_initial_state(mod, m, phase)
        except DomainError as exc:
            raise DomainError("initial", f"P({m},1,0) {phase}", exc.rule) from exc
        tau, phi0 = st["tau"], float(mod.beta)
        w = st["theta_x_dot"] - st["theta_y_dot"]
        mom = (1 + mod.eta) * st["theta_x_dot"] + (1 - mod.eta) * st["theta_y_dot"]
    elif orbit == "P(1,1,1)":
        found = p111_orbits(mod)
        if not (isinstance(index, (int, np.integer)) and 0 <= index < len(found)):
            raise DomainError("initial.index", index,
                              f"must index one of the {len(found)} P(1,1,1) orbits of this model")
        sa = found[index]["state_a"]
        tau, phi0, w, mom = sa["tau"], float(mod.beta), sa["w"], sa["mom"]
        ua = (found[index]["sigma_b"] - found[index]["sigma_a"]) % 1.0
        if np.ceil(tau) - tau > ua:   # the -beta impact comes first: carry on from it
            _, thd, _, mom_b = flight(par, tau, w, mom, ua)
            tau, phi0 = tau + ua, -float(mod.beta)
            w, mom = float(impact(par, tau, thd)), float(mom_b)
    else:
        raise DomainError("initial.orbit", orbit, 'must be "P(m,1,0)" or "P(1,1,1)"')
    u = float(np.ceil(tau) - tau)
    phi, psi, _ = phi_psi(par, phi0, tau, w, mom, u)
    _, thd, _, mom_u = flight(par, tau, w, mom, u)
    return {"phi": float(phi), "psi": float(psi), "z": float(mom_u - mod.eta * thd)}
