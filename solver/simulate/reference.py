"""Independent reference integration with scipy ``solve_ivp`` (tests and benchmark only).

Integrates the paper's (6), written in (Phi, Psi, Z) and extended by the damping asymmetry
zeta and the ripple of (4)::

    Psi' + eta Z' = -delta Psi - delta zeta Z + 4 pi delta + e'' + delta e' - 2 kappa B(Phi) + R
    eta Psi' + Z' = -delta zeta Psi - delta Z + 4 pi delta + eta e'' + delta zeta e' + R

(derived: sum and difference of the shaft equations of ``model.py``; zeta = 0 gives (6)), with
R = gamma cos(2 pi n tau + xi). Regime by regime with terminal events at Phi = +-beta, so the
reference shares no code with :mod:`solver.simulate.finite`.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from .system import ShaftSystem


def _rhs(sys: ShaftSystem, regime: int):
    d, k, eta, zeta = sys.delta, sys.kappa, sys.eta, sys.zeta
    minv = np.linalg.inv(np.array([[1.0, eta], [eta, 1.0]]))
    beta, eps = sys.beta, sys.epsilon

    def f(t, y):
        phi, psi, z = y
        c, s = np.cos(2 * np.pi * t), np.sin(2 * np.pi * t)
        e1, e2 = -2 * np.pi * eps * s, -4 * np.pi**2 * eps * c            # e', e'' of (6)
        bb = (phi - regime * beta) if regime else 0.0                    # (1)
        rip = sys.gamma * np.cos(2 * np.pi * sys.n * t + sys.xi)          # (4)
        r1 = -d * psi - d * zeta * z + 4 * np.pi * d + e2 + d * e1 - 2 * k * bb + rip   # (6)
        r2 = -d * zeta * psi - d * z + 4 * np.pi * d + eta * e2 + d * zeta * e1 + rip   # (6)
        dpsi, dz = minv @ np.array([r1, r2])
        return [psi, dpsi, dz]

    return f


def reference_run(sys: ShaftSystem, t0: float, state0, t_end: float, rtol: float = 1e-12,
                  max_step: float | None = None):
    """Contact-change times, regimes entered and (Phi, Psi, Z) at each change, with DOP853.

    Returns (times, regimes, states, final_state).
    """
    beta = sys.beta
    wc = np.sqrt(2 * sys.kappa / (1 - sys.eta**2))
    if max_step is None:
        max_step = min(0.02, 2 * np.pi / wc / 20)
    phi, psi, _ = state0
    regime = 1 if phi > beta or (phi == beta and psi > 0) else (-1 if phi < -beta or (phi == -beta and psi < 0) else 0)
    y = np.array(state0, float)
    t = float(t0)
    atol = rtol * np.array([1e-3 * beta, 1e-3 * sys.reference_velocity, 1.0])
    times, regimes, states = [], [], []
    while t < t_end:
        if regime == 0:
            up = lambda tt, yy: yy[0] - beta  # noqa: E731
            up.terminal, up.direction = True, 1
            dn = lambda tt, yy: yy[0] + beta  # noqa: E731
            dn.terminal, dn.direction = True, -1
            events = [up, dn]
        else:
            ex = lambda tt, yy, r=regime: yy[0] - r * beta  # noqa: E731
            ex.terminal, ex.direction = True, -regime
            events = [ex]
        sol = solve_ivp(_rhs(sys, regime), (t, t_end), y, method="DOP853", rtol=rtol, atol=atol,
                        events=events, max_step=max_step)
        hit = [(te[0], i) for i, te in enumerate(sol.t_events) if len(te)]
        if not hit:
            return np.array(times), np.array(regimes), np.array(states).reshape(-1, 3), sol.y[:, -1]
        te, i = min(hit)
        y = sol.y_events[i][0].copy()
        t = float(te)
        regime = (1 if i == 0 else -1) if regime == 0 else 0
        y[0] = beta if y[0] > 0 else -beta
        times.append(t)
        regimes.append(regime)
        states.append(y.copy())
    return np.array(times), np.array(regimes), np.array(states).reshape(-1, 3), y
