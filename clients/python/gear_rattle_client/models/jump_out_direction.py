from enum import Enum


class JumpOutDirection(str, Enum):
    DOWN = "down"
    HOLD = "hold"
    UP = "up"

    def __str__(self) -> str:
        return str(self.value)
