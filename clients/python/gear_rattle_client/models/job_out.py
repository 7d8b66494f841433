from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.job_out_kind import JobOutKind
from ..models.job_out_status import JobOutStatus

if TYPE_CHECKING:
    from ..models.progress import Progress


T = TypeVar("T", bound="JobOut")


@_attrs_define
class JobOut:
    """One job: what it is, where it stands, when it ran.

    Attributes:
        id (str): Job id.
        kind (JobOutKind): Job kind.
        analysis (str): Analysis run (basins for a basins job).
        status (JobOutStatus): queued, running, done, failed or cancelled.
        progress (Progress): How far a job is.
        failed_items (int): Items whose result is an `error` [-].
        error (None | str): Why the job failed (status failed).
        created_at (float): Submission time [s since 1970-01-01 UTC].
        started_at (float | None): First start [s since 1970-01-01 UTC].
        finished_at (float | None): End time [s since 1970-01-01 UTC].
        expires_at (float | None): When the finished job and its results are purged [s since 1970-01-01 UTC].
        seed (int | None): Random seed used (random, lhs, sobol sweeps) [-].
        results_url (str): Where the results are.
    """

    id: str
    kind: JobOutKind
    analysis: str
    status: JobOutStatus
    progress: Progress
    failed_items: int
    error: None | str
    created_at: float
    started_at: float | None
    finished_at: float | None
    expires_at: float | None
    seed: int | None
    results_url: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = self.id

        kind = self.kind.value

        analysis = self.analysis

        status = self.status.value

        progress = self.progress.to_dict()

        failed_items = self.failed_items

        error: None | str
        error = self.error

        created_at = self.created_at

        started_at: float | None
        started_at = self.started_at

        finished_at: float | None
        finished_at = self.finished_at

        expires_at: float | None
        expires_at = self.expires_at

        seed: int | None
        seed = self.seed

        results_url = self.results_url

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "kind": kind,
                "analysis": analysis,
                "status": status,
                "progress": progress,
                "failed_items": failed_items,
                "error": error,
                "created_at": created_at,
                "started_at": started_at,
                "finished_at": finished_at,
                "expires_at": expires_at,
                "seed": seed,
                "results_url": results_url,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.progress import Progress

        d = dict(src_dict)
        id = d.pop("id")

        kind = JobOutKind(d.pop("kind"))

        analysis = d.pop("analysis")

        status = JobOutStatus(d.pop("status"))

        progress = Progress.from_dict(d.pop("progress"))

        failed_items = d.pop("failed_items")

        def _parse_error(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        error = _parse_error(d.pop("error"))

        created_at = d.pop("created_at")

        def _parse_started_at(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        started_at = _parse_started_at(d.pop("started_at"))

        def _parse_finished_at(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        finished_at = _parse_finished_at(d.pop("finished_at"))

        def _parse_expires_at(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        expires_at = _parse_expires_at(d.pop("expires_at"))

        def _parse_seed(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        seed = _parse_seed(d.pop("seed"))

        results_url = d.pop("results_url")

        job_out = cls(
            id=id,
            kind=kind,
            analysis=analysis,
            status=status,
            progress=progress,
            failed_items=failed_items,
            error=error,
            created_at=created_at,
            started_at=started_at,
            finished_at=finished_at,
            expires_at=expires_at,
            seed=seed,
            results_url=results_url,
        )

        job_out.additional_properties = d
        return job_out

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
