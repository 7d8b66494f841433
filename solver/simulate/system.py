"""The two-shaft system as the simulators see it, and its exact solution in each regime.

State ``y = (Phi, u, v)`` with u = theta_X', v = theta_Y' (shaft speeds [rad per revolution]) at
time tau [revolutions]. The shaft equations (``model.py``, derived from (2), (3)) are::

    (1 + eta) u' + delta_X u + kappa B(Phi) = 4 pi delta + gamma cos(2 pi n tau + xi)     # (2), (4)
    (1 - eta) v' + delta_Y v - kappa B(Phi) = 0                                            # (3)
    Phi' = u - v + e'(tau),   e = epsilon cos(2 pi tau)                                    # (6)

with delta_X = delta (1 + zeta), delta_Y = delta (1 - zeta) and B from (1). The paper's
(Phi, Psi, Z) of (6) are Psi = Phi' = u - v + e', Z = u + v; for zeta = 0 the pair above is (6)
exactly (sum and difference of the shaft equations; derived: see
tests/test_simulate.py::test_exact_matches_solve_ivp_of_form_6, whose reference integrates (6)
in (Phi, Psi, Z)). In each regime the system is linear with constant plus harmonic forcing, so
its solution is exact: particular (constant + harmonic) plus homogeneous (modal) parts.

:class:`ShaftSystem` accepts delta = 0 and epsilon = 0 (a :class:`~solver.model.Model` does not)
so that the conservative limits can be checked exactly.
"""

from __future__ import annotations

import cmath
import math
from dataclasses import dataclass

import numpy as np

from ..errors import DomainError
from ..model import as_model

TWO_PI = 2.0 * np.pi
OMEGA = TWO_PI  # eccentric forcing frequency [rad per revolution]


