from enum import Enum


class BasinPlotRequestWithModelStiffness(str, Enum):
    FINITE = "finite"
    IMPACT = "impact"

    def __str__(self) -> str:
        return str(self.value)
