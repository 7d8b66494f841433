"""Defining conditions of every design-space boundary: one smooth scalar per event kind whose
zero *is* the event, evaluated on an array of models.

Signature (every function here): ``F(models, ...) -> ndarray`` where ``models`` is a
:class:`solver.model.Model` whose fields are scalars or broadcastable arrays (for example
``solver.boundaries.params.along(pump, name).models(values)``), and the result has the models'
broadcast shape ``S`` followed by the orbit axes. Sign convention: **F > 0 on the "good" side**
(silent, exists, clear of the face, the multiplier inside the unit circle for the classical
conditions below), F = 0 at the event, NaN where the orbit does not exist. Every F is smooth in
the model quantities where the event is transversal, so a parameter value where F changes sign
is located by Brent/Newton on F itself (:mod:`solver.boundaries.events`), and two-parameter
curves are zero sets of the same F.

Conditions
----------
``plc(models)`` -> S
    (epsilon_crit - epsilon) / (epsilon_crit + epsilon): zero where the PLC margin
    epsilon_crit / epsilon crosses 1 (solver/plc.py, exact epsilon_crit); > 0 silent.
``pm10_existence(models, m_max)`` -> S + (m_max,)
    (epsilon - |rhs_m|) / (epsilon + |rhs_m|), rhs_m = epsilon sin(2 pi sigma) of the generalised
    (18) (:func:`solver.orbits.pm10_rhs`): zero where the arcsin argument of (18) has modulus 1,
    the fold where the in- and out-of-phase P(m,1,0) meet; > 0 both exist. rhs_m does not depend
    on epsilon, so along epsilon the fold is explicit: epsilon = |rhs_m| (:func:`pm10_fold_epsilon`).
``pm10_conditions(models, m_max)`` -> :class:`PM10Conditions`, arrays S + (m_max, 2) (phase axis
    last: 0 in, 1 out), all from one compiled pass of the orbit solver:

    - ``minus_face = (min_phi + beta) / beta``: min_phi is the exact minimum of Phi over the open
      flight (0, m) (solver.orbits.flight_scan.pm10_table). Zero where the flight first touches
      -beta. The tangency condition Psi = 0 at the touching point holds automatically, because
      min_phi is the flight's exact minimum, located as a root of Psi. When two interior minima
      exchange the role of the lowest one, min_phi is still continuous (it is the minimum of a
      continuous function over the closed flight, whose ends sit at +beta above every interior
      minimum), only its derivative jumps there; a sign change of minus_face is therefore still
      bracketed and found by Brent (which needs continuity, not smoothness), and generically the
      touch does not happen exactly at an exchange.
    - ``plus_face = (beta - max_phi) / beta``: max_phi is the largest interior local maximum of
      Phi. Zero where an interior maximum reaches +beta (the orbit would return to +beta before
      sigma + m). Where Phi has no interior maximum the value is 2 (the largest it can take on an
      admissible flight): interior maxima are born in max/min pairs at an inflection that lies
      below +beta (the flight is below +beta in between), so the jump to 2 never makes a sign
      change.
    - ``period_doubling = prod_i (1 + l_i) = det(I + J)`` (> 0 while every real multiplier is
      above -1), ``fold = prod_i (1 - l_i) = det(I - J)`` (> 0 while every real multiplier is
      below 1), ``torus = prod_{i<j} (1 - l_i l_j)`` (> 0 while a complex pair is inside the unit
      circle): l_i are the multipliers, eigenvalues of the
      analytic Jacobian J of the m-revolution impact map (solver.orbits.map_jacobian). The
      products are symmetric polynomials of the multipliers, hence polynomials in the entries of
      J and smooth in the parameter; they are formed from the eigenvalues (not from the entries'
      determinant expansion, which cancels catastrophically when every multiplier is 1 - O(delta)).
    - ``a, b, c``: coefficients of the characteristic polynomial l^3 + a l^2 + b l + c of J.

``torus_from_coefficients(a, b, c)`` = 1 - b + a c - c^2 (derived; the torus condition of the
    brief): with e3 = l1 l2 l3 = -c the pair products are e3 / l_k, so
    prod_{i<j}(1 - l_i l_j) = prod_k (1 - e3/l_k) = prod_k (l_k - e3) / e3 = -p(e3) / e3
    = 1 - b + a c - c^2. It vanishes iff some l_i l_j = 1: a complex pair on the unit circle
    (a torus, Neimark-Sacker) *or* a real reciprocal pair l, 1/l (a neutral saddle, no
    bifurcation); events.py keeps a zero only when the pair is complex. Tested in
    tests/test_boundaries_conditions.py::test_torus_condition_equals_pair_product_and_coefficients.
``multiplier_conditions(mult)`` -> dict of the three products from multipliers (..., 3).

P(1,1,1) (section 3.2), in the unknowns (sigma_A, u_A = sigma_B - sigma_A):

``p111_residuals(models, sa, ua)`` -> S + (2,)
    the arrival residuals of (25), (26) with the periodic post-impact state solved exactly
    (solver.orbits._p111_cycle); an orbit is a zero of both.
``p111_fold(models, sa, ua)`` -> S
    det of the 2 x 2 Jacobian of the residuals in (sigma_A, u_A) (central differences). An
    existence fold of P(1,1,1) (orbits born in pairs) solves the 3 x 3 system
    (residual_1, residual_2, p111_fold) = 0 in (sigma_A, u_A, parameter): :func:`p111_fold_system`.
``p111_conditions(models, sa, ua)`` -> dict with ``minus_face`` (smallest of: the interior minima
    of Phi on both legs plus beta, over beta, and the approach speed to -beta, -Psi_pre(sigma_B),
    over the impact speed scale: either reaching zero is a touch of -beta), ``plus_face`` (the same
    for +beta: beta minus the interior maxima, and Psi_pre at sigma_A + 1), and the multiplier
    conditions of the one-revolution map J_B J_A.

Scaling: every face condition is divided by beta (or the impact speed) so that it is O(1); the
zero set is unchanged by positive factors.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model import MODEL_FIELDS, Model
from ..orbits import flight_scan
from ..orbits.flight import GRID_PER_REV, TWO_PI, _Par, flight_extremes, map_jacobian, phi_psi
from ..orbits.p111 import _p111_cycle
from ..orbits.pm10 import pm10_rhs
from ..plc import epsilon_crit

#: Value of ``plus_face`` where the flight has no interior maximum (module docstring).
NO_MAXIMUM = 2.0


def _fields(models: Model) -> dict:
    """The model's fields broadcast to one shape (arrays), without re-validating them."""
    arrs = np.broadcast_arrays(*(np.asarray(getattr(models, f), dtype=float) for f in MODEL_FIELDS))
    return dict(zip(MODEL_FIELDS, arrs))


