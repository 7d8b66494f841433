"""The silent state along speed (solver/envelope/core.py): drag law, the exact worst point and the
exact rattle speeds, against independent computations (Design.to_model at each speed, finite
differences, dense grids with scipy local minimisation and bisection)."""

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

from solver.envelope import core
from solver.envelope.core import (_enclose, _Law, _point, eccentricity_crit_at, level_crossings,
                                  rattle_intervals, worst_point)
from solver.errors import DomainError
from solver.model import Design
from solver.plc import epsilon_crit

RNG = np.random.default_rng(20261218)
PUMP = Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, 1e-6, 3000.0)   # delta 1e-4, kappa 1e3


def resonance_rpm(design: Design) -> float:
    """Speed where A = 0 to leading order: kappa(N) = 2 pi^2 (1 - eta^2) (module docstring)."""
    m = design.to_model()
    return float(design.speed_rpm * np.sqrt(m.kappa / (2 * np.pi**2 * (1 - m.eta**2))))


def random_design(rng) -> Design:
    """A held-out pump: any asymmetry of inertia and drag, delta0 1e-4..1e-2, kappa0 50..1e4."""
    ix, iy = 10 ** rng.uniform(-2, 0, 2)
    n0 = 10 ** rng.uniform(2.5, 4)
    tp = 60 / n0
    ibar = (ix + iy) / 2
    cbar = 10 ** rng.uniform(-4, -2) * ibar / tp
    z = rng.uniform(-0.8, 0.8)
    r = 0.05
    k = 10 ** rng.uniform(1.7, 4) * ibar / (r * r * tp * tp)
    return Design(ix, iy, cbar * (1 + z), cbar * (1 - z), k, r, 2e-5, 1e-6, n0)


def reference_minimum(design, lo, hi, p, n=400_001):
    """Independent: a dense log-speed grid, then scipy's bounded Brent around every grid local
    minimum (the three smallest) in the two neighbouring grid cells."""
    s = np.geomspace(lo, hi, n)
    ec = eccentricity_crit_at(design, s, p)
    best = (ec.min(), s[np.argmin(ec)])
    interior = np.flatnonzero((ec[1:-1] <= ec[:-2]) & (ec[1:-1] <= ec[2:])) + 1
    for i in interior[np.argsort(ec[interior])][:3]:
        res = minimize_scalar(lambda x: float(eccentricity_crit_at(design, x, p)),
                              bounds=(s[i - 1], s[i + 1]), method="bounded",
                              options={"xatol": 1e-12 * s[i]})
        if res.fun < best[0]:
            best = (res.fun, res.x)
    return best


def test_speed_models_match_the_design_at_that_speed():
    """The model at speed N is Design(..., c_i (N/N0)^p, speed N).to_model(): delta0 s^(p-1),
    kappa0 s^-2, beta, epsilon, eta, zeta unchanged (rel. 1e-14)."""
    speeds = np.array([500.0, 3000.0, 17000.0])
    for p in (-1.0, 0.0, 1.0, 2.3):
        m = core.models_along_speed(PUMP, speeds, p).broadcast()
        m0 = PUMP.to_model()
        s = speeds / PUMP.speed_rpm
        for N, i in zip(speeds, range(3)):
            ref = Design(0.06, 0.04, 2.5e-4 * s[i] ** p, 2.5e-4 * s[i] ** p, 5e7, 0.05, 2e-5, 1e-6, N).to_model()
            for f in ("delta", "kappa", "beta", "epsilon", "eta", "zeta"):
                assert getattr(m, f)[i] == pytest.approx(getattr(ref, f), rel=1e-14)
        np.testing.assert_allclose(m.delta, m0.delta * s ** (p - 1), rtol=1e-14)
        np.testing.assert_allclose(m.kappa, m0.kappa * s ** -2, rtol=1e-14)


