from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.ramp_leg_out_direction import RampLegOutDirection

T = TypeVar("T", bound="RampLegOut")


@_attrs_define
class RampLegOut:
    """The quasi-static prediction on one leg of the schedule.

    Attributes:
        direction (RampLegOutDirection): Run-up or run-down [-].
        speed_rpm (list[float]): Start and end speed of the leg [rpm].
        acceleration_rpm_per_s (float): dN/dt on the leg [rpm/s].
        margin_one_speeds (list[float]): Speeds where the envelope margin (constant speed) crosses 1 [rpm].
        ramp_margin_one_speeds (list[float]): Speeds where the ramp margin margin(N) (1 + I_Y dOmega/dt / (c_Y(N)
            Omega)) crosses 1 [rpm]: where the silent state is lost at this acceleration.
    """

    direction: RampLegOutDirection
    speed_rpm: list[float]
    acceleration_rpm_per_s: float
    margin_one_speeds: list[float]
    ramp_margin_one_speeds: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        direction = self.direction.value

        speed_rpm = self.speed_rpm

        acceleration_rpm_per_s = self.acceleration_rpm_per_s

        margin_one_speeds = self.margin_one_speeds

        ramp_margin_one_speeds = self.ramp_margin_one_speeds

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "direction": direction,
                "speed_rpm": speed_rpm,
                "acceleration_rpm_per_s": acceleration_rpm_per_s,
                "margin_one_speeds": margin_one_speeds,
                "ramp_margin_one_speeds": ramp_margin_one_speeds,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        direction = RampLegOutDirection(d.pop("direction"))

        speed_rpm = cast(list[float], d.pop("speed_rpm"))

        acceleration_rpm_per_s = d.pop("acceleration_rpm_per_s")

        margin_one_speeds = cast(list[float], d.pop("margin_one_speeds"))

        ramp_margin_one_speeds = cast(list[float], d.pop("ramp_margin_one_speeds"))

        ramp_leg_out = cls(
            direction=direction,
            speed_rpm=speed_rpm,
            acceleration_rpm_per_s=acceleration_rpm_per_s,
            margin_one_speeds=margin_one_speeds,
            ramp_margin_one_speeds=ramp_margin_one_speeds,
        )

        ramp_leg_out.additional_properties = d
        return ramp_leg_out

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
