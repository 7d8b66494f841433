"""Mass redistribution with CasADi: how much inertia to take off or put on each shaft.

The paper shows that moving inertia between the shafts changes the silent-operation bound
epsilon_crit, (11)-(13), and that removing mass helps but is limited by structural integrity
(section 2). This module turns that into a design answer: the inertia changes dI_X, dI_Y
[kg m^2] that maximise epsilon_crit, or reach a target margin with the least modification, or
maximise the worst-case margin over an eccentricity tolerance band, under named constraints.

Objective: the exact epsilon_crit of the general two-shaft in-contact linear system
(``solver.plc``; not the stiff limit, not the misprinted (10)), written as a CasADi expression
so that IPOPT has exact first and second derivatives::

    epsilon_crit = mean_gap sqrt(w^2 A^2 + 4 delta^2 C^2) / (w sqrt(P Q)),  w = 2 pi
    mean_gap = 2 pi delta (1 - zeta) / kappa

with A, C, P, Q as in ``solver/plc.py`` (derived: see
tests/test_optimise.py::test_casadi_epsilon_crit_matches_plc).

Scaling. The decision variables are the relative changes x_i = dI_i / I_i0 (order 1 whatever the
pump size); the objective is log(epsilon_crit / epsilon_crit0) (order 1, where epsilon_crit itself
is ~1e-4); the linear total-change row is divided by Ibar0. The design values enter as CasADi
parameters ``p``, so one NLP is built per problem structure (objective, damping model, which
constraint rows exist) and reused for every design (``_SOLVERS``), each behind its own lock
(one IPOPT object called from two threads at once crashes the process).

Non-convexity. In the usual regime (kappa >> 2 pi^2) epsilon_crit ~ c_Y T_p (1/I_X + 1/I_Y)/(2 pi)
(the stiff limit (8), generalised in ``solver.plc.epsilon_crit_stiff_limit``) is convex in the
inertias, so maximising it over a polytope is non-convex: every vertex can be a local maximum
(remove from X, or remove from Y; see test_problem_is_non_convex_and_multistart_finds_the_global_end).
Each solve therefore evaluates the problem on a grid in numpy first and starts IPOPT from the
best grid point of each distinct basin (``n_starts``), keeping the best converged answer.

Batches. :func:`optimise_mass_batch` stacks up to ``BATCH_CHUNK`` designs of one structure into
one block-diagonal NLP (built once per structure and power-of-two size), which pays IPOPT's
fixed cost per call once per chunk; a chunk that does not converge jointly is re-solved design
by design, so every status is the single-solve one.

Rattle constraint (leading order in delta and epsilon; not the exact orbit check). "Every
P(m,1,0) orbit with m <= M stays one-sided" (never reaches -beta: no torque reversal). The paper's
(22)-(23) state it at mid-flight, to O(delta^2):

* in phase, m odd:   beta > epsilon + pi m^2 delta_Y / (4 (1 - eta^2))          # (22)
* m even (both):     beta > pi m^2 delta_Y / (4 (1 - eta^2))                   # (22), (23)
* out of phase, odd: beta > pi m^2 delta_Y / (4 (1 - eta^2)) - epsilon          # (23)

The paper's forms are for equal drag (zeta = 0), with delta; for unequal drag delta becomes
delta_Y = delta (1 - zeta) (derived: in free flight with theta' ~ 2 pi the relative acceleration
is Phi'' = 4 pi delta_Y / (1 - eta^2); it reduces to (22) at zeta = 0, see
test_rattle_row_reduces_to_eq22). Since pi delta_Y / (4 (1 - eta^2)) = pi c_Y T_p (1/I_X + 1/I_Y)/8,
removing inertia deepens every flight.

Mid-flight is the deepest point only for odd m in phase: for even m in phase the eccentric dip
2 epsilon sin^2(pi u) vanishes at u = m/2 and the flight is deepest up to half a revolution
away once 2 pi^2 epsilon > 2 pi delta_Y / (1 - eta^2) (found by the exact orbit solver,
tests/test_orbits.py). The default form (``rattle_form="leading_order"``) therefore bounds the
whole leading-order flight, :func:`flight_depth_bound`: it equals (22) for odd M and is never
weaker than (22)-(23) for any m <= M. ``rattle_form="eq22_23"`` keeps the printed rows (largest
odd m in phase and largest even m; the out-of-phase odd row is implied). The exact check is
``solver.orbits.rattle_orbits``; when it is available the optimum is verified with it
(``MassOptimisation.rattle_check``).
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass, field
from typing import Iterable, Sequence

import casadi as ca
import numpy as np
from scipy.ndimage import maximum_filter, minimum_filter

from ..errors import DomainError
from ..model import Design

TWO_PI = 2.0 * math.pi
#: Mesh-resonance reference: kappa = 2 pi^2 puts the in-contact natural frequency on the forcing.
KAPPA_RESONANCE = 2.0 * math.pi**2
#: Without a removal limit the inertia is kept above this fraction of its design value (the model
#: needs I > 0). An optimum on this guard means "no optimum": the optimiser would strip the shaft.
MIN_INERTIA_FRACTION = 1e-3
#: Without an addition limit the inertia is kept below this multiple of its design value: near
#: the mesh resonance epsilon_crit can grow without bound as a shaft is made heavier, and an
#: optimum on this guard is likewise reported as "no optimum" (give max_addition_*).
MAX_INERTIA_FACTOR = 100.0
#: Relative additions above this are covered by a few log-spaced grid points only.
GRID_ADDITION_CAP = 3.0
OBJECTIVES = ("max_epsilon_crit", "min_modification", "max_worst_case_margin",
              "max_probability_silent")
RATTLE_FORMS = ("leading_order", "eq22_23")
#: IPOPT return statuses that are an answer ("infeasible") rather than a failure.
_INFEASIBLE_STATUSES = {"Infeasible_Problem_Detected"}
_UNBOUNDED_STATUSES = {"Diverging_Iterates"}

_IPOPT_OPTIONS = {
    "ipopt.print_level": 0,
    "ipopt.sb": "yes",
    "ipopt.tol": 1e-10,
    "ipopt.acceptable_iter": 0,  # never stop at the weaker "acceptable" level
    "ipopt.max_iter": 200,
    "ipopt.bound_relax_factor": 0.0,  # bounds are structural limits: honour them exactly
    # the start is the best grid point, close to the optimum: start the barrier small and do
    # not push the start far into the interior (measured: ~2 fewer iterations per solve)
    "ipopt.mu_init": 1e-3,
    "ipopt.bound_push": 1e-4,
    "ipopt.bound_frac": 1e-4,
    "ipopt.mu_strategy": "monotone",  # measured faster than adaptive on these 2-4 variable NLPs
    "print_time": False,
    "error_on_fail": False,
}

# Parameter vector layout (all design values enter the NLP as parameters).
_P_NAMES = ("inertia_x", "inertia_y", "damping_x", "damping_y", "k_t_tp2", "period",
            "log_eps_crit0", "inertia_ref", "beta", "m_odd2", "m_even2")
_P = {name: i for i, name in enumerate(_P_NAMES)}


# ---------------------------------------------------------------------------------------------
# Problem description


@dataclass(frozen=True)
class MassConstraints:
    """Named, optional constraints of the mass-redistribution problem (``None`` = absent).

    Attributes
    ----------
    max_removal_fraction_x, max_removal_fraction_y : float or None
        Largest inertia that may be removed from the shaft, as a fraction of its design inertia
        [-], in [0, 1) (structural integrity). Absent: only the domain guard I >= 1e-3 I0.
    max_addition_x, max_addition_y : float or None
        Largest inertia that may be added to the shaft [kg m^2], >= 0. Absent: only the guard
        I <= 100 I0 (an optimum on it is reported as no optimum).
    total_change_min, total_change_max : float or None
        Bounds on dI_X + dI_Y [kg m^2]; both 0 is a pure redistribution.
    kappa_min_factor, kappa_max_factor : float or None
        Keep kappa >= kappa_min_factor * 2 pi^2 and/or kappa <= kappa_max_factor * 2 pi^2 [-] (away
        from the mesh resonance kappa = 2 pi^2 at which (7) has its minimum).
    kappa_avoid_band : (float, float) or None
        Keep kappa outside (lo * 2 pi^2, hi * 2 pi^2) [-]. A disjunction: both sides are solved
        and the better one is kept.
    rattle_m_max : int or None
        Every P(m,1,0) orbit with m <= rattle_m_max stays one-sided (see the module docstring).
    rattle_form : {"leading_order", "eq22_23"}
        Which bound: the leading-order minimum over the whole flight (default; it contains
        (22)-(23) and corrects them where the minimum is not at mid-flight), or (22)-(23) as
        printed (with delta_Y).
    """

    max_removal_fraction_x: float | None = None
    max_removal_fraction_y: float | None = None
    max_addition_x: float | None = None
    max_addition_y: float | None = None
    total_change_min: float | None = None
    total_change_max: float | None = None
    kappa_min_factor: float | None = None
    kappa_max_factor: float | None = None
    kappa_avoid_band: tuple | None = None
    rattle_m_max: int | None = None
    rattle_form: str = "leading_order"

    def __post_init__(self) -> None:
        for name in ("max_removal_fraction_x", "max_removal_fraction_y"):
            v = getattr(self, name)
            if v is not None and not (math.isfinite(v) and 0.0 <= v < 1.0):
                raise DomainError(name, v, "must lie in [0, 1)")
        for name in ("max_addition_x", "max_addition_y"):
            v = getattr(self, name)
            if v is not None and not (math.isfinite(v) and v >= 0.0):
                raise DomainError(name, v, "must be a finite number >= 0 [kg m^2]")
        for name in ("total_change_min", "total_change_max"):
            v = getattr(self, name)
            if v is not None and not math.isfinite(v):
                raise DomainError(name, v, "must be a finite number [kg m^2]")
        lo, hi = self.total_change_min, self.total_change_max
        if lo is not None and hi is not None and lo > hi:
            raise DomainError("total_change_min", lo, f"must be <= total_change_max = {hi!r}")
        for name in ("kappa_min_factor", "kappa_max_factor"):
            v = getattr(self, name)
            if v is not None and not (math.isfinite(v) and v > 0.0):
                raise DomainError(name, v, "must be a finite number > 0")
        lo, hi = self.kappa_min_factor, self.kappa_max_factor
        if lo is not None and hi is not None and lo > hi:
            raise DomainError("kappa_min_factor", lo, f"must be <= kappa_max_factor = {hi!r}")
        if self.kappa_avoid_band is not None:
            band = tuple(self.kappa_avoid_band)
            if (len(band) != 2 or not all(math.isfinite(b) and b > 0 for b in band)
                    or not band[0] < band[1]):
                raise DomainError("kappa_avoid_band", self.kappa_avoid_band,
                                  "must be two finite factors 0 < lo < hi")
            object.__setattr__(self, "kappa_avoid_band", (float(band[0]), float(band[1])))
        m = self.rattle_m_max
        if m is not None and (isinstance(m, bool) or int(m) != m or m < 1):
            raise DomainError("rattle_m_max", m, "must be an integer >= 1")
        if self.rattle_form not in RATTLE_FORMS:
            raise DomainError("rattle_form", self.rattle_form,
                              f"must be one of {', '.join(RATTLE_FORMS)}")

    def replace(self, **changes) -> "MassConstraints":
        d = {k: getattr(self, k) for k in self.__dataclass_fields__}
        d.update(changes)
        return MassConstraints(**d)


@dataclass(frozen=True)
class ActiveConstraint:
    """One constraint active at the optimum.

    Attributes
    ----------
    name : the constraint's request key (``"max_removal_fraction_x"``, ``"rattle_m3"``)
    side : ``"lower"`` or ``"upper"``: which of its bounds the optimum sits on
    bound : the bound's value, in the constraint's own unit
    unit : that unit (``"-"``, ``"kg m^2"``, ``"rad"``)
    multiplier : d(objective_value)/d(bound) at the optimum: for max_epsilon_crit the gain in
        epsilon_crit [-] per unit of the bound; for min_modification the change of the least
        modification [kg m^2]; for max_worst_case_margin the change of the worst-case margin [-].
        For the rattle rows the bound is beta (beta - epsilon for the odd row of eq22_23) and
        the multiplier is per rad of half backlash beta.
    """

    name: str
    side: str
    bound: float
    unit: str
    multiplier: float


@dataclass(frozen=True)
class SolverInfo:
    """How the optimum was found.

    Attributes
    ----------
    status : ``"optimal"``, ``"infeasible"`` (no feasible point), ``"unbounded"`` (feasible points
        but no optimum: the objective keeps improving towards a shaft stripped of inertia or made
        ever heavier, so a limit is missing), ``"not_converged"`` or ``"failed"``. Only an IPOPT
        ``Solve_Succeeded`` that also passes our own feasibility check is ``"optimal"``.
    iterations : IPOPT iterations of the start that gave the answer (summed over starts in
        ``iterations_total``)
    time : wall time of the whole optimisation [s]
    starts : number of IPOPT starts
    return_status : IPOPT's own status string for the reported start
    message : why, when not optimal
    batch_size : number of designs solved together in one block-diagonal NLP
        (:func:`optimise_mass_batch`); the iterations are then the joint solve's, and ``time``
        is this design's own work plus its share of the joint solve
    missing_limits : for ``"unbounded"``, the constraint keys (``max_removal_fraction_x``,
        ``max_addition_y``, ...) of which at least one must be given for an optimum to exist
    """

    status: str
    iterations: int
    iterations_total: int
    time: float
    starts: int
    return_status: str
    message: str = ""
    batch_size: int = 1
    missing_limits: tuple = ()


@dataclass(frozen=True)
class MassOptimisation:
    """Result of :func:`optimise_mass`.

    Attributes
    ----------
    status : ``"optimal"``, ``"infeasible"``, ``"unbounded"``, ``"not_converged"`` or ``"failed"``
        (= solver.status)
    objective : which objective was solved
    design : the design as given
    design_optimised : the design with the optimal inertias (and scaled damping if asked); None
        unless optimal
    delta_inertia_x, delta_inertia_y : inertia changes dI_X, dI_Y [kg m^2] (None unless optimal)
    epsilon_crit_before, epsilon_crit_after : exact critical eccentricity [rad] (non-dimensional)
    eccentricity_crit_before, eccentricity_crit_after : the same at the pitch line [m]
    margin_before, margin_after : epsilon_crit / epsilon at the design eccentricity [-] (inf if 0)
    worst_case_margin_before, worst_case_margin_after : min of epsilon_crit / epsilon over the
        eccentricity band [-] (whenever ``epsilon_range`` is given)
    objective_value : epsilon_crit [-], the modification sum |dI| [kg m^2], or the worst-case
        margin [-], at the optimum
    active_constraints : the constraints active at the optimum with their multipliers
    rattle_check : exact check of the optimum with ``solver.orbits.rattle_orbits`` when the rattle
        constraint was asked and that module is available, else None
    solver : :class:`SolverInfo`
    """

    status: str
    objective: str
    design: Design
    design_optimised: Design | None
    delta_inertia_x: float | None
    delta_inertia_y: float | None
    epsilon_crit_before: float
    epsilon_crit_after: float | None
    eccentricity_crit_before: float
    eccentricity_crit_after: float | None
    margin_before: float
    margin_after: float | None
    worst_case_margin_before: float | None
    worst_case_margin_after: float | None
    objective_value: float | None
    active_constraints: tuple = ()
    rattle_check: dict | None = None
    solver: SolverInfo = field(default=None)  # type: ignore[assignment]
    #: speed-robust and chance-constrained problems (:mod:`.robust`): worst speeds and exact
    #: worst eccentricity_crit before and after, the exchange set, probabilities; else None
    speed_robust: dict | None = None


# ---------------------------------------------------------------------------------------------
# epsilon_crit as a CasADi expression and as numpy (same algebra)


def _log_epsilon_crit(ix, iy, cx, cy, k_t_tp2, tp, lib):
    """log epsilon_crit of the general in-contact system from dimensional quantities.

    ``lib`` is ``casadi`` or ``numpy``. Differences 1 +- eta, 1 - eta^2, 1 - zeta^2 and
    1 - eta zeta are formed from the inertias and drags directly, so nothing nearly equal is
    subtracted (derived from (5) and its mirror for zeta; see test_casadi_epsilon_crit_matches_plc).
    """
    w = TWO_PI
    isum, csum = ix + iy, cx + cy
    ibar = 0.5 * isum
    delta = 0.5 * csum * tp / ibar                       # physics.md: cbar T_p / Ibar
    kappa = k_t_tp2 / ibar                               # physics.md: k r^2 T_p^2 / Ibar
    one_p_eta, one_m_eta = ix / ibar, iy / ibar          # (5)
    one_m_eta2 = 4.0 * ix * iy / isum**2                 # (5): 1 - eta^2
    one_m_zeta2 = 4.0 * cx * cy / csum**2                # derived: mirror of (5)
    one_m_eta_zeta = 2.0 * (ix * cy + iy * cx) / (isum * csum)  # derived: 1 - eta zeta
    dx, dy = cx * tp / ibar, cy * tp / ibar              # delta (1 + zeta), delta (1 - zeta)
    a_ = 2.0 * kappa - w**2 * one_m_eta2 + delta**2 * one_m_zeta2   # derived: plc.py, A
    c_ = kappa - w**2 * one_m_eta_zeta                              # derived: plc.py, C
    p_ = w**2 * one_p_eta**2 + dx**2                                # derived: plc.py, P
    q_ = w**2 * one_m_eta**2 + dy**2                                # derived: plc.py, Q
    log_gap = lib.log(TWO_PI * dy / kappa)               # derived: plc.py, mean_gap
    return (log_gap + 0.5 * lib.log(w**2 * a_**2 + 4.0 * delta**2 * c_**2)
            - math.log(w) - 0.5 * lib.log(p_) - 0.5 * lib.log(q_))


def casadi_epsilon_crit(design: Design, scale_damping: bool = False) -> ca.Function:
    """CasADi function (dI_X, dI_Y) [kg m^2] -> exact epsilon_crit [rad] of the modified design.

    Used by the tests to check the NLP's algebra against :func:`solver.plc.epsilon_crit`.
    """
    d = ca.SX.sym("dI", 2)
    ix, iy, cx, cy = _modified(design.inertia_x, design.inertia_y, design.damping_x,
                               design.damping_y, d[0] / design.inertia_x,
                               d[1] / design.inertia_y, scale_damping)
    kt = design.mesh_stiffness * design.pitch_radius**2 * float(design.period) ** 2
    ec = ca.exp(_log_epsilon_crit(ix, iy, cx, cy, kt, float(design.period), ca))
    return ca.Function("epsilon_crit", [d], [ec])


def _modified(ix0, iy0, cx0, cy0, xx, xy, scale_damping):
    """Inertias and drags after relative inertia changes xx, xy (drags optionally scaled)."""
    ix, iy = ix0 * (1 + xx), iy0 * (1 + xy)
    if scale_damping:
        return ix, iy, cx0 * (1 + xx), cy0 * (1 + xy)
    return ix, iy, cx0, cy0


def _rattle_ratio(ix, iy, cy, tp, beta, m2):
    """pi m^2 delta_Y / (4 (1 - eta^2)) / beta = pi m^2 c_Y T_p (1/I_X + 1/I_Y) / (8 beta).

    # (22)-(23), with delta -> delta_Y (derived, see module docstring and
    # test_rattle_row_reduces_to_eq22)
    """
    return math.pi * m2 * cy * tp * (1.0 / ix + 1.0 / iy) / (8.0 * beta)


@dataclass(frozen=True)
class _RattleRow:
    """One rattle row: rattle_ratio(m2) <= rhs; bound [rad] as reported; d(rhs-form)/d beta."""

    name: str
    m2: float
    rhs: float
    bound: float
    dnlp_dbeta: float


def flight_depth_bound(beta: float, epsilon: float, m: int) -> tuple[float, float]:
    """Largest drift coefficient c = 2 pi delta_Y / (1 - eta^2) for which the in-phase P(m,1,0)
    flight stays above -beta to leading order, and where the flight is deepest.

    Derived (the leading-order flight of ``solver.orbits.min_phi_leading_order``): with u the
    time since the impact, Phi - beta = c u (u - m) - 2 epsilon sin^2(pi u) (in phase; the out-of-
    phase flight has + and is shallower), so the flight stays one-sided iff for all u in (0, m)
    c u (m - u) + 2 epsilon sin^2(pi u) < 2 beta, i.e. c < c* = min_u (2 beta - 2 epsilon
    sin^2(pi u)) / (u (m - u)). For odd m the minimum is at u = m/2 and c* gives (22) exactly;
    for even m (22) takes u = m/2, where the eccentric term vanishes, and over-estimates c* once
    2 pi^2 epsilon > c (see test_flight_depth_bound_contains_eq22). c* decreases with m, so
    m = M binds for every m <= M; c* <= 0 (beta <= epsilon) means no mass change can help.

    Returns
    -------
    (c_star, u_star) : the bound [-] and the deepest point u* [revolutions], in (0, m/2].
    """
    from scipy.optimize import minimize_scalar

    def h(u):
        return (2.0 * beta - 2.0 * epsilon * np.sin(np.pi * u) ** 2) / (u * (m - u))

    u = np.linspace(0.0, 0.5 * m, 400 * m + 1)[1:]   # h is symmetric about m/2
    k = int(np.argmin(h(u)))
    lo, hi = u[max(k - 1, 0)] if k else u[0] * 1e-3, u[min(k + 1, u.size - 1)]
    r = minimize_scalar(h, bounds=(lo, hi), method="bounded", options={"xatol": 1e-13})
    best = (float(r.fun), float(r.x)) if r.fun < h(u[k]) else (float(h(u[k])), float(u[k]))
    return best


def _rattle_rows(m_max, form, beta, eps) -> dict:
    """The rattle rows of "every P(m,1,0) with m <= m_max stays one-sided", by NLP slot."""
    if m_max is None:
        return {}
    if form == "eq22_23":
        m_odd = m_max if m_max % 2 else m_max - 1
        rows = {"rattle_odd": _RattleRow(f"rattle_in_phase_m{m_odd}", float(m_odd**2),
                                         1.0 - eps / beta, beta - eps, 1.0 / beta)}   # (22)
        if m_max >= 2:
            m_even = m_max if m_max % 2 == 0 else m_max - 1
            rows["rattle_even"] = _RattleRow(f"rattle_m{m_even}", float(m_even**2), 1.0,
                                             beta, 1.0 / beta)                     # (22), (23)
        return rows
    c_star, u_star = flight_depth_bound(beta, eps, m_max)
    if not c_star > 0:
        return {"rattle_even": _RattleRow(f"rattle_m{m_max}", 1.0, -1.0, beta, 0.0)}
    # row c / c* <= 1 written as rattle_ratio = c m2 / (8 beta) with m2 = 8 beta / c*;
    # d c*/d beta = 2 / (u* (m - u*)) (envelope theorem), so d(bound)/d beta = c*'/c*
    return {"rattle_even": _RattleRow(f"rattle_m{m_max}", 8.0 * beta / c_star, 1.0, beta,
                                      2.0 / (u_star * (m_max - u_star)) / c_star)}


# ---------------------------------------------------------------------------------------------
# NLP construction and cache


@dataclass(frozen=True)
class _Structure:
    objective: str
    scale_damping: bool
    total_row: bool
    rattle_odd: bool
    rattle_even: bool


class _Built:
    """One IPOPT solver for one problem structure, with its lock and row layout."""

    def __init__(self, s: _Structure):
        self.structure = s
        self.lock = threading.Lock()
        p = ca.SX.sym("p", len(_P_NAMES))
        pv = {name: p[i] for i, name in enumerate(_P_NAMES)}
        if s.objective == "min_modification":
            z = ca.SX.sym("z", 4)              # a_X, a_Y, b_X, b_Y >= 0; x = a - b
            xx, xy = z[0] - z[2], z[1] - z[3]
        elif s.objective == "max_worst_case_margin":
            z = ca.SX.sym("z", 3)              # x_X, x_Y, tau (log worst margin, shifted)
            xx, xy = z[0], z[1]
        else:
            z = ca.SX.sym("z", 2)
            xx, xy = z[0], z[1]
        ix, iy, cx, cy = _modified(pv["inertia_x"], pv["inertia_y"], pv["damping_x"],
                                   pv["damping_y"], xx, xy, s.scale_damping)
        log_ratio = _log_epsilon_crit(ix, iy, cx, cy, pv["k_t_tp2"], pv["period"], ca) \
            - pv["log_eps_crit0"]
        rows, names = [], []
        if s.total_row:
            rows.append((pv["inertia_x"] * xx + pv["inertia_y"] * xy) / pv["inertia_ref"])
            names.append("total")
        if s.objective == "max_epsilon_crit":
            f = -log_ratio
        elif s.objective == "min_modification":
            f = (pv["inertia_x"] * (z[0] + z[2]) + pv["inertia_y"] * (z[1] + z[3])) \
                / pv["inertia_ref"]
            rows.append(log_ratio)
            names.append("target")
        else:
            f = -z[2]
            rows += [log_ratio - z[2], log_ratio - z[2]]
            names += ["band_lo", "band_hi"]
        if s.rattle_odd:
            rows.append(_rattle_ratio(ix, iy, cy, pv["period"], pv["beta"], pv["m_odd2"]))
            names.append("rattle_odd")
        if s.rattle_even:
            rows.append(_rattle_ratio(ix, iy, cy, pv["period"], pv["beta"], pv["m_even2"]))
            names.append("rattle_even")
        self.nz = z.numel()
        self.rows = names
        g = ca.vertcat(*rows) if rows else ca.SX(0, 1)
        self.fg = ca.Function("fg", [z, p], [f, g])
        self.solver = ca.nlpsol("mass_" + s.objective, "ipopt",
                                {"x": z, "p": p, "f": f, "g": g}, dict(_IPOPT_OPTIONS))
        self._joint: dict = {}

    def _joint_solver(self, n: int):
        """IPOPT on n independent copies of the NLP (block-diagonal KKT), built once per n.

        The copies share nothing but the barrier parameter, so a successful joint solve puts
        every block at a KKT point of its own problem to the same tolerances.
        """
        solver = self._joint.get(n)
        if solver is None:
            zz = ca.MX.sym("Z", self.nz, n)
            pp = ca.MX.sym("P", len(_P_NAMES), n)
            ff, gg = self.fg.map(n)(zz, pp)
            solver = self._joint[n] = ca.nlpsol(
                f"mass_{self.structure.objective}_x{n}", "ipopt",
                {"x": ca.vec(zz), "p": ca.vec(pp), "f": ca.sum2(ff), "g": ca.vec(gg)},
                {**_IPOPT_OPTIONS, "expand": True})
        return solver

    def solve(self, n: int = 0, **kw):
        """One solve (n = 0) or a joint solve of n stacked problems, under this solver's lock."""
        with self.lock:
            solver = self.solver if n == 0 else self._joint_solver(n)
            out = solver(**kw)
            stats = solver.stats()
        return ({k: np.asarray(v, dtype=float).ravel() for k, v in out.items()},
                {"return_status": stats.get("return_status", "unknown"),
                 "success": bool(stats.get("success", False)),
                 "iter_count": int(stats.get("iter_count", -1))})


