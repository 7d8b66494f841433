from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="Progress")


@_attrs_define
class Progress:
    """How far a job is.

    Attributes:
        done (int): Items (or basin rows) finished [-].
        total (int): Items (or basin rows) in the job [-].
        chunks_done (int): Chunks finished [-].
        chunks_total (int): Chunks in the job [-].
        fraction (float): done / total [-].
        eta_seconds (float | None): Estimated time to completion at the current rate [s]; null until a chunk has
            finished, 0 when finished.
    """

    done: int
    total: int
    chunks_done: int
    chunks_total: int
    fraction: float
    eta_seconds: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        done = self.done

        total = self.total

        chunks_done = self.chunks_done

        chunks_total = self.chunks_total

        fraction = self.fraction

        eta_seconds: float | None
        eta_seconds = self.eta_seconds

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "done": done,
                "total": total,
                "chunks_done": chunks_done,
                "chunks_total": chunks_total,
                "fraction": fraction,
                "eta_seconds": eta_seconds,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        done = d.pop("done")

        total = d.pop("total")

        chunks_done = d.pop("chunks_done")

        chunks_total = d.pop("chunks_total")

        fraction = d.pop("fraction")

        def _parse_eta_seconds(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        eta_seconds = _parse_eta_seconds(d.pop("eta_seconds"))

        progress = cls(
            done=done,
            total=total,
            chunks_done=chunks_done,
            chunks_total=chunks_total,
            fraction=fraction,
            eta_seconds=eta_seconds,
        )

        progress.additional_properties = d
        return progress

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
