from enum import Enum


class BoundariesResponseReduction(str, Enum):
    GENERAL = "general"
    VALUE_0 = "1dof"
    VALUE_1 = "2dof"

    def __str__(self) -> str:
        return str(self.value)
