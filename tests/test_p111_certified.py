"""The certified P(1,1,1) search (solver/orbits/p111_kernel.py, solver/orbits/p111.py).

Each step of the derivation is checked against an independent computation: the closed form (*)
of the residuals against the former numpy cycle map (finite-difference fixed point), the interval
enclosures against sampled values and derivatives, the search against the former search and a
brute-force grid with Newton polishing, ulp perturbations of every test design, the vectorised
path against the per-design path, orbits against the impacting simulation, and the corners of
the accepted domain (issue 15 item 4).
"""

from __future__ import annotations

import itertools
import os
import warnings

import mpmath as mp
import numpy as np
import pytest

from solver import orbits
from solver.errors import DomainError
from solver.model import Model
from solver.orbits import flight_scan, p111_kernel as pk
from tests.support.impacting_ivp import simulate_impacts
from tests.support.p111_reference import p111_orbits_reference

TWO_PI = 2 * np.pi


def _random_models(n, rng, lo=-5, hi=-2):
    """Typical pumps (issue 13): delta, beta, epsilon ~ 1e-5..1e-2, kappa 1e3, |eta| < 0.8."""
    return Model(10 ** rng.uniform(lo, hi, n), 1e3, 10 ** rng.uniform(lo, hi, n),
                 10 ** rng.uniform(lo, hi, n), rng.uniform(-0.8, 0.8, n), rng.uniform(-0.8, 0.8, n))


def _one(mod, i):
    return Model(*(float(np.broadcast_to(getattr(mod, f), np.shape(mod.delta))[i])
                   for f in ("delta", "kappa", "beta", "epsilon", "eta", "zeta")))


def _consts(mod):
    par = orbits._Par.of(mod)
    eta, lx, ly, w0x, eps, beta = orbits.p111_constants(par)
    return eta, lx, ly, w0x, beta, eps


def _closed_form(mod, s, u):
    """F(s, u) and G2 from the closed-form coefficients at u (midpoints), theta = s + u / 2."""
    eta, lx, ly, w0x, beta, eps = _consts(mod)
    out = np.empty((16, 2))
    pk.coef_point(eta, lx, ly, w0x, beta, u, out)
    th = s + u / 2
    c, sn = np.cos(TWO_PI * th), np.sin(TWO_PI * th)
    f = [out[k, 0] + eps * (out[2 + k, 0] * c + out[4 + k, 0] * sn) for k in (0, 1)]
    g2 = out[6, 0] + eps * (out[7, 0] * c + out[8, 0] * sn)
    wa = out[10, 0] + 4 * np.pi * eps * (out[12, 0] * sn + out[14, 0] * c)
    ma = out[11, 0] + 4 * np.pi * eps * (out[13, 0] * sn + out[15, 0] * c)
    return np.array(f), g2, (wa, ma), out


def test_residual_is_a_sinusoid_in_sigma_a():
    """(*): the closed-form alpha(u) + eps (P cos + Q sin)(2 pi theta) equals the residuals of
    (25), (26) of the former cycle map (solver.orbits._p111_cycle, which solves the fixed point
    from finite differences of the map) to 1e-9 of their size, and the periodic state X_A too,
    on 20 random models x 50 random (sigma_A, u_A)."""
    rng = np.random.default_rng(1)
    mods = _random_models(20, rng)
    for i in range(20):
        mod = _one(mods, i)
        par = orbits._Par.of(mod)
        s, u = rng.uniform(0, 1, 50), rng.uniform(0.01, 0.99, 50)
        (w_a, m_a, _, _), ref = orbits._p111_cycle(par, s, u)
        for j in range(50):
            f, _, (wa, ma), _ = _closed_form(mod, s[j], u[j])
            scale = np.abs(ref).max() + mod.beta
            np.testing.assert_allclose(f, ref[j], rtol=0, atol=1e-9 * scale)
            assert wa == pytest.approx(w_a[j], rel=1e-9, abs=1e-9 * abs(m_a[j]))
            # the former fixed point divides by det(I - A) ~ delta^2 formed from differences:
            # it is the less accurate of the two (the residuals agree to 1e-9 above)
            assert ma == pytest.approx(m_a[j], rel=1e-7)


