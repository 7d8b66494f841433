from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.error_response import ErrorResponse
from ...models.get_job_results_format_type_0 import GetJobResultsFormatType0
from ...models.results_page import ResultsPage
from ...types import UNSET, Response, Unset


def _get_kwargs(
    job_id: str,
    *,
    offset: int | Unset = 0,
    limit: int | None | Unset = UNSET,
    format_: GetJobResultsFormatType0 | None | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(x_api_key, Unset):
        headers["x-api-key"] = x_api_key

    params: dict[str, Any] = {}

    params["offset"] = offset

    json_limit: int | None | Unset
    if isinstance(limit, Unset):
        json_limit = UNSET
    else:
        json_limit = limit
    params["limit"] = json_limit

    json_format_: None | str | Unset
    if isinstance(format_, Unset):
        json_format_ = UNSET
    elif isinstance(format_, GetJobResultsFormatType0):
        json_format_ = format_.value
    else:
        json_format_ = format_
    params["format"] = json_format_

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/jobs/{job_id}/results".format(
            job_id=quote(str(job_id), safe=""),
        ),
        "params": params,
    }

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ErrorResponse | ResultsPage | None:
    if response.status_code == 200:
        response_200 = ResultsPage.from_dict(response.json())

        return response_200

    if response.status_code == 401:
        response_401 = ErrorResponse.from_dict(response.json())

        return response_401

    if response.status_code == 404:
        response_404 = ErrorResponse.from_dict(response.json())

        return response_404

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
) -> Response[ErrorResponse | ResultsPage]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient | Client,
    offset: int | Unset = 0,
    limit: int | None | Unset = UNSET,
    format_: GetJobResultsFormatType0 | None | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> Response[ErrorResponse | ResultsPage]:
    """Results of a job, paged JSON or NDJSON

     Results in item (sample) order, as far as they are finished without a gap. JSON: a page
    from `offset` with `next_offset`; NDJSON: a stream, one result per line.

    Args:
        job_id (str):
        offset (int | Unset): First item [-]. Default: 0.
        limit (int | None | Unset): Page size [-] (JSON default 1000; NDJSON default: everything
            finished).
        format_ (GetJobResultsFormatType0 | None | Unset): ndjson streams one result per line
            (like Accept: application/x-ndjson).
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | ResultsPage]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
        offset=offset,
        limit=limit,
        format_=format_,
        x_api_key=x_api_key,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    job_id: str,
    *,
    client: AuthenticatedClient | Client,
    offset: int | Unset = 0,
    limit: int | None | Unset = UNSET,
    format_: GetJobResultsFormatType0 | None | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> ErrorResponse | ResultsPage | None:
    """Results of a job, paged JSON or NDJSON

     Results in item (sample) order, as far as they are finished without a gap. JSON: a page
    from `offset` with `next_offset`; NDJSON: a stream, one result per line.

    Args:
        job_id (str):
        offset (int | Unset): First item [-]. Default: 0.
        limit (int | None | Unset): Page size [-] (JSON default 1000; NDJSON default: everything
            finished).
        format_ (GetJobResultsFormatType0 | None | Unset): ndjson streams one result per line
            (like Accept: application/x-ndjson).
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | ResultsPage
    """

    return sync_detailed(
        job_id=job_id,
        client=client,
        offset=offset,
        limit=limit,
        format_=format_,
        x_api_key=x_api_key,
    ).parsed


async def asyncio_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient | Client,
    offset: int | Unset = 0,
    limit: int | None | Unset = UNSET,
    format_: GetJobResultsFormatType0 | None | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> Response[ErrorResponse | ResultsPage]:
    """Results of a job, paged JSON or NDJSON

     Results in item (sample) order, as far as they are finished without a gap. JSON: a page
    from `offset` with `next_offset`; NDJSON: a stream, one result per line.

    Args:
        job_id (str):
        offset (int | Unset): First item [-]. Default: 0.
        limit (int | None | Unset): Page size [-] (JSON default 1000; NDJSON default: everything
            finished).
        format_ (GetJobResultsFormatType0 | None | Unset): ndjson streams one result per line
            (like Accept: application/x-ndjson).
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | ResultsPage]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
        offset=offset,
        limit=limit,
        format_=format_,
        x_api_key=x_api_key,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    job_id: str,
    *,
    client: AuthenticatedClient | Client,
    offset: int | Unset = 0,
    limit: int | None | Unset = UNSET,
    format_: GetJobResultsFormatType0 | None | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> ErrorResponse | ResultsPage | None:
    """Results of a job, paged JSON or NDJSON

     Results in item (sample) order, as far as they are finished without a gap. JSON: a page
    from `offset` with `next_offset`; NDJSON: a stream, one result per line.

    Args:
        job_id (str):
        offset (int | Unset): First item [-]. Default: 0.
        limit (int | None | Unset): Page size [-] (JSON default 1000; NDJSON default: everything
            finished).
        format_ (GetJobResultsFormatType0 | None | Unset): ndjson streams one result per line
            (like Accept: application/x-ndjson).
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | ResultsPage
    """

    return (
        await asyncio_detailed(
            job_id=job_id,
            client=client,
            offset=offset,
            limit=limit,
            format_=format_,
            x_api_key=x_api_key,
        )
    ).parsed