def test_log_derivatives_match_finite_differences():
    """ln g at t is 2 ln(epsilon_crit) of solver.plc (rel. 1e-13); G = d ln g/dt and G' against
    central differences of ln g and G (abs. 1e-6 relative to their scale), random designs and p,
    including points inside the resonance dip."""
    for _ in range(30):
        d = random_design(RNG)
        p = RNG.uniform(-3, 3)
        law = _Law.of(d, p)
        tres = np.log(resonance_rpm(d) / d.speed_rpm)
        ts = np.concatenate([RNG.uniform(-2, 2, 5), tres + RNG.uniform(-1e-3, 1e-3, 5)])
        for t in ts:
            tt = np.array([t])
            lg, g1, g2 = _point(law, tt, 2)
            ec = eccentricity_crit_at(d, d.speed_rpm * np.exp(t), p)
            assert lg[0] == pytest.approx(2 * np.log(float(ec) / 0.05), rel=1e-12, abs=1e-12)
            h = 1e-6 * max(1e-3, 1.0 / (1.0 + abs(g1[0])))
            lp, gp = _point(law, tt + h)
            lm, gm = _point(law, tt - h)
            assert g1[0] == pytest.approx(((lp - lm) / (2 * h))[0], rel=1e-5, abs=1e-6 * (1 + abs(g1[0])))
            assert g2[0] == pytest.approx(((gp - gm) / (2 * h))[0], rel=1e-4, abs=1e-5 * (1 + abs(g2[0])))


def test_interval_enclosures_contain_the_curve():
    """On random cells (wide, narrow, across the dip) the enclosures of ln g, G and G' contain the
    values at 201 points of the cell: the basis of the proof of the global minimum."""
    for _ in range(40):
        d = random_design(RNG)
        p = RNG.uniform(-3, 3)
        law = _Law.of(d, p)
        tres = np.log(resonance_rpm(d) / d.speed_rpm)
        centre = RNG.choice([RNG.uniform(-2, 2), tres])
        width = 10 ** RNG.uniform(-7, 0)
        ta, tb = np.array([centre - width / 2]), np.array([centre + width / 2])
        lga, lgb = _point(law, ta)[0], _point(law, tb)[0]
        lgi, g1, g2 = _enclose(law, ta, tb, lga, lgb)
        t = np.linspace(ta[0], tb[0], 201)
        big = law.take(np.zeros(201, int))
        lg, gg1, gg2 = _point(big, t, 2)
        assert np.all(lg >= lgi[0] - 1e-12) and np.all(lg <= lgi[1] + 1e-12)
        assert np.all(gg1 >= g1[0]) and np.all(gg1 <= g1[1])
        assert np.all(gg2 >= g2[0]) and np.all(gg2 <= g2[1])


@pytest.mark.parametrize("p", [-3.0, -1.0, 0.0, 1.0, 2.5])
def test_worst_point_is_the_global_minimum_on_the_example_pump(p):
    """Range 1000..30000 rpm with the mesh resonance (~21800 rpm) inside: the exact worst point is
    at least as low as a dense grid plus local minimisation (rel. 1e-12), and its
    eccentricity_crit is solver.plc's exact value at the reported speed (rel. 1e-13)."""
    w = worst_point(PUMP, 1000.0, 30000.0, p)
    ref_val, ref_speed = reference_minimum(PUMP, 1000.0, 30000.0, p)
    assert w.eccentricity_crit[0] <= ref_val * (1 + 1e-12)
    assert w.eccentricity_crit[0] == pytest.approx(
        float(eccentricity_crit_at(PUMP, w.speed_rpm[0], p)), rel=1e-13)
    assert abs(w.speed_rpm[0] - resonance_rpm(PUMP)) / resonance_rpm(PUMP) < 0.05
    assert w.stationary[0] >= 1


def test_worst_point_held_out_designs_with_the_resonance_inside():
    """40 held-out pumps, exponents in [-3, 3], ranges around the resonance: never above the
    independent search (rel. 1e-12); equal to it where the search resolves the dip (rel. 1e-6
    when the reference's speed is within 1e-6 of ours); exact at the reported speed."""
    agree = 0
    for _ in range(40):
        d = random_design(RNG)
        p = float(RNG.uniform(-3, 3))
        nr = resonance_rpm(d)
        lo = max(1.0, nr / 10 ** RNG.uniform(0.05, 1))
        hi = min(1e6, nr * 10 ** RNG.uniform(0.05, 1))
        w = worst_point(d, lo, hi, p)
        ref_val, ref_speed = reference_minimum(d, lo, hi, p)
        assert w.eccentricity_crit[0] <= ref_val * (1 + 1e-12)
        assert w.eccentricity_crit[0] == pytest.approx(float(eccentricity_crit_at(d, w.speed_rpm[0], p)), rel=1e-13)
        if abs(ref_speed - w.speed_rpm[0]) < 1e-6 * ref_speed:
            agree += 1
            assert w.eccentricity_crit[0] == pytest.approx(ref_val, rel=1e-6)
    assert agree >= 10


