"""The impacting model (kappa -> infinity), integrated for many starts.

Each start runs its own compiled event loop (:mod:`solver.simulate.impact_kernel`, numba; optionally shared
among threads); :func:`integrate_impact_numpy` is the earlier numpy version that advanced all
starts in lockstep, kept as the test reference. The formulas below are those of both.

Flight (|Phi| < beta, B = 0) is the analytic free solution of :class:`FreeSegment`, written here
for arrays of starts (:class:`_Coefs`, and as scalars in :mod:`solver.simulate.impact_kernel`). At Phi = +-beta an impact (Newton's law with restitution r, (27) for r = 1)
reverses the relative velocity, Psi_post = -r Psi_pre, and conserves angular momentum
(1+eta) u + (1-eta) v, i.e. Z + eta Psi ((16), (28), (29)); so, with dPsi = -(1+r) Psi_pre::

    du = (1 - eta) dPsi / 2,   dv = -(1 + eta) dPsi / 2                    (derived from (28))

and the kinetic energy lost is (1 - eta^2)(1 - r^2) Psi_pre^2 / 4 (derived: Carnot's loss for
the reduced inertia (1 - eta^2)/2 at relative speed Psi; see
tests/test_simulate.py::test_impact_energy_loss_matches_formula).

Events are located by a safe-step iteration that cannot step over a crossing: with a bound
M >= |g''| on the exit function g (negative inside; g = +-Phi - beta in flight, g = -side F while
stuck), Taylor's theorem gives g(s + x) <= g + g' x + M x^2 / 2, so the step to the first zero of
that parabola contains no crossing, simple or double (grazing). Far from a face the steps are
long; near a transversal crossing they converge to it quadratically from below, and the event is
taken when the step falls below 1e-13 revolutions.

Sticking. With r < 1, and with r = 1 under damping, impacts can accumulate at a face (chatter).
An impact slower than ``stick_velocity`` (default: the speed omega_c * mean_gap below which a
mesh of the model's kappa, rebounding with amplitude v / omega_c, cannot open its static
deflection mean_gap), or the ``chatter_cap``-th impact within one revolution, is treated as
plastic, and the gears then stick (Phi = +-beta, Psi = 0) for as long as the contact force
that keeps them together has the right sign (X pushing Y at +beta). The stuck motion is exact:
with w = u - v = -e'(tau)::

    Z' = -delta Z - delta zeta w - eta w' + 4 pi delta + R(tau)              (derived: sum of shaft eqs)
    F  = (1 - eta) v' + delta_Y v                                           (the Y-shaft equation)
       = delta (eta - zeta) Z / 2 + (1 - eta)(4 pi delta + R)/2 - (1 - eta^2) w'/2
         - delta ((1 - eta) zeta + 1 - zeta) w / 2

This rigid stuck state is the kappa -> infinity limit of PLC: its force stays positive exactly
when epsilon < epsilon_crit_stiff_limit (see test_rigid_plc_threshold). If the chatter cap is
reached while the force would pull the teeth apart, the start is stopped and flagged ``chatter``.
"""

from __future__ import annotations

import contextlib
import threading
import time
from dataclasses import dataclass

import numba
import numpy as np

from .finite import ROOT_TOL, WallClockExceeded
from .system import OMEGA, TWO_PI, ShaftSystem

FLIGHT, STUCK_PLUS, STUCK_MINUS = 0, 1, -1
#: longest step of the safe-step iteration [rev]; the curvature bounds hold over it
STEP_MAX = 0.5
#: safe steps a flight takes per lockstep round before the round's event bookkeeping (numpy reference)
INNER_STEPS = 6
#: serialises prange calls (numba's workqueue layer aborts on concurrent parallel launches)
_PRANGE_LOCK = threading.Lock()


def default_stick_velocity(sys: ShaftSystem) -> float:
    """omega_c * mean_gap = sqrt(2 kappa/(1-eta^2)) * 2 pi delta (1-zeta)/kappa (derived, see module)."""
    v = sys.contact_frequency * TWO_PI * sys.delta * (1.0 - sys.zeta) / sys.kappa
    return v if v > 0 else 1e-9 * sys.reference_velocity


