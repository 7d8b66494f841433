from enum import Enum


class CurveKind(str, Enum):
    ADMISSIBILITY = "admissibility"
    EXISTENCE = "existence"
    PERIOD_DOUBLING = "period_doubling"
    PLC = "plc"
    TORUS = "torus"

    def __str__(self) -> str:
        return str(self.value)
