from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.batch_response_analysis import BatchResponseAnalysis

if TYPE_CHECKING:
    from ..models.batch_response_columns_type_0 import BatchResponseColumnsType0
    from ..models.item_error import ItemError
    from ..models.plc_response import PlcResponse
    from ..models.rattle_response import RattleResponse
    from ..models.report_response import ReportResponse


T = TypeVar("T", bound="BatchResponse")


@_attrs_define
class BatchResponse:
    """Item results in request order (each shaped like the single-analysis response, or an
    ItemError), or, for a columnar request, one array per output field.

        Attributes:
            analysis (BatchResponseAnalysis): The analysis run.
            count (int): Number of items or rows [-].
            failed (int): Number of items that carry an `error` [-].
            results (list[ItemError | PlcResponse | RattleResponse | ReportResponse] | None): Per-item results in request
                order (the `items` form).
            columns (BatchResponseColumnsType0 | None): Columnar results (the columnar forms): one array per PlcResponse
                field (`closed_forms` and `model` as objects of arrays), non-finite as null.
    """

    analysis: BatchResponseAnalysis
    count: int
    failed: int
    results: list[ItemError | PlcResponse | RattleResponse | ReportResponse] | None
    columns: BatchResponseColumnsType0 | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.batch_response_columns_type_0 import BatchResponseColumnsType0
        from ..models.plc_response import PlcResponse
        from ..models.rattle_response import RattleResponse
        from ..models.report_response import ReportResponse

        analysis = self.analysis.value

        count = self.count

        failed = self.failed

        results: list[dict[str, Any]] | None
        if isinstance(self.results, list):
            results = []
            for results_type_0_item_data in self.results:
                results_type_0_item: dict[str, Any]
                if isinstance(results_type_0_item_data, PlcResponse):
                    results_type_0_item = results_type_0_item_data.to_dict()
                elif isinstance(results_type_0_item_data, ReportResponse):
                    results_type_0_item = results_type_0_item_data.to_dict()
                elif isinstance(results_type_0_item_data, RattleResponse):
                    results_type_0_item = results_type_0_item_data.to_dict()
                else:
                    results_type_0_item = results_type_0_item_data.to_dict()

                results.append(results_type_0_item)

        else:
            results = self.results

        columns: dict[str, Any] | None
        if isinstance(self.columns, BatchResponseColumnsType0):
            columns = self.columns.to_dict()
        else:
            columns = self.columns

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "analysis": analysis,
                "count": count,
                "failed": failed,
                "results": results,
                "columns": columns,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.batch_response_columns_type_0 import BatchResponseColumnsType0
        from ..models.item_error import ItemError
        from ..models.plc_response import PlcResponse
        from ..models.rattle_response import RattleResponse
        from ..models.report_response import ReportResponse

        d = dict(src_dict)
        analysis = BatchResponseAnalysis(d.pop("analysis"))

        count = d.pop("count")

        failed = d.pop("failed")

        def _parse_results(data: object) -> list[ItemError | PlcResponse | RattleResponse | ReportResponse] | None:
            if data is None:
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                results_type_0 = []
                _results_type_0 = data
                for results_type_0_item_data in _results_type_0:

                    def _parse_results_type_0_item(
                        data: object,
                    ) -> ItemError | PlcResponse | RattleResponse | ReportResponse:
                        try:
                            if not isinstance(data, dict):
                                raise TypeError()
                            results_type_0_item_type_0 = PlcResponse.from_dict(data)

                            return results_type_0_item_type_0
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        try:
                            if not isinstance(data, dict):
                                raise TypeError()
                            results_type_0_item_type_1 = ReportResponse.from_dict(data)

                            return results_type_0_item_type_1
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        try:
                            if not isinstance(data, dict):
                                raise TypeError()
                            results_type_0_item_type_2 = RattleResponse.from_dict(data)

                            return results_type_0_item_type_2
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        if not isinstance(data, dict):
                            raise TypeError()
                        results_type_0_item_type_3 = ItemError.from_dict(data)

                        return results_type_0_item_type_3

                    results_type_0_item = _parse_results_type_0_item(results_type_0_item_data)

                    results_type_0.append(results_type_0_item)

                return results_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[ItemError | PlcResponse | RattleResponse | ReportResponse] | None, data)

        results = _parse_results(d.pop("results"))

        def _parse_columns(data: object) -> BatchResponseColumnsType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                columns_type_0 = BatchResponseColumnsType0.from_dict(data)

                return columns_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BatchResponseColumnsType0 | None, data)

        columns = _parse_columns(d.pop("columns"))

        batch_response = cls(
            analysis=analysis,
            count=count,
            failed=failed,
            results=results,
            columns=columns,
        )

        batch_response.additional_properties = d
        return batch_response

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
