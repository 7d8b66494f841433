"""Rattle orbits of the impacting model (section 3): P(m,1,0), P(1,1,1), stability.

Every reported orbit is checked against computations that share no code with solver/orbits/:
an mpmath fixed point of the impact map, scipy's solve_ivp with impact events
(tests/support/impacting_ivp.py), and dense sampling. Tolerances are stated on each assertion.
"""

import mpmath as mp
import numpy as np
import pytest

from solver import orbits
from solver.orbits import flight_scan
from solver.errors import DomainError
from solver.model import Model
from tests.support.impacting_ivp import simulate_impacts

TWO_PI = 2 * np.pi


# ----------------------------------------------------------------------------- mpmath reference
def mp_impact_map(model, dps=60):
    """The impact map (tau0, p, q) -> (tau1, p', q') at face +beta in mpmath, from the shaft
    equations directly (speeds p, q; no cancellation-avoiding forms needed at 60 digits)."""
    mp.mp.dps = dps
    d, b, e = mp.mpf(model.delta), mp.mpf(model.beta), mp.mpf(model.epsilon)
    eta, zeta = mp.mpf(model.eta), mp.mpf(model.zeta)
    lx, ly = d * (1 + zeta) / (1 + eta), d * (1 - zeta) / (1 - eta)
    w0 = 4 * mp.pi / (1 + zeta)

    def phi(t, t0, p, q):
        u = t - t0
        return (b + w0 * u + (p - w0) * (1 - mp.e**(-lx * u)) / lx - q * (1 - mp.e**(-ly * u)) / ly
                + e * (mp.cos(2 * mp.pi * t) - mp.cos(2 * mp.pi * t0)))

    def fmap(x, guess):
        t0, p, q = x
        t1 = mp.findroot(lambda t: phi(t, t0, p, q) - b, guess, tol=mp.mpf(10) ** (-dps + 5))
        u = t1 - t0
        x1, y1 = w0 + (p - w0) * mp.e**(-lx * u), q * mp.e**(-ly * u)
        edot = -2 * mp.pi * e * mp.sin(2 * mp.pi * t1)
        psi_pre = x1 - y1 + edot
        dpost = -psi_pre - edot
        mom = (1 + eta) * x1 + (1 - eta) * y1
        return [t1, (mom + (1 - eta) * dpost) / 2, (mom - (1 + eta) * dpost) / 2]

    return fmap


def mp_pm10_fixed_point(model, m, phase):
    """Fixed point of the m-revolution impact map, found by mpmath's findroot from the solver's
    orbit, and the eigenvalues of its finite-difference Jacobian (60 digits, h = 1e-25)."""
    st = orbits.pm10_initial_state(model, m, phase)
    fmap = mp_impact_map(model)
    x0 = [mp.mpf(st["tau"]), mp.mpf(st["theta_x_dot"]), mp.mpf(st["theta_y_dot"])]

    def resid(t0, p, q):
        y = fmap([t0, p, q], t0 + m)
        return [y[0] - t0 - m, y[1] - p, y[2] - q]

    fix = mp.findroot(resid, x0, tol=mp.mpf(10) ** -50)
    fix = [fix[0], fix[1], fix[2]]
    h = mp.mpf(10) ** -25
    jac = mp.matrix(3, 3)
    for j in range(3):
        xp, xm = list(fix), list(fix)
        xp[j] += h
        xm[j] -= h
        fp, fm = fmap(xp, fix[0] + m), fmap(xm, fix[0] + m)
        for i in range(3):
            jac[i, j] = (fp[i] - fm[i]) / (2 * h)
    ev = mp.eig(jac)[0]
    return fix, sorted((complex(z) for z in ev), key=lambda z: -abs(z))


def mp_impact_velocity(model, fix, m):
    """Psi just before the impact that closes the mpmath fixed point's flight."""
    mp.mp.dps = 60
    d, e = mp.mpf(model.delta), mp.mpf(model.epsilon)
    eta, zeta = mp.mpf(model.eta), mp.mpf(model.zeta)
    lx, ly = d * (1 + zeta) / (1 + eta), d * (1 - zeta) / (1 - eta)
    w0 = 4 * mp.pi / (1 + zeta)
    t0, p, q = fix
    x1, y1 = w0 + (p - w0) * mp.e**(-lx * m), q * mp.e**(-ly * m)
    return x1 - y1 - 2 * mp.pi * e * mp.sin(2 * mp.pi * (t0 + m))


