from enum import Enum


class MassConstraintsInRattleForm(str, Enum):
    EQ22_23 = "eq22_23"
    LEADING_ORDER = "leading_order"

    def __str__(self) -> str:
        return str(self.value)
