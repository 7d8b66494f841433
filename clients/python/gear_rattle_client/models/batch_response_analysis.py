from enum import Enum


class BatchResponseAnalysis(str, Enum):
    PLC = "plc"
    RATTLE = "rattle"
    REPORT = "report"

    def __str__(self) -> str:
        return str(self.value)