CASES = [  # (delta, beta, epsilon, eta, zeta): typical pump, asymmetric, unequal damping
    Model(1e-4, 1e3, 1e-3, 1e-5),
    Model(1e-4, 1e3, 1e-3, 2e-5, 0.3),
    Model(2e-4, 1e3, 1e-3, 1e-5, -0.25, 0.4),
    Model(1e-2, 1e3, 2e-2, 1e-3, 0.2, -0.1),
]


@pytest.mark.parametrize("model", CASES)
@pytest.mark.parametrize("m", [1, 2])
@pytest.mark.parametrize("phase", ["in", "out"])
def test_pm10_fixed_point_and_multipliers_match_mpmath(model, m, phase):
    """The generalised (18) gives the true fixed point of the impact map (sigma to 1e-12), v to
    rel. 1e-12, and the analytic-Jacobian multipliers match 60-digit finite differences to 1e-9
    absolute (far below delta, as stable multipliers are 1 - O(delta))."""
    res = orbits.pm10_orbits(model, m_max=m)
    k = 0 if phase == "in" else 1
    assert res.exists[m - 1, k]
    fix, ev = mp_pm10_fixed_point(model, m, phase)
    assert float(fix[0]) % 1.0 == pytest.approx(res.sigma[m - 1, k], abs=1e-12)
    for a in res.multipliers[m - 1, k]:
        assert min(abs(a - b) for b in ev) <= 1e-9
    assert res.impact_velocity[m - 1, k] == pytest.approx(
        TWO_PI * m * model.delta * (1 - model.zeta) / (1 - model.eta**2), rel=1e-14)
    assert res.impact_velocity[m - 1, k] == pytest.approx(
        float(mp_impact_velocity(model, fix, m)), rel=1e-10)


def test_pm10_condition_reduces_to_eq18():
    """For zeta = 0 the generalised condition is (18) as printed: rel. 1e-9 where (18)'s own
    float evaluation is still accurate (delta = 1e-2)."""
    for eta in (0.0, 0.3, -0.6):
        mod = Model(1e-2, 1e3, 1e-2, 1e-4, eta)
        for m in (1, 2, 3, 4):
            assert orbits.pm10_rhs(mod, m) / mod.epsilon == pytest.approx(
                orbits.eq18_printed(mod, m), rel=1e-9)


@pytest.mark.parametrize("delta,eta,zeta", [(1e-4, 0.0, 0.0), (1e-4, 0.4, 0.0), (3e-5, -0.2, 0.5)])
def test_pm10_rhs_extended_precision(delta, eta, zeta):
    """The ~1e-9 right side of (18) to rel. 1e-13 against 50-digit mpmath; the naive float
    evaluation of (18) as printed loses about half of its digits."""
    mod = Model(delta, 1e3, 1e-3, 1e-5, eta, zeta)
    mp.mp.dps = 50
    for m in (1, 3):
        lx = mp.mpf(delta) * (1 + mp.mpf(zeta)) / (1 + mp.mpf(eta))
        ly = mp.mpf(delta) * (1 - mp.mpf(zeta)) / (1 - mp.mpf(eta))
        xx, xy = lx * m / 2, ly * m / 2
        ref = (2 - (1 - mp.mpf(zeta)) * xx * mp.coth(xx) - (1 + mp.mpf(zeta)) * xy * mp.coth(xy)) / (1 + mp.mpf(zeta))
        assert orbits.pm10_rhs(mod, m) == pytest.approx(float(ref), rel=1e-13)
        if zeta == 0:
            naive = orbits.eq18_printed(mod, m) * mod.epsilon
            assert abs(naive / float(ref) - 1) > 1e-10


def test_elementary_functions_against_mpmath():
    """g(x) = x coth x - 1, (1 - e^-z)/z and (e^-z - 1 + z)/z^2 to rel. 1e-14 across scales."""
    mp.mp.dps = 40
    for x in [1e-9, 1e-5, 3e-3, 0.2, 0.99, 1.01, 4.0, 30.0]:
        assert orbits.xcothx_minus_1(x) == pytest.approx(float(mp.mpf(x) * mp.coth(x) - 1), rel=1e-14)
        assert orbits.phi1(x) == pytest.approx(float((1 - mp.e**(-mp.mpf(x))) / x), rel=1e-14)
        assert orbits.phi2(x) == pytest.approx(float((mp.e**(-mp.mpf(x)) - 1 + x) / mp.mpf(x)**2), rel=1e-14)


# ----------------------------------------------------------------------------- simulation
def start_state(model, m, phase):
    st = orbits.pm10_initial_state(model, m, phase)
    return st["tau"], st["phi"], st["psi"], st["z"]


