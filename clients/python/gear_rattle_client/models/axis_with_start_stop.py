from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..models.axis_with_start_stop_scale import AxisWithStartStopScale
from ..types import UNSET, Unset

T = TypeVar("T", bound="AxisWithStartStop")


@_attrs_define
class AxisWithStartStop:
    """Axis given by `start` and `stop`. One swept field: explicit `values`, or `start`, `stop` (and `num` for a grid), in
    the
    field's own unit.

        Attributes:
            start (float): First value of the range [unit of the field].
            stop (float): Last value of the range (included in a grid) [unit of the field].
            values (None | Unset): Not allowed together with `start`: give exactly one of `num`, `start`, `stop`, `values`.
            num (int | Unset): Grid points on the range [-] (grid sampling).
            scale (AxisWithStartStopScale | Unset): Spacing of grid points or of samples: linear, or log (uniform in log10;
                start, stop > 0). Default: "linear".
    """

    start: float
    stop: float
    values: None | Unset = UNSET
    num: int | Unset = UNSET
    scale: AxisWithStartStopScale | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        start = self.start

        stop = self.stop

        values = self.values

        num = self.num

        scale: str | Unset = UNSET
        if not isinstance(self.scale, Unset):
            scale = self.scale.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "start": start,
                "stop": stop,
            }
        )
        if values is not UNSET:
            field_dict["values"] = values
        if num is not UNSET:
            field_dict["num"] = num
        if scale is not UNSET:
            field_dict["scale"] = scale

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        start = d.pop("start")

        stop = d.pop("stop")

        values = d.pop("values", UNSET)

        num = d.pop("num", UNSET)

        _scale = d.pop("scale", UNSET)
        scale: AxisWithStartStopScale | Unset
        if isinstance(_scale, Unset):
            scale = UNSET
        else:
            scale = AxisWithStartStopScale(_scale)

        axis_with_start_stop = cls(
            start=start,
            stop=stop,
            values=values,
            num=num,
            scale=scale,
        )

        return axis_with_start_stop
