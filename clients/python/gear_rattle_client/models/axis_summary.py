from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.axis_bin import AxisBin


T = TypeVar("T", bound="AxisSummary")


@_attrs_define
class AxisSummary:
    """One axis of a sweep.

    Attributes:
        field (str): Swept field.
        bins (list[AxisBin]): Per axis value (grid) or per bin (random samples).
    """

    field: str
    bins: list[AxisBin]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        field = self.field

        bins = []
        for bins_item_data in self.bins:
            bins_item = bins_item_data.to_dict()
            bins.append(bins_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "field": field,
                "bins": bins,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.axis_bin import AxisBin

        d = dict(src_dict)
        field = d.pop("field")

        bins = []
        _bins = d.pop("bins")
        for bins_item_data in _bins:
            bins_item = AxisBin.from_dict(bins_item_data)

            bins.append(bins_item)

        axis_summary = cls(
            field=field,
            bins=bins,
        )

        axis_summary.additional_properties = d
        return axis_summary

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
