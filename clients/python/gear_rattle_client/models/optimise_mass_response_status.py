from enum import Enum


class OptimiseMassResponseStatus(str, Enum):
    FAILED = "failed"
    INFEASIBLE = "infeasible"
    NOT_CONVERGED = "not_converged"
    OPTIMAL = "optimal"
    UNBOUNDED = "unbounded"

    def __str__(self) -> str:
        return str(self.value)