def test_search_rows_combine_to_the_residuals():
    """The search's second row G2 = c2 F1 - c1 F2 (formed with every O(eps / delta) term
    cancelled by construction) equals that combination of the residuals computed directly, to
    rounding of the large terms; c1 > 0 for u > 0 (so G2 = F1 = 0 iff F = 0)."""
    rng = np.random.default_rng(2)
    mods = _random_models(10, rng)
    for i in range(10):
        mod = _one(mods, i)
        for s, u in rng.uniform(0.01, 0.99, (20, 2)):
            f, g2, _, out = _closed_form(mod, s, u)
            f_b, g2_b, _, _ = _closed_form(mod, s + 0.3, u)
            f_c, g2_c, _, _ = _closed_form(mod, s + 0.61, u)
            # G2 = c2 F1 - c1 F2 at every theta: (c2, c1) from two values of theta, checked at a third
            c2, c1 = np.linalg.solve([[f[0], -f[1]], [f_b[0], -f_b[1]]], [g2, g2_b])
            assert out[9, 0] > 0
            assert c1 == pytest.approx(out[9, 0], rel=1e-6)
            scale = abs(c2 * f_c[0]) + abs(c1 * f_c[1]) + abs(g2_c)
            assert g2_c == pytest.approx(c2 * f_c[0] - c1 * f_c[1], abs=1e-7 * scale)


def test_determinant_closed_form_is_the_cycle_determinant():
    """det A = eta^2 (1 - e^-lam_X)(1 - e^-lam_Y) + (1 - eta^2)(1 - e^{-lam_X u - lam_Y (1-u)})
    (1 - e^{-lam_Y u - lam_X (1-u)}) > 0 (derived) against det(I - A) of the cycle map's
    finite-difference Jacobian (the former code), at moderate delta where that is accurate."""
    rng = np.random.default_rng(3)
    for _ in range(20):
        d, eta, zeta = 10 ** rng.uniform(-2, -0.5), rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8)
        par = orbits._Par.of(Model(d, 1e3, 1e-3, 1e-3, eta, zeta))
        u = rng.uniform(0.05, 0.95)
        lx, ly = float(par.lam_x), float(par.lam_y)
        closed = eta**2 * (-np.expm1(-lx)) * (-np.expm1(-ly)) + (1 - eta**2) * (
            -np.expm1(-(lx * u + ly * (1 - u)))) * (-np.expm1(-(ly * u + lx * (1 - u))))

        def cycle(w, m):
            _, thd, _, mb = orbits.flight(par, 0.3, w, m, u)
            wb = orbits.impact(par, 0.3 + u, thd)
            _, thd2, _, ma = orbits.flight(par, 0.3 + u, wb, mb, 1 - u)
            return np.array([orbits.impact(par, 1.3, thd2), ma])

        c0 = cycle(0.0, 4 * np.pi)
        a = np.column_stack([cycle(1.0, 4 * np.pi) - c0, cycle(0.0, 4 * np.pi + 1.0) - c0])
        assert closed > 0
        assert closed == pytest.approx(np.linalg.det(np.eye(2) - a), rel=1e-7)


