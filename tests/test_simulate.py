"""Tests of solver/simulate/: exact event-driven simulation, classification, basins.

Equation numbers are the paper's. Known cases are constructed here from first principles
(closed-form flights of the 1-dof freeplay equation), not taken from solver.orbits.
"""

from __future__ import annotations

import numpy as np
import pytest

from solver.errors import DomainError
from solver.model import Model
from solver.plc import amplitude_ratio, epsilon_crit, epsilon_crit_stiff_limit, mean_gap
from solver.simulate import (CAPS, WallClockExceeded, basins, classify_impacts, initial_state,
                             simulate)
from solver.simulate.finite import integrate_finite
from solver.simulate.impact import integrate_impact
from solver.simulate.reference import reference_run
from solver.simulate.system import ShaftSystem

TWO_PI = 2 * np.pi


def g_coth(x):
    """g(x) = x coth x - 1, the combination in (18)."""
    return x / np.tanh(x) - 1.0


def p_m10_start(delta, epsilon, m, phase):
    """Impact phase sigma and speed v of the P(m,1,0) orbit of (18) for eta = zeta = 0.

    (18) at eta = 0: sin(2 pi sigma) = -2 g(m delta/2)/epsilon; in phase sigma near 0, out of
    phase near 1/2, (19). The speed v = 2 pi m delta follows from (14)-(15) (integrate the
    flight Psi' = -delta Psi + 4 pi delta + e'' + delta e' over m revolutions).
    """
    arg = -2 * g_coth(m * delta / 2) / epsilon
    s = np.arcsin(arg) / TWO_PI
    sigma = s % 1.0 if phase == "in" else 0.5 - s
    return sigma, TWO_PI * m * delta


# ------------------------------------------------------------------------------------------
# 1. exact integration against solve_ivp of (6)

SOLVE_IVP_CASES = [
    # (label, ShaftSystem kwargs, start (phi/beta, psi, z), revolutions)
    ("1dof rattle", dict(delta=1e-2, kappa=1e3, beta=1e-3, epsilon=2e-3), (0.5, -0.01, 4 * np.pi), 5),
    ("1dof zeta=eta", dict(delta=1e-2, kappa=1e3, beta=1e-3, epsilon=2e-3, eta=0.3, zeta=0.3), (0.0, 0.02, 4 * np.pi), 5),
    ("2dof eta", dict(delta=1e-2, kappa=1e2, beta=1e-3, epsilon=2e-3, eta=0.3), (0.5, -0.01, 4 * np.pi), 5),
    ("2dof negative eta", dict(delta=2e-2, kappa=5e2, beta=1e-3, epsilon=3e-3, eta=-0.4), (-0.2, 0.0, 4 * np.pi), 5),
    ("general", dict(delta=1e-2, kappa=3e2, beta=1e-3, epsilon=3e-3, eta=0.2, zeta=-0.4), (0.9, 0.005, 4 * np.pi + 0.01), 5),
    ("ripple", dict(delta=1e-2, kappa=3e2, beta=1e-3, epsilon=3e-3, eta=0.2, zeta=-0.4, gamma=0.05, n=3, xi=0.3), (0.5, -0.01, 4 * np.pi), 5),
    ("torque reversal", dict(delta=1e-2, kappa=1e3, beta=1e-3, epsilon=1e-3), (0.0, 0.05, 4 * np.pi), 4),
    ("stiff", dict(delta=1e-2, kappa=1e4, beta=1e-3, epsilon=2e-3), (0.5, -0.01, 4 * np.pi), 3),
    ("soft, slow mesh", dict(delta=5e-2, kappa=20.0, beta=1e-3, epsilon=5e-3, eta=0.1), (0.0, 0.01, 4 * np.pi), 5),
    ("start in contact", dict(delta=1e-2, kappa=1e3, beta=1e-3, epsilon=4e-3), (1.01, 0.0, 4 * np.pi), 5),
    ("start Y drives X", dict(delta=1e-2, kappa=1e3, beta=1e-3, epsilon=2e-3, eta=0.2, zeta=0.1), (-1.02, -0.01, 4 * np.pi), 5),
    ("pump scale", dict(delta=1e-4, kappa=1e3, beta=1e-4, epsilon=1e-4), (0.0, 0.0, 4 * np.pi), 6),
]


