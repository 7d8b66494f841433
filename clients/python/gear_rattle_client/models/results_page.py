from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.results_page_status import ResultsPageStatus

if TYPE_CHECKING:
    from ..models.results_page_results_item import ResultsPageResultsItem


T = TypeVar("T", bound="ResultsPage")


@_attrs_define
class ResultsPage:
    """One page of a job's results, in item (or sample) order.

    Attributes:
        id (str): Job id.
        status (ResultsPageStatus): Job status when the page was read.
        offset (int): Index of the first item of the page [-].
        limit (int): Page size asked for [-].
        count (int): Items in this page [-].
        available (int): Items finished so far, contiguous from 0 [-].
        total (int): Items in the job [-].
        next_offset (int | None): Offset of the next page [-]; null when none is available yet.
        results (list[ResultsPageResultsItem]): batch: each item's single-analysis response (or its `error`); sweep:
            {index, inputs (swept values, [unit of each field]), result (the response restricted to `outputs`)}; basins: one
            row of initial Psi per result ({row, psi [rad/rev], phi [rad] per start, types per start: PLC, P(m,n+,n-) or
            unsettled (not identified within its revolutions), max_impact_velocity [rad/rev], chatter, counts, identified_at
            [rev] per start, null when unsettled}).
    """

    id: str
    status: ResultsPageStatus
    offset: int
    limit: int
    count: int
    available: int
    total: int
    next_offset: int | None
    results: list[ResultsPageResultsItem]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = self.id

        status = self.status.value

        offset = self.offset

        limit = self.limit

        count = self.count

        available = self.available

        total = self.total

        next_offset: int | None
        next_offset = self.next_offset

        results = []
        for results_item_data in self.results:
            results_item = results_item_data.to_dict()
            results.append(results_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "status": status,
                "offset": offset,
                "limit": limit,
                "count": count,
                "available": available,
                "total": total,
                "next_offset": next_offset,
                "results": results,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.results_page_results_item import ResultsPageResultsItem

        d = dict(src_dict)
        id = d.pop("id")

        status = ResultsPageStatus(d.pop("status"))

        offset = d.pop("offset")

        limit = d.pop("limit")

        count = d.pop("count")

        available = d.pop("available")

        total = d.pop("total")

        def _parse_next_offset(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        next_offset = _parse_next_offset(d.pop("next_offset"))

        results = []
        _results = d.pop("results")
        for results_item_data in _results:
            results_item = ResultsPageResultsItem.from_dict(results_item_data)

            results.append(results_item)

        results_page = cls(
            id=id,
            status=status,
            offset=offset,
            limit=limit,
            count=count,
            available=available,
            total=total,
            next_offset=next_offset,
            results=results,
        )

        results_page.additional_properties = d
        return results_page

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
