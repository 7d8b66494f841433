from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.error_response import ErrorResponse
from ...models.job_list import JobList
from ...models.list_jobs_status_type_0 import ListJobsStatusType0
from ...types import UNSET, Response, Unset


def _get_kwargs(
    *,
    status: ListJobsStatusType0 | None | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
    x_api_key: None | str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(x_api_key, Unset):
        headers["x-api-key"] = x_api_key

    params: dict[str, Any] = {}

    json_status: None | str | Unset
    if isinstance(status, Unset):
        json_status = UNSET
    elif isinstance(status, ListJobsStatusType0):
        json_status = status.value
    else:
        json_status = status
    params["status"] = json_status

    params["limit"] = limit

    params["offset"] = offset

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/jobs",
        "params": params,
    }

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ErrorResponse | JobList | None:
    if response.status_code == 200:
        response_200 = JobList.from_dict(response.json())

        return response_200

    if response.status_code == 401:
        response_401 = ErrorResponse.from_dict(response.json())

        return response_401

    if response.status_code == 413:
        response_413 = ErrorResponse.from_dict(response.json())

        return response_413

    if response.status_code == 422:
        response_422 = ErrorResponse.from_dict(response.json())

        return response_422

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[ErrorResponse | JobList]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    status: ListJobsStatusType0 | None | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
    x_api_key: None | str | Unset = UNSET,
) -> Response[ErrorResponse | JobList]:
    """List jobs

     The caller's jobs, newest first.

    Args:
        status (ListJobsStatusType0 | None | Unset): Only jobs with this status.
        limit (int | Unset): Most jobs listed [-]. Default: 100.
        offset (int | Unset): Jobs skipped [-]. Default: 0.
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | JobList]
    """

    kwargs = _get_kwargs(
        status=status,
        limit=limit,
        offset=offset,
        x_api_key=x_api_key,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient | Client,
    status: ListJobsStatusType0 | None | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
    x_api_key: None | str | Unset = UNSET,
) -> ErrorResponse | JobList | None:
    """List jobs

     The caller's jobs, newest first.

    Args:
        status (ListJobsStatusType0 | None | Unset): Only jobs with this status.
        limit (int | Unset): Most jobs listed [-]. Default: 100.
        offset (int | Unset): Jobs skipped [-]. Default: 0.
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | JobList
    """

    return sync_detailed(
        client=client,
        status=status,
        limit=limit,
        offset=offset,
        x_api_key=x_api_key,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    status: ListJobsStatusType0 | None | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
    x_api_key: None | str | Unset = UNSET,
) -> Response[ErrorResponse | JobList]:
    """List jobs

     The caller's jobs, newest first.

    Args:
        status (ListJobsStatusType0 | None | Unset): Only jobs with this status.
        limit (int | Unset): Most jobs listed [-]. Default: 100.
        offset (int | Unset): Jobs skipped [-]. Default: 0.
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | JobList]
    """

    kwargs = _get_kwargs(
        status=status,
        limit=limit,
        offset=offset,
        x_api_key=x_api_key,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    status: ListJobsStatusType0 | None | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
    x_api_key: None | str | Unset = UNSET,
) -> ErrorResponse | JobList | None:
    """List jobs

     The caller's jobs, newest first.

    Args:
        status (ListJobsStatusType0 | None | Unset): Only jobs with this status.
        limit (int | Unset): Most jobs listed [-]. Default: 100.
        offset (int | Unset): Jobs skipped [-]. Default: 0.
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | JobList
    """

    return (
        await asyncio_detailed(
            client=client,
            status=status,
            limit=limit,
            offset=offset,
            x_api_key=x_api_key,
        )
    ).parsed
