from enum import Enum


class BranchEventKind(str, Enum):
    ADMISSIBILITY = "admissibility"
    EXISTENCE = "existence"
    FOLD = "fold"
    PERIOD_DOUBLING = "period_doubling"
    TORUS = "torus"

    def __str__(self) -> str:
        return str(self.value)
