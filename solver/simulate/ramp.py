"""Run-up and run-down: the pump driven through a slow speed ramp, and where it jumps.

Model (derived from the paper's (2), (3) with two changes that a ramp forces; checked against
an independent solve_ivp integration in tests/test_ramp.py::test_ramp_matches_solve_ivp):

* the speed is not constant: the motor follows a prescribed speed schedule N(t) [rpm], with
  Omega(t) = 2 pi N / 60 [rad/s], and its torque is the mean torque that balances the drag at
  the instantaneous speed plus the inertia torque of the acceleration::

      T(t) = (c_X(N) + c_Y(N)) Omega + (I_X + I_Y) dOmega/dt

  (at constant speed this is the paper's mean torque, 4 pi delta in (4), (6));
* the eccentricity is tied to the shaft angle, not to a fixed forcing period:
  e = e_0 cos(theta_X), so Phi = theta_X - theta_Y + epsilon cos(theta_X) (for theta_X = 2 pi tau
  this is the paper's e(tau) = epsilon cos(2 pi tau), (9)).

The drag law is that of the speed envelope: c_i(N) = c_i (N / N_d)^p with N_d the design's
speed_rpm (p = 0 viscous, p = -1 constant drag torque, p = 1 torque ~ speed^2), applied as a
viscous coefficient that follows the scheduled speed, so that at any constant speed the model is
exactly the paper's model of the design at that speed. Time is made non-dimensional with the
design's period T_d = 60 / N_d (tau = t / T_d; delta, kappa, beta, epsilon, eta, zeta are the
design's model), and the shaft equations are::

    (1 + eta) u' + delta_X(N) u + kappa B(Phi) = (delta_X(N) + delta_Y(N)) nu + 2 nu'
    (1 - eta) v' + delta_Y(N) v - kappa B(Phi) = 0
    q' = u - v,  alpha' = u,  Phi = q + epsilon cos(alpha)

with u = theta_X', v = theta_Y' [rad per design revolution], nu = 2 pi N / N_d the scheduled
speed, q = theta_X - theta_Y, alpha = theta_X (kept modulo 2 pi: the relative angle is carried
as its own state, never as a difference of two large angles), and B of (1).

Quasi-static prediction (derived here). In permanent contact the mean mesh torque carries
shaft Y's drag *and its inertia torque*: from the Y equation with v = nu,
kappa (Phi_mean - beta) = delta_Y(N) nu + (1 - eta) nu', i.e. the mean gap of the envelope's model
at speed N multiplied by (1 + I_Y dOmega/dt / (c_Y(N) Omega)). The harmonic part is that of the
model at speed N (up to O(nu'/nu^2) chirp terms). So along the ramp the silent state is lost where

    margin_ramp(N) = margin(N) (1 + I_Y dOmega/dt / (c_Y(N) Omega)) = 1,

margin(N) being the quasi-static envelope's epsilon_crit(N) / epsilon. The correction is the
ramp-rate tolerance between the simulated jump and the envelope: first order in the ramp rate,
positive on a run-up (acceleration presses the teeth together: the silent state survives longer)
and negative on a run-down. A ramp is slow (quasi-static) only when I_Y dOmega/dt << c_Y Omega
and its duration is long against the free-decay time 1/delta revolutions; for real pumps
(delta ~ 1e-4) that means 10^4 to 10^5 revolutions. Through the mesh-resonance dip (relative
width O(delta)) the resonant response needs ~1/delta revolutions to build up, so there a ramp is
quasi-static only if dN/dt << delta^2 N / T_p; a faster passage loses contact late by a lag first
order in the rate, or not at all (tests/test_ramp.py::test_resonance_dip_entry_lags_by_the_ramp_rate).

Numerics. Classical fourth-order Runge-Kutta at a fixed step of at most 1/STEPS_PER_CONTACT of
the mesh period in contact and 1/STEPS_PER_REV of a revolution everywhere, in one regime at a time
(so no stage straddles the kink of B), with steps ending on the corners of the speed schedule.
Each contact change is the first zero of an exit function g = s Phi + o along a step, with a
grazing guard (an interior maximum of g that comes near 0 is located on g' = s Phi' and tested),
and is located by bracketed secant/bisection on partial steps to ROOT_TOL. The loop is compiled
(numba) and runs in chunks so that the wall clock is checked between them.

Silent and rattling. A revolution of shaft X is *silent* when the teeth stay in contact on one
face for the whole of it (no contact change, no freeplay), otherwise *rattling*. The motion jumps
when the class changes and the new class lasts for CONFIRM_REVOLUTIONS revolutions (or to the
end of the run); the jump is dated by the first loss of contact (silent -> rattling) or by the
last contact change before the silence (rattling -> silent), and reported with the scheduled
speed then and whether the speed was rising (up), falling (down) or held.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numba
import numpy as np
from scipy.optimize import brentq

from ..errors import DomainError, SolverError
from ..model import Design
from ..plc import epsilon_crit
from .finite import WallClockExceeded
from .run import CAPS

TWO_PI = 2.0 * math.pi
#: RK4 steps per mesh (contact) period, and per revolution of the forcing
STEPS_PER_CONTACT = 64
STEPS_PER_REV = 128
#: absolute tolerance of a contact-change time [design revolutions]
ROOT_TOL = 1e-12
#: a class change counts as a jump when the new class lasts this many revolutions
CONFIRM_REVOLUTIONS = 10
#: accepted speeds [rpm] and drag-law exponents (as the envelope's)
SPEED_LIMITS = (1.0, 1e6)
EXPONENT_LIMITS = (-3.0, 3.0)
#: steps per compiled call (about 0.05 s): the wall clock is checked between calls
CHUNK_STEPS = 1 << 19

DONE, FULL, BUDGET = 0, 1, 2


# ---------------------------------------------------------------------------------------------
# The ramp and its validation


@dataclass(frozen=True)
class Ramp:
    """A speed schedule: from speed_rpm_start to speed_rpm_end in duration_s, held for hold_s,
    and (with ``back``) back to speed_rpm_start in duration_s again.

    Attributes
    ----------
    speed_rpm_start, speed_rpm_end : speeds [rpm], in [1, 1e6], different
    duration_s : time of one leg [s], > 0
    hold_s : dwell at speed_rpm_end between the legs [s], >= 0
    back : run the return leg too (run-up then run-down, or the reverse)
    """

    speed_rpm_start: float
    speed_rpm_end: float
    duration_s: float
    hold_s: float = 0.0
    back: bool = True

    def __post_init__(self) -> None:
        lo, hi = SPEED_LIMITS
        for name in ("speed_rpm_start", "speed_rpm_end"):
            v = float(getattr(self, name))
            if not (math.isfinite(v) and lo <= v <= hi):
                raise DomainError(f"ramp.{name}", v, f"must lie in [{lo:g}, {hi:g}] rpm")
            object.__setattr__(self, name, v)
        if self.speed_rpm_start == self.speed_rpm_end:
            raise DomainError("ramp.speed_rpm_end", self.speed_rpm_end,
                              "must differ from speed_rpm_start (an empty ramp)")
        d = float(self.duration_s)
        if not (math.isfinite(d) and d > 0):
            raise DomainError("ramp.duration_s", self.duration_s, "must be a finite number > 0 [s]")
        h = float(self.hold_s)
        if not (math.isfinite(h) and h >= 0):
            raise DomainError("ramp.hold_s", self.hold_s, "must be a finite number >= 0 [s]")
        object.__setattr__(self, "duration_s", d)
        object.__setattr__(self, "hold_s", h)

    def knots(self):
        """Corner times [s] and speeds [rpm] of the piecewise-linear schedule."""
        n0, n1, d, h = self.speed_rpm_start, self.speed_rpm_end, self.duration_s, self.hold_s
        t, n = [0.0, d], [n0, n1]
        if h > 0:
            t.append(d + h)
            n.append(n1)
        if self.back:
            t.append(t[-1] + d)
            n.append(n0)
        return np.array(t), np.array(n)

    @property
    def total_s(self) -> float:
        return float(self.knots()[0][-1])

    def speed(self, t):
        """Scheduled speed N(t) [rpm]."""
        tk, nk = self.knots()
        return np.interp(t, tk, nk)

    def acceleration(self, t):
        """dN/dt [rpm/s] (the right derivative at a corner)."""
        tk, nk = self.knots()
        t = np.asarray(t, float)
        i = np.clip(np.searchsorted(tk, t, side="right") - 1, 0, tk.size - 2)
        return (nk[i + 1] - nk[i]) / (tk[i + 1] - tk[i])

    def revolutions(self) -> float:
        """Revolutions of shaft X over the whole schedule [-] (the area under N(t)/60)."""
        tk, nk = self.knots()
        return float(np.sum(0.5 * (nk[1:] + nk[:-1]) * np.diff(tk)) / 60.0)


def check_exponent(exponent) -> float:
    p = float(exponent)
    lo, hi = EXPONENT_LIMITS
    if not (math.isfinite(p) and lo <= p <= hi):
        raise DomainError("drag_law.exponent", exponent, f"must lie in [{lo:g}, {hi:g}]")
    return p


# ---------------------------------------------------------------------------------------------
# Compiled integrator


@numba.njit(cache=True)
def _schedule(tk, nk, tau):
    """(nu, nu', segment) of the piecewise-linear schedule in design units at tau."""
    j = 0
    n = tk.size
    while j < n - 2 and tau >= tk[j + 1]:
        j += 1
    slope = (nk[j + 1] - nk[j]) / (tk[j + 1] - tk[j])
    nu = nk[j] + slope * (tau - tk[j])
    return nu, slope, j


@numba.njit(cache=True)
def _rhs(par, tk, nk, seg, tau, y, reg, out):
    """Derivatives of y = (q, w, u, alpha) in regime reg (module docstring equations)."""
    eta, kappa, beta, eps, dx0, dy0, p = par[0], par[1], par[2], par[3], par[4], par[5], par[6]
    slope = (nk[seg + 1] - nk[seg]) / (tk[seg + 1] - tk[seg])
    nu = nk[seg] + slope * (tau - tk[seg])
    scale = (nu / TWO_PI) ** p                     # c_i(N) = c_i (N / N_d)^p
    dx, dy = dx0 * scale, dy0 * scale
    torque = (dx + dy) * nu + 2.0 * slope          # drag at the scheduled speed + inertia torque
    q, w, u, a = y[0], y[1], y[2], y[3]
    phi = q + eps * math.cos(a)
    bb = 0.0
    if reg == 1:
        bb = phi - beta                            # (1)
    elif reg == -1:
        bb = phi + beta                            # (1)
    v = u - w
    du = (torque - dx * u - kappa * bb) / (1.0 + eta)
    dv = (-dy * v + kappa * bb) / (1.0 - eta)
    out[0] = w
    out[1] = du - dv
    out[2] = du
    out[3] = u


@numba.njit(cache=True)
def _rk4(par, tk, nk, seg, tau, y, reg, h, k1, k2, k3, k4, tmp, yo):
    _rhs(par, tk, nk, seg, tau, y, reg, k1)
    for i in range(4):
        tmp[i] = y[i] + 0.5 * h * k1[i]
    _rhs(par, tk, nk, seg, tau + 0.5 * h, tmp, reg, k2)
    for i in range(4):
        tmp[i] = y[i] + 0.5 * h * k2[i]
    _rhs(par, tk, nk, seg, tau + 0.5 * h, tmp, reg, k3)
    for i in range(4):
        tmp[i] = y[i] + h * k3[i]
    _rhs(par, tk, nk, seg, tau + h, tmp, reg, k4)
    for i in range(4):
        yo[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])


