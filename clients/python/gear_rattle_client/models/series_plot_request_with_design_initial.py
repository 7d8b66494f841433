from enum import Enum


class SeriesPlotRequestWithDesignInitial(str, Enum):
    ORBIT = "orbit"
    PLC = "plc"
    STATE = "state"

    def __str__(self) -> str:
        return str(self.value)
