from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.envelope_request import EnvelopeRequest
from ...models.envelope_response import EnvelopeResponse
from ...models.error_response import ErrorResponse
from ...types import Response


def _get_kwargs(
    *,
    body: EnvelopeRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/envelope",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> EnvelopeResponse | ErrorResponse | None:
    if response.status_code == 200:
        response_200 = EnvelopeResponse.from_dict(response.json())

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
) -> Response[EnvelopeResponse | ErrorResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: EnvelopeRequest,
) -> Response[EnvelopeResponse | ErrorResponse]:
    """Silent margin over a speed range and over production

     The margin along speed with a drag law c_i(N) = c_i (N/N0)^p: its exact global minimum
    `worst` (not a grid point: the mesh resonance can hide a sharp dip between grid speeds),
    the `curve`, every speed interval where the pump must rattle (`rattle_speeds`, margin < 1),
    and with a distribution the probability that a pump from production is silent at every
    speed (closed form for the eccentricity alone, quasi-Monte Carlo with a standard error for
    several quantities).

    Args:
        body (EnvelopeRequest): The silent state of one design over a speed range with a drag law,
            and over production.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[EnvelopeResponse | ErrorResponse]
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
    body: EnvelopeRequest,
) -> EnvelopeResponse | ErrorResponse | None:
    """Silent margin over a speed range and over production

     The margin along speed with a drag law c_i(N) = c_i (N/N0)^p: its exact global minimum
    `worst` (not a grid point: the mesh resonance can hide a sharp dip between grid speeds),
    the `curve`, every speed interval where the pump must rattle (`rattle_speeds`, margin < 1),
    and with a distribution the probability that a pump from production is silent at every
    speed (closed form for the eccentricity alone, quasi-Monte Carlo with a standard error for
    several quantities).

    Args:
        body (EnvelopeRequest): The silent state of one design over a speed range with a drag law,
            and over production.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        EnvelopeResponse | ErrorResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: EnvelopeRequest,
) -> Response[EnvelopeResponse | ErrorResponse]:
    """Silent margin over a speed range and over production

     The margin along speed with a drag law c_i(N) = c_i (N/N0)^p: its exact global minimum
    `worst` (not a grid point: the mesh resonance can hide a sharp dip between grid speeds),
    the `curve`, every speed interval where the pump must rattle (`rattle_speeds`, margin < 1),
    and with a distribution the probability that a pump from production is silent at every
    speed (closed form for the eccentricity alone, quasi-Monte Carlo with a standard error for
    several quantities).

    Args:
        body (EnvelopeRequest): The silent state of one design over a speed range with a drag law,
            and over production.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[EnvelopeResponse | ErrorResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: EnvelopeRequest,
) -> EnvelopeResponse | ErrorResponse | None:
    """Silent margin over a speed range and over production

     The margin along speed with a drag law c_i(N) = c_i (N/N0)^p: its exact global minimum
    `worst` (not a grid point: the mesh resonance can hide a sharp dip between grid speeds),
    the `curve`, every speed interval where the pump must rattle (`rattle_speeds`, margin < 1),
    and with a distribution the probability that a pump from production is silent at every
    speed (closed form for the eccentricity alone, quasi-Monte Carlo with a standard error for
    several quantities).

    Args:
        body (EnvelopeRequest): The silent state of one design over a speed range with a drag law,
            and over production.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        EnvelopeResponse | ErrorResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
