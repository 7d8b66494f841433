from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="WorstPointOut")


@_attrs_define
class WorstPointOut:
    """The global minimum of the margin over the speed range (exact, not a grid point).

    Attributes:
        speed_rpm (float): Speed of the smallest margin [rpm].
        eccentricity_crit (float): Critical eccentricity there [m]: the exact epsilon_crit of the model at that speed
            times the pitch radius.
        margin (float | None): eccentricity_crit / eccentricity [-]; null when unbounded (eccentricity 0).
        epsilon_crit (float): Critical eccentricity as an angle there [rad].
    """

    speed_rpm: float
    eccentricity_crit: float
    margin: float | None
    epsilon_crit: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        speed_rpm = self.speed_rpm

        eccentricity_crit = self.eccentricity_crit

        margin: float | None
        margin = self.margin

        epsilon_crit = self.epsilon_crit

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "speed_rpm": speed_rpm,
                "eccentricity_crit": eccentricity_crit,
                "margin": margin,
                "epsilon_crit": epsilon_crit,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        speed_rpm = d.pop("speed_rpm")

        eccentricity_crit = d.pop("eccentricity_crit")

        def _parse_margin(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        margin = _parse_margin(d.pop("margin"))

        epsilon_crit = d.pop("epsilon_crit")

        worst_point_out = cls(
            speed_rpm=speed_rpm,
            eccentricity_crit=eccentricity_crit,
            margin=margin,
            epsilon_crit=epsilon_crit,
        )

        worst_point_out.additional_properties = d
        return worst_point_out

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
