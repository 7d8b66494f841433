"""Rattle orbits of the impacting model (section 3): P(m,1,0), P(1,1,1) and their stability.

Layout: :mod:`.flight` (free flight, impact, the impact map's Jacobian, exact flight extremes),
:mod:`.flight_scan` (its compiled kernels), :mod:`.pm10` (P(m,1,0)), :mod:`.p111` (P(1,1,1));
this module holds the public scalar interface (:class:`Orbit`, :func:`rattle_orbits`,
:func:`orbit_start`).

Impacting model (kappa -> infinity, as in the paper's section 3). In free flight |Phi| < beta the
shafts decouple (model.py's shaft equations with B = 0)::

    theta_X' = w0_X + (p - w0_X) exp(-lam_X u),   w0_X = 4 pi / (1 + zeta),  lam_X = delta_X / (1 + eta)
    theta_Y' = q exp(-lam_Y u),                                               lam_Y = delta_Y / (1 - eta)

(u = time since the last impact, p, q = shaft speeds just after it). For zeta = 0 the rates are the
paper's lambda_+- = delta / (1 +- eta) of (17). At Phi = +-beta the impact reverses the relative
velocity Psi with restitution r (Newtonian, r = 1 in the paper, (27)) and conserves the angular
momentum (1 + eta) theta_X' + (1 - eta) theta_Y' ((16), (28), (29): Z + eta Psi is conserved).

State between impacts: the impact time tau, the relative shaft speed w = theta_X' - theta_Y'
and the momentum M = (1 + eta) theta_X' + (1 - eta) theta_Y'. Carrying w itself (not p - q) keeps
the O(delta) relative motion free of cancellation against the O(4 pi) shaft speeds.

P(m,1,0), generalised here to unequal damping (derived: periodicity of the shaft speeds over m
revolutions, zero net relative rotation, momentum conservation and velocity reversal; see
tests/test_orbits.py::test_pm10_condition_reduces_to_eq18 and the simulation tests)::

    epsilon sin(2 pi sigma) = -[(1 - zeta) g(x_X) + (1 + zeta) g(x_Y)] / (1 + zeta)
    x_X = lam_X m / 2,  x_Y = lam_Y m / 2,  g(x) = x coth x - 1
    v   = 2 pi m delta (1 - zeta) / (1 - eta^2)             (impact velocity, any sigma)

For zeta = 0 the first line is (18) exactly (2 - x coth x - ... with x = delta m / (2 (1 -+ eta))),
written through g so that the ~1e-9 right-hand side is not the difference of numbers ~1.
"""

from __future__ import annotations

import gc
from dataclasses import dataclass, field, fields

import numpy as np

from ..errors import DomainError
from ..model import Model, as_model
from . import flight_scan  # noqa: F401  (re-exported)
from .flight import (GRID_PER_REV, TWO_PI, _Par, _refine_roots, dpsi_d2psi, flight,  # noqa: F401
                     flight_extremes, impact, map_jacobian, phi1, phi2, phi_psi, psi_dpsi,
                     xcothx_minus_1)
from .p111 import (NEAR_BOUNDARY, _p111_cycle, p111_constants, p111_orbits,  # noqa: F401
                   p111_orbits_batch, p111_roots)
from .pm10 import (M_MAX_LIMIT, PM10, eq18_printed, eq19_sigma, eq20_bound, eq20_printed,  # noqa: F401
                   eq22_23_min_phi, min_phi_leading_order, pm10_initial_state, pm10_orbits, pm10_rhs)

# ------------------------------------------------------------------------------------------
# Public scalar interface.

@dataclass(frozen=True)
class Orbit:
    """One periodic impacting orbit (scalar model).

    Attributes
    ----------
    type : "P(m,1,0)" or "P(1,1,1)"
    m : period in revolutions
    phase : "in" or "out" for P(m,1,0); None for P(1,1,1)
    exists : the defining equations have a solution ((18): |arcsin argument| <= 1)
    admissible : the solution stays inside the freeplay band between its impacts
    sigma : impact phase in [0, 1) (P(m,1,0)); None otherwise
    sigma_a, sigma_b : impact phases at +beta and -beta (P(1,1,1)); None otherwise
    impact_velocity : relative velocity |Psi| at the +beta impact [rad per revolution]
    impact_velocity_b : |Psi| at the -beta impact (P(1,1,1)); None otherwise
    min_phi, max_phi : extremes of Phi over the flight(s) [rad]
    stable : all multipliers inside the unit circle (None when not admissible)
    multipliers : eigenvalues of the linearised impact-to-impact map (complex), empty if n/a
    asymptotic : the paper's asymptotic values ((19), (22)/(23)) evaluated beside the exact ones
    near_boundary : the orbit is within NEAR_BOUNDARY (1e-9, relative) of an existence or
        admissibility boundary, so a perturbation of the inputs by a few ulps may add, remove or
        re-classify it (P(m,1,0): ||arg of (18)| - 1| or the flight's margin to +-beta;
        P(1,1,1): a near-degenerate root, a fold partner, the flight's margin or a grazing
        approach velocity; see solver.orbits.p111)
    """

    type: str
    m: int
    phase: str | None
    exists: bool
    admissible: bool
    sigma: float | None = None
    sigma_a: float | None = None
    sigma_b: float | None = None
    impact_velocity: float | None = None
    impact_velocity_b: float | None = None
    min_phi: float | None = None
    max_phi: float | None = None
    stable: bool | None = None
    multipliers: tuple = ()
    asymptotic: dict = field(default_factory=dict)
    near_boundary: bool = False


