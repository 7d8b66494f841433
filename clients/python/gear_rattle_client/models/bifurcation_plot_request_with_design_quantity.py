from enum import Enum


class BifurcationPlotRequestWithDesignQuantity(str, Enum):
    IMPACT_VELOCITY = "impact_velocity"
    MAX_PHI = "max_phi"
    MIN_PHI = "min_phi"
    SIGMA = "sigma"

    def __str__(self) -> str:
        return str(self.value)
