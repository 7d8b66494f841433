from enum import Enum


class OptimiseMassRequestObjective(str, Enum):
    MAX_EPSILON_CRIT = "max_epsilon_crit"
    MAX_PROBABILITY_SILENT = "max_probability_silent"
    MAX_WORST_CASE_MARGIN = "max_worst_case_margin"
    MIN_MODIFICATION = "min_modification"

    def __str__(self) -> str:
        return str(self.value)