@pytest.mark.parametrize("seed", [4, 5, 6])
def test_enclosures_contain_sampled_values_and_derivatives(seed):
    """The interval jets over [u_lo, u_hi] contain the point values at 40 sampled u inside and
    central-difference derivatives there (the bound the certificate rests on), for random models
    (typical and wide ranges) and interval widths 1e-6..0.3."""
    rng = np.random.default_rng(seed)
    mods = _random_models(8, rng, -6, -1)
    box = np.empty((16, 4))
    pt = np.empty((16, 2))
    for i in range(8):
        mod = _one(mods, i)
        eta, lx, ly, w0x, beta, eps = _consts(mod)
        for _ in range(10):
            w = 10 ** rng.uniform(-6, np.log10(0.3))
            lo = rng.uniform(0, 1 - w)
            pk.coef_jets(eta, lx, ly, w0x, beta, lo, lo + w, box)
            for u in np.linspace(lo, lo + w, 40):
                pk.coef_point(eta, lx, ly, w0x, beta, u, pt)
                assert np.all(box[:, 0] <= pt[:, 0]) and np.all(pt[:, 0] <= box[:, 1])
                assert np.all(box[:, 2] <= pt[:, 1]) and np.all(pt[:, 1] <= box[:, 3])
            h = w * 1e-3
            um = lo + w / 2
            pk.coef_point(eta, lx, ly, w0x, beta, um + h, pt)
            up = pt[:, 0].copy()
            pk.coef_point(eta, lx, ly, w0x, beta, um - h, pt)
            fd = (up - pt[:, 0]) / (2 * h)
            slack = 1e-6 * (np.abs(box[:, 2:]).max(axis=1) + 1e-300)
            assert np.all(box[:, 2] - slack <= fd) and np.all(fd <= box[:, 3] + slack)



@pytest.mark.parametrize("seed", [4, 5])
def test_tightened_enclosures_contain_sampled_values(seed):
    """The search's mean-value tightening (p111_kernel._tighten: f(U) in f(p) + f'(U) (U - p)
    for a point p of U, the mean value theorem) still contains the point values at 40 sampled u,
    for the residual rows and the normalised first row, and is what makes it worth doing: on
    narrow intervals it is several times tighter than the naive enclosure of G2's alpha
    (measured 9-14x; asserted > 2x in the median)."""
    rng = np.random.default_rng(seed)
    mods = _random_models(8, rng, -6, -1)
    box, pt, samp = np.empty((19, 4)), np.empty((19, 4)), np.empty((19, 4))
    gain = []
    for i in range(8):
        mod = _one(mods, i)
        eta, lx, ly, w0x, beta, eps = _consts(mod)
        for _ in range(10):
            w = 10 ** rng.uniform(-6, np.log10(0.3))
            lo = rng.uniform(0, 1 - w)
            p = lo + w * rng.choice([0.0, rng.uniform(), 1.0])
            pk.coef_jets(eta, lx, ly, w0x, beta, lo, lo + w, box)
            naive = box[6, 1] - box[6, 0]
            pk.coef_jets(eta, lx, ly, w0x, beta, p, p, pt)
            pk._tighten(box, pt, p, lo, lo + w, 0, 10)
            norm = pk._normalise_row(box) and pk._normalise_row(pt)
            if norm:
                pk._tighten(box, pt, p, lo, lo + w, 16, 19)
            rows = list(range(10)) + ([16, 18] if norm else [])
            for u in np.linspace(lo, lo + w, 40):
                pk.coef_jets(eta, lx, ly, w0x, beta, u, u, samp)
                if norm:
                    assert pk._normalise_row(samp)
                assert np.all(box[rows, 0] <= samp[rows, 0]) and np.all(samp[rows, 1] <= box[rows, 1])
            if w < 1e-3:
                gain.append(naive / (box[6, 1] - box[6, 0]))
    assert len(gain) > 10 and np.median(gain) > 2.0


def test_fast_orbit_equals_the_constructed_one():
    """The batch builds its Orbits without the dataclass constructor (solver.orbits._orbit_of):
    they equal, field by field, the Orbits the constructor builds from the same values."""
    mod = Model(1e-4, 1e3, 2e-4, 2e-5, 0.2)
    for o in orbits.rattle_orbits(mod):
        built = orbits.Orbit(**{f: getattr(o, f) for f in orbits._ORBIT_FIELDS})
        assert o == built and repr(o) == repr(built)
    assert orbits._ORBIT_FIELDS == tuple(orbits.Orbit.__dataclass_fields__)
    # the batch pauses the cyclic collector while building and restores its state
    import gc
    assert gc.isenabled()
    orbits.rattle_orbits(mod)
    assert gc.isenabled()
    gc.disable()
    try:
        orbits.rattle_orbits(mod)
        assert not gc.isenabled()
    finally:
        gc.enable()

