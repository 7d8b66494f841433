from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.continuation_response_reduction import ContinuationResponseReduction

if TYPE_CHECKING:
    from ..models.branch import Branch
    from ..models.branch_event import BranchEvent
    from ..models.branch_point import BranchPoint
    from ..models.model_out import ModelOut


T = TypeVar("T", bound="ContinuationResponse")


@_attrs_define
class ContinuationResponse:
    """The branch asked for, and the doubled branches switched to at its period doublings.

    Attributes:
        orbit (str): Orbit family followed [-].
        m (int): Period [rev].
        points (list[BranchPoint]): The branch, point by point in arclength order.
        events (list[BranchEvent]): Events on the branch, in branch order.
        reason (str): Why the branch ends at its last point: range, points, budget, grazing, singular, merged [-].
        start_reason (str): Why it ends at its first point (the same reasons; a doubled branch: period_doubling, where
            it is born) [-].
        parameter (str): The parameter moved [-].
        unit (str): Its unit [-].
        range_ (list[float]): The range followed [the parameter's unit].
        branches (list[Branch]): Branches switched to at the period doublings: P(2m,2,0) (two +beta impacts every 2m
            rev) from P(m,1,0), P(2,2,2) from P(1,1,1).
        model (ModelOut): The non-dimensional model the analysis used (echoed in every response).
        reduction (ContinuationResponseReduction): Which reduction of the equations is exact.
    """

    orbit: str
    m: int
    points: list[BranchPoint]
    events: list[BranchEvent]
    reason: str
    start_reason: str
    parameter: str
    unit: str
    range_: list[float]
    branches: list[Branch]
    model: ModelOut
    reduction: ContinuationResponseReduction
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        orbit = self.orbit

        m = self.m

        points = []
        for points_item_data in self.points:
            points_item = points_item_data.to_dict()
            points.append(points_item)

        events = []
        for events_item_data in self.events:
            events_item = events_item_data.to_dict()
            events.append(events_item)

        reason = self.reason

        start_reason = self.start_reason

        parameter = self.parameter

        unit = self.unit

        range_ = self.range_

        branches = []
        for branches_item_data in self.branches:
            branches_item = branches_item_data.to_dict()
            branches.append(branches_item)

        model = self.model.to_dict()

        reduction = self.reduction.value

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "orbit": orbit,
                "m": m,
                "points": points,
                "events": events,
                "reason": reason,
                "start_reason": start_reason,
                "parameter": parameter,
                "unit": unit,
                "range": range_,
                "branches": branches,
                "model": model,
                "reduction": reduction,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.branch import Branch
        from ..models.branch_event import BranchEvent
        from ..models.branch_point import BranchPoint
        from ..models.model_out import ModelOut

        d = dict(src_dict)
        orbit = d.pop("orbit")

        m = d.pop("m")

        points = []
        _points = d.pop("points")
        for points_item_data in _points:
            points_item = BranchPoint.from_dict(points_item_data)

            points.append(points_item)

        events = []
        _events = d.pop("events")
        for events_item_data in _events:
            events_item = BranchEvent.from_dict(events_item_data)

            events.append(events_item)

        reason = d.pop("reason")

        start_reason = d.pop("start_reason")

        parameter = d.pop("parameter")

        unit = d.pop("unit")

        range_ = cast(list[float], d.pop("range"))

        branches = []
        _branches = d.pop("branches")
        for branches_item_data in _branches:
            branches_item = Branch.from_dict(branches_item_data)

            branches.append(branches_item)

        model = ModelOut.from_dict(d.pop("model"))

        reduction = ContinuationResponseReduction(d.pop("reduction"))

        continuation_response = cls(
            orbit=orbit,
            m=m,
            points=points,
            events=events,
            reason=reason,
            start_reason=start_reason,
            parameter=parameter,
            unit=unit,
            range_=range_,
            branches=branches,
            model=model,
            reduction=reduction,
        )

        continuation_response.additional_properties = d
        return continuation_response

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
