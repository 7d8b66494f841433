"""The former P(1,1,1) search (grid sign-change starts, Newton, deflation), kept verbatim as a
test reference for the certified search of solver.orbits.p111 (it is not complete: issue 13)."""

from __future__ import annotations

import numpy as np
from scipy import optimize

from solver.model import as_model
from solver.orbits import flight_scan
from solver.orbits.flight import _Par, phi_psi, map_jacobian, flight_extremes
from solver.orbits.p111 import p111_constants, _scalar_cycle

# ------------------------------------------------------------------------------------------
# P(1,1,1): impacts at +beta (sigma_A) and -beta (sigma_B) every revolution, (24)-(30).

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


def p111_orbits_reference(model, n_starts: int = 64) -> list[dict]:
    """All P(1,1,1) orbits found by root finding on (25)-(30), started from the cells of an
    n_starts x n_starts grid of (sigma_A, u_A = sigma_B - sigma_A) where both residuals change
    sign, with admissibility and stability. Scalar model only."""
    mod = as_model(model)
    par = _Par.of(mod)
    scale = float(par.beta + par.eps)
    consts = p111_constants(par)

    def resid(x):
        # compiled _p111_cycle (solver.orbits.flight_scan.p111_cycle; equal to it, tested)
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