def _brute_force_roots(mod, n=48):
    """Independent brute force: an n x n grid of (theta, u) starts (u also log-spaced towards 0
    and 1), Newton on the former cycle map's residuals (compiled p111_cycle, finite-difference
    Jacobian), kept when converged to 1e-11 of beta + eps. Returns (sigma_A, u_A) rows."""
    par = orbits._Par.of(mod)
    c = orbits.p111_constants(par)
    scale = float(mod.beta + mod.epsilon)
    near = np.logspace(-6, np.log10(0.5 / n), 6)
    ug = np.unique(np.concatenate([near, (np.arange(n) + 0.5) / n, 1 - near]))
    th, uu = np.meshgrid((np.arange(n) + 0.5) / n, ug, indexing="ij")
    x = np.column_stack([np.mod(th.ravel() - uu.ravel() / 2, 1.0), uu.ravel()])

    def res(y):
        return flight_scan.p111_cycle(*c, np.ascontiguousarray(y[:, 0]),
                                      np.ascontiguousarray(y[:, 1]), 1.0)[1] / scale

    with np.errstate(all="ignore"):
        for _ in range(30):
            f = res(x)
            h = 1e-8
            j0 = (res(x + [h, 0.0]) - f) / h
            j1 = (res(x + [0.0, h]) - f) / h
            det = j0[:, 0] * j1[:, 1] - j1[:, 0] * j0[:, 1]
            dx = np.column_stack([(f[:, 0] * j1[:, 1] - j1[:, 0] * f[:, 1]) / det,
                                  (j0[:, 0] * f[:, 1] - f[:, 0] * j0[:, 1]) / det])
            dx = np.where(np.isfinite(dx), dx, 0.0)
            sc = np.minimum(1.0, 0.05 / np.maximum(np.abs(dx).max(axis=1), 1e-300))
            x = x - dx * sc[:, None]
            x[:, 1] = np.clip(x[:, 1], 1e-9, 1 - 1e-9)
        ok = np.all(np.abs(res(x)) < 1e-11, axis=1) & (x[:, 1] > 1e-8) & (x[:, 1] < 1 - 1e-8)
    return np.column_stack([np.mod(x[ok, 0], 1.0), x[ok, 1]])


def _contains(roots, s, u, tol=1e-7):
    if not len(roots):
        return False
    ds = np.abs((roots[:, 0] - s + 0.5) % 1.0 - 0.5)
    return bool(np.any((ds < tol) & (np.abs(roots[:, 1] - u) < tol)))


def _mp_cycle_residual(consts, s, u, dps=40):
    """The residuals of (25), (26) of the cycle map in dps-digit mpmath (independent of the
    closed form (*) and of the compiled cycle): flights from orbits/__init__.py's docstring, the
    periodic (w, M) solved exactly from the affine cycle map's values at three states."""
    with mp.workdps(dps):
        eta, lx, ly, w0x, eps, beta = (mp.mpf(float(x)) for x in consts)
        s, u = mp.mpf(s), mp.mpf(u)

        def flight(w, m, t):
            q = (m - (1 + eta) * w) / 2
            p = w + q
            ex, ey = mp.exp(-lx * t), mp.exp(-ly * t)
            p2, q2 = w0x + (p - w0x) * ex, q * ey
            dth = w0x * t + (p - w0x) * (1 - ex) / lx - q * (1 - ey) / ly
            return p2 - q2, (1 + eta) * p2 + (1 - eta) * q2, dth

        def cycle(w, m):
            w1, m1, d1 = flight(w, m, u)
            w1 = -w1 + 4 * mp.pi * eps * mp.sin(2 * mp.pi * (s + u))
            w2, m2, d2 = flight(w1, m1, 1 - u)
            return -w2 + 4 * mp.pi * eps * mp.sin(2 * mp.pi * s), m2, d1, d2

        m0 = 4 * mp.pi
        c0, cw, cm = cycle(0, m0), cycle(1, m0), cycle(0, m0 + 1)
        a = mp.matrix([[cw[0] - c0[0], cm[0] - c0[0]], [cw[1] - c0[1], cm[1] - c0[1]]])
        x = mp.lu_solve(mp.eye(2) - a, mp.matrix([c0[0] - a[0, 1] * m0, c0[1] - a[1, 1] * m0]))
        _, _, d1, d2 = cycle(x[0], x[1])
        dc = eps * (mp.cos(2 * mp.pi * (s + u)) - mp.cos(2 * mp.pi * s))
        return mp.matrix([2 * beta + d1 + dc, -2 * beta + d2 - dc])