def _flat(models: Model):
    """(shape, dict of owned 1-d float arrays)."""
    b = _fields(models)
    shape = np.shape(b["delta"])
    flat = {f: np.array(np.ravel(b[f]), dtype=float) for f in MODEL_FIELDS}
    return shape, flat


# ------------------------------------------------------------------------------------------
# Silent operation

def plc(models: Model):
    """(epsilon_crit - epsilon) / (epsilon_crit + epsilon): zero where margin = 1, > 0 silent."""
    ec = np.asarray(epsilon_crit(models), float)
    eps = np.asarray(models.epsilon, float)
    return (ec - eps) / (ec + eps)


# ------------------------------------------------------------------------------------------
# P(m,1,0)

def pm10_fold_epsilon(models: Model, m_max: int):
    """Existence fold of P(m,1,0) on the epsilon axis, explicit: epsilon = |rhs_m| (generalised
    (18)), shape S + (m_max,). Both phases exist for epsilon above it."""
    ms = np.arange(1, m_max + 1, dtype=float)
    b = _fields(models)
    sub = _unchecked({f: b[f][..., None] for f in MODEL_FIELDS})
    return np.abs(pm10_rhs(sub, ms))


def pm10_existence(models: Model, m_max: int):
    """(epsilon - |rhs_m|) / (epsilon + |rhs_m|), shape S + (m_max,): zero at the fold of (18)."""
    r = pm10_fold_epsilon(models, m_max)
    eps = _fields(models)["epsilon"][..., None]
    return (eps - r) / (eps + r)


