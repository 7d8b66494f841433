"""Compiled (numba) per-start event loop of the impacting model: the hot loop of
:func:`solver.simulate.impact.integrate_impact`.

The mathematics is exactly that of :mod:`solver.simulate.impact` (whose numpy lockstep loop,
:func:`solver.simulate.impact.integrate_impact_numpy`, is kept as the test reference,
``tests/test_simulate.py::test_compiled_impact_matches_numpy_reference``): analytic flight and
stuck solutions (:class:`~solver.simulate.impact._Coefs`), the safe-step iteration that cannot
step over a crossing (Taylor bound g + g' x + M x^2 / 2 with M >= |g''|), impacts with
restitution conserving angular momentum ((16), (28), (29)), sticking, chatter, the Zeno guard and
the early retirement of settled starts. Each start is independent, so here every start runs its
own sequential loop (the numpy version advanced all starts in lockstep); the sequence of steps
and events of a start is the same.

Per-start state lives in two matrices (columns below) so that a call can stop after ``budget``
iterations per start and the next call resumes exactly: the caller checks its wall clock between
calls. One compiled signature per entry point (:func:`advance` serial, :func:`advance_parallel`
with ``prange`` over the starts).
"""

from __future__ import annotations

import cmath
import math

import numba
import numpy as np

TWO_PI = 2.0 * math.pi
OMEGA = TWO_PI

# columns of the float state F
T_ORG, PHI, U, V, BASE, CU, CZ, S, END, VMAX, VSUMSQ, DISS, FTIME, STUCK_SINCE = range(14)
NF = 14
# columns of the integer state I
MODE, MODE_SEP, FRESH, ACTIVE, CHATTER, NIMP, NPLUS, NMINUS, REV_INDEX, REV_COUNT, EV_REV, \
    EV_COUNT, SETTLED = range(13)
NI = 13
# entries of the real parameters P
(P_A, P_B, P_WN, P_EPS, P_BETA, P_UINF, P_RIPPLE, P_DELTA, P_ZINF, P_FZ, P_F0, P_FAMP, P_ETA,
 P_R, P_VSTICK, P_TEND, P_TSTAT, P_ROOT_TOL, P_STEP_MAX, P_CHATTER_CAP, P_SETTLE_TOL,
 P_M_MAX) = range(22)
NP = 22
# entries of the complex parameters C
C_U, C_ZH, C_ZR, C_FW1, C_FN1, C_W = range(6)
NC = 6

FLIGHT = 0

_opts = dict(cache=True, error_model="numpy")


@numba.njit(**_opts)
def _frac(t):
    """t mod 1 in [0, 1) (as np.mod(t, 1.0))."""
    return t - math.floor(t)


@numba.njit(**_opts)
def flight_init(P, C, t0, phi0, u0, v0):
    """_Coefs.flight_init: (base, cu) of the free solution from (t0, Phi0, u0, v0)."""
    tf = _frac(t0)
    e0 = cmath.exp(1j * P[P_WN] * tf)
    cu = u0 - P[P_UINF] - (C[C_U] * e0).real
    base = phi0 - (C[C_U] * e0 / (1j * P[P_WN])).real - P[P_EPS] * math.cos(TWO_PI * tf)
    return base, cu


@numba.njit(**_opts)
def flight(P, C, t0, base, cu, v0, s):
    """_Coefs.flight: Phi, Phi', u, v of a flight at local time s."""
    a, b, eps = P[P_A], P[P_B], P[P_EPS]
    tf = _frac(t0 + s)
    ph = TWO_PI * tf
    pa = -math.expm1(-a * s) / a if a > 0 else s
    pb = -math.expm1(-b * s) / b if b > 0 else s
    ea, eb = 1.0 - a * pa, 1.0 - b * pb
    p = base + P[P_UINF] * s + eps * math.cos(ph) + cu * pa - v0 * pb
    u = P[P_UINF] + cu * ea
    if P[P_RIPPLE] != 0.0:
        en = cmath.exp(1j * P[P_WN] * tf)
        p += (C[C_U] * en / (1j * P[P_WN])).real
        u += (C[C_U] * en).real
    v = v0 * eb
    d = u - v - TWO_PI * eps * math.sin(ph)
    return p, d, u, v