@numba.njit(cache=True)
def _phi(par, y):
    return y[0] + par[3] * math.cos(y[3])


@numba.njit(cache=True)
def _dphi(par, y):
    return y[1] - par[3] * y[2] * math.sin(y[3])


@numba.njit(cache=True)
def _g(par, y, sg, of):
    return sg * _phi(par, y) + of


@numba.njit(cache=True)
def ramp_chunk(par, tk, nk, st, ist, t_end, out_t, out_reg, out_v, rev_t, rev_n, rev_free,
               rev_gap, max_steps, tol):
    """Advance the ramp run from its resumable state (st = tau, q, w, u, alpha, revolution's
    free time, revolution's min gap; ist = regime, changes in the current revolution, recorded
    changes, recorded revolutions). Returns DONE, FULL (an output array is full) or BUDGET."""
    beta = par[2]
    h_contact, h_rev_nu = par[7], par[8]           # 2 pi / omega_c / S_c, 2 pi / S_r
    y = np.empty(4)
    yn = np.empty(4)
    yp = np.empty(4)
    k1, k2, k3, k4, tmp = np.empty(4), np.empty(4), np.empty(4), np.empty(4), np.empty(4)
    for i in range(4):
        y[i] = st[i + 1]
    tau = st[0]
    free_t, gap_min = st[5], st[6]
    reg, nchg, ne, nr = ist[0], ist[1], ist[2], ist[3]
    steps = 0
    status = DONE
    while tau < t_end - 1e-15:
        if steps >= max_steps:
            status = BUDGET
            break
        if ne >= out_t.size or nr >= rev_t.size:
            status = FULL
            break
        nu, slope, seg = _schedule(tk, nk, tau)
        h = h_rev_nu / max(nu, 1e-300)
        if reg != 0 and h_contact < h:
            h = h_contact
        t_next = tk[seg + 1] if seg + 1 < tk.size else t_end
        if t_next > t_end:
            t_next = t_end
        if tau + h > t_next:
            h = t_next - tau
        _rk4(par, tk, nk, seg, tau, y, reg, h, k1, k2, k3, k4, tmp, yn)
        steps += 1
        # exit functions of this regime: g = sg Phi + of < 0 inside
        n_exit = 2 if reg == 0 else 1
        best_s = -1.0
        best_new = 0
        for e in range(n_exit):
            if reg == 1:
                sg, of, new = -1.0, beta, 0
            elif reg == -1:
                sg, of, new = 1.0, beta, 0
            elif e == 0:
                sg, of, new = 1.0, -beta, 1
            else:
                sg, of, new = -1.0, -beta, -1
            g0 = min(_g(par, y, sg, of), 0.0)
            g1 = _g(par, yn, sg, of)
            a_lo, a_hi, ga, gb = 0.0, h, g0, g1
            found = g1 > 0.0
            if not found:
                d0 = sg * _dphi(par, y)
                d1 = sg * _dphi(par, yn)
                if d0 > 0.0 > d1 and g0 + 0.5 * d0 * d0 * h / (d0 - d1) > -(d0 - d1) * h:
                    # grazing guard: locate the interior maximum of g on g' and test it
                    lo, hi = 0.0, h
                    for _ in range(60):
                        mid = 0.5 * (lo + hi)
                        _rk4(par, tk, nk, seg, tau, y, reg, mid, k1, k2, k3, k4, tmp, yp)
                        if sg * _dphi(par, yp) > 0.0:
                            lo = mid
                        else:
                            hi = mid
                        if hi - lo < tol:
                            break
                    _rk4(par, tk, nk, seg, tau, y, reg, lo, k1, k2, k3, k4, tmp, yp)
                    gpk = _g(par, yp, sg, of)
                    if gpk >= 0.0:
                        a_hi, gb, found = lo, gpk, True
            if found:
                # bracketed secant (Illinois) on partial steps
                lo, hi, glo, ghi = a_lo, a_hi, ga, gb
                side = 0
                s = hi
                for _ in range(200):
                    s = hi - ghi * (hi - lo) / (ghi - glo) if ghi != glo else 0.5 * (lo + hi)
                    if not lo < s < hi:
                        s = 0.5 * (lo + hi)
                    _rk4(par, tk, nk, seg, tau, y, reg, s, k1, k2, k3, k4, tmp, yp)
                    gs = _g(par, yp, sg, of)
                    if gs > 0.0:
                        hi, ghi = s, gs
                        if side == 1:
                            glo *= 0.5
                        side = 1
                    else:
                        lo, glo = s, gs
                        if side == -1:
                            ghi *= 0.5
                        side = -1
                    if hi - lo < tol:
                        break
                s = hi
                if best_s < 0.0 or s < best_s:
                    best_s, best_new = s, new
        if best_s >= 0.0:
            h = best_s
            _rk4(par, tk, nk, seg, tau, y, reg, h, k1, k2, k3, k4, tmp, yn)
        if reg == 0:
            free_t += h
        else:
            gp = reg * _phi(par, yn) - beta
            if gp < gap_min:
                gap_min = gp
        a_before = y[3]
        for i in range(4):
            y[i] = yn[i]
        tau += h
        if best_s >= 0.0:
            speed = abs(_dphi(par, y))
            if best_new != 0:          # on the contact face by construction
                y[0] = best_new * beta - par[3] * math.cos(y[3])
            else:
                y[0] = reg * beta - par[3] * math.cos(y[3])
            reg = best_new
            out_t[ne] = tau
            out_reg[ne] = reg
            out_v[ne] = speed
            ne += 1
            nchg += 1
        if y[3] >= TWO_PI:
            # a revolution of shaft X ends inside this step: date it by linear interpolation
            frac = (TWO_PI - a_before) / (y[3] - a_before) if y[3] > a_before else 1.0
            rev_t[nr] = tau - h + frac * h
            rev_n[nr] = nchg
            rev_free[nr] = free_t
            rev_gap[nr] = gap_min
            nr += 1
            y[3] -= TWO_PI
            nchg, free_t, gap_min = 0, 0.0, 1e300
    st[0] = tau
    for i in range(4):
        st[i + 1] = y[i]
    st[5], st[6] = free_t, gap_min
    ist[0], ist[1], ist[2], ist[3] = reg, nchg, ne, nr
    ist[4] += steps
    return status


