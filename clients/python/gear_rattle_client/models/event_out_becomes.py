from enum import Enum


class EventOutBecomes(str, Enum):
    ADMISSIBLE = "admissible"
    EXISTS = "exists"
    GONE = "gone"
    INADMISSIBLE = "inadmissible"
    RATTLE = "rattle"
    SILENT = "silent"
    STABLE = "stable"
    UNSTABLE = "unstable"

    def __str__(self) -> str:
        return str(self.value)
