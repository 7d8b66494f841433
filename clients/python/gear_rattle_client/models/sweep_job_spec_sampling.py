from enum import Enum


class SweepJobSpecSampling(str, Enum):
    GRID = "grid"
    LHS = "lhs"
    RANDOM = "random"
    SOBOL = "sobol"

    def __str__(self) -> str:
        return str(self.value)
