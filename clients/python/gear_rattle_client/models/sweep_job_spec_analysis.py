from enum import Enum


class SweepJobSpecAnalysis(str, Enum):
    BOUNDARIES = "boundaries"
    CONTINUATION = "continuation"
    CURVES = "curves"
    ENVELOPE = "envelope"
    OPTIMISE = "optimise"
    PLC = "plc"
    RATTLE = "rattle"
    REPORT = "report"
    SIMULATE = "simulate"
    SIMULATE_RAMP = "simulate_ramp"

    def __str__(self) -> str:
        return str(self.value)
