from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="CoexistenceOut")


@_attrs_define
class CoexistenceOut:
    """One speed interval where the pump is silent and a stable admissible rattle orbit coexists.

    Attributes:
        speed_rpm (list[float]): The interval [lo, hi] [rpm]; interior ends are events located by root finding on their
            defining conditions.
        orbits (list[str]): The stable admissible orbits there, e.g. 'P(1,1,0) in'.
    """

    speed_rpm: list[float]
    orbits: list[str]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        speed_rpm = self.speed_rpm

        orbits = self.orbits

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "speed_rpm": speed_rpm,
                "orbits": orbits,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        speed_rpm = cast(list[float], d.pop("speed_rpm"))

        orbits = cast(list[str], d.pop("orbits"))

        coexistence_out = cls(
            speed_rpm=speed_rpm,
            orbits=orbits,
        )

        coexistence_out.additional_properties = d
        return coexistence_out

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
