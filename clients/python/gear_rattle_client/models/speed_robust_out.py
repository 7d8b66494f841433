from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.speed_robust_out_drag_law import SpeedRobustOutDragLaw


T = TypeVar("T", bound="SpeedRobustOut")


@_attrs_define
class SpeedRobustOut:
    """The speed-robust answer: worst speeds and exact worst values before and after.

    Attributes:
        speed_rpm_range (list[float]): The speed range [rpm].
        drag_law (SpeedRobustOutDragLaw): The drag law used: {exponent} [-].
        worst_speed_rpm_before (float): Speed of the design's worst margin [rpm].
        worst_eccentricity_crit_before (float): The design's exact worst eccentricity_crit over the range [m].
        worst_margin_before (float | None): Its worst margin [-] (null: eccentricity 0).
        worst_speed_rpm_after (float | None): Speed of the optimum's worst margin, from its exact envelope [rpm].
        worst_eccentricity_crit_after (float | None): The optimum's exact worst eccentricity_crit [m].
        worst_margin_after (float | None): The optimum's exact worst margin [-].
        verified (bool): The optimum was verified by the exact envelope [-].
        speeds (list[float]): The final speed set of the exchange method [rpm].
        exchange_rounds (int): Exchange rounds of the start that gave the answer [-].
        probability_silent_before (float | None): P(silent at every speed) of the design, for eccentricity_distribution
            [-].
        probability_silent_after (float | None): The same for the optimum [-].
        min_probability_silent (float | None): The chance constraint asked [-].
    """

    speed_rpm_range: list[float]
    drag_law: SpeedRobustOutDragLaw
    worst_speed_rpm_before: float
    worst_eccentricity_crit_before: float
    worst_margin_before: float | None
    worst_speed_rpm_after: float | None
    worst_eccentricity_crit_after: float | None
    worst_margin_after: float | None
    verified: bool
    speeds: list[float]
    exchange_rounds: int
    probability_silent_before: float | None
    probability_silent_after: float | None
    min_probability_silent: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        speed_rpm_range = self.speed_rpm_range

        drag_law = self.drag_law.to_dict()

        worst_speed_rpm_before = self.worst_speed_rpm_before

        worst_eccentricity_crit_before = self.worst_eccentricity_crit_before

        worst_margin_before: float | None
        worst_margin_before = self.worst_margin_before

        worst_speed_rpm_after: float | None
        worst_speed_rpm_after = self.worst_speed_rpm_after

        worst_eccentricity_crit_after: float | None
        worst_eccentricity_crit_after = self.worst_eccentricity_crit_after

        worst_margin_after: float | None
        worst_margin_after = self.worst_margin_after

        verified = self.verified

        speeds = self.speeds

        exchange_rounds = self.exchange_rounds

        probability_silent_before: float | None
        probability_silent_before = self.probability_silent_before

        probability_silent_after: float | None
        probability_silent_after = self.probability_silent_after

        min_probability_silent: float | None
        min_probability_silent = self.min_probability_silent

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "speed_rpm_range": speed_rpm_range,
                "drag_law": drag_law,
                "worst_speed_rpm_before": worst_speed_rpm_before,
                "worst_eccentricity_crit_before": worst_eccentricity_crit_before,
                "worst_margin_before": worst_margin_before,
                "worst_speed_rpm_after": worst_speed_rpm_after,
                "worst_eccentricity_crit_after": worst_eccentricity_crit_after,
                "worst_margin_after": worst_margin_after,
                "verified": verified,
                "speeds": speeds,
                "exchange_rounds": exchange_rounds,
                "probability_silent_before": probability_silent_before,
                "probability_silent_after": probability_silent_after,
                "min_probability_silent": min_probability_silent,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.speed_robust_out_drag_law import SpeedRobustOutDragLaw

        d = dict(src_dict)
        speed_rpm_range = cast(list[float], d.pop("speed_rpm_range"))

        drag_law = SpeedRobustOutDragLaw.from_dict(d.pop("drag_law"))

        worst_speed_rpm_before = d.pop("worst_speed_rpm_before")

        worst_eccentricity_crit_before = d.pop("worst_eccentricity_crit_before")

        def _parse_worst_margin_before(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        worst_margin_before = _parse_worst_margin_before(d.pop("worst_margin_before"))

        def _parse_worst_speed_rpm_after(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        worst_speed_rpm_after = _parse_worst_speed_rpm_after(d.pop("worst_speed_rpm_after"))

        def _parse_worst_eccentricity_crit_after(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        worst_eccentricity_crit_after = _parse_worst_eccentricity_crit_after(d.pop("worst_eccentricity_crit_after"))

        def _parse_worst_margin_after(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        worst_margin_after = _parse_worst_margin_after(d.pop("worst_margin_after"))

        verified = d.pop("verified")

        speeds = cast(list[float], d.pop("speeds"))

        exchange_rounds = d.pop("exchange_rounds")

        def _parse_probability_silent_before(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        probability_silent_before = _parse_probability_silent_before(d.pop("probability_silent_before"))

        def _parse_probability_silent_after(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        probability_silent_after = _parse_probability_silent_after(d.pop("probability_silent_after"))

        def _parse_min_probability_silent(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        min_probability_silent = _parse_min_probability_silent(d.pop("min_probability_silent"))

        speed_robust_out = cls(
            speed_rpm_range=speed_rpm_range,
            drag_law=drag_law,
            worst_speed_rpm_before=worst_speed_rpm_before,
            worst_eccentricity_crit_before=worst_eccentricity_crit_before,
            worst_margin_before=worst_margin_before,
            worst_speed_rpm_after=worst_speed_rpm_after,
            worst_eccentricity_crit_after=worst_eccentricity_crit_after,
            worst_margin_after=worst_margin_after,
            verified=verified,
            speeds=speeds,
            exchange_rounds=exchange_rounds,
            probability_silent_before=probability_silent_before,
            probability_silent_after=probability_silent_after,
            min_probability_silent=min_probability_silent,
        )

        speed_robust_out.additional_properties = d
        return speed_robust_out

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
