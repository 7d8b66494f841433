from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.error_response import ErrorResponse
from ...models.optimise_mass_request import OptimiseMassRequest
from ...models.optimise_mass_response import OptimiseMassResponse
from ...types import Response


def _get_kwargs(
    *,
    body: OptimiseMassRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/optimise/mass",
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ErrorResponse | OptimiseMassResponse | None:
    if response.status_code == 200:
        response_200 = OptimiseMassResponse.from_dict(response.json())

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
) -> Response[ErrorResponse | OptimiseMassResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: OptimiseMassRequest,
) -> Response[ErrorResponse | OptimiseMassResponse]:
    """Move inertia between the shafts to keep the pump silent

     Inertia changes dI_X, dI_Y [kg m^2] that maximise the exact epsilon_crit, reach a target
    margin with the least modification, or maximise the worst-case margin over an eccentricity
    band, under named constraints (removal and addition limits, total change, a kappa band away
    from the mesh resonance, one-sided rattle orbits). A problem without a feasible point
    answers 200 with `status` `infeasible`; one with feasible points but no optimum (a shaft
    would be stripped or made ever heavier) with `unbounded` and, in `solver.missing_limits`,
    the limit to give; an unconverged solve is never reported as optimal.

    Args:
        body (OptimiseMassRequest): Which inertia to take off or put on each shaft: design,
            objective and constraints.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | OptimiseMassResponse]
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
    body: OptimiseMassRequest,
) -> ErrorResponse | OptimiseMassResponse | None:
    """Move inertia between the shafts to keep the pump silent

     Inertia changes dI_X, dI_Y [kg m^2] that maximise the exact epsilon_crit, reach a target
    margin with the least modification, or maximise the worst-case margin over an eccentricity
    band, under named constraints (removal and addition limits, total change, a kappa band away
    from the mesh resonance, one-sided rattle orbits). A problem without a feasible point
    answers 200 with `status` `infeasible`; one with feasible points but no optimum (a shaft
    would be stripped or made ever heavier) with `unbounded` and, in `solver.missing_limits`,
    the limit to give; an unconverged solve is never reported as optimal.

    Args:
        body (OptimiseMassRequest): Which inertia to take off or put on each shaft: design,
            objective and constraints.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | OptimiseMassResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: OptimiseMassRequest,
) -> Response[ErrorResponse | OptimiseMassResponse]:
    """Move inertia between the shafts to keep the pump silent

     Inertia changes dI_X, dI_Y [kg m^2] that maximise the exact epsilon_crit, reach a target
    margin with the least modification, or maximise the worst-case margin over an eccentricity
    band, under named constraints (removal and addition limits, total change, a kappa band away
    from the mesh resonance, one-sided rattle orbits). A problem without a feasible point
    answers 200 with `status` `infeasible`; one with feasible points but no optimum (a shaft
    would be stripped or made ever heavier) with `unbounded` and, in `solver.missing_limits`,
    the limit to give; an unconverged solve is never reported as optimal.

    Args:
        body (OptimiseMassRequest): Which inertia to take off or put on each shaft: design,
            objective and constraints.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | OptimiseMassResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: OptimiseMassRequest,
) -> ErrorResponse | OptimiseMassResponse | None:
    """Move inertia between the shafts to keep the pump silent

     Inertia changes dI_X, dI_Y [kg m^2] that maximise the exact epsilon_crit, reach a target
    margin with the least modification, or maximise the worst-case margin over an eccentricity
    band, under named constraints (removal and addition limits, total change, a kappa band away
    from the mesh resonance, one-sided rattle orbits). A problem without a feasible point
    answers 200 with `status` `infeasible`; one with feasible points but no optimum (a shaft
    would be stripped or made ever heavier) with `unbounded` and, in `solver.missing_limits`,
    the limit to give; an unconverged solve is never reported as optimal.

    Args:
        body (OptimiseMassRequest): Which inertia to take off or put on each shaft: design,
            objective and constraints.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | OptimiseMassResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