@dataclass(frozen=True)
class ImpactRun:
    """Per-start results of :func:`integrate_impact` (arrays over the starts).

    Attributes
    ----------
    ring_t, ring_face, ring_v : the last impacts of each start (time [rev], face +-1, |Psi_pre|
        [rad/rev]), shape (n_starts, ring); oldest first, NaN / 0 where unused
    n_plus, n_minus : impacts on each face inside the statistics window
    v_max, v_sumsq : largest impact speed and sum of squared speeds in the window
    dissipated : kinetic energy lost in impacts in the window [Ibar rad^2 / T_p^2]
    flight_time : time in flight inside the window [rev]
    final_mode : 0 flight, +1 stuck at +beta, -1 stuck at -beta, at the end
    stuck_since : time the final stuck phase began (NaN if not stuck at the end)
    chatter : the chatter cap was reached with the teeth pulling apart (start stopped there)
    end_time : time reached (t_end unless chatter)
    final_state : (Phi, Psi, Z) at end_time, shape (n_starts, 3)
    events : for a single start, list of (t, mode, Phi, u, v) after each event (else None)
    settled : period m of a start stopped early as settled (``settle_tol``), else 0
    """

    ring_t: np.ndarray
    ring_face: np.ndarray
    ring_v: np.ndarray
    n_plus: np.ndarray
    n_minus: np.ndarray
    v_max: np.ndarray
    v_sumsq: np.ndarray
    dissipated: np.ndarray
    flight_time: np.ndarray
    final_mode: np.ndarray
    stuck_since: np.ndarray
    chatter: np.ndarray
    end_time: np.ndarray
    final_state: np.ndarray
    events: list | None
    settled: np.ndarray


class _Coefs:
    """Scalar coefficients of the flight and stuck solutions of one system."""

    def __init__(self, sys: ShaftSystem):
        self.sys = sys
        self.a, self.b, self.wn, self.eps, self.beta = sys.a, sys.b, sys.ripple_omega, sys.epsilon, sys.beta
        self.uinf = sys.torque / sys.ix / self.a if self.a > 0 else 0.0
        self.U = (sys.ripple / sys.ix) / (self.a + 1j * self.wn)
        self.ripple = sys.gamma != 0.0
        d, eta, zeta = sys.delta, sys.eta, sys.zeta
        W = -2j * np.pi * sys.epsilon                          # w = Re{W e^{i w tau}} = -e'
        self.W = W
        self.zinf = sys.torque / d if d > 0 else 0.0
        self.Zh = (-d * zeta - 1j * OMEGA * eta) * W / (d + 1j * OMEGA)
        self.Zr = sys.ripple / (d + 1j * self.wn)
        self.fz = d * (eta - zeta) / 2.0
        self.Fc = (1 - eta) * sys.torque / 2.0
        self.Fn = (1 - eta) * sys.ripple / 2.0
        self.Fw = -(1 - eta**2) / 2.0 * 1j * OMEGA * W - d * ((1 - eta) * zeta + 1 - zeta) / 2.0 * W
        # steady stuck force F_p = F0 + Re{Fw1 e} + Re{Fn1 e_n} and its lower/upper bounds
        self.F0 = self.fz * self.zinf + self.Fc
        self.Fw1 = self.fz * self.Zh + self.Fw
        self.Fn1 = self.fz * self.Zr + self.Fn
        self.Famp = abs(self.Fw1) + abs(self.Fn1)

    # ---- flight ------------------------------------------------------------------------------
    def flight_init(self, t0, phi0, u0, v0):
        """Per-start constants (base, cu) of the free solution from (t0, Phi0, u0, v0)."""
        e0 = np.exp(1j * self.wn * np.mod(t0, 1.0))
        cu = u0 - self.uinf - np.real(self.U * e0)
        base = phi0 - np.real(self.U * e0 / (1j * self.wn)) - self.eps * np.cos(TWO_PI * np.mod(t0, 1.0))
        return base, cu

    def flight(self, t0, base, cu, v0, s):
        """Phi, Phi' and the shaft speeds u, v at local times s (broadcasting)."""
        t = t0 + s
        ph = TWO_PI * np.mod(t, 1.0)
        cph = np.cos(ph)
        # (1 - e^{-a s})/a without cancellation, and e^{-a s} from it (one transcendental each)
        pa = -np.expm1(-self.a * s) / self.a if self.a > 0 else s + 0.0 * cu
        pb = -np.expm1(-self.b * s) / self.b if self.b > 0 else s + 0.0 * v0
        ea, eb = 1.0 - self.a * pa, 1.0 - self.b * pb
        p = base + self.uinf * s + self.eps * cph + cu * pa - v0 * pb
        u = self.uinf + cu * ea
        if self.ripple:
            en = np.exp(1j * self.wn * np.mod(t, 1.0))
            p = p + np.real(self.U * en / (1j * self.wn))
            u = u + np.real(self.U * en)
        v = v0 * eb
        d = u - v - TWO_PI * self.eps * np.sin(ph)
        return p, d, u, v

    def flight_curvature_bound(self, cu, v0, s):
        """M >= |Phi''| on [s, s + STEP_MAX] of a flight (derived from the free solution:
        Phi'' = -a cu e^{-a s} + b v0 e^{-b s} + e'' + ripple; the decaying part is bounded by
        its value at s plus its Lipschitz growth over the step)."""
        ea, eb = np.exp(-self.a * s), np.exp(-self.b * s)
        dec = np.abs(-self.a * cu * ea + self.b * v0 * eb)
        lip = (self.a**2 * np.abs(cu) * ea + self.b**2 * np.abs(v0) * eb) * STEP_MAX
        return dec + lip + TWO_PI**2 * self.eps + self.wn * abs(self.U) + 1e-300

    def flight_third(self, t0, cu, v0, s):
        """Third derivative of Phi in a flight at s, and M4 bounding the fourth for all later times (derived as above)."""
        t = t0 + s
        ph = TWO_PI * np.mod(t, 1.0)
        ea, eb = np.exp(-self.a * s), np.exp(-self.b * s)
        d3 = self.a**2 * cu * ea - self.b**2 * v0 * eb + TWO_PI**3 * self.eps * np.sin(ph)
        if self.ripple:
            d3 = d3 + np.real(-self.wn**2 * self.U * np.exp(1j * self.wn * np.mod(t, 1.0)))
        m4 = (self.a**3 * np.abs(cu) + self.b**3 * np.abs(v0) + TWO_PI**4 * self.eps
              + self.wn**3 * abs(self.U) + 1e-300)
        return d3, m4

    def stuck_curvature_bound(self, cz, s):
        """M >= |F''| for all later times of a stuck phase (derived from the stuck solution)."""
        d = self.sys.delta
        return (OMEGA**2 * abs(self.Fw1) + self.wn**2 * abs(self.Fn1)
                + d * d * np.abs(self.fz * cz) * np.exp(-d * s) + 1e-300)

    # ---- stuck -------------------------------------------------------------------------------
    def stuck_init(self, t0, z0):
        e, en = np.exp(1j * OMEGA * np.mod(t0, 1.0)), np.exp(1j * self.wn * np.mod(t0, 1.0))
        return z0 - self.zinf - np.real(self.Zh * e) - np.real(self.Zr * en)

    def stuck(self, t0, cz, s):
        """Contact force F, F' of the stuck motion, and Z, at local times s."""
        t = t0 + s
        e, en = np.exp(1j * OMEGA * np.mod(t, 1.0)), np.exp(1j * self.wn * np.mod(t, 1.0))
        d = self.sys.delta
        ed = np.exp(-d * s)
        z = self.zinf + np.real(self.Zh * e) + np.real(self.Zr * en) + cz * ed
        f = self.F0 + np.real(self.Fw1 * e) + np.real(self.Fn1 * en) + self.fz * cz * ed
        df = (np.real(1j * OMEGA * self.Fw1 * e) + np.real(1j * self.wn * self.Fn1 * en)
              - d * self.fz * cz * ed)
        return f, df, z

    def w(self, t):
        """w = u - v = -e'(tau) while stuck."""
        return np.real(self.W * np.exp(1j * OMEGA * np.mod(t, 1.0)))