_SOLVERS: dict = {}
_SOLVERS_LOCK = threading.Lock()


def _solver_for(s: _Structure) -> _Built:
    with _SOLVERS_LOCK:
        built = _SOLVERS.get(s)
        if built is None:
            built = _SOLVERS[s] = _Built(s)
        return built


# ---------------------------------------------------------------------------------------------
# One problem instance: bounds, grid of starts, evaluation in numpy


def _check_objective(objective, target_margin, epsilon_range):
    if objective not in OBJECTIVES:
        raise DomainError("objective", objective, f"must be one of {', '.join(OBJECTIVES)}")
    if objective == "min_modification":
        if target_margin is None:
            raise DomainError("target_margin", None, "is required for min_modification")
        if not (math.isfinite(target_margin) and target_margin > 0):
            raise DomainError("target_margin", target_margin, "must be a finite number > 0")
    if objective == "max_worst_case_margin" and epsilon_range is None:
        raise DomainError("epsilon_range", epsilon_range,
                          "must be [epsilon_min, epsilon_max] for max_worst_case_margin")
    if epsilon_range is not None:   # given with any objective: its worst-case margins are reported
        if len(epsilon_range) != 2:
            raise DomainError("epsilon_range", list(epsilon_range),
                              "must be [epsilon_min, epsilon_max]")
        lo, hi = (float(v) for v in epsilon_range)
        if not (math.isfinite(lo) and math.isfinite(hi) and 0 <= lo <= hi and hi > 0):
            raise DomainError("epsilon_range", list(epsilon_range),
                              "must satisfy 0 <= epsilon_min <= epsilon_max, epsilon_max > 0")


