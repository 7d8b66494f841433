from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.error_response import ErrorResponse
from ...models.simulate_request_with_design import SimulateRequestWithDesign
from ...models.simulate_request_with_model import SimulateRequestWithModel
from ...models.simulate_response import SimulateResponse
from ...types import Response


def _get_kwargs(
    *,
    body: SimulateRequestWithDesign | SimulateRequestWithModel,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/simulate",
    }

    if isinstance(body, SimulateRequestWithDesign):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ErrorResponse | SimulateResponse | None:
    if response.status_code == 200:
        response_200 = SimulateResponse.from_dict(response.json())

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
) -> Response[ErrorResponse | SimulateResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: SimulateRequestWithDesign | SimulateRequestWithModel,
) -> Response[ErrorResponse | SimulateResponse]:
    """Time simulation: attractor and motion of one pump

     Exact event-driven simulation (finite-stiffness or impacting model) from `initial`, then the
    attractor after `transient_periods`: `PLC`, `P(m,n+,n-)` or `other`, with impact statistics and a
    `series` of `points` samples over the window. The computation of one request has a compute budget
    (wall clock) of 5 s: a run that needs longer is a 422 naming `periods` (longer runs belong in a
    simulate job, POST /v1/jobs).

    Args:
        body (SimulateRequestWithDesign | SimulateRequestWithModel): One pump, one initial state:
            simulate and classify where the motion ends up.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | SimulateResponse]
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
    body: SimulateRequestWithDesign | SimulateRequestWithModel,
) -> ErrorResponse | SimulateResponse | None:
    """Time simulation: attractor and motion of one pump

     Exact event-driven simulation (finite-stiffness or impacting model) from `initial`, then the
    attractor after `transient_periods`: `PLC`, `P(m,n+,n-)` or `other`, with impact statistics and a
    `series` of `points` samples over the window. The computation of one request has a compute budget
    (wall clock) of 5 s: a run that needs longer is a 422 naming `periods` (longer runs belong in a
    simulate job, POST /v1/jobs).

    Args:
        body (SimulateRequestWithDesign | SimulateRequestWithModel): One pump, one initial state:
            simulate and classify where the motion ends up.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | SimulateResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: SimulateRequestWithDesign | SimulateRequestWithModel,
) -> Response[ErrorResponse | SimulateResponse]:
    """Time simulation: attractor and motion of one pump

     Exact event-driven simulation (finite-stiffness or impacting model) from `initial`, then the
    attractor after `transient_periods`: `PLC`, `P(m,n+,n-)` or `other`, with impact statistics and a
    `series` of `points` samples over the window. The computation of one request has a compute budget
    (wall clock) of 5 s: a run that needs longer is a 422 naming `periods` (longer runs belong in a
    simulate job, POST /v1/jobs).

    Args:
        body (SimulateRequestWithDesign | SimulateRequestWithModel): One pump, one initial state:
            simulate and classify where the motion ends up.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | SimulateResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: SimulateRequestWithDesign | SimulateRequestWithModel,
) -> ErrorResponse | SimulateResponse | None:
    """Time simulation: attractor and motion of one pump

     Exact event-driven simulation (finite-stiffness or impacting model) from `initial`, then the
    attractor after `transient_periods`: `PLC`, `P(m,n+,n-)` or `other`, with impact statistics and a
    `series` of `points` samples over the window. The computation of one request has a compute budget
    (wall clock) of 5 s: a run that needs longer is a 422 naming `periods` (longer runs belong in a
    simulate job, POST /v1/jobs).

    Args:
        body (SimulateRequestWithDesign | SimulateRequestWithModel): One pump, one initial state:
            simulate and classify where the motion ends up.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | SimulateResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