def multiplier_conditions(mult):
    """Period doubling, fold and torus conditions from multipliers (..., 3) (module docstring)."""
    mult = np.asarray(mult, complex)
    l1, l2, l3 = mult[..., 0], mult[..., 1], mult[..., 2]
    pd = ((1 + l1) * (1 + l2) * (1 + l3)).real
    fold = ((1 - l1) * (1 - l2) * (1 - l3)).real
    tor = ((1 - l1 * l2) * (1 - l1 * l3) * (1 - l2 * l3)).real
    return {"period_doubling": pd, "fold": fold, "torus": tor}


def char_coefficients(mult):
    """(a, b, c) of l^3 + a l^2 + b l + c = prod (l - l_i), from multipliers (..., 3)."""
    mult = np.asarray(mult, complex)
    l1, l2, l3 = mult[..., 0], mult[..., 1], mult[..., 2]
    return (-(l1 + l2 + l3)).real, (l1 * l2 + l1 * l3 + l2 * l3).real, (-(l1 * l2 * l3)).real


def torus_from_coefficients(a, b, c):
    """1 - b + a c - c^2 = prod_{i<j} (1 - l_i l_j) (derived in the module docstring)."""
    return 1 - b + a * c - c * c


@dataclass(frozen=True)
class PM10Conditions:
    """Conditions of every P(m,1,0) orbit of an array of models (module docstring); arrays of
    shape S + (m_max, 2) except ``existence`` and ``fold_epsilon`` (S + (m_max,)).

    Attributes
    ----------
    existence, fold_epsilon : existence condition and the explicit fold on the epsilon axis [rad]
    exists : bool, |arcsin argument of (18)| <= 1
    sigma : impact phase [-] (NaN where not existing)
    min_phi, max_phi : exact flight extremes [rad] (max_phi -inf where no interior maximum)
    minus_face, plus_face : face conditions (> 0 clear of the face)
    admissible : exists and both face conditions > 0
    multipliers : complex (..., 3), largest modulus first (NaN where not existing)
    period_doubling, fold, torus : multiplier conditions
    a, b, c : characteristic-polynomial coefficients of J
    stable : every |multiplier| < 1 (whether or not admissible)
    """

    existence: np.ndarray
    fold_epsilon: np.ndarray
    exists: np.ndarray
    sigma: np.ndarray
    min_phi: np.ndarray
    max_phi: np.ndarray
    minus_face: np.ndarray
    plus_face: np.ndarray
    admissible: np.ndarray
    multipliers: np.ndarray
    period_doubling: np.ndarray
    fold: np.ndarray
    torus: np.ndarray
    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    stable: np.ndarray


def pm10_conditions(models: Model, m_max: int, multipliers: bool = True) -> PM10Conditions:
    """Every P(m,1,0) condition for an array of models, in one compiled pass plus one batched
    Jacobian (see the module docstring). ``multipliers=False`` skips the stability part (NaN)."""
    shape, f = _flat(models)
    return pm10_conditions_flat(f, m_max, multipliers, shape)


