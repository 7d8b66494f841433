from enum import Enum


class BatchRequestWithDesignColumnsAnalysis(str, Enum):
    PLC = "plc"
    RATTLE = "rattle"
    REPORT = "report"

    def __str__(self) -> str:
        return str(self.value)
