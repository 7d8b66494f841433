"""Errors raised by the solver.

One base class, :class:`SolverError`; the service maps :class:`DomainError` to HTTP 422 and
treats any other :class:`SolverError` as a reported failure, never as a silent result.
"""

from __future__ import annotations


class SolverError(Exception):
    """Base class of every error the solver raises on purpose."""


class DomainError(SolverError, ValueError):
    """A valid request outside the model's domain.

    Parameters
    ----------
    quantity : str
        Name of the offending quantity, in the designer's words (``"inertia_x"``, ``"eta"``).
    value : object
        The value received (for an array, the first offending element).
    rule : str
        The rule it broke, e.g. ``"must be > 0"``.
    """

    def __init__(self, quantity: str, value: object, rule: str):
        self.quantity = quantity
        self.value = value
        self.rule = rule
        super().__init__(f"{quantity} = {value!r}: {rule}")


class ConvergenceError(SolverError):
    """An iterative computation did not converge; its result is never returned."""