class _Instance:
    """Bounds, parameters and numpy evaluation of one design's problem."""

    def __init__(self, design: Design, cons: MassConstraints, objective: str,
                 target_margin, epsilon_range, scale_damping: bool):
        self.design, self.cons, self.objective = design, cons, objective
        self.scale_damping = scale_damping
        d = design
        self.ix0, self.iy0 = float(d.inertia_x), float(d.inertia_y)
        self.cx0, self.cy0 = float(d.damping_x), float(d.damping_y)
        self.tp = float(d.period)
        self.kt = float(d.mesh_stiffness) * float(d.pitch_radius) ** 2 * self.tp**2
        self.iref = 0.5 * (self.ix0 + self.iy0)
        self.r = float(d.pitch_radius)
        self.beta = float(d.backlash) / (2.0 * self.r)
        self.eps = float(d.eccentricity) / self.r
        with np.errstate(all="ignore"):
            self.log_ec0 = float(_log_epsilon_crit(self.ix0, self.iy0, self.cx0, self.cy0,
                                                   self.kt, self.tp, np))
        if not math.isfinite(self.log_ec0):
            raise DomainError("design", self.log_ec0,
                              "log epsilon_crit is not finite in double precision")
        self.target_margin = target_margin
        self.eps_band = tuple(float(v) for v in epsilon_range) if epsilon_range else None

        # variable box on x = dI / I0 (removal -> lower, addition -> upper)
        rem = [cons.max_removal_fraction_x, cons.max_removal_fraction_y]
        add = [cons.max_addition_x, cons.max_addition_y]
        self.guard_lo = [r is None for r in rem]
        self.guard_hi = [a is None for a in add]
        i0 = [self.ix0, self.iy0]
        self.x_lo = np.array([-(1.0 - MIN_INERTIA_FRACTION) if r is None else -r for r in rem])
        self.x_hi = np.array([MAX_INERTIA_FACTOR - 1.0 if a is None else a / i
                              for a, i in zip(add, i0)])

        # the one linear row s = dI_X + dI_Y [kg m^2]: total-change bounds and the kappa band
        # (kappa = k r^2 T_p^2 / Ibar depends on the inertias only through their sum)
        lo_src = [("total_change_min", cons.total_change_min)]
        hi_src = [("total_change_max", cons.total_change_max)]
        if cons.kappa_min_factor is not None:    # kappa >= f 2 pi^2  <=>  s <= 2 K/(f 2pi^2) - sum
            hi_src.append(("kappa_min_factor", self._s_of_kappa_factor(cons.kappa_min_factor)))
        if cons.kappa_max_factor is not None:
            lo_src.append(("kappa_max_factor", self._s_of_kappa_factor(cons.kappa_max_factor)))
        lo_src = [(n, v) for n, v in lo_src if v is not None]
        hi_src = [(n, v) for n, v in hi_src if v is not None]
        self.s_lo = max(lo_src, key=lambda t: t[1]) if lo_src else None
        self.s_hi = min(hi_src, key=lambda t: t[1]) if hi_src else None

        # the robust rattle row of the band objective sits at its worst end, epsilon_max
        self.eps_rattle = self.eps_band[1] if objective == "max_worst_case_margin" else self.eps
        self.rattle = _rattle_rows(cons.rattle_m_max, cons.rattle_form, self.beta,
                                   self.eps_rattle)
        self.structure = _Structure(
            objective=objective, scale_damping=scale_damping,
            total_row=self.s_lo is not None or self.s_hi is not None,
            rattle_odd="rattle_odd" in self.rattle, rattle_even="rattle_even" in self.rattle)

    def _s_of_kappa_factor(self, factor):
        return 2.0 * self.kt / (factor * KAPPA_RESONANCE) - (self.ix0 + self.iy0)

    # -- numpy evaluation on arrays of x = (xx, xy) ---------------------------------------
    def log_ratio(self, xx, xy):
        ix, iy, cx, cy = _modified(self.ix0, self.iy0, self.cx0, self.cy0, xx, xy,
                                   self.scale_damping)
        with np.errstate(all="ignore"):
            return _log_epsilon_crit(ix, iy, cx, cy, self.kt, self.tp, np) - self.log_ec0

    def rattle_ratio(self, xx, xy, m2):
        ix, iy, cx, cy = _modified(self.ix0, self.iy0, self.cx0, self.cy0, xx, xy,
                                   self.scale_damping)
        return _rattle_ratio(ix, iy, cy, self.tp, self.beta, m2)

    def violation(self, xx, xy, tol=0.0):
        """Largest constraint violation (scaled) at x; the box is assumed to hold."""
        v = np.zeros(np.broadcast(xx, xy).shape)
        s = (self.ix0 * xx + self.iy0 * xy) / self.iref
        if self.s_lo is not None:
            v = np.maximum(v, self.s_lo[1] / self.iref - s)
        if self.s_hi is not None:
            v = np.maximum(v, s - self.s_hi[1] / self.iref)
        if self.objective == "min_modification":
            v = np.maximum(v, self.target_lb - self.log_ratio(xx, xy))
        for row in self.rattle.values():
            v = np.maximum(v, self.rattle_ratio(xx, xy, row.m2) - row.rhs)
        return v

    @property
    def target_lb(self):
        """log(target epsilon / epsilon_crit0), the margin row's lower bound (-inf: epsilon = 0)."""
        if self.eps == 0:
            return -np.inf
        # a sum of logs: the product of a subnormal target and a small epsilon underflows to 0
        # (target_margin = 5e-324 was a math domain error, issue 15 item 7)
        return math.log(self.target_margin) + math.log(self.eps) - self.log_ec0

    def merit(self, xx, xy):
        """Objective to minimise, in the NLP's scaling, evaluated in numpy."""
        if self.objective == "min_modification":
            return (self.ix0 * np.abs(xx) + self.iy0 * np.abs(xy)) / self.iref
        return -self.log_ratio(xx, xy)   # worst-case margin: -tau, with tau = log_ratio at best

    # -- starting points ----------------------------------------------------------------------
    def starts(self, n_starts: int, n_grid: int = 25):
        """Starting points: the best grid point of each distinct basin that might hold the optimum.

        Feasible grid points are ranked by merit (else by least violation). A discrete local
        minimum of the grid is a basin; a further basin is started only if its grid value, less
        the largest change to a grid neighbour (a bound on how much better its true minimum can
        be), still beats the best grid value. A total-change equality (both bounds equal, e.g.
        a pure redistribution) has no interior, so its grid is laid along the line instead.
        """
        hi = np.minimum(self.x_hi, GRID_ADDITION_CAP)
        equality = (self.s_lo is not None and self.s_hi is not None
                    and self.s_hi[1] - self.s_lo[1] <= 1e-12 * self.iref)
        if equality:
            s = self.s_lo[1]
            # x_X range for which x_Y = (s - I_X0 x_X) / I_Y0 stays in its box
            lo_x = max(self.x_lo[0], (s - self.iy0 * hi[1]) / self.ix0)
            hi_x = min(hi[0], (s - self.iy0 * self.x_lo[1]) / self.ix0)
            if lo_x > hi_x:
                return [(0.0, 0.0)], False
            gx = np.linspace(lo_x, hi_x, 8 * n_grid + 1)
            gy = np.clip((s - self.ix0 * gx) / self.iy0, self.x_lo[1], hi[1])
        else:
            axes = [np.unique(np.concatenate([
                np.linspace(lo, h, n_grid), [0.0] if lo <= 0 <= h else [],
                np.geomspace(h, top, 5) if top > h else []]))
                for lo, h, top in zip(self.x_lo, hi, self.x_hi)]
            gx, gy = np.meshgrid(*axes, indexing="ij")
        viol = self.violation(gx, gy)
        merit = self.merit(gx, gy)
        viol = np.where(np.isfinite(merit), viol, np.inf)
        feasible = viol <= (1e-12 if equality else 0.0)
        score = np.where(feasible, merit, np.inf) if feasible.any() else viol
        minima, spread = _grid_minima(score)
        if minima.size == 0:
            return [(0.0, 0.0)], bool(feasible.any())
        flat, fx, fy = score.ravel(), gx.ravel(), gy.ravel()
        best = flat[minima[0]]
        picks, seen = [], []
        for k in minima:
            val = flat[k]
            if len(picks) == n_starts or (picks and val - spread[k] >= best):
                break
            if any(abs(val - v) <= 1e-12 * max(1.0, abs(v)) for v in seen):
                continue  # a plateau of equal grid minima is one basin
            seen.append(val)
            picks.append((float(fx[k]), float(fy[k])))
        return picks, bool(feasible.any())

    # -- NLP arrays -----------------------------------------------------------------------------
    def params(self):
        p = np.zeros(len(_P_NAMES))
        p[_P["inertia_x"]], p[_P["inertia_y"]] = self.ix0, self.iy0
        p[_P["damping_x"]], p[_P["damping_y"]] = self.cx0, self.cy0
        p[_P["k_t_tp2"]], p[_P["period"]] = self.kt, self.tp
        p[_P["log_eps_crit0"]], p[_P["inertia_ref"]] = self.log_ec0, self.iref
        p[_P["beta"]] = self.beta
        for slot in ("rattle_odd", "rattle_even"):
            row = self.rattle.get(slot)
            key = "m_odd2" if slot == "rattle_odd" else "m_even2"
            p[_P[key]] = 0.0 if row is None else row.m2
        return p

    def bounds(self, rows):
        if self.objective == "min_modification":
            lbx = np.zeros(4)
            ubx = np.concatenate([self.x_hi, -self.x_lo])
        elif self.objective == "max_worst_case_margin":
            lbx = np.concatenate([self.x_lo, [-np.inf]])
            ubx = np.concatenate([self.x_hi, [np.inf]])
        else:
            lbx, ubx = self.x_lo.copy(), self.x_hi.copy()
        lbg, ubg = [], []
        for r in rows:
            if r == "total":
                lbg.append(-np.inf if self.s_lo is None else self.s_lo[1] / self.iref)
                ubg.append(np.inf if self.s_hi is None else self.s_hi[1] / self.iref)
            elif r == "target":
                lbg.append(self.target_lb)
                ubg.append(np.inf)
            elif r in ("band_lo", "band_hi"):
                e = self.eps_band[0] if r == "band_lo" else self.eps_band[1]
                lbg.append(-np.inf if e == 0 else math.log(e / self.eps_band[1]))
                ubg.append(np.inf)
            elif r in ("rattle_odd", "rattle_even"):
                lbg.append(-np.inf)
                ubg.append(self.rattle[r].rhs)
        return lbx, ubx, np.array(lbg), np.array(ubg)

    def z0(self, xx, xy):
        if self.objective == "min_modification":
            return np.array([max(xx, 0), max(xy, 0), max(-xx, 0), max(-xy, 0)])
        if self.objective == "max_worst_case_margin":
            return np.array([xx, xy, float(self.log_ratio(xx, xy))])
        return np.array([xx, xy])

    def x_of_z(self, z):
        if self.objective == "min_modification":
            return z[0] - z[2], z[1] - z[3]
        return z[0], z[1]

    def design_at(self, xx, xy) -> Design:
        ix, iy, cx, cy = _modified(self.ix0, self.iy0, self.cx0, self.cy0, xx, xy,
                                   self.scale_damping)
        return self.design.replace(inertia_x=ix, inertia_y=iy, damping_x=cx, damping_y=cy)


