from enum import Enum


class EnvelopeResponseProbabilityMethodType0(str, Enum):
    CLOSED_FORM = "closed_form"
    QMC = "qmc"

    def __str__(self) -> str:
        return str(self.value)
