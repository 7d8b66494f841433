"""Compiled (numba) event loop of the finite-stiffness model: the hot loop of
:func:`solver.simulate.finite.integrate_finite`.

The mathematics is exactly that of :mod:`solver.simulate.system` and of the plain-Python
reference :func:`solver.simulate.finite.integrate_finite_python` (kept as a test reference,
``tests/test_simulate.py::test_compiled_finite_matches_python_reference``):

- a contact segment on side r from (t0, y0) is y(t0 + s) = y_p(t0 + s) + Re{V (q e^{lam s})},
  q = V^-1 (y0 - y_p(t0)), y_p the constant + harmonic particular solution of
  :class:`~solver.simulate.system.ContactRegime` (its modal form of the shaft equations (2), (3),
  (6));
- a freeplay segment is the analytic free solution of :class:`~solver.simulate.system.FreeSegment`
  (B = 0 in (1));
- each contact change is the first zero of an exit function g = sg Phi + of, scanned at a step
  bounded by the fastest local motion, with the grazing guard (an interior maximum of g near 0 is
  located by Newton on g' and tested), then polished by bracketed Newton to ROOT_TOL.

Segments are packed into small arrays so that one compiled signature serves every case:
``kind`` 1 (contact) or 0 (free); ``sf`` float64[12] and ``sc`` complex128[12] hold

- contact: sf = (t0, c0, wn, rip), sc = (lam[3], a0[3], la0[3], hw, hn), with
  a0_j = V[0, j] q_j, la0_j = lam_j a0_j, hw, hn = Phi rows of the harmonic particular solutions;
- free: sf = (t0, base, wn, rip, uinf, cu, v0, a, b, eps), sc[0] = U.

The loop runs in chunks (a cap on recorded changes and on scan steps per call), and is resumable
exactly: the state between calls is the current segment's start (t, Phi, u, v, regime) and the
scan position, so the caller can check its wall clock between chunks.
"""

from __future__ import annotations

import cmath
import math

import numba
import numpy as np

TWO_PI = 2.0 * math.pi
OMEGA = TWO_PI

#: status codes of :func:`finite_chunk`
DONE, FULL, BUDGET, SILENT = 0, 1, 2, 3


@numba.njit(cache=True)
def _frac(t):
    """t mod 1 in [0, 1) (as Python's t % 1.0)."""
    return t - math.floor(t)


@numba.njit(cache=True)
def phi_pair(kind, sf, sc, s):
    """(Phi, Phi') at t0 + s (FreeSegment.phi_pair / ContactSegment.phi_pair)."""
    tf = _frac(sf[0] + s)
    wn = sf[2]
    rip = sf[3] != 0.0
    if kind == 1:
        ew = cmath.exp(1j * OMEGA * tf)
        hw = sc[9]
        p = hw * ew
        d = 1j * OMEGA * hw * ew
        if rip:
            en = cmath.exp(1j * wn * tf)
            p += sc[10] * en
            d += 1j * wn * sc[10] * en
        for j in range(3):
            e = cmath.exp(sc[j] * s)
            p += sc[3 + j] * e
            d += sc[6 + j] * e
        return sf[1] + p.real, d.real
    base, uinf, cu, v0, a, b, eps = sf[1], sf[4], sf[5], sf[6], sf[7], sf[8], sf[9]
    ph = TWO_PI * tf
    pa = -math.expm1(-a * s) / a if a > 0 else s
    pb = -math.expm1(-b * s) / b if b > 0 else s
    p = base + uinf * s + eps * math.cos(ph) + cu * pa - v0 * pb
    d = uinf + cu * (1.0 - a * pa) - v0 * (1.0 - b * pb) - TWO_PI * eps * math.sin(ph)
    if rip:
        en = cmath.exp(1j * wn * tf)
        p += (sc[0] * en / (1j * wn)).real
        d += (sc[0] * en).real
    return p, d