def _mp_newton_step(consts, s, u):
    """Size of one 40-digit Newton step on the cycle-form residuals from (s, u) (the distance to
    the nearest exact root, to second order) and the exact residual's size there."""
    with mp.workdps(40):
        f = _mp_cycle_residual(consts, float(s), float(u))
        h = mp.mpf("1e-22")
        jac = mp.matrix(2, 2)
        for k, (ds, du) in enumerate(((h, 0), (0, h))):
            fk = _mp_cycle_residual(consts, mp.mpf(float(s)) + ds, mp.mpf(float(u)) + du)
            for r in range(2):
                jac[r, k] = (fk[r] - f[r]) / h
        step = mp.lu_solve(jac, f)
        return float(max(abs(step[0]), abs(step[1]))), float(max(abs(f[0]), abs(f[1])))


def _check_roots_are_roots(mods, idx, sa, ua):
    """Every certified root is a root of the independent cycle-form residual. In double precision
    (compiled flight_scan.p111_cycle) first; that form builds its fixed point from differences
    of a cycle map whose diagonal is 1 - O(delta), so det(I - A) ~ delta^2 carries a relative
    error ~ ulp / delta^2 (3.7e-6 of beta + eps at delta = 1.2e-5: the former xfail of the
    10^4-design test, design 136 of seed 8, whose roots are exact to 1e-16). A root it cannot
    confirm to 1e-9 (beta + eps) is checked in 40-digit arithmetic instead: one exact Newton step
    from it must be < 1e-13 rev (the residual itself is no measure there: on the steepest designs
    a root 4e-15 from the exact one leaves 1.2e-9 (beta + eps), design 9240 of seed 8). Returns
    how many roots needed the extended-precision check."""
    n_mp = 0
    for i in np.unique(idx):
        mod = _one(mods, int(i))
        c = orbits.p111_constants(orbits._Par.of(mod))
        scale = float(mod.beta + mod.epsilon)
        sel = idx == i
        r = flight_scan.p111_cycle(*c, sa[sel].copy(), ua[sel].copy(), 1.0)[1]
        bad = np.any(np.abs(r) >= 1e-9 * scale, axis=1)
        for s, u in zip(sa[sel][bad], ua[sel][bad]):
            step, res = _mp_newton_step(c, s, u)
            assert step < 1e-13 and res < 1e-6 * scale, (i, mod, s, u, step, res / scale)
            n_mp += 1
    return n_mp


def _check_against_brute_force(n_designs, seed):
    rng = np.random.default_rng(seed)
    mods = _random_models(n_designs, rng)
    idx, sa, ua, cert, _ = orbits.p111_roots(mods)
    _check_roots_are_roots(mods, idx, sa, ua)
    missed_by_search = missed_by_brute = 0
    for i in range(n_designs):
        mine = np.column_stack([sa[idx == i], ua[idx == i]])
        brute = _brute_force_roots(_one(mods, i))
        for s, u in brute:
            if not _contains(mine, s, u):
                missed_by_search += 1
        for s, u in mine:
            if not _contains(brute, s, u):
                missed_by_brute += 1
    return missed_by_search, missed_by_brute, idx.size


def test_search_finds_every_root_a_dense_brute_force_finds():
    """On 100 random typical designs the certified search finds every root that an independent
    48 x 54 grid of Newton starts on the former residual finds (none missed), and every root it
    certifies is a root of that independent residual. The brute force, having no certificate,
    misses some of the search's roots (about 20 % at this grid: near-coincident pairs at
    u_A ~ 1/2 and roots in thin layers); those are checked as roots instead.
    The 10^4-design version is test_search_against_brute_force_10k (slow)."""
    missed_by_search, missed_by_brute, total = _check_against_brute_force(100, 7)
    assert total > 100
    assert missed_by_search == 0
    assert missed_by_brute < total