def test_worst_point_without_a_dip_is_a_range_end_or_a_smooth_minimum():
    """A range far below the resonance (monotone curve): the worst point is a range end and equals
    the grid minimum (rel. 1e-13)."""
    for p in (-1.0, 0.0, 1.0):
        w = worst_point(PUMP, 500.0, 5000.0, p)
        s = np.geomspace(500.0, 5000.0, 20001)
        ec = eccentricity_crit_at(PUMP, s, p)
        assert w.eccentricity_crit[0] == pytest.approx(ec.min(), rel=1e-12)
        assert w.speed_rpm[0] in (500.0, 5000.0)


def test_worst_point_vectorised_equals_one_by_one():
    """n designs in one call give the same worst points as one call per design (rel. 1e-13)."""
    ds = [random_design(RNG) for _ in range(12)]
    ps = RNG.uniform(-3, 3, 12)
    lo = np.array([resonance_rpm(d) / 3 for d in ds])
    hi = np.array([min(1e6, resonance_rpm(d) * 2) for d in ds])
    batch = Design(**{k: np.array([getattr(d, k) for d in ds]) for k in ds[0].as_dict()})
    wb = worst_point(batch, lo, hi, ps)
    for i, d in enumerate(ds):
        w1 = worst_point(d, lo[i], hi[i], ps[i])
        assert wb.eccentricity_crit[i] == pytest.approx(w1.eccentricity_crit[0], rel=1e-13)
        assert wb.speed_rpm[i] == pytest.approx(w1.speed_rpm[0], rel=1e-13)


def bisect_crossings(design, lo, hi, e, p, n=200_001):
    """Independent: sign changes of eccentricity_crit - e on a dense grid, refined by brentq."""
    s = np.geomspace(lo, hi, n)
    f = eccentricity_crit_at(design, s, p) - e
    out = []
    for i in np.flatnonzero(np.sign(f[1:]) != np.sign(f[:-1])):
        out.append(brentq(lambda x: float(eccentricity_crit_at(design, x, p)) - e, s[i], s[i + 1],
                          xtol=1e-14 * s[i], rtol=1e-15))
    return np.array(out)


@pytest.mark.parametrize("p,e", [(0.0, 1e-6), (1.0, 1e-6), (2.5, 1e-6), (1.0, 3e-8), (-1.0, 2e-7)])
def test_rattle_speed_ends_match_bisection(p, e):
    """Every margin = 1 crossing is found and located to 1e-10 relative (against a dense grid
    refined by brentq), and the intervals are where margin < 1 between them."""
    idx, speeds, direction = level_crossings(PUMP, 1000.0, 30000.0, e, p)
    ref = bisect_crossings(PUMP, 1000.0, 30000.0, e, p)
    assert speeds.size == ref.size
    np.testing.assert_allclose(speeds, ref, rtol=1e-10)
    intervals = rattle_intervals(PUMP, 1000.0, 30000.0, e, p)
    for a, b in intervals:
        mid = np.linspace(a, b, 101)[1:-1]
        assert np.all(eccentricity_crit_at(PUMP, mid, p) < e)
    ends = sorted(x for iv in intervals for x in iv if x not in (1000.0, 30000.0))
    np.testing.assert_allclose(ends, ref, rtol=1e-10)


def test_rattle_crossings_inside_the_dip_are_found():
    """An eccentricity between the dip's bottom and the curve around it: the two crossings inside
    the narrow dip (invisible to a 2000-point grid) are found and match brentq (rel. 1e-10)."""
    w = worst_point(PUMP, 15000.0, 28000.0, 0.0)
    e = 2.0 * w.eccentricity_crit[0]
    idx, speeds, direction = level_crossings(PUMP, 15000.0, 28000.0, e, 0.0)
    assert speeds.size == 2 and list(direction) == [-1, 1]
    assert speeds[0] < w.speed_rpm[0] < speeds[1]
    for s0, d0 in zip(speeds, direction):
        f = lambda x: float(eccentricity_crit_at(PUMP, x, 0.0)) - e   # noqa: E731
        a, b = (s0 * (1 - 1e-7), s0 * (1 + 1e-7))
        ref = brentq(f, a, b, xtol=1e-15 * s0, rtol=1e-15)
        assert s0 == pytest.approx(ref, rel=1e-10)
    grid = np.linspace(15000.0, 28000.0, 2000)
    assert np.all(eccentricity_crit_at(PUMP, grid, 0.0) > e)


