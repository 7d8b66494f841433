"""Mass redistribution (solver/optimise/mass.py) against independent references.

References: the exact closed form in solver.plc evaluated on numpy arrays of designs (a dense
brute-force grid of the feasible set, refined by zooming), scipy.optimize SLSQP from several
starts, the stiff-limit analytic optimum, and finite differences of re-solved optima.
Tolerances are stated on each assertion. Equation numbers are the paper's.
"""

from __future__ import annotations

import math
import threading

import numpy as np
import pytest
from scipy.optimize import minimize

from solver.optimise import mass as opt
from solver.errors import DomainError
from solver.model import Design
from solver.optimise import MassConstraints, optimise_mass, optimise_mass_batch
from solver.plc import epsilon_crit

PI2 = 2 * math.pi**2


def design_from(delta, kappa, eta, zeta, ibar=0.05, rpm=3000.0, r=0.05, beta=1e-3, eps=2e-4):
    """A dimensional design with the given non-dimensional model (physics.md table)."""
    tp = 60.0 / rpm
    cbar = delta * ibar / tp
    return Design(inertia_x=ibar * (1 + eta), inertia_y=ibar * (1 - eta),
                  damping_x=cbar * (1 + zeta), damping_y=cbar * (1 - zeta),
                  mesh_stiffness=kappa * ibar / (r**2 * tp**2), pitch_radius=r,
                  backlash=2 * r * beta, eccentricity=r * eps, speed_rpm=rpm)


BASE = design_from(delta=8e-4, kappa=4e3, eta=0.1, zeta=0.15)


# ---------------------------------------------------------------------------------------------
# Independent numpy reference of the problem (uses only solver.model and solver.plc)


class Reference:
    """Evaluate objective and constraints of a problem on arrays of x = dI / I0."""

    def __init__(self, design, cons: MassConstraints, objective="max_epsilon_crit",
                 target_margin=None, eps_band=None, scale_damping=False):
        self.d, self.c, self.obj = design, cons, objective
        self.target, self.band, self.scale = target_margin, eps_band, scale_damping
        self.ix0, self.iy0 = design.inertia_x, design.inertia_y
        lo = [-(cons.max_removal_fraction_x if cons.max_removal_fraction_x is not None else 0.999),
              -(cons.max_removal_fraction_y if cons.max_removal_fraction_y is not None else 0.999)]
        hi = [cons.max_addition_x / self.ix0 if cons.max_addition_x is not None else np.inf,
              cons.max_addition_y / self.iy0 if cons.max_addition_y is not None else np.inf]
        self.lo, self.hi = np.array(lo), np.array(hi)

    def designs(self, xx, xy):
        ix, iy = self.ix0 * (1 + xx), self.iy0 * (1 + xy)
        cx = self.d.damping_x * (1 + xx) if self.scale else self.d.damping_x + 0 * xx
        cy = self.d.damping_y * (1 + xy) if self.scale else self.d.damping_y + 0 * xy
        return self.d.replace(inertia_x=ix, inertia_y=iy, damping_x=cx, damping_y=cy)

    def ec(self, xx, xy):
        return epsilon_crit(self.designs(xx, xy).to_model())

    def constraint_values(self, xx, xy):
        """Every constraint as c(x) >= 0 (independent forms: kappa from the model, (22))."""
        out = []
        s = self.ix0 * xx + self.iy0 * xy
        c = self.c
        if c.total_change_min is not None:
            out.append((s - c.total_change_min) / self.ix0)
        if c.total_change_max is not None:
            out.append((c.total_change_max - s) / self.ix0)
        m = self.designs(xx, xy).to_model()
        if c.kappa_min_factor is not None:
            out.append(m.kappa / (c.kappa_min_factor * PI2) - 1)
        if c.kappa_max_factor is not None:
            out.append(1 - m.kappa / (c.kappa_max_factor * PI2))
        if c.rattle_m_max is not None:
            eps = self.band[1] if self.band else m.epsilon
            if c.rattle_form == "eq22_23":
                for mm in range(1, c.rattle_m_max + 1):
                    depth = math.pi * mm**2 * m.delta_y / (4 * (1 - m.eta**2))  # (22), (23)
                    out.append((m.beta - (eps if mm % 2 else 0.0) - depth) / m.beta)
            else:  # the whole leading-order flight: c u (m - u) + 2 eps sin^2(pi u) < 2 beta
                drift = 2 * math.pi * m.delta_y / (1 - m.eta**2)
                out.append(1 - drift / self.c_star(m.beta, eps, c.rattle_m_max))
        if self.obj == "min_modification":
            out.append(self.ec(xx, xy) / (self.target * m.epsilon) - 1)
        return out

    @staticmethod
    def c_star(beta, eps, m_max):
        """min over u of (2 beta - 2 eps sin^2(pi u)) / (u (m - u)), dense grid + parabola."""
        beta, eps = float(np.ravel(beta)[0]), float(np.ravel(eps)[0])
        u = np.linspace(0, m_max / 2, 200001)[1:]
        h = (2 * beta - 2 * eps * np.sin(np.pi * u) ** 2) / (u * (m_max - u))
        k = int(np.argmin(h))
        if 0 < k < len(u) - 1:   # vertex of the parabola through the three points
            h0, h1, h2 = h[k - 1:k + 2]
            return h1 - 0.125 * (h2 - h0) ** 2 / (h2 - 2 * h1 + h0)
        return h[k]

    def feasible(self, xx, xy, tol=0.0):
        ok = (xx >= self.lo[0]) & (xx <= self.hi[0]) & (xy >= self.lo[1]) & (xy <= self.hi[1])
        # constraints are evaluated on points clipped into the box (I > 0); outside, ok is False
        xx, xy = np.clip(xx, self.lo[0], self.hi[0]), np.clip(xy, self.lo[1], self.hi[1])
        for v in self.constraint_values(xx, xy):
            ok &= v >= -tol
        return ok

    def merit(self, xx, xy):
        """Value to MAXIMISE: epsilon_crit, or minus the modification [kg m^2]."""
        if self.obj == "min_modification":
            return -(self.ix0 * np.abs(xx) + self.iy0 * np.abs(xy))
        return self.ec(xx, xy)

    def brute_force(self, n=301, zoom=24):
        """Dense grid of the feasible set, then grids around the best point shrinking 3x a level
        (slow enough that the best point can walk along a wedge into the optimal vertex)."""
        eq = (self.c.total_change_min is not None and self.c.total_change_min
              == self.c.total_change_max)
        best = None
        top = np.minimum(self.hi, 3.0)   # unbounded additions: search up to 3x the inertia
        span = (top - self.lo) / n * 10
        lo, hi = self.lo.copy(), top.copy()
        for level in range(zoom + 1):
            if eq:  # a line: parametrise by x_X
                gx = np.linspace(lo[0], hi[0], 20 * n if level == 0 else 201)
                gy = (self.c.total_change_min - self.ix0 * gx) / self.iy0
            else:
                ax = [np.linspace(lo[i], hi[i], n if level == 0 else 41) for i in range(2)]
                gx, gy = np.meshgrid(*ax, indexing="ij")
                gx, gy = gx.ravel(), gy.ravel()
            if best is not None:
                gx, gy = np.append(gx, best[1]), np.append(gy, best[2])
            ok = self.feasible(gx, gy)
            if not ok.any():
                break
            val = np.where(ok, self.merit(np.clip(gx, self.lo[0], top[0]),
                                          np.clip(gy, self.lo[1], top[1])), -np.inf)
            k = int(np.argmax(val))
            best = (val[k], gx[k], gy[k])
            if level:
                span = span / 3
            lo = np.maximum(self.lo, np.array([best[1], best[2]]) - span)
            hi = np.minimum(top, np.array([best[1], best[2]]) + span)
        return best

    def slsqp(self, starts):
        """scipy SLSQP on the same problem (finite-difference gradients) from several starts."""
        def f(x):
            v = self.merit(x[0], x[1])
            return -math.log(v) if self.obj != "min_modification" else -v / self.ix0
        cons = [{"type": "ineq", "fun": (lambda x, i=i: self.constraint_values(x[0], x[1])[i])}
                for i in range(len(self.constraint_values(0.0, 0.0)))]
        best = None
        for x0 in starts:
            r = minimize(f, np.asarray(x0, float), method="SLSQP",
                         bounds=list(zip(self.lo, self.hi)), constraints=cons,
                         options={"ftol": 1e-14, "maxiter": 300})
            if r.success and self.feasible(r.x[0], r.x[1], tol=1e-9):
                val = self.merit(r.x[0], r.x[1])
                if best is None or val > best[0]:
                    best = (val, r.x[0], r.x[1])
        return best


