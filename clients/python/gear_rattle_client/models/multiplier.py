from collections.abc import Mapping
from typing import Any, TypeVar, Optional, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast, Union






T = TypeVar("T", bound="Multiplier")



@_attrs_define
class Multiplier:
    """ One Floquet multiplier (complex eigenvalue of the linearised impact-to-impact map) [-].

        Attributes:
            real (Union[None, float]): Real part [-].
            imag (Union[None, float]): Imaginary part [-].
            abs_ (Union[None, float]): Modulus [-]: all inside 1 means stable.
     """

    real: Union[None, float]
    imag: Union[None, float]
    abs_: Union[None, float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        real: Union[None, float]
        real = self.real

        imag: Union[None, float]
        imag = self.imag

        abs_: Union[None, float]
        abs_ = self.abs_


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "real": real,
            "imag": imag,
            "abs": abs_,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_real(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        real = _parse_real(d.pop("real"))


        def _parse_imag(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        imag = _parse_imag(d.pop("imag"))


        def _parse_abs_(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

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
