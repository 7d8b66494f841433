from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="RampIn")


@_attrs_define
class RampIn:
    """A slow speed ramp in dimensional time (design requests only): from speed_rpm_start to
    speed_rpm_end in duration_s, held for hold_s, then (with back) back to speed_rpm_start.

        Attributes:
            speed_rpm_start (float): Speed at the start [rpm], 1 to 1e6.
            speed_rpm_end (float): Speed at the end of the first leg [rpm], 1 to 1e6, != start.
            duration_s (float): Duration of one leg [s], > 0.
            hold_s (float | Unset): Dwell at speed_rpm_end between the legs [s], >= 0. Default: 0.0.
            back (bool | Unset): Run the return leg too (run-up then run-down) [-]. Default: true.
    """

    speed_rpm_start: float
    speed_rpm_end: float
    duration_s: float
    hold_s: float | Unset = UNSET
    back: bool | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        speed_rpm_start = self.speed_rpm_start

        speed_rpm_end = self.speed_rpm_end

        duration_s = self.duration_s

        hold_s = self.hold_s

        back = self.back

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "speed_rpm_start": speed_rpm_start,
                "speed_rpm_end": speed_rpm_end,
                "duration_s": duration_s,
            }
        )
        if hold_s is not UNSET:
            field_dict["hold_s"] = hold_s
        if back is not UNSET:
            field_dict["back"] = back

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        speed_rpm_start = d.pop("speed_rpm_start")

        speed_rpm_end = d.pop("speed_rpm_end")

        duration_s = d.pop("duration_s")

        hold_s = d.pop("hold_s", UNSET)

        back = d.pop("back", UNSET)

        ramp_in = cls(
            speed_rpm_start=speed_rpm_start,
            speed_rpm_end=speed_rpm_end,
            duration_s=duration_s,
            hold_s=hold_s,
            back=back,
        )

        return ramp_in
