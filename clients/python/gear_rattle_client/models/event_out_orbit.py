from enum import Enum


class EventOutOrbit(str, Enum):
    P111 = "P(1,1,1)"
    PLC = "PLC"
    PM10 = "P(m,1,0)"

    def __str__(self) -> str:
        return str(self.value)
