from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.curves_response_reason import CurvesResponseReason

if TYPE_CHECKING:
    from ..models.curve import Curve


T = TypeVar("T", bound="CurvesResponse")


@_attrs_define
class CurvesResponse:
    """The boundaries over the rectangle, each a polyline on its own condition.

    Attributes:
        parameters (list[str]): The two parameters [-].
        ranges (list[list[float]]): Their ranges [the parameters' units].
        units (list[str]): Their units [-].
        curves (list[Curve]): Every boundary found in the rectangle.
        reason (CurvesResponseReason): `complete`: every sign change of every condition on the seed grid is explained by
            a curve [-].
    """

    parameters: list[str]
    ranges: list[list[float]]
    units: list[str]
    curves: list[Curve]
    reason: CurvesResponseReason
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        parameters = self.parameters

        ranges = []
        for ranges_item_data in self.ranges:
            ranges_item = ranges_item_data

            ranges.append(ranges_item)

        units = self.units

        curves = []
        for curves_item_data in self.curves:
            curves_item = curves_item_data.to_dict()
            curves.append(curves_item)

        reason = self.reason.value

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "parameters": parameters,
                "ranges": ranges,
                "units": units,
                "curves": curves,
                "reason": reason,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.curve import Curve

        d = dict(src_dict)
        parameters = cast(list[str], d.pop("parameters"))

        ranges = []
        _ranges = d.pop("ranges")
        for ranges_item_data in _ranges:
            ranges_item = cast(list[float], ranges_item_data)

            ranges.append(ranges_item)

        units = cast(list[str], d.pop("units"))

        curves = []
        _curves = d.pop("curves")
        for curves_item_data in _curves:
            curves_item = Curve.from_dict(curves_item_data)

            curves.append(curves_item)

        reason = CurvesResponseReason(d.pop("reason"))

        curves_response = cls(
            parameters=parameters,
            ranges=ranges,
            units=units,
            curves=curves,
            reason=reason,
        )

        curves_response.additional_properties = d
        return curves_response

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
