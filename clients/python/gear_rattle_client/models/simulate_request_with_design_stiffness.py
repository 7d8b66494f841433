from enum import Enum


class SimulateRequestWithDesignStiffness(str, Enum):
    FINITE = "finite"
    IMPACT = "impact"

    def __str__(self) -> str:
        return str(self.value)
