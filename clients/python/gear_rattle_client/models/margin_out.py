from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.margin_out_direction import MarginOutDirection
from ..models.margin_out_parameter import MarginOutParameter

if TYPE_CHECKING:
    from ..models.event_out import EventOut


T = TypeVar("T", bound="MarginOut")


@_attrs_define
class MarginOut:
    """Distance from the pump as given to the nearest boundary along one parameter, one way.

    Attributes:
        parameter (MarginOutParameter): The parameter moved.
        direction (MarginOutDirection): Which way it moves.
        range_ (list[float]): [lo, hi] searched [parameter's unit]: a factor of 10 each way inside the accepted range
            (eta, zeta: 0.5 each way inside (-0.99, 0.99); eccentricity down to 0).
        value (float | None): Parameter value of the nearest boundary [its unit]; null when none lies in the searched
            range.
        factor (float | None): value / the pump's own value [-] (null for eta, zeta or a zero own value, or when no
            boundary).
        event (EventOut | None): The boundary itself; null when none in range.
        text (str): The margin in one sentence.
    """

    parameter: MarginOutParameter
    direction: MarginOutDirection
    range_: list[float]
    value: float | None
    factor: float | None
    event: EventOut | None
    text: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.event_out import EventOut

        parameter = self.parameter.value

        direction = self.direction.value

        range_ = self.range_

        value: float | None
        value = self.value

        factor: float | None
        factor = self.factor

        event: dict[str, Any] | None
        if isinstance(self.event, EventOut):
            event = self.event.to_dict()
        else:
            event = self.event

        text = self.text

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "parameter": parameter,
                "direction": direction,
                "range": range_,
                "value": value,
                "factor": factor,
                "event": event,
                "text": text,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.event_out import EventOut

        d = dict(src_dict)
        parameter = MarginOutParameter(d.pop("parameter"))

        direction = MarginOutDirection(d.pop("direction"))

        range_ = cast(list[float], d.pop("range"))

        def _parse_value(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        value = _parse_value(d.pop("value"))

        def _parse_factor(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        factor = _parse_factor(d.pop("factor"))

        def _parse_event(data: object) -> EventOut | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                event_type_0 = EventOut.from_dict(data)

                return event_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EventOut | None, data)

        event = _parse_event(d.pop("event"))

        text = d.pop("text")

        margin_out = cls(
            parameter=parameter,
            direction=direction,
            range_=range_,
            value=value,
            factor=factor,
            event=event,
            text=text,
        )

        margin_out.additional_properties = d
        return margin_out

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