_ORBIT_FIELDS = tuple(f.name for f in fields(Orbit))


def _orbit_of(values) -> Orbit:
    """Orbit(*values) (every field, in declaration order) without the frozen dataclass's
    per-field object.__setattr__ (7 us an orbit: the batch builds 10^4 of them per 1000 designs);
    equal to the Orbit the constructor builds (test_fast_orbit_equals_the_constructed_one)."""
    o = object.__new__(Orbit)
    o.__dict__.update(zip(_ORBIT_FIELDS, values))
    return o


def _pm10_near_boundary(res: PM10, beta, eps):
    """P(m,1,0) orbits within NEAR_BOUNDARY of existence (|arg| = 1) or admissibility
    (min_phi = -beta, max_phi = beta), relative to 1 and to beta + epsilon."""
    b = np.asarray(beta, float)[:, None, None]
    scale = b + np.asarray(eps, float)[:, None, None]
    with np.errstate(invalid="ignore"):
        near_ex = np.abs(np.abs(res.arg) - 1.0) < NEAR_BOUNDARY
        m_lo = np.where(np.isfinite(res.min_phi), np.abs(res.min_phi + b), np.inf)
        m_hi = np.where(np.isfinite(res.max_phi) & (res.max_phi != b), np.abs(b - res.max_phi), np.inf)
        near_adm = res.exists & (np.minimum(m_lo, m_hi) < NEAR_BOUNDARY * scale)
    return near_ex | near_adm


def rattle_orbits_batch(models, m_max: int = 4, p111: bool = True) -> list[list[Orbit]]:
    """:func:`rattle_orbits` of many models at once (a Model of arrays, or scalars): one
    compiled P(m,1,0) pass and one compiled P(1,1,1) search over every model, then the Orbit
    lists in model order. The per-design :func:`rattle_orbits` is this with one model."""
    mod = as_model(models).broadcast()
    flat = Model(*(np.atleast_1d(np.ravel(np.asarray(getattr(mod, f), float)))
                   for f in ("delta", "kappa", "beta", "epsilon", "eta", "zeta")))
    n = flat.delta.size
    res = pm10_orbits(flat, m_max=m_max)
    near = _pm10_near_boundary(res, flat.beta, flat.epsilon)
    p3 = p111_orbits_batch(flat) if p111 else [[] for _ in range(n)]
    # The cyclic collector's passes, triggered by the 10^4 containers built per 1000 designs (none
    # cyclic), traverse every live object: half the building time. Paused while building, and
    # resumed only if it was running (a caller that paused it keeps it paused).
    was_on = gc.isenabled()
    gc.disable()
    try:
        return _build_orbits(res, near, p3, n, m_max)
    finally:
        if was_on:
            gc.enable()


def _build_orbits(res, near, p3, n, m_max):
    """The Orbit lists of rattle_orbits_batch from its P(m,1,0) table and P(1,1,1) dicts."""
    # Python objects built column-wise, once per field (per-element numpy access and per-element
    # isfinite tests dominated the batch's cost beside the compiled search)
    shape = (n * m_max * 2,)
    ex = np.reshape(res.exists, shape)
    adm = np.reshape(res.admissible, shape)

    def col(a, keep=None):
        """Flat list of a's values in orbit order, None where not finite (or not `keep`)."""
        a = np.reshape(np.asarray(a, float), shape)
        bad = ~np.isfinite(a) if keep is None else ~(np.isfinite(a) & keep)
        o = a.astype(object)
        o[bad] = None
        return o.tolist()

    sig, mn, mx = col(res.sigma, ex), col(res.min_phi, ex), col(res.max_phi, ex)
    v_l = np.reshape(np.asarray(res.impact_velocity, float), shape).astype(object)
    v_l[~ex] = None
    v_l = v_l.tolist()
    st_l = np.reshape(res.stable, shape).astype(object)
    st_l[~adm] = None
    st_l = st_l.tolist()
    mult = np.reshape(res.multipliers, shape + res.multipliers.shape[3:]).tolist()
    mult = [tuple(z) if e else () for z, e in zip(mult, ex.tolist())]
    asym = [{"sigma_eq19": a, "min_phi_eq22_23": b, "admissible_eq22_23": c, "arcsin_argument_eq18": g}
            for a, b, c, g in zip(col(res.sigma_asymptotic), col(res.min_phi_asymptotic),
                                  np.reshape(res.admissible_asymptotic, shape).tolist(), col(res.arg))]
    ms = [i + 1 for i in range(m_max) for _ in range(2)]
    phases = ["in", "out"] * m_max
    pm_rows = list(zip(ex.tolist(), adm.tolist(), sig, v_l, mn, mx, st_l, mult, asym,
                       np.reshape(near, shape).tolist()))
    per = 2 * m_max
    out = []
    for d in range(n):
        # fields in Orbit's order: type, m, phase, exists, admissible, sigma, sigma_a, sigma_b,
        # impact_velocity, impact_velocity_b, min_phi, max_phi, stable, multipliers,
        # asymptotic, near_boundary
        orbs = [_orbit_of(("P(m,1,0)", m, phase, e, a, sg, None, None, v, None, lo, hi, st, mu,
                           asy, nb))
                for m, phase, (e, a, sg, v, lo, hi, st, mu, asy, nb)
                in zip(ms, phases, pm_rows[d * per:(d + 1) * per])]
        for o in p3[d]:
            orbs.append(_orbit_of((
                "P(1,1,1)", 1, None, True, o["admissible"], None, o["sigma_a"], o["sigma_b"],
                o["impact_velocity"], o["impact_velocity_b"], o["min_phi"], o["max_phi"],
                o["stable"] if o["admissible"] else None,
                tuple(complex(z) for z in o["multipliers"]), {}, o["near_boundary"])))
        out.append(orbs)
    return out


