from enum import Enum


class EventOutFaceType0(str, Enum):
    MINUS = "minus"
    PLUS = "plus"

    def __str__(self) -> str:
        return str(self.value)
