from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.error_response import ErrorResponse
from ...models.ramp_simulate_response import RampSimulateResponse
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
) -> ErrorResponse | RampSimulateResponse | SimulateResponse | None:
    if response.status_code == 200:

        def _parse_response_200(data: object) -> RampSimulateResponse | SimulateResponse:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                response_200_type_0 = SimulateResponse.from_dict(data)

                return response_200_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            response_200_type_1 = RampSimulateResponse.from_dict(data)

            return response_200_type_1

        response_200 = _parse_response_200(response.json())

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
) -> Response[ErrorResponse | RampSimulateResponse | SimulateResponse]:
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
) -> Response[ErrorResponse | RampSimulateResponse | SimulateResponse]:
    """Time simulation: attractor and motion of one pump

     Exact event-driven simulation (finite-stiffness or impacting model) from `initial`, then the
    attractor after `transient_periods`: `PLC`, `P(m,n+,n-)` or `unsettled`, with impact statistics and
    a `series` of `points` samples over the window. The computation of one request has a compute budget
    (wall clock) of 5 s: a run that needs longer is a 422 naming `periods` (longer runs belong in a
    simulate job, POST /v1/jobs). With `ramp` (a design request): run-up / run-down through a slow speed
    ramp in dimensional time, the motor torque following the ramp and the eccentricity tied to the shaft
    angle; the response then lists the jumps between silent and rattling on the way up and down
    (hysteresis) beside the quasi-static prediction.

    Args:
        body (SimulateRequestWithDesign | SimulateRequestWithModel): One pump, one initial state:
            simulate and classify where the motion ends up.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | RampSimulateResponse | SimulateResponse]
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
) -> ErrorResponse | RampSimulateResponse | SimulateResponse | None:
    """Time simulation: attractor and motion of one pump

     Exact event-driven simulation (finite-stiffness or impacting model) from `initial`, then the
    attractor after `transient_periods`: `PLC`, `P(m,n+,n-)` or `unsettled`, with impact statistics and
    a `series` of `points` samples over the window. The computation of one request has a compute budget
    (wall clock) of 5 s: a run that needs longer is a 422 naming `periods` (longer runs belong in a
    simulate job, POST /v1/jobs). With `ramp` (a design request): run-up / run-down through a slow speed
    ramp in dimensional time, the motor torque following the ramp and the eccentricity tied to the shaft
    angle; the response then lists the jumps between silent and rattling on the way up and down
    (hysteresis) beside the quasi-static prediction.

    Args:
        body (SimulateRequestWithDesign | SimulateRequestWithModel): One pump, one initial state:
            simulate and classify where the motion ends up.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | RampSimulateResponse | SimulateResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: SimulateRequestWithDesign | SimulateRequestWithModel,
) -> Response[ErrorResponse | RampSimulateResponse | SimulateResponse]:
    """Time simulation: attractor and motion of one pump

     Exact event-driven simulation (finite-stiffness or impacting model) from `initial`, then the
    attractor after `transient_periods`: `PLC`, `P(m,n+,n-)` or `unsettled`, with impact statistics and
    a `series` of `points` samples over the window. The computation of one request has a compute budget
    (wall clock) of 5 s: a run that needs longer is a 422 naming `periods` (longer runs belong in a
    simulate job, POST /v1/jobs). With `ramp` (a design request): run-up / run-down through a slow speed
    ramp in dimensional time, the motor torque following the ramp and the eccentricity tied to the shaft
    angle; the response then lists the jumps between silent and rattling on the way up and down
    (hysteresis) beside the quasi-static prediction.

    Args:
        body (SimulateRequestWithDesign | SimulateRequestWithModel): One pump, one initial state:
            simulate and classify where the motion ends up.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | RampSimulateResponse | SimulateResponse]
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
) -> ErrorResponse | RampSimulateResponse | SimulateResponse | None:
    """Time simulation: attractor and motion of one pump

     Exact event-driven simulation (finite-stiffness or impacting model) from `initial`, then the
    attractor after `transient_periods`: `PLC`, `P(m,n+,n-)` or `unsettled`, with impact statistics and
    a `series` of `points` samples over the window. The computation of one request has a compute budget
    (wall clock) of 5 s: a run that needs longer is a 422 naming `periods` (longer runs belong in a
    simulate job, POST /v1/jobs). With `ramp` (a design request): run-up / run-down through a slow speed
    ramp in dimensional time, the motor torque following the ramp and the eccentricity tied to the shaft
    angle; the response then lists the jumps between silent and rattling on the way up and down
    (hysteresis) beside the quasi-static prediction.

    Args:
        body (SimulateRequestWithDesign | SimulateRequestWithModel): One pump, one initial state:
            simulate and classify where the motion ends up.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | RampSimulateResponse | SimulateResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