def rattle_orbits(model, m_max: int = 4, p111: bool = True) -> list[Orbit]:
    """Every P(m,1,0) orbit for m = 1..m_max, both phases (existing or not), then every P(1,1,1)
    orbit (certified complete). The batch path with one model: bit-identical to a batch row."""
    mod = as_model(model)
    if np.ndim(mod.delta) or np.ndim(mod.epsilon):
        raise DomainError("model", "array", "rattle_orbits takes one model; use rattle_orbits_batch for arrays")
    return rattle_orbits_batch(mod, m_max=m_max, p111=p111)[0]


def orbit_start(model, orbit: str = "P(m,1,0)", m: int = 1, phase: str = "in", index: int = 0):
    """State (phi, psi, z) at an integer time on a rattle orbit, to start a simulation on it.

    The orbit's post-impact state is carried along its exact flight to the first integer time
    at or after its impact (the forcing has period 1, so that state is the orbit's state at
    tau = 0 too). ``orbit`` is "P(m,1,0)" (with ``m`` and ``phase``) or "P(1,1,1)" (``index``
    into :func:`p111_orbits`, in its order). Z = theta_X' + theta_Y' = M - eta w (derived from
    the definitions of w and M). Raises DomainError when the orbit does not exist.
    """
    mod = as_model(model)
    par = _Par.of(mod)
    if orbit == "P(m,1,0)":
        if not (isinstance(m, (int, np.integer)) and 1 <= m <= M_MAX_LIMIT):
            raise DomainError("initial.m", m, f"must be an integer in [1, {M_MAX_LIMIT}]")
        if phase not in ("in", "out"):
            raise DomainError("initial.phase", phase, 'must be "in" or "out"')
        try:
            st = pm10_initial_state(mod, m, phase)
        except DomainError as exc:
            raise DomainError("initial", f"P({m},1,0) {phase}", exc.rule) from exc
        tau, phi0 = st["tau"], float(mod.beta)
        w = st["theta_x_dot"] - st["theta_y_dot"]
        mom = (1 + mod.eta) * st["theta_x_dot"] + (1 - mod.eta) * st["theta_y_dot"]
    elif orbit == "P(1,1,1)":
        found = p111_orbits(mod)
        if not (isinstance(index, (int, np.integer)) and 0 <= index < len(found)):
            raise DomainError("initial.index", index,
                              f"must index one of the {len(found)} P(1,1,1) orbits of this model")
        sa = found[index]["state_a"]
        tau, phi0, w, mom = sa["tau"], float(mod.beta), sa["w"], sa["mom"]
        ua = (found[index]["sigma_b"] - found[index]["sigma_a"]) % 1.0
        if np.ceil(tau) - tau > ua:   # the -beta impact comes first: carry on from it
            _, thd, _, mom_b = flight(par, tau, w, mom, ua)
            tau, phi0 = tau + ua, -float(mod.beta)
            w, mom = float(impact(par, tau, thd)), float(mom_b)
    else:
        raise DomainError("initial.orbit", orbit, 'must be "P(m,1,0)" or "P(1,1,1)"')
    u = float(np.ceil(tau) - tau)
    phi, psi, _ = phi_psi(par, phi0, tau, w, mom, u)
    _, thd, _, mom_u = flight(par, tau, w, mom, u)
    return {"phi": float(phi), "psi": float(psi), "z": float(mom_u - mod.eta * thd)}
