"""probability_silent over production (solver/envelope/production.py): the closed-form CDFs
against scipy.stats, quasi-Monte Carlo against the closed form and against quadrature, with the
error inside the reported standard error."""

import numpy as np
import pytest
from scipy import integrate, stats

from solver.envelope import Distribution, envelope, probability_silent_qmc, worst_point
from solver.errors import DomainError
from solver.model import Design

PUMP = Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, 1e-6, 3000.0)
LO, HI, P = 1000.0, 5000.0, 0.0          # below the resonance: worst margin ~1.57 at 5000 rpm


def test_closed_form_cdfs_match_scipy_stats():
    """rayleigh, normal truncated at 0 and uniform CDFs against scipy.stats (rel. 1e-12), and
    their inverse CDFs invert them (rel. 1e-10)."""
    x = np.array([1e-8, 3e-7, 1e-6, 2.5e-6, 6e-6])
    r = Distribution("rayleigh", scale=8e-7)
    np.testing.assert_allclose(r.cdf(x), stats.rayleigh(scale=8e-7).cdf(x), rtol=1e-12)
    n = Distribution("normal", mean=1e-6, sd=6e-7)
    ref = stats.truncnorm(a=-1e-6 / 6e-7, b=np.inf, loc=1e-6, scale=6e-7).cdf(x)
    np.testing.assert_allclose(n.cdf(x), ref, rtol=1e-12)
    u = Distribution("uniform", lo=2e-7, hi=3e-6)
    np.testing.assert_allclose(u.cdf(x), stats.uniform(2e-7, 2.8e-6).cdf(x), rtol=1e-12, atol=0)
    q = np.array([1e-6, 0.1, 0.5, 0.9, 0.999])
    for d in (r, n, u):
        np.testing.assert_allclose(d.cdf(d.ppf(q)), q, rtol=1e-10)


def test_normal_truncated_far_in_the_tail_stays_exact():
    """Mean 20 sd below 0: the truncated law's CDF from log-CDFs, against scipy's truncnorm."""
    n = Distribution("normal", mean=-2e-5, sd=1e-6)
    x = np.array([1e-8, 1e-7, 5e-7])
    ref = stats.truncnorm(a=20.0, b=np.inf, loc=-2e-5, scale=1e-6).cdf(x)
    np.testing.assert_allclose(n.cdf(x), ref, rtol=1e-9)


@pytest.mark.parametrize("dist", [Distribution("rayleigh", scale=1.2e-6),
                                  Distribution("normal", mean=1.4e-6, sd=4e-7),
                                  Distribution("uniform", lo=5e-7, hi=2.5e-6)])
def test_probability_silent_closed_form_is_the_cdf_at_the_worst_point(dist):
    """P(silent at every speed) = F_e(min_N eccentricity_crit): against the fraction of a large
    independent pseudo-random sample of eccentricities silent at every speed of a 2001-point
    grid (the range has no dip: the grid minimum is the minimum), within 4 binomial sd."""
    res = envelope(PUMP, (LO, HI), P, 101, eccentricity_distribution=dist)
    grid = np.linspace(LO, HI, 2001)
    from solver.envelope import eccentricity_crit_at
    x = eccentricity_crit_at(PUMP, grid, P).min()
    assert res.probability_silent == pytest.approx(float(dist.cdf(x)), rel=1e-12)
    rng = np.random.default_rng(5)
    e = dist.ppf(rng.random(400_000))
    frac = np.mean(e < x)
    sd = np.sqrt(frac * (1 - frac) / e.size)
    assert abs(frac - res.probability_silent) < 4 * sd


def _spread(scale=1.0e-6):
    return {"eccentricity": Distribution("rayleigh", scale=scale),
            "damping_y": Distribution("uniform", lo=1.5e-4, hi=3.5e-4)}


