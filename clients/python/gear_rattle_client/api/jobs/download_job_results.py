from http import HTTPStatus
from io import BytesIO
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.download_job_results_format import DownloadJobResultsFormat
from ...models.error_response import ErrorResponse
from ...types import UNSET, File, Response, Unset


def _get_kwargs(
    job_id: str,
    *,
    format_: DownloadJobResultsFormat | Unset = DownloadJobResultsFormat.ARROW,
    x_api_key: None | str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(x_api_key, Unset):
        headers["x-api-key"] = x_api_key

    params: dict[str, Any] = {}

    json_format_: str | Unset = UNSET
    if not isinstance(format_, Unset):
        json_format_ = format_.value

    params["format"] = json_format_

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/jobs/{job_id}/results/download".format(
            job_id=quote(str(job_id), safe=""),
        ),
        "params": params,
    }

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorResponse | File | None:
    if response.status_code == 200:
        response_200 = File(payload=BytesIO(response.text))

        return response_200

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
) -> Response[ErrorResponse | File]:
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
    format_: DownloadJobResultsFormat | Unset = DownloadJobResultsFormat.ARROW,
    x_api_key: None | str | Unset = UNSET,
) -> Response[ErrorResponse | File]:
    """Results of a job as Arrow, Parquet or CSV

     The finished results of a job, with the version, spec and seed that produced them.

    Args:
        job_id (str):
        format_ (DownloadJobResultsFormat | Unset): arrow: Arrow IPC stream
            (application/vnd.apache.arrow.stream); parquet; csv. Default:
            DownloadJobResultsFormat.ARROW.
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | File]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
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
    format_: DownloadJobResultsFormat | Unset = DownloadJobResultsFormat.ARROW,
    x_api_key: None | str | Unset = UNSET,
) -> ErrorResponse | File | None:
    """Results of a job as Arrow, Parquet or CSV

     The finished results of a job, with the version, spec and seed that produced them.

    Args:
        job_id (str):
        format_ (DownloadJobResultsFormat | Unset): arrow: Arrow IPC stream
            (application/vnd.apache.arrow.stream); parquet; csv. Default:
            DownloadJobResultsFormat.ARROW.
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | File
    """

    return sync_detailed(
        job_id=job_id,
        client=client,
        format_=format_,
        x_api_key=x_api_key,
    ).parsed


async def asyncio_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient | Client,
    format_: DownloadJobResultsFormat | Unset = DownloadJobResultsFormat.ARROW,
    x_api_key: None | str | Unset = UNSET,
) -> Response[ErrorResponse | File]:
    """Results of a job as Arrow, Parquet or CSV

     The finished results of a job, with the version, spec and seed that produced them.

    Args:
        job_id (str):
        format_ (DownloadJobResultsFormat | Unset): arrow: Arrow IPC stream
            (application/vnd.apache.arrow.stream); parquet; csv. Default:
            DownloadJobResultsFormat.ARROW.
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | File]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
        format_=format_,
        x_api_key=x_api_key,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    job_id: str,
    *,
    client: AuthenticatedClient | Client,
    format_: DownloadJobResultsFormat | Unset = DownloadJobResultsFormat.ARROW,
    x_api_key: None | str | Unset = UNSET,
) -> ErrorResponse | File | None:
    """Results of a job as Arrow, Parquet or CSV

     The finished results of a job, with the version, spec and seed that produced them.

    Args:
        job_id (str):
        format_ (DownloadJobResultsFormat | Unset): arrow: Arrow IPC stream
            (application/vnd.apache.arrow.stream); parquet; csv. Default:
            DownloadJobResultsFormat.ARROW.
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set); a job is
            visible only to the key that created it.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | File
    """

    return (
        await asyncio_detailed(
            job_id=job_id,
            client=client,
            format_=format_,
            x_api_key=x_api_key,
        )
    ).parsed
