from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..models.batch_request_with_columns_analysis import BatchRequestWithColumnsAnalysis
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.model_columns import ModelColumns


T = TypeVar("T", bound="BatchRequestWithColumns")


@_attrs_define
class BatchRequestWithColumns:
    """BatchRequest given by `columns`. Many analyses in one request: exactly one of `items` (each shaped like one analysis
    request),
    `columns` (models as arrays) or `design_columns` (designs as arrays; plc only).

        Attributes:
            columns (ModelColumns): Models as columns: one equal-length array per key of ModelIn (eta, zeta default to 0).
            analysis (BatchRequestWithColumnsAnalysis | Unset): Which analysis to run on every item. Default: "plc".
            items (None | Unset): Not allowed together with `columns`: give exactly one of `columns`, `design_columns`,
                `items`.
            design_columns (None | Unset): Not allowed together with `columns`: give exactly one of `columns`,
                `design_columns`, `items`.
    """

    columns: ModelColumns
    analysis: BatchRequestWithColumnsAnalysis | Unset = UNSET
    items: None | Unset = UNSET
    design_columns: None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        columns = self.columns.to_dict()

        analysis: str | Unset = UNSET
        if not isinstance(self.analysis, Unset):
            analysis = self.analysis.value

        items = self.items

        design_columns = self.design_columns

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "columns": columns,
            }
        )
        if analysis is not UNSET:
            field_dict["analysis"] = analysis
        if items is not UNSET:
            field_dict["items"] = items
        if design_columns is not UNSET:
            field_dict["design_columns"] = design_columns

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_columns import ModelColumns

        d = dict(src_dict)
        columns = ModelColumns.from_dict(d.pop("columns"))

        _analysis = d.pop("analysis", UNSET)
        analysis: BatchRequestWithColumnsAnalysis | Unset
        if isinstance(_analysis, Unset):
            analysis = UNSET
        else:
            analysis = BatchRequestWithColumnsAnalysis(_analysis)

        items = d.pop("items", UNSET)

        design_columns = d.pop("design_columns", UNSET)

        batch_request_with_columns = cls(
            columns=columns,
            analysis=analysis,
            items=items,
            design_columns=design_columns,
        )

        return batch_request_with_columns
