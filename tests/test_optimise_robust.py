"""Speed-robust mass redistribution (solver/optimise/robust.py) against brute force.

References: the envelope's exact worst point (solver.envelope.worst_point, a proven global
minimum over speed), evaluated for every design of a grid of mass changes at once; the
single-speed optimum of solver.optimise.mass; the closed-form Rayleigh CDF. Tolerances are
stated on each assertion.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from solver.envelope import eccentricity_crit_at, worst_point
from solver.errors import DomainError
from solver.model import Design
from solver.optimise import optimise_mass

PUMP = Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, 1e-6, 3000.0)
BOX = {"max_removal_fraction_x": 0.2, "max_removal_fraction_y": 0.2,
       "max_addition_x": 0.02, "max_addition_y": 0.02}
# (speed range [rpm], drag exponent): below the mesh resonance, and with it inside (~22000 rpm)
CASES = [((1000.0, 6000.0), 0.0), ((1500.0, 8000.0), 1.0), ((1000.0, 30000.0), 0.0),
         ((2000.0, 25000.0), -1.0)]


def brute_worst(design, box, speeds, p, n=21):
    """Exact worst eccentricity_crit [m] over the speed range for a grid of mass changes."""
    xs = np.linspace(-box["max_removal_fraction_x"], box["max_addition_x"] / design.inertia_x, n)
    ys = np.linspace(-box["max_removal_fraction_y"], box["max_addition_y"] / design.inertia_y, n)
    gx, gy = (a.ravel() for a in np.meshgrid(xs, ys, indexing="ij"))
    d = Design(design.inertia_x * (1 + gx), design.inertia_y * (1 + gy), design.damping_x + 0 * gx,
               design.damping_y + 0 * gx, design.mesh_stiffness, design.pitch_radius,
               design.backlash, design.eccentricity, design.speed_rpm)
    w = worst_point(d, speeds[0], speeds[1], p)
    return gx, gy, w.eccentricity_crit


@pytest.mark.parametrize("speeds, p", CASES)
def test_robust_optimum_beats_brute_force_over_mass_changes_and_speeds(speeds, p):
    res = optimise_mass(PUMP, BOX, "max_worst_case_margin", speed_rpm_range=speeds,
                        drag_law={"exponent": p})
    assert res.status == "optimal"
    sr = res.speed_robust
    gx, gy, worst = brute_worst(PUMP, BOX, speeds, p)
    best = worst.max()
    ours = sr["worst_eccentricity_crit_after"]
    # at least as good as every grid point (1e-9 relative), and the grid's best is close
    assert ours >= best * (1 - 1e-9)
    assert ours <= best * (1 + 2e-2)
    # the reported worst is the exact envelope of the optimised design at the reported speed
    opt = res.design_optimised
    w = worst_point(opt, speeds[0], speeds[1], p)
    assert sr["worst_speed_rpm_after"] == pytest.approx(float(w.speed_rpm[0]), rel=1e-12)
    at = float(eccentricity_crit_at(opt, sr["worst_speed_rpm_after"], p))
    assert ours == pytest.approx(at, rel=1e-12)
    # and no speed of a dense grid does worse
    dense = np.geomspace(speeds[0], speeds[1], 20001)
    assert eccentricity_crit_at(opt, dense, p).min() >= ours * (1 - 1e-12)
    assert sr["worst_margin_after"] == pytest.approx(ours / PUMP.eccentricity, rel=1e-12)


@pytest.mark.parametrize("speeds, p", CASES)
def test_robust_optimum_never_worse_than_the_single_speed_optimum(speeds, p):
    single = optimise_mass(PUMP, BOX, "max_epsilon_crit")
    robust = optimise_mass(PUMP, BOX, "max_worst_case_margin", speed_rpm_range=speeds,
                           drag_law={"exponent": p})
    w = worst_point(single.design_optimised, speeds[0], speeds[1], p)
    assert robust.speed_robust["worst_eccentricity_crit_after"] >= \
        float(w.eccentricity_crit[0]) * (1 - 1e-9)


def test_min_modification_reaches_the_target_at_every_speed_with_least_change():
    speeds, p, target = (1000.0, 6000.0), 0.0, 0.9
    res = optimise_mass(PUMP, BOX, "min_modification", target_margin=target,
                        speed_rpm_range=speeds, drag_law={"exponent": p})
    assert res.status == "optimal"
    ours = res.speed_robust["worst_eccentricity_crit_after"]
    assert ours >= target * PUMP.eccentricity * (1 - 1e-9)
    gx, gy, worst = brute_worst(PUMP, BOX, speeds, p, n=41)
    ok = worst >= target * PUMP.eccentricity
    change = np.abs(gx) * PUMP.inertia_x + np.abs(gy) * PUMP.inertia_y
    assert res.objective_value <= change[ok].min() * (1 + 1e-9)
    # an unreachable target is infeasible (the best worst margin here is 0.973)
    bad = optimise_mass(PUMP, BOX, "min_modification", target_margin=1.2,
                        speed_rpm_range=speeds, drag_law={"exponent": p})
    assert bad.status == "infeasible"


def test_max_probability_silent_is_the_cdf_at_the_worst_eccentricity_crit():
    """One distributed eccentricity: P(silent at every speed) = F(worst eccentricity_crit), F the
    Rayleigh CDF 1 - exp(-e^2 / (2 s^2)); monotone, so its optimum is the worst-case one."""
    speeds, s = (1000.0, 6000.0), 5e-7
    dist = {"kind": "rayleigh", "scale": s}
    res = optimise_mass(PUMP, BOX, "max_probability_silent", speed_rpm_range=speeds,
                        eccentricity_distribution=dist)
    wc = optimise_mass(PUMP, BOX, "max_worst_case_margin", speed_rpm_range=speeds)
    e1 = res.speed_robust["worst_eccentricity_crit_after"]
    assert res.objective_value == pytest.approx(1 - math.exp(-e1**2 / (2 * s**2)), rel=1e-12)
    assert e1 == pytest.approx(wc.speed_robust["worst_eccentricity_crit_after"], rel=1e-9)
    gx, gy, worst = brute_worst(PUMP, BOX, speeds, 0.0)
    assert res.objective_value >= (1 - np.exp(-worst**2 / (2 * s**2))).max() * (1 - 1e-9)


@pytest.mark.parametrize("dist", [{"kind": "rayleigh", "scale": 5e-7},
                                  {"kind": "normal", "mean": 8e-7, "sd": 3e-7},
                                  {"kind": "uniform", "lo": 2e-7, "hi": 1.6e-6}])
def test_chance_constraint_holds_at_the_optimum_and_binds_min_modification(dist):
    speeds, q = (1000.0, 6000.0), 0.5
    res = optimise_mass(PUMP, BOX, "min_modification", target_margin=1e-3, speed_rpm_range=speeds,
                        eccentricity_distribution=dist, min_probability_silent=q)
    assert res.status == "optimal"
    assert res.speed_robust["probability_silent_after"] >= q * (1 - 1e-8)
    # it binds: a slightly smaller modification would break it (the grid cannot do better)
    gx, gy, worst = brute_worst(PUMP, BOX, speeds, 0.0, n=41)
    from solver.optimise.robust import as_distribution
    f = as_distribution(dist)
    ok = f.cdf(worst) >= q
    change = np.abs(gx) * PUMP.inertia_x + np.abs(gy) * PUMP.inertia_y
    assert res.objective_value <= change[ok].min() * (1 + 1e-9)
    impossible = optimise_mass(PUMP, BOX, "max_worst_case_margin", speed_rpm_range=speeds,
                               eccentricity_distribution=dist, min_probability_silent=0.999999)
    assert impossible.status == "infeasible"


@pytest.mark.parametrize("kw, field", [
    (dict(speed_rpm_range=[5000.0, 1000.0]), "speed_rpm_range"),
    (dict(speed_rpm_range=[3000.0, 3000.0]), "speed_rpm_range"),
    (dict(speed_rpm_range=[0.5, 3000.0]), "speed_rpm_range"),
    (dict(speed_rpm_range=[1000.0, 2e6]), "speed_rpm_range"),
    (dict(speed_rpm_range=[1000.0, 6000.0], drag_law={"exponent": 3.5}), "drag_law.exponent"),
    (dict(speed_rpm_range=[1000.0, 6000.0], drag_law={"exponent": -4}), "drag_law.exponent"),
    (dict(eccentricity_distribution={"kind": "rayleigh", "scale": 1e-6},
          min_probability_silent=1.0), "min_probability_silent"),
    (dict(eccentricity_distribution={"kind": "rayleigh", "scale": 1e-6},
          min_probability_silent=0.0), "min_probability_silent"),
    (dict(eccentricity_distribution={"kind": "rayleigh", "scale": -1e-6}),
     "eccentricity_distribution.scale"),
])
def test_bad_input_raises_domain_error_naming_the_field(kw, field):
    with pytest.raises(DomainError) as e:
        optimise_mass(PUMP, BOX, "max_worst_case_margin", **kw)
    assert e.value.quantity == field


def test_optimise_route_speed_robust_and_its_422s():
    from fastapi.testclient import TestClient

    from app.main import app
    c = TestClient(app)
    d = {k: float(v) for k, v in PUMP.as_dict().items()}
    r = c.post("/v1/optimise/mass", json={"design": d, "objective": "max_worst_case_margin",
                                          "constraints": BOX, "speed_rpm_range": [1000, 6000],
                                          "drag_law": {"exponent": 0}})
    assert r.status_code == 200
    sr = r.json()["speed_robust"]
    assert sr["verified"] and sr["worst_speed_rpm_after"] == pytest.approx(6000.0)
    assert sr["worst_margin_after"] == pytest.approx(r.json()["worst_case_margin_after"])
    for extra, field in (({"speed_rpm_range": [6000, 1000]}, "speed_rpm_range"),
                         ({"speed_rpm_range": [1000, 6000], "drag_law": {"exponent": 4}},
                          "drag_law.exponent"),
                         ({"speed_rpm_range": [1000, 6000], "min_probability_silent": 1.0,
                           "eccentricity_distribution": {"kind": "rayleigh", "scale": 5e-7}},
                          "min_probability_silent")):
        r = c.post("/v1/optimise/mass", json={"design": d, "objective": "max_worst_case_margin",
                                              "constraints": BOX, **extra})
        assert r.status_code == 422 and r.json()["detail"][0]["field"] == field


@pytest.mark.parametrize("speeds, p", [((1000.0, 6000.0), 0.0), ((1000.0, 30000.0), 0.0)])
def test_pure_redistribution_with_an_eccentricity_band_against_brute_force(speeds, p):
    """Total change 0 (a line in the mass changes) and an eccentricity band: the worst margin is
    min over speed of eccentricity_crit / (r epsilon_max)."""
    cons = {**BOX, "max_addition_x": 0.006, "max_addition_y": 0.006,
            "total_change_min": 0.0, "total_change_max": 0.0}
    band = [1e-5, 3e-5]
    res = optimise_mass(PUMP, cons, "max_worst_case_margin", speed_rpm_range=speeds,
                        drag_law={"exponent": p}, epsilon_range=band)
    assert res.status == "optimal"
    assert abs(res.delta_inertia_x + res.delta_inertia_y) < 1e-9
    xs = np.linspace(-0.2 * PUMP.inertia_x, 0.006, 401)          # dI_X; dI_Y = -dI_X
    ok = (-xs >= -0.2 * PUMP.inertia_y) & (-xs <= 0.006)
    xs = xs[ok]
    d = Design(PUMP.inertia_x + xs, PUMP.inertia_y - xs, PUMP.damping_x + 0 * xs,
               PUMP.damping_y + 0 * xs, PUMP.mesh_stiffness, PUMP.pitch_radius, PUMP.backlash,
               PUMP.eccentricity, PUMP.speed_rpm)
    worst = worst_point(d, speeds[0], speeds[1], p).eccentricity_crit / PUMP.pitch_radius / band[1]
    assert res.worst_case_margin_after >= worst.max() * (1 - 1e-9)
    assert res.worst_case_margin_after <= worst.max() * (1 + 1e-3)


def test_a_threshold_no_point_meets_is_infeasible_not_unconverged():
    """The chance constraint asks a worst eccentricity_crit above the best any mass change gives
    (the worst-case optimum): infeasible, with that best value in the message."""
    d = PUMP.replace(eccentricity=1e-3)
    cons = {"total_change_min": 0, "total_change_max": 0, "max_removal_fraction_x": 0.3,
            "max_removal_fraction_y": 0.3}
    res = optimise_mass(d, cons, "max_probability_silent", speed_rpm_range=[1, 1e6],
                        eccentricity_distribution={"kind": "rayleigh", "scale": 5e-7},
                        min_probability_silent=1e-9)
    assert res.status == "infeasible"
    best = optimise_mass(d, cons, "max_worst_case_margin", speed_rpm_range=[1, 1e6])
    assert best.speed_robust["worst_eccentricity_crit_after"] < 5e-7 * math.sqrt(-2 * math.log1p(-1e-9))


def test_concurrent_robust_solves_from_threads_match_serial():
    import threading
    rng = (1000.0, 30000.0)
    serial = optimise_mass(PUMP, BOX, "max_worst_case_margin", speed_rpm_range=rng)
    out = [None] * 6

    def work(i):
        out[i] = optimise_mass(PUMP, BOX, "max_worst_case_margin", speed_rpm_range=rng)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in out:
        assert r.status == "optimal"
        assert r.speed_robust["worst_eccentricity_crit_after"] == \
            serial.speed_robust["worst_eccentricity_crit_after"]


def _random_problem(rng):
    """A random pump (delta 3e-5..1e-2, kappa 1e2..1e5, eta, zeta in +-0.5), speed range, drag
    exponent and box of mass changes (the resonance is inside the range for some)."""
    delta, kappa = 10 ** rng.uniform(-4.5, -2), 10 ** rng.uniform(2, 5)
    eta, zeta = rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)
    ibar, rpm, r = 0.05, 3000.0, 0.05
    tp = 60 / rpm
    cbar = delta * ibar / tp
    d = Design(ibar * (1 + eta), ibar * (1 - eta), cbar * (1 + zeta), cbar * (1 - zeta),
               kappa * ibar / (r * r * tp * tp), r, 2 * r * 1e-3, r * 2e-5, rpm)
    lo = 10 ** rng.uniform(1, 4)
    hi = min(lo * 10 ** rng.uniform(0.2, 2), 1e6)
    p = float(rng.choice([-3, -1, 0, 0.5, 1, 3]))
    box = {"max_removal_fraction_x": float(rng.uniform(0.05, 0.5)),
           "max_removal_fraction_y": float(rng.uniform(0.05, 0.5)),
           "max_addition_x": float(rng.uniform(0, 1)) * d.inertia_x,
           "max_addition_y": float(rng.uniform(0, 1)) * d.inertia_y}
    return d, (lo, hi), p, box


@pytest.mark.parametrize("seed", range(8))
def test_random_problems_against_brute_force(seed):
    """max_worst_case_margin is at least the best of a 31 x 31 grid of mass changes (exact
    envelope at each); min_modification with a target 60 % of the way from the design's worst
    to the grid's best needs no more change than the cheapest grid point reaching it."""
    rng = np.random.default_rng(100 + seed)
    d, speeds, p, box = _random_problem(rng)
    gx, gy, worst = brute_worst(d, box, speeds, p, n=31)
    res = optimise_mass(d, box, "max_worst_case_margin", speed_rpm_range=speeds,
                        drag_law={"exponent": p})
    assert res.status == "optimal"
    assert res.speed_robust["worst_eccentricity_crit_after"] >= worst.max() * (1 - 1e-9)
    w0 = float(worst_point(d, *speeds, p).eccentricity_crit[0])
    target = (w0 + 0.6 * (worst.max() - w0)) / d.eccentricity
    res = optimise_mass(d, box, "min_modification", target_margin=float(target),
                        speed_rpm_range=speeds, drag_law={"exponent": p})
    assert res.status == "optimal"
    assert res.speed_robust["worst_eccentricity_crit_after"] >= target * d.eccentricity * (1 - 1e-9)
    ok = worst >= target * d.eccentricity
    change = np.abs(gx) * d.inertia_x + np.abs(gy) * d.inertia_y
    assert res.objective_value <= change[ok].min() * (1 + 1e-9)