def test_certified_roots_are_exact_roots():
    """Every certified root of the first 300 of the 10^4-design test's designs (seed 8: among
    them designs 136 and 251, whose roots the double-precision cycle form misjudged by 5e-6 and
    4e-6 of beta + eps, the former xfail) is a root of the independent cycle form: to 1e-9
    (beta + eps) in double precision, or within 1e-13 rev of an exact root in 40-digit
    arithmetic (_check_roots_are_roots). The 10^4 designs run in the slow test."""
    full = _random_models(10_000, np.random.default_rng(8))
    mods = Model(*(np.broadcast_to(getattr(full, f), (10_000,))[:300]
                   for f in ("delta", "kappa", "beta", "epsilon", "eta", "zeta")))
    assert _one(mods, 136) == _one(full, 136)
    idx, sa, ua, _, _ = orbits.p111_roots(mods)
    assert idx.size > 800
    n_mp = _check_roots_are_roots(mods, idx, sa, ua)
    assert n_mp >= 2   # designs 136 and 251 at least: the extended check ran


@pytest.mark.slow
@pytest.mark.skipif(not os.environ.get("GEAR_RATTLE_SLOW_TESTS"),
                    reason="about an hour on one core; set GEAR_RATTLE_SLOW_TESTS=1 to run it")
def test_search_against_brute_force_10k():
    """test_search_finds_every_root_a_dense_brute_force_finds on 10^4 designs (about an hour on
    one core: the brute force runs 2600 Newton starts per design; the root check alone,
    _check_roots_are_roots on all 10^4, takes about 30 s)."""
    missed_by_search, _, total = _check_against_brute_force(10_000, 8)
    assert missed_by_search == 0 and total > 10_000


def _admissible_set(orbs):
    return sorted((round(o["sigma_a"], 9), round(o["sigma_b"], 9)) for o in orbs if o["admissible"])


def _nudge(mod, k):
    """delta, beta, epsilon moved by k ulps (kappa too: it does not enter the impacting model)."""
    f = lambda x: float(x) + k * np.spacing(float(x))  # noqa: E731
    return Model(f(mod.delta), f(mod.kappa), f(mod.beta), f(mod.epsilon), float(mod.eta), float(mod.zeta))


def test_ulp_perturbation_leaves_the_admissible_set_unchanged():
    """Every test design, nudged by -3..3 ulps in delta, kappa, beta and epsilon, gives the same
    admissible P(1,1,1) orbits (sigma_A, sigma_B to 1e-9), unless an orbit is flagged
    near_boundary in either; 150 random designs plus the regression designs below."""
    rng = np.random.default_rng(9)
    mods = _random_models(150, rng)
    designs = [_one(mods, i) for i in range(150)] + REGRESSION + ETA0
    nudged = [_nudge(m, k) for m in designs for k in (-3, -1, 1, 3)]
    base = orbits.p111_orbits_batch(Model(*(np.array([float(getattr(m, f)) for m in designs])
                                            for f in ("delta", "kappa", "beta", "epsilon", "eta", "zeta"))))
    pert = orbits.p111_orbits_batch(Model(*(np.array([float(getattr(m, f)) for m in nudged])
                                            for f in ("delta", "kappa", "beta", "epsilon", "eta", "zeta"))))
    checked = 0
    for i, orbs in enumerate(base):
        for k in range(4):
            other = pert[4 * i + k]
            if any(o["near_boundary"] for o in orbs + other):
                continue
            a, b = _admissible_set(orbs), _admissible_set(other)
            assert len(a) == len(b), (designs[i], a, b)
            np.testing.assert_allclose(np.array(a).reshape(-1, 2), np.array(b).reshape(-1, 2), atol=1e-9)
            checked += 1
    assert checked > 0.9 * 4 * len(designs)


