from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.batch_request_with_items_analysis import BatchRequestWithItemsAnalysis
from ..types import UNSET, Unset

T = TypeVar("T", bound="BatchRequestWithItems")


@_attrs_define
class BatchRequestWithItems:
    """BatchRequest given by `items`. Many analyses in one request: exactly one of `items` (each shaped like one analysis
    request),
    `columns` (models as arrays) or `design_columns` (designs as arrays; plc only).

        Attributes:
            items (list[Any]): Requests shaped like the single-analysis body (PlcRequest, RattleRequest or ReportRequest);
                at most GEAR_RATTLE_MAX_BATCH_ITEMS (default 10000), GEAR_RATTLE_MAX_BATCH_ORBIT_ITEMS (default 10000) for
                rattle and report.
            analysis (BatchRequestWithItemsAnalysis | Unset): Which analysis to run on every item. Default: "plc".
            columns (None | Unset): Not allowed together with `items`: give exactly one of `columns`, `design_columns`,
                `items`.
            design_columns (None | Unset): Not allowed together with `items`: give exactly one of `columns`,
                `design_columns`, `items`.
    """

    items: list[Any]
    analysis: BatchRequestWithItemsAnalysis | Unset = UNSET
    columns: None | Unset = UNSET
    design_columns: None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        items = self.items

        analysis: str | Unset = UNSET
        if not isinstance(self.analysis, Unset):
            analysis = self.analysis.value

        columns = self.columns

        design_columns = self.design_columns

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "items": items,
            }
        )
        if analysis is not UNSET:
            field_dict["analysis"] = analysis
        if columns is not UNSET:
            field_dict["columns"] = columns
        if design_columns is not UNSET:
            field_dict["design_columns"] = design_columns

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        items = cast(list[Any], d.pop("items"))

        _analysis = d.pop("analysis", UNSET)
        analysis: BatchRequestWithItemsAnalysis | Unset
        if isinstance(_analysis, Unset):
            analysis = UNSET
        else:
            analysis = BatchRequestWithItemsAnalysis(_analysis)

        columns = d.pop("columns", UNSET)

        design_columns = d.pop("design_columns", UNSET)

        batch_request_with_items = cls(
            items=items,
            analysis=analysis,
            columns=columns,
            design_columns=design_columns,
        )

        return batch_request_with_items
