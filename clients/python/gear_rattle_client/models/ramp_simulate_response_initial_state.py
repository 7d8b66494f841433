from enum import Enum


class RampSimulateResponseInitialState(str, Enum):
    RATTLING = "rattling"
    SILENT = "silent"

    def __str__(self) -> str:
        return str(self.value)
