from enum import Enum


class BatchJobSpecAnalysis(str, Enum):
    OPTIMISE = "optimise"
    PLC = "plc"
    RATTLE = "rattle"
    REPORT = "report"
    SIMULATE = "simulate"

    def __str__(self) -> str:
        return str(self.value)
