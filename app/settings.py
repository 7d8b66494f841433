"""Service settings from the environment (prefix ``GEAR_RATTLE_``), as a cached dependency.

Every setting has an embedded default, so ``gear-rattle serve`` needs no configuration.
Example: ``GEAR_RATTLE_PORT=9000 GEAR_RATTLE_MAX_BATCH_ITEMS=500 gear-rattle serve``.
"""

from __future__ import annotations

import json
from functools import lru_cache
from typing import Annotated

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

#: Hard upper bound on ``m_max`` written into the published schema; the setting can only lower it.
M_MAX_LIMIT = 20


class Settings(BaseSettings):
    """Runtime configuration of the gear-rattle service."""

    model_config = SettingsConfigDict(env_prefix="GEAR_RATTLE_", extra="ignore")

    host: str = Field("127.0.0.1", description="Interface `gear-rattle serve` binds to.")
    port: int = Field(8000, ge=1, le=65535, description="TCP port of `gear-rattle serve`.")
    max_body_bytes: int = Field(
        80 * 1024 * 1024, ge=1024,
        description="Largest accepted request body [bytes]; larger bodies get 413. The default "
                    "takes a 10^6-row design_columns Arrow stream (72 MB), the columnar row cap.")
    max_batch_items: int = Field(
        10_000, ge=1, description="Most items in one POST /v1/batch `items` list.")
    max_batch_orbit_items: int = Field(
        10_000, ge=1,
        description="Most items in one rattle or report batch (computed in one vectorised "
                    "solver call, about 1-2 ms per item on one core).")
    max_columnar_rows: int = Field(
        1_000_000, ge=1, description="Most rows in one columnar POST /v1/batch request.")
    max_m_max: int = Field(
        M_MAX_LIMIT, ge=1, le=M_MAX_LIMIT, description="Largest accepted `m_max` for rattle orbits.")
    # Limits that keep one request from holding the server (issue 15); see the README section
    # "Limits and guarantees".
    offload_body_bytes: int = Field(
        256 * 1024, ge=0,
        description="Bodies of at least this size [bytes] are parsed, validated, computed and "
                    "encoded in a separate worker process (the event loop does no O(body) "
                    "work); 0 keeps every request in the server process.")
    offload_workers: int = Field(
        2, ge=1, description="Processes serving large requests (at most this many run at once).")
    max_large_bodies: int = Field(
        4, ge=1,
        description="Large bodies (>= offload_body_bytes) read or processed at once; later ones "
                    "wait up to large_body_wait_seconds for a slot, then get 429.")
    large_body_wait_seconds: float = Field(
        10.0, gt=0, description="How long a large body waits for a slot [s] before its 429.")
    body_idle_timeout_seconds: float = Field(
        10.0, gt=0, description="Longest pause between two parts of a request body [s]; 408 beyond.")
    body_read_timeout_seconds: float = Field(
        60.0, gt=0, description="Longest time to receive a whole request body [s]; 408 beyond.")
    batch_budget_seconds: float = Field(
        30.0, gt=0,
        description="Wall-clock budget of one rattle or report POST /v1/batch [s], checked between "
                    "items: the items not started within it carry a `budget_exceeded` error.")
    cors_origins: Annotated[list[str], NoDecode] = Field(
        default_factory=list,
        description="Origins allowed by CORS: a JSON list or comma-separated.")

    # The jobs feature (app/jobs, app/routes/jobs.py).
    db_path: str = Field("gear_rattle.sqlite3", description="SQLite job store path.")
    dask_address: str | None = Field(
        None, description="Dask scheduler address; unset means the local executor.")
    api_keys: Annotated[list[str], NoDecode] = Field(
        default_factory=list, description="API keys accepted by the jobs endpoints: JSON list or comma-separated.")
    jobs_max_items: int = Field(
        1_000_000, ge=1, description="Most items (batch) or samples (sweep) in one PLC job; 413 beyond.")
    jobs_max_orbit_items: int = Field(
        10_000, ge=1, description="Most items or samples in one rattle, report, optimise or simulate job.")
    jobs_max_running: int = Field(
        2, ge=1, description="Jobs run at the same time; later ones wait as `queued`.")
    jobs_max_queued: int = Field(
        100, ge=1, description="Most unfinished (queued or running) jobs per API key; 429 beyond.")
    jobs_retention_days: float = Field(
        7.0, gt=0, description="Finished jobs and their results are purged this long after they end [days].")
    jobs_quota_bytes: int = Field(
        1024**3, ge=0,
        description="Most stored result bytes per API key [bytes] (finished and estimated "
                    "unfinished jobs); a submission beyond it is refused (413 or 429).")
    jobs_max_stored: int = Field(
        1000, ge=1, description="Most stored jobs (any status) per API key; 429 beyond.")
    jobs_chunk_budget_seconds: float = Field(
        60.0, gt=0,
        description="Base wall-clock budget of one job chunk [s]; each item adds its analysis' "
                    "own allowance. A chunk over budget is stopped and its items carry a "
                    "`budget_exceeded` error.")
    jobs_item_budget_factor: float = Field(
        1.0, gt=0,
        description="Scales each item's wall-clock allowance in a chunk budget [-] (allowances "
                    "per item: plc 1 ms, rattle and report 10 s, simulate 40 s, optimise 60 s, "
                    "a basin row 300 s).")
    jobs_workers: int = Field(
        0, ge=0, description="Processes of the local executor; 0 means one per CPU core.")

    @field_validator("cors_origins", "api_keys", mode="before")
    @classmethod
    def _comma_separated(cls, value):
        # Accept a JSON list or the shell-friendly "a,b".
        if isinstance(value, str):
            if value.strip().startswith("["):
                return json.loads(value)
            return [v.strip() for v in value.split(",") if v.strip()]
        return value


@lru_cache
def get_settings() -> Settings:
    """The process-wide settings (FastAPI dependency; override it in tests)."""
    return Settings()