def pm10_conditions_flat(f: dict, m_max: int, multipliers: bool = True, shape=None,
                         orbit_mask=None) -> PM10Conditions:
    """:func:`pm10_conditions` on a dict of equal-length 1-d float arrays (the model keys), with
    no validation: the inner loop of the event search, where every model is already checked.
    ``orbit_mask`` (n, m_max, 2) bool limits the multipliers to those orbits (NaN elsewhere)."""
    n = f["delta"].size
    shape = (n,) if shape is None else shape
    arg, sigma, v, w_post, mom_post, min_phi, max_phi = flight_scan.pm10_table(
        f["delta"], f["beta"], f["epsilon"], f["eta"], f["zeta"], int(m_max), int(GRID_PER_REV))
    ms = np.arange(1, m_max + 1, dtype=float)
    eps = f["epsilon"][:, None]
    # arg = rhs / epsilon (pm10_table), so |rhs| = -arg epsilon to one rounding; epsilon = 0 rows
    # (arg = -inf) take rhs from pm10_rhs
    with np.errstate(invalid="ignore"):
        fold_eps = -arg * eps
    if np.any(f["epsilon"] == 0):
        z = np.nonzero(f["epsilon"] == 0)[0]
        sub = _unchecked({k: f[k][z][:, None] for k in MODEL_FIELDS})
        fold_eps[z] = np.abs(pm10_rhs(sub, ms[None, :]))
    existence = (eps - fold_eps) / (eps + fold_eps)
    exists = np.abs(arg) <= 1.0
    ex2 = np.broadcast_to(exists[..., None], (n, m_max, 2))
    beta = f["beta"][:, None, None]
    with np.errstate(invalid="ignore"):
        minus = np.where(ex2, (min_phi + beta) / beta, np.nan)
        plus = np.where(ex2, np.where(np.isfinite(max_phi), (beta - max_phi) / beta, NO_MAXIMUM),
                        np.nan)
    admissible = ex2 & (minus > 0) & (plus > 0)
    mult = np.full((n, m_max, 2, 3), np.nan + 0j)
    if multipliers and exists.any():
        if orbit_mask is None:
            ii, jj = np.nonzero(exists)
            ii2, jj2 = np.concatenate([ii, ii]), np.concatenate([jj, jj])
            kk = np.repeat([0, 1], ii.size)
        else:
            ii2, jj2, kk = np.nonzero(ex2 & orbit_mask)
        lx = f["delta"] * (1 + f["zeta"]) / (1 + f["eta"])
        ly = f["delta"] * (1 - f["zeta"]) / (1 - f["eta"])
        par = _Par(eta=f["eta"][ii2], zeta=f["zeta"][ii2], delta=f["delta"][ii2],
                   beta=f["beta"][ii2], eps=f["epsilon"][ii2], lam_x=lx[ii2], lam_y=ly[ii2],
                   w0x=(2 * TWO_PI / (1 + f["zeta"]))[ii2])
        jac = map_jacobian(par, sigma[ii2, jj2, kk], w_post[ii2, jj2], mom_post[ii2, jj2], ms[jj2])
        ev = np.linalg.eigvals(jac)
        mult[ii2, jj2, kk] = np.take_along_axis(ev, np.argsort(-np.abs(ev), axis=-1), axis=-1)
    conds = multiplier_conditions(mult)
    a, b, c = char_coefficients(mult)
    with np.errstate(invalid="ignore"):
        stable = np.all(np.abs(mult) < 1.0, axis=-1)
    rs = lambda x: x.reshape(tuple(shape) + x.shape[1:])  # noqa: E731
    return PM10Conditions(
        existence=rs(existence), fold_epsilon=rs(fold_eps), exists=rs(ex2), sigma=rs(sigma),
        min_phi=rs(min_phi), max_phi=rs(max_phi), minus_face=rs(minus), plus_face=rs(plus),
        admissible=rs(admissible), multipliers=rs(mult),
        period_doubling=rs(conds["period_doubling"]), fold=rs(conds["fold"]),
        torus=rs(conds["torus"]), a=rs(a), b=rs(b), c=rs(c), stable=rs(stable))


def _unchecked(fields: dict) -> Model:
    """A Model built from already validated arrays without re-validating them (inner loops)."""
    mod = object.__new__(Model)
    for k in MODEL_FIELDS:
        object.__setattr__(mod, k, fields[k])
    return mod


# ------------------------------------------------------------------------------------------
# P(1,1,1)

def _par_of(models: Model, shape) -> _Par:
    b = _unchecked({k: np.broadcast_to(np.asarray(getattr(models, k), float), shape)
                    for k in MODEL_FIELDS})
    return _Par.of(b)


def p111_residuals(models: Model, sa, ua):
    """Arrival residuals (25), (26) [rad] at impact times (sigma_A, sigma_A + u_A): shape S + (2,)."""
    sa, ua = np.asarray(sa, float), np.asarray(ua, float)
    shape = np.broadcast_shapes(np.shape(_fields(models)["delta"]), sa.shape, ua.shape)
    par = _par_of(models, shape)
    return _p111_cycle(par, np.broadcast_to(sa, shape), np.broadcast_to(ua, shape))[1]