@numba.njit(**_opts)
def flight_curvature_bound(P, C, cu, v0, s):
    """_Coefs.flight_curvature_bound: M >= |Phi''| on [s, s + STEP_MAX]."""
    a, b = P[P_A], P[P_B]
    ea, eb = math.exp(-a * s), math.exp(-b * s)
    dec = abs(-a * cu * ea + b * v0 * eb)
    lip = (a * a * abs(cu) * ea + b * b * abs(v0) * eb) * P[P_STEP_MAX]
    return dec + lip + TWO_PI * TWO_PI * P[P_EPS] + P[P_WN] * abs(C[C_U]) + 1e-300


@numba.njit(**_opts)
def flight_third(P, C, t0, cu, v0, s):
    """_Coefs.flight_third: Phi''' at s and M4 bounding the fourth derivative."""
    a, b, eps, wn = P[P_A], P[P_B], P[P_EPS], P[P_WN]
    tf = _frac(t0 + s)
    ph = TWO_PI * tf
    ea, eb = math.exp(-a * s), math.exp(-b * s)
    d3 = a * a * cu * ea - b * b * v0 * eb + TWO_PI ** 3 * eps * math.sin(ph)
    if P[P_RIPPLE] != 0.0:
        d3 += (-wn * wn * C[C_U] * cmath.exp(1j * wn * tf)).real
    m4 = a ** 3 * abs(cu) + b ** 3 * abs(v0) + TWO_PI ** 4 * eps + wn ** 3 * abs(C[C_U]) + 1e-300
    return d3, m4


@numba.njit(**_opts)
def stuck_init(P, C, t0, z0):
    """_Coefs.stuck_init: constant cz of the stuck solution from (t0, Z0)."""
    tf = _frac(t0)
    e, en = cmath.exp(1j * OMEGA * tf), cmath.exp(1j * P[P_WN] * tf)
    return z0 - P[P_ZINF] - (C[C_ZH] * e).real - (C[C_ZR] * en).real


@numba.njit(**_opts)
def stuck(P, C, t0, cz, s):
    """_Coefs.stuck: contact force F, F' and Z of a stuck phase at local time s."""
    tf = _frac(t0 + s)
    wn, d = P[P_WN], P[P_DELTA]
    e, en = cmath.exp(1j * OMEGA * tf), cmath.exp(1j * wn * tf)
    ed = math.exp(-d * s)
    z = P[P_ZINF] + (C[C_ZH] * e).real + (C[C_ZR] * en).real + cz * ed
    f = P[P_F0] + (C[C_FW1] * e).real + (C[C_FN1] * en).real + P[P_FZ] * cz * ed
    df = ((1j * OMEGA * C[C_FW1] * e).real + (1j * wn * C[C_FN1] * en).real
          - d * P[P_FZ] * cz * ed)
    return f, df, z


@numba.njit(**_opts)
def stuck_curvature_bound(P, C, cz, s):
    """_Coefs.stuck_curvature_bound: M >= |F''| for all later times of a stuck phase."""
    d = P[P_DELTA]
    return (OMEGA * OMEGA * abs(C[C_FW1]) + P[P_WN] ** 2 * abs(C[C_FN1])
            + d * d * abs(P[P_FZ] * cz) * math.exp(-d * s) + 1e-300)


@numba.njit(**_opts)
def safe_step(g, d, m):
    """simulate_impact._safe_step: largest x >= 0 with g + d x + m x^2 / 2 <= 0."""
    g = min(g, 0.0)
    sq = math.sqrt(d * d - 2.0 * m * g)
    x = (sq - d) / m if d < 0 else -2.0 * g / (d + sq)
    return np.inf if math.isnan(x) else x


@numba.njit(**_opts)
def _settle(i, F, I, ring_t, ring_face, ring_v, tol, m_max):
    """simulate_impact._retire_settled for start i: retire it if its last 3 N impacts each recur
    m revolutions after the one N before (times to tol, same face, speeds to tol relative),
    N the impacts in the m revolutions up to the last one, for the smallest m <= m_max."""
    k = I[i, NIMP]
    ring = ring_t.shape[1]
    if k < 8:
        return
    last = ring_t[i, (k - 1) % ring]
    for m in range(1, m_max + 1):
        nper = 0
        for j in range(ring):
            if ring_t[i, j] > last - m + 10 * tol:
                nper += 1
        if nper < 1 or 4 * nper > min(k, ring):
            continue
        good = True
        for j in range(1, 3 * nper + 1):
            a = (k - j) % ring
            b = (k - j - nper) % ring
            va, vb = ring_v[i, a], ring_v[i, b]
            if not (abs(ring_t[i, a] - ring_t[i, b] - m) < tol and ring_face[i, a] == ring_face[i, b]
                    and abs(va - vb) < tol * max(va, 1e-300)):
                good = False
                break
        if good:
            I[i, SETTLED] = m
            I[i, ACTIVE] = 0
            F[i, END] = F[i, T_ORG]
            return


