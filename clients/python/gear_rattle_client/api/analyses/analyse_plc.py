from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.error_response import ErrorResponse
from ...models.plc_request_with_design import PlcRequestWithDesign
from ...models.plc_request_with_model import PlcRequestWithModel
from ...models.plc_response import PlcResponse
from ...types import Response


def _get_kwargs(
    *,
    body: PlcRequestWithDesign | PlcRequestWithModel,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/plc",
    }

    if isinstance(body, PlcRequestWithDesign):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ErrorResponse | PlcResponse | None:
    if response.status_code == 200:
        response_200 = PlcResponse.from_dict(response.json())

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
) -> Response[ErrorResponse | PlcResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: PlcRequestWithDesign | PlcRequestWithModel,
) -> Response[ErrorResponse | PlcResponse]:
    """Silent-operation margin (permanent linear contact)

     Exact critical eccentricity `epsilon_crit`, `margin` = epsilon_crit / epsilon, whether a
    silent state exists, the mean contact gap, and the paper's closed forms beside the exact value.
    A `design` request also gets `eccentricity_crit` [m].

    Args:
        body (PlcRequestWithDesign | PlcRequestWithModel): Silent-operation (PLC) analysis of one
            pump.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | PlcResponse]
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
    body: PlcRequestWithDesign | PlcRequestWithModel,
) -> ErrorResponse | PlcResponse | None:
    """Silent-operation margin (permanent linear contact)

     Exact critical eccentricity `epsilon_crit`, `margin` = epsilon_crit / epsilon, whether a
    silent state exists, the mean contact gap, and the paper's closed forms beside the exact value.
    A `design` request also gets `eccentricity_crit` [m].

    Args:
        body (PlcRequestWithDesign | PlcRequestWithModel): Silent-operation (PLC) analysis of one
            pump.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | PlcResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: PlcRequestWithDesign | PlcRequestWithModel,
) -> Response[ErrorResponse | PlcResponse]:
    """Silent-operation margin (permanent linear contact)

     Exact critical eccentricity `epsilon_crit`, `margin` = epsilon_crit / epsilon, whether a
    silent state exists, the mean contact gap, and the paper's closed forms beside the exact value.
    A `design` request also gets `eccentricity_crit` [m].

    Args:
        body (PlcRequestWithDesign | PlcRequestWithModel): Silent-operation (PLC) analysis of one
            pump.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | PlcResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: PlcRequestWithDesign | PlcRequestWithModel,
) -> ErrorResponse | PlcResponse | None:
    """Silent-operation margin (permanent linear contact)

     Exact critical eccentricity `epsilon_crit`, `margin` = epsilon_crit / epsilon, whether a
    silent state exists, the mean contact gap, and the paper's closed forms beside the exact value.
    A `design` request also gets `eccentricity_crit` [m].

    Args:
        body (PlcRequestWithDesign | PlcRequestWithModel): Silent-operation (PLC) analysis of one
            pump.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | PlcResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