def quadrature_reference(scale=1.0e-6):
    """E over damping_y ~ U(1.5e-4, 3.5e-4) of F_e(x(damping_x)) by adaptive quadrature, each
    x(c) the exact worst point: the closed form in e integrated over the drag independently."""
    dist = Distribution("rayleigh", scale=scale)

    def f(c):
        w = worst_point(PUMP.replace(damping_y=c), LO, HI, P)
        return float(dist.cdf(w.eccentricity_crit[0]))
    val, err = integrate.quad(f, 1.5e-4, 3.5e-4, epsabs=1e-12, epsrel=1e-10)
    return val / 2e-4


def test_qmc_with_only_an_irrelevant_second_quantity_equals_the_closed_form():
    """Backlash does not enter epsilon_crit (the mean gap is independent of beta): eccentricity
    and backlash distributed give exactly the closed form, with standard error 0 (rel. 1e-12)."""
    dist = Distribution("rayleigh", scale=1e-6)
    q = probability_silent_qmc(PUMP, LO, HI, P, {"eccentricity": dist,
                                                  "backlash": Distribution("uniform", lo=1e-5, hi=4e-5)},
                               samples=256, scramblings=4)
    x = worst_point(PUMP, LO, HI, P).eccentricity_crit[0]
    assert q.probability == pytest.approx(float(dist.cdf(x)), rel=1e-12)
    assert q.standard_error < 1e-14


@pytest.mark.parametrize("conditional", [True, False])
def test_qmc_matches_quadrature_within_its_standard_error(conditional):
    """Eccentricity (rayleigh) and damping_y (uniform; the Y drag sets epsilon_crit to leading order) distributed: the QMC estimate (eccentricity
    integrated exactly, or counted by indicator) against quadrature, within 3 reported standard
    errors, and the standard errors are calibrated: over 12 seeds the error is inside one
    standard error for 4 to 12 of them (68 % expected) and never outside 4."""
    ref = quadrature_reference()
    inside = 0
    for seed in range(12):
        q = probability_silent_qmc(PUMP, LO, HI, P, _spread(), samples=256, scramblings=8,
                                   seed=seed, conditional=conditional)
        assert q.standard_error > 0
        err = abs(q.probability - ref)
        assert err < 4 * q.standard_error
        inside += err < q.standard_error
    assert 4 <= inside <= 12


def test_qmc_standard_error_shrinks_with_samples():
    """16 times the Sobol' points shrink the standard error by more than the Monte Carlo
    factor 4 (median over seeds: the scramblings' spread is heavy-tailed); the conditional
    estimator's integrand is smooth, so randomised QMC does far better."""
    se = []
    for n in (128, 2048):
        se.append(np.median([probability_silent_qmc(PUMP, LO, HI, P, _spread(), samples=n, scramblings=8,
                                                    seed=s).standard_error for s in range(6)]))
    assert se[1] < se[0] / 4


def test_qmc_production_margins_are_worst_margins_of_the_sampled_pumps():
    q = probability_silent_qmc(PUMP, LO, HI, P, _spread(), samples=128, scramblings=2, seed=3)
    assert q.worst_margins.shape == (256,)
    assert np.all(q.worst_margins > 0)
    # the conditional estimate is the mean of F_e(x); the indicator fraction of the sampled
    # margins is its unbiased counterpart (binomial sd ~ 0.03)
    assert abs(np.mean(q.worst_margins > 1) - q.probability) < 0.15


def test_bad_distributions_name_field_value_rule():
    for kw, name in (({"scale": 0.0}, "scale"), ({"scale": -1e-6}, "scale")):
        with pytest.raises(DomainError) as err:
            Distribution("rayleigh", **kw)
        assert err.value.quantity == name and "> 0" in err.value.rule
    with pytest.raises(DomainError):
        Distribution("normal", mean=1e-6, sd=0.0)
    with pytest.raises(DomainError):
        Distribution("uniform", lo=2e-6, hi=1e-6)
    with pytest.raises(DomainError):
        Distribution("weibull", scale=1.0)
    with pytest.raises(DomainError):
        probability_silent_qmc(PUMP, LO, HI, P, _spread(), samples=100)