#: Step of the central differences in (sigma_A, u_A) [rev]: truncation ~h^2 ~ 1e-12, rounding
#: ~1e-16 / h ~ 1e-10 relative to the O(4 pi) terms of the residuals.
FD_STEP = 1e-6


def p111_jacobian(models: Model, sa, ua, h=FD_STEP):
    """d(residual_1, residual_2)/d(sigma_A, u_A), shape S + (2, 2) (central differences)."""
    sa, ua = np.asarray(sa, float), np.asarray(ua, float)
    ds = (p111_residuals(models, sa + h, ua) - p111_residuals(models, sa - h, ua)) / (2 * h)
    du = (p111_residuals(models, sa, ua + h) - p111_residuals(models, sa, ua - h)) / (2 * h)
    return np.stack([ds, du], axis=-1)


def p111_fold(models: Model, sa, ua, h=FD_STEP):
    """det of the residuals' Jacobian in (sigma_A, u_A): zero at an existence fold of P(1,1,1)."""
    j = p111_jacobian(models, sa, ua, h)
    return j[..., 0, 0] * j[..., 1, 1] - j[..., 0, 1] * j[..., 1, 0]


def p111_fold_system(models: Model, sa, ua, h=FD_STEP):
    """(residual_1, residual_2, det) [rad, rad, rad^2/rev^2]: zero at a P(1,1,1) existence fold."""
    r = p111_residuals(models, sa, ua)
    return np.concatenate([r, p111_fold(models, sa, ua, h)[..., None]], axis=-1)


def p111_conditions(models: Model, sa, ua) -> dict:
    """Face and multiplier conditions of the P(1,1,1) orbits at (sigma_A, u_A) (module docstring).

    Flattened: the models and (sa, ua) broadcast to one shape S; every entry has shape S (faces)
    or S + (3,) (multipliers).
    """
    sa, ua = np.asarray(sa, float), np.asarray(ua, float)
    shape = np.broadcast_shapes(np.shape(_fields(models)["delta"]), sa.shape, ua.shape)
    n = int(np.prod(shape))
    par = _par_of(models, shape).map(lambda x: np.ravel(x))
    sa, ua = np.ravel(np.broadcast_to(sa, shape)), np.ravel(np.broadcast_to(ua, shape))
    (w_a, m_a, w_b, m_b), _ = _p111_cycle(par, sa, ua)
    sb = sa + ua
    _, psi_b_pre, _ = phi_psi(par, par.beta, sa, w_a, m_a, ua)
    _, psi_a_pre, _ = phi_psi(par, -par.beta, sb, w_b, m_b, 1.0 - ua)
    two = lambda x, y: np.concatenate([x, y])  # noqa: E731
    pp = par.map(lambda x: np.concatenate([x, x]))
    mn, mx, _, _ = flight_extremes(pp, two(par.beta, -par.beta), two(sa, sb), two(w_a, w_b),
                                   two(m_a, m_b), two(ua, 1.0 - ua))
    beta = par.beta
    vscale = TWO_PI * par.delta + np.abs(psi_a_pre) + np.abs(psi_b_pre)
    with np.errstate(invalid="ignore"):
        minus = np.minimum(np.minimum(mn[:n], mn[n:]) + beta, beta * (2.0)) / beta
        minus = np.minimum(minus, -psi_b_pre / vscale)
        mxx = np.maximum(mx[:n], mx[n:])
        plus = np.where(np.isfinite(mxx), (beta - mxx) / beta, NO_MAXIMUM)
        plus = np.minimum(plus, psi_a_pre / vscale)
    ja = map_jacobian(par, sa, w_a, m_a, ua)
    jb = map_jacobian(par, sb, w_b, m_b, 1.0 - ua)
    ev = np.linalg.eigvals(jb @ ja)
    ev = np.take_along_axis(ev, np.argsort(-np.abs(ev), axis=-1), axis=-1)
    out = {"minus_face": minus, "plus_face": plus, "multipliers": ev,
           "stable": np.all(np.abs(ev) < 1.0, axis=-1), "admissible": (minus > 0) & (plus > 0)}
    out.update(multiplier_conditions(ev))
    rs = lambda x: x.reshape(shape + x.shape[1:])  # noqa: E731
    return {k: rs(np.asarray(v)) for k, v in out.items()}
