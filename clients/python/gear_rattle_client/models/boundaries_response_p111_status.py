from enum import Enum


class BoundariesResponseP111Status(str, Enum):
    BUDGET = "budget"
    COMPLETE = "complete"
    SKIPPED = "skipped"

    def __str__(self) -> str:
        return str(self.value)