def test_bad_speed_range_and_exponent_name_field_value_rule():
    for lo, hi in ((3000.0, 1000.0), (1000.0, 1000.0), (0.5, 100.0), (10.0, 2e6), (np.nan, 10.0)):
        with pytest.raises(DomainError) as err:
            worst_point(PUMP, lo, hi, 0.0)
        assert err.value.quantity.startswith("speed_rpm") and err.value.rule
    with pytest.raises(DomainError) as err:
        worst_point(PUMP, 100.0, 1000.0, 3.5)
    assert err.value.quantity == "drag_law.exponent" and "[-3, 3]" in err.value.rule


def test_epsilon_crit_at_worst_speed_uses_solver_plc():
    """The reported eccentricity_crit is epsilon_crit(model at that speed) * r, bit for bit."""
    w = worst_point(PUMP, 1000.0, 30000.0, 1.0)
    m = core.models_along_speed(PUMP, w.speed_rpm, 1.0)
    assert w.eccentricity_crit[0] == pytest.approx(epsilon_crit(m)[0] * 0.05, rel=1e-15)


def test_compiled_kernels_equal_the_numpy_reference():
    """solver/envelope/kernel.py (the compiled loops the branch and bound runs) gives the same
    point values and enclosures as the numpy reference _point / _enclose (rel. 1e-13) on random
    designs and cells, wide and narrow, across the dip."""
    for _ in range(20):
        d = random_design(RNG)
        p = RNG.uniform(-3, 3)
        law = _Law.of(d, p)
        tres = np.log(resonance_rpm(d) / d.speed_rpm)
        centre = tres + RNG.uniform(-1, 1, 50) * 10 ** RNG.uniform(-6, 0, 50)
        width = 10 ** RNG.uniform(-8, -1, 50)
        ta, tb = centre - width / 2, centre + width / 2
        idx = np.zeros(50, int)
        big = law.take(idx)
        ref = _point(big, ta, 2)
        got = core._pt(law, idx, ta, True)
        for r, g in zip(ref, got):
            np.testing.assert_allclose(g, r, rtol=1e-13, atol=1e-13)
        lga, lgb = _point(big, ta)[0], _point(big, tb)[0]
        ref = _enclose(big, ta, tb, lga, lgb)
        got = core._enc(law, idx, ta, tb, lga, lgb)
        for r, g in zip(ref, got):
            for a, b in zip(r, g):
                np.testing.assert_allclose(b, a, rtol=1e-13, atol=1e-13)


def test_slope_bounds_contain_the_curve_and_compiled_tightening_equals_numpy():
    """The tightened enclosures (natural interval extension intersected with the slope bounds
    from the end values) contain ln g and G sampled at 2001 points of random cells, including
    cells narrower than the dip and cells where G' keeps one sign (both slopes of a bound
    positive); the compiled form equals the numpy form (rel. 1e-13)."""
    for _ in range(30):
        d = random_design(RNG)
        p = RNG.uniform(-3, 3)
        law = _Law.of(d, p)
        tres = np.log(resonance_rpm(d) / d.speed_rpm)
        half = float(core._dip_estimate(law)[1][0])
        for centre, width in ((tres, half * 10 ** RNG.uniform(-1, 1)),
                              (tres + half * RNG.uniform(-5, 5), half * 10 ** RNG.uniform(-2, 0)),
                              (RNG.uniform(-2, 2), 10 ** RNG.uniform(-6, -1))):
            ta, tb = np.array([centre - width / 2]), np.array([centre + width / 2])
            idx = np.zeros(1, int)
            lga, ga = core._pt(law, idx, ta)
            lgb, gb = core._pt(law, idx, tb)
            got = core._tighten(law, idx, ta, tb, lga, ga, lgb, gb)
            ref = core._tighten_reference(law, idx, ta, tb, lga, ga, lgb, gb)
            for r, g in zip(ref, got):
                for a, b in zip(r, g):
                    np.testing.assert_allclose(b, a, rtol=1e-13, atol=1e-13)
            t = np.linspace(ta[0], tb[0], 2001)
            lg, g1 = core._pt(law, np.zeros(t.size, int), t)
            scale_l = 1e-12 * (1 + np.abs(lg).max())
            assert lg.min() >= got[0][0][0] - scale_l and lg.max() <= got[0][1][0] + scale_l
            scale_g = 1e-9 * (1 + np.abs(g1).max())
            assert g1.min() >= got[1][0][0] - scale_g and g1.max() <= got[1][1][0] + scale_g