@dataclass(frozen=True)
class ShaftSystem:
    """Scalar non-dimensional two-shaft system with optional torque ripple.

    Attributes
    ----------
    delta : rescaled mean damping [-], >= 0
    kappa : rescaled mesh stiffness [-], > 0
    beta : half backlash [rad], > 0
    epsilon : eccentricity [rad], >= 0
    eta : inertia asymmetry (5) [-], in (-1, 1)
    zeta : damping asymmetry [-], in (-1, 1)
    gamma : torque-ripple amplitude of (4), in units of Ibar/T_p^2 [-]
    n : ripple harmonic (integer >= 1) [per revolution]
    xi : ripple phase [rad]
    """

    delta: float
    kappa: float
    beta: float
    epsilon: float
    eta: float = 0.0
    zeta: float = 0.0
    gamma: float = 0.0
    n: int = 1
    xi: float = 0.0

    def __post_init__(self) -> None:
        vals = {f: float(getattr(self, f)) for f in
                ("delta", "kappa", "beta", "epsilon", "eta", "zeta", "gamma", "xi")}
        for name, val in vals.items():
            if not math.isfinite(val):
                raise DomainError(name, val, "must be a finite number")
        if vals["delta"] < 0:
            raise DomainError("delta", vals["delta"], "must be >= 0")
        for name in ("kappa", "beta"):
            if vals[name] <= 0:
                raise DomainError(name, vals[name], "must be > 0")
        if vals["epsilon"] < 0:
            raise DomainError("epsilon", vals["epsilon"], "must be >= 0")
        for name in ("eta", "zeta"):
            if not abs(vals[name]) < 1:
                raise DomainError(name, vals[name], "must lie in the open interval (-1, 1)")
        if int(self.n) != self.n or not 1 <= int(self.n) <= 64:
            raise DomainError("n", self.n, "ripple harmonic must be an integer in 1..64")
        for name, val in vals.items():
            object.__setattr__(self, name, val)
        object.__setattr__(self, "n", int(self.n))

    @classmethod
    def from_model(cls, model, gamma: float = 0.0, n: int = 1, xi: float = 0.0) -> "ShaftSystem":
        """The system of one scalar :class:`~solver.model.Model` (or Design, or dict)."""
        m = as_model(model)
        for name in ("delta", "kappa", "beta", "epsilon", "eta", "zeta"):
            if np.ndim(getattr(m, name)) != 0:
                raise DomainError(name, getattr(m, name), "simulation takes one scalar model")
        return cls(m.delta, m.kappa, m.beta, m.epsilon, m.eta, m.zeta, gamma, n, xi)

    # -- derived coefficients ------------------------------------------------------------------
    @property
    def ix(self) -> float:
        """I_X / Ibar = 1 + eta, (5)."""
        return 1.0 + self.eta

    @property
    def iy(self) -> float:
        """I_Y / Ibar = 1 - eta, (5)."""
        return 1.0 - self.eta

    @property
    def a(self) -> float:
        """Free decay rate of shaft X, delta (1 + zeta)/(1 + eta) [per revolution]."""
        return self.delta * (1.0 + self.zeta) / self.ix

    @property
    def b(self) -> float:
        """Free decay rate of shaft Y, delta (1 - zeta)/(1 - eta) [per revolution]."""
        return self.delta * (1.0 - self.zeta) / self.iy

    @property
    def torque(self) -> float:
        """Mean motor torque 4 pi delta, (4)/(6)."""
        return 4.0 * np.pi * self.delta

    @property
    def ripple(self) -> complex:
        """Complex ripple amplitude gamma e^{i xi} of gamma cos(2 pi n tau + xi), (4)."""
        return self.gamma * cmath.exp(1j * self.xi)

    @property
    def ripple_omega(self) -> float:
        return TWO_PI * self.n

    @property
    def contact_frequency(self) -> float:
        """Undamped mesh frequency sqrt(2 kappa/(1 - eta^2)) [rad per revolution] (derived:
        the relative coordinate of the shaft equations in contact, reduced inertia (1-eta^2)/2)."""
        return math.sqrt(2.0 * self.kappa / (self.ix * self.iy))

    @property
    def reference_velocity(self) -> float:
        """P(1,1,0) impact velocity 2 pi delta (1 - zeta)/(1 - eta^2) (lead's orbits.py; (17)
        with zeta = 0), the scale of rattle velocities; 2 pi 1e-4 when delta = 0."""
        v = TWO_PI * self.delta * (1.0 - self.zeta) / (self.ix * self.iy)
        return v if v > 0 else TWO_PI * 1e-4

    # -- conversions ---------------------------------------------------------------------------
    def ecc(self, t):
        """e(tau) = epsilon cos(2 pi tau) and its derivative, (6)."""
        ph = TWO_PI * np.mod(t, 1.0)
        return self.epsilon * np.cos(ph), -TWO_PI * self.epsilon * np.sin(ph)

    def to_uv(self, t, phi, psi, z):
        """(Phi, Psi, Z) of (6) -> (Phi, u, v): u - v = Psi - e', u + v = Z."""
        _, de = self.ecc(t)
        w = np.asarray(psi) - de
        return np.asarray(phi, float), 0.5 * (np.asarray(z) + w), 0.5 * (np.asarray(z) - w)

    def to_psiz(self, t, phi, u, v):
        """(Phi, u, v) -> (Phi, Psi, Z) of (6)."""
        _, de = self.ecc(t)
        return np.asarray(phi, float), np.asarray(u) - np.asarray(v) + de, np.asarray(u) + np.asarray(v)

    def energy(self, phi, u, v, finite: bool = True):
        """Kinetic energy (1+eta) u^2/2 + (1-eta) v^2/2 plus mesh energy kappa B^2/2 (finite
        model) [Ibar rad^2 / T_p^2] (derived: multiply the shaft equations by u and v)."""
        e = 0.5 * (self.ix * np.asarray(u) ** 2 + self.iy * np.asarray(v) ** 2)
        if finite:
            phi = np.asarray(phi)
            bb = np.where(phi > self.beta, phi - self.beta, np.where(phi < -self.beta, phi + self.beta, 0.0))  # (1)
            e = e + 0.5 * self.kappa * bb**2
        return e


def phase(omega: float, t):
    """e^{i omega t} for omega a multiple of 2 pi, reduced mod 1 so that long runs keep precision."""
    return np.exp(1j * omega * np.mod(t, 1.0))