# ---------------------------------------------------------------------------------------------
# Set-up, initial states and the quasi-static prediction


@dataclass(frozen=True)
class _Setup:
    design: Design
    ramp: Ramp
    exponent: float
    par: np.ndarray
    tk: np.ndarray          # corner times [design revolutions]
    nk: np.ndarray          # scheduled speed nu at the corners [rad per design revolution]
    period: float           # design period T_d [s]
    omega_c: float          # mesh frequency [rad per design revolution]


def _setup(design: Design, ramp: Ramp, exponent: float) -> _Setup:
    m = design.to_model()
    eta, zeta = float(m.eta), float(m.zeta)
    delta, kappa = float(m.delta), float(m.kappa)
    tp = float(design.period)
    tk_s, nk_rpm = ramp.knots()
    tk = tk_s / tp
    nk = TWO_PI * nk_rpm / float(design.speed_rpm)
    omega_c = math.sqrt(2.0 * kappa / ((1.0 + eta) * (1.0 - eta)))   # mesh frequency, reduced inertia
    par = np.array([eta, kappa, float(m.beta), float(m.epsilon), delta * (1 + zeta),
                    delta * (1 - zeta), exponent, TWO_PI / omega_c / STEPS_PER_CONTACT,
                    TWO_PI / STEPS_PER_REV])
    return _Setup(design, ramp, exponent, par, tk, nk, tp, omega_c)