SIM_CASES = [
    (Model(1e-2, 1e3, 2e-2, 1e-3), 1, "in"),
    (Model(1e-2, 1e3, 2e-2, 1e-3, 0.3, -0.2), 1, "in"),
    (Model(1e-2, 1e3, 5e-2, 2e-3, -0.2, 0.3), 2, "in"),
    (Model(5e-3, 1e3, 5e-2, 2e-4, 0.1, 0.1), 3, "in"),
    (Model(1e-2, 1e3, 2e-2, 1e-4, 0.2, 0.0), 1, "out"),
    (Model(1e-2, 1e3, 5e-2, 3e-4, 0.0, 0.3), 2, "out"),
]


@pytest.mark.parametrize("model,m,phase", SIM_CASES)
def test_pm10_orbit_reproduced_by_independent_simulation(model, m, phase):
    """solve_ivp started on the orbit reproduces its impacts for >= 10 periods: impact times
    sigma + k m to 1e-8 and impact velocities v to 1e-8 (rel.), all at +beta."""
    res = orbits.pm10_orbits(model, m_max=m)
    k = 0 if phase == "in" else 1
    assert res.admissible[m - 1, k]
    n = max(10, int(np.ceil(10 / m)))
    hits = simulate_impacts(model, *start_state(model, m, phase), n_impacts=n)
    assert len(hits) == n
    sigma, v = res.sigma[m - 1, k], res.impact_velocity[m - 1, k]
    for j, (t, face, psi_pre) in enumerate(hits, start=1):
        assert face == 1
        assert t == pytest.approx(sigma + j * m, abs=1e-8)
        assert psi_pre == pytest.approx(v, rel=1e-8)


@pytest.mark.parametrize("model,m,phase", SIM_CASES)
def test_stability_verdict_confirmed_by_perturbed_simulation(model, m, phase):
    """A stable orbit's impact phase stays within 2x its initial 1e-5 perturbation over 40
    impacts; an unstable one departs by more than 100x."""
    res = orbits.pm10_orbits(model, m_max=m)
    k = 0 if phase == "in" else 1
    tau, phi, psi, z = start_state(model, m, phase)
    hits = simulate_impacts(model, tau, phi, psi * (1 + 1e-5), z, n_impacts=40)
    sigma = res.sigma[m - 1, k]
    dev = [abs(((t - sigma) % m + m / 2) % m - m / 2) if f == 1 else np.inf for t, f, _ in hits]
    dev += [np.inf] * (40 - len(hits))
    scale = abs(psi) * 1e-5 / abs(res.impact_velocity[m - 1, k]) + 1e-7
    if res.stable[m - 1, k]:
        assert max(dev[-10:]) < 2 * max(dev[:3]) + 1e-7
    else:
        assert max(dev) > 100 * scale


def test_paper_stability_claim_is_reversed():
    """The paper states (from simulations) that the in-phase solution is typically unstable and
    the out-of-phase one stable. Over 4000 random admissible models we find the reverse: every
    out-of-phase P(m,1,0) is a saddle (a real multiplier > 1), and the in-phase orbit is stable
    near its existence bound and loses stability by period doubling (a multiplier below -1)."""
    rng = np.random.default_rng(7)
    n = 4000
    mod = Model(10 ** rng.uniform(-5, -1.5, n), 1e3, 10 ** rng.uniform(-4, -1, n),
                10 ** rng.uniform(-6, -2, n), rng.uniform(-0.8, 0.8, n), rng.uniform(-0.8, 0.8, n))
    res = orbits.pm10_orbits(mod, m_max=2)
    out_adm = res.admissible[..., 1]
    lead_out = res.multipliers[..., 1, 0]
    assert out_adm.sum() > 500
    assert np.all(np.abs(lead_out.imag[out_adm]) < 1e-12) and np.all(lead_out.real[out_adm] > 1)
    in_adm = res.admissible[..., 0]
    assert res.stable[..., 0][in_adm].mean() > 0.2
    unstable_in = in_adm & ~res.stable[..., 0]
    lead_in = res.multipliers[..., 0, 0]
    assert np.all(lead_in.real[unstable_in] < -1)


# ----------------------------------------------------------------------------- asymptotics
def slope(x, y):
    return np.polyfit(np.log(x), np.log(y), 1)[0]


