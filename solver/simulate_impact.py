"""The impacting model (kappa -> infinity), integrated for many starts in lockstep with numpy.

Flight (|Phi| < beta, B = 0) is the analytic free solution of :class:`FreeSegment`, written here
for arrays of starts. At Phi = +-beta an impact (Newton's law with restitution r, (27) for r = 1)
reverses the relative velocity, Psi_post = -r Psi_pre, and conserves angular momentum
(1+eta) u + (1-eta) v, i.e. Z + eta Psi ((16), (28), (29)); so, with dPsi = -(1+r) Psi_pre::

    du = (1 - eta) dPsi / 2,   dv = -(1 + eta) dPsi / 2                    (derived from (28))

and the kinetic energy lost is (1 - eta^2)(1 - r^2) Psi_pre^2 / 4 (derived: Carnot's loss for
the reduced inertia (1 - eta^2)/2 at relative speed Psi; see
tests/test_simulate.py::test_impact_energy_loss_matches_formula).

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

import math
import time
from dataclasses import dataclass

import numpy as np

from .simulate_finite import ROOT_TOL, WallClockExceeded
from .simulate_system import OMEGA, TWO_PI, ShaftSystem

FLIGHT, STUCK_PLUS, STUCK_MINUS = 0, 1, -1
SCAN_SAMPLES = 8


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

    def flight(self, t0, base, cu, v0, s, derivs: int = 1):
        """Phi and its derivatives (up to ``derivs``) at local times s (broadcasting), and u, v."""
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
        if derivs == 1:
            return p, d, u, v
        dd = -self.a * cu * ea + self.b * v0 * eb - TWO_PI**2 * self.eps * cph
        if self.ripple:
            dd = dd + np.real(1j * self.wn * self.U * en)
        return p, d, dd

    # ---- stuck -------------------------------------------------------------------------------
    def stuck_init(self, t0, z0):
        e, en = np.exp(1j * OMEGA * np.mod(t0, 1.0)), np.exp(1j * self.wn * np.mod(t0, 1.0))
        return z0 - self.zinf - np.real(self.Zh * e) - np.real(self.Zr * en)

    def stuck(self, t0, cz, s, derivs: int = 1):
        """Contact force F, F' (and F'') of the stuck motion, and Z, at local times s."""
        t = t0 + s
        e, en = np.exp(1j * OMEGA * np.mod(t, 1.0)), np.exp(1j * self.wn * np.mod(t, 1.0))
        d = self.sys.delta
        ed = np.exp(-d * s)
        z = self.zinf + np.real(self.Zh * e) + np.real(self.Zr * en) + cz * ed
        f = self.F0 + np.real(self.Fw1 * e) + np.real(self.Fn1 * en) + self.fz * cz * ed
        df = (np.real(1j * OMEGA * self.Fw1 * e) + np.real(1j * self.wn * self.Fn1 * en)
              - d * self.fz * cz * ed)
        if derivs == 1:
            return f, df, z
        ddf = (np.real(-OMEGA**2 * self.Fw1 * e) - np.real(self.wn**2 * self.Fn1 * en)
               + d * d * self.fz * cz * ed)
        return f, df, ddf

    def w(self, t):
        """w = u - v = -e'(tau) while stuck."""
        return np.real(self.W * np.exp(1j * OMEGA * np.mod(t, 1.0)))


