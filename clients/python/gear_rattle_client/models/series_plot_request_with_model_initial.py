from enum import Enum


class SeriesPlotRequestWithModelInitial(str, Enum):
    ORBIT = "orbit"
    PLC = "plc"
    STATE = "state"

    def __str__(self) -> str:
        return str(self.value)
