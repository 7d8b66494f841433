from enum import Enum


class CurvesResponseReason(str, Enum):
    BUDGET = "budget"
    COMPLETE = "complete"

    def __str__(self) -> str:
        return str(self.value)
