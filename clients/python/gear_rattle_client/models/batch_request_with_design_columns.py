from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..models.batch_request_with_design_columns_analysis import BatchRequestWithDesignColumnsAnalysis
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.design_columns import DesignColumns


T = TypeVar("T", bound="BatchRequestWithDesignColumns")


@_attrs_define
class BatchRequestWithDesignColumns:
    """BatchRequest given by `design_columns`. Many analyses in one request: exactly one of `items` (each shaped like one
    analysis request),
    `columns` (models as arrays) or `design_columns` (designs as arrays; plc only).

        Attributes:
            design_columns (DesignColumns): Designs as columns: one equal-length array per key of DesignIn (same units and
                rules).
            analysis (BatchRequestWithDesignColumnsAnalysis | Unset): Which analysis to run on every item. Default: "plc".
            items (None | Unset): Not allowed together with `design_columns`: give exactly one of `columns`,
                `design_columns`, `items`.
            columns (None | Unset): Not allowed together with `design_columns`: give exactly one of `columns`,
                `design_columns`, `items`.
    """

    design_columns: DesignColumns
    analysis: BatchRequestWithDesignColumnsAnalysis | Unset = UNSET
    items: None | Unset = UNSET
    columns: None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        design_columns = self.design_columns.to_dict()

        analysis: str | Unset = UNSET
        if not isinstance(self.analysis, Unset):
            analysis = self.analysis.value

        items = self.items

        columns = self.columns

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "design_columns": design_columns,
            }
        )
        if analysis is not UNSET:
            field_dict["analysis"] = analysis
        if items is not UNSET:
            field_dict["items"] = items
        if columns is not UNSET:
            field_dict["columns"] = columns

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_columns import DesignColumns

        d = dict(src_dict)
        design_columns = DesignColumns.from_dict(d.pop("design_columns"))

        _analysis = d.pop("analysis", UNSET)
        analysis: BatchRequestWithDesignColumnsAnalysis | Unset
        if isinstance(_analysis, Unset):
            analysis = UNSET
        else:
            analysis = BatchRequestWithDesignColumnsAnalysis(_analysis)

        items = d.pop("items", UNSET)

        columns = d.pop("columns", UNSET)

        batch_request_with_design_columns = cls(
            design_columns=design_columns,
            analysis=analysis,
            items=items,
            columns=columns,
        )

        return batch_request_with_design_columns
