from collections.abc import Mapping
from typing import Any, TypeVar, Optional, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import Literal, Union, cast






T = TypeVar("T", bound="BatchRequestType1")



@_attrs_define
class BatchRequestType1:
    """ 
        Attributes:
            analysis (Union[Literal['plc'], Unset]):
     """

    analysis: Union[Literal['plc'], Unset] = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        analysis = self.analysis


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
        })
        if analysis is not UNSET:
            field_dict["analysis"] = analysis

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        analysis = cast(Union[Literal['plc'], Unset] , d.pop("analysis", UNSET))
        if analysis != 'plc'and not isinstance(analysis, Unset):
            raise ValueError(f"analysis must match const 'plc', got '{analysis}'")

        batch_request_type_1 = cls(
            analysis=analysis,
        )


        batch_request_type_1.additional_properties = d
        return batch_request_type_1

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