@pytest.mark.parametrize("eta,zeta", [(0.0, 0.0), (0.3, 0.0), (-0.4, 0.2)])
def test_eq19_sigma_error_is_delta_fourth(eta, zeta):
    """(19) (generalised to zeta) matches the exact sigma with error O(delta^4): fitted slope 4."""
    deltas = np.logspace(-2.5, -1.5, 5)
    # epsilon = 0.5 keeps the arcsin argument small, so its cubic term (O(delta^6/eps^3)) is
    # negligible beside the O(delta^4/eps) error of (19)
    mod = Model(deltas, 1e3, 1.0, 0.5, eta, zeta)
    res = orbits.pm10_orbits(mod, m_max=2, stability=False)
    s_in, s_out = orbits.eq19_sigma(mod, 2)
    err_in = np.abs(((res.sigma[:, 1, 0] - s_in) + 0.5) % 1 - 0.5)
    err_out = np.abs(res.sigma[:, 1, 1] - s_out)
    assert slope(deltas, err_in) == pytest.approx(4.0, abs=0.1)
    assert slope(deltas, err_out) == pytest.approx(4.0, abs=0.1)


def test_eq20_as_printed_is_inconsistent():
    """(20) as printed has (1 - eta^2) where (18)-(19) give (1 - eta^2)^2, and its inequality
    points the wrong way: P(m,1,0) exists for epsilon ABOVE the bound, not below."""
    d, eta, m = 1e-3, 0.5, 2
    mod = Model(d, 1e3, 1e-2, 1.0, eta)
    exact = abs(orbits.pm10_rhs(mod, m))  # epsilon at which |arcsin argument| = 1
    assert orbits.eq20_bound(mod, m) == pytest.approx(exact, rel=1e-5)
    assert orbits.eq20_printed(mod, m) / exact == pytest.approx(1 - eta**2, rel=1e-5)
    above = orbits.pm10_orbits(Model(d, 1e3, 1e-2, 1.01 * exact, eta), m_max=m, stability=False)
    below = orbits.pm10_orbits(Model(d, 1e3, 1e-2, 0.99 * exact, eta), m_max=m, stability=False)
    assert above.exists[m - 1].all() and not below.exists[m - 1].any()


def _random_pm10(seed, n=3000):
    rng = np.random.default_rng(seed)
    d = 10 ** rng.uniform(-5, -3, n)
    mod = Model(d, 1e3, 10 ** rng.uniform(-5, -2.5, n), 10 ** rng.uniform(-6, -3, n),
                rng.uniform(-0.6, 0.6, n), rng.uniform(-0.3, 0.3, n))
    res = orbits.pm10_orbits(mod, m_max=4, stability=False)
    ms = np.arange(1, 5)[None, :, None]
    excursion = (np.pi * ms**2 * mod.delta[:, None, None] / (2 * (1 - mod.eta[:, None, None] ** 2))
                 + 2 * mod.epsilon[:, None, None])
    return mod, res, np.broadcast_to(excursion, res.exists.shape)


def test_eq22_eq23_as_printed_agree_where_their_expansion_point_is_the_minimum():
    """(22)/(23) expand about tau_hat = sigma + m/2 (21). For odd m in phase and even m out of
    phase that is where the flight has its minimum, and there the printed forms agree with the
    exact admissibility wherever their margin exceeds 10 % of the excursion. For even m in phase
    and odd m out of phase they do not once eps is comparable with delta: the minimum then sits
    up to half a revolution away. The leading-order flight L(u) (min_phi_leading_order, derived)
    captures that, to within 5 % of the excursion of the exact minimum."""
    mod, res, excursion = _random_pm10(4)
    beta = mod.beta[:, None, None]
    ms = np.broadcast_to(np.arange(1, 5)[None, :, None], res.exists.shape)
    phase_out = np.zeros(res.exists.shape, bool)
    phase_out[..., 1] = True
    centred = np.where(phase_out, ms % 2 == 0, ms % 2 == 1)
    clear = res.exists & (np.abs(res.min_phi_asymptotic + beta) > 0.1 * excursion)
    exact = res.min_phi > -beta
    sel = clear & centred
    assert sel.sum() > 5000
    assert np.array_equal(exact[sel], res.admissible_asymptotic[sel])
    off = clear & ~centred
    wrong = off & (exact != res.admissible_asymptotic)
    assert wrong.sum() > 100
    lo_in, lo_out = orbits.min_phi_leading_order(
        Model(mod.delta[:, None], 1.0, mod.beta[:, None], mod.epsilon[:, None], mod.eta[:, None],
              mod.zeta[:, None]), np.arange(1, 5)[None, :])
    lo = np.stack([lo_in, lo_out], axis=-1)
    err = np.abs(res.min_phi - lo) / excursion
    assert np.max(err[res.exists]) < 0.05


