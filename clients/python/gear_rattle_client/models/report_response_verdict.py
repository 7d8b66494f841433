from enum import Enum


class ReportResponseVerdict(str, Enum):
    COEXISTING = "coexisting"
    RATTLE = "rattle"
    SILENT = "silent"

    def __str__(self) -> str:
        return str(self.value)
