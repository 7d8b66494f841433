from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="CurveOut")


@_attrs_define
class CurveOut:
    """The margin along speed (for plotting): equal-length arrays sorted by speed.

    Attributes:
        speed_rpm (list[float]): Speeds [rpm].
        eccentricity_crit (list[float]): Critical eccentricity at each speed [m].
        margin (list[float | None]): eccentricity_crit / eccentricity [-] (null: unbounded).
        silent (list[bool]): A silent state exists at that speed (margin > 1).
    """

    speed_rpm: list[float]
    eccentricity_crit: list[float]
    margin: list[float | None]
    silent: list[bool]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        speed_rpm = self.speed_rpm

        eccentricity_crit = self.eccentricity_crit

        margin = []
        for margin_item_data in self.margin:
            margin_item: float | None
            margin_item = margin_item_data
            margin.append(margin_item)

        silent = self.silent

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "speed_rpm": speed_rpm,
                "eccentricity_crit": eccentricity_crit,
                "margin": margin,
                "silent": silent,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        speed_rpm = cast(list[float], d.pop("speed_rpm"))

        eccentricity_crit = cast(list[float], d.pop("eccentricity_crit"))

        margin = []
        _margin = d.pop("margin")
        for margin_item_data in _margin:

            def _parse_margin_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            margin_item = _parse_margin_item(margin_item_data)

            margin.append(margin_item)

        silent = cast(list[bool], d.pop("silent"))

        curve_out = cls(
            speed_rpm=speed_rpm,
            eccentricity_crit=eccentricity_crit,
            margin=margin,
            silent=silent,
        )

        curve_out.additional_properties = d
        return curve_out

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
