from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="EpsilonStats")


@_attrs_define
class EpsilonStats:
    """epsilon_crit over a set of designs [rad].

    Attributes:
        count (int): Designs with a finite epsilon_crit [-].
        min_ (float | None): Smallest epsilon_crit [rad].
        max_ (float | None): Largest epsilon_crit [rad].
        mean (float | None): Mean epsilon_crit [rad].
        median (float | None): Median epsilon_crit [rad].
    """

    count: int
    min_: float | None
    max_: float | None
    mean: float | None
    median: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        count = self.count

        min_: float | None
        min_ = self.min_

        max_: float | None
        max_ = self.max_

        mean: float | None
        mean = self.mean

        median: float | None
        median = self.median

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "count": count,
                "min": min_,
                "max": max_,
                "mean": mean,
                "median": median,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        count = d.pop("count")

        def _parse_min_(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        min_ = _parse_min_(d.pop("min"))

        def _parse_max_(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_ = _parse_max_(d.pop("max"))

        def _parse_mean(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        mean = _parse_mean(d.pop("mean"))

        def _parse_median(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        median = _parse_median(d.pop("median"))

        epsilon_stats = cls(
            count=count,
            min_=min_,
            max_=max_,
            mean=mean,
            median=median,
        )

        epsilon_stats.additional_properties = d
        return epsilon_stats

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
