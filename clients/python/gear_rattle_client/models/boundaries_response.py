from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.boundaries_response_p111_status import BoundariesResponseP111Status
from ..models.boundaries_response_parameter import BoundariesResponseParameter
from ..models.boundaries_response_reduction import BoundariesResponseReduction

if TYPE_CHECKING:
    from ..models.event_out import EventOut
    from ..models.model_out import ModelOut


T = TypeVar("T", bound="BoundariesResponse")


@_attrs_define
class BoundariesResponse:
    """Every event along the parameter in the range, sorted by value.

    Attributes:
        parameter (BoundariesResponseParameter): The parameter swept.
        range_ (list[float]): [lo, hi] swept, in the parameter's unit.
        unit (str): The parameter's unit.
        value (float): The pump's own value of the parameter [its unit].
        m_max (int): Largest period listed [revolutions].
        events (list[EventOut]): Every event in the range, sorted by value.
        p111_status (BoundariesResponseP111Status): complete: the P(1,1,1) events are listed; skipped: p111 was false;
            budget: the P(1,1,1) search did not fit the request's compute budget and is left out (every PLC and P(m,1,0)
            event is listed all the same).
        model (ModelOut): The non-dimensional model the analysis used (echoed in every response).
        reduction (BoundariesResponseReduction): Which reduction is exact: 1-dof (4), 2-dof (6) or general.
    """

    parameter: BoundariesResponseParameter
    range_: list[float]
    unit: str
    value: float
    m_max: int
    events: list[EventOut]
    p111_status: BoundariesResponseP111Status
    model: ModelOut
    reduction: BoundariesResponseReduction
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        parameter = self.parameter.value

        range_ = self.range_

        unit = self.unit

        value = self.value

        m_max = self.m_max

        events = []
        for events_item_data in self.events:
            events_item = events_item_data.to_dict()
            events.append(events_item)

        p111_status = self.p111_status.value

        model = self.model.to_dict()

        reduction = self.reduction.value

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "parameter": parameter,
                "range": range_,
                "unit": unit,
                "value": value,
                "m_max": m_max,
                "events": events,
                "p111_status": p111_status,
                "model": model,
                "reduction": reduction,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.event_out import EventOut
        from ..models.model_out import ModelOut

        d = dict(src_dict)
        parameter = BoundariesResponseParameter(d.pop("parameter"))

        range_ = cast(list[float], d.pop("range"))

        unit = d.pop("unit")

        value = d.pop("value")

        m_max = d.pop("m_max")

        events = []
        _events = d.pop("events")
        for events_item_data in _events:
            events_item = EventOut.from_dict(events_item_data)

            events.append(events_item)

        p111_status = BoundariesResponseP111Status(d.pop("p111_status"))

        model = ModelOut.from_dict(d.pop("model"))

        reduction = BoundariesResponseReduction(d.pop("reduction"))

        boundaries_response = cls(
            parameter=parameter,
            range_=range_,
            unit=unit,
            value=value,
            m_max=m_max,
            events=events,
            p111_status=p111_status,
            model=model,
            reduction=reduction,
        )

        boundaries_response.additional_properties = d
        return boundaries_response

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