def _grid_minima(score: np.ndarray):
    """Flat indices of the discrete local minima of ``score`` (any ndim; +inf = excluded), best
    first, and at every point the largest |score change| to a finite neighbour."""
    fin = np.isfinite(score)
    lo = minimum_filter(np.where(fin, score, np.inf), size=3, mode="constant", cval=np.inf)
    hi = maximum_filter(np.where(fin, score, -np.inf), size=3, mode="constant", cval=-np.inf)
    is_min = fin & (score <= lo)
    with np.errstate(invalid="ignore"):
        spread = np.where(fin, np.maximum(hi - score, score - lo), 0.0).ravel()
    idx = np.flatnonzero(is_min.ravel())
    return idx[np.argsort(score.ravel()[idx], kind="stable")], spread


# ---------------------------------------------------------------------------------------------
# Public entry points


def optimise_mass(design: Design, constraints: MassConstraints | dict | None = None,
                  objective: str = "max_epsilon_crit", *, target_margin: float | None = None,
                  epsilon_range: Sequence[float] | None = None, scale_damping: bool = False,
                  n_starts: int = 3, verify_rattle: bool = True, speed_rpm_range=None,
                  drag_law=None, eccentricity_distribution=None,
                  min_probability_silent=None) -> MassOptimisation:
    """Optimal inertia changes dI_X, dI_Y [kg m^2] for one design.

    With ``speed_rpm_range`` [lo, hi] [rpm] and ``drag_law`` ({"exponent": p}), an
    ``eccentricity_distribution`` with ``min_probability_silent`` (the chance constraint), or the
    objective ``max_probability_silent``, the speed-robust problem of :mod:`.robust` is solved
    instead (a semi-infinite program by the exchange method, verified by the exact envelope).

    Parameters
    ----------
    design : Design
        The pump design (scalar fields).
    constraints : MassConstraints or dict, optional
        Named constraints (see :class:`MassConstraints`); a dict is passed to it.
    objective : {"max_epsilon_crit", "min_modification", "max_worst_case_margin"}
        (a) maximise epsilon_crit; (b) least modification |dI_X| + |dI_Y| [kg m^2] reaching
        epsilon_crit / epsilon >= ``target_margin`` (split variables dI = I0 (a - b), a, b >= 0,
        so the objective is smooth); (c) maximise the worst-case margin min epsilon_crit / epsilon
        over ``epsilon_range`` in epigraph form (t <= epsilon_crit / epsilon at both band ends;
        the margin is monotone in epsilon, so the ends suffice). Since epsilon_crit does not
        depend on epsilon, (c) has the optimum of (a) unless a rattle row (evaluated at
        epsilon_max, its worst end) is present: then it is (a) with the band's robust rattle row
        (see test_worst_case_margin_reduces_to_max_epsilon_crit).
    target_margin : float, optional
        Required margin epsilon_crit / epsilon [-] for min_modification, > 0.
    epsilon_range : (float, float), optional
        Eccentricity band [epsilon_min, epsilon_max] [rad] (as ``epsilon`` = e / r) for
        max_worst_case_margin.
    scale_damping : bool
        Scale each shaft's drag with its inertia (c_i = c_i0 I_i / I_i0); default: drag as designed.
    n_starts : int
        Largest number of IPOPT starts (one per basin found on the grid).
    verify_rattle : bool
        Check the optimum with the exact ``solver.orbits.rattle_orbits`` when the rattle
        constraint is present and that function is available.

    Returns
    -------
    MassOptimisation
        ``status`` "optimal", "infeasible" (no feasible point, or no optimum inside the model's
        domain), "not_converged" or "failed"; an unconverged solve is never reported optimal.

    Raises
    ------
    DomainError
        Bad constraints (removal fraction outside [0, 1), lower > upper, ...), a bad objective,
        target or band.
    """
    if (speed_rpm_range is not None or drag_law is not None or eccentricity_distribution is not None
            or min_probability_silent is not None or objective == "max_probability_silent"):
        from .robust import optimise_mass_robust
        return optimise_mass_robust(
            design, constraints, objective, speed_rpm_range=speed_rpm_range, drag_law=drag_law,
            target_margin=target_margin, epsilon_range=epsilon_range,
            eccentricity_distribution=eccentricity_distribution,
            min_probability_silent=min_probability_silent, scale_damping=scale_damping)
    t0 = time.perf_counter()
    if not isinstance(design, Design):
        design = Design(**design)
    cons = _as_constraints(constraints)
    _check_objective(objective, target_margin, epsilon_range)
    if np.ndim(design.inertia_x) != 0:
        raise DomainError("design", "array",
                          "optimise_mass takes one design; use optimise_mass_batch")
    if cons.kappa_avoid_band is not None:
        return _solve_avoid_band(design, cons, objective, target_margin, epsilon_range,
                                 scale_damping, n_starts, verify_rattle, t0)
    inst = _Instance(design, cons, objective, target_margin, epsilon_range, scale_damping)
    return _solve(inst, n_starts, verify_rattle, t0)