def random_problem(rng, i):
    """Design spanning near-resonant to stiff meshes; constraint mix cycling with i."""
    delta = 10 ** rng.uniform(-4, -2.3)
    kappa = 10 ** rng.uniform(1.4, 4.5)
    eta, zeta = rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)
    eps = 10 ** rng.uniform(-5, -3.5)
    d = design_from(delta, kappa, eta, zeta, ibar=10 ** rng.uniform(-3, 0), eps=eps, beta=1.0)
    kw = dict(max_removal_fraction_x=rng.uniform(0.05, 0.5),
              max_removal_fraction_y=rng.uniform(0.05, 0.5),
              max_addition_x=rng.uniform(0.0, 0.6) * d.inertia_x,
              max_addition_y=rng.uniform(0.0, 0.6) * d.inertia_y)
    kind = i % 4
    if kind == 1:
        kw.update(total_change_min=0.0, total_change_max=0.0)
    elif kind == 2:
        kw.update(total_change_min=-0.1 * d.inertia_x, total_change_max=0.05 * d.inertia_y)
    elif kind == 3:
        m = d.to_model()
        m_max = int(rng.integers(1, 4))
        depth = math.pi * m_max**2 * m.delta_y / (4 * (1 - m.eta**2))
        # half backlash between the design's need and 1.3x of it: the rattle row can bind
        beta = (eps if m_max % 2 else 0.0) + depth * rng.uniform(1.0, 1.3)
        if m_max >= 2:
            beta = max(beta, math.pi * (2 * (m_max // 2)) ** 2 * m.delta_y / (4 * (1 - m.eta**2))
                       * rng.uniform(1.0, 1.3))
        d = d.replace(backlash=2 * d.pitch_radius * beta)
        kw.update(rattle_m_max=m_max)
    return d, MassConstraints(**kw)


def slsqp_starts(ref):
    return [(0.0, 0.0), tuple(ref.lo), tuple(ref.hi), (ref.lo[0], ref.hi[1]),
            (ref.hi[0], ref.lo[1])]


# ---------------------------------------------------------------------------------------------
# The objective expression


def test_casadi_epsilon_crit_matches_plc():
    """CasADi expression == solver.plc.epsilon_crit (exact closed form) to 1e-12 relative."""
    rng = np.random.default_rng(1)
    worst = 0.0
    for _ in range(60):
        d = design_from(10 ** rng.uniform(-5, -1), 10 ** rng.uniform(0.5, 6),
                        rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9))
        for scale in (False, True):
            f = opt.casadi_epsilon_crit(d, scale_damping=scale)
            dx, dy = rng.uniform(-0.5, 0.5) * d.inertia_x, rng.uniform(-0.5, 0.5) * d.inertia_y
            ref = Reference(d, MassConstraints(), scale_damping=scale)
            exact = ref.ec(dx / d.inertia_x, dy / d.inertia_y)
            worst = max(worst, abs(float(f([dx, dy])) / exact - 1))
    assert worst < 1e-12


def test_rattle_row_reduces_to_eq22():
    """pi m^2 c_Y T_p (1/I_X + 1/I_Y) / 8 == pi m^2 delta_Y / (4 (1 - eta^2)): (22) at zeta = 0."""
    for zeta in (0.0, 0.3):
        d = design_from(1e-3, 1e3, 0.2, zeta)
        m = d.to_model()
        row = opt._rattle_ratio(d.inertia_x, d.inertia_y, d.damping_y, float(d.period),
                                m.beta, 9) * m.beta
        eq22 = math.pi * 9 * m.delta * (1 - zeta) / (4 * (1 - m.eta**2))    # (22), m = 3
        assert row == pytest.approx(eq22, rel=1e-13)


# ---------------------------------------------------------------------------------------------
# Optimum vs brute force and SLSQP


@pytest.mark.parametrize("i", range(24))
def test_max_epsilon_crit_matches_brute_force_and_slsqp(i):
    """24 random problems: IPOPT's optimum == refined brute-force grid (1e-6 relative in
    epsilon_crit), and no SLSQP start finds a better feasible point (beyond 1e-9)."""
    rng = np.random.default_rng(100 + i)
    d, cons = random_problem(rng, i)
    res = optimise_mass(d, cons)
    ref = Reference(d, cons)
    bf = ref.brute_force()
    assert res.status == "optimal", res.solver
    assert res.epsilon_crit_after == pytest.approx(bf[0], rel=1e-6)
    xx, xy = res.delta_inertia_x / d.inertia_x, res.delta_inertia_y / d.inertia_y
    assert ref.feasible(xx, xy, tol=1e-9)
    sq = ref.slsqp(slsqp_starts(ref))
    assert sq is not None
    assert res.epsilon_crit_after >= sq[0] * (1 - 1e-9)
    # the reported value is the exact plc value of the reported design
    assert res.epsilon_crit_after == pytest.approx(
        float(epsilon_crit(res.design_optimised.to_model())), rel=1e-12)


@pytest.mark.parametrize("i", range(6))
def test_min_modification_matches_brute_force(i):
    """Least |dI_X| + |dI_Y| reaching the target margin == refined brute force (1e-5 relative)."""
    rng = np.random.default_rng(200 + i)
    d, cons = random_problem(rng, 4 * i + (i % 3))   # kinds 0, 1, 2
    cons = cons.replace(max_addition_x=0.6 * d.inertia_x, max_addition_y=0.6 * d.inertia_y)
    best = Reference(d, cons).brute_force()[0]
    margin0 = float(epsilon_crit(d.to_model())) / d.to_model().epsilon
    target = margin0 * (1 + 0.5 * (best / float(epsilon_crit(d.to_model())) - 1))
    res = optimise_mass(d, cons, "min_modification", target_margin=target)
    ref = Reference(d, cons, "min_modification", target_margin=target)
    bf = ref.brute_force()
    assert res.status == "optimal", res.solver
    assert res.objective_value == pytest.approx(-bf[0], rel=1e-5)
    assert res.margin_after >= target * (1 - 1e-9)
    assert {a.name for a in res.active_constraints} >= {"target_margin"}


def test_worst_case_margin_reduces_to_max_epsilon_crit():
    """(c) epigraph: the optimum is (a)'s, worst at epsilon_max; with a rattle row it is (a)
    with the band's robust row beta > epsilon_max + ... (22)."""
    cons = MassConstraints(max_removal_fraction_x=0.3, max_removal_fraction_y=0.2,
                           max_addition_x=0.01, max_addition_y=0.01)
    band = (1e-4, 3e-4)
    a = optimise_mass(BASE, cons)
    c = optimise_mass(BASE, cons, "max_worst_case_margin", epsilon_range=band)
    assert c.status == a.status == "optimal"
    assert c.epsilon_crit_after == pytest.approx(a.epsilon_crit_after, rel=1e-9)
    assert c.worst_case_margin_after == pytest.approx(a.epsilon_crit_after / band[1], rel=1e-9)
    assert c.objective_value == pytest.approx(c.worst_case_margin_after, rel=1e-12)
    m = BASE.to_model()
    beta = band[1] + 1.05 * math.pi * m.delta_y / (4 * (1 - m.eta**2))  # (22), m = 1
    d = BASE.replace(backlash=2 * BASE.pitch_radius * beta)
    rc = cons.replace(rattle_m_max=1)
    c2 = optimise_mass(d, rc, "max_worst_case_margin", epsilon_range=band)
    a2 = optimise_mass(d.replace(eccentricity=band[1] * d.pitch_radius), rc)
    assert c2.status == a2.status == "optimal"
    assert c2.epsilon_crit_after == pytest.approx(a2.epsilon_crit_after, rel=1e-8)
    assert any(x.name == "rattle_m1" for x in c2.active_constraints)


# ---------------------------------------------------------------------------------------------
# Stiff limit: epsilon_crit ~ c_Y T_p (1/I_X + 1/I_Y) / (2 pi)


STIFF = design_from(delta=2e-4, kappa=1e9, eta=0.1, zeta=0.0)


def stiff_eps(ix, iy, d=STIFF):
    """Leading order of epsilon_crit as kappa -> inf: delta_Y / (pi (1 - eta^2)), (8) with (11)."""
    return d.damping_y * float(d.period) * (1 / ix + 1 / iy) / (2 * math.pi)


def test_stiff_limit_removal_only_removes_the_most_from_both_shafts():
    """1/I_X + 1/I_Y falls with either inertia: with removal limits only, remove the maximum
    from both shafts (analytic vertex; x to 1e-9, epsilon_crit to the stiff form 1e-6)."""
    cons = MassConstraints(max_removal_fraction_x=0.25, max_removal_fraction_y=0.4)
    res = optimise_mass(STIFF, cons)
    assert res.status == "optimal"
    assert res.delta_inertia_x == pytest.approx(-0.25 * STIFF.inertia_x, rel=1e-9)
    assert res.delta_inertia_y == pytest.approx(-0.4 * STIFF.inertia_y, rel=1e-9)
    ix, iy = 0.75 * STIFF.inertia_x, 0.6 * STIFF.inertia_y
    assert res.epsilon_crit_after == pytest.approx(stiff_eps(ix, iy), rel=1e-6)
    assert {a.name for a in res.active_constraints} == {"max_removal_fraction_x",
                                                         "max_removal_fraction_y"}


@pytest.mark.parametrize("rx, ry", [(0.1, 0.3), (0.3, 0.1), (0.2, 0.2)])
def test_stiff_limit_pure_redistribution_picks_the_better_end(rx, ry):
    """Pure redistribution dI_Y = -dI_X: 1/(I_X - u) + 1/(I_Y + u) is convex in u, so the optimum
    is an end: u = r_X I_X (strip X) or u = -r_Y I_Y (strip Y), whichever is larger."""
    cons = MassConstraints(max_removal_fraction_x=rx, max_removal_fraction_y=ry,
                           total_change_min=0.0, total_change_max=0.0)
    ix, iy = STIFF.inertia_x, STIFF.inertia_y
    ends = {rx * ix: 1 / (ix - rx * ix) + 1 / (iy + rx * ix),
            -ry * iy: 1 / (ix + ry * iy) + 1 / (iy - ry * iy)}
    u = max(ends, key=ends.get)
    res = optimise_mass(STIFF, cons)
    assert res.status == "optimal"
    assert res.delta_inertia_x == pytest.approx(-u, rel=1e-9)
    assert res.delta_inertia_y == pytest.approx(u, rel=1e-9)
    assert res.epsilon_crit_after == pytest.approx(stiff_eps(ix - u, iy + u), rel=1e-6)


# ---------------------------------------------------------------------------------------------
# Multipliers vs finite differences of the re-solved optimum


def _perturbed(design, cons, name, h, target):
    if name == "target_margin":
        return design, cons, target + h
    if name.startswith("rattle"):  # bound = beta - epsilon: perturb beta
        return design.replace(backlash=design.backlash + 2 * design.pitch_radius * h), cons, target
    if name.startswith("total_change") and cons.total_change_min == cons.total_change_max:
        # an equality row: moving its common value moves the active side (same derivative)
        v = cons.total_change_min + h
        return design, cons.replace(total_change_min=v, total_change_max=v), target
    return design, cons.replace(**{name: getattr(cons, name) + h}), target


MULTIPLIER_CASES = [
    ("max_epsilon_crit", BASE, MassConstraints(max_removal_fraction_x=0.2,
                                               max_removal_fraction_y=0.3,
                                               max_addition_x=0.004, max_addition_y=0.003)),
    ("max_epsilon_crit", BASE, MassConstraints(max_removal_fraction_x=0.2,
                                               max_removal_fraction_y=0.3,
                                               total_change_min=-0.004, total_change_max=0.01)),
    ("max_epsilon_crit", BASE, MassConstraints(max_removal_fraction_x=0.5,
                                               max_removal_fraction_y=0.5, max_addition_x=0.01,
                                               max_addition_y=0.01, kappa_max_factor=260.0)),
    ("max_epsilon_crit", BASE.replace(backlash=2 * BASE.pitch_radius * 8e-4),
     MassConstraints(max_removal_fraction_x=0.5, max_removal_fraction_y=0.5,
                     max_addition_x=0.01, max_addition_y=0.01, rattle_m_max=1)),
    ("max_epsilon_crit", BASE, MassConstraints(max_removal_fraction_x=0.0,
                                               max_removal_fraction_y=0.3, max_addition_x=0.002,
                                               max_addition_y=0.01, total_change_min=0.0,
                                               total_change_max=0.0)),
    ("min_modification", BASE, MassConstraints(max_removal_fraction_x=0.5,
                                               max_removal_fraction_y=0.05,
                                               max_addition_x=0.01, max_addition_y=0.01)),
    ("min_modification", BASE, MassConstraints(max_removal_fraction_x=0.5,
                                               max_removal_fraction_y=0.1,
                                               max_addition_x=0.01, max_addition_y=0.01)),
    # even M with 2 pi^2 epsilon > c: the leading-order row binds off mid-flight
    ("max_epsilon_crit", BASE.replace(eccentricity=1e-3 * BASE.pitch_radius,
                                      backlash=2 * BASE.pitch_radius * 2.5e-3),
     MassConstraints(max_removal_fraction_x=0.3, max_removal_fraction_y=0.3,
                     max_addition_x=0.02, max_addition_y=0.02, rattle_m_max=2)),
    ("max_worst_case_margin", BASE, MassConstraints(max_removal_fraction_x=0.2,
                                                    max_removal_fraction_y=0.3,
                                                    total_change_min=-0.004,
                                                    total_change_max=0.01)),
    ("max_worst_case_margin", BASE.replace(backlash=2 * BASE.pitch_radius * 9e-4),
     MassConstraints(max_removal_fraction_x=0.5, max_removal_fraction_y=0.5,
                     max_addition_x=0.01, max_addition_y=0.01, rattle_m_max=1)),
]
BAND = (1e-4, 3e-4)   # epsilon_range of the max_worst_case_margin cases [rad]


@pytest.mark.parametrize("objective, design, cons", MULTIPLIER_CASES)
def test_multipliers_match_finite_differences(objective, design, cons):
    """d(objective value)/d(bound) from lam_x / lam_g == central differences of re-solved
    optima (h = 1e-6 of the bound's scale; agreement 1e-4 relative)."""
    target = 1.1 * float(epsilon_crit(design.to_model())) / design.to_model().epsilon \
        if objective == "min_modification" else None
    band = BAND if objective == "max_worst_case_margin" else None
    res = optimise_mass(design, cons, objective, target_margin=target, epsilon_range=band)
    assert res.status == "optimal"
    assert res.active_constraints, "case must have an active constraint"
    for a in res.active_constraints:
        scale = max(abs(a.bound), 1e-3 if a.unit == "kg m^2" else 1.0)
        if a.unit == "rad":
            scale = design.to_model().beta
        h = 1e-6 * scale
        vals = []
        for sgn in (+1, -1):
            d2, c2, t2 = _perturbed(design, cons, a.name, sgn * h, target)
            r2 = optimise_mass(d2, c2, objective, target_margin=t2, epsilon_range=band)
            assert r2.status == "optimal"
            vals.append(r2.objective_value)
        fd = (vals[0] - vals[1]) / (2 * h)
        assert a.multiplier == pytest.approx(fd, rel=1e-4, abs=1e-6 * abs(res.objective_value)
                                             / scale), a


# ---------------------------------------------------------------------------------------------
# Infeasible, unbounded, bad constraints, not converged


def test_unreachable_target_margin_is_infeasible():
    cons = MassConstraints(max_removal_fraction_x=0.1, max_removal_fraction_y=0.1,
                           max_addition_x=0.001, max_addition_y=0.001)
    res = optimise_mass(BASE, cons, "min_modification", target_margin=1e3)
    assert res.status == "infeasible"
    assert res.design_optimised is None and res.epsilon_crit_after is None
    assert res.epsilon_crit_before == pytest.approx(float(epsilon_crit(BASE.to_model())),
                                                    rel=1e-14)


def test_incompatible_linear_limits_are_infeasible():
    cons = MassConstraints(max_removal_fraction_x=0.1, max_removal_fraction_y=0.1,
                           max_addition_x=0.0, max_addition_y=0.0, total_change_min=0.001)
    assert optimise_mass(BASE, cons).status == "infeasible"
    # kappa >= 1e6 * 2 pi^2 needs a total inertia the removal limits cannot reach
    cons = MassConstraints(max_removal_fraction_x=0.1, max_removal_fraction_y=0.1,
                           kappa_min_factor=1e6)
    assert optimise_mass(BASE, cons).status == "infeasible"


def test_rattle_row_that_no_mass_change_meets_is_infeasible():
    """(22): with beta < epsilon + pi delta_Y/(4(1-eta^2)) at the heaviest allowed shafts."""
    m = BASE.to_model()
    beta = m.epsilon + 0.5 * math.pi * m.delta_y / (4 * (1 - m.eta**2))
    d = BASE.replace(backlash=2 * BASE.pitch_radius * beta)
    cons = MassConstraints(max_removal_fraction_x=0.1, max_removal_fraction_y=0.1,
                           max_addition_x=0.1 * d.inertia_x, max_addition_y=0.1 * d.inertia_y,
                           rattle_m_max=1)
    assert optimise_mass(d, cons).status == "infeasible"
    d2 = BASE.replace(backlash=BASE.eccentricity)  # beta = epsilon / 2 < epsilon
    assert optimise_mass(d2, cons).status == "infeasible"


def test_no_removal_limit_is_reported_unbounded_not_optimal():
    """Without a structural limit the optimiser would strip a shaft: no optimum is reported."""
    res = optimise_mass(STIFF, MassConstraints(max_removal_fraction_y=0.2))
    assert res.status == "unbounded" and "unbounded" in res.solver.message
    assert res.solver.missing_limits == ("max_removal_fraction_x",)
    assert res.design_optimised is None and res.epsilon_crit_after is None
    # giving the limit it names makes it bounded
    fixed = optimise_mass(STIFF, MassConstraints(max_removal_fraction_x=0.2,
                                                 max_removal_fraction_y=0.2))
    assert fixed.status == "optimal"


@pytest.mark.parametrize("kw", [
    {"max_removal_fraction_x": 1.0}, {"max_removal_fraction_y": -0.1},
    {"max_removal_fraction_x": float("nan")}, {"max_addition_x": -1e-3},
    {"total_change_min": 0.01, "total_change_max": 0.0},
    {"kappa_min_factor": 10.0, "kappa_max_factor": 5.0}, {"kappa_min_factor": 0.0},
    {"kappa_avoid_band": (5.0, 2.0)}, {"rattle_m_max": 0}, {"rattle_m_max": 1.5},
    {"rattle_m_max": 2, "rattle_form": "exact"},
])
def test_bad_constraints_raise_domain_error(kw):
    with pytest.raises(DomainError) as e:
        optimise_mass(BASE, kw)
    assert e.value.quantity in kw


@pytest.mark.parametrize("objective, kw, quantity", [
    ("min_modification", {"target_margin": -1.0}, "target_margin"),
    ("min_modification", {}, "target_margin"),
    ("max_worst_case_margin", {"epsilon_range": (3e-4, 1e-4)}, "epsilon_range"),
    ("max_noise", {}, "objective"),
])
def test_bad_objective_raises_domain_error(objective, kw, quantity):
    with pytest.raises(DomainError) as e:
        optimise_mass(BASE, MassConstraints(max_removal_fraction_x=0.1), objective, **kw)
    assert e.value.quantity == quantity


def test_unknown_constraint_key_raises_domain_error():
    with pytest.raises(DomainError):
        optimise_mass(BASE, {"max_removal_fraction_z": 0.1})


def test_not_converged_is_never_reported_optimal(monkeypatch):
    real = opt._Built.solve

    def capped(self, **kw):
        out, st = real(self, **kw)
        return out, {**st, "success": False, "return_status": "Maximum_Iterations_Exceeded"}

    monkeypatch.setattr(opt._Built, "solve", capped)
    res = optimise_mass(BASE, MassConstraints(max_removal_fraction_x=0.2,
                                              max_removal_fraction_y=0.2))
    assert res.status == "not_converged"
    assert res.design_optimised is None and res.epsilon_crit_after is None


# ---------------------------------------------------------------------------------------------
# Other constraint forms and options


def test_kappa_avoid_band_keeps_kappa_outside_and_takes_the_better_side():
    kappa0 = BASE.to_model().kappa
    lo, hi = 0.9 * kappa0 / PI2, 1.5 * kappa0 / PI2       # the design sits inside the band
    cons = MassConstraints(max_removal_fraction_x=0.6, max_removal_fraction_y=0.6,
                           max_addition_x=0.05, max_addition_y=0.05, kappa_avoid_band=(lo, hi))
    res = optimise_mass(BASE, cons)
    assert res.status == "optimal"
    kappa = res.design_optimised.to_model().kappa
    assert kappa <= lo * PI2 * (1 + 1e-9) or kappa >= hi * PI2 * (1 - 1e-9)
    sides = [optimise_mass(BASE, cons.replace(kappa_avoid_band=None, kappa_max_factor=lo)),
             optimise_mass(BASE, cons.replace(kappa_avoid_band=None, kappa_min_factor=hi))]
    assert res.epsilon_crit_after == pytest.approx(max(s.epsilon_crit_after for s in sides
                                                       if s.status == "optimal"), rel=1e-12)


def test_scale_damping_matches_brute_force():
    cons = MassConstraints(max_removal_fraction_x=0.3, max_removal_fraction_y=0.3,
                           max_addition_x=0.01, max_addition_y=0.01)
    d = design_from(3e-3, 40.0, 0.2, -0.1)       # near resonance: additions can help
    res = optimise_mass(d, cons, scale_damping=True)
    bf = Reference(d, cons, scale_damping=True).brute_force()
    assert res.status == "optimal"
    assert res.epsilon_crit_after == pytest.approx(bf[0], rel=1e-6)
    ratio = res.design_optimised.damping_x / d.damping_x
    assert ratio == pytest.approx(res.design_optimised.inertia_x / d.inertia_x, rel=1e-14)


def test_result_fields_before_and_after():
    cons = MassConstraints(max_removal_fraction_x=0.2, max_removal_fraction_y=0.2,
                           total_change_min=0.0, total_change_max=0.0)
    res = optimise_mass(BASE, cons)
    m = BASE.to_model()
    assert res.margin_before == pytest.approx(res.epsilon_crit_before / m.epsilon, rel=1e-14)
    assert res.margin_after == pytest.approx(res.epsilon_crit_after / m.epsilon, rel=1e-14)
    assert res.eccentricity_crit_after == pytest.approx(
        res.epsilon_crit_after * BASE.pitch_radius, rel=1e-14)
    assert res.delta_inertia_x + res.delta_inertia_y == pytest.approx(0.0, abs=1e-12)
    assert res.epsilon_crit_after > res.epsilon_crit_before
    assert res.solver.iterations > 0 and res.solver.time > 0


# ---------------------------------------------------------------------------------------------
# Reuse and thread safety


def test_solver_built_once_per_structure_and_reused_by_batch():
    cons = MassConstraints(max_removal_fraction_x=0.2, max_removal_fraction_y=0.1,
                           max_addition_x=0.01, max_addition_y=0.01)
    optimise_mass(BASE, cons)
    n = len(opt._SOLVERS)
    built = dict(opt._SOLVERS)
    rng = np.random.default_rng(7)
    designs = [design_from(10 ** rng.uniform(-4, -3), 10 ** rng.uniform(2, 4),
                           rng.uniform(-0.3, 0.3), 0.0) for _ in range(20)]
    batch = optimise_mass_batch(designs, cons)
    assert len(opt._SOLVERS) == n and all(opt._SOLVERS[k] is v for k, v in built.items())
    for d, r in zip(designs, batch):
        assert r.status == "optimal"
        assert r.epsilon_crit_after == pytest.approx(optimise_mass(d, cons).epsilon_crit_after,
                                                     rel=1e-12)


def test_concurrent_solves_from_threads_are_safe_and_correct():
    """Eight threads of single solves and one of batch (joint) solves share the cached IPOPT
    objects (one lock each); without the lock two threads calling one IPOPT object at once crash
    the process (seen: segfault). Results equal the serial ones (batch: 1e-8)."""
    rng = np.random.default_rng(11)
    problems = [random_problem(rng, i) for i in range(16)]
    serial = [optimise_mass(d, c).epsilon_crit_after for d, c in problems]
    results, errors = {}, []

    def work(tid):
        try:
            for rep in range(3):
                for k in range(tid % 4, len(problems), 4):
                    d, c = problems[k]
                    results[(tid, rep, k)] = optimise_mass(d, c).epsilon_crit_after
        except Exception as exc:  # noqa: BLE001
            errors.append(exc)

    def batch_work():
        try:
            for rep in range(3):
                out = optimise_mass_batch([d for d, _ in problems], [c for _, c in problems])
                results.update({("batch", rep, k): r.epsilon_crit_after
                                for k, r in enumerate(out)})
        except Exception as exc:  # noqa: BLE001
            errors.append(exc)

    threads = [threading.Thread(target=work, args=(t,)) for t in range(8)]
    threads.append(threading.Thread(target=batch_work))   # joint solves share the same locks
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert len(results) == 8 * 3 * 4 + 3 * 16
    for (who, _, k), v in list(results.items()):
        if who == "batch":
            assert v == pytest.approx(serial[k], rel=1e-8)
            del results[(who, _, k)]
    for (_, _, k), v in results.items():
        assert v == serial[k]


def test_batch_joint_solves_match_single_solves():
    """Block-diagonal joint solves (optimise_mass_batch) == one-by-one solves: same status,
    epsilon_crit to 1e-8 relative, same active constraints; multipliers to 1e-4."""
    rng = np.random.default_rng(31)
    problems = [random_problem(rng, i) for i in range(40)]
    batch = optimise_mass_batch([d for d, _ in problems], [c for _, c in problems])
    assert max(r.solver.batch_size for r in batch) > 1
    for (d, c), r in zip(problems, batch):
        one = optimise_mass(d, c)
        assert r.status == one.status == "optimal"
        assert r.epsilon_crit_after == pytest.approx(one.epsilon_crit_after, rel=1e-8)
        assert [a.name for a in r.active_constraints] == [a.name for a in one.active_constraints]
        for a, b in zip(r.active_constraints, one.active_constraints):
            assert a.multiplier == pytest.approx(b.multiplier, rel=1e-4, abs=1e-12)


def test_batch_with_infeasible_and_bad_items():
    """One infeasible design fails its chunk's joint solve: the chunk is re-solved one by one,
    so every status is the single-solve one; a bad item holds its DomainError."""
    m = BASE.to_model()
    cons = MassConstraints(max_removal_fraction_x=0.1, max_removal_fraction_y=0.1,
                           max_addition_x=0.005, max_addition_y=0.005, rattle_m_max=1)
    ok_beta = m.epsilon + 1.2 * math.pi * m.delta_y / (4 * (1 - m.eta**2))
    bad_beta = m.epsilon + 0.5 * math.pi * m.delta_y / (4 * (1 - m.eta**2))
    designs = [BASE.replace(backlash=2 * BASE.pitch_radius * ok_beta * (1 + 0.05 * k))
               for k in range(6)]
    designs[3] = BASE.replace(backlash=2 * BASE.pitch_radius * bad_beta)
    items = designs + [dict(BASE.as_dict(), inertia_x=-1.0)]
    res = optimise_mass_batch(items, cons, errors="return")
    assert isinstance(res[-1], DomainError) and res[-1].quantity == "inertia_x"
    assert res[3].status == "infeasible"
    for d, r in zip(designs, res):
        one = optimise_mass(d, cons)
        assert r.status == one.status
        if r.status == "optimal":
            assert r.epsilon_crit_after == pytest.approx(one.epsilon_crit_after, rel=1e-10)
    with pytest.raises(DomainError):
        optimise_mass_batch(items, cons)


def test_rattle_optimum_checked_with_exact_orbits_when_available():
    """The asymptotic rows (22)-(23) bind at the optimum; the exact orbit check (when
    solver.orbits is implemented) agrees to O(delta^2): clearance >= -10 delta^2."""
    d, cons = MULTIPLIER_CASES[3][1], MULTIPLIER_CASES[3][2]
    res = optimise_mass(d, cons)
    assert res.status == "optimal"
    assert [a.name for a in res.active_constraints] == ["rattle_m1"]
    assert res.rattle_check is not None
    assert "error" not in res.rattle_check, res.rattle_check
    delta = res.design_optimised.to_model().delta
    assert res.rattle_check["min_clearance"] >= -10 * delta**2


def test_problem_is_non_convex_and_multistart_finds_the_global_end():
    """Pure redistribution in the stiff regime: epsilon_crit along the line dI_Y = -dI_X is
    convex with an interior minimum, so both ends are local maxima (a non-convex NLP). IPOPT
    from dI = 0 alone may end at either; the grid-seeded multi-start returns the better end."""
    cons = MassConstraints(max_removal_fraction_x=0.3, max_removal_fraction_y=0.1,
                           total_change_min=0.0, total_change_max=0.0)
    ix, iy = STIFF.inertia_x, STIFF.inertia_y
    u = np.linspace(-0.1 * iy, 0.3 * ix, 2001)
    ref = Reference(STIFF, cons)
    ec = ref.ec(-u / ix, u / iy)
    k = int(np.argmin(ec))
    assert 0 < k < len(u) - 1 and ec[0] > ec[1] and ec[-1] > ec[-2]   # two local maxima
    res = optimise_mass(STIFF, cons)
    assert res.epsilon_crit_after == pytest.approx(max(ec[0], ec[-1]), rel=1e-9)
    inst = opt._Instance(STIFF, cons, "max_epsilon_crit", None, None, False)
    prep = opt._prepare(inst, 3, 0.0)
    ends = []
    for x0 in ((0.0, 0.0), (-0.3, 0.3 * ix / iy), (0.1 * iy / ix, -0.1)):
        out, st = opt._run(prep, x0)
        assert st["return_status"] == "Solve_Succeeded"
        ends.append(round(float(out["x"][0]), 6))
    assert len(set(ends)) == 2          # different starts, different local optima


def test_epsilon_range_with_any_objective_reports_worst_case_margins():
    cons = MassConstraints(max_removal_fraction_x=0.2, max_removal_fraction_y=0.2)
    res = optimise_mass(BASE, cons, epsilon_range=BAND)
    assert res.worst_case_margin_before == pytest.approx(res.epsilon_crit_before / BAND[1],
                                                         rel=1e-14)
    assert res.worst_case_margin_after == pytest.approx(res.epsilon_crit_after / BAND[1],
                                                        rel=1e-14)
    with pytest.raises(DomainError):
        optimise_mass(BASE, cons, epsilon_range=(0.0, 0.0))


@pytest.mark.parametrize("m_max", [1, 2, 3, 4])
@pytest.mark.parametrize("eps", [1e-5, 2e-4, 1e-3])
def test_flight_depth_bound_contains_eq22(m_max, eps):
    """c* of the whole leading-order flight: (22) exactly for odd m; for even m the printed
    mid-flight bound 8 beta / m^2 unless 2 pi^2 eps > c*, where c* is smaller; and at c = c* the
    leading-order flight of solver.orbits touches -beta (to its 512/rev grid, 1e-5 beta)."""
    beta = 2.5e-3
    c_star, u_star = opt.flight_depth_bound(beta, eps, m_max)
    if m_max % 2:
        assert c_star == pytest.approx(8 * (beta - eps) / m_max**2, rel=1e-12)   # (22)
        assert u_star == pytest.approx(m_max / 2, abs=1e-6)
    elif 2 * math.pi**2 * eps <= 8 * beta / m_max**2:
        assert c_star == pytest.approx(8 * beta / m_max**2, rel=1e-12)           # (22), (23)
    else:
        assert c_star < 8 * beta / m_max**2 * (1 - 1e-3)
    assert c_star == pytest.approx(Reference.c_star(beta, eps, m_max), rel=1e-9)
    from solver import orbits
    from solver.model import Model
    # a model with 2 pi delta_Y / (1 - eta^2) = c*: eta = zeta = 0, delta = c* / (2 pi)
    lo_in, _ = orbits.min_phi_leading_order(Model(c_star / (2 * math.pi), 1e3, beta, eps),
                                            m_max)
    assert float(lo_in) == pytest.approx(-beta, abs=1e-5 * beta)


def test_leading_order_rattle_row_is_one_sided_where_eq22_23_is_not():
    """Even M = 2 with 2 pi^2 eps > c: the optimum under (22)-(23) as printed has a two-sided
    in-phase P(2,1,0) in the exact orbit solver (clearance < -0.1 beta); the leading-order row
    keeps it one-sided to O(delta^2 + eps delta)."""
    d, cons = next((d, c) for _, d, c in MULTIPLIER_CASES if c.rattle_m_max == 2)
    lead = optimise_mass(d, cons)
    printed = optimise_mass(d, cons.replace(rattle_form="eq22_23"))
    assert lead.status == printed.status == "optimal"
    assert lead.rattle_check is not None
    m = lead.design_optimised.to_model()
    assert lead.rattle_check["min_clearance"] >= -2 * (m.delta**2 + m.epsilon * m.delta)
    assert printed.rattle_check["min_clearance"] < -0.1 * m.beta
    assert "P(m,1,0) m=2 in" in printed.rattle_check["two_sided_orbits"]
    # the printed rows allow inertia removal; the whole flight needs inertia added
    assert printed.delta_inertia_x + printed.delta_inertia_y < 0
    assert lead.delta_inertia_x + lead.delta_inertia_y > 0


def test_no_addition_limit_below_resonance_is_reported_unbounded():
    """kappa < 2 pi^2: a heavier shaft lowers kappa further from the resonance and epsilon_crit
    keeps growing, so without max_addition_* there is no optimum (guard I <= 100 I0)."""
    d = design_from(1e-4, 5.0, 0.1, 0.0)
    res = optimise_mass(d, MassConstraints(max_removal_fraction_x=0.1, max_removal_fraction_y=0.1))
    assert res.status == "unbounded" and "heavier without limit" in res.solver.message
    assert set(res.solver.missing_limits) <= {"max_addition_x", "max_addition_y"}
    assert len(res.solver.missing_limits) == 1
    bounded = optimise_mass(d, MassConstraints(max_removal_fraction_x=0.1,
                                               max_removal_fraction_y=0.1,
                                               max_addition_x=0.05, max_addition_y=0.05))
    assert bounded.status == "optimal"
    assert {a.name for a in bounded.active_constraints} & {"max_addition_x", "max_addition_y"}


def test_random_problems_are_answered_consistently():
    """300 random problems over wide ranges (any objective, constraint mix, damping model): no
    exception but DomainError, only the four statuses, an optimum is feasible (independent
    reference, 1e-7) and never worse than dI = 0 when that point is feasible (1e-9)."""
    rng = np.random.default_rng(5)
    seen = set()
    for i in range(300):
        d = design_from(10 ** rng.uniform(-5, -1), 10 ** rng.uniform(0.5, 7),
                        rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9),
                        ibar=10 ** rng.uniform(-4, 2), eps=10 ** rng.uniform(-6, -2),
                        beta=10 ** rng.uniform(-5, -1))
        kw = {"max_removal_fraction_x": rng.uniform(0, 0.9),
              "max_removal_fraction_y": rng.uniform(0, 0.9)}
        if rng.random() < 0.7:
            kw.update(max_addition_x=rng.uniform(0, 2) * d.inertia_x,
                      max_addition_y=rng.uniform(0, 2) * d.inertia_y)
        r = rng.random()
        if r < 0.25:
            kw.update(total_change_min=0.0, total_change_max=0.0)
        elif r < 0.5:
            kw.update(total_change_min=-rng.uniform(0, 0.3) * d.inertia_x,
                      total_change_max=rng.uniform(0, 0.3) * d.inertia_y)
        if rng.random() < 0.2:
            kw["kappa_min_factor"] = 10 ** rng.uniform(-1, 3)
        if rng.random() < 0.3:
            kw.update(rattle_m_max=int(rng.integers(1, 5)),
                      rattle_form=("leading_order", "eq22_23")[int(rng.integers(0, 2))])
        obj = opt.OBJECTIVES[i % 3]
        eps = d.to_model().epsilon
        extra = {"target_margin": 10 ** rng.uniform(-0.5, 1.5)} if i % 3 == 1 else \
            {"epsilon_range": (eps * rng.uniform(0.2, 1), eps * rng.uniform(1, 3))} \
            if i % 3 == 2 else {}
        scale = bool(rng.random() < 0.2)
        cons = MassConstraints(**kw)
        res = optimise_mass(d, cons, obj, scale_damping=scale, **extra)
        seen.add(res.status)
        assert res.status in ("optimal", "infeasible", "unbounded", "not_converged", "failed")
        if res.status != "optimal":
            assert res.design_optimised is None
            continue
        ref = Reference(d, cons, obj, target_margin=extra.get("target_margin"),
                        eps_band=extra.get("epsilon_range"), scale_damping=scale)
        xx, xy = res.delta_inertia_x / d.inertia_x, res.delta_inertia_y / d.inertia_y
        assert ref.feasible(np.array(xx), np.array(xy), tol=1e-7), (i, kw, obj)
        if ref.feasible(np.array(0.0), np.array(0.0)):
            if obj == "min_modification":
                assert res.objective_value <= 1e-9 * (d.inertia_x + d.inertia_y)
            else:
                assert res.epsilon_crit_after >= res.epsilon_crit_before * (1 - 1e-9)
    assert {"optimal", "infeasible"} <= seen