def _plc_state(s: _Setup):
    """In-contact steady state at tau = 0 with the coefficients frozen there (alpha = 0).

    Mean: u = v = nu, kappa (q - beta) = delta_Y nu + (1 - eta) nu' (derived, module docstring).
    Harmonic (frequency nu): the linear 3 x 3 solve of the shaft equations for
    q = Re{Q e^{i alpha}}, u = Re{U e^{i alpha}}, v = Re{V e^{i alpha}} with B = q + epsilon e^{i alpha}
    - beta (derived, tests/test_ramp.py::test_plc_start_is_the_frozen_steady_state)."""
    eta, kappa, beta, eps, dx0, dy0, p = s.par[:7]
    nu = s.nk[0]
    slope = (s.nk[1] - s.nk[0]) / (s.tk[1] - s.tk[0])
    scale = (nu / TWO_PI) ** p
    dx, dy = dx0 * scale, dy0 * scale
    qbar = beta + (dy * nu + (1 - eta) * slope) / kappa
    w = nu
    a = np.array([[kappa, (1 + eta) * 1j * w + dx, 0.0],
                  [-kappa, 0.0, (1 - eta) * 1j * w + dy],
                  [1j * w, -1.0, 1.0]], complex)
    rhs = np.array([-kappa * eps, kappa * eps, 0.0], complex)
    qq, uu, vv = np.linalg.solve(a, rhs)
    q, u, v = qbar + qq.real, nu + uu.real, nu + vv.real
    return np.array([q, u - v, u, 0.0]), 1


