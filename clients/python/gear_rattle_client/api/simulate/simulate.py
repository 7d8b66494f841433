from http import HTTPStatus
from typing import Any, Optional, Union, cast

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.error_response import ErrorResponse
from ...models.simulate_response import SimulateResponse
from typing import cast
from typing import cast, Union



def _get_kwargs(
    *,
    body: Any,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}


    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/simulate",
    }

    _kwargs["json"]: Any
    _kwargs["json"] = body


    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: Union[AuthenticatedClient, Client], response: httpx.Response) -> Optional[Union[ErrorResponse, SimulateResponse]]:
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


def _build_response(*, client: Union[AuthenticatedClient, Client], response: httpx.Response) -> Response[Union[ErrorResponse, SimulateResponse]]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: Union[AuthenticatedClient, Client],
    body: Any,

) -> Response[Union[ErrorResponse, SimulateResponse]]:
    """ Time simulation: attractor and motion of one pump

     Exact event-driven simulation (finite-stiffness or impacting model) from `initial`, then the
    attractor after `transient_periods`: `PLC`, `P(m,n+,n-)` or `other`, with impact statistics and a
    `series` of `points` samples over the window. The computation of one request has a compute budget
    (wall clock) of 5 s: a run that needs longer is a 422 naming `periods` (longer runs belong in a
    simulate job, POST /v1/jobs).

    Args:
        body (Any): One pump, one initial state: simulate and classify where the motion ends up.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Union[ErrorResponse, SimulateResponse]]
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
    client: Union[AuthenticatedClient, Client],
    body: Any,

) -> Optional[Union[ErrorResponse, SimulateResponse]]:
    """ Time simulation: attractor and motion of one pump

     Exact event-driven simulation (finite-stiffness or impacting model) from `initial`, then the
    attractor after `transient_periods`: `PLC`, `P(m,n+,n-)` or `other`, with impact statistics and a
    `series` of `points` samples over the window. The computation of one request has a compute budget
    (wall clock) of 5 s: a run that needs longer is a 422 naming `periods` (longer runs belong in a
    simulate job, POST /v1/jobs).

    Args:
        body (Any): One pump, one initial state: simulate and classify where the motion ends up.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Union[ErrorResponse, SimulateResponse]
     """


    return sync_detailed(
        client=client,
body=body,

    ).parsed

async def asyncio_detailed(
    *,
    client: Union[AuthenticatedClient, Client],
    body: Any,

) -> Response[Union[ErrorResponse, SimulateResponse]]:
    """ Time simulation: attractor and motion of one pump

     Exact event-driven simulation (finite-stiffness or impacting model) from `initial`, then the
    attractor after `transient_periods`: `PLC`, `P(m,n+,n-)` or `other`, with impact statistics and a
    `series` of `points` samples over the window. The computation of one request has a compute budget
    (wall clock) of 5 s: a run that needs longer is a 422 naming `periods` (longer runs belong in a
    simulate job, POST /v1/jobs).

    Args:
        body (Any): One pump, one initial state: simulate and classify where the motion ends up.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Union[ErrorResponse, SimulateResponse]]
     """


    kwargs = _get_kwargs(
        body=body,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: Union[AuthenticatedClient, Client],
    body: Any,

) -> Optional[Union[ErrorResponse, SimulateResponse]]:
    """ Time simulation: attractor and motion of one pump

     Exact event-driven simulation (finite-stiffness or impacting model) from `initial`, then the
    attractor after `transient_periods`: `PLC`, `P(m,n+,n-)` or `other`, with impact statistics and a
    `series` of `points` samples over the window. The computation of one request has a compute budget
    (wall clock) of 5 s: a run that needs longer is a 422 naming `periods` (longer runs belong in a
    simulate job, POST /v1/jobs).

    Args:
        body (Any): One pump, one initial state: simulate and classify where the motion ends up.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Union[ErrorResponse, SimulateResponse]
     """


    return (await asyncio_detailed(
        client=client,
body=body,

    )).parsed
