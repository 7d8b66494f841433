from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.error_response import ErrorResponse
from ...models.report_request_with_design import ReportRequestWithDesign
from ...models.report_request_with_model import ReportRequestWithModel
from ...models.report_response import ReportResponse
from ...types import Response


def _get_kwargs(
    *,
    body: ReportRequestWithDesign | ReportRequestWithModel,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/report",
    }

    if isinstance(body, ReportRequestWithDesign):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ErrorResponse | ReportResponse | None:
    if response.status_code == 200:
        response_200 = ReportResponse.from_dict(response.json())

        return response_200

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
) -> Response[ErrorResponse | ReportResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: ReportRequestWithDesign | ReportRequestWithModel,
) -> Response[ErrorResponse | ReportResponse]:
    """Silent margin, rattle orbits and verdict

     Everything /v1/plc and /v1/rattle return, plus `verdict`: `silent`, `coexisting`
    (a silent state and an admissible stable rattle orbit both exist) or `rattle`.

    Args:
        body (ReportRequestWithDesign | ReportRequestWithModel): Silent-operation and rattle
            analysis of one pump, with a verdict.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | ReportResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient | Client,
    body: ReportRequestWithDesign | ReportRequestWithModel,
) -> ErrorResponse | ReportResponse | None:
    """Silent margin, rattle orbits and verdict

     Everything /v1/plc and /v1/rattle return, plus `verdict`: `silent`, `coexisting`
    (a silent state and an admissible stable rattle orbit both exist) or `rattle`.

    Args:
        body (ReportRequestWithDesign | ReportRequestWithModel): Silent-operation and rattle
            analysis of one pump, with a verdict.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | ReportResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: ReportRequestWithDesign | ReportRequestWithModel,
) -> Response[ErrorResponse | ReportResponse]:
    """Silent margin, rattle orbits and verdict

     Everything /v1/plc and /v1/rattle return, plus `verdict`: `silent`, `coexisting`
    (a silent state and an admissible stable rattle orbit both exist) or `rattle`.

    Args:
        body (ReportRequestWithDesign | ReportRequestWithModel): Silent-operation and rattle
            analysis of one pump, with a verdict.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | ReportResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: ReportRequestWithDesign | ReportRequestWithModel,
) -> ErrorResponse | ReportResponse | None:
    """Silent margin, rattle orbits and verdict

     Everything /v1/plc and /v1/rattle return, plus `verdict`: `silent`, `coexisting`
    (a silent state and an admissible stable rattle orbit both exist) or `rattle`.

    Args:
        body (ReportRequestWithDesign | ReportRequestWithModel): Silent-operation and rattle
            analysis of one pump, with a verdict.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | ReportResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