@numba.njit(**_opts)
def _flight_time_add(F, i, s_end, t_stat, t_end):
    lo = max(F[i, T_ORG], t_stat)
    hi = min(F[i, T_ORG] + s_end, t_end)
    F[i, FTIME] += max(hi - lo, 0.0)


@numba.njit(**_opts)
def advance_one(i, P, C, F, I, ring_t, ring_face, ring_v, budget, ev_buf, ev_n):
    """Advance start i by up to ``budget`` iterations (one safe step or one event each).

    Records (t, mode, Phi, u, v) after each event in ev_buf when ev_buf has rows (a single
    start), stopping early when it is full. Returns the iterations done.
    """
    beta, eta, r = P[P_BETA], P[P_ETA], P[P_R]
    t_end, t_stat, root_tol, step_max = P[P_TEND], P[P_TSTAT], P[P_ROOT_TOL], P[P_STEP_MAX]
    chatter_cap = int(P[P_CHATTER_CAP])
    settle_tol = P[P_SETTLE_TOL]
    m_max = int(P[P_M_MAX])
    ring = ring_t.shape[1]
    record = ev_buf.shape[0] > 0
    it = 0
    while I[i, ACTIVE] != 0 and it < budget:
        if record and ev_n[0] >= ev_buf.shape[0]:
            break
        it += 1
        t0 = F[i, T_ORG]
        s = F[i, S]
        s_max = t_end - t0
        mode = I[i, MODE]
        if mode == FLIGHT:
            p, d, _, _ = flight(P, C, t0, F[i, BASE], F[i, CU], F[i, V], s)
            mb = flight_curvature_bound(P, C, F[i, CU], F[i, V], s)
            step1 = safe_step(p - beta, d, mb)
            step2 = safe_step(-beta - p, -d, mb)
        else:
            f, df, _ = stuck(P, C, t0, F[i, CZ], s)
            mb = stuck_curvature_bound(P, C, F[i, CZ], s)
            step1 = safe_step(-mode * f, -mode * df, mb)
            step2 = np.inf
        step = min(min(step1, step2), step_max)
        if I[i, FRESH] != 0 and mode == FLIGHT:
            # a flight that has just left a stuck phase starts with g = g' = g'' = 0: its first
            # step comes from g <= g3 x^3/6 + M4 x^4/24 instead
            d3, m4 = flight_third(P, C, t0, F[i, CU], F[i, V], s)
            g3 = I[i, MODE_SEP] * d3
            step = min(-2.0 * g3 / m4 if g3 < 0 else 0.0, step_max)
            I[i, FRESH] = 0
        if not step < root_tol:
            s_new = s + step
            if s_new >= s_max:
                if mode == FLIGHT:
                    _flight_time_add(F, i, s_max, t_stat, t_end)
                F[i, S] = s_max
                I[i, ACTIVE] = 0
                break
            F[i, S] = s_new
            if mode != FLIGHT:
                # a stuck start whose force keeps its sign forever can stop
                margin = mode * P[P_F0] - P[P_FAMP]
                trans = abs(P[P_FZ] * F[i, CZ]) * math.exp(-P[P_DELTA] * s_new)
                if margin > 0 and trans < 0.5 * margin:
                    I[i, ACTIVE] = 0
            continue
        # ---- an event at s + step
        s_ev = s + step
        evc = math.floor(t0 + s_ev)
        I[i, EV_COUNT] = I[i, EV_COUNT] + 1 if evc == I[i, EV_REV] else 1
        I[i, EV_REV] = evc
        if mode != FLIGHT:
            # separation from a stuck phase: a flight from (side beta, Psi = 0)
            _, _, z = stuck(P, C, t0, F[i, CZ], s_ev)
            w = (C[C_W] * cmath.exp(1j * OMEGA * _frac(t0 + s_ev))).real
            t1 = t0 + s_ev
            F[i, T_ORG] = t1
            F[i, PHI] = mode * beta
            F[i, U], F[i, V] = 0.5 * (z + w), 0.5 * (z - w)
            I[i, MODE_SEP] = mode
            I[i, FRESH] = 1
            I[i, MODE] = FLIGHT
            F[i, STUCK_SINCE] = np.nan
            F[i, BASE], F[i, CU] = flight_init(P, C, t1, F[i, PHI], F[i, U], F[i, V])
            F[i, S] = 0.0
        else:
            face = 1 if step1 <= step2 else -1
            p, d, u, v = flight(P, C, t0, F[i, BASE], F[i, CU], F[i, V], s_ev)
            _flight_time_add(F, i, s_ev, t_stat, t_end)
            t_i = t0 + s_ev
            psi = d
            speed = abs(psi)
            rv = math.floor(t_i)
            I[i, REV_COUNT] = I[i, REV_COUNT] + 1 if rv == I[i, REV_INDEX] else 1
            I[i, REV_INDEX] = rv
            # plastic trial: would the teeth stay together (force of the right sign)?
            capped = I[i, REV_COUNT] >= chatter_cap
            stick = (speed < P[P_VSTICK]) or capped
            if stick:
                zp = u + v + eta * psi                                 # Z + eta Psi kept, (28)
                f_trial, _, _ = stuck(P, C, t_i, stuck_init(P, C, t_i, zp), 0.0)
                stick = face * f_trial > 0
            stop = (capped and not stick) or (I[i, EV_COUNT] > 2 * chatter_cap)
            rr = 0.0 if stick else r
            dpsi = -(1 + rr) * psi
            u_new, v_new = u + (1 - eta) * dpsi / 2, v - (1 + eta) * dpsi / 2   # (16), (28), (29)
            if t_i >= t_stat:
                F[i, DISS] += (1 - eta * eta) * (1 - rr * rr) * psi * psi / 4  # simulate_impact doc
                if face > 0:
                    I[i, NPLUS] += 1
                else:
                    I[i, NMINUS] += 1
                F[i, VMAX] = max(F[i, VMAX], speed)
                F[i, VSUMSQ] += speed * speed
            slot = I[i, NIMP] % ring
            ring_t[i, slot], ring_face[i, slot], ring_v[i, slot] = t_i, face, speed
            I[i, NIMP] += 1
            F[i, T_ORG], F[i, PHI], F[i, U], F[i, V] = t_i, face * beta, u_new, v_new
            I[i, MODE] = face if stick else FLIGHT
            F[i, STUCK_SINCE] = t_i if stick else np.nan
            F[i, BASE], F[i, CU] = flight_init(P, C, t_i, face * beta, u_new, v_new)
            F[i, CZ] = stuck_init(P, C, t_i, u_new + v_new)
            F[i, S] = 0.0
            if stop:
                I[i, CHATTER] = 1
                F[i, END] = t_i
                I[i, ACTIVE] = 0
            elif settle_tol > 0 and I[i, NIMP] % 16 == 0:
                _settle(i, F, I, ring_t, ring_face, ring_v, settle_tol, m_max)
        if record:
            k = ev_n[0]
            ev_buf[k, 0], ev_buf[k, 1], ev_buf[k, 2] = F[i, T_ORG], I[i, MODE], F[i, PHI]
            ev_buf[k, 3], ev_buf[k, 4] = F[i, U], F[i, V]
            ev_n[0] = k + 1
    return it


@numba.njit(nogil=True, **_opts)
def advance(idx, P, C, F, I, ring_t, ring_face, ring_v, budget, ev_buf, ev_n):
    """Advance the starts idx one after the other (see :func:`advance_one`)."""
    for k in range(idx.shape[0]):
        advance_one(idx[k], P, C, F, I, ring_t, ring_face, ring_v, budget, ev_buf, ev_n)


@numba.njit(parallel=True, **_opts)
def advance_parallel(idx, P, C, F, I, ring_t, ring_face, ring_v, budget, ev_buf, ev_n):
    """:func:`advance` with the starts shared among numba's threads (no event recording)."""
    for k in numba.prange(idx.shape[0]):
        advance_one(idx[k], P, C, F, I, ring_t, ring_face, ring_v, budget, ev_buf, ev_n)
