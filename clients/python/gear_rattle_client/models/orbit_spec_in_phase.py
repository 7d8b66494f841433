from enum import Enum


class OrbitSpecInPhase(str, Enum):
    IN = "in"
    OUT = "out"

    def __str__(self) -> str:
        return str(self.value)