def _explicit_state(s: _Setup, phi: float, psi: float):
    """Phi [rad] and Psi = dPhi/d(revolution at the start speed) [rad/rev], both shafts at the
    start speed with zero net momentum change, alpha = 0."""
    eta, beta, eps = s.par[0], s.par[2], s.par[3]
    nu = s.nk[0]
    w = psi * nu / TWO_PI                      # to design units; Phi' = w at alpha = 0
    u = nu + 0.5 * (1 - eta) * w
    reg = 1 if (phi > beta or (phi == beta and psi > 0)) else (
        -1 if (phi < -beta or (phi == -beta and psi < 0)) else 0)
    return np.array([phi - eps, w, u, 0.0]), reg


def margin_at_speed(design: Design, speed_rpm, exponent: float):
    """Quasi-static envelope margin epsilon_crit(N) / epsilon of the model at speed N with drag
    c_i (N / N_d)^p (exact PLC analysis of solver.plc at each speed; vectorised)."""
    n = np.asarray(speed_rpm, float)
    scale = (n / float(design.speed_rpm)) ** exponent
    d = Design(design.inertia_x, design.inertia_y, design.damping_x * scale,
               design.damping_y * scale, design.mesh_stiffness, design.pitch_radius,
               design.backlash, max(float(design.eccentricity), 1e-300), n)
    return epsilon_crit(d.to_model()) * float(design.pitch_radius) / float(design.eccentricity)


