from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.epsilon_stats import EpsilonStats
    from ..models.fractions import Fractions


T = TypeVar("T", bound="AxisBin")


@_attrs_define
class AxisBin:
    """Designs sharing one value of one axis (grid), or falling into one bin of it (random).

    Attributes:
        value (float): Axis value, or the bin centre [unit of the field].
        low (float): Lower edge of the bin (= value on a grid) [unit of the field].
        high (float): Upper edge of the bin (= value on a grid) [unit of the field].
        count (int): Designs at this value (or in this bin) [-].
        failed (int): Of which failed with an error [-].
        fractions (Fractions): Share of designs per verdict; null where the analysis gives no such verdict.
        epsilon_crit (EpsilonStats): epsilon_crit over a set of designs [rad].
    """

    value: float
    low: float
    high: float
    count: int
    failed: int
    fractions: Fractions
    epsilon_crit: EpsilonStats
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        value = self.value

        low = self.low

        high = self.high

        count = self.count

        failed = self.failed

        fractions = self.fractions.to_dict()

        epsilon_crit = self.epsilon_crit.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "value": value,
                "low": low,
                "high": high,
                "count": count,
                "failed": failed,
                "fractions": fractions,
                "epsilon_crit": epsilon_crit,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.epsilon_stats import EpsilonStats
        from ..models.fractions import Fractions

        d = dict(src_dict)
        value = d.pop("value")

        low = d.pop("low")

        high = d.pop("high")

        count = d.pop("count")

        failed = d.pop("failed")

        fractions = Fractions.from_dict(d.pop("fractions"))

        epsilon_crit = EpsilonStats.from_dict(d.pop("epsilon_crit"))

        axis_bin = cls(
            value=value,
            low=low,
            high=high,
            count=count,
            failed=failed,
            fractions=fractions,
            epsilon_crit=epsilon_crit,
        )

        axis_bin.additional_properties = d
        return axis_bin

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
