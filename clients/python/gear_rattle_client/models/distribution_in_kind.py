from enum import Enum


class DistributionInKind(str, Enum):
    NORMAL = "normal"
    RAYLEIGH = "rayleigh"
    UNIFORM = "uniform"

    def __str__(self) -> str:
        return str(self.value)
