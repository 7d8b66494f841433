from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.sweep_summary_status import SweepSummaryStatus

if TYPE_CHECKING:
    from ..models.axis_summary import AxisSummary
    from ..models.epsilon_stats import EpsilonStats
    from ..models.fractions import Fractions


T = TypeVar("T", bound="SweepSummary")


@_attrs_define
class SweepSummary:
    """Verdict fractions and epsilon_crit per axis value, and over the whole sweep.

    Attributes:
        id (str): Job id.
        status (SweepSummaryStatus): Job status; a summary of an unfinished job covers the finished part.
        analysis (str): Analysis run.
        count (int): Samples summarised [-].
        failed (int): Samples that failed [-].
        fractions (Fractions): Share of designs per verdict; null where the analysis gives no such verdict.
        epsilon_crit (EpsilonStats): epsilon_crit over a set of designs [rad].
        axes (list[AxisSummary]): Per axis.
    """

    id: str
    status: SweepSummaryStatus
    analysis: str
    count: int
    failed: int
    fractions: Fractions
    epsilon_crit: EpsilonStats
    axes: list[AxisSummary]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = self.id

        status = self.status.value

        analysis = self.analysis

        count = self.count

        failed = self.failed

        fractions = self.fractions.to_dict()

        epsilon_crit = self.epsilon_crit.to_dict()

        axes = []
        for axes_item_data in self.axes:
            axes_item = axes_item_data.to_dict()
            axes.append(axes_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "status": status,
                "analysis": analysis,
                "count": count,
                "failed": failed,
                "fractions": fractions,
                "epsilon_crit": epsilon_crit,
                "axes": axes,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.axis_summary import AxisSummary
        from ..models.epsilon_stats import EpsilonStats
        from ..models.fractions import Fractions

        d = dict(src_dict)
        id = d.pop("id")

        status = SweepSummaryStatus(d.pop("status"))

        analysis = d.pop("analysis")

        count = d.pop("count")

        failed = d.pop("failed")

        fractions = Fractions.from_dict(d.pop("fractions"))

        epsilon_crit = EpsilonStats.from_dict(d.pop("epsilon_crit"))

        axes = []
        _axes = d.pop("axes")
        for axes_item_data in _axes:
            axes_item = AxisSummary.from_dict(axes_item_data)

            axes.append(axes_item)

        sweep_summary = cls(
            id=id,
            status=status,
            analysis=analysis,
            count=count,
            failed=failed,
            fractions=fractions,
            epsilon_crit=epsilon_crit,
            axes=axes,
        )

        sweep_summary.additional_properties = d
        return sweep_summary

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
