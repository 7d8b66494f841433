from enum import Enum


class JobOutKind(str, Enum):
    BASINS = "basins"
    BATCH = "batch"
    SWEEP = "sweep"

    def __str__(self) -> str:
        return str(self.value)
