from enum import Enum


class EventOutKind(str, Enum):
    ADMISSIBILITY = "admissibility"
    EXISTENCE = "existence"
    FOLD = "fold"
    PERIOD_DOUBLING = "period_doubling"
    PLC = "plc"
    TORUS = "torus"

    def __str__(self) -> str:
        return str(self.value)