#: Designs per joint (block-diagonal) IPOPT solve in :func:`optimise_mass_batch`.
BATCH_CHUNK = 128


def optimise_mass_batch(designs: Iterable[Design | dict], constraints=None,
                        objective: str = "max_epsilon_crit", *, errors: str = "raise",
                        target_margin: float | None = None,
                        epsilon_range: Sequence[float] | None = None,
                        scale_damping: bool = False, n_starts: int = 3,
                        verify_rattle: bool = True, chunk: int = BATCH_CHUNK) -> list:
    """:func:`optimise_mass` for many designs, with the NLP built once and solved in blocks.

    The designs of one problem structure are solved ``chunk`` at a time as one block-diagonal
    NLP (IPOPT's fixed cost per call is paid once per chunk; the blocks share no variable, so
    a successful joint solve is a KKT point of every block). Each design's first start comes
    from its own grid; any further basin is solved on its own, and the best converged answer is
    kept, exactly as in :func:`optimise_mass`. A chunk whose joint solve does not succeed (one
    infeasible design is enough) is solved design by design instead, so the statuses are the
    single-solve ones.

    Parameters
    ----------
    designs : iterable of Design or dict
    constraints : MassConstraints, dict, or a sequence of them (one per design)
        The same constraints for every design, or one set per design (the NLP depends on which
        constraint rows are present, not on their values).
    objective, target_margin, epsilon_range, scale_damping, n_starts, verify_rattle
        As in :func:`optimise_mass`.
    errors : {"raise", "return"}
        A design or constraint set outside the domain raises DomainError (``"raise"``) or leaves
        the exception in its slot of the result (``"return"``), without failing the others.
    chunk : int
        Designs per joint solve (>= 1; 1 solves each design on its own).

    Returns
    -------
    list of MassOptimisation (or DomainError with ``errors="return"``), in input order.
    """
    designs = list(designs)
    if constraints is None or isinstance(constraints, (MassConstraints, dict)):
        per = [constraints] * len(designs)
    else:
        per = list(constraints)
        if len(per) != len(designs):
            raise DomainError("constraints", len(per),
                              f"must be one set or one per design ({len(designs)})")
    if isinstance(chunk, bool) or int(chunk) != chunk or chunk < 1:
        raise DomainError("chunk", chunk, "must be an integer >= 1")
    _check_objective(objective, target_margin, epsilon_range)
    out: list = [None] * len(designs)
    spent = [0.0] * len(designs)
    preps: dict = {}                       # structure -> [(index, _Prepared)]
    for i, (d, c) in enumerate(zip(designs, per)):
        t0 = time.perf_counter()
        try:
            d = d if isinstance(d, Design) else Design(**d)
            cons = _as_constraints(c)
            if np.ndim(d.inertia_x) != 0:
                raise DomainError("design", "array", "each batch item is one design")
        except DomainError as exc:
            if errors != "return":
                raise
            out[i] = exc
            continue
        if cons.kappa_avoid_band is not None:   # a disjunction: two problems, solved alone
            out[i] = _solve_avoid_band(d, cons, objective, target_margin, epsilon_range,
                                       scale_damping, n_starts, verify_rattle, t0)
            continue
        inst = _Instance(d, cons, objective, target_margin, epsilon_range, scale_damping)
        prep = _prepare(inst, n_starts, t0)
        spent[i] = time.perf_counter() - t0
        if isinstance(prep, MassOptimisation):
            out[i] = prep
        else:
            preps.setdefault(inst.structure, []).append((i, prep))
    for group in preps.values():
        for k in range(0, len(group), int(chunk)):
            block = group[k:k + int(chunk)]
            t0 = time.perf_counter()
            first = _run_joint([p for _, p in block]) if len(block) > 1 else None
            share = (time.perf_counter() - t0) / len(block)
            for j, (i, prep) in enumerate(block):
                t1 = time.perf_counter() - spent[i] - share
                if first is None:
                    runs = [_run(prep, s) for s in prep.starts]
                    size = 1
                else:
                    runs = [first[j]] + [_run(prep, s) for s in prep.starts[1:]]
                    size = len(block)
                out[i] = _finish(prep, runs, verify_rattle, t1, batch_size=size)
    return out


