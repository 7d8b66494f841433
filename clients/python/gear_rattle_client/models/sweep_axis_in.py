from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="SweepAxisIn")


@_attrs_define
class SweepAxisIn:
    """How one quantity of a sweep is shown: its symbol or name, unit and scale.

    Attributes:
        name (str): Quantity shown (symbol or name).
        unit (str | Unset): Its unit, e.g. rad, kg m^2, - for none. Default: "-".
        log (bool | Unset): Logarithmic scale; values below 1e-150 (e.g. <= 0) are then left out. Default: false.
    """

    name: str
    unit: str | Unset = UNSET
    log: bool | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        unit = self.unit

        log = self.log

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
            }
        )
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
