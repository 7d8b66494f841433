from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..models.jump_in_becomes import JumpInBecomes
from ..models.jump_in_direction import JumpInDirection

T = TypeVar("T", bound="JumpIn")


@_attrs_define
class JumpIn:
    """A jump between silent and rattling seen on a speed ramp (e.g. from a run-up / run-down
    simulation), drawn on the margin curve.

        Attributes:
            speed_rpm (float): Speed of the jump [rpm], 1 to 1e6.
            direction (JumpInDirection): On the run-up or on the run-down.
            becomes (JumpInBecomes): The state after the jump.
    """

    speed_rpm: float
    direction: JumpInDirection
    becomes: JumpInBecomes

    def to_dict(self) -> dict[str, Any]:
        speed_rpm = self.speed_rpm

        direction = self.direction.value

        becomes = self.becomes.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "speed_rpm": speed_rpm,
                "direction": direction,
                "becomes": becomes,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        speed_rpm = d.pop("speed_rpm")

        direction = JumpInDirection(d.pop("direction"))

        becomes = JumpInBecomes(d.pop("becomes"))

        jump_in = cls(
            speed_rpm=speed_rpm,
            direction=direction,
            becomes=becomes,
        )

        return jump_in