def test_min_phi_matches_dense_sampling():
    """Exact flight extremes vs 2e5-point sampling of the flight: within the sampling error."""
    for mod, m, k in [(Model(1e-4, 1e3, 1e-3, 3e-5, 0.2, 0.1), 3, 1), (Model(1e-2, 1e3, 2e-2, 1e-3), 2, 0),
                      (Model(3e-4, 1e3, 1e-3, 1e-6, -0.5), 4, 0)]:
        res = orbits.pm10_orbits(mod, m_max=m, stability=False)
        st = orbits.pm10_initial_state(mod, m, "in" if k == 0 else "out")
        par = orbits._Par.of(mod)
        u = np.linspace(0, m, 200001)
        w = st["theta_x_dot"] - st["theta_y_dot"]
        mom = (1 + mod.eta) * st["theta_x_dot"] + (1 - mod.eta) * st["theta_y_dot"]
        phi = orbits.phi_psi(par, mod.beta, st["tau"], w, mom, u)[0]
        amp = mod.epsilon + mod.delta
        assert res.min_phi[m - 1, k] <= phi[1:-1].min() + 1e-15
        assert res.min_phi[m - 1, k] == pytest.approx(phi.min(), abs=amp * 4e-9)
        assert phi[-1] == pytest.approx(mod.beta, abs=1e-13)  # the flight closes at +beta


def test_rattle_orbits_lists_every_pm10_and_validates_m_max():
    mod = Model(1e-4, 1e3, 1e-3, 1e-5)
    orbs = orbits.rattle_orbits(mod, m_max=3, p111=False)
    assert [(o.m, o.phase) for o in orbs] == [(1, "in"), (1, "out"), (2, "in"), (2, "out"),
                                             (3, "in"), (3, "out")]
    none = orbits.rattle_orbits(Model(1e-4, 1e3, 1e-3, 0.0), m_max=2, p111=False)
    assert all(not o.exists and o.sigma is None for o in none)
    for bad in (0, -1, 65, 2.5):
        with pytest.raises(DomainError):
            orbits.pm10_orbits(mod, m_max=bad)


def test_vectorised_matches_scalar():
    rng = np.random.default_rng(11)
    n = 50
    mod = Model(10 ** rng.uniform(-4, -2, n), 1e3, 10 ** rng.uniform(-4, -2, n),
                10 ** rng.uniform(-5, -2, n), rng.uniform(-0.5, 0.5, n), rng.uniform(-0.5, 0.5, n))
    res = orbits.pm10_orbits(mod, m_max=3)
    for i in range(0, n, 7):
        one = orbits.pm10_orbits(Model(mod.delta[i], 1e3, mod.beta[i], mod.epsilon[i], mod.eta[i],
                                       mod.zeta[i]), m_max=3)
        np.testing.assert_array_equal(one.exists, res.exists[i])
        np.testing.assert_array_equal(one.admissible, res.admissible[i])
        np.testing.assert_allclose(one.min_phi, res.min_phi[i], rtol=1e-14)


# ----------------------------------------------------------------------------- P(1,1,1)
P111_MODEL = Model(1e-3, 1e3, 1e-2, 1e-3)


def _p111_hits(o, n, factor=1.0, rtol=1e-13):
    st = o["state_a"]
    eta = P111_MODEL.eta
    p = 0.5 * (st["mom"] + (1 - eta) * st["w"])
    q = 0.5 * (st["mom"] - (1 + eta) * st["w"])
    return simulate_impacts(P111_MODEL, st["tau"], P111_MODEL.beta, st["psi_post"] * factor, p + q,
                            n, rtol=rtol)


def _p111_deviation(o, hits):
    """|impact time - orbit's impact time| for each simulated impact (faces must alternate)."""
    out = []
    for t, face, _ in hits:
        ref = o["sigma_a"] if face == 1 else o["sigma_b"]
        out.append(abs((t - ref + 0.5) % 1.0 - 0.5))
    return np.array(out)


