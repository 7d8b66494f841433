from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.basins_job_spec_with_design import BasinsJobSpecWithDesign
from ...models.basins_job_spec_with_model import BasinsJobSpecWithModel
from ...models.batch_job_spec import BatchJobSpec
from ...models.error_response import ErrorResponse
from ...models.job_out import JobOut
from ...models.sweep_job_spec import SweepJobSpec
from ...types import UNSET, Response, Unset


def _get_kwargs(
    *,
    body: BasinsJobSpecWithDesign | BasinsJobSpecWithModel | BatchJobSpec | SweepJobSpec,
    idempotency_key: None | str | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["idempotency-key"] = idempotency_key

    if not isinstance(x_api_key, Unset):
        headers["x-api-key"] = x_api_key

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/jobs",
    }

    if isinstance(body, BatchJobSpec):
        _kwargs["json"] = body.to_dict()
    elif isinstance(body, SweepJobSpec):
        _kwargs["json"] = body.to_dict()
    elif isinstance(body, BasinsJobSpecWithDesign):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorResponse | JobOut | None:
    if response.status_code == 200:
        response_200 = JobOut.from_dict(response.json())

        return response_200

    if response.status_code == 202:
        response_202 = JobOut.from_dict(response.json())

        return response_202

    if response.status_code == 401:
        response_401 = ErrorResponse.from_dict(response.json())

        return response_401

    if response.status_code == 409:
        response_409 = ErrorResponse.from_dict(response.json())

        return response_409

    if response.status_code == 413:
        response_413 = ErrorResponse.from_dict(response.json())

        return response_413

    if response.status_code == 422:
        response_422 = ErrorResponse.from_dict(response.json())

        return response_422

    if response.status_code == 429:
        response_429 = ErrorResponse.from_dict(response.json())

        return response_429

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[ErrorResponse | JobOut]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: BasinsJobSpecWithDesign | BasinsJobSpecWithModel | BatchJobSpec | SweepJobSpec,
    idempotency_key: None | str | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> Response[ErrorResponse | JobOut]:
    """Submit a batch, sweep or basins job

     Store the job and run it in the background; 202 with the job (`id`, `status` queued).
    Results of a batch are in item order, each shaped like the single-analysis response (an
    invalid item carries its own `error`); a sweep yields one result per sample. 413 beyond
    the items limit, 422 for a bad spec (naming field, value and rule), 409 for an
    Idempotency-Key reused with another spec, 413/429 beyond the per-key storage quota.

    Args:
        idempotency_key (None | str | Unset): Resubmitting with the same key returns the first job
            (200) instead of starting another; the job's id follows from the key, the API key and the
            spec (the same three give the same id).
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.
        body (BasinsJobSpecWithDesign | BasinsJobSpecWithModel | BatchJobSpec | SweepJobSpec):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | JobOut]
    """

    kwargs = _get_kwargs(
        body=body,
        idempotency_key=idempotency_key,
        x_api_key=x_api_key,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient | Client,
    body: BasinsJobSpecWithDesign | BasinsJobSpecWithModel | BatchJobSpec | SweepJobSpec,
    idempotency_key: None | str | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> ErrorResponse | JobOut | None:
    """Submit a batch, sweep or basins job

     Store the job and run it in the background; 202 with the job (`id`, `status` queued).
    Results of a batch are in item order, each shaped like the single-analysis response (an
    invalid item carries its own `error`); a sweep yields one result per sample. 413 beyond
    the items limit, 422 for a bad spec (naming field, value and rule), 409 for an
    Idempotency-Key reused with another spec, 413/429 beyond the per-key storage quota.

    Args:
        idempotency_key (None | str | Unset): Resubmitting with the same key returns the first job
            (200) instead of starting another; the job's id follows from the key, the API key and the
            spec (the same three give the same id).
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.
        body (BasinsJobSpecWithDesign | BasinsJobSpecWithModel | BatchJobSpec | SweepJobSpec):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | JobOut
    """

    return sync_detailed(
        client=client,
        body=body,
        idempotency_key=idempotency_key,
        x_api_key=x_api_key,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: BasinsJobSpecWithDesign | BasinsJobSpecWithModel | BatchJobSpec | SweepJobSpec,
    idempotency_key: None | str | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> Response[ErrorResponse | JobOut]:
    """Submit a batch, sweep or basins job

     Store the job and run it in the background; 202 with the job (`id`, `status` queued).
    Results of a batch are in item order, each shaped like the single-analysis response (an
    invalid item carries its own `error`); a sweep yields one result per sample. 413 beyond
    the items limit, 422 for a bad spec (naming field, value and rule), 409 for an
    Idempotency-Key reused with another spec, 413/429 beyond the per-key storage quota.

    Args:
        idempotency_key (None | str | Unset): Resubmitting with the same key returns the first job
            (200) instead of starting another; the job's id follows from the key, the API key and the
            spec (the same three give the same id).
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.
        body (BasinsJobSpecWithDesign | BasinsJobSpecWithModel | BatchJobSpec | SweepJobSpec):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | JobOut]
    """

    kwargs = _get_kwargs(
        body=body,
        idempotency_key=idempotency_key,
        x_api_key=x_api_key,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: BasinsJobSpecWithDesign | BasinsJobSpecWithModel | BatchJobSpec | SweepJobSpec,
    idempotency_key: None | str | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> ErrorResponse | JobOut | None:
    """Submit a batch, sweep or basins job

     Store the job and run it in the background; 202 with the job (`id`, `status` queued).
    Results of a batch are in item order, each shaped like the single-analysis response (an
    invalid item carries its own `error`); a sweep yields one result per sample. 413 beyond
    the items limit, 422 for a bad spec (naming field, value and rule), 409 for an
    Idempotency-Key reused with another spec, 413/429 beyond the per-key storage quota.

    Args:
        idempotency_key (None | str | Unset): Resubmitting with the same key returns the first job
            (200) instead of starting another; the job's id follows from the key, the API key and the
            spec (the same three give the same id).
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.
        body (BasinsJobSpecWithDesign | BasinsJobSpecWithModel | BatchJobSpec | SweepJobSpec):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | JobOut
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
            idempotency_key=idempotency_key,
            x_api_key=x_api_key,
        )
    ).parsed