@pytest.mark.parametrize("label, kw, start, revs", SOLVE_IVP_CASES, ids=[c[0] for c in SOLVE_IVP_CASES])
def test_exact_matches_solve_ivp_of_form_6(label, kw, start, revs):
    """Contact-change times to 1e-8 rev and states to 1e-8 (Phi / beta, Psi / v_ref, Z) vs DOP853
    on (6) in (Phi, Psi, Z) (extended by zeta and the ripple of (4)); events at +-beta."""
    sys = ShaftSystem(**kw)
    state0 = (start[0] * sys.beta, start[1], start[2])
    run = integrate_finite(sys, 0.0, state0, revs)
    t_ref, r_ref, s_ref, final_ref = reference_run(sys, 0.0, state0, revs, rtol=1e-12)
    assert len(run.change_times) == len(t_ref) >= 3
    np.testing.assert_array_equal(run.change_regimes, r_ref)
    np.testing.assert_allclose(run.change_times, t_ref, rtol=0, atol=1e-8)
    scale = np.array([sys.beta, sys.reference_velocity, 1.0])
    np.testing.assert_allclose(run.change_states / scale, s_ref / scale, rtol=0, atol=1e-8)
    np.testing.assert_allclose(run.final_state / scale, final_ref / scale, rtol=0, atol=1e-8)


def test_plc_initial_state_is_the_exact_steady_state():
    """The "plc" start reproduces plc.py: mean Phi - beta = mean_gap, harmonic amplitude
    |U| = amplitude_ratio * epsilon (derived steady state of section 2), to 1e-9 relative."""
    m = Model(1e-2, 1e3, 1e-3, 2e-3, eta=0.3, zeta=-0.2)
    res = simulate(m, "finite", "plc", periods=1, points=4001)
    phi = res.series.phi[:-1]
    assert res.attractor.type == "PLC"
    np.testing.assert_allclose(phi.mean() - m.beta, mean_gap(m), rtol=1e-9)
    np.testing.assert_allclose(0.5 * (phi.max() - phi.min()), amplitude_ratio(m) * m.epsilon, rtol=1e-6)


@pytest.mark.parametrize("eta, zeta", [(0.0, 0.0), (0.4, 0.0), (0.3, -0.5)])
def test_plc_start_below_eps_crit_stays_in_contact(eta, zeta):
    """(7)/(10) exact: at 0.99 epsilon_crit the PLC start never loses contact in 200 revolutions
    (attractor PLC); at 1.01 epsilon_crit it loses contact within the first revolution."""
    base = Model(1e-2, 1e3, 1e-3, 0.0, eta=eta, zeta=zeta)
    ec = float(epsilon_crit(base))
    quiet = simulate(Model(1e-2, 1e3, 1e-3, 0.99 * ec, eta, zeta), "finite", "plc", periods=200, points=10)
    assert quiet.attractor.type == "PLC" and quiet.impact_times.size == 0
    loud = simulate(Model(1e-2, 1e3, 1e-3, 1.01 * ec, eta, zeta), "finite", "plc", periods=5, points=10)
    assert loud.attractor.fraction_out_of_contact > 0
    assert loud.impact_times.size > 0 and loud.impact_times[0] < 1.0


def test_rigid_plc_threshold():
    """The impacting model's stuck state (rigid PLC) survives below epsilon_crit_stiff_limit and
    separates above it (the kappa -> infinity limit of (7), plc.epsilon_crit_stiff_limit)."""
    base = Model(1e-2, 1e3, 1e-2, 0.0, eta=0.2, zeta=0.1)
    ec = float(epsilon_crit_stiff_limit(base))
    quiet = simulate(Model(1e-2, 1e3, 1e-2, 0.99 * ec, 0.2, 0.1), "impact", "plc", periods=50, points=10)
    assert quiet.attractor.type == "PLC"
    loud = simulate(Model(1e-2, 1e3, 1e-2, 1.01 * ec, 0.2, 0.1), "impact", "plc", periods=3, points=10)
    assert loud.attractor.type != "PLC" and loud.attractor.fraction_out_of_contact > 0


# ------------------------------------------------------------------------------------------
# 2. rattle orbits constructed from (18)

