"""P(1,1,1) orbits (section 3.2, (24)-(30)): impacts at +beta and -beta every revolution.

Every root of (25)-(30) in the unit square (sigma_A in [0, 1), u_A = sigma_B - sigma_A in
(0, 1)) is found by the certified search of :mod:`solver.orbits.p111_kernel` (interval
enclosures of the residuals and their Jacobian over boxes, exclusion, Krawczyk uniqueness), then
checked for admissibility on the exact flight and for stability, vectorised over models.
"""

from __future__ import annotations

import numpy as np
from scipy import optimize

from . import flight_scan, p111_kernel
from ..errors import DomainError
from ..model import Model, as_model
from .flight import GRID_PER_REV, TWO_PI, _Par, flight, impact, map_jacobian, phi_psi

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
    """The scalar flight constants solver.orbits.flight_scan.p111_cycle takes, in its order."""
    return tuple(float(getattr(par, f)) for f in ("eta", "lam_x", "lam_y", "w0x", "eps", "beta"))


def _scalar_cycle(par, sa, ua):
    (w_a, m_a, w_b, m_b), res = _p111_cycle(par, np.array([sa]), np.array([ua]))
    return (float(w_a[0]), float(m_a[0]), float(w_b[0]), float(m_b[0])), res[0]


#: An orbit within this relative distance of an admissibility or existence boundary is flagged
#: ``near_boundary``: a perturbation of the inputs by a few ulps may move it across.
NEAR_BOUNDARY = 1e-9
#: Initial grid of the box search (theta x u).
GRID0 = (8, 4)


def _flat_models(models) -> Model:
    mod = as_model(models).broadcast()
    return Model(*(np.atleast_1d(np.ravel(np.asarray(getattr(mod, f), float)))
                   for f in ("delta", "kappa", "beta", "epsilon", "eta", "zeta")))


def p111_roots(models):
    """The certified roots of (25)-(30) of each model (flat arrays): per root the model index,
    sigma_A, u_A, whether it is certified (a simple root isolated by Krawczyk's test) or an
    unresolved near-degenerate one, and the isolating radius. Raises DomainError when a
    model exhausts the search's box budget (never silently incomplete)."""
    mod = _flat_models(models)
    par = _Par.of(mod)
    n = mod.delta.size
    c = lambda a: np.ascontiguousarray(np.broadcast_to(np.asarray(a, float), (n,)))  # noqa: E731
    with np.errstate(all="ignore"):
        roots, counts, _ = p111_kernel.p111_search(c(par.eta), c(par.lam_x), c(par.lam_y),
                                                   c(par.w0x), c(par.beta), c(par.eps), *GRID0)
    if np.any(counts < 0):
        i = int(np.flatnonzero(counts < 0)[0])
        raise DomainError(
            "model", {f: float(getattr(mod, f)[i]) for f in ("delta", "beta", "epsilon", "eta", "zeta")},
            f"the certified P(1,1,1) search cannot isolate every root of (25)-(30) for this model "
            f"within {p111_kernel.MAX_BOXES} boxes at its resolution of "
            f"{p111_kernel.RES_FLOOR:g} rev: roots crowd into layers thinner than that (met only "
            f"far from real pumps: backlash beta <= 1e-6 with |zeta| or |eta| near 1, or "
            f"epsilon / beta >= 1e9); the P(1,1,1) set would not be certified complete")
    idx = np.repeat(np.arange(n), counts)
    sel = np.arange(p111_kernel.MAX_ROOTS)[None, :] < counts[:, None]
    r = roots[sel]
    return idx, r[:, 0], r[:, 1], r[:, 2] == 1.0, r[:, 3]