def _phi1(rate: float, s):
    """(1 - e^{-rate s})/rate, equal to s at rate = 0, without cancellation."""
    if rate == 0.0:
        return np.asarray(s, float) * 1.0
    return -np.expm1(-rate * np.asarray(s, float)) / rate


class ContactRegime:
    """Exact solution of the linear system in contact on one face (side +1: X drives Y, -1: Y drives X).

    y' = A y + c + Re{F_w e^{i w tau}} + Re{F_n e^{i n w tau}} with, from the shaft equations,
    A = [[0, 1, -1], [-kappa/(1+eta), -a, 0], [kappa/(1-eta), 0, -b]],
    c = [0, (4 pi delta + side kappa beta)/(1+eta), -side kappa beta/(1-eta)],
    F_w = [2 pi i epsilon, 0, 0] (e' = Re{2 pi i epsilon e^{2 pi i tau}}), F_n = [0, gamma e^{i xi}/(1+eta), 0].
    Modal form A = V diag(lam) V^-1; the constant particular solution by least squares (A is
    singular only when delta = 0, and c is then in its range: Phi = side beta).
    """

    def __init__(self, sys: ShaftSystem, side: int):
        self.sys, self.side = sys, side
        k, ix, iy = sys.kappa, sys.ix, sys.iy
        A = np.array([[0.0, 1.0, -1.0], [-k / ix, -sys.a, 0.0], [k / iy, 0.0, -sys.b]])
        c = np.array([0.0, (sys.torque + side * k * sys.beta) / ix, -side * k * sys.beta / iy])
        self.yc, *_ = np.linalg.lstsq(A, -c, rcond=None)
        if np.linalg.norm(A @ self.yc + c) > 1e-9 * (np.linalg.norm(c) + 1.0):
            raise DomainError("delta", sys.delta, "contact regime has no steady state")
        eye = np.eye(3)
        self.Yw = np.linalg.solve(1j * OMEGA * eye - A, np.array([2j * np.pi * sys.epsilon, 0, 0]))
        self.Yn = np.linalg.solve(1j * sys.ripple_omega * eye - A, np.array([0, sys.ripple / ix, 0]))
        self.lam, self.V = np.linalg.eig(A.astype(complex))
        self.Vinv = np.linalg.inv(self.V)
        self.wn = sys.ripple_omega
        self.fastest = max(float(np.max(np.abs(self.lam))), OMEGA, self.wn if sys.gamma else 0.0)
        # plain-Python copies: a segment's set-up and scan are scalar work, where numpy's
        # per-call overhead would dominate
        self.py = ([complex(x) for x in self.lam], [[complex(x) for x in row] for row in self.V],
                   [[complex(x) for x in row] for row in self.Vinv], [float(x) for x in self.yc],
                   [complex(x) for x in self.Yw], [complex(x) for x in self.Yn], bool(sys.gamma))

    def particular_py(self, t: float):
        """Scalar y_p(tau) as a list (plain Python)."""
        _, _, _, yc, yw, yn, rip = self.py
        tf = t % 1.0
        ew = cmath.exp(1j * OMEGA * tf)
        en = cmath.exp(1j * self.wn * tf) if rip else 0.0
        return [yc[k] + (yw[k] * ew).real + (yn[k] * en).real for k in range(3)]

    def particular(self, t):
        """Steady (constant + harmonic) solution y_p(tau), shape (3,) + shape(t)."""
        t = np.asarray(t, float)
        ew, en = phase(OMEGA, t), phase(self.wn, t)
        return (self.yc.reshape((3,) + (1,) * t.ndim)
                + np.real(np.multiply.outer(self.Yw, ew)) + np.real(np.multiply.outer(self.Yn, en)))

    def segment(self, t0: float, y0) -> "ContactSegment":
        yp = self.particular_py(t0)
        z = [float(y0[k]) - yp[k] for k in range(3)]
        vinv = self.py[2]
        q = [vinv[j][0] * z[0] + vinv[j][1] * z[1] + vinv[j][2] * z[2] for j in range(3)]
        return ContactSegment(self, t0, q)