@pytest.mark.parametrize("phase", ["in", "out"])
def test_p110_orbit_from_eq18_is_reproduced(phase):
    """Started exactly on the P(1,1,0) orbit of (18) (post-impact state (14): Phi = beta,
    Psi = -v, Z = 4 pi), the impacting model hits +beta at sigma + k to 1e-8 and at speed
    v = 2 pi delta to 1e-8 relative, for 8 periods (the out-of-phase orbit is unstable, so a
    longer exact run would leave it by round-off growth)."""
    d, eps, beta = 1e-2, 1e-3, 1e-2
    sigma, v = p_m10_start(d, eps, 1, phase)
    res = simulate(Model(d, 1e3, beta, eps), "impact", {"phi": beta, "psi": -v, "z": 4 * np.pi},
                   periods=8, tau0=sigma, points=10)
    # the 8th impact falls on the end of the window, sigma + 8, and may land either side of it
    n = res.impact_times.size
    assert n in (7, 8)
    np.testing.assert_allclose(res.impact_times - sigma, np.arange(1, n + 1), rtol=0, atol=1e-8)
    np.testing.assert_allclose(res.impact_velocities, v, rtol=1e-8)
    assert np.all(res.impact_faces == 1)
    assert res.attractor.type == "P(1,1,0)"


def test_p110_stability_by_perturbation():
    """Stability of the two P(1,1,0) orbits of (18)-(19) by simulation (delta = 1e-2,
    epsilon = 1e-3, beta = 1e-2): the in-phase orbit perturbed by 1e-7 in Psi stays within
    1e-6 rev of sigma + k for 300 periods (stable); the out-of-phase orbit perturbed by 1e-9
    leaves (impact-time error > 1e-2 within 40 periods). This is the opposite of the paper's
    remark in section 3.2 (see the findings in solver/simulate/'s docstring)."""
    d, eps, beta = 1e-2, 1e-3, 1e-2
    sys = ShaftSystem(d, 1e3, beta, eps)
    sig, v = p_m10_start(d, eps, 1, "in")
    run = integrate_impact(sys, sig, beta, -v * (1 + 1e-7), 4 * np.pi, 0, sig + 300.5, 0.0, ring=400)
    t = run.ring_t[0][np.isfinite(run.ring_t[0])]
    assert t.size == 300
    assert np.max(np.abs(t - sig - np.arange(1, 301))) < 1e-6
    sig, v = p_m10_start(d, eps, 1, "out")
    run = integrate_impact(sys, sig, beta, -v * (1 + 1e-9), 4 * np.pi, 0, sig + 40.5, 0.0, ring=400)
    t = run.ring_t[0][np.isfinite(run.ring_t[0])]
    k = np.arange(1, t.size + 1)
    assert t.size != 40 or np.max(np.abs(t - sig - k)) > 1e-2


def test_finite_stiffness_confirms_p110_stability():
    """The same verdicts with the finite-stiffness model at kappa = 1e7 (independent code): the
    in-phase start keeps one impact per revolution near sigma + k (within 1e-3) for 30
    revolutions; the out-of-phase start departs (an impact time off by > 1e-2)."""
    d, eps, beta = 1e-2, 1e-3, 1e-2
    m = Model(d, 1e7, beta, eps)
    sig, v = p_m10_start(d, eps, 1, "in")
    res = simulate(m, "finite", {"phi": beta, "psi": -v}, periods=30, tau0=sig, points=10)
    assert res.impact_times.size == 30
    assert np.max(np.abs(res.impact_times - sig - np.arange(1, 31))) < 1e-3
    sig, v = p_m10_start(d, eps, 1, "out")
    res = simulate(m, "finite", {"phi": beta, "psi": -v}, periods=30, tau0=sig, points=10)
    n = min(res.impact_times.size, 30)
    assert res.impact_times.size != 30 or np.max(np.abs(res.impact_times[:n] - sig - np.arange(1, n + 1))) > 1e-2


def test_stiff_limit_finite_impacts_approach_impacting_model():
    """As kappa grows, a finite-stiffness contact becomes an impact: from the P(1,1,0) post-impact
    state of (18), the contact lasts pi / omega_c (omega_c = sqrt(2 kappa)) to within 5% and
    shrinks like kappa^-1/2, the exit speed tends to the entry speed reversed (Newton's law (27)
    with r = 1) and the next entry tends to the rigid impact at sigma + 2."""
    d, eps, beta = 1e-2, 1e-3, 1e-2
    sigma, v = p_m10_start(d, eps, 1, "in")
    durations, reversal, timing = [], [], []
    for kappa in (1e3, 1e4, 1e5, 1e6):
        sys = ShaftSystem(d, kappa, beta, eps)
        run = integrate_finite(sys, sigma, (beta, -v, 4 * np.pi), sigma + 2.2)
        t, reg, st = run.change_times, run.change_regimes, run.change_states
        assert list(reg[:3]) == [1, 0, 1]
        durations.append(t[1] - t[0])
        reversal.append(abs(st[1, 1] / st[0, 1] + 1.0))
        timing.append(abs(t[2] - (sigma + 2.0)))
        np.testing.assert_allclose((t[1] - t[0]) * sys.contact_frequency / np.pi, 1.0, atol=0.05)
    durations, reversal, timing = map(np.array, (durations, reversal, timing))
    np.testing.assert_allclose(durations[:-1] / durations[1:], np.sqrt(10), rtol=0.05)
    assert np.all(np.diff(reversal) < 0) and reversal[-1] < 1e-3
    assert np.all(np.diff(timing) < 0) and timing[-1] < 1e-3