def test_p111_orbits_reproduced_by_simulation_and_stability_confirmed():
    """P(1,1,1) at delta = 1e-3, beta = 1e-2, epsilon = 1e-3: two admissible orbits, one stable.

    The stable one is reproduced by solve_ivp for 10 periods (faces alternate, impact times to
    1e-8, velocities to rel. 1e-8) and attracts a perturbed start. The unstable one can only be
    followed while double-precision noise (~1e-13) times |multiplier|^n stays small: it is
    reproduced to 1e-8 for those periods, and the noise then grows by the predicted leading
    multiplier per period (within 10 %), which checks the multiplier itself."""
    orbs = orbits.p111_orbits(P111_MODEL)
    adm = [o for o in orbs if o["admissible"]]
    assert len(adm) == 2 and sorted(o["stable"] for o in adm) == [False, True]
    for o in adm:
        lead = abs(o["multipliers"][0])
        n_follow = 10 if o["stable"] else int(np.log(1e-9 / 1e-13) / np.log(lead))
        hits = _p111_hits(o, 2 * n_follow)
        assert [f for _, f, _ in hits] == [-1, 1] * n_follow
        dev = _p111_deviation(o, hits)
        assert np.max(dev) < 1e-8
        for t, face, psi_pre in hits:
            v = o["impact_velocity"] if face == 1 else o["impact_velocity_b"]
            assert abs(psi_pre) == pytest.approx(v, rel=1e-8)
        if o["stable"]:
            pert = _p111_hits(o, 240, factor=1 + 1e-4)
            assert [f for _, f, _ in pert] == [-1, 1] * 120
            d = _p111_deviation(o, pert)
            # |multiplier| = 0.9995 per period: the envelope stays bounded and shrinks by ~5 %
            # over 100 periods
            assert d.max() < 2 * d[:20].max()
            assert d[-20:].max() < d[:20].max() * (1.02 * lead**100)
        else:
            pert = _p111_hits(o, 12, factor=1 + 1e-9)
            d = _p111_deviation(o, pert)[1::2]   # once per period, at the +beta impact
            ratios = d[2:5] / d[1:4]
            np.testing.assert_allclose(ratios, lead, rtol=0.1)


def test_p111_inadmissible_roots_are_flagged():
    """At epsilon = beta the roots of (25)-(30) cross -beta before sigma_B: all inadmissible."""
    orbs = orbits.p111_orbits(Model(1e-2, 1e3, 1e-3, 1e-3))
    assert orbs and not any(o["admissible"] for o in orbs)
    for o in orbs:
        assert o["min_phi"] < -1e-3


@pytest.mark.parametrize("model,m,phase", [
    (Model(1e-4, 1e3, 1e-3, 1e-5), 1, "in"), (Model(1e-4, 1e3, 1e-3, 2e-5, 0.3, -0.1), 2, "out"),
    (Model(2e-4, 1e3, 1e-3, 1e-5, -0.25, 0.4), 3, "in"), (Model(1e-4, 1e3, 1e-3, 1e-5), 4, "in"),
])
def test_flight_extremes_extended_precision(model, m, phase):
    """min_phi and max_phi at typical pump values against a 40-digit mpmath flight (rel. 1e-9 of
    the excursion, absolute 1e-13 or better)."""
    mp.mp.dps = 40
    k = 0 if phase == "in" else 1
    res = orbits.pm10_orbits(model, m_max=m)
    fix, _ = mp_pm10_fixed_point(model, m, phase)
    t0, p, q = fix
    d, b, e = mp.mpf(model.delta), mp.mpf(model.beta), mp.mpf(model.epsilon)
    eta, zeta = mp.mpf(model.eta), mp.mpf(model.zeta)
    lx, ly = d * (1 + zeta) / (1 + eta), d * (1 - zeta) / (1 - eta)
    w0 = 4 * mp.pi / (1 + zeta)

    def phi(u):
        return (b + w0 * u + (p - w0) * (1 - mp.e**(-lx * u)) / lx - q * (1 - mp.e**(-ly * u)) / ly
                + e * (mp.cos(2 * mp.pi * (t0 + u)) - mp.cos(2 * mp.pi * t0)))

    dphi = lambda u: mp.diff(phi, u)  # noqa: E731
    grid = [mp.mpf(m) * j / (64 * m) for j in range(64 * m + 1)]
    vals = [dphi(u) for u in grid]
    mins, maxs = [], []
    for j in range(len(grid) - 1):
        if vals[j] < 0 <= vals[j + 1] or vals[j] > 0 >= vals[j + 1]:
            r = mp.findroot(dphi, (grid[j], grid[j + 1]), solver="anderson")
            if 0 < r < m:
                (mins if vals[j] < 0 else maxs).append(phi(r))
    ref_min = min(mins)
    excursion = float(np.pi * m**2 * model.delta / 2 + 2 * model.epsilon)
    assert res.min_phi[m - 1, k] == pytest.approx(float(ref_min), abs=1e-9 * excursion)
    if maxs:
        assert res.max_phi[m - 1, k] == pytest.approx(float(max(maxs)), abs=1e-9 * excursion)


