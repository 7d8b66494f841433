from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.axis_with_values_scale import AxisWithValuesScale
from ..types import UNSET, Unset

T = TypeVar("T", bound="AxisWithValues")


@_attrs_define
class AxisWithValues:
    """Axis given by `values`. One swept field: explicit `values`, or `start`, `stop` (and `num` for a grid), in the
    field's own unit.

        Attributes:
            values (list[float]): Explicit values [unit of the field].
            start (None | Unset): Not allowed together with `values`: give exactly one of `num`, `start`, `stop`, `values`.
            stop (None | Unset): Not allowed together with `values`: give exactly one of `num`, `start`, `stop`, `values`.
            num (None | Unset): Not allowed together with `values`: give exactly one of `num`, `start`, `stop`, `values`.
            scale (AxisWithValuesScale | Unset): Spacing of grid points or of samples: linear, or log (uniform in log10;
                start, stop > 0). Default: "linear".
    """

    values: list[float]
    start: None | Unset = UNSET
    stop: None | Unset = UNSET
    num: None | Unset = UNSET
    scale: AxisWithValuesScale | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        values = self.values

        start = self.start

        stop = self.stop

        num = self.num

        scale: str | Unset = UNSET
        if not isinstance(self.scale, Unset):
            scale = self.scale.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "values": values,
            }
        )
        if start is not UNSET:
            field_dict["start"] = start
        if stop is not UNSET:
            field_dict["stop"] = stop
        if num is not UNSET:
            field_dict["num"] = num
        if scale is not UNSET:
            field_dict["scale"] = scale

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        values = cast(list[float], d.pop("values"))

        start = d.pop("start", UNSET)

        stop = d.pop("stop", UNSET)

        num = d.pop("num", UNSET)

        _scale = d.pop("scale", UNSET)
        scale: AxisWithValuesScale | Unset
        if isinstance(_scale, Unset):
            scale = UNSET
        else:
            scale = AxisWithValuesScale(_scale)

        axis_with_values = cls(
            values=values,
            start=start,
            stop=stop,
            num=num,
            scale=scale,
        )

        return axis_with_values