# ------------------------------------------------------------------------------------------
# 3. classification on cases known by construction

def test_classification_plc_both_models():
    """Below epsilon_crit the "plc" start is classified PLC in both models (section 2)."""
    m = Model(1e-2, 1e3, 1e-2, 1e-3)
    for stiffness in ("finite", "impact"):
        att = simulate(m, stiffness, "plc", periods=20, transient_periods=5, points=10).attractor
        assert att.type == "PLC" and att.impacts_per_revolution == 0
        assert att.fraction_out_of_contact == 0


def test_classification_p110_p210():
    """Exact starts of the in-phase P(1,1,0) and P(2,1,0) orbits of (18) are classified as such,
    with impact speeds 2 pi m delta (to 1e-8) and m impacts... one per period on +beta."""
    d, eps = 1e-2, 1e-3
    for m_per, beta in ((1, 1e-2), (2, 5e-2)):
        sigma, v = p_m10_start(d, eps, m_per, "in")
        res = simulate(Model(d, 1e3, beta, eps), "impact", {"phi": beta, "psi": -v},
                       periods=8, tau0=sigma, points=10)
        att = res.attractor
        assert att.type == f"P({m_per},1,0)" and att.m == m_per
        assert (att.impacts_per_period_plus, att.impacts_per_period_minus) == (1, 0)
        np.testing.assert_allclose(att.max_impact_velocity, v, rtol=1e-8)
        # 8 / m impacts in the 8 revolutions, the last one on the window's end (either side)
        assert round(att.impacts_per_revolution * 8) in (8 // m_per - 1, 8 // m_per)


def test_classification_p111_constructed():
    """A P(1,1,1) orbit by construction: with delta = 0 and epsilon = 0 the flight has constant
    Psi, so leaving +beta at Psi = -4 beta the teeth reach -beta after 1/2 revolution, reflect
    ((27), r = 1) and return to +beta after one revolution. Classified P(1,1,1), impacts on
    alternate faces at k/2 to 1e-12. (With damping and no forcing no such orbit exists: the
    flight loses energy that nothing restores.)"""
    beta = 1e-2
    sys = ShaftSystem(0.0, 1e3, beta, 0.0)
    res = simulate(sys, "impact", {"phi": beta, "psi": -4 * beta}, periods=6, points=10)
    assert res.attractor.type == "P(1,1,1)"
    assert (res.attractor.impacts_per_period_plus, res.attractor.impacts_per_period_minus) == (1, 1)
    n = res.impact_times.size
    np.testing.assert_allclose(res.impact_times, 0.5 * np.arange(1, n + 1), atol=1e-12)
    np.testing.assert_array_equal(res.impact_faces, np.where(np.arange(1, n + 1) % 2, -1, 1))


def test_classify_impacts_synthetic():
    """Periodicity detection: P(2,1,0), P(1,2,1), and an aperiodic sequence -> None."""
    t = 0.3 + 2.0 * np.arange(10)
    assert classify_impacts(t, np.ones(10), np.ones(10), 20.0) == (2, 1, 0)
    t = np.sort(np.concatenate([k + np.array([0.1, 0.2, 0.7]) for k in range(10)]))
    f = np.tile([1, 1, -1], 10)
    assert classify_impacts(t, f, np.ones(30), 10.0) == (1, 2, 1)
    rng = np.random.default_rng(1)
    t = np.sort(rng.uniform(0, 20, 40))
    assert classify_impacts(t, np.ones(40), rng.uniform(size=40), 20.0) is None


# ------------------------------------------------------------------------------------------
# 4. energy

def test_energy_conserved_without_forcing_and_damping():
    """delta = 0, epsilon = 0: the impacting model with r = 1 keeps the kinetic energy
    (1+eta) u^2/2 + (1-eta) v^2/2 and the momentum (1+eta) u + (1-eta) v ((16), (28), (29))
    to 1e-13 relative through many impacts; the finite model keeps kinetic + mesh energy."""
    sys = ShaftSystem(0.0, 1e3, 1e-2, 0.0, eta=0.3)
    state0 = (0.0, 0.7, 4 * np.pi)
    res = simulate(sys, "impact", {"phi": 0.0, "psi": 0.7}, periods=5, points=200)
    assert res.impact_times.size > 50
    ph, u, v = sys.to_uv(res.series.tau, res.series.phi, res.series.psi, res.series.z)
    e = sys.energy(ph, u, v, finite=False)
    mom = (1 + sys.eta) * u + (1 - sys.eta) * v
    np.testing.assert_allclose(e, e[0], rtol=1e-13)
    np.testing.assert_allclose(mom, mom[0], rtol=1e-13)
    run = integrate_finite(sys, 0.0, state0, 5.0, probes=np.linspace(0, 5, 500))
    ps = run.probe_states
    ph, u, v = sys.to_uv(np.linspace(0, 5, 500), ps[:, 0], ps[:, 1], ps[:, 2])
    e = sys.energy(ph, u, v, finite=True)
    assert run.change_times.size > 50
    np.testing.assert_allclose(e, e[0], rtol=1e-11)


def test_impact_energy_loss_matches_formula():
    """delta = 0, epsilon = 0, r = 0.6, eta = 0.3: each impact removes
    (1 - eta^2)(1 - r^2) Psi_pre^2 / 4 of kinetic energy (derived in simulate_impact), and the
    reported dissipation equals the drop of kinetic energy, to 1e-12 relative."""
    r, eta = 0.6, 0.3
    sys = ShaftSystem(0.0, 1e3, 1e-2, 0.0, eta=eta)
    res = simulate(sys, "impact", {"phi": 0.0, "psi": 0.5}, periods=2, points=2, restitution=r,
                   stick_velocity=1e-12, chatter_cap=10_000)
    v = res.impact_velocities
    assert v.size >= 3
    np.testing.assert_allclose(v[1:] / v[:-1], r, rtol=1e-12)
    ph0, u0, v0 = sys.to_uv(0.0, 0.0, 0.5, 4 * np.pi)
    _, phi1, psi1, z1 = res.final
    _, u1, v1 = sys.to_uv(res.final[0], phi1, psi1, z1)
    drop = sys.energy(0, u0, v0, False) - sys.energy(0, u1, v1, False)
    formula = np.sum((1 - eta**2) * (1 - r**2) * v**2 / 4)
    np.testing.assert_allclose(drop, formula, rtol=1e-12)
    np.testing.assert_allclose(res.attractor.energy_dissipated_per_revolution * 2, formula, rtol=1e-12)


def test_chatter_with_restitution_below_one_sticks():
    """r < 1 below epsilon_crit: impacts accumulate at +beta (chatter) and the gears stick, so
    the run ends in the rigid PLC state instead of hanging."""
    m = Model(1e-2, 1e3, 1e-2, 1e-3)
    res = simulate(m, "impact", {"phi": 0.0, "psi": 0.05}, periods=10, transient_periods=20,
                   restitution=0.7, points=10)
    assert res.attractor.type == "PLC"


# ------------------------------------------------------------------------------------------
# 5. series, caps, guards, basins

def test_series_is_downsampled_over_the_window():
    m = Model(1e-2, 1e3, 1e-2, 1e-3)
    res = simulate(m, "impact", {"phi": 0.0, "psi": 0.05}, periods=10, transient_periods=5, points=101)
    assert res.series.tau.shape == (101,)
    np.testing.assert_allclose(res.series.tau[[0, -1]], [5.0, 15.0])
    assert np.all(np.abs(res.series.phi) <= m.beta * (1 + 1e-12))


@pytest.mark.parametrize("kwargs, quantity", [
    (dict(periods=CAPS["revolutions"] + 1), "periods"),
    (dict(periods=10, transient_periods=CAPS["revolutions"]), "periods"),
    (dict(points=CAPS["points"] + 1), "points"),
    (dict(points=1), "points"),
    (dict(restitution=0.0), "restitution"),
    (dict(restitution=1.5), "restitution"),
    (dict(stiffness="rigid"), "stiffness"),
    (dict(initial="silent"), "initial"),
    (dict(initial={"phi": 1.0}), "initial"),
    (dict(stiffness="impact", initial={"phi": 1.0, "psi": 0.0}), "initial.phi"),
    (dict(periods=2.5), "periods"),
    (dict(wall_seconds=1e6), "wall_seconds"),
])
def test_simulate_caps_raise_domain_error(kwargs, quantity):
    m = Model(1e-2, 1e3, 1e-2, 1e-3)
    with pytest.raises(DomainError) as err:
        simulate(m, **kwargs)
    assert err.value.quantity == quantity


def test_finite_model_cycle_cap():
    """The finite model's cost grows with the mesh frequency: revolutions x cycles are capped."""
    with pytest.raises(DomainError):
        simulate(Model(1e-2, 1e12, 1e-2, 1e-3), "finite", periods=10_000)


def test_basin_caps_raise_domain_error():
    m = Model(1e-2, 1e3, 1e-2, 1e-3)
    with pytest.raises(DomainError):
        basins(m, n_phi=300, n_psi=300)
    with pytest.raises(DomainError):
        basins(m, phi_range=(-1.0, 1.0))
    with pytest.raises(DomainError) as err:     # 4.4e8 start-revolutions > CAPS["basin_work"]
        basins(m, n_phi=200, n_psi=200, periods=5_000, transient_periods=6_000)
    assert err.value.quantity == "n_phi * n_psi * revolutions"
    with pytest.raises(DomainError) as err:     # a start's budget
        basins(m, n_phi=2, n_psi=2, periods=10_000, transient_periods=10_001)
    assert err.value.quantity == "periods"
    with pytest.raises(DomainError) as err:
        basins(m, stiffness="rigid")
    assert err.value.quantity == "stiffness"
    with pytest.raises(DomainError) as err:     # finite model: mesh cycles count too
        basins(Model(1e-2, 1e8, 1e-2, 1e-3), stiffness="finite")
    assert err.value.quantity == "n_phi * n_psi * revolutions"


def test_wall_clock_guard():
    m = Model(1e-2, 1e3, 1e-2, 1e-2)
    with pytest.raises(WallClockExceeded):
        simulate(m, "finite", {"phi": 0.0, "psi": 0.0}, periods=50_000, wall_seconds=0.05)
    # one contact segment without any contact change (silent, stiff mesh: ~1e8 scan steps): the
    # compiled loop returns after each chunk of scan steps, so the guard still fires
    with pytest.raises(WallClockExceeded):
        simulate(Model(1e-2, 1e6, 1e-2, 1e-4), "finite", "plc", periods=50_000, wall_seconds=0.05)
    with pytest.raises(WallClockExceeded):
        basins(m, n_phi=50, n_psi=50, periods=100, transient_periods=5000, wall_seconds=0.05)
    with pytest.raises(WallClockExceeded):
        basins(m, n_phi=20, n_psi=20, periods=100, transient_periods=5000, wall_seconds=0.05,
               stiffness="finite", workers=2)


def test_basins_agree_with_single_simulations(monkeypatch):
    """Each grid start of the basin run gets the class a single simulate() gives it, and
    sharing the starts among 2 threads (prange) or 2 processes changes nothing. Basin stability
    is the PLC fraction."""
    import solver.simulate.basin_maps as simulate_module

    m = Model(2e-2, 1e3, 2e-2, 2e-3)
    kw = dict(n_phi=4, n_psi=4, periods=20, transient_periods=300, period_tol=1e-5)
    b1 = basins(m, **kw)
    b2 = basins(m, workers=2, **kw)
    np.testing.assert_array_equal(b1.types, b2.types)
    np.testing.assert_array_equal(b1.max_impact_velocity, b2.max_impact_velocity)
    monkeypatch.setattr(simulate_module, "BASIN_PARALLEL", "processes")
    b3 = basins(m, workers=2, **kw)
    np.testing.assert_array_equal(b1.types, b3.types)
    np.testing.assert_array_equal(b1.max_impact_velocity, b3.max_impact_velocity)
    assert b1.basin_stability == pytest.approx(np.mean(b1.types == "PLC"))
    for i, j in ((0, 0), (1, 2), (3, 3), (2, 1)):
        res = simulate(m, "impact", {"phi": b1.phi[j], "psi": b1.psi[i]}, periods=20,
                       transient_periods=300, points=2, period_tol=1e-5)
        assert res.attractor.type == b1.types[i, j]


def test_initial_state_validation_and_plc_rigid_state():
    sys = ShaftSystem(1e-2, 1e3, 1e-2, 1e-3)
    (phi, psi, z), mode = initial_state(sys, "impact", "plc")
    assert (phi, psi, mode) == (sys.beta, 0.0, 1)
    np.testing.assert_allclose(z, 4 * np.pi, rtol=1e-3)


# ------------------------------------------------------------------------------------------
# 6. compiled loops against their plain-Python / numpy references

@pytest.mark.parametrize("label", ["2dof negative eta", "ripple", "start Y drives X"])
def test_compiled_finite_matches_python_reference(label):
    """The compiled event loop (solver.simulate.finite_kernel) reproduces the plain-Python loop it replaced
    (same mathematics): contact changes, their states, probes and the final state to 1e-12."""
    from solver.simulate.finite import integrate_finite_python

    _, kw, start, revs = next(c for c in SOLVE_IVP_CASES if c[0] == label)
    sys = ShaftSystem(**kw)
    state0 = (start[0] * sys.beta, start[1], start[2])
    probes = np.linspace(0.0, revs, 41)
    a = integrate_finite(sys, 0.0, state0, revs, probes)
    b = integrate_finite_python(sys, 0.0, state0, revs, probes)
    scale = np.array([sys.beta, sys.reference_velocity, 1.0])
    np.testing.assert_array_equal(a.change_regimes, b.change_regimes)
    np.testing.assert_array_equal(a.probe_regimes, b.probe_regimes)
    np.testing.assert_allclose(a.change_times, b.change_times, rtol=0, atol=1e-12)
    np.testing.assert_allclose(a.change_states / scale, b.change_states / scale, rtol=0, atol=1e-12)
    np.testing.assert_allclose(a.probe_states / scale, b.probe_states / scale, rtol=0, atol=1e-12)
    np.testing.assert_allclose(a.final_state / scale, b.final_state / scale, rtol=0, atol=1e-12)


def test_compiled_finite_chunks_resume_exactly(monkeypatch):
    """Chunking (the wall-clock guard's granularity) does not change the run: with chunks of 3
    contact changes and 7 scan steps the changes are bit-identical to one long chunk."""
    import solver.simulate.finite as sf

    sys = ShaftSystem(delta=1e-2, kappa=1e3, beta=1e-3, epsilon=2e-3)
    state0 = (0.5e-3, -0.01, 4 * np.pi)
    whole = integrate_finite(sys, 0.0, state0, 3.0, np.linspace(0, 3, 11))
    monkeypatch.setattr(sf, "CHUNK_CHANGES", 3)
    monkeypatch.setattr(sf, "CHUNK_STEPS", 7)
    parts = integrate_finite(sys, 0.0, state0, 3.0, np.linspace(0, 3, 11))
    assert whole.change_times.size > 10
    np.testing.assert_array_equal(parts.change_times, whole.change_times)
    np.testing.assert_array_equal(parts.change_states, whole.change_states)
    np.testing.assert_array_equal(parts.probe_states, whole.probe_states)
    np.testing.assert_array_equal(parts.final_state, whole.final_state)


IMPACT_REFERENCE_CASES = [
    # (label, ShaftSystem kwargs, integrate_impact kwargs, initial mode)
    ("rattle r=1", dict(delta=2e-2, kappa=1e3, beta=2e-2, epsilon=2e-3), {}, 0),
    ("restitution, sticking", dict(delta=1e-2, kappa=1e3, beta=1e-2, epsilon=1e-3, eta=0.3),
     dict(restitution=0.6), 0),
    ("ripple, asymmetry", dict(delta=1e-2, kappa=1e3, beta=1e-2, epsilon=3e-3, eta=-0.2, zeta=0.3,
                               gamma=0.02, n=2, xi=0.4), dict(restitution=0.9), 0),
    ("stuck starts, separation", dict(delta=1e-2, kappa=1e3, beta=1e-2, epsilon=2.5e-2), {}, 1),
    ("chatter cap", dict(delta=1e-2, kappa=1e3, beta=1e-2, epsilon=1e-3),
     dict(restitution=0.5, stick_velocity=1e-12, chatter_cap=20), 0),
]


@pytest.mark.parametrize("label, kw, run_kw, mode0", IMPACT_REFERENCE_CASES,
                         ids=[c[0] for c in IMPACT_REFERENCE_CASES])
def test_compiled_impact_matches_numpy_reference(label, kw, run_kw, mode0):
    """The compiled per-start loop (solver.simulate.impact_kernel) reproduces the numpy lockstep loop it
    replaced (same mathematics) on 40 starts over 6 revolutions: every impact (time, face,
    speed), the window statistics, modes, chatter flags and final states, to 1e-9. Both stop an
    event's safe-step iteration within ROOT_TOL = 1e-13, and rounding (numpy's and LLVM's
    exp/sin differ in the last bit) moves that stop by ~1e-13; slow impacts and chatter
    sequences amplify it (seen: 3e-11 after a 0.007 rad/rev impact). Over long runs rattling
    starts are chaotic and the two part completely (see the basin notes in solver/simulate/)."""
    from solver.simulate.impact import integrate_impact_numpy

    sys = ShaftSystem(**kw)
    rng = np.random.default_rng(7)
    phi = rng.uniform(-sys.beta, sys.beta, 40) if mode0 == 0 else np.full(40, sys.beta)
    psi = rng.uniform(-0.3, 0.3, 40) if mode0 == 0 else np.zeros(40)
    z = 4 * np.pi + rng.uniform(-0.01, 0.01, 40)
    tau0 = 0.0 if mode0 == 0 else rng.uniform(0, 1, 1)[0]
    args = (sys, tau0, phi, psi, z, mode0, tau0 + 6.0, tau0 + 2.0)
    a = integrate_impact(*args, ring=400, **run_kw)
    b = integrate_impact_numpy(*args, ring=400, **run_kw)
    assert np.sum(a.n_plus + a.n_minus) > 40
    for f in ("ring_face", "n_plus", "n_minus", "final_mode", "chatter"):
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f), err_msg=f)
    for f in ("ring_t", "ring_v", "v_max", "v_sumsq", "dissipated", "flight_time", "end_time",
              "stuck_since", "final_state"):
        np.testing.assert_allclose(getattr(a, f), getattr(b, f), rtol=0, atol=1e-9, err_msg=f)
    if label == "chatter cap":
        assert a.chatter.any() or np.any(a.final_mode != 0)
    if label == "stuck starts, separation":
        assert np.all(np.isfinite(a.ring_t[:, 0]))   # every stuck start separated and impacted