def ramp_margin(design: Design, speed_rpm, accel_rpm_s, exponent: float):
    """margin(N) (1 + I_Y dOmega/dt / (c_Y(N) Omega)): the silent margin along a ramp at
    acceleration dN/dt = accel_rpm_s [rpm/s] (derived, module docstring)."""
    n = np.asarray(speed_rpm, float)
    cy = float(design.damping_y) * (n / float(design.speed_rpm)) ** exponent
    return margin_at_speed(design, n, exponent) * (
        1.0 + float(design.inertia_y) * np.asarray(accel_rpm_s) / (cy * n))


def _crossings(f, lo, hi, n=512):
    """Every root of f = 1 on [lo, hi], by a grid of n cells and brentq in each sign change."""
    x = np.linspace(lo, hi, n + 1)
    y = f(x) - 1.0
    out = []
    for i in np.flatnonzero(np.sign(y[:-1]) * np.sign(y[1:]) < 0):
        out.append(brentq(lambda z: float(f(z)) - 1.0, x[i], x[i + 1], xtol=1e-12 * x[i + 1]))
    return out


def quasi_static(design: Design, ramp: Ramp, exponent: float) -> list[dict]:
    """Per leg of the schedule, the speeds where the envelope margin and the ramp margin cross 1."""
    tk, nk = ramp.knots()
    legs = []
    if float(design.eccentricity) == 0.0:
        return legs
    for i in range(tk.size - 1):
        if nk[i] == nk[i + 1]:
            continue
        lo, hi = sorted((nk[i], nk[i + 1]))
        acc = (nk[i + 1] - nk[i]) / (tk[i + 1] - tk[i])
        legs.append({
            "direction": "up" if acc > 0 else "down",
            "speed_rpm": [float(nk[i]), float(nk[i + 1])],
            "acceleration_rpm_per_s": float(acc),
            "margin_one_speeds": _crossings(lambda z: margin_at_speed(design, z, exponent), lo, hi),
            "ramp_margin_one_speeds": _crossings(
                lambda z: ramp_margin(design, z, acc, exponent), lo, hi),
        })
    return legs


# ---------------------------------------------------------------------------------------------
# The run


@dataclass(frozen=True)
class Jump:
    """One jump between silent and rattling motion.

    Attributes
    ----------
    time_s : when [s]; speed_rpm : scheduled speed then [rpm]; direction : "up", "down" or "hold"
    from_state, to_state : "silent" or "rattling"; revolution : index of the first revolution of
    the new class
    """

    time_s: float
    speed_rpm: float
    direction: str
    from_state: str
    to_state: str
    revolution: int