@numba.njit(cache=True)
def phi_scalar(kind, sf, sc, s, order):
    """Phi^(order)(t0 + s), order 0, 1, 2 (the segments' phi_scalar)."""
    tf = _frac(sf[0] + s)
    wn = sf[2]
    en = cmath.exp(1j * wn * tf)
    if kind == 1:
        ew = cmath.exp(1j * OMEGA * tf)
        acc = 0j
        for j in range(3):
            lam = sc[j]
            lo = 1.0 + 0j if order == 0 else (lam if order == 1 else lam * lam)
            acc += sc[3 + j] * lo * cmath.exp(lam * s)
        iw = 1j * OMEGA
        iwn = 1j * wn
        fw = 1.0 + 0j if order == 0 else (iw if order == 1 else iw * iw)
        fn = 1.0 + 0j if order == 0 else (iwn if order == 1 else iwn * iwn)
        acc += sc[9] * ew * fw + sc[10] * en * fn
        return acc.real + (sf[1] if order == 0 else 0.0)
    base, uinf, cu, v0, a, b, eps = sf[1], sf[4], sf[5], sf[6], sf[7], sf[8], sf[9]
    U = sc[0]
    ph = TWO_PI * tf
    ea, eb = math.exp(-a * s), math.exp(-b * s)
    if order == 0:
        pa = -math.expm1(-a * s) / a if a > 0 else s
        pb = -math.expm1(-b * s) / b if b > 0 else s
        return (base + uinf * s + (U * en / (1j * wn)).real
                + eps * math.cos(ph) + cu * pa - v0 * pb)
    if order == 1:
        return uinf + (U * en).real + cu * ea - v0 * eb - TWO_PI * eps * math.sin(ph)
    return ((1j * wn * U * en).real - a * cu * ea + b * v0 * eb
            - TWO_PI * TWO_PI * eps * math.cos(ph))


@numba.njit(cache=True)
def _fdf(kind, sf, sc, sg, of, peak, x):
    """(f, f') of the root finder: the exit function g = sg Phi + of (peak = False), or -g'
    (peak = True, whose zero is the interior maximum of g)."""
    if peak:
        return -sg * phi_scalar(kind, sf, sc, x, 1), -sg * phi_scalar(kind, sf, sc, x, 2)
    p, d = phi_pair(kind, sf, sc, x)
    return sg * p + of, sg * d


@numba.njit(cache=True)
def newton_bracket(kind, sf, sc, sg, of, peak, a, b, fa, fb, tol):
    """simulate_finite.newton_bracket: Newton kept inside a shrinking bracket [a, b] with
    f(a) <= 0 <= f(b), bisection whenever a step leaves it; stops at |step| or b - a < tol."""
    x = a - fa * (b - a) / (fb - fa) if fb != fa else 0.5 * (a + b)
    if not a < x < b:
        x = 0.5 * (a + b)
    for _ in range(200):
        fx, d = _fdf(kind, sf, sc, sg, of, peak, x)
        if fx > 0.0:
            b = x
        elif fx < 0.0:
            a = x
        else:
            return x
        xn = x - fx / d if d != 0.0 else 0.5 * (a + b)
        if not a < xn < b:
            xn = 0.5 * (a + b)
        if abs(xn - x) < tol or b - a < tol:
            return xn
        x = xn
    return x


@numba.njit(cache=True)
def _polish(kind, sf, sc, sg, of, a, b, ga, gb, tol):
    """simulate_finite._polish: Newton-polished crossing of g in [a, b]."""
    if a == 0.0:
        # g(0) = 0 up to rounding: keep the root finder off that trivial root
        a1 = 1e-6 * b
        g1 = _fdf(kind, sf, sc, sg, of, False, a1)[0]
        if g1 < 0.0:
            a, ga = a1, g1
        else:
            b, gb = a1, g1
            a = 0.0
    return newton_bracket(kind, sf, sc, sg, of, False, a, b, ga, gb, tol)


