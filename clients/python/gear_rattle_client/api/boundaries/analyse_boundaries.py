from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.boundaries_request_with_design import BoundariesRequestWithDesign
from ...models.boundaries_request_with_model import BoundariesRequestWithModel
from ...models.boundaries_response import BoundariesResponse
from ...models.error_response import ErrorResponse
from ...types import Response


def _get_kwargs(
    *,
    body: BoundariesRequestWithDesign | BoundariesRequestWithModel,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/boundaries",
    }

    if isinstance(body, BoundariesRequestWithDesign):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> BoundariesResponse | ErrorResponse | None:
    if response.status_code == 200:
        response_200 = BoundariesResponse.from_dict(response.json())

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
) -> Response[BoundariesResponse | ErrorResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: BoundariesRequestWithDesign | BoundariesRequestWithModel,
) -> Response[BoundariesResponse | ErrorResponse]:
    """Design-space boundaries along one parameter

     Every event where the pump's state changes as `parameter` moves up through `range`, sorted by value:
    the PLC margin crossing 1, each P(m,1,0)'s existence fold, admissibility changes on each face and
    stability changes (period doubling, fold, torus), and the P(1,1,1) existence folds, admissibility
    and stability changes. Each value is the root of the event's own defining condition. The P(1,1,1)
    part has a compute budget (wall clock) of 15 s per request: beyond it a 422 naming `range` (ask for
    less, set `p111` false, or submit a boundaries job).

    Args:
        body (BoundariesRequestWithDesign | BoundariesRequestWithModel): One pump and one
            parameter swept over a range: every event where its state changes.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[BoundariesResponse | ErrorResponse]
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
    body: BoundariesRequestWithDesign | BoundariesRequestWithModel,
) -> BoundariesResponse | ErrorResponse | None:
    """Design-space boundaries along one parameter

     Every event where the pump's state changes as `parameter` moves up through `range`, sorted by value:
    the PLC margin crossing 1, each P(m,1,0)'s existence fold, admissibility changes on each face and
    stability changes (period doubling, fold, torus), and the P(1,1,1) existence folds, admissibility
    and stability changes. Each value is the root of the event's own defining condition. The P(1,1,1)
    part has a compute budget (wall clock) of 15 s per request: beyond it a 422 naming `range` (ask for
    less, set `p111` false, or submit a boundaries job).

    Args:
        body (BoundariesRequestWithDesign | BoundariesRequestWithModel): One pump and one
            parameter swept over a range: every event where its state changes.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        BoundariesResponse | ErrorResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: BoundariesRequestWithDesign | BoundariesRequestWithModel,
) -> Response[BoundariesResponse | ErrorResponse]:
    """Design-space boundaries along one parameter

     Every event where the pump's state changes as `parameter` moves up through `range`, sorted by value:
    the PLC margin crossing 1, each P(m,1,0)'s existence fold, admissibility changes on each face and
    stability changes (period doubling, fold, torus), and the P(1,1,1) existence folds, admissibility
    and stability changes. Each value is the root of the event's own defining condition. The P(1,1,1)
    part has a compute budget (wall clock) of 15 s per request: beyond it a 422 naming `range` (ask for
    less, set `p111` false, or submit a boundaries job).

    Args:
        body (BoundariesRequestWithDesign | BoundariesRequestWithModel): One pump and one
            parameter swept over a range: every event where its state changes.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[BoundariesResponse | ErrorResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: BoundariesRequestWithDesign | BoundariesRequestWithModel,
) -> BoundariesResponse | ErrorResponse | None:
    """Design-space boundaries along one parameter

     Every event where the pump's state changes as `parameter` moves up through `range`, sorted by value:
    the PLC margin crossing 1, each P(m,1,0)'s existence fold, admissibility changes on each face and
    stability changes (period doubling, fold, torus), and the P(1,1,1) existence folds, admissibility
    and stability changes. Each value is the root of the event's own defining condition. The P(1,1,1)
    part has a compute budget (wall clock) of 15 s per request: beyond it a 422 naming `range` (ask for
    less, set `p111` false, or submit a boundaries job).

    Args:
        body (BoundariesRequestWithDesign | BoundariesRequestWithModel): One pump and one
            parameter swept over a range: every event where its state changes.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        BoundariesResponse | ErrorResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