def stuck_for_ever(sys: ShaftSystem, mode, t, z):
    """True where a start stuck at +beta (``mode`` STUCK_PLUS) at time t with sum of shaft
    speeds Z provably stays stuck for ever: the stuck force is F = F_p(tau) + fz cz e^{-delta s}
    with F_p >= F0 - Famp (the constant and harmonic parts of the steady force, see the module
    docstring), so F0 - Famp (less a rounding allowance of 1e-12 of its terms) > |fz cz| keeps
    F > 0 at every later time: the rigid limit of PLC, reached exactly (the only PLC proof of
    the impacting model). Arrays broadcast."""
    c = _Coefs(sys)
    margin = c.F0 - c.Famp - 1e-12 * (abs(c.F0) + c.Famp)
    trans = np.abs(c.fz * c.stuck_init(np.asarray(t, float), np.asarray(z, float)))
    return (np.asarray(mode) == STUCK_PLUS) & (margin > 0) & (trans < margin)


def _retire_settled(active, settled, n_imp, ring_t, ring_face, ring_v, t_org, t_stat, ring,
                    tol, m_max, end_time):
    """Stop the active starts whose last impacts repeat with a period m <= m_max: with N the
    impacts in the m revolutions up to the last one, the last 3 N impacts each recur m
    revolutions after the one N before (times to tol, same face, speeds to tol relative). Used
    with tol well below the classification tolerance, so that only converged orbits retire
    (possibly during the transient): a stable orbit only gets closer, so its classification
    cannot change."""
    cand = np.flatnonzero(active & (n_imp >= 8))
    if cand.size == 0:
        return
    k = n_imp[cand]
    last = ring_t[cand, (k - 1) % ring]
    for m in range(1, m_max + 1):
        live = settled[cand] == 0
        # N per row: ring entries within the period before the last impact (its image excluded)
        nper = np.sum(ring_t[cand] > (last - m + 10 * tol)[:, None], axis=1)
        ok = live & (nper >= 1) & (4 * nper <= np.minimum(k, ring))
        if not ok.any():
            continue
        rows = np.flatnonzero(ok)
        j = np.arange(1, 3 * int(nper[rows].max()) + 1)
        use = j[None, :] <= 3 * nper[rows, None]
        a = (k[rows, None] - j[None, :]) % ring
        b = (k[rows, None] - j[None, :] - nper[rows, None]) % ring
        r = cand[rows, None]
        ta, tb = ring_t[r, a], ring_t[r, b]
        va, vb = ring_v[r, a], ring_v[r, b]
        good = ((np.abs(ta - tb - m) < tol) & (ring_face[r, a] == ring_face[r, b])
                & (np.abs(va - vb) < tol * np.maximum(va, 1e-300)))
        fine = np.all(good | ~use, axis=1)
        done = cand[rows[fine]]
        settled[done] = m
        active[done] = False
        end_time[done] = t_org[done]


