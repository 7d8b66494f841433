from enum import Enum


class AxisWithStartStopScale(str, Enum):
    LINEAR = "linear"
    LOG = "log"

    def __str__(self) -> str:
        return str(self.value)
