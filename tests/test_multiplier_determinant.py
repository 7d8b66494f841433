"""The product of an orbit's multipliers against Liouville's formula, an independent check of
the analytic impact-map Jacobians (P(m,1,0): solver/orbits/pm10.py; P(1,1,1): p111.py).

Derived here. In flight the shafts decouple: theta_X'' = -lam_x theta_X' + const and
theta_Y'' = -lam_y theta_Y', lam_x = delta (1 + zeta)/(1 + eta), lam_y = delta (1 - zeta)/(1 - eta)
(solver/model.py), so the flow's Jacobian determinant over a time T is exp(-(lam_x + lam_y) T)
(Liouville: the trace of the velocity block is constant; the angles enter with unit
determinant). An impact with restitution 1 conserving momentum reflects the relative velocity:
its saltation matrix has |det| = |v_out / v_in| = 1 at the impact surface, and the section's
normal-velocity factors of consecutive impacts cancel around a cycle. Hence the product of the
three multipliers of a period-m orbit is exp(-(lam_x + lam_y) m), whatever its impacts, phase
or face. The stability code never uses this: it forms the Jacobian from the implicit-function
theorem on Phi(tau_1) = +-beta and takes its eigenvalues.

A consequence used in the README: a torus (complex pair on the unit circle) needs the real
multiplier to equal exp(-(lam_x + lam_y) m) < 1.
"""

import numpy as np

from solver.model import Model
from solver.orbits import p111_orbits_batch
from solver.orbits.pm10 import pm10_orbits


def _random_models(n, seed):
    rng = np.random.default_rng(seed)
    d = 10 ** rng.uniform(-3, -0.5, n)
    b = 10 ** rng.uniform(-5, -3, n)
    return Model(d, 10 ** rng.uniform(2, 6, n), b, b * 10 ** rng.uniform(-3, 1, n),
                 rng.uniform(-0.95, 0.95, n), rng.uniform(-0.95, 0.95, n))


def test_pm10_multiplier_product_is_the_flow_determinant():
    mods = _random_models(2000, 5)
    o = pm10_orbits(mods, m_max=4)
    mu = o.multipliers                                       # (design, m, phase, 3)
    lam = (mods.delta * (1 + mods.zeta) / (1 + mods.eta)
           + mods.delta * (1 - mods.zeta) / (1 - mods.eta))
    m = np.arange(1, 5)[None, :, None]
    expected = np.broadcast_to(np.exp(-lam[:, None, None] * m), mu.shape[:-1])
    have = np.isfinite(mu).all(-1)
    assert have.sum() > 2_500                                # orbits of both phases, every m
    prod = np.prod(mu[have], -1)
    assert np.max(np.abs(prod.imag)) < 1e-12
    assert np.max(np.abs(prod.real / expected[have] - 1)) < 1e-9
    # complex pairs occur, so the check covers them too
    pair = (np.abs(mu.imag) > 1e-12).any(-1) & have
    assert pair.sum() > 500


def test_p111_multiplier_product_is_the_flow_determinant():
    mods = _random_models(300, 6)
    lam = (mods.delta * (1 + mods.zeta) / (1 + mods.eta)
           + mods.delta * (1 - mods.zeta) / (1 - mods.eta))
    checked = 0
    for i, orbs in enumerate(p111_orbits_batch(mods)):
        for o in orbs:
            mu = np.asarray(o["multipliers"], complex)
            if mu.size != 3 or not np.isfinite(mu).all():
                continue
            assert abs(np.prod(mu) / np.exp(-lam[i]) - 1) < 1e-8, (i, o)
            checked += 1
    assert checked > 100
