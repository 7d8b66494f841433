from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="Fractions")


@_attrs_define
class Fractions:
    """Share of designs per verdict; null where the analysis gives no such verdict.

    Attributes:
        silent (float | None): Fraction with only the silent state (plc: with a silent state) [-].
        coexisting (float | None): Fraction where a silent state and a stable rattle orbit coexist (report only) [-].
        rattle (float | None): Fraction without a silent state [-].
    """

    silent: float | None
    coexisting: float | None
    rattle: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        silent: float | None
        silent = self.silent

        coexisting: float | None
        coexisting = self.coexisting

        rattle: float | None
        rattle = self.rattle

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "silent": silent,
                "coexisting": coexisting,
                "rattle": rattle,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_silent(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        silent = _parse_silent(d.pop("silent"))

        def _parse_coexisting(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        coexisting = _parse_coexisting(d.pop("coexisting"))

        def _parse_rattle(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        rattle = _parse_rattle(d.pop("rattle"))

        fractions = cls(
            silent=silent,
            coexisting=coexisting,
            rattle=rattle,
        )

        fractions.additional_properties = d
        return fractions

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
