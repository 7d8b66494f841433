from collections.abc import Mapping
from typing import Any, TypeVar, Optional, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import Union






T = TypeVar("T", bound="SweepAxisIn")



@_attrs_define
class SweepAxisIn:
    """ How one quantity of a sweep is shown: its symbol or name, unit and scale.

        Attributes:
            name (str): Quantity shown (symbol or name).
            unit (Union[Unset, str]): Its unit, e.g. rad, kg m^2, - for none. Default: '-'.
            log (Union[Unset, bool]): Logarithmic scale; values below 1e-150 (e.g. <= 0) are then left out. Default: False.
     """

    name: str
    unit: Union[Unset, str] = '-'
    log: Union[Unset, bool] = False





    def to_dict(self) -> dict[str, Any]:
        name = self.name

        unit = self.unit

        log = self.log


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "name": name,
        })
        if unit is not UNSET:
            field_dict["unit"] = unit
        if log is not UNSET:
            field_dict["log"] = log

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = d.pop("name")

        unit = d.pop("unit", UNSET)

        log = d.pop("log", UNSET)

        sweep_axis_in = cls(
            name=name,
            unit=unit,
            log=log,
        )

        return sweep_axis_in