class ContactSegment:
    """One contact phase from (t0, y0): y(t0 + s) = y_p(t0 + s) + Re{V (q e^{lam s})}."""

    __slots__ = ("reg", "t0", "q", "lam_l", "a0_l", "la0_l", "hw", "hn", "c0", "wn", "rip")

    def __init__(self, reg: ContactRegime, t0: float, q):
        self.reg, self.t0 = reg, t0
        lam, V = reg.py[0], reg.py[1]
        self.q = np.array(q)
        self.lam_l = lam
        self.a0_l = [V[0][j] * q[j] for j in range(3)]
        self.la0_l = [lam[j] * self.a0_l[j] for j in range(3)]
        self.hw, self.hn = complex(reg.Yw[0]), complex(reg.Yn[0])
        self.c0, self.wn, self.rip = float(reg.yc[0]), reg.wn, reg.py[6]

    def phi_pair(self, s: float):
        """Scalar (Phi, Phi') at t0 + s in plain Python (the scan's inner loop)."""
        tf = (self.t0 + s) % 1.0
        ew = cmath.exp(1j * OMEGA * tf)
        p, d = self.hw * ew, 1j * OMEGA * self.hw * ew
        if self.rip:
            en = cmath.exp(1j * self.wn * tf)
            p, d = p + self.hn * en, d + 1j * self.wn * self.hn * en
        for lam, a, la in zip(self.lam_l, self.a0_l, self.la0_l):
            e = cmath.exp(lam * s)
            p, d = p + a * e, d + la * e
        return self.c0 + p.real, d.real

    def state_py(self, s: float):
        """Scalar (Phi, u, v) at t0 + s as a list (plain Python)."""
        lam, V = self.reg.py[0], self.reg.py[1]
        yp = self.reg.particular_py(self.t0 + s)
        qe = [self.q[j] * cmath.exp(lam[j] * s) for j in range(3)]
        return [yp[k] + (V[k][0] * qe[0] + V[k][1] * qe[1] + V[k][2] * qe[2]).real for k in range(3)]

    def phi_scalar(self, s: float, order: int):
        """Scalar Phi^(order)(t0 + s) with cmath (the root finder's inner loop)."""
        t = (self.t0 + s) % 1.0
        w, wn = OMEGA, self.wn
        ew, en = cmath.exp(1j * w * t), cmath.exp(1j * wn * t)
        acc = 0j
        for lam, a in zip(self.lam_l, self.a0_l):
            acc += a * lam**order * cmath.exp(lam * s)
        acc += self.hw * ew * (1j * w) ** order + self.hn * en * (1j * wn) ** order
        return acc.real + (self.c0 if order == 0 else 0.0)

    def state(self, s):
        """(Phi, u, v) at local times s; shape (3,) + shape(s)."""
        s = np.asarray(s, float)
        ex = np.exp(np.multiply.outer(self.reg.lam, s))             # (3, ...)
        hom = np.real(np.tensordot(self.reg.V, self.q.reshape((3,) + (1,) * s.ndim) * ex, axes=1))
        return self.reg.particular(self.t0 + s) + hom