def _first_brackets(g, dg, sf):
    """Per row: index k of the first interval (k-1, k] with a crossing of g, and whether it
    came from the grazing guard (needs refinement). k = 0 means none."""
    pos = g[:, 1:] > 0.0
    has = pos.any(axis=1)
    k_cross = np.where(has, pos.argmax(axis=1) + 1, 0)
    d0, d1 = dg[:, :-1], dg[:, 1:]
    h = np.diff(sf, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        peak = g[:, :-1] + 0.5 * d0 * (h * d0 / (d0 - d1))
    guard = (d0 > 0.0) & (d1 < 0.0) & (peak > -(d0 - d1) * h)
    gh = guard.any(axis=1)
    k_guard = np.where(gh, guard.argmax(axis=1) + 1, 0)
    use_guard = gh & ((k_cross == 0) | (k_guard < k_cross))
    return k_cross, k_guard, use_guard


def integrate_impact(sys: ShaftSystem, t0: float, phi0, psi0, z0, mode0, t_end: float,
                     t_stat: float, restitution: float = 1.0, stick_velocity: float | None = None,
                     chatter_cap: int = 200, ring: int = 64, record_events: bool = False,
                     max_events: int = 10**6, wall_seconds: float = 60.0) -> ImpactRun:
    """Integrate the impacting model for an array of starts (Phi0, Psi0, Z0) at t0, to t_end.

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
    """
    clock = time.monotonic()
    c = _Coefs(sys)
    beta, eta, r = sys.beta, sys.eta, float(restitution)
    v_stick = default_stick_velocity(sys) if stick_velocity is None else float(stick_velocity)
    h = min(1.0, TWO_PI / (sys.ripple_omega if sys.gamma else TWO_PI)) / 16.0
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
    events = [(float(t0), int(mode[0]), float(phi_o[0]), float(u_o[0]), float(v_o[0]))] if record_events else None
    ks = h * np.arange(1, SCAN_SAMPLES + 1)

    def lo_values(idx):
        """Exit functions and slopes at s_scan for the starts idx: rows (g_plus, g_minus) or (g,)."""
        s = s_scan[idx]
        fl = mode[idx] == FLIGHT
        g1, g2, d1 = np.zeros(idx.size), np.full(idx.size, -1.0), np.zeros(idx.size)
        if fl.any():
            i = idx[fl]
            p, d, _, _ = c.flight(t_org[i], base[i], cu[i], v_o[i], s[fl])
            g1[fl], g2[fl], d1[fl] = p - beta, -beta - p, d
        if (~fl).any():
            i = idx[~fl]
            f, df, _ = c.stuck(t_org[i], cz[i], s[~fl])
            sd = mode[i]
            g1[~fl], d1[~fl] = -sd * f, -sd * df
        return np.minimum(g1, 0.0), np.minimum(g2, 0.0), d1

    def flight_time_add(i, s_end):
        lo = np.maximum(t_org[i], t_stat)
        hi = np.minimum(t_org[i] + s_end, t_end)
        flight_time[i] += np.maximum(hi - lo, 0.0)

    while True:
        idx = np.flatnonzero(active)
        if idx.size == 0:
            break
        if time.monotonic() - clock > wall_seconds:
            raise WallClockExceeded(wall_seconds, float(np.min(t_org[idx])))
        s_max = t_end - t_org[idx]
        g1lo, g2lo, dlo = lo_values(idx)
        ss = np.minimum(s_scan[idx, None] + ks[None, :], s_max[:, None])
        sf = np.concatenate((s_scan[idx, None], ss), axis=1)
        fl = mode[idx] == FLIGHT
        # exit functions on the samples: flight g+ = Phi - beta, g- = -beta - Phi; stuck g = -side F
        G1 = np.empty_like(sf)
        G2 = np.full_like(sf, -1.0)
        D1 = np.empty_like(sf)
        if fl.any():
            i = idx[fl]
            p, d, _, _ = c.flight(t_org[i, None], base[i, None], cu[i, None], v_o[i, None], ss[fl])
            G1[fl, 1:], G2[fl, 1:], D1[fl, 1:] = p - beta, -beta - p, d
        if (~fl).any():
            i = idx[~fl]
            f, df, _ = c.stuck(t_org[i, None], cz[i, None], ss[~fl])
            sd = mode[i, None]
            G1[~fl, 1:], D1[~fl, 1:] = -sd * f, -sd * df
        G1[:, 0], G2[:, 0], D1[:, 0] = g1lo, g2lo, dlo
        D2 = np.where(fl[:, None], -D1, 0.0)
        kc1, kg1, ug1 = _first_brackets(G1, D1, sf)
        kc2, kg2, ug2 = _first_brackets(G2, D2, sf)
        # candidate brackets: (row, exit j, k, guarded)
        found_s = np.full(idx.size, np.inf)
        found_j = np.zeros(idx.size, int)
        adv = ss[:, -1].copy()
        for j, (kc, kg, ug) in enumerate(((kc1, kg1, ug1), (kc2, kg2, ug2))):
            sg = 1.0 if j == 0 else -1.0
            G, D = (G1, D1) if j == 0 else (G2, D2)
            sign_rows = np.flatnonzero((kc > 0) & ~ug)
            if sign_rows.size:
                k = kc[sign_rows]
                i = idx[sign_rows]
                root = _vector_root(c, beta, mode[i], sg, t_org[i], base[i], cu[i], v_o[i], cz[i],
                                    sf[sign_rows, k - 1], sf[sign_rows, k],
                                    G[sign_rows, k - 1], G[sign_rows, k])
                better = root < found_s[sign_rows]
                found_s[sign_rows[better]] = root[better]
                found_j[sign_rows[better]] = j
            grows = np.flatnonzero(ug)
            if grows.size:
                # grazing guard: locate the interior maximum of g, then the crossing if it is >= 0
                k = kg[grows]
                i = idx[grows]
                args = (c, beta, mode[i], sg, t_org[i], base[i], cu[i], v_o[i], cz[i])
                a, b = sf[grows, k - 1], sf[grows, k]
                s_pk = _vector_root(*args, a, b, -D[grows, k - 1], -D[grows, k], order=1)
                g_pk = _exit_values(*args, s_pk, 0)[0]
                hit = g_pk >= 0.0
                miss = grows[~hit]
                adv[miss] = np.minimum(adv[miss], b[~hit])
                if hit.any():
                    ih = i[hit]
                    root = _vector_root(c, beta, mode[ih], sg, t_org[ih], base[ih], cu[ih], v_o[ih],
                                        cz[ih], a[hit], s_pk[hit], np.minimum(G[grows[hit], k[hit] - 1], 0.0),
                                        g_pk[hit])
                    rows_h = grows[hit]
                    better = root < found_s[rows_h]
                    found_s[rows_h[better]] = root[better]
                    found_j[rows_h[better]] = j
        # an event beyond a partly checked stretch waits for the rescan
        found_s[found_s > adv] = np.inf
        # rows with no event: advance the scan, or finish at the horizon
        none = ~np.isfinite(found_s)
        if none.any():
            rows = idx[none]
            s_scan[rows] = adv[none]
            done = s_scan[rows] >= s_max[none]
            fin = rows[done]
            flight_time_add(fin[mode[fin] == FLIGHT], s_scan[fin[mode[fin] == FLIGHT]])
            active[fin] = False
            # a stuck start whose force keeps its sign forever can stop scanning (module doc)
            st = rows[~done & (mode[rows] != FLIGHT)]
            if st.size:
                margin = mode[st] * c.F0 - c.Famp
                trans = np.abs(c.fz * cz[st]) * np.exp(-sys.delta * s_scan[st])
                forever = (margin > 0) & (trans < 0.5 * margin)
                active[st[forever]] = False
        ev = np.flatnonzero(~none)
        if ev.size == 0:
            continue
        rows, s_ev = idx[ev], found_s[ev]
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
            mode[sep] = FLIGHT
            stuck_since[sep] = np.nan
            base[sep], cu[sep] = c.flight_init(t_org[sep], phi_o[sep], u_o[sep], v_o[sep])
            s_scan[sep] = 0.0
        # ---- impacts
        imp = rows[fl_ev]
        if imp.size:
            s_i = s_ev[fl_ev]
            face = np.where(found_j[ev][fl_ev] == 0, 1, -1)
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
            stop = capped & ~stick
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
                from .errors import DomainError
                raise DomainError("max_impacts", max_events, "the run needs more impacts than the cap")
    # final states
    fs = np.empty((n, 3))
    fl = mode == FLIGHT
    s_end = end_time - t_org
    if fl.any():
        p, d, u, v = c.flight(t_org[fl], base[fl], cu[fl], v_o[fl], s_end[fl])
        fs[fl] = np.column_stack(sys.to_psiz(end_time[fl], p, u, v))
    if (~fl).any():
        _, _, z = c.stuck(t_org[~fl], cz[~fl], s_end[~fl])
        fs[~fl] = np.column_stack((mode[~fl] * beta, np.zeros((~fl).sum()), z))
    # order the rings oldest first
    shift = n_imp % ring
    order = (np.arange(ring)[None, :] + np.where(n_imp >= ring, shift, 0)[:, None]) % ring
    take = lambda arr: np.take_along_axis(arr, order, axis=1)  # noqa: E731
    return ImpactRun(take(ring_t), take(ring_face), take(ring_v), n_plus, n_minus, v_max, v_sumsq,
                     dissipated, flight_time, mode, stuck_since, chatter, end_time, fs, events)


def _exit_values(c: _Coefs, beta, md, sg, t0, base, cu, v0, cz, s, order):
    """Exit function and its next derivative (orders ``order``, ``order + 1``) of rows in mode md.

    Flight: g = sg Phi - beta (sg = +1 for +beta, -1 for -beta); stuck: g = -side F.
    """
    fl = md == FLIGHT
    lo, hi = np.empty(np.shape(s)), np.empty(np.shape(s))
    if fl.any():
        if order == 0:
            p, d, _, _ = c.flight(t0[fl], base[fl], cu[fl], v0[fl], s[fl])
            lo[fl], hi[fl] = sg * p - beta, sg * d
        else:
            _, d, dd = c.flight(t0[fl], base[fl], cu[fl], v0[fl], s[fl], derivs=2)
            lo[fl], hi[fl] = sg * d, sg * dd
    if (~fl).any():
        vals = c.stuck(t0[~fl], cz[~fl], s[~fl], derivs=2)
        lo[~fl], hi[~fl] = -md[~fl] * vals[order], -md[~fl] * vals[order + 1]
    return lo, hi


def _vector_root(c, beta, md, sg, t0, base, cu, v0, cz, a, b, ga, gb, order=0):
    """Safeguarded Newton on many brackets [a, b] at once, for the exit function's derivative
    of the given order (0: the crossing; 1: the extremum of the grazing guard, where the
    function solved is -g' so that it rises through 0). Bisection whenever Newton leaves the
    bracket; converged when the step or the bracket is below ROOT_TOL."""
    flip = -1.0 if order == 1 else 1.0

    def ev(x):
        g, dg = _exit_values(c, beta, md, sg, t0, base, cu, v0, cz, x, order)
        return flip * g, flip * dg

    a, b, ga, gb = a.copy(), b.copy(), ga.copy(), gb.copy()
    if order == 0:
        # brackets opening at a segment origin, where g = 0 up to rounding: step off that root
        z0 = a == 0.0
        if z0.any():
            a1 = 1e-6 * b[z0]
            g1 = flip * _exit_values(c, beta, md[z0], sg, t0[z0], base[z0], cu[z0], v0[z0], cz[z0], a1, 0)[0]
            neg = g1 < 0.0
            zi = np.flatnonzero(z0)
            a[zi[neg]], ga[zi[neg]] = a1[neg], g1[neg]
            b[zi[~neg]], gb[zi[~neg]] = a1[~neg], g1[~neg]
    with np.errstate(divide="ignore", invalid="ignore"):
        x = np.where(gb != ga, a - ga * (b - a) / (gb - ga), 0.5 * (a + b))
    x = np.where((x > a) & (x < b), x, 0.5 * (a + b))
    done = np.zeros(x.size, bool)
    for _ in range(100):
        g, dg = ev(x)
        b = np.where(g > 0, x, b)
        a = np.where(g < 0, x, a)
        with np.errstate(divide="ignore", invalid="ignore"):
            xn = np.where(dg != 0, x - g / dg, 0.5 * (a + b))
        xn = np.where((xn > a) & (xn < b), xn, 0.5 * (a + b))
        conv = (np.abs(xn - x) < ROOT_TOL) | (b - a < ROOT_TOL) | (g == 0)
        xn = np.where(g == 0, x, xn)
        x = np.where(done, x, xn)
        done |= conv
        if done.all():
            break
    return x
