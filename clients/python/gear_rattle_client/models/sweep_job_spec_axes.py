from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.axis_with_start_stop import AxisWithStartStop
    from ..models.axis_with_values import AxisWithValues


T = TypeVar("T", bound="SweepJobSpecAxes")


@_attrs_define
class SweepJobSpecAxes:
    """Swept fields: keys of the base `design` or `model`, and their values or ranges [unit of each field]."""

    additional_properties: dict[str, AxisWithStartStop | AxisWithValues] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.axis_with_values import AxisWithValues

        field_dict: dict[str, Any] = {}
        for prop_name, prop in self.additional_properties.items():
            if isinstance(prop, AxisWithValues):
                field_dict[prop_name] = prop.to_dict()
            else:
                field_dict[prop_name] = prop.to_dict()

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.axis_with_start_stop import AxisWithStartStop
        from ..models.axis_with_values import AxisWithValues

        d = dict(src_dict)
        sweep_job_spec_axes = cls()

        additional_properties = {}
        for prop_name, prop_dict in d.items():

            def _parse_additional_property(data: object) -> AxisWithStartStop | AxisWithValues:
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_axis_type_0 = AxisWithValues.from_dict(data)

                    return componentsschemas_axis_type_0
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_axis_type_1 = AxisWithStartStop.from_dict(data)

                return componentsschemas_axis_type_1

            additional_property = _parse_additional_property(prop_dict)

            additional_properties[prop_name] = additional_property

        sweep_job_spec_axes.additional_properties = additional_properties
        return sweep_job_spec_axes

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> AxisWithStartStop | AxisWithValues:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: AxisWithStartStop | AxisWithValues) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
