"""P(m,1,0) orbits (section 3.1): the exact generalised (18), the paper's forms (18)-(23),
exact admissibility on the flight and stability, vectorised over models."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import flight_scan
from ..errors import DomainError
from ..model import Model, as_model
from .flight import (TWO_PI, GRID_PER_REV, _Par, map_jacobian,
                     xcothx_minus_1)

M_MAX_LIMIT = 64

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
    # one compiled pass (solver.orbits.flight_scan.pm10_table): the generalised (18), the post-impact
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


