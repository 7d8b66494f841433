from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="Multiplier")


@_attrs_define
class Multiplier:
    """One Floquet multiplier (complex eigenvalue of the linearised impact-to-impact map) [-].

    Attributes:
        real (float | None): Real part [-].
        imag (float | None): Imaginary part [-].
        abs_ (float | None): Modulus [-]: all inside 1 means stable.
    """

    real: float | None
    imag: float | None
    abs_: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        real: float | None
        real = self.real

        imag: float | None
        imag = self.imag

        abs_: float | None
        abs_ = self.abs_

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "real": real,
                "imag": imag,
                "abs": abs_,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_real(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        real = _parse_real(d.pop("real"))

        def _parse_imag(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        imag = _parse_imag(d.pop("imag"))

        def _parse_abs_(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        abs_ = _parse_abs_(d.pop("abs"))

        multiplier = cls(
            real=real,
            imag=imag,
            abs_=abs_,
        )

        multiplier.additional_properties = d
        return multiplier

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