def test_flight_extremes_do_not_depend_on_the_bracketing_grid(monkeypatch):
    """Hidden root pairs are split (solver.orbits.flight_scan): 4 and 48 grid points per revolution give
    the same interior minima and maxima to 1e-15 on 3000 random designs, m <= 4, including the
    shallow interior maxima that a plain sign-change scan at 16 points per revolution misses."""
    rng = np.random.default_rng(9)
    n = 3000
    mod = Model(10 ** rng.uniform(-5, -2, n), 1e3, 10 ** rng.uniform(-5, -2, n),
                10 ** rng.uniform(-6, -2, n), rng.uniform(-0.8, 0.8, n), rng.uniform(-0.8, 0.8, n))
    results = []
    for k in (4, 48):
        monkeypatch.setattr(orbits.pm10, "GRID_PER_REV", k)
        results.append(orbits.pm10_orbits(mod, m_max=4, stability=False))
    a, b = results
    np.testing.assert_array_equal(a.admissible, b.admissible)
    both = np.isfinite(b.min_phi)
    np.testing.assert_allclose(a.min_phi[both], b.min_phi[both], rtol=0, atol=1e-15)
    fin = np.isfinite(b.max_phi)
    np.testing.assert_array_equal(np.isfinite(a.max_phi), fin)
    np.testing.assert_allclose(a.max_phi[fin], b.max_phi[fin], rtol=0, atol=1e-15)


def _pm10_numpy_reference(mod, m_max):
    """P(m,1,0) by the vectorised numpy forms only: (18) through pm10_rhs, the post-impact state
    of pm10_initial_state's derivation, and flight_extremes, which refines every bracket (no
    pruning, no Hermite start, its own grid arithmetic). Independent of solver.orbits.flight_scan."""
    par = orbits._Par.of(mod)
    n = np.size(mod.delta)
    out = {k: np.full((n, m_max, 2), np.nan) for k in ("arg", "sigma", "min_phi", "max_phi", "max_raw")}
    for m in range(1, m_max + 1):
        rhs = orbits.pm10_rhs(mod, float(m))
        arg = rhs / mod.epsilon
        out["arg"][:, m - 1, :] = arg[:, None]
        ok = np.abs(arg) <= 1
        asn = np.arcsin(np.clip(arg, -1, 1)) / (2 * np.pi)
        kk = -2 * np.pi * m * par.delta * (1 - par.zeta)
        p = par.w0x + kk / (-np.expm1(-par.lam_x * m) * (1 + par.eta))
        q = -kk / ((1 - par.eta) * -np.expm1(-par.lam_y * m))
        w_post = -2 * np.pi * m * par.delta * (1 - par.zeta) / (1 - par.eta**2) + 2 * np.pi * rhs
        mom = (1 + par.eta) * p + (1 - par.eta) * q
        for k, sig in enumerate((np.mod(asn, 1.0), 0.5 - asn)):
            sel = np.nonzero(ok)[0]
            pk = par.map(lambda a: np.broadcast_to(a, (n,))[sel])
            mn, mx, _, _ = orbits.flight_extremes(pk, pk.beta, sig[sel], w_post[sel], mom[sel],
                                                  np.full(sel.size, float(m)))
            out["sigma"][sel, m - 1, k] = sig[sel]
            out["min_phi"][sel, m - 1, k] = mn
            out["max_raw"][sel, m - 1, k] = mx
            out["max_phi"][sel, m - 1, k] = np.where(np.isfinite(mx), mx, pk.beta)
    return out


