"""Independent reference for the impacting model: scipy's solve_ivp on the (6)-form ODE.

Shares no code with solver/: the free flight is integrated numerically in (Phi, Psi, Z) with the
damping asymmetry zeta included (model.py's shaft equations, summed and subtracted), and impacts
are events at Phi = +-beta where Psi -> -r Psi and Z + eta Psi is kept ((16), (28), (29)).
"""

import numpy as np
from scipy.integrate import solve_ivp


def simulate_impacts(model, tau0, phi0, psi0, z0, n_impacts, r=1.0, rtol=1e-13, max_step=0.05,
                     horizon=200.0):
    """Return a list of (tau, face, psi_pre) for the next n_impacts impacts."""
    d, b, e = float(model.delta), float(model.beta), float(model.epsilon)
    eta, zeta = float(model.eta), float(model.zeta)
    w = 2 * np.pi
    minv = np.linalg.inv(np.array([[1.0, eta], [eta, 1.0]]))

    def rhs(t, s):
        _, psi, z = s
        ep = -w * e * np.sin(w * t)
        epp = -w * w * e * np.cos(w * t)
        f1 = -d * psi - d * zeta * z + 4 * np.pi * d + epp + d * ep
        f2 = -d * z - d * zeta * (psi - ep) + 4 * np.pi * d + eta * epp
        acc = minv @ np.array([f1, f2])
        return [psi, acc[0], acc[1]]

    def top(t, s):
        return s[0] - b

    def bottom(t, s):
        return s[0] + b

    top.terminal, top.direction = True, 1
    bottom.terminal, bottom.direction = True, -1
    t, s = float(tau0), np.array([phi0, psi0, z0], float)
    out = []
    for _ in range(n_impacts):
        sol = solve_ivp(rhs, (t, t + horizon), s, method="DOP853", rtol=rtol, atol=1e-16,
                        events=[top, bottom], max_step=max_step)
        hits = [(sol.t_events[k][0], k) for k in (0, 1) if sol.t_events[k].size]
        if not hits:
            break
        t, k = min(hits)
        s = sol.y_events[k][0].copy()
        face = 1 if k == 0 else -1
        psi_pre = s[1]
        zc = s[2] + eta * s[1]
        s[1] = -r * psi_pre
        s[2] = zc - eta * s[1]
        s[0] = face * b
        out.append((t, face, psi_pre))
    return out
