"""solver.boundaries.conditions: each defining condition agrees with the orbit solver's own flags
and multipliers, and its zero is the event it names."""

from __future__ import annotations

import numpy as np

from solver.boundaries import conditions as C
from solver.model import Model
from solver.orbits import p111_orbits, pm10_orbits
from solver.plc import epsilon_crit


def _random_models(n, seed):
    rng = np.random.default_rng(seed)
    return Model(10 ** rng.uniform(-5, -3, n), 10 ** rng.uniform(2, 5, n), 10 ** rng.uniform(-5, -3, n),
                 10 ** rng.uniform(-8, -3, n), rng.uniform(-0.6, 0.6, n), rng.uniform(-0.6, 0.6, n))


def test_pm10_conditions_signs_are_the_orbit_solvers_flags():
    """On 2000 random models: exists, admissible and stable from the signs of the conditions equal
    pm10_orbits' flags exactly, and the multipliers are the same numbers."""
    mm = _random_models(2000, 1)
    ref = pm10_orbits(mm, m_max=4)
    c = C.pm10_conditions(mm, 4)
    assert np.array_equal(c.exists, ref.exists)
    assert np.array_equal(np.broadcast_to(c.existence[..., None] >= 0, c.exists.shape), c.exists)
    assert np.array_equal(c.admissible, ref.admissible)
    assert np.array_equal(c.admissible & c.stable, ref.stable)
    np.testing.assert_array_equal(c.multipliers[c.exists], ref.multipliers[ref.exists])
    ex = c.exists
    # the three products from the multipliers: their signs say where each real multiplier sits
    lam = c.multipliers[ex]
    real = np.abs(lam.imag) < 1e-12
    below_m1 = np.sum(real & (lam.real < -1), axis=-1)
    above_p1 = np.sum(real & (lam.real > 1), axis=-1)
    assert np.array_equal(c.period_doubling[ex] > 0, below_m1 % 2 == 0)
    assert np.array_equal(c.fold[ex] > 0, above_p1 % 2 == 0)


def test_pm10_existence_fold_is_explicit_on_the_epsilon_axis():
    """(18): the orbits exist just above epsilon = |rhs_m| and not just below (1e-12 relative)."""
    mm = _random_models(200, 2)
    fe = C.pm10_fold_epsilon(mm, 4)
    for f, want in ((1 + 1e-12, True), (1 - 1e-12, False)):
        m2 = Model(mm.delta[:, None], mm.kappa[:, None], mm.beta[:, None], fe * f, mm.eta[:, None],
                   mm.zeta[:, None])
        ref = pm10_orbits(m2, m_max=4, stability=False)
        for j in range(4):
            assert np.all(ref.exists[:, j, j, 0] == want)


def test_torus_condition_equals_pair_product_and_coefficients():
    """1 - b + a c - c^2 = prod_{i<j}(1 - l_i l_j) on random real 3 x 3 matrices (a, b, c from the
    matrix itself: -trace, principal minors, -det); it vanishes for a complex pair on the unit
    circle and for a real reciprocal pair (which events.py discards)."""
    rng = np.random.default_rng(3)
    jac = rng.normal(size=(500, 3, 3))
    a = -np.trace(jac, axis1=1, axis2=2)
    b = (jac[:, 0, 0] * jac[:, 1, 1] - jac[:, 0, 1] * jac[:, 1, 0]
         + jac[:, 0, 0] * jac[:, 2, 2] - jac[:, 0, 2] * jac[:, 2, 0]
         + jac[:, 1, 1] * jac[:, 2, 2] - jac[:, 1, 2] * jac[:, 2, 1])
    c = -np.linalg.det(jac)
    ev = np.linalg.eigvals(jac)
    np.testing.assert_allclose(C.torus_from_coefficients(a, b, c), C.multiplier_conditions(ev)["torus"],
                               rtol=1e-9, atol=1e-9)
    for th, r in ((0.3, 0.5), (2.0, -0.9), (1e-3, 0.999)):
        rot = np.array([[np.cos(th), -np.sin(th), 0], [np.sin(th), np.cos(th), 0], [0, 0, r]])
        p = rng.normal(size=(3, 3))
        j = p @ rot @ np.linalg.inv(p)
        a, c = -np.trace(j), -np.linalg.det(j)
        b = 0.5 * (np.trace(j) ** 2 - np.trace(j @ j))
        assert abs(C.torus_from_coefficients(a, b, c)) < 1e-12 * (1 + abs(a) + abs(b)) ** 2
        assert abs(1 + r * r - 2 * r * np.cos(th)) > 1e-7   # the other factors are not zero
    assert abs(C.multiplier_conditions(np.array([2.0, 0.5, 0.3]))["torus"]) < 1e-15


def test_plc_condition_zero_at_epsilon_crit():
    mm = _random_models(100, 4)
    ec = epsilon_crit(mm)
    for f, sign in ((1 - 1e-12, 1), (1 + 1e-12, -1)):
        m2 = Model(mm.delta, mm.kappa, mm.beta, ec * f, mm.eta, mm.zeta)
        assert np.all(np.sign(C.plc(m2)) == sign)


def test_p111_conditions_reproduce_the_orbit_solver():
    """At every P(1,1,1) orbit p111_orbits finds: both residuals vanish (1e-8 of beta + eps: the residual form's rounding, below),
    the face conditions' signs give its admissible flag, the multipliers are its multipliers, and
    the fold determinant is non-zero (the orbits are not at a fold)."""
    for mod in (Model(1e-4, 1e3, 1e-4, 2e-5, 0.2), Model(0.02, 1e3, 0.02, 0.03, 0.0),
                Model(3e-4, 1e3, 1e-4, 1e-4, -0.3, 0.1)):
        orbits = p111_orbits(mod)
        assert orbits
        for o in orbits:
            sa = o["sigma_a"]
            ua = (o["sigma_b"] - sa) % 1.0
            res = C.p111_residuals(mod, sa, ua)
            # 1e-8, not 1e-10: this independent residual form (the double-precision cycle, whose
            # fixed point divides by a determinant of order delta^2 formed by subtraction) rounds
            # to ~ulp / delta^2 of beta + eps (~2e-9 at delta = 3e-4, eta = -0.3, zeta = 0.1).
            # The roots themselves are exact: within 1e-16 rev of the 40-digit roots
            # (tests/test_p111_certified.py::test_certified_roots_are_exact_roots).
            assert np.max(np.abs(res)) < 1e-8 * (mod.beta + mod.epsilon)
            c = C.p111_conditions(mod, np.array([sa]), np.array([ua]))
            assert bool(c["admissible"][0]) == o["admissible"]
            np.testing.assert_allclose(c["multipliers"][0], o["multipliers"], rtol=1e-7, atol=1e-9)
            assert C.p111_fold(mod, sa, ua) != 0