def _run_joint(block: list):
    """Solve the first start of every problem in ``block`` as one NLP; None if it fails.

    The block is padded with copies of its last problem up to a power of two, so that at most
    log2(chunk) joint NLPs are ever built per structure.
    """
    n = len(block)
    size = 1 << (n - 1).bit_length()
    block = block + [block[-1]] * (size - n)
    built = block[0].built
    cat = lambda xs: np.concatenate(xs)  # noqa: E731
    try:
        out, st = built.solve(
            n=len(block), x0=cat([_z0(p, p.starts[0]) for p in block]),
            p=cat([p.p for p in block]), lbx=cat([p.lbx for p in block]),
            ubx=cat([p.ubx for p in block]), lbg=cat([p.lbg for p in block]),
            ubg=cat([p.ubg for p in block]))
    except RuntimeError:
        return None
    if not st["success"] or st["return_status"] != "Solve_Succeeded":
        return None
    nz, ng = built.nz, len(built.rows)
    runs = []
    for j, prep in enumerate(block[:n]):
        z = out["x"][j * nz:(j + 1) * nz]
        f, _ = built.fg(z, prep.p)
        runs.append(({"x": z, "f": np.array([float(f)]),
                      "g": out["g"][j * ng:(j + 1) * ng],
                      "lam_x": out["lam_x"][j * nz:(j + 1) * nz],
                      "lam_g": out["lam_g"][j * ng:(j + 1) * ng]}, st))
    return runs


def _as_constraints(constraints) -> MassConstraints:
    if constraints is None:
        return MassConstraints()
    if isinstance(constraints, MassConstraints):
        return constraints
    unknown = set(constraints) - set(MassConstraints.__dataclass_fields__)
    if unknown:
        name = sorted(unknown)[0]
        raise DomainError(f"constraints.{name}", constraints[name], "is not a known constraint")
    return MassConstraints(**{k: v for k, v in constraints.items() if v is not None})


def _solve_avoid_band(design, cons, objective, target_margin, epsilon_range, scale_damping,
                      n_starts, verify_rattle, t0):
    """kappa outside (lo, hi) 2 pi^2 is a disjunction: solve both sides, keep the better."""
    lo, hi = cons.kappa_avoid_band
    kmin, kmax = cons.kappa_min_factor, cons.kappa_max_factor
    sides = [(kmin, lo if kmax is None else min(lo, kmax)),      # kappa <= lo 2 pi^2
             (hi if kmin is None else max(hi, kmin), kmax)]      # kappa >= hi 2 pi^2
    branches = []
    for smin, smax in sides:
        if smin is not None and smax is not None and smin > smax:
            continue  # this side of the band is excluded by the other kappa limits
        c = cons.replace(kappa_avoid_band=None, kappa_min_factor=smin, kappa_max_factor=smax)
        inst = _Instance(design, c, objective, target_margin, epsilon_range, scale_damping)
        branches.append(_solve(inst, n_starts, verify_rattle, t0))
    optimal = [b for b in branches if b.status == "optimal"]
    if optimal:
        sign = 1.0 if objective == "min_modification" else -1.0
        best = min(optimal, key=lambda b: sign * b.objective_value)
    else:
        best = branches[0] if branches else None
        if best is None:
            raise DomainError("kappa_avoid_band", cons.kappa_avoid_band,
                              "excludes every kappa allowed by kappa_min_factor/kappa_max_factor")
    # the band's own bound is reported under its name
    renamed = tuple(
        ActiveConstraint("kappa_avoid_band", a.side, a.bound, a.unit, a.multiplier)
        if a.name in ("kappa_min_factor", "kappa_max_factor") and a.bound in (lo, hi) else a
        for a in best.active_constraints)
    info = best.solver
    info = SolverInfo(info.status, info.iterations,
                      sum(b.solver.iterations_total for b in branches),
                      time.perf_counter() - t0, sum(b.solver.starts for b in branches),
                      info.return_status, info.message, info.batch_size, info.missing_limits)
    return _replace(best, active_constraints=renamed, solver=info)