def _advance_flights(c: _Coefs, beta, t0, base, cu, v0, s, s_max, steps: int = INNER_STEPS):
    """Up to ``steps`` safe steps (see the module docstring) of flights; a flight stops short of
    a step that would reach an event or its horizon, which the caller then takes."""
    s = s.copy()
    live = np.ones(s.size, bool)
    for _ in range(steps):
        i = np.flatnonzero(live)
        if i.size == 0:
            break
        p, d, _, _ = c.flight(t0[i], base[i], cu[i], v0[i], s[i])
        mb = c.flight_curvature_bound(cu[i], v0[i], s[i])
        step = np.minimum(np.minimum(_safe_step(p - beta, d, mb), _safe_step(-beta - p, -d, mb)),
                          STEP_MAX)
        move = (step >= 1e3 * ROOT_TOL) & (s[i] + step < s_max[i])
        s[i[move]] += step[move]
        live[i[~move]] = False
    return s


def _safe_step(g, d, m):
    """Largest x >= 0 with g + d x + m x^2 / 2 <= 0 (g <= 0 up to rounding, m > 0), evaluated
    without cancellation; 0 when g is at 0 and rising, inf when g = -inf (no such exit)."""
    g = np.minimum(g, 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        sq = np.sqrt(d * d - 2.0 * m * g)
        x = np.where(d < 0, (sq - d) / m, -2.0 * g / (d + sq))
    return np.where(np.isnan(x), np.inf, x)


#: iterations (safe steps or events) of all active starts per compiled call; the wall clock is
#: checked between calls (about 0.1 s of work each)
ITERATIONS_PER_CALL = 1 << 21
#: calls of the prange kernel are this much longer: its threads meet at the end of every call,
#: and on a shared machine a descheduled thread makes the others wait there
PARALLEL_CALL_SCALE = 8
#: events recorded per compiled call (single start)
EVENT_CHUNK = 1 << 16


def _params(c: _Coefs, sys: ShaftSystem, r, v_stick, t_end, t_stat, chatter_cap, settle_tol,
            m_max):
    """Real and complex parameter vectors of the compiled loop (solver.simulate.impact_kernel)."""
    from . import impact_kernel as nb

    P = np.zeros(nb.NP)
    P[nb.P_A], P[nb.P_B], P[nb.P_WN], P[nb.P_EPS], P[nb.P_BETA] = c.a, c.b, c.wn, c.eps, c.beta
    P[nb.P_UINF], P[nb.P_RIPPLE], P[nb.P_DELTA], P[nb.P_ZINF] = c.uinf, float(c.ripple), sys.delta, c.zinf
    P[nb.P_FZ], P[nb.P_F0], P[nb.P_FAMP], P[nb.P_ETA] = c.fz, c.F0, c.Famp, sys.eta
    P[nb.P_R], P[nb.P_VSTICK], P[nb.P_TEND], P[nb.P_TSTAT] = r, v_stick, t_end, t_stat
    P[nb.P_ROOT_TOL], P[nb.P_STEP_MAX], P[nb.P_CHATTER_CAP] = ROOT_TOL, STEP_MAX, chatter_cap
    P[nb.P_SETTLE_TOL], P[nb.P_M_MAX] = (0.0 if settle_tol is None else settle_tol), m_max
    C = np.zeros(nb.NC, np.complex128)
    C[nb.C_U], C[nb.C_ZH], C[nb.C_ZR], C[nb.C_FW1], C[nb.C_FN1], C[nb.C_W] = \
        c.U, c.Zh, c.Zr, c.Fw1, c.Fn1, c.W
    return P, C


def integrate_impact(sys: ShaftSystem, t0: float, phi0, psi0, z0, mode0, t_end: float,
                     t_stat: float, restitution: float = 1.0, stick_velocity: float | None = None,
                     chatter_cap: int = 200, ring: int = 64, record_events: bool = False,
                     max_events: int = 10**6, wall_seconds: float = 60.0,
                     settle_tol: float | None = None, m_max: int = 8,
                     threads: int = 1) -> ImpactRun:
    """Integrate the impacting model for an array of starts (Phi0, Psi0, Z0) at t0, to t_end.

    Each start runs the compiled event loop :func:`solver.simulate.impact_kernel.advance_one` (the
    mathematics of this module; :func:`integrate_impact_numpy` is the numpy lockstep version it
    replaced, kept as the test reference), in calls of about ITERATIONS_PER_CALL iterations in
    all, between which the wall clock is checked.

    Parameters
    ----------
    sys : ShaftSystem (kappa enters only through the default ``stick_velocity``)
    phi0, psi0, z0 : initial (Phi, Psi, Z) of (6), arrays of one shape, |Phi0| <= beta
    mode0 : initial mode per start (0 flight, +-1 stuck at +-beta)
    t_end : end time [rev]; t_stat : start of the statistics window [rev]
    restitution : r in (0, 1]
    stick_velocity : impact speed below which an impact is plastic and may start sticking
    chatter_cap : impacts within one revolution after which the start sticks or stops (chatter)
    ring : number of last impacts kept per start (for the classification)
    record_events : keep the full event list (single start only; for the series)
    max_events : cap on recorded events (single start)
    wall_seconds : wall-clock budget, beyond it :class:`WallClockExceeded`
    settle_tol : if given, a start stops once its last impacts repeat with a period m <= m_max
        to settle_tol (checked every 16 impacts); its ring then holds the settled orbit and its
        window statistics are incomplete
    threads : > 1 shares the starts among that many numba threads (``prange``; calls are
        serialised by a lock, as numba's workqueue threading layer is not thread-safe)
    """
    from . import impact_kernel as nb

    clock = time.monotonic()
    c = _Coefs(sys)
    r = float(restitution)
    v_stick = default_stick_velocity(sys) if stick_velocity is None else float(stick_velocity)
    phi0, psi0, z0 = (np.atleast_1d(np.asarray(x, float)).ravel() for x in (phi0, psi0, z0))
    n = phi0.size
    if record_events and n != 1:
        raise ValueError("record_events needs a single start")
    t_org = np.full(n, float(t0))
    phi_o, u_o, v_o = sys.to_uv(t_org, phi0, psi0, z0)
    mode = np.broadcast_to(np.asarray(mode0, int), (n,)).copy()
    F = np.zeros((n, nb.NF))
    I = np.zeros((n, nb.NI), np.int64)
    F[:, nb.T_ORG], F[:, nb.PHI], F[:, nb.U], F[:, nb.V] = t_org, phi_o, u_o, v_o
    F[:, nb.BASE], F[:, nb.CU] = c.flight_init(t_org, F[:, nb.PHI], F[:, nb.U], F[:, nb.V])
    F[:, nb.CZ] = c.stuck_init(t_org, F[:, nb.U] + F[:, nb.V])
    F[:, nb.END] = float(t_end)
    F[:, nb.STUCK_SINCE] = np.where(mode != 0, float(t0), np.nan)
    I[:, nb.MODE], I[:, nb.ACTIVE] = mode, 1
    I[:, nb.REV_INDEX], I[:, nb.EV_REV] = -1, -1
    ring_t = np.full((n, ring), np.nan)
    ring_face = np.zeros((n, ring), np.int64)
    ring_v = np.zeros((n, ring))
    P, C = _params(c, sys, r, v_stick, float(t_end), float(t_stat), int(chatter_cap), settle_tol,
                   int(m_max))
    events = [(float(t0), int(mode[0]), float(F[0, nb.PHI]), float(F[0, nb.U]), float(F[0, nb.V]))] \
        if record_events else None
    # a fixed shuffle of the starts: neighbouring starts tend to cost alike, and prange gives
    # each thread one contiguous block
    parallel = threads > 1 and not record_events
    order = np.random.default_rng(0).permutation(n) if parallel else np.arange(n)
    kernel = nb.advance_parallel if parallel else nb.advance
    with _PRANGE_LOCK if parallel else contextlib.nullcontext():
        if parallel:
            numba.set_num_threads(min(int(threads), numba.config.NUMBA_NUM_THREADS))
        _drive(kernel, PARALLEL_CALL_SCALE if parallel else 1, order, clock, wall_seconds, P, C,
               F, I, ring_t, ring_face, ring_v, events, max_events)
    mode = I[:, nb.MODE].copy()
    t_org, end_time = F[:, nb.T_ORG], F[:, nb.END]
    base, cu, v_o, cz = F[:, nb.BASE], F[:, nb.CU], F[:, nb.V], F[:, nb.CZ]
    fs = _final_states(c, sys, mode, t_org, end_time, base, cu, v_o, cz)
    n_imp = I[:, nb.NIMP]
    rt, rf, rv = _ordered_rings(n_imp, ring, ring_t, ring_face, ring_v)
    return ImpactRun(rt, rf, rv, I[:, nb.NPLUS].copy(), I[:, nb.NMINUS].copy(),
                     F[:, nb.VMAX].copy(), F[:, nb.VSUMSQ].copy(), F[:, nb.DISS].copy(),
                     F[:, nb.FTIME].copy(), mode, F[:, nb.STUCK_SINCE].copy(),
                     I[:, nb.CHATTER].astype(bool), end_time.copy(), fs, events,
                     I[:, nb.SETTLED].copy())


def _drive(kernel, scale, order, clock, wall_seconds, P, C, F, I, ring_t, ring_face, ring_v, events,
           max_events):
    """Call the compiled loop until no start is active, checking the wall clock in between."""
    from . import impact_kernel as nb

    ev_n = np.zeros(1, np.int64)
    no_events = np.empty((0, 5))
    while True:
        idx = order[I[order, nb.ACTIVE] != 0]
        if idx.size == 0:
            break
        if time.monotonic() - clock > wall_seconds:
            raise WallClockExceeded(wall_seconds, float(np.min(F[idx, nb.T_ORG])))
        budget = max(64, ITERATIONS_PER_CALL * scale // idx.size)
        if events is not None:
            ev_buf = np.empty((max(1, min(EVENT_CHUNK, max_events + 1 - len(events))), 5))
            ev_n[0] = 0
            kernel(idx, P, C, F, I, ring_t, ring_face, ring_v, budget, ev_buf, ev_n)
            events.extend((float(e[0]), int(e[1]), float(e[2]), float(e[3]), float(e[4]))
                          for e in ev_buf[:ev_n[0]])
            if len(events) > max_events:
                from ..errors import DomainError
                raise DomainError("max_impacts", max_events, "the run needs more impacts than the cap")
        else:
            kernel(idx, P, C, F, I, ring_t, ring_face, ring_v, budget, no_events, ev_n)


def _final_states(c, sys, mode, t_org, end_time, base, cu, v_o, cz):
    """(Phi, Psi, Z) of every start at its end time."""
    fs = np.empty((mode.size, 3))
    fl = mode == FLIGHT
    s_end = end_time - t_org
    if fl.any():
        p, d, u, v = c.flight(t_org[fl], base[fl], cu[fl], v_o[fl], s_end[fl])
        fs[fl] = np.column_stack(sys.to_psiz(end_time[fl], p, u, v))
    if (~fl).any():
        _, _, z = c.stuck(t_org[~fl], cz[~fl], s_end[~fl])
        fs[~fl] = np.column_stack((mode[~fl] * sys.beta, np.zeros((~fl).sum()), z))
    return fs


def _ordered_rings(n_imp, ring, ring_t, ring_face, ring_v):
    """The rings of last impacts, oldest first."""
    shift = n_imp % ring
    order = (np.arange(ring)[None, :] + np.where(n_imp >= ring, shift, 0)[:, None]) % ring
    take = lambda arr: np.take_along_axis(arr, order, axis=1)  # noqa: E731
    return take(ring_t), take(ring_face), take(ring_v)


def integrate_impact_numpy(sys: ShaftSystem, t0: float, phi0, psi0, z0, mode0, t_end: float,
                           t_stat: float, restitution: float = 1.0,
                           stick_velocity: float | None = None, chatter_cap: int = 200,
                           ring: int = 64, record_events: bool = False,
                           max_events: int = 10**6, wall_seconds: float = 60.0,
                           settle_tol: float | None = None, m_max: int = 8) -> ImpactRun:
    """Numpy reference of :func:`integrate_impact`: all starts advanced in lockstep (the
    implementation before the compiled loop; same mathematics, settled starts checked every 128
    lockstep rounds), kept to test the compiled loop against
    (tests/test_simulate.py::test_compiled_impact_matches_numpy_reference).
    """
    clock = time.monotonic()
    c = _Coefs(sys)
    beta, eta, r = sys.beta, sys.eta, float(restitution)
    v_stick = default_stick_velocity(sys) if stick_velocity is None else float(stick_velocity)
    phi0, psi0, z0 = (np.atleast_1d(np.asarray(x, float)).ravel() for x in (phi0, psi0, z0))
    n = phi0.size
    t_org = np.full(n, float(t0))
    phi_o, u_o, v_o = sys.to_uv(t_org, phi0, psi0, z0)
    phi_o, u_o, v_o = phi_o.copy(), np.array(u_o, float), np.array(v_o, float)
    mode = np.broadcast_to(np.asarray(mode0, int), (n,)).copy()
    base, cu = c.flight_init(t_org, phi_o, u_o, v_o)
    cz = c.stuck_init(t_org, u_o + v_o)
    s_scan = np.zeros(n)
    active = np.ones(n, bool)
    chatter = np.zeros(n, bool)
    end_time = np.full(n, float(t_end))
    ring_t = np.full((n, ring), np.nan)
    ring_face = np.zeros((n, ring), int)
    ring_v = np.zeros((n, ring))
    n_imp = np.zeros(n, int)
    n_plus, n_minus = np.zeros(n, int), np.zeros(n, int)
    v_max, v_sumsq, dissipated, flight_time = (np.zeros(n) for _ in range(4))
    rev_index = np.full(n, -1, np.int64)
    rev_count = np.zeros(n, int)
    stuck_since = np.where(mode != 0, float(t0), np.nan)
    mode_sep = np.zeros(n, int)          # face each flight separated from (for its first step)
    ev_rev = np.full(n, -1, np.int64)    # events (impacts and separations) per revolution:
    ev_count = np.zeros(n, int)          # a guard against any Zeno-like accumulation
    events = [(float(t0), int(mode[0]), float(phi_o[0]), float(u_o[0]), float(v_o[0]))] if record_events else None
    settled = np.zeros(n, int)  # period m of a start retired as settled (0: not retired)
    it = 0
    fresh = np.zeros(n, bool)  # flights that left a stuck phase: g = g' = g'' = 0 at their origin

    def flight_time_add(i, s_end):
        lo = np.maximum(t_org[i], t_stat)
        hi = np.minimum(t_org[i] + s_end, t_end)
        flight_time[i] += np.maximum(hi - lo, 0.0)

    while True:
        if settle_tol is not None and (it := it + 1) % 128 == 0:
            _retire_settled(active, settled, n_imp, ring_t, ring_face, ring_v, t_org, t_stat,
                            ring, settle_tol, m_max, end_time)
        idx = np.flatnonzero(active)
        if idx.size == 0:
            break
        if time.monotonic() - clock > wall_seconds:
            raise WallClockExceeded(wall_seconds, float(np.min(t_org[idx])))
        fl = mode[idx] == FLIGHT
        pre = idx[fl & ~fresh[idx]]
        if pre.size:
            # several safe steps on the flying starts alone, before the full bookkeeping below
            s_scan[pre] = _advance_flights(c, beta, t_org[pre], base[pre], cu[pre], v_o[pre],
                                           s_scan[pre], t_end - t_org[pre])
        s = s_scan[idx]
        s_max = t_end - t_org[idx]
        # exit functions g (negative inside), slopes, and a bound M >= |g''| on [s, s + STEP_MAX]
        g1 = np.empty(idx.size)
        g2 = np.full(idx.size, -np.inf)
        d1 = np.empty(idx.size)
        mb = np.empty(idx.size)
        if fl.any():
            i = idx[fl]
            sf = s[fl]
            p, d, _, _ = c.flight(t_org[i], base[i], cu[i], v_o[i], sf)
            g1[fl], g2[fl], d1[fl] = p - beta, -beta - p, d
            mb[fl] = c.flight_curvature_bound(cu[i], v_o[i], sf)
        if (~fl).any():
            i = idx[~fl]
            f, df, _ = c.stuck(t_org[i], cz[i], s[~fl])
            g1[~fl], d1[~fl] = -mode[i] * f, -mode[i] * df
            mb[~fl] = c.stuck_curvature_bound(cz[i], s[~fl])
        # the largest step over which the quadratic bound g + g' x + M x^2/2 stays <= 0: no
        # crossing, simple or double (grazing), can lie inside it (derived: Taylor's theorem
        # with |g''| <= M); near a crossing the steps converge to it quadratically from below
        step1 = _safe_step(g1, d1, mb)
        step2 = _safe_step(g2, -d1, mb)
        step = np.minimum(np.minimum(step1, step2), STEP_MAX)
        # a flight that has just left a stuck phase starts with g = g' = g'' = 0 (the contact
        # force vanished): its first step comes from g <= g3 x^3/6 + M4 x^4/24 instead
        fr = fresh[idx] & fl
        if fr.any():
            i = idx[fr]
            d3, m4 = c.flight_third(t_org[i], cu[i], v_o[i], s[fr])
            g3 = mode_sep[i] * d3
            step[fr] = np.minimum(np.where(g3 < 0, -2.0 * g3 / m4, 0.0), STEP_MAX)
            fresh[i] = False
        hit = step < ROOT_TOL
        s_new = s + step
        over = ~hit & (s_new >= s_max)
        if over.any():
            rows = idx[over]
            isf = mode[rows] == FLIGHT
            flight_time_add(rows[isf], s_max[over][isf])
            s_scan[rows] = s_max[over]
            active[rows] = False
        go = ~hit & ~over
        if go.any():
            s_scan[idx[go]] = s_new[go]
            st = idx[go & ~fl]
            if st.size:
                # a stuck start whose force keeps its sign forever can stop (module doc)
                margin = mode[st] * c.F0 - c.Famp
                trans = np.abs(c.fz * cz[st]) * np.exp(-sys.delta * s_scan[st])
                forever = (margin > 0) & (trans < 0.5 * margin)
                active[st[forever]] = False
        ev = np.flatnonzero(hit)
        if ev.size == 0:
            continue
        rows = idx[ev]
        s_ev = s[ev] + step[ev]
        found_j = np.where(step1[ev] <= step2[ev], 0, 1)
        evc = np.floor(t_org[rows] + s_ev).astype(np.int64)
        ev_count[rows] = np.where(evc == ev_rev[rows], ev_count[rows] + 1, 1)
        ev_rev[rows] = evc
        t_ev = t_org[rows] + s_ev
        fl_ev = mode[rows] == FLIGHT
        # ---- separation from a stuck phase: start a flight from (side beta, Psi = 0)
        sep = rows[~fl_ev]
        if sep.size:
            s_sep = s_ev[~fl_ev]
            _, _, z = c.stuck(t_org[sep], cz[sep], s_sep)
            w = c.w(t_org[sep] + s_sep)
            t_org[sep] = t_org[sep] + s_sep
            phi_o[sep] = mode[sep] * beta
            u_o[sep], v_o[sep] = 0.5 * (z + w), 0.5 * (z - w)
            mode_sep[sep] = mode[sep]
            fresh[sep] = True
            mode[sep] = FLIGHT
            stuck_since[sep] = np.nan
            base[sep], cu[sep] = c.flight_init(t_org[sep], phi_o[sep], u_o[sep], v_o[sep])
            s_scan[sep] = 0.0
        # ---- impacts
        imp = rows[fl_ev]
        if imp.size:
            s_i = s_ev[fl_ev]
            face = np.where(found_j[fl_ev] == 0, 1, -1)
            p, d, u, v = c.flight(t_org[imp], base[imp], cu[imp], v_o[imp], s_i)
            flight_time_add(imp, s_i)
            t_i = t_org[imp] + s_i
            psi = d
            speed = np.abs(psi)
            rv = np.floor(t_i).astype(np.int64)
            rev_count[imp] = np.where(rv == rev_index[imp], rev_count[imp] + 1, 1)
            rev_index[imp] = rv
            # plastic trial: would the teeth stay together (force of the right sign)?
            capped = rev_count[imp] >= chatter_cap
            slow = (speed < v_stick) | capped
            stick = slow.copy()
            if slow.any():
                sl = np.flatnonzero(slow)
                zp = u[sl] + v[sl] + eta * psi[sl]                            # Z + eta Psi kept, (28)
                f_trial, _, _ = c.stuck(t_i[sl], c.stuck_init(t_i[sl], zp), 0.0)
                stick[sl] = face[sl] * f_trial > 0
            stop = (capped & ~stick) | (ev_count[imp] > 2 * chatter_cap)
            rr = np.where(stick, 0.0, r)
            dpsi = -(1 + rr) * psi
            u_new, v_new = u + (1 - eta) * dpsi / 2, v - (1 + eta) * dpsi / 2   # (16), (28), (29)
            inwin = t_i >= t_stat
            loss = (1 - eta**2) * (1 - rr**2) * psi**2 / 4                     # derived (module)
            dissipated[imp] += np.where(inwin, loss, 0.0)
            n_plus[imp] += inwin & (face > 0)
            n_minus[imp] += inwin & (face < 0)
            v_max[imp] = np.where(inwin, np.maximum(v_max[imp], speed), v_max[imp])
            v_sumsq[imp] += np.where(inwin, speed**2, 0.0)
            slot = n_imp[imp] % ring
            ring_t[imp, slot], ring_face[imp, slot], ring_v[imp, slot] = t_i, face, speed
            n_imp[imp] += 1
            t_org[imp], phi_o[imp], u_o[imp], v_o[imp] = t_i, face * beta, u_new, v_new
            mode[imp] = np.where(stick, face, FLIGHT)
            stuck_since[imp] = np.where(stick, t_i, np.nan)
            base[imp], cu[imp] = c.flight_init(t_i, phi_o[imp], u_new, v_new)
            cz[imp] = c.stuck_init(t_i, u_new + v_new)
            s_scan[imp] = 0.0
            chatter[imp[stop]] = True
            end_time[imp[stop]] = t_i[stop]
            active[imp[stop]] = False
        if record_events:
            i0 = 0
            events.append((float(t_org[i0]), int(mode[i0]), float(phi_o[i0]), float(u_o[i0]), float(v_o[i0])))
            if len(events) > max_events:
                from ..errors import DomainError
                raise DomainError("max_impacts", max_events, "the run needs more impacts than the cap")
    fs = _final_states(c, sys, mode, t_org, end_time, base, cu, v_o, cz)
    rt, rf, rv = _ordered_rings(n_imp, ring, ring_t, ring_face, ring_v)
    return ImpactRun(rt, rf, rv, n_plus, n_minus, v_max, v_sumsq, dissipated, flight_time, mode,
                     stuck_since, chatter, end_time, fs, events, settled)