@dataclass(frozen=True)
class RampResult:
    """Result of :func:`simulate_ramp`.

    Attributes
    ----------
    jumps : tuple of :class:`Jump`, in time order
    revolution_time_s, revolution_speed_rpm : end time [s] and scheduled speed [rpm] of every
        revolution of shaft X
    revolution_silent : bool per revolution (teeth on one face throughout)
    revolution_contact_changes : contact changes per revolution
    revolution_free_fraction : share of the revolution in freeplay [-]
    revolution_min_gap : least Phi - beta (or -beta - Phi on the back face) at the step ends of
        the revolution while in contact [rad]; NaN for a revolution spent entirely in freeplay
    change_time_s, change_regime, change_speed : every contact change: time [s], regime entered
        (+1 X drives Y, 0 freeplay, -1 Y drives X), |dPhi/dt| there [rad/s]
    quasi_static : per leg, the speeds where the envelope margin and the ramp margin cross 1
    initial_state, final_state : "silent" or "rattling" over the first / last revolutions
    steps : integrator steps taken
    """

    jumps: tuple
    revolution_time_s: np.ndarray
    revolution_speed_rpm: np.ndarray
    revolution_silent: np.ndarray
    revolution_contact_changes: np.ndarray
    revolution_free_fraction: np.ndarray
    revolution_min_gap: np.ndarray
    change_time_s: np.ndarray
    change_regime: np.ndarray
    change_speed: np.ndarray
    quasi_static: list
    initial_state: str
    final_state: str
    steps: int


def estimate_work(design: Design, ramp: Ramp) -> tuple[float, float]:
    """(revolutions, mesh cycles) of a schedule: the mesh frequency is a constant in seconds,
    sqrt(k r^2 (1/I_X + 1/I_Y)) / (2 pi) [Hz] (derived from the in-contact relative equation)."""
    f_c = math.sqrt(float(design.mesh_stiffness) * float(design.pitch_radius) ** 2
                    * (1 / float(design.inertia_x) + 1 / float(design.inertia_y))) / TWO_PI
    return ramp.revolutions(), f_c * ramp.total_s


def simulate_ramp(design: Design, ramp: Ramp, exponent: float = 0.0, initial="plc",
                  wall_seconds: float = 60.0) -> RampResult:
    """Run the pump through ``ramp`` and report where it jumps between silent and rattling.

    Parameters
    ----------
    design : Design
        One pump (scalar fields); its speed_rpm is the reference of the drag law.
    ramp : Ramp
    exponent : float
        Drag-law exponent p in [-3, 3]: c_i(N) = c_i (N / N_d)^p.
    initial : "plc" or dict
        "plc": the in-contact steady state at the start speed with the start acceleration
        (frozen coefficients); or {"phi": [rad], "psi": [rad per revolution at the start speed]}.
    wall_seconds : float
        Wall-clock budget; beyond it :class:`WallClockExceeded` is raised.

    Raises
    ------
    DomainError
        Bad ramp or exponent, a schedule beyond the caps of solver.simulate.CAPS (revolutions,
        mesh cycles).
    WallClockExceeded
        The run needed more than ``wall_seconds``.
    """
    if not isinstance(design, Design):
        design = Design(**design)
    p = check_exponent(exponent)
    revs, cycles = estimate_work(design, ramp)
    if revs > CAPS["revolutions"]:
        raise DomainError("ramp.duration_s", ramp.duration_s,
                          f"the schedule turns shaft X {revs:.4g} times; at most "
                          f"{CAPS['revolutions']} revolutions per run")
    if cycles > CAPS["contact_cycles"]:
        raise DomainError("ramp.duration_s", ramp.duration_s,
                          f"the schedule spans {cycles:.4g} mesh cycles; at most "
                          f"{CAPS['contact_cycles']:.0e} per run")
    w = float(wall_seconds)
    if not 0.0 < w <= CAPS["wall_seconds"]:
        raise DomainError("wall_seconds", wall_seconds, f"must lie in (0, {CAPS['wall_seconds']:g}]")
    s = _setup(design, ramp, p)
    if isinstance(initial, str):
        if initial != "plc":
            raise DomainError("initial", initial, "must be 'plc' or {phi, psi}")
        y0, reg0 = _plc_state(s)
    else:
        unknown = set(initial) - {"phi", "psi"}
        if unknown:
            raise DomainError("initial", sorted(unknown)[0], "ramp starts take only phi and psi")
        y0, reg0 = _explicit_state(s, float(initial.get("phi", 0.0)), float(initial.get("psi", 0.0)))
    t_end = float(s.tk[-1])
    st = np.array([0.0, *y0, 0.0, 1e300])
    ist = np.array([reg0, 0, 0, 0, 0], np.int64)
    n_out = 1 << 16
    parts = {k: [] for k in ("t", "reg", "v", "rt", "rn", "rf", "rg")}
    clock = time.monotonic()
    while True:
        out_t, out_reg, out_v = np.empty(n_out), np.empty(n_out, np.int64), np.empty(n_out)
        rev_t, rev_n = np.empty(n_out), np.empty(n_out, np.int64)
        rev_f, rev_g = np.empty(n_out), np.empty(n_out)
        ist[2] = ist[3] = 0
        status = ramp_chunk(s.par, s.tk, s.nk, st, ist, t_end, out_t, out_reg, out_v, rev_t,
                            rev_n, rev_f, rev_g, CHUNK_STEPS, ROOT_TOL)
        ne, nr = int(ist[2]), int(ist[3])
        for k, arr, n in (("t", out_t, ne), ("reg", out_reg, ne), ("v", out_v, ne),
                          ("rt", rev_t, nr), ("rn", rev_n, nr), ("rf", rev_f, nr),
                          ("rg", rev_g, nr)):
            parts[k].append(arr[:n].copy())
        if not np.all(np.isfinite(st)):
            raise SolverError("the ramp run left double precision (non-finite state)")
        if status == DONE:
            break
        if time.monotonic() - clock > w:
            raise WallClockExceeded(w, float(st[0]))
        if len(parts["t"]) > 200:
            raise SolverError(f"more than {200 * n_out} contact changes or revolutions (chatter)")
    cat = {k: np.concatenate(v) for k, v in parts.items()}
    return _result(s, cat, int(ist[4]))


