from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.jump_out_becomes import JumpOutBecomes
from ..models.jump_out_direction import JumpOutDirection
from ..models.jump_out_from_state import JumpOutFromState
from ..models.jump_out_to_state import JumpOutToState

T = TypeVar("T", bound="JumpOut")


@_attrs_define
class JumpOut:
    """One jump between silent and rattling motion along the ramp.

    Attributes:
        time_s (float): When [s] (first loss of contact, or last contact change before the silence).
        speed_rpm (float): Scheduled speed then [rpm].
        direction (JumpOutDirection): Speed rising, falling or held [-].
        from_state (JumpOutFromState): Motion before [-].
        to_state (JumpOutToState): Motion after [-].
        becomes (JumpOutBecomes): The state after, as POST /v1/plots/envelope takes its `jumps` (speed_rpm, direction,
            becomes) [-].
    """

    time_s: float
    speed_rpm: float
    direction: JumpOutDirection
    from_state: JumpOutFromState
    to_state: JumpOutToState
    becomes: JumpOutBecomes
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        time_s = self.time_s

        speed_rpm = self.speed_rpm

        direction = self.direction.value

        from_state = self.from_state.value

        to_state = self.to_state.value

        becomes = self.becomes.value

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "time_s": time_s,
                "speed_rpm": speed_rpm,
                "direction": direction,
                "from_state": from_state,
                "to_state": to_state,
                "becomes": becomes,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        time_s = d.pop("time_s")

        speed_rpm = d.pop("speed_rpm")

        direction = JumpOutDirection(d.pop("direction"))

        from_state = JumpOutFromState(d.pop("from_state"))

        to_state = JumpOutToState(d.pop("to_state"))

        becomes = JumpOutBecomes(d.pop("becomes"))

        jump_out = cls(
            time_s=time_s,
            speed_rpm=speed_rpm,
            direction=direction,
            from_state=from_state,
            to_state=to_state,
            becomes=becomes,
        )

        jump_out.additional_properties = d
        return jump_out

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
