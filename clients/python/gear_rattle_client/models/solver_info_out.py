from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.solver_info_out_status import SolverInfoOutStatus

T = TypeVar("T", bound="SolverInfoOut")


@_attrs_define
class SolverInfoOut:
    """How the answer was found (IPOPT via CasADi).

    Attributes:
        status (SolverInfoOutStatus): optimal only for a converged, feasible IPOPT solve; infeasible: no point meets the
            constraints; unbounded: feasible points exist but no optimum (a removal or addition limit is missing, see
            missing_limits).
        iterations (int): IPOPT iterations of the start that gave the answer [-].
        iterations_total (int): IPOPT iterations over all starts [-].
        time (float): Wall time of the optimisation [s].
        starts (int): IPOPT starts (one per basin found on a grid; the problem is non-convex) [-].
        return_status (str): IPOPT's own status string.
        message (str): Why, when not optimal.
        missing_limits (list[str]): For status unbounded: the constraint keys of which at least one must be given for an
            optimum to exist (e.g. max_removal_fraction_x); empty otherwise.
    """

    status: SolverInfoOutStatus
    iterations: int
    iterations_total: int
    time: float
    starts: int
    return_status: str
    message: str
    missing_limits: list[str]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        status = self.status.value

        iterations = self.iterations

        iterations_total = self.iterations_total

        time = self.time

        starts = self.starts

        return_status = self.return_status

        message = self.message

        missing_limits = self.missing_limits

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "status": status,
                "iterations": iterations,
                "iterations_total": iterations_total,
                "time": time,
                "starts": starts,
                "return_status": return_status,
                "message": message,
                "missing_limits": missing_limits,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        status = SolverInfoOutStatus(d.pop("status"))

        iterations = d.pop("iterations")

        iterations_total = d.pop("iterations_total")

        time = d.pop("time")

        starts = d.pop("starts")

        return_status = d.pop("return_status")

        message = d.pop("message")

        missing_limits = cast(list[str], d.pop("missing_limits"))

        solver_info_out = cls(
            status=status,
            iterations=iterations,
            iterations_total=iterations_total,
            time=time,
            starts=starts,
            return_status=return_status,
            message=message,
            missing_limits=missing_limits,
        )

        solver_info_out.additional_properties = d
        return solver_info_out

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