# Designs where the former search (tests/support/p111_reference.py) misses admissible orbits:
# found by a random search over typical pumps (seed 11 of _random_models, 60 designs).
REGRESSION = [
    Model(1.458828315273353e-05, 1e3, 1.5228604531842097e-05, 2.9156759748482134e-05,
          -0.15118202655549062, 0.6400443958490258),
    Model(1.2651756852377731e-05, 1e3, 0.004084649077431694, 0.002499155364594721,
          0.37995665018502023, 0.6585896039457486),
]
# Symmetric designs (eta = zeta = 0): the symmetric pair (sigma_A near 0 and near 1/2, sigma_B
# half a revolution on) sits where the residuals' eccentric coefficients are singular (u = 1/2).
ETA0 = [Model(1e-3, 1e3, 1e-2, 1e-3), Model(1e-4, 1e3, 1e-3, 2e-4), Model(2e-4, 1e3, 5e-4, 1e-3)]


def test_regression_designs_the_former_search_missed():
    """The certified search finds the admissible orbits the former search missed on the
    REGRESSION designs, and everything it found; each is reproduced by the impacting simulation
    below (test_certified_orbits_reproduced_by_simulation)."""
    for mod in REGRESSION:
        new = orbits.p111_orbits(mod)
        old = p111_orbits_reference(mod)
        key = lambda o: (round(o["sigma_a"], 7), round(o["sigma_b"], 7))  # noqa: E731
        assert {key(o) for o in old} <= {key(o) for o in new}
        assert len(_admissible_set(new)) > len(_admissible_set(old))



def test_example_pump_from_its_design_keeps_its_admissible_orbits():
    """Issue 13's defect was a design converted from SI units (kappa one ulp off 1000) losing
    one of three admissible orbits. The README's example pump, converted by Design.to_model
    (kappa = 1000.0000000000002, epsilon and eta an ulp below 2e-5 and 0.2), and at 10x its
    eccentricity (three admissible orbits, sigma_A = 0.409, 0.5, 0.591), gives the admissible
    set of its decimal model, and so do +-1, +-3 ulp nudges of both."""
    from solver.model import Design
    for e, eps, n_adm in ((1e-6, 2e-5, 2), (1e-5, 2e-4, 3)):
        design = Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, e, 3000.0)
        conv = design.to_model()
        dec = Model(1e-4, 1e3, 2e-4, eps, 0.2)
        assert conv.kappa != 1e3 and conv.eta != 0.2   # the conversion moved bits
        variants = [conv, dec] + [_nudge(m, k) for m in (conv, dec) for k in (-3, -1, 1, 3)]
        found = orbits.p111_orbits_batch(Model(*(np.array([float(getattr(m, f)) for m in variants])
                                                 for f in ("delta", "kappa", "beta", "epsilon", "eta", "zeta"))))
        ref = _admissible_set(found[1])
        assert len(ref) == n_adm and not any(o["near_boundary"] for o in found[1])
        for orbs in found:
            np.testing.assert_allclose(np.array(_admissible_set(orbs)).reshape(-1, 2),
                                       np.array(ref).reshape(-1, 2), atol=1e-9)

def test_symmetric_pairs_survive_ulp_nudges():
    """At eta = 0 the pair sigma_A near 0 and near 1/2 is found at the design and at every
    nudge of 1..4 ulps in delta and kappa (issue 13: the former search lost both at 2e-16)."""
    for mod in ETA0:
        ref = orbits.p111_orbits(mod)
        pair = [o for o in ref if abs(((o["sigma_b"] - o["sigma_a"]) % 1.0) - 0.5) < 1e-3]
        assert len(pair) >= 2
        for k in (1, 2, 4):
            m = Model(mod.delta + k * np.spacing(mod.delta), mod.kappa + k * np.spacing(mod.kappa),
                      mod.beta, mod.epsilon)
            got = orbits.p111_orbits(m)
            for o in pair:
                assert any(abs(g["sigma_a"] - o["sigma_a"]) < 1e-9 and g["admissible"] == o["admissible"]
                           for g in got)