@numba.njit(cache=True)
def _setup(regime, t0, y, LAM, VV, VI, YC, YW, YN, fpar, sf, sc, q):
    """Pack the segment of ``regime`` starting at (t0, y = (Phi, u, v)) into (sf, sc, q)."""
    wn, rip = fpar[4], fpar[5]
    tf = _frac(t0)
    sf[0], sf[2], sf[3] = t0, wn, rip
    if regime != 0:
        k = 0 if regime == 1 else 1
        ew = cmath.exp(1j * OMEGA * tf)
        en = cmath.exp(1j * wn * tf) if rip != 0.0 else 0j
        z0 = y[0] - (YC[k, 0] + (YW[k, 0] * ew).real + (YN[k, 0] * en).real)
        z1 = y[1] - (YC[k, 1] + (YW[k, 1] * ew).real + (YN[k, 1] * en).real)
        z2 = y[2] - (YC[k, 2] + (YW[k, 2] * ew).real + (YN[k, 2] * en).real)
        for j in range(3):
            q[j] = VI[k, j, 0] * z0 + VI[k, j, 1] * z1 + VI[k, j, 2] * z2
            sc[j] = LAM[k, j]
            sc[3 + j] = VV[k, 0, j] * q[j]
            sc[6 + j] = LAM[k, j] * sc[3 + j]
        sc[9], sc[10] = YW[k, 0], YN[k, 0]
        sf[1] = YC[k, 0]
        return
    a, b, uinf, eps = fpar[0], fpar[1], fpar[2], fpar[3]
    U = complex(fpar[7], fpar[8])
    e0 = cmath.exp(1j * wn * tf)
    sc[0] = U
    sf[4], sf[6], sf[7], sf[8], sf[9] = uinf, y[2], a, b, eps
    sf[5] = y[1] - uinf - (U * e0).real
    sf[1] = y[0] - (U * e0 / (1j * wn)).real - eps * math.cos(TWO_PI * tf)


@numba.njit(cache=True)
def _state(regime, sf, sc, q, VV, YC, YW, YN, s, out, row):
    """(Phi, u, v) at t0 + s into out[row] (ContactSegment.state_py / FreeSegment.state_py)."""
    if regime != 0:
        k = 0 if regime == 1 else 1
        tf = _frac(sf[0] + s)
        ew = cmath.exp(1j * OMEGA * tf)
        en = cmath.exp(1j * sf[2] * tf) if sf[3] != 0.0 else 0j
        e0, e1, e2 = q[0] * cmath.exp(sc[0] * s), q[1] * cmath.exp(sc[1] * s), q[2] * cmath.exp(sc[2] * s)
        for r in range(3):
            yp = YC[k, r] + (YW[k, r] * ew).real + (YN[k, r] * en).real
            out[row, r] = yp + (VV[k, r, 0] * e0 + VV[k, r, 1] * e1 + VV[k, r, 2] * e2).real
        return
    uinf, cu, v0, a, b = sf[4], sf[5], sf[6], sf[7], sf[8]
    u = uinf + cu * math.exp(-a * s)
    if sf[3] != 0.0:
        u += (sc[0] * cmath.exp(1j * sf[2] * _frac(sf[0] + s))).real
    out[row, 0] = phi_scalar(0, sf, sc, s, 0)
    out[row, 1] = u
    out[row, 2] = v0 * math.exp(-b * s)


