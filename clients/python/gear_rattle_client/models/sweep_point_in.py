from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="SweepPointIn")


@_attrs_define
class SweepPointIn:
    """One sweep result: where (x, y) and the value z there.

    Attributes:
        x (float): x value [in x_axis.unit], |x| at most 1e150.
        y (float): y value [in y_axis.unit], |y| at most 1e150.
        z (float | None): The swept quantity [in z_axis.unit], |z| at most 1e150; null for a failed point.
    """

    x: float
    y: float
    z: float | None

    def to_dict(self) -> dict[str, Any]:
        x = self.x

        y = self.y

        z: float | None
        z = self.z

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "x": x,
                "y": y,
                "z": z,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        x = d.pop("x")

        y = d.pop("y")

        def _parse_z(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        z = _parse_z(d.pop("z"))

        sweep_point_in = cls(
            x=x,
            y=y,
            z=z,
        )

        return sweep_point_in
