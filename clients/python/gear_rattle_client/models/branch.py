from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.branch_event import BranchEvent
    from ..models.branch_point import BranchPoint


T = TypeVar("T", bound="Branch")


@_attrs_define
class Branch:
    """One followed branch: its points in branch order, its events, and why it ends.

    Attributes:
        orbit (str): Orbit family followed [-].
        m (int): Period [rev].
        points (list[BranchPoint]): The branch, point by point in arclength order.
        events (list[BranchEvent]): Events on the branch, in branch order.
        reason (str): Why the branch ends at its last point: range, points, budget, grazing, singular, merged [-].
        start_reason (str): Why it ends at its first point (the same reasons; a doubled branch: period_doubling, where
            it is born) [-].
    """

    orbit: str
    m: int
    points: list[BranchPoint]
    events: list[BranchEvent]
    reason: str
    start_reason: str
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
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.branch_event import BranchEvent
        from ..models.branch_point import BranchPoint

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

        branch = cls(
            orbit=orbit,
            m=m,
            points=points,
            events=events,
            reason=reason,
            start_reason=start_reason,
        )

        branch.additional_properties = d
        return branch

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
