from enum import Enum


class JumpOutBecomes(str, Enum):
    RATTLE = "rattle"
    SILENT = "silent"

    def __str__(self) -> str:
        return str(self.value)
