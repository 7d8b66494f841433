from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.error_response import ErrorResponse
from ...models.job_out import JobOut
from ...types import UNSET, Response, Unset


def _get_kwargs(
    job_id: str,
    *,
    wait: float | Unset = 0.0,
    x_api_key: None | str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(x_api_key, Unset):
        headers["x-api-key"] = x_api_key

    params: dict[str, Any] = {}

    params["wait"] = wait

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/jobs/{job_id}".format(
            job_id=quote(str(job_id), safe=""),
        ),
        "params": params,
    }

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorResponse | JobOut | None:
    if response.status_code == 200:
        response_200 = JobOut.from_dict(response.json())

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
) -> Response[ErrorResponse | JobOut]:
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
    wait: float | Unset = 0.0,
    x_api_key: None | str | Unset = UNSET,
) -> Response[ErrorResponse | JobOut]:
    """Status and progress of a job

     `status` (queued, running, done, failed, cancelled) and `progress` (done, total, ETA);
    with `wait`, once the job has finished or `wait` seconds have passed.

    Args:
        job_id (str):
        wait (float | Unset): Wait up to this long for the job to finish before answering [s], 0
            to 60 (long polling; the answer comes as soon as the job is done, failed or cancelled,
            else after `wait` with the job as it stands). Default: 0.0.
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | JobOut]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
        wait=wait,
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
    wait: float | Unset = 0.0,
    x_api_key: None | str | Unset = UNSET,
) -> ErrorResponse | JobOut | None:
    """Status and progress of a job

     `status` (queued, running, done, failed, cancelled) and `progress` (done, total, ETA);
    with `wait`, once the job has finished or `wait` seconds have passed.

    Args:
        job_id (str):
        wait (float | Unset): Wait up to this long for the job to finish before answering [s], 0
            to 60 (long polling; the answer comes as soon as the job is done, failed or cancelled,
            else after `wait` with the job as it stands). Default: 0.0.
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | JobOut
    """

    return sync_detailed(
        job_id=job_id,
        client=client,
        wait=wait,
        x_api_key=x_api_key,
    ).parsed


async def asyncio_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient | Client,
    wait: float | Unset = 0.0,
    x_api_key: None | str | Unset = UNSET,
) -> Response[ErrorResponse | JobOut]:
    """Status and progress of a job

     `status` (queued, running, done, failed, cancelled) and `progress` (done, total, ETA);
    with `wait`, once the job has finished or `wait` seconds have passed.

    Args:
        job_id (str):
        wait (float | Unset): Wait up to this long for the job to finish before answering [s], 0
            to 60 (long polling; the answer comes as soon as the job is done, failed or cancelled,
            else after `wait` with the job as it stands). Default: 0.0.
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | JobOut]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
        wait=wait,
        x_api_key=x_api_key,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    job_id: str,
    *,
    client: AuthenticatedClient | Client,
    wait: float | Unset = 0.0,
    x_api_key: None | str | Unset = UNSET,
) -> ErrorResponse | JobOut | None:
    """Status and progress of a job

     `status` (queued, running, done, failed, cancelled) and `progress` (done, total, ETA);
    with `wait`, once the job has finished or `wait` seconds have passed.

    Args:
        job_id (str):
        wait (float | Unset): Wait up to this long for the job to finish before answering [s], 0
            to 60 (long polling; the answer comes as soon as the job is done, failed or cancelled,
            else after `wait` with the job as it stands). Default: 0.0.
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | JobOut
    """

    return (
        await asyncio_detailed(
            job_id=job_id,
            client=client,
            wait=wait,
            x_api_key=x_api_key,
        )
    ).parsed
