from collections.abc import Mapping
from typing import Any, TypeVar, Optional, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast, Union






T = TypeVar("T", bound="Fractions")



@_attrs_define
class Fractions:
    """ Share of designs per verdict; null where the analysis gives no such verdict.

        Attributes:
            silent (Union[None, float]): Fraction with only the silent state (plc: with a silent state) [-].
            coexisting (Union[None, float]): Fraction where a silent state and a stable rattle orbit coexist (report only)
                [-].
            rattle (Union[None, float]): Fraction without a silent state [-].
     """

    silent: Union[None, float]
    coexisting: Union[None, float]
    rattle: Union[None, float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        silent: Union[None, float]
        silent = self.silent

        coexisting: Union[None, float]
        coexisting = self.coexisting

        rattle: Union[None, float]
        rattle = self.rattle


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "silent": silent,
            "coexisting": coexisting,
            "rattle": rattle,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_silent(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        silent = _parse_silent(d.pop("silent"))


        def _parse_coexisting(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        coexisting = _parse_coexisting(d.pop("coexisting"))


        def _parse_rattle(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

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