@numba.njit(cache=True)
def silent_margin(YC, YW, YN, beta):
    """Lower bound of min Phi_p - beta over all times, Phi_p the X-drives-Y particular
    solution (constant + harmonics): c0 - |hw| - |hn| - beta, less a rounding allowance.

    The allowance (derived: rounding of the solves that give YC, YW, YN, relative ~1e-15 of
    their Phi terms, and of the modal projection q = V^-1 (y - y_p), absolute ~1e-16 of the
    shaft speeds u, v) is taken 1000x larger, 1e-12 of the Phi terms plus 1e-14 of the speeds,
    so that a positive margin minus the transient bound proves Phi > beta for ever (see
    :func:`finite_chunk`, "Silent for ever")."""
    c0, hw, hn = YC[0, 0], abs(YW[0, 0]), abs(YN[0, 0])
    allowance = 1e-12 * (abs(c0) + hw + hn + beta) + 1e-14 * (abs(YC[0, 1]) + abs(YC[0, 2]))
    return c0 - hw - hn - beta - allowance


@numba.njit(cache=True, nogil=True)
def finite_chunk(LAM, VV, VI, YC, YW, YN, fpar, st, ist, t_end, probes, pstate, preg,
                 out_t, out_reg, out_y, max_steps, tol, stop_silent):
    """Advance the finite-stiffness run from its saved state, in place, for one chunk.

    Parameters
    ----------
    LAM, VV, VI : modal data (eigenvalues, V, V^-1) of the contact regimes, index 0 for side +1,
        1 for side -1 (complex, shapes (2, 3), (2, 3, 3), (2, 3, 3))
    YC, YW, YN : constant, eccentric and ripple particular solutions of each side ((2, 3))
    fpar : float64[12] = (a, b, uinf, eps, wn, rip, beta, Re U, Im U, h_plus, h_free, h_minus)
    st : float64[5] = (t, Phi, u, v, s_resume): start of the current segment and scan position
    ist : int64[3] = (regime, next probe, changes recorded in out_*): updated in place
    t_end : end of the run; probes : sorted probe times; pstate (n, 3), preg (n,) : their states
    out_t, out_reg, out_y : buffers of contact changes (time, regime entered, (Phi, u, v))
    max_steps : scan steps allowed in this call; tol : root tolerance
    stop_silent : stop (status SILENT) once an X-drives-Y contact provably never ends (below)

    Returns DONE (t_end reached; st holds the final state), FULL (out_* full), BUDGET, or SILENT.

    Silent for ever (derived here): in X-drives-Y contact Phi(t0 + s) = Phi_p(t0 + s)
    + Re sum_j a0_j e^{lam_j s} with Phi_p >= c0 - |hw| - |hn| (the constant and the two
    harmonics of the particular solution) and |Re sum| <= sum_j |a0_j| e^{Re(lam_j) s}, which
    never grows (Re lam_j <= 0 for delta >= 0). So once c0 - |hw| - |hn| - beta (less a rounding
    allowance, :func:`silent_margin`) exceeds that sum, Phi > beta for all later times: the teeth
    never separate, and the state converges to the exact steady state of plc.py at the contact
    rate max Re lam_j < 0. (c0 - |hw| - |hn| > beta is the existence of the silent state,
    epsilon < epsilon_crit.) This is the only way the finite model is classified PLC.
    """
    beta = fpar[6]
    sf = np.zeros(12)
    sc = np.zeros(12, np.complex128)
    q = np.zeros(3, np.complex128)
    y = np.empty((1, 3))
    sgs = np.zeros(2)
    ofs = np.zeros(2)
    labs = np.zeros(2, np.int64)
    lo_g = np.zeros(2)
    lo_d = np.zeros(2)
    hi_g = np.zeros(2)
    hi_d = np.zeros(2)
    steps = 0
    n_out = ist[2]
    cap = out_t.shape[0]
    nprobe = probes.shape[0]
    plc_margin = silent_margin(YC, YW, YN, beta)
    while True:
        regime = ist[0]
        t = st[0]
        y[0, 0], y[0, 1], y[0, 2] = st[1], st[2], st[3]
        _setup(regime, t, y[0], LAM, VV, VI, YC, YW, YN, fpar, sf, sc, q)
        kind = 1 if regime != 0 else 0
        if regime == 1:
            nex, h = 1, fpar[9]
            sgs[0], ofs[0], labs[0] = -1.0, beta, 0
        elif regime == -1:
            nex, h = 1, fpar[11]
            sgs[0], ofs[0], labs[0] = 1.0, beta, 0
        else:
            nex, h = 2, fpar[10]
            sgs[0], ofs[0], labs[0] = 1.0, -beta, 1
            sgs[1], ofs[1], labs[1] = -1.0, -beta, -1
        s_max = t_end - t
        # ---- find_exit: scan at step h with the grazing guard, then polish
        s_lo = st[4]
        p, d = phi_pair(kind, sf, sc, s_lo)
        for k in range(nex):
            lo_g[k] = min(sgs[k] * p + ofs[k], 0.0)
            lo_d[k] = sgs[k] * d
        best_s = np.inf
        best_lab = 0
        found = False
        while s_lo < s_max:
            if steps >= max_steps:
                st[4] = s_lo
                ist[2] = n_out
                return BUDGET
            if stop_silent and regime == 1 and steps % 64 == 0 and plc_margin > 0:
                rem = 0.0
                for j in range(3):
                    rem += abs(sc[3 + j]) * math.exp(sc[j].real * s_lo)
                if plc_margin > rem:
                    st[4] = s_lo
                    ist[2] = n_out
                    return SILENT
            steps += 1
            s_hi = min(s_lo + h, s_max)
            p, d = phi_pair(kind, sf, sc, s_hi)
            for k in range(nex):
                sg, of = sgs[k], ofs[k]
                g0, d0 = lo_g[k], lo_d[k]
                g1, d1 = sg * p + of, sg * d
                hi_g[k], hi_d[k] = g1, d1
                has = False
                ba = bb = ga = gb = 0.0
                if d0 > 0.0 > d1 and g0 + 0.5 * d0 * d0 * (s_hi - s_lo) / (d0 - d1) > -(d0 - d1) * (s_hi - s_lo):
                    # an interior maximum of g near 0: locate it, test it (grazing guard)
                    s_pk = newton_bracket(kind, sf, sc, sg, of, True, s_lo, s_hi, -d0, -d1, tol)
                    g_pk = sg * phi_scalar(kind, sf, sc, s_pk, 0) + of
                    if g_pk >= 0.0:
                        has, ba, bb, ga, gb = True, s_lo, s_pk, g0, g_pk
                if not has and g1 > 0.0:
                    has, ba, bb, ga, gb = True, s_lo, s_hi, g0, g1
                if has:
                    root = _polish(kind, sf, sc, sg, of, ba, bb, ga, gb, tol)
                    if not found or root < best_s:
                        best_s, best_lab, found = root, labs[k], True
            if found:
                break
            for k in range(nex):
                lo_g[k], lo_d[k] = hi_g[k], hi_d[k]
            s_lo = s_hi
        s_exit = best_s if found else s_max
        # ---- probes inside this segment
        pi = ist[1]
        while pi < nprobe and probes[pi] <= t + s_exit:
            _state(regime, sf, sc, q, VV, YC, YW, YN, probes[pi] - t, pstate, pi)
            preg[pi] = regime
            pi += 1
        ist[1] = pi
        _state(regime, sf, sc, q, VV, YC, YW, YN, s_exit, y, 0)
        t = t + s_exit
        st[0], st[1], st[2], st[3], st[4] = t, y[0, 0], y[0, 1], y[0, 2], 0.0
        if not found:
            ist[2] = n_out
            return DONE
        # on the boundary by construction
        st[1] = beta if (regime == 1 or best_lab == 1) else -beta
        ist[0] = best_lab
        out_t[n_out] = t
        out_reg[n_out] = best_lab
        out_y[n_out, 0], out_y[n_out, 1], out_y[n_out, 2] = st[1], st[2], st[3]
        n_out += 1
        if n_out >= cap:
            ist[2] = n_out
            return FULL