def test_compiled_pm10_table_equals_the_numpy_reference():
    """solver.orbits.flight_scan (compiled, pruned, Hermite-started) against the numpy path that
    refines every extremum: 4000 random designs over wide ranges (delta, beta 1e-5..1e-2,
    epsilon 1e-6..1e-2, |eta|, |zeta| < 0.8), m <= 6: arg, sigma to 1e-15 and the flight
    extremes to 1e-15 absolute (the values are 1e-6..1e-1), the same admissibility."""
    rng = np.random.default_rng(31)
    n = 4000
    mod = Model(10 ** rng.uniform(-5, -2, n), 1e3, 10 ** rng.uniform(-5, -2, n),
                10 ** rng.uniform(-6, -2, n), rng.uniform(-0.8, 0.8, n), rng.uniform(-0.8, 0.8, n))
    res = orbits.pm10_orbits(mod, m_max=6, stability=False)
    ref = _pm10_numpy_reference(mod, 6)
    np.testing.assert_allclose(res.arg, ref["arg"], rtol=1e-13, atol=0)
    np.testing.assert_array_equal(np.isnan(res.sigma), np.isnan(ref["sigma"]))
    ok = ~np.isnan(ref["sigma"])
    assert 0.3 < ok.mean() < 0.99  # both existing and non-existing orbits are exercised
    np.testing.assert_allclose(res.sigma[ok], ref["sigma"][ok], rtol=0, atol=1e-15)
    fin = ok & np.isfinite(ref["min_phi"])
    np.testing.assert_array_equal(np.isfinite(res.min_phi[ok]), np.isfinite(ref["min_phi"][ok]))
    np.testing.assert_allclose(res.min_phi[fin], ref["min_phi"][fin], rtol=0, atol=1e-15)
    np.testing.assert_allclose(res.max_phi[ok], ref["max_phi"][ok], rtol=0, atol=1e-15)
    beta = mod.beta[:, None, None]
    adm = ok & (ref["min_phi"] > -beta) & (ref["max_raw"] < beta)  # no interior maximum: fine
    np.testing.assert_array_equal(res.admissible, adm)
    assert 0.05 < adm[ok].mean() < 0.95


def _both_cycles(mod, sa, ua):
    par = orbits._Par.of(mod)
    states, res = orbits._p111_cycle(par, sa, ua)
    c = orbits.p111_constants(par)
    st2, res2 = flight_scan.p111_cycle(*c, np.asarray(sa, float), np.asarray(ua, float), 1.0)
    return np.array(states), st2, res, res2


def test_compiled_p111_cycle_equals_the_numpy_cycle():
    """solver.orbits.flight_scan.p111_cycle (compiled, used by the root search) against the vectorised
    numpy _p111_cycle. At 20 random models x 500 random (sigma_A, u_A), far from any orbit, the
    periodic states and residuals of (25), (26) agree to 1e-8 relative (a wrong term would be
    O(1); the two forms round differently and the fixed point of the affine cycle map amplifies
    rounding by 1/det(I - A) there). Around the P(1,1,1) orbits of P111_MODEL, where the search
    converges, the residuals agree to 1e-11 of beta + epsilon (the search accepts 1e-10)."""
    rng = np.random.default_rng(5)
    for _ in range(20):
        mod = Model(10 ** rng.uniform(-5, -2), 1e3, 10 ** rng.uniform(-5, -2),
                    10 ** rng.uniform(-6, -2), rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8))
        st, st2, res, res2 = _both_cycles(mod, rng.uniform(0, 1, 500), rng.uniform(1e-6, 1 - 1e-6, 500))
        np.testing.assert_allclose(st2, st, rtol=1e-8, atol=1e-8 * np.abs(st).max())
        np.testing.assert_allclose(res2, res, rtol=1e-8, atol=1e-8 * np.abs(res).max())
    orbs = orbits.p111_orbits(P111_MODEL)
    assert len(orbs) >= 2
    for o in orbs:
        off = rng.normal(0, 1e-4, (50, 2))
        ua = np.mod(o["sigma_b"] - o["sigma_a"], 1.0)
        st, st2, res, res2 = _both_cycles(P111_MODEL, o["sigma_a"] + off[:, 0], ua + off[:, 1])
        np.testing.assert_allclose(st2, st, rtol=1e-11)
        np.testing.assert_allclose(res2, res, rtol=0,
                                   atol=1e-11 * (P111_MODEL.beta + P111_MODEL.epsilon))


def test_p111_search_finds_every_orbit_the_former_search_finds():
    """The certified search against the former one (tests/support/p111_reference.py: grid
    sign-change starts, Newton, deflation) at 64 and 128 starts on 5 random models: every
    root the former finds (admissible or not) is found, with the same admissibility."""
    from tests.support.p111_reference import p111_orbits_reference
    rng = np.random.default_rng(4)
    total = 0
    for _ in range(5):
        b = 10 ** rng.uniform(-3, -1.5)
        mod = Model(10 ** rng.uniform(-4, -2), 1e3, b, b * 10 ** rng.uniform(-1.5, 0.3),
                    rng.uniform(-0.5, 0.5), rng.uniform(-0.3, 0.3))
        key = lambda o: (round(o["sigma_a"], 6), round(o["sigma_b"], 6), o["admissible"])  # noqa: E731
        found = {key(o) for o in orbits.p111_orbits(mod)}
        for n in (64, 128):
            ref = {key(o) for o in p111_orbits_reference(mod, n_starts=n)}
            total += len(ref)
            assert ref <= found
    assert total >= 6
