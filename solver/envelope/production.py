"""The spread of production: the probability that a pump drawn from the factory's distributions is
silent at every speed of the range.

A pump is silent at speed N iff e < eccentricity_crit(N) (solver/plc.py: the margin
eccentricity_crit / e falls as e grows), so it is silent at every speed of the range iff
e < x = min_N eccentricity_crit(N), the exact worst point of :mod:`solver.envelope.core`. x does
not depend on e (the eccentricity enters the PLC state only through its amplitude), so:

- one distributed quantity, the eccentricity: P(silent) = F_e(x), the distribution's CDF at the
  worst point (closed form, derived; tests/test_envelope_production.py checks it against
  quasi-Monte Carlo and against scipy.stats);
- several (eccentricity with backlash, drags, inertias, stiffness, ...): x is a function of the
  other quantities, and P(silent) = E[F_e(x(other))] (the eccentricity integrated exactly,
  conditional Monte Carlo), estimated by scrambled Sobol' points (scipy.stats.qmc) with several
  independent scramblings: the estimate is their mean and its standard error their standard
  deviation over sqrt(scramblings). Without a distributed eccentricity (the design's own e),
  F_e is the step 1{e < x}.

Distributions (all [m] for the eccentricity; the quantity's own unit otherwise):
``rayleigh`` (scale s): F(x) = 1 - exp(-x^2 / (2 s^2)), the law of the length of a radial
mounting offset with independent normal components; ``normal`` (mean, sd) truncated at 0:
F(x) = (Phi((x - mean)/sd) - Phi(-mean/sd)) / (1 - Phi(-mean/sd)); ``uniform`` (lo, hi).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import log_ndtr, ndtri

from ..errors import DomainError
from ..boundaries.params import DESIGN_RANGE, UNITS
from ..model import DESIGN_FIELDS, Design
from .core import worst_point

KINDS = ("rayleigh", "normal", "uniform")


@dataclass(frozen=True)
class Distribution:
    """A distribution of one non-negative design quantity.

    Attributes
    ----------
    kind : "rayleigh" (``scale``), "normal" truncated at 0 (``mean``, ``sd``), "uniform" (``lo``, ``hi``)
    scale, mean, sd, lo, hi : parameters in the quantity's unit
    """

    kind: str
    scale: float | None = None
    mean: float | None = None
    sd: float | None = None
    lo: float | None = None
    hi: float | None = None

    def __post_init__(self):
        def need(name, ok, rule):
            v = getattr(self, name)
            if v is None or not np.isfinite(v) or not ok(v):
                raise DomainError(name, v, rule)
        if self.kind == "rayleigh":
            need("scale", lambda v: v > 0, "must be > 0 (rayleigh scale)")
        elif self.kind == "normal":
            need("mean", lambda v: True, "must be a finite number (normal mean)")
            need("sd", lambda v: v > 0, "must be > 0 (normal sd)")
        elif self.kind == "uniform":
            need("lo", lambda v: v >= 0, "must be >= 0 (uniform lo)")
            need("hi", lambda v: v > self.lo, "must be > lo (uniform hi)")
        else:
            raise DomainError("kind", self.kind, f"must be one of {', '.join(KINDS)}")

    def cdf(self, x):
        """P(X <= x), vectorised (derived closed forms, module docstring)."""
        x = np.asarray(x, float)
        if self.kind == "rayleigh":
            return -np.expm1(-0.5 * np.square(np.maximum(x, 0.0) / self.scale))
        if self.kind == "normal":
            # 1 - P(X > x) / P(X > 0) with both tails as log-CDFs: exact far into either tail
            tail = np.exp(log_ndtr((self.mean - x) / self.sd) - log_ndtr(self.mean / self.sd))
            return np.where(x <= 0, 0.0, np.clip(1.0 - tail, 0.0, 1.0))
        return np.clip((x - self.lo) / (self.hi - self.lo), 0.0, 1.0)

    def ppf(self, u):
        """Inverse CDF on (0, 1), vectorised (for the quasi-Monte Carlo transform)."""
        u = np.asarray(u, float)
        if self.kind == "rayleigh":
            return self.scale * np.sqrt(-2.0 * np.log1p(-u))
        if self.kind == "normal":
            # X > 0 has P(X > 0) = Phi(mean/sd); X = mean + sd Phi^-1(Phi(-mean/sd) + u Phi(mean/sd))
            p0 = np.exp(log_ndtr(-self.mean / self.sd))
            return np.maximum(self.mean + self.sd * ndtri(p0 + u * (1.0 - p0)), 0.0)
        return self.lo + u * (self.hi - self.lo)


def probability_silent_closed_form(worst_eccentricity_crit, eccentricity: Distribution):
    """P(e < min_N eccentricity_crit(N)) = F_e(worst) (module docstring), vectorised."""
    return eccentricity.cdf(worst_eccentricity_crit)


@dataclass(frozen=True)
class QMCEstimate:
    """A quasi-Monte Carlo estimate of probability_silent.

    Attributes
    ----------
    probability : mean over scramblings [-]
    standard_error : standard deviation of the scramblings' estimates / sqrt(scramblings) [-]
    samples : pumps evaluated in total (samples per scrambling x scramblings)
    per_scrambling : each scrambling's estimate
    worst_margins : worst-case margin of each sampled pump (x / e), shape (samples,), the
        distribution of margins over production (infinite for e = 0)
    """

    probability: float
    standard_error: float
    samples: int
    per_scrambling: np.ndarray
    worst_margins: np.ndarray


def probability_silent_qmc(design: Design, speed_lo: float, speed_hi: float, exponent: float,
                           distributions: dict[str, Distribution], samples: int = 1024,
                           scramblings: int = 8, seed: int = 0, conditional: bool = True) -> QMCEstimate:
    """probability_silent with several distributed design quantities by scrambled Sobol' points.

    ``distributions`` maps design keys (``eccentricity``, ``backlash``, ``damping_x``, ...) to
    their :class:`Distribution`; the others keep the design's values. ``samples`` per scrambling
    must be a power of 2 (Sobol' balance). With ``conditional`` and a distributed eccentricity the
    eccentricity is integrated exactly (E[F_e(x)]); otherwise each pump counts as 1{e < x}.
    Every pump's exact worst point comes from one vectorised :func:`worst_point` call.
    """
    for key in distributions:
        if key not in DESIGN_FIELDS or key == "speed_rpm":
            raise DomainError("distributions", key, "must name a design key other than speed_rpm")
    if samples < 2 or samples & (samples - 1):
        raise DomainError("samples", samples, "must be a power of 2, >= 2")
    if scramblings < 2:
        raise DomainError("scramblings", scramblings, "must be >= 2 (for the standard error)")
    # imported here: scipy.stats costs seconds to import, and only QMC needs it
    from scipy.stats import qmc

    keys = list(distributions)
    ecc = distributions.get("eccentricity")
    rng = np.random.default_rng(seed)
    base = design.as_dict()
    estimates, margins = [], []
    for _ in range(scramblings):
        u = qmc.Sobol(len(keys), scramble=True, seed=rng).random(samples)
        values = {k: distributions[k].ppf(u[:, j]) for j, k in enumerate(keys)}
        for k, v in values.items():
            lo, hi = DESIGN_RANGE[k]
            bad = ~((v >= lo) & (v <= hi))
            if np.any(bad):
                raise DomainError(k, float(v[bad][0]), f"a sampled pump's {k} must lie in "
                                  f"[{lo:g}, {hi:g}] [{UNITS[k]}]: narrow its distribution")
        cols = {k: values.get(k, np.full(samples, float(base[k]))) for k in DESIGN_FIELDS}
        x = worst_point(Design(**cols), speed_lo, speed_hi, exponent).eccentricity_crit
        e = cols["eccentricity"]
        # x does not depend on e: with e distributed, E[1{e < x} | rest] = F_e(x) exactly
        hit = ecc.cdf(x) if (conditional and ecc is not None) else (e < x).astype(float)
        estimates.append(float(np.mean(hit)))
        with np.errstate(divide="ignore"):
            margins.append(np.where(e > 0, x / np.where(e > 0, e, 1.0), np.inf))
    est = np.array(estimates)
    return QMCEstimate(probability=float(est.mean()),
                       standard_error=float(est.std(ddof=1) / np.sqrt(scramblings)),
                       samples=samples * scramblings, per_scrambling=est,
                       worst_margins=np.concatenate(margins))
