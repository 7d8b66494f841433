"""Silent operation: permanent linear contact (PLC), section 2 of the paper.

In contact (Phi > beta) the two-shaft system is linear with harmonic forcing, so its periodic
steady state is exact: Phi = beta + mean_gap + Re{U exp(2 pi i tau)}. PLC exists while the
harmonic amplitude |U| is below the mean gap, which gives the critical eccentricity
epsilon_crit (|U| is proportional to epsilon).

Exact steady state (derived here, any I_X, I_Y, c_X, c_Y; see ``model.py`` for the shaft
equations). Write theta_X = 2 pi tau + Re{X e^{i w tau}}, theta_Y = 2 pi tau + Re{Y e^{i w tau}},
w = 2 pi. The mean part gives kappa (Phi_mean - beta) = 2 pi delta_Y, i.e.::

    mean_gap = 2 pi delta (1 - zeta) / kappa                       (= 2 pi delta / kappa in (4), (6))

and the harmonic part, with a = -w^2 (1+eta) + i w delta_X, b = -w^2 (1-eta) + i w delta_Y,
gives U = epsilon a b / (a b + kappa (a + b)). Expanding the complex products by hand (so that
no nearly equal numbers are subtracted)::

    epsilon_crit = mean_gap * sqrt(w^2 A^2 + 4 delta^2 C^2) / (w sqrt(P Q))
    A = 2 kappa - w^2 (1 - eta^2) + delta^2 (1 - zeta^2)
    C = kappa - w^2 (1 - eta zeta)
    P = w^2 (1 + eta)^2 + delta_X^2,   Q = w^2 (1 - eta)^2 + delta_Y^2

(derived: see tests/test_plc.py::test_eps_crit_closed_form_matches_linear_solve). For
zeta = eta = 0 this is (7); for zeta = 0 it is (10) with its two misprints corrected
(``eq10_corrected``; see the README's science notes).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .model import Model, as_model

TWO_PI = 2.0 * np.pi
PI2 = np.pi**2


def _sq(x):
    """x * x. Not x**2: numpy's scalar power calls pow(), which differs from its array square by
    an ulp in ~1e-3 of cases, and one design must give the bits of its row in a batch
    (tests/test_plc.py::test_one_design_gives_the_bits_of_its_batch_row)."""
    return x * x


def mean_gap(model: Model):
    """Mean contact deflection Phi_mean - beta [rad] of the PLC steady state (derived, see module)."""
    m = as_model(model)
    return TWO_PI * m.delta * (1.0 - np.asarray(m.zeta)) / m.kappa


def amplitude_ratio(model: Model):
    """|U| / epsilon: harmonic amplitude of Phi per unit eccentricity [-] (derived, see module)."""
    m = as_model(model)
    w = TWO_PI
    eta, zeta, d = np.asarray(m.eta), np.asarray(m.zeta), np.asarray(m.delta)
    dx, dy = d * (1 + zeta), d * (1 - zeta)
    a_ = 2.0 * m.kappa - w**2 * ((1 - eta) * (1 + eta)) + _sq(d) * ((1 - zeta) * (1 + zeta))
    c_ = m.kappa - w**2 * (1 - eta * zeta)
    p_ = w**2 * _sq(1 + eta) + _sq(dx)
    q_ = w**2 * _sq(1 - eta) + _sq(dy)
    return w * np.sqrt(p_ * q_) / np.hypot(w * a_, 2.0 * d * c_)


def epsilon_crit(model: Model):
    """Critical eccentricity epsilon_crit [rad]: the largest epsilon with a PLC solution.

    Exact for the general two-shaft system (derived, see module docstring); vectorised.
    """
    return mean_gap(model) / amplitude_ratio(model)


def epsilon_crit_stiff_limit(model: Model):
    """kappa -> infinity limit of :func:`epsilon_crit` [rad] (derived from the exact form).

    ``4 pi delta_Y sqrt(w^2 + delta^2) / (w sqrt(P Q))``; to leading order in delta this is
    delta_Y / (pi (1 - eta^2)) = c_Y T_p (1/I_X + 1/I_Y) / (2 pi): the inertias enter only
    through 1/I_X + 1/I_Y.
    """
    m = as_model(model)
    w = TWO_PI
    eta, zeta, d = np.asarray(m.eta), np.asarray(m.zeta), np.asarray(m.delta)
    p_ = w**2 * _sq(1 + eta) + _sq(d * (1 + zeta))
    q_ = w**2 * _sq(1 - eta) + _sq(d * (1 - zeta))
    return 2.0 * w * d * (1 - zeta) * np.sqrt(w**2 + _sq(d)) / (w * np.sqrt(p_ * q_))


def epsilon_crit_linear_solve(model: Model) -> float:
    """epsilon_crit of one scalar model from a complex linear solve of the (6)-form system.

    The independent reference (and the benchmark's per-design baseline): the first-order system
    M u' = A u + b1 - Re{b2 e^{2 pi i tau}} of (9), in (Phi, Psi, Z) with the damping asymmetry
    zeta included, solved with ``numpy.linalg.solve`` for the mean and the harmonic parts.
    """
    m = as_model(model)
    d, k, beta, eta, zeta = (float(m.delta), float(m.kappa), float(m.beta), float(m.eta),
                             float(m.zeta))
    w = TWO_PI
    mm = np.array([[1.0, 0, 0], [0, 1.0, eta], [0, eta, 1.0]])
    aa = np.array([[0.0, 1.0, 0.0], [-2 * k, -d, -d * zeta], [0.0, -d * zeta, -d]])
    b1 = np.array([0.0, 4 * np.pi * d + 2 * k * beta, 4 * np.pi * d])
    u0 = np.linalg.solve(aa, -b1)
    unit = 1.0  # response per unit eccentricity: forcing e = Re{1 * e^{i w tau}}
    forcing = np.array([0.0, (-w**2 + 1j * w * d) * unit, (-w**2 * eta + 1j * w * d * zeta) * unit])
    wh = np.linalg.solve(1j * w * mm - aa, forcing)
    return (u0[0] - beta) / abs(wh[0])


# ---------------------------------------------------------------------------------------------
# The paper's printed forms, evaluated as printed, for comparison with the exact value.

def eps_crit_eq7(delta, kappa):
    """(7): 1-dof closed form (2 delta/kappa) sqrt(((kappa - 2pi^2)^2 + pi^2 delta^2)/(4 pi^2 + delta^2))."""
    delta, kappa = np.asarray(delta, float), np.asarray(kappa, float)
    return 2 * delta / kappa * np.sqrt((_sq(kappa - 2 * PI2) + PI2 * _sq(delta)) / (4 * PI2 + _sq(delta)))


def eps_crit_eq8(delta):
    """(8): stiff limit delta / pi (error O(delta^3) and O(1/kappa))."""
    return np.asarray(delta, float) / np.pi


def eps_crit_eq10_printed(delta, kappa, eta):
    """(10) exactly as printed in the paper. Inconsistent with (11) and with (6): do not use."""
    d, k, e = (np.asarray(x, float) for x in (delta, kappa, eta))
    f = 4 * PI2 + _sq(d)
    num = (_sq(k - 2 * PI2) + PI2 * _sq(d)) + 8 * np.pi**4 * _sq(e) / f * (2 * (k - 2 * PI2) + _sq(d) + 2 * np.pi * _sq(e))
    den = f + 8 * PI2 * _sq(e) / f * ((4 * PI2 - _sq(d)) - 2 * PI2 * _sq(e))
    with np.errstate(invalid="ignore"):  # as printed it can go negative: NaN says "no value"
        return 2 * d / k * np.sqrt(num / den)


def eps_crit_eq10_corrected(delta, kappa, eta):
    """(10) with its two misprints corrected: exact for the 2-dof model (6).

    Corrections (derived: expand the exact form of the module docstring at zeta = 0 and divide
    numerator and denominator by 4 pi^2 + delta^2): in the numerator 2 pi eta^2 -> 2 pi^2 eta^2,
    and in the denominator the sign before 8 pi^2 eta^2/(4 pi^2 + delta^2) is minus.
    """
    d, k, e = (np.asarray(x, float) for x in (delta, kappa, eta))
    f = 4 * PI2 + _sq(d)
    num = (_sq(k - 2 * PI2) + PI2 * _sq(d)) + 8 * np.pi**4 * _sq(e) / f * (2 * (k - 2 * PI2) + _sq(d) + 2 * PI2 * _sq(e))
    den = f - 8 * PI2 * _sq(e) / f * ((4 * PI2 - _sq(d)) - 2 * PI2 * _sq(e))
    return 2 * d / k * np.sqrt(num / den)


def eps_crit_eq11(delta, kappa, eta):
    """(11): eps1 (1 + eta^2), the small-eta expansion (exact coefficient: :func:`eta2_coefficient`)."""
    return eps_crit_eq7(delta, kappa) * (1 + _sq(np.asarray(eta, float)))


def eta2_coefficient(delta, kappa):
    """Exact eta^2 coefficient c2 in epsilon_crit = eps1 (1 + c2 eta^2 + O(eta^4)) for (6).

    Derived here by differentiating the exact form at eta = 0::

        c2 = 4 pi^4 (2 kappa - 4 pi^2 + delta^2) / ((4 pi^2 + delta^2) ((kappa - 2 pi^2)^2 + pi^2 delta^2))
             + (16 pi^4 - 4 pi^2 delta^2) / (4 pi^2 + delta^2)^2

    It tends to the paper's 1 as kappa -> infinity and delta -> 0 (c2 - 1 = O(1/kappa, delta^2)).
    """
    d, k = np.asarray(delta, float), np.asarray(kappa, float)
    f = 4 * PI2 + _sq(d)
    return (4 * np.pi**4 * (2 * k - 4 * PI2 + _sq(d)) / (f * (_sq(k - 2 * PI2) + PI2 * _sq(d)))
            + (16 * np.pi**4 - 4 * PI2 * _sq(d)) / _sq(f))


def model_mass_on_one_shaft(delta0, kappa0, mu, beta=1.0, epsilon=0.0) -> Model:
    """Symmetric pump (delta0, kappa0) with mass 2 mu Ibar0 added to shaft X (section 2, mu).

    I_X = I0 (1 + 2 mu), I_Y = I0, drag unchanged: Ibar = I0 (1 + mu), so delta and kappa scale
    by 1/(1 + mu) and eta = mu / (1 + mu). Negative mu removes mass.
    """
    mu = np.asarray(mu, float)
    return Model(delta0 / (1 + mu), kappa0 / (1 + mu), beta, epsilon, mu / (1 + mu))


def model_mass_on_both_shafts(delta0, kappa0, nu, beta=1.0, epsilon=0.0) -> Model:
    """Symmetric pump with mass nu I0 added to each shaft (section 2, nu): delta, kappa / (1 + nu)."""
    nu = np.asarray(nu, float)
    return Model(delta0 / (1 + nu), kappa0 / (1 + nu), beta, epsilon, 0.0 * nu)


def eps_crit_eq12(delta0, kappa0, mu):
    """(12): eps1 (1 - mu + 2 mu^2), mass on one shaft."""
    mu = np.asarray(mu, float)
    return eps_crit_eq7(delta0, kappa0) * (1 - mu + 2 * _sq(mu))


def eps_crit_eq13(delta0, kappa0, nu):
    """(13): eps1 (1 - nu + nu^2), mass on both shafts."""
    nu = np.asarray(nu, float)
    return eps_crit_eq7(delta0, kappa0) * (1 - nu + _sq(nu))


def closed_forms(model: Model) -> dict:
    """The paper's forms evaluated for this model, keyed by equation.

    ``eq12`` reads the model as the symmetric pump with the lighter shaft's inertia on both
    shafts plus mass on the heavier shaft: mu = |eta| / (1 - |eta|), eps1 at delta (1 + mu),
    kappa (1 + mu). (13) needs a mass change on both shafts, which one design does not define;
    it is available as :func:`eps_crit_eq13`.
    """
    m = as_model(model)
    d, k, e = np.asarray(m.delta), np.asarray(m.kappa), np.asarray(m.eta)
    mu = np.abs(e) / (1 - np.abs(e))
    return {
        "eq7": eps_crit_eq7(d, k),
        "eq8": eps_crit_eq8(d),
        "eq10_printed": eps_crit_eq10_printed(d, k, e),
        "eq10_corrected": eps_crit_eq10_corrected(d, k, e),
        "eq11": eps_crit_eq11(d, k, e),
        "eq12": eps_crit_eq12(d * (1 + mu), k * (1 + mu), mu),
        "stiff_limit": epsilon_crit_stiff_limit(m),
    }


@dataclass(frozen=True)
class PLCResult:
    """Silent-operation analysis of one model or an array of models.

    Attributes
    ----------
    epsilon_crit : critical eccentricity [rad] (exact)
    mean_gap : mean contact deflection Phi_mean - beta [rad]
    amplitude : harmonic amplitude of Phi at the given epsilon [rad]
    min_gap : smallest Phi - beta over a revolution, mean_gap - amplitude [rad] (< 0: no PLC)
    margin : epsilon_crit / epsilon [-]; +inf for epsilon = 0
    silent : bool, epsilon < epsilon_crit (a PLC solution exists)
    closed_forms : dict of the paper's forms, see :func:`closed_forms`
    reduction : "1dof", "2dof" or "general"
    """

    epsilon_crit: object
    mean_gap: object
    amplitude: object
    min_gap: object
    margin: object
    silent: object
    closed_forms: dict
    reduction: object


def analyse_plc(model) -> PLCResult:
    """Silent-operation (PLC) analysis: exact epsilon_crit, margin, verdict, closed forms."""
    m = as_model(model)
    gap = mean_gap(m)
    ratio = amplitude_ratio(m)
    ec = gap / ratio
    eps = np.asarray(m.epsilon)
    amp = eps * ratio
    with np.errstate(divide="ignore"):
        margin = np.where(eps > 0, ec / np.where(eps > 0, eps, 1.0), np.inf)
    scal = lambda x: float(x) if np.ndim(x) == 0 else x  # noqa: E731
    return PLCResult(
        epsilon_crit=scal(ec), mean_gap=scal(gap), amplitude=scal(amp), min_gap=scal(gap - amp),
        margin=scal(margin), silent=(bool(eps < ec) if np.ndim(eps < ec) == 0 else eps < ec),
        closed_forms={k: scal(v) for k, v in closed_forms(m).items()}, reduction=m.reduction,
    )