def _hits(mod, o, n):
    st = o["state_a"]
    eta = mod.eta
    p = 0.5 * (st["mom"] + (1 - eta) * st["w"])
    q = 0.5 * (st["mom"] - (1 + eta) * st["w"])
    return simulate_impacts(mod, st["tau"], mod.beta, st["psi_post"], p + q, n, rtol=1e-13)


def test_certified_orbits_reproduced_by_simulation():
    """Every admissible certified orbit of the regression and symmetric designs is reproduced by
    the independent solve_ivp impacting simulation: the first impact (at -beta, at sigma_B) to
    1e-8 always, and every impact of up to 3 periods to 1e-7 while the integrator noise (1e-12) times
    |multiplier|^n stays below 1e-9."""
    count = 0
    for mod in REGRESSION + ETA0:
        for o in orbits.p111_orbits(mod):
            if not o["admissible"]:
                continue
            lead = max(abs(o["multipliers"][0]), 1.0 + 1e-12)
            periods = int(min(3, max(0, np.log(1e3) / np.log(lead))))
            hits = _hits(mod, o, max(1, 2 * periods))
            assert hits[0][1] == -1
            assert abs((hits[0][0] - o["sigma_b"] + 0.5) % 1.0 - 0.5) < 1e-8
            assert [f for _, f, _ in hits] == ([-1, 1] * periods or [-1])
            for t, face, _ in hits:
                ref = o["sigma_a"] if face == 1 else o["sigma_b"]
                assert abs((t - ref + 0.5) % 1.0 - 0.5) < 1e-7
            count += 1
    assert count >= 4


def test_vectorised_rattle_equals_per_design():
    """rattle_orbits_batch over 60 designs equals rattle_orbits design by design, exactly (the
    per-design path is the batch path with one design; every kernel runs per design)."""
    rng = np.random.default_rng(12)
    mods = _random_models(60, rng)
    batch = orbits.rattle_orbits_batch(mods, m_max=4)
    for i in range(0, 60, 3):
        one = orbits.rattle_orbits(_one(mods, i), m_max=4)
        assert one == batch[i]


CORNERS = list(itertools.product([1e-12, 1e6], [1e-12, 1e15], [1e-12, 1.0], [0.0, 1e-12, 1.0],
                                 [-0.9999, 0.0, 0.9999], [-0.9999, 0.0, 0.9999]))


def test_domain_corners_compute_or_raise_domain_error():
    """Issue 15 item 4: every corner of the accepted model domain (README table: delta 1e-12..1e6,
    kappa 1e-12..1e15, beta 1e-12..1, epsilon 0..1, eta, zeta in (-1, 1)) at m_max = 20 either
    computes (finite sigma values, booleans) or raises DomainError naming the rule; never
    another exception (the former search raised ZeroDivisionError)."""
    raised = 0
    for d, k, b, e, et, ze in CORNERS:
        m = Model(d, k, b, e, et, ze)
        try:
            with warnings.catch_warnings(), np.errstate(all="ignore"):
                warnings.simplefilter("ignore")
                orbs = orbits.rattle_orbits(m, m_max=20)
        except DomainError as exc:
            assert "P(1,1,1) search" in exc.rule
            raised += 1
            continue
        for o in orbs:
            if o.type == "P(1,1,1)":
                assert 0 <= o.sigma_a < 1 and 0 <= o.sigma_b < 1
                assert isinstance(o.admissible, bool) and isinstance(o.near_boundary, bool)
    assert raised < len(CORNERS) // 4


def test_zero_division_case_from_issue_15():
    """{"delta": 1e-12, "kappa": 1e-12, "beta": 1e-12, "epsilon": 0, "zeta": -0.9999} computes."""
    with np.errstate(all="ignore"):
        orbs = orbits.rattle_orbits(Model(1e-12, 1e-12, 1e-12, 0.0, 0.0, -0.9999), m_max=20)
    assert sum(o.type == "P(m,1,0)" for o in orbs) == 40
