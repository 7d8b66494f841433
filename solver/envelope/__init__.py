"""The operating envelope: the silent state over a speed range with a drag law, and over the
spread of production (module ``core``: the exact worst point and rattle speeds; ``production``:
the probability that a pump is silent at every speed)."""

from .analysis import MAX_POINTS, Envelope, envelope
from .core import (EXPONENT_RANGE, SPEED_RANGE, WorstPoint, check_exponent, check_speed_range,
                   design_at_speed, drag_scale, eccentricity_crit_at, level_crossings,
                   models_along_speed, rattle_intervals, worst_point)
from .production import Distribution, probability_silent_closed_form, probability_silent_qmc

__all__ = ["MAX_POINTS", "Envelope", "envelope", "Distribution", "probability_silent_closed_form",
           "probability_silent_qmc", "EXPONENT_RANGE", "SPEED_RANGE", "WorstPoint", "check_exponent", "check_speed_range",
           "design_at_speed", "drag_scale", "eccentricity_crit_at", "level_crossings",
           "models_along_speed", "rattle_intervals", "worst_point"]
