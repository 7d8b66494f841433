"""One design's operating envelope: the worst point, the curve, the rattle speeds and the
probability of silence, assembled from :mod:`.core` and :mod:`.production`."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import DomainError
from ..model import Design
from .core import (check_exponent, check_speed_range, eccentricity_crit_at, intervals_from_crossings,
                   level_crossings, worst_point)
from .production import Distribution, probability_silent_closed_form, probability_silent_qmc

#: Most curve points a request may ask for.
MAX_POINTS = 10_000


@dataclass(frozen=True)
class Envelope:
    """The silent state of one design over a speed range.

    Attributes
    ----------
    speed_range : (lo, hi) [rpm]
    exponent : drag law exponent p [-]
    worst_speed_rpm, worst_eccentricity_crit : the exact global minimum [rpm], [m]
    worst_margin : worst_eccentricity_crit / e [-] (inf for e = 0)
    curve_speed_rpm, curve_eccentricity_crit, curve_margin, curve_silent : the curve on
        ``points`` equally spaced speeds plus the worst point and the rattle ends, sorted
    rattle_speeds : list of [lo, hi] [rpm] where margin < 1
    crossings : speeds [rpm] where margin = 1, sorted
    probability_silent : P(silent at every speed) or None without a distribution
    probability_standard_error : its standard error (0 for the closed form) or None
    probability_method : "closed_form", "qmc" or None
    probability_samples : pumps sampled (QMC) or 0
    production_margins : worst-case margins of sampled pumps (QMC; for the closed form a
        sample drawn by inverse CDF at stratified points), or None
    cells, stationary : size of the branch and bound's certificate
    """

    speed_range: tuple
    exponent: float
    worst_speed_rpm: float
    worst_eccentricity_crit: float
    worst_margin: float
    curve_speed_rpm: np.ndarray
    curve_eccentricity_crit: np.ndarray
    curve_margin: np.ndarray
    curve_silent: np.ndarray
    rattle_speeds: list
    crossings: np.ndarray
    probability_silent: float | None
    probability_standard_error: float | None
    probability_method: str | None
    probability_samples: int
    production_margins: np.ndarray | None
    cells: int
    stationary: int


def _margin(ec, e):
    with np.errstate(divide="ignore"):
        return np.where(e > 0, ec / (e if e > 0 else 1.0), np.inf)


def envelope(design: Design, speed_range, exponent: float = 0.0, points: int = 201,
             eccentricity_distribution: Distribution | None = None,
             distributions: dict[str, Distribution] | None = None, samples: int = 1024,
             scramblings: int = 8, seed: int = 0, production_sample: int = 0) -> Envelope:
    """The operating envelope of one design over ``speed_range`` = (lo, hi) [rpm].

    ``eccentricity_distribution`` alone gives the closed form; ``distributions`` (design key ->
    :class:`Distribution`, may include ``eccentricity``) gives the QMC estimate (the eccentricity
    integrated exactly when distributed). ``production_sample`` > 0 also returns that many
    production margins for the closed-form case (stratified inverse-CDF sample).
    """
    lo, hi = (float(x) for x in speed_range)
    check_speed_range(lo, hi)
    check_exponent(exponent)
    if not (0 <= int(points) <= MAX_POINTS):
        raise DomainError("points", points, f"must lie in [0, {MAX_POINTS}]")
    e = float(design.eccentricity)
    w = worst_point(design, lo, hi, exponent)
    ws, wec = float(w.speed_rpm[0]), float(w.eccentricity_crit[0])
    if e > 0:
        _, cross, direction = level_crossings(design, lo, hi, e, exponent,
                                              worst_eccentricity_crit=w.eccentricity_crit)
        e_lo = float(eccentricity_crit_at(design, lo, exponent))
        rattle = intervals_from_crossings(lo, hi, e_lo < e, cross, direction)
    else:
        cross, rattle = np.zeros(0), []
    grid = np.linspace(lo, hi, int(points)) if points >= 2 else np.array([lo, hi])[:int(points)]
    extra = [ws] + [float(x) for x in cross]
    speeds = np.unique(np.concatenate([grid, extra])) if points else np.zeros(0)
    ec = eccentricity_crit_at(design, speeds, exponent) if speeds.size else np.zeros(0)
    margin = _margin(ec, e)
    prob = se = method = None
    nsamp = 0
    margins = None
    if distributions:
        q = probability_silent_qmc(design, lo, hi, exponent, distributions, samples, scramblings, seed)
        prob, se, method, nsamp, margins = q.probability, q.standard_error, "qmc", q.samples, q.worst_margins
    elif eccentricity_distribution is not None:
        prob = float(probability_silent_closed_form(wec, eccentricity_distribution))
        se, method = 0.0, "closed_form"
        if production_sample:
            u = (np.arange(production_sample) + 0.5) / production_sample
            margins = _margin_array(wec, eccentricity_distribution.ppf(u))
    return Envelope(
        speed_range=(lo, hi), exponent=float(exponent), worst_speed_rpm=ws,
        worst_eccentricity_crit=wec, worst_margin=float(_margin(wec, e)),
        curve_speed_rpm=speeds, curve_eccentricity_crit=ec, curve_margin=margin,
        curve_silent=ec > e, rattle_speeds=rattle, crossings=np.asarray(cross),
        probability_silent=prob, probability_standard_error=se, probability_method=method,
        probability_samples=nsamp, production_margins=margins, cells=int(w.cells[0]),
        stationary=int(w.stationary[0]))


def _margin_array(x, e):
    e = np.asarray(e, float)
    with np.errstate(divide="ignore"):
        return np.where(e > 0, x / np.where(e > 0, e, 1.0), np.inf)