def p111_orbits_batch(models) -> list[list[dict]]:
    """All P(1,1,1) orbits of each model (a Model of arrays or scalars), in model order; each
    model's orbits sorted by sigma_A. One compiled search over every model, then admissibility
    (exact flight extremes, compiled) and stability for every root at once."""
    mod = _flat_models(models)
    n = mod.delta.size
    idx, sa, ua, cert, rad = p111_roots(mod)
    order = np.lexsort((sa, idx))
    idx, sa, ua, cert, rad = idx[order], sa[order], ua[order], cert[order], rad[order]
    out: list[list[dict]] = [[] for _ in range(n)]
    if idx.size == 0:
        return out
    par = _Par.of(mod).map(lambda a: np.broadcast_to(a, (n,))[idx])
    k = idx.size
    c = lambda a: np.ascontiguousarray(np.broadcast_to(np.asarray(a, float), (k,)))  # noqa: E731
    with np.errstate(all="ignore"):
        w_a, m_a, f, jac, scale = p111_kernel.p111_points(
            c(par.eta), c(par.lam_x), c(par.lam_y), c(par.w0x), c(par.beta), c(par.eps), sa, ua)
        sb = sa + ua
        ub = 1.0 - ua
        _, thd_a, _, m_b = flight(par, sa, w_a, m_a, ua)
        w_b = impact(par, sb, thd_a)
        # approach velocities: at B Psi_pre < 0 (moving to -beta), at A (end of leg B) Psi_pre > 0
        _, psi_b_pre, _ = phi_psi(par, par.beta, sa, w_a, m_a, ua)
        _, psi_a_pre, _ = phi_psi(par, -par.beta, sb, w_b, m_b, ub)
        two = lambda a, b: np.concatenate([c(a), c(b)])  # noqa: E731
        mn, mx = flight_scan.flight_extremes_many(
            two(par.eta, par.eta), two(par.lam_x, par.lam_x), two(par.lam_y, par.lam_y),
            two(par.w0x, par.w0x), two(par.eps, par.eps), two(par.beta, -par.beta), two(sa, sb),
            two(w_a, w_b), two(m_a, m_b), two(ua, ub), float(GRID_PER_REV))
        mn_a, mn_b, mx_a, mx_b = mn[:k], mn[k:], mx[:k], mx[k:]
        beta = c(par.beta)
        adm = ((psi_b_pre < 0) & (psi_a_pre > 0) & (mn_a > -beta) & (mx_a < beta)
               & (mn_b > -beta) & (mx_b < beta))
        ja = map_jacobian(par, sa, w_a, m_a, ua)
        jb = map_jacobian(par, sb, w_b, m_b, ub)
        mult = np.linalg.eigvals(jb @ ja)
    mult = np.take_along_axis(mult, np.argsort(-np.abs(mult), axis=-1, kind="stable"), axis=-1)
    stable = adm & np.all(np.abs(mult) < 1, axis=-1)
    # distance to the admissibility boundaries, relative to the motion's own scale
    eps = c(par.eps)
    phi_scale = beta + eps
    margins = [np.where(np.isfinite(x), x, np.inf) for x in (mn_a + beta, beta - mx_a,
                                                           mn_b + beta, beta - mx_b)]
    near_phi = np.min(np.abs(np.stack(margins)), axis=0) < NEAR_BOUNDARY * phi_scale
    v_scale = np.abs(psi_a_pre) + np.abs(psi_b_pre)
    near_v = np.minimum(np.abs(psi_a_pre), np.abs(psi_b_pre)) < NEAR_BOUNDARY * v_scale
    # distance to the existence boundary. A root leaves the set only through a fold, where it
    # merges with a partner: along the pair, the residual is ~ (c/2) (x - x_mid)^2 - t with
    # relative curvature c = |J'| / |F| scale, so a pair d apart is t ~ c d^2 / 8 (relative)
    # from its fold; a root whose nearest partner (same model) is closer than
    # sqrt(8 NEAR_BOUNDARY / c) is flagged. The search is complete, so the partner is known.
    h = 1e-6
    with np.errstate(all="ignore"):
        _, _, _, jac_h, _ = p111_kernel.p111_points(
            c(par.eta), c(par.lam_x), c(par.lam_y), c(par.w0x), c(par.beta), c(par.eps),
            sa, np.clip(ua + h, 0.0, 1.0))
        curv = np.max(np.abs(jac_h - jac) / np.maximum(scale[:, :, None], 1e-300), axis=(1, 2)) / h
    d_pair = np.sqrt(8 * NEAR_BOUNDARY / np.maximum(curv, 1.0))
    th = np.mod(sa + 0.5 * ua, 1.0)
    near_fold = np.zeros(k, bool)
    for off in range(1, p111_kernel.MAX_ROOTS):   # idx is sorted: a model's roots are adjacent
        if off >= k:
            break
        same = idx[off:] == idx[:-off]
        if not same.any():
            break
        dth = np.abs(th[off:] - th[:-off])
        dist = np.maximum(np.minimum(dth, 1.0 - dth), np.abs(ua[off:] - ua[:-off]))
        close = same & (dist < np.minimum(d_pair[off:], d_pair[:-off]))
        near_fold[off:] |= close
        near_fold[:-off] |= close
    near = ~cert | near_fold | near_phi | near_v
    sb_mod = np.mod(sb, 1.0)
    sb_mod = np.where(sb_mod < 1.0, sb_mod, 0.0)
    for j in range(k):
        i = int(idx[j])
        out[i].append({
            "sigma_a": float(sa[j]), "sigma_b": float(sb_mod[j]),
            "impact_velocity": float(abs(psi_a_pre[j])), "impact_velocity_b": float(abs(psi_b_pre[j])),
            "exists": True, "admissible": bool(adm[j]),
            "min_phi": float(min(mn_a[j], mn_b[j], -beta[j])), "max_phi": float(max(mx_a[j], mx_b[j], beta[j])),
            "multipliers": mult[j], "stable": bool(stable[j]),
            "near_boundary": bool(near[j]), "certified": bool(cert[j]),
            "state_a": {"tau": float(sa[j]), "w": float(w_a[j]), "mom": float(m_a[j]),
                        "psi_post": float(-psi_a_pre[j])},
        })
    return out


def p111_orbits(model) -> list[dict]:
    """All P(1,1,1) orbits of one model: :func:`p111_orbits_batch` with that one model (the
    per-design path is the vectorised path), sorted by sigma_A."""
    mod = as_model(model)
    if np.size(mod.delta) != 1 or np.size(mod.epsilon) != 1:
        raise ValueError("p111_orbits takes one model; use p111_orbits_batch for arrays")
    return p111_orbits_batch(mod)[0]