def test_finite_basins_agree_with_single_simulations():
    """basins(stiffness="finite"): each grid start gets the class a single finite-model
    simulate() gives it (starts that retire early, silent for ever or settled on a period,
    included), and sharing the starts among 2 threads changes nothing."""
    m = Model(2e-2, 1e3, 2e-2, 2e-3)
    kw = dict(n_phi=3, n_psi=3, periods=20, transient_periods=300, period_tol=1e-5,
              stiffness="finite")
    b1 = basins(m, **kw)
    b2 = basins(m, workers=2, **kw)
    np.testing.assert_array_equal(b1.types, b2.types)
    np.testing.assert_array_equal(b1.max_impact_velocity, b2.max_impact_velocity)
    assert "PLC" in b1.counts and len(b1.counts) >= 2
    assert b1.basin_stability == pytest.approx(np.mean(b1.types == "PLC"))
    for i in range(3):
        for j in range(3):
            res = simulate(m, "finite", {"phi": b1.phi[j], "psi": b1.psi[i]}, periods=20,
                           transient_periods=300, points=2, period_tol=1e-5)
            assert res.attractor.type == b1.types[i, j], (i, j)


def test_finite_silent_for_ever_stop_is_exact():
    """The finite loop's early stop for a contact that provably never ends (solver.simulate.finite_kernel,
    derived bound) loses nothing: a rattling start that falls silent (delta = 5e-2, at
    epsilon = epsilon_crit / 3) and the exact PLC start give the contact changes of the full run
    to t_end, and stop long before it."""
    from solver.simulate.finite import basin_start, kernel_inputs

    sys = ShaftSystem(5e-2, 1e3, 1e-2, 2e-3)
    plc_start, _ = initial_state(sys, "finite", "plc")
    for start in ((0.0, 0.05, 4 * np.pi), plc_start):
        full = integrate_finite(sys, 0.0, start, 400.0)
        ct, cr, sp, reg0, settled, end, silent, final = basin_start(
            sys, kernel_inputs(sys), 0.0, start, 400.0, 1e-7, 8, np.inf, 1.0)
        assert settled == 0 and silent and end < 200.0          # stopped early, silent for ever
        # the state where it stopped is that of the full run at that time
        at_end = integrate_finite(sys, 0.0, start, end).final_state
        np.testing.assert_allclose(final, at_end, rtol=1e-12, atol=1e-15)
        np.testing.assert_array_equal(ct, full.change_times)
        np.testing.assert_array_equal(cr, full.change_regimes)
        np.testing.assert_allclose(sp, np.abs(full.change_states[:, 1]), rtol=0, atol=1e-15)
        assert (cr[-1] if cr.size else reg0) == 1