def _replace(res: MassOptimisation, **changes) -> MassOptimisation:
    d = {k: getattr(res, k) for k in res.__dataclass_fields__}
    d.update(changes)
    return MassOptimisation(**d)


def _before(inst: _Instance):
    ec0 = math.exp(inst.log_ec0)
    margin0 = ec0 / inst.eps if inst.eps > 0 else math.inf
    wc0 = ec0 / inst.eps_band[1] if inst.eps_band else None
    return ec0, margin0, wc0


def _answer(inst, status, t0, iters=0, iters_total=0, starts=0, ret="", msg="", batch_size=1,
            missing_limits=(), **after):
    ec0, m0, wc0 = _before(inst)
    info = SolverInfo(status, iters, iters_total, time.perf_counter() - t0, starts, ret, msg,
                      batch_size, tuple(missing_limits))
    base = dict(status=status, objective=inst.objective, design=inst.design,
                design_optimised=None, delta_inertia_x=None, delta_inertia_y=None,
                epsilon_crit_before=ec0, epsilon_crit_after=None,
                eccentricity_crit_before=ec0 * inst.r, eccentricity_crit_after=None,
                margin_before=m0, margin_after=None, worst_case_margin_before=wc0,
                worst_case_margin_after=None, objective_value=None, solver=info)
    base.update(after)
    return MassOptimisation(**base)


def _linear_infeasibility(inst: _Instance) -> str:
    """Reason the box and the linear row alone have no feasible point ('' if they have one)."""
    lo_box = inst.ix0 * inst.x_lo[0] + inst.iy0 * inst.x_lo[1]
    hi_box = inst.ix0 * inst.x_hi[0] + inst.iy0 * inst.x_hi[1]
    if inst.s_lo is not None and inst.s_lo[1] > hi_box:
        return f"{inst.s_lo[0]} needs dI_X + dI_Y >= {inst.s_lo[1]:.6g} kg m^2; the addition " \
               f"limits allow at most {hi_box:.6g}"
    if inst.s_hi is not None and inst.s_hi[1] < lo_box:
        return f"{inst.s_hi[0]} needs dI_X + dI_Y <= {inst.s_hi[1]:.6g} kg m^2; the removal " \
               f"limits allow at least {lo_box:.6g}"
    if inst.s_lo is not None and inst.s_hi is not None and inst.s_lo[1] > inst.s_hi[1]:
        return f"{inst.s_lo[0]} and {inst.s_hi[0]} leave no total inertia change"
    for row in inst.rattle.values():
        if not row.rhs > 0:
            return (f"{row.name} needs beta > epsilon (no P(m,1,0) flight stays one-sided "
                    "otherwise), which no mass change can give")
    return ""


@dataclass
class _Prepared:
    """One design's problem ready for IPOPT: its solver, parameters, bounds and starts."""

    inst: _Instance
    built: _Built
    p: np.ndarray
    lbx: np.ndarray
    ubx: np.ndarray
    lbg: np.ndarray
    ubg: np.ndarray
    starts: list
    grid_feasible: bool


def _prepare(inst: _Instance, n_starts: int, t0: float):
    """A _Prepared problem, or the MassOptimisation answer when the linear part is infeasible."""
    reason = _linear_infeasibility(inst)
    if reason:
        return _answer(inst, "infeasible", t0, msg=reason)
    built = _solver_for(inst.structure)
    lbx, ubx, lbg, ubg = inst.bounds(built.rows)
    starts, grid_feasible = inst.starts(max(1, n_starts))
    return _Prepared(inst, built, inst.params(), lbx, ubx, lbg, ubg, starts, grid_feasible)


def _z0(prep: _Prepared, start) -> np.ndarray:
    return np.clip(prep.inst.z0(*start), prep.lbx, prep.ubx)


def _run(prep: _Prepared, start):
    try:
        return prep.built.solve(x0=_z0(prep, start), p=prep.p, lbx=prep.lbx, ubx=prep.ubx,
                                lbg=prep.lbg, ubg=prep.ubg)
    except RuntimeError as exc:  # evaluation error inside CasADi
        return None, {"return_status": f"error: {exc}", "success": False, "iter_count": 0}


def _solve(inst: _Instance, n_starts: int, verify_rattle: bool, t0: float) -> MassOptimisation:
    prep = _prepare(inst, n_starts, t0)
    if isinstance(prep, MassOptimisation):
        return prep
    runs = [_run(prep, start) for start in prep.starts]
    return _finish(prep, runs, verify_rattle, t0)


def _finish(prep: _Prepared, runs, verify_rattle: bool, t0: float,
            batch_size: int = 1) -> MassOptimisation:
    """The answer from the IPOPT runs of one design: best converged, feasible run, or why not."""
    inst, built, lbx, ubx = prep.inst, prep.built, prep.lbx, prep.ubx
    grid_feasible = prep.grid_feasible
    iters_total = sum(max(st["iter_count"], 0) for _, st in runs)
    good = []
    for out, st in runs:
        if out is None or not st["success"] or st["return_status"] != "Solve_Succeeded":
            continue
        xx, xy = inst.x_of_z(out["x"])
        if inst.violation(xx, xy) > 1e-7 or np.any(out["x"] < lbx - 1e-7) \
                or np.any(out["x"] > ubx + 1e-7):
            continue
        good.append((float(out["f"][0]), out, st))
    if not good:
        statuses = [st["return_status"] for _, st in runs]
        iters = runs[0][1]["iter_count"] if runs else 0
        if all(s in _INFEASIBLE_STATUSES for s in statuses) and not grid_feasible:
            return _answer(inst, "infeasible", t0, iters, iters_total, len(runs), statuses[0],
                           "no feasible point: IPOPT converged to a point of least "
                           "infeasibility from every start, and no grid point is feasible")
        if any(s in _UNBOUNDED_STATUSES for s in statuses):
            missing = _unset_limits(inst)
            return _answer(inst, "unbounded", t0, iters, iters_total, len(runs), statuses[0],
                           "unbounded: the iterates diverged (no optimum); give "
                           + (" or ".join(missing) or "tighter limits"), missing_limits=missing)
        proof = "" if grid_feasible else _prove_infeasible(inst)
        if proof:
            return _answer(inst, "infeasible", t0, iters, iters_total, len(runs),
                           ", ".join(sorted(set(statuses))), proof)
        failed = any(s.startswith("error") for s in statuses)
        return _answer(inst, "failed" if failed else "not_converged", t0, iters, iters_total,
                       len(runs), ", ".join(sorted(set(statuses))),
                       "IPOPT did not converge from any start")
    f, out, st = min(good, key=lambda t: t[0])
    xx, xy = (float(v) for v in inst.x_of_z(out["x"]))
    for i, ax in enumerate("xy"):
        xi = (xx, xy)[i]
        if inst.guard_lo[i] and xi <= inst.x_lo[i] + 1e-6:
            return _answer(inst, "unbounded", t0, st["iter_count"], iters_total, len(runs),
                           st["return_status"],
                           f"unbounded: the optimum strips shaft {ax.upper()} to the domain "
                           f"guard I >= {MIN_INERTIA_FRACTION} I0; give max_removal_fraction_{ax}",
                           missing_limits=(f"max_removal_fraction_{ax}",))
        if inst.guard_hi[i] and xi >= inst.x_hi[i] * (1 - 1e-6):
            return _answer(inst, "unbounded", t0, st["iter_count"], iters_total, len(runs),
                           st["return_status"],
                           f"unbounded: the optimum makes shaft {ax.upper()} heavier without "
                           f"limit (guard I <= {MAX_INERTIA_FACTOR:g} I0); give max_addition_{ax}",
                           missing_limits=(f"max_addition_{ax}",))
    return _optimal(inst, built, out, st, xx, xy, iters_total, len(runs), verify_rattle, t0,
                    batch_size)


def _unset_limits(inst: _Instance) -> tuple[str, ...]:
    """The removal and addition limits the request left out (each replaced by a domain guard)."""
    return tuple([f"max_removal_fraction_{ax}" for ax, g in zip("xy", inst.guard_lo) if g]
                 + [f"max_addition_{ax}" for ax, g in zip("xy", inst.guard_hi) if g])


