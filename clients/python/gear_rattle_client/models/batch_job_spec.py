from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..models.batch_job_spec_analysis import BatchJobSpecAnalysis
from ..types import UNSET, Unset

T = TypeVar("T", bound="BatchJobSpec")


@_attrs_define
class BatchJobSpec:
    """Many items of one analysis, each shaped like that analysis' request body.

    Attributes:
        kind (Literal['batch']): Job kind.
        items (list[Any]): Request bodies of the analysis (plc: PlcRequest, rattle: RattleRequest, report:
            ReportRequest, optimise: OptimiseMassRequest, simulate: SimulateRequest, simulate_ramp: SimulateRequest,
            envelope: EnvelopeRequest, boundaries: BoundariesRequest, continuation: ContinuationRequest, curves:
            CurvesRequest); an invalid item gets its own `error` in the results. At most GEAR_RATTLE_JOBS_MAX_ITEMS (plc,
            envelope) or GEAR_RATTLE_JOBS_MAX_ORBIT_ITEMS (the others) [-].
        analysis (BatchJobSpecAnalysis | Unset): Analysis run on every item. Default: "plc".
        chunk_size (int | Unset): Items per chunk [-] (the unit of progress, persistence and cancellation); default
            100000 for plc, 4 for the slower analyses.
    """

    kind: Literal["batch"]
    items: list[Any]
    analysis: BatchJobSpecAnalysis | Unset = UNSET
    chunk_size: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        items = self.items

        analysis: str | Unset = UNSET
        if not isinstance(self.analysis, Unset):
            analysis = self.analysis.value

        chunk_size = self.chunk_size

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "items": items,
            }
        )
        if analysis is not UNSET:
            field_dict["analysis"] = analysis
        if chunk_size is not UNSET:
            field_dict["chunk_size"] = chunk_size

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = cast(Literal["batch"], d.pop("kind"))
        if kind != "batch":
            raise ValueError(f"kind must match const 'batch', got '{kind}'")

        items = cast(list[Any], d.pop("items"))

        _analysis = d.pop("analysis", UNSET)
        analysis: BatchJobSpecAnalysis | Unset
        if isinstance(_analysis, Unset):
            analysis = UNSET
        else:
            analysis = BatchJobSpecAnalysis(_analysis)

        chunk_size = d.pop("chunk_size", UNSET)

        batch_job_spec = cls(
            kind=kind,
            items=items,
            analysis=analysis,
            chunk_size=chunk_size,
        )

        return batch_job_spec
