from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="RampDragLaw")


@_attrs_define
class RampDragLaw:
    """Drag law along the ramp: c_i(N) = c_i (N / speed_rpm)^exponent.

    Attributes:
        exponent (float | Unset): p in [-3, 3] [-]: 0 viscous drag, -1 constant drag torque, 1 drag torque growing with
            the square of speed. Default: 0.0.
    """

    exponent: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        exponent = self.exponent

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if exponent is not UNSET:
            field_dict["exponent"] = exponent

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        exponent = d.pop("exponent", UNSET)

        ramp_drag_law = cls(
            exponent=exponent,
        )

        return ramp_drag_law