class FreeSegment:
    """Freeplay (B = 0) from (t0, Phi0, u0, v0), solved analytically.

    u' = -a u + 4 pi delta/(1+eta) + Re{G e^{i n w tau}}, G = gamma e^{i xi}/(1+eta);  v' = -b v:
    u = u_inf + Re{U e^{i n w tau}} + c_u e^{-a s}, U = G/(a + i n w), u_inf = 4 pi/(1+zeta);
    v = v0 e^{-b s};  Phi = Phi0 + int (u - v) ds + e(tau) - e(t0).  (derived from the shaft
    equations with B = 0; the brief's decay rates: X to 4 pi/(1+zeta) at delta(1+zeta)/(1+eta),
    Y to 0 at delta(1-zeta)/(1-eta).)
    """

    __slots__ = ("sys", "t0", "phi0", "u0", "v0", "uinf", "U", "cu", "wn", "a", "b", "eps", "base")

    def __init__(self, sys: ShaftSystem, t0: float, y0):
        self.sys, self.t0 = sys, t0
        self.phi0, self.u0, self.v0 = (float(x) for x in y0)
        self.a, self.b, self.wn, self.eps = sys.a, sys.b, sys.ripple_omega, sys.epsilon
        # a = 0 only when delta = 0, and then the mean torque vanishes too
        self.uinf = sys.torque / sys.ix / self.a if self.a > 0 else 0.0
        self.U = (sys.ripple / sys.ix) / (self.a + 1j * self.wn)
        e0 = complex(phase(self.wn, t0))
        self.cu = self.u0 - self.uinf - (self.U * e0).real
        # constant so that Phi(0) = Phi0: the harmonic and eccentric terms are taken relative to t0
        self.base = self.phi0 - (self.U * e0 / (1j * self.wn)).real - self.eps * math.cos(TWO_PI * (t0 % 1.0))

    def _uv(self, s):
        t = self.t0 + s
        u = self.uinf + np.real(self.U * phase(self.wn, t)) + self.cu * np.exp(-self.a * s)
        v = self.v0 * np.exp(-self.b * s)
        return u, v

    def phi_derivs(self, s):
        s = np.asarray(s, float)
        t = self.t0 + s
        en = phase(self.wn, t)
        ph = TWO_PI * np.mod(t, 1.0)
        p = (self.base + self.uinf * s + np.real(self.U * en / (1j * self.wn)) + self.eps * np.cos(ph)
             + self.cu * _phi1(self.a, s) - self.v0 * _phi1(self.b, s))
        ea, eb = np.exp(-self.a * s), np.exp(-self.b * s)
        d = (self.uinf + np.real(self.U * en) + self.cu * ea - self.v0 * eb
             - TWO_PI * self.eps * np.sin(ph))
        dd = (np.real(1j * self.wn * self.U * en) - self.a * self.cu * ea + self.b * self.v0 * eb
              - TWO_PI**2 * self.eps * np.cos(ph))
        return p, d, dd

    def phi_pair(self, s: float):
        """Scalar (Phi, Phi') at t0 + s in plain Python (the scan's inner loop)."""
        tf = (self.t0 + s) % 1.0
        ph = TWO_PI * tf
        a, b = self.a, self.b
        pa = -math.expm1(-a * s) / a if a > 0 else s
        pb = -math.expm1(-b * s) / b if b > 0 else s
        p = self.base + self.uinf * s + self.eps * math.cos(ph) + self.cu * pa - self.v0 * pb
        d = self.uinf + self.cu * (1.0 - a * pa) - self.v0 * (1.0 - b * pb) - TWO_PI * self.eps * math.sin(ph)
        if self.sys.gamma:
            en = cmath.exp(1j * self.wn * tf)
            p += (self.U * en / (1j * self.wn)).real
            d += (self.U * en).real
        return p, d

    def state_py(self, s: float):
        """Scalar (Phi, u, v) at t0 + s as a list (plain Python)."""
        u = self.uinf + self.cu * math.exp(-self.a * s)
        if self.sys.gamma:
            u += (self.U * cmath.exp(1j * self.wn * ((self.t0 + s) % 1.0))).real
        return [self.phi_scalar(s, 0), u, self.v0 * math.exp(-self.b * s)]

    def phi_scalar(self, s: float, order: int):
        """Scalar Phi^(order)(t0 + s) with math/cmath (the root finder's inner loop)."""
        t = (self.t0 + s) % 1.0
        en = cmath.exp(1j * self.wn * t)
        ph = TWO_PI * t
        a, b = self.a, self.b
        ea, eb = math.exp(-a * s), math.exp(-b * s)
        if order == 0:
            pa = -math.expm1(-a * s) / a if a > 0 else s
            pb = -math.expm1(-b * s) / b if b > 0 else s
            return (self.base + self.uinf * s + (self.U * en / (1j * self.wn)).real
                    + self.eps * math.cos(ph) + self.cu * pa - self.v0 * pb)
        if order == 1:
            return (self.uinf + (self.U * en).real + self.cu * ea - self.v0 * eb
                    - TWO_PI * self.eps * math.sin(ph))
        return ((1j * self.wn * self.U * en).real - a * self.cu * ea + b * self.v0 * eb
                - TWO_PI**2 * self.eps * math.cos(ph))

    def state(self, s):
        s = np.asarray(s, float)
        p, _, _ = self.phi_derivs(s)
        u, v = self._uv(s)
        return np.stack([p, u, v])