def _prove_infeasible(inst: _Instance) -> str:
    """A proof that no point is feasible, for the two nonlinear rows where one is cheap ('' if none).

    Rattle rows (drag as designed): the drift c = pi c_Y T_p (1/I_X + 1/I_Y) falls with either
    inertia, and its least value over the box and I_X + I_Y <= S is at I_X = I_Y = S/2 clipped
    to the box (1/I_X + 1/(S - I_X) is convex and symmetric); if even that breaks a rattle row,
    nothing meets it. Target margin: the largest reachable epsilon_crit is the optimum of
    max_epsilon_crit under the same constraints; if that falls short of the target, so does
    every point.
    """
    if inst.rattle and not inst.scale_damping:
        ix_lo, iy_lo = inst.ix0 * (1 + inst.x_lo[0]), inst.iy0 * (1 + inst.x_lo[1])
        ix_hi, iy_hi = inst.ix0 * (1 + inst.x_hi[0]), inst.iy0 * (1 + inst.x_hi[1])
        total = ix_hi + iy_hi
        if inst.s_hi is not None:
            total = min(total, inst.ix0 + inst.iy0 + inst.s_hi[1])
        lo, hi = max(ix_lo, total - iy_hi), min(ix_hi, total - iy_lo)
        if lo <= hi:
            ix = min(max(0.5 * total, lo), hi)
            for row in inst.rattle.values():
                least = _rattle_ratio(ix, total - ix, inst.cy0, inst.tp, inst.beta, row.m2)
                if least > row.rhs * (1 + 1e-9):
                    return (f"no feasible point: {row.name} is broken even at the heaviest "
                            f"allowed shafts (I_X = {ix:.6g}, I_Y = {total - ix:.6g} kg m^2)")
    if inst.objective == "min_modification" and inst.eps > 0:
        best = optimise_mass(inst.design, inst.cons, "max_epsilon_crit",
                             scale_damping=inst.scale_damping, verify_rattle=False)
        if best.status == "infeasible":
            return best.solver.message
        if best.status == "optimal" and best.margin_after < inst.target_margin * (1 - 1e-9):
            return (f"no feasible point: the largest margin these constraints allow is "
                    f"{best.margin_after:.6g} < target_margin {inst.target_margin:.6g}")
    return ""


def _objective_value(inst: _Instance, f: float):
    """Objective quantity Q from the NLP's f, and dQ/df (for converting multipliers)."""
    if inst.objective == "max_epsilon_crit":
        q = math.exp(inst.log_ec0 - f)                       # f = -log(ec/ec0)
        return q, -q
    if inst.objective == "min_modification":
        return f * inst.iref, inst.iref                      # f = sum I0 |x| / Iref
    q = math.exp(inst.log_ec0 - f) / inst.eps_band[1]        # f = -tau, t = ec0 e^tau / eps_hi
    return q, -q


def _optimal(inst, built, out, st, xx, xy, iters_total, starts, verify_rattle, t0,
             batch_size=1):
    f = float(out["f"][0])
    _, dq_df = _objective_value(inst, f)
    active = _active_constraints(inst, built, out, dq_df)
    opt = inst.design_at(xx, xy)
    # the closed form of solver.plc.epsilon_crit, same algebra (see
    # test_casadi_epsilon_crit_matches_plc); avoids re-validating a Model per solve
    ec = math.exp(float(inst.log_ratio(xx, xy)) + inst.log_ec0)
    margin = ec / inst.eps if inst.eps > 0 else math.inf
    wc = ec / inst.eps_band[1] if inst.eps_band else None
    rattle = _rattle_check(inst, opt) if (verify_rattle and inst.rattle) else None
    return _answer(inst, "optimal", t0, st["iter_count"], iters_total, starts,
                   st["return_status"], batch_size=batch_size, design_optimised=opt,
                   delta_inertia_x=float(opt.inertia_x) - inst.ix0,
                   delta_inertia_y=float(opt.inertia_y) - inst.iy0,
                   epsilon_crit_after=ec, eccentricity_crit_after=ec * inst.r,
                   margin_after=margin, worst_case_margin_after=wc,
                   objective_value=(abs(float(opt.inertia_x) - inst.ix0)
                                    + abs(float(opt.inertia_y) - inst.iy0)
                                    if inst.objective == "min_modification"
                                    else (wc if wc is not None else ec)),
                   active_constraints=tuple(active), rattle_check=rattle)


def _active_constraints(inst: _Instance, built: _Built, out, dq_df, tol=1e-6):
    """Active bounds with dQ/d(bound) = dQ/df * df/d(nlp bound) * d(nlp bound)/d(bound).

    CasADi's multipliers make the Lagrangian f + lam_x' x + lam_g' g stationary, with lam > 0
    on an active upper bound and lam < 0 on an active lower one, so df*/d(nlp bound) = -lam
    for whichever bound is active (derived: see test_multipliers_match_finite_differences).
    """
    z, lam_x, g, lam_g = out["x"], out["lam_x"], out["g"], out["lam_g"]
    lbx, ubx, lbg, ubg = inst.bounds(built.rows)
    act = []

    def add(name, side, bound, unit, lam, dnlp_dbound):
        act.append(ActiveConstraint(name, side, float(bound), unit,
                                    float(dq_df * (-lam) * dnlp_dbound)))

    def side_of(val, lo, hi, lam):
        at_lo = np.isfinite(lo) and val <= lo + tol
        at_hi = np.isfinite(hi) and val >= hi - tol
        if at_lo and at_hi:
            return "lower" if lam < 0 else "upper"
        return "lower" if at_lo else ("upper" if at_hi else None)

    # variable bounds -> removal / addition limits
    for i, ax in enumerate("xy"):
        i0 = (inst.ix0, inst.iy0)[i]
        rem = getattr(inst.cons, f"max_removal_fraction_{ax}")
        add_lim = getattr(inst.cons, f"max_addition_{ax}")
        if inst.objective == "min_modification":
            ja, jb = i, i + 2            # a = addition part (ub = add/I0), b = removal (ub = r)
            if add_lim is not None and side_of(z[ja], lbx[ja], ubx[ja], lam_x[ja]) == "upper":
                add(f"max_addition_{ax}", "upper", add_lim, "kg m^2", lam_x[ja], 1.0 / i0)
            if rem is not None and side_of(z[jb], lbx[jb], ubx[jb], lam_x[jb]) == "upper":
                add(f"max_removal_fraction_{ax}", "lower", rem, "-", lam_x[jb], 1.0)
        else:
            s = side_of(z[i], lbx[i], ubx[i], lam_x[i])
            if s == "lower" and rem is not None:
                add(f"max_removal_fraction_{ax}", "lower", rem, "-", lam_x[i], -1.0)
            elif s == "upper" and add_lim is not None:
                add(f"max_addition_{ax}", "upper", add_lim, "kg m^2", lam_x[i], 1.0 / i0)
    for k, row in enumerate(built.rows):
        s = side_of(g[k], lbg[k], ubg[k], lam_g[k])
        if s is None:
            continue
        if row == "total":
            name, bound = inst.s_lo if s == "lower" else inst.s_hi
            if name.startswith("total_change"):
                add(name, s, bound, "kg m^2", lam_g[k], 1.0 / inst.iref)
            else:   # kappa factor f: s_bound = 2 K / (f 2 pi^2) - sum I0
                fac = getattr(inst.cons, name)
                dsd = -2.0 * inst.kt / (fac**2 * KAPPA_RESONANCE) / inst.iref
                add(name, "lower" if name == "kappa_min_factor" else "upper", fac, "-",
                    lam_g[k], dsd)
        elif row == "target":
            add("target_margin", "lower", inst.target_margin, "-", lam_g[k],
                1.0 / inst.target_margin)
        elif row in ("rattle_odd", "rattle_even"):
            r = inst.rattle[row]
            add(r.name, "upper", r.bound, "rad", lam_g[k], r.dnlp_dbeta)
    return act


def _rattle_check(inst: _Instance, opt: Design):
    """Exact check of the one-sided rattle rows with solver.orbits, when it is available."""
    try:
        from ..orbits import rattle_orbits
        orbits = rattle_orbits(opt.to_model(), m_max=inst.cons.rattle_m_max, p111=False)
    except (ImportError, NotImplementedError):
        return None
    except Exception as exc:  # noqa: BLE001 - the exact check is advisory, never fatal
        return {"method": "exact (solver.orbits.rattle_orbits)", "error": repr(exc)}
    existing = [o for o in orbits if o.type == "P(m,1,0)" and o.exists and o.min_phi is not None]
    two_sided = [f"{o.type} m={o.m} {o.phase}" for o in existing if o.min_phi <= -inst.beta]
    # beta is unchanged by the inertias; the clearance is the exact distance to the -beta face
    clearance = min((o.min_phi + inst.beta for o in existing), default=None)
    return {"method": "exact (solver.orbits.rattle_orbits)", "one_sided": not two_sided,
            "two_sided_orbits": two_sided, "min_clearance": clearance}