def _per_revolution(s: _Setup, cat):
    tp = s.period
    rt = cat["rt"] * tp
    starts = np.concatenate(([0.0], rt[:-1]))
    dur = np.maximum(rt - starts, 1e-300)
    silent = (cat["rn"] == 0) & (cat["rf"] == 0.0)
    gap = np.where(cat["rg"] > 1e299, np.nan, cat["rg"])
    return rt, starts, silent, cat["rf"] * tp / dur, gap


def _direction(ramp: Ramp, t: float) -> str:
    a = float(ramp.acceleration(t))
    return "up" if a > 0 else ("down" if a < 0 else "hold")


def _result(s: _Setup, cat, steps) -> RampResult:
    rt, starts, silent, free_frac, gap = _per_revolution(s, cat)
    ct = cat["t"] * s.period
    jumps = []
    n = silent.size
    if n:
        state = bool(silent[0])
        k = 1
        while k < n:
            if silent[k] != state:
                run_end = min(k + CONFIRM_REVOLUTIONS, n)
                if np.all(silent[k:run_end] == silent[k]):
                    if state:     # silent -> rattling: the first contact change of revolution k
                        j = int(np.searchsorted(ct, starts[k], side="left"))
                        t = float(ct[j]) if j < ct.size else float(starts[k])
                    else:         # rattling -> silent: the last contact change before it
                        j = int(np.searchsorted(ct, starts[k], side="right")) - 1
                        t = float(ct[j]) if j >= 0 else float(starts[k])
                    jumps.append(Jump(t, float(s.ramp.speed(t)), _direction(s.ramp, t),
                                      "silent" if state else "rattling",
                                      "rattling" if state else "silent", int(k)))
                    state = bool(silent[k])
                    k = run_end
                    continue
            k += 1
    head = silent[:CONFIRM_REVOLUTIONS]
    tail = silent[-CONFIRM_REVOLUTIONS:]
    label = lambda x: "silent" if x.size and bool(np.all(x)) else "rattling"  # noqa: E731
    return RampResult(
        jumps=tuple(jumps), revolution_time_s=rt, revolution_speed_rpm=s.ramp.speed(rt),
        revolution_silent=silent, revolution_contact_changes=cat["rn"].astype(int),
        revolution_free_fraction=free_frac, revolution_min_gap=gap,
        change_time_s=ct, change_regime=cat["reg"].astype(int),
        change_speed=cat["v"] / s.period,
        quasi_static=quasi_static(s.design, s.ramp, s.exponent),
        initial_state=label(head), final_state=label(tail), steps=int(steps))
