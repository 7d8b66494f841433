from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ClosedForms")


@_attrs_define
class ClosedForms:
    """The paper's printed forms for epsilon_crit evaluated for this model [rad]; null where a form
    is not defined (e.g. a negative square root). Reported beside the exact value, never instead.

        Attributes:
            eq7 (float | None): (7): 1-dof closed form [rad].
            eq8 (float | None): (8): stiff limit delta / pi [rad].
            eq10_printed (float | None): (10) exactly as printed (misprinted; do not use) [rad].
            eq10_corrected (float | None): (10) with its misprints corrected: exact for (6) [rad].
            eq11 (float | None): (11): small-eta expansion eps1 (1 + eta^2) [rad].
            eq12 (float | None): (12): mass on one shaft, eps1 (1 - mu + 2 mu^2) [rad].
            stiff_limit (float | None): kappa -> infinity limit of the exact form [rad].
    """

    eq7: float | None
    eq8: float | None
    eq10_printed: float | None
    eq10_corrected: float | None
    eq11: float | None
    eq12: float | None
    stiff_limit: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        eq7: float | None
        eq7 = self.eq7

        eq8: float | None
        eq8 = self.eq8

        eq10_printed: float | None
        eq10_printed = self.eq10_printed

        eq10_corrected: float | None
        eq10_corrected = self.eq10_corrected

        eq11: float | None
        eq11 = self.eq11

        eq12: float | None
        eq12 = self.eq12

        stiff_limit: float | None
        stiff_limit = self.stiff_limit

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "eq7": eq7,
                "eq8": eq8,
                "eq10_printed": eq10_printed,
                "eq10_corrected": eq10_corrected,
                "eq11": eq11,
                "eq12": eq12,
                "stiff_limit": stiff_limit,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_eq7(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        eq7 = _parse_eq7(d.pop("eq7"))

        def _parse_eq8(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        eq8 = _parse_eq8(d.pop("eq8"))

        def _parse_eq10_printed(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        eq10_printed = _parse_eq10_printed(d.pop("eq10_printed"))

        def _parse_eq10_corrected(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        eq10_corrected = _parse_eq10_corrected(d.pop("eq10_corrected"))

        def _parse_eq11(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        eq11 = _parse_eq11(d.pop("eq11"))

        def _parse_eq12(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        eq12 = _parse_eq12(d.pop("eq12"))

        def _parse_stiff_limit(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        stiff_limit = _parse_stiff_limit(d.pop("stiff_limit"))

        closed_forms = cls(
            eq7=eq7,
            eq8=eq8,
            eq10_printed=eq10_printed,
            eq10_corrected=eq10_corrected,
            eq11=eq11,
            eq12=eq12,
            stiff_limit=stiff_limit,
        )

        closed_forms.additional_properties = d
        return closed_forms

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
