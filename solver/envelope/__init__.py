"""The operating envelope: the silent state over a speed range with a drag law, and over the
spread of production (module ``core``: the exact worst point and rattle speeds; ``production``:
the probability that a pump is silent at every speed)."""

from .core import (EXPONENT_RANGE, SPEED_RANGE, WorstPoint, check_exponent, check_speed_range,
                   design_at_speed, drag_scale, eccentricity_crit_at, level_crossings,
                   models_along_speed, rattle_intervals, worst_point)

__all__ = ["EXPONENT_RANGE", "SPEED_RANGE", "WorstPoint", "check_exponent", "check_speed_range",
           "design_at_speed", "drag_scale", "eccentricity_crit_at", "level_crossings",
           "models_along_speed", "rattle_intervals", "worst_point"]
