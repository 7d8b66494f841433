from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.error_response import ErrorResponse
from ...models.rattle_request_with_design import RattleRequestWithDesign
from ...models.rattle_request_with_model import RattleRequestWithModel
from ...models.rattle_response import RattleResponse
from ...types import Response


def _get_kwargs(
    *,
    body: RattleRequestWithDesign | RattleRequestWithModel,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/rattle",
    }

    if isinstance(body, RattleRequestWithDesign):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ErrorResponse | RattleResponse | None:
    if response.status_code == 200:
        response_200 = RattleResponse.from_dict(response.json())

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
) -> Response[ErrorResponse | RattleResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: RattleRequestWithDesign | RattleRequestWithModel,
) -> Response[ErrorResponse | RattleResponse]:
    """Rattle orbits P(m,1,0) and P(1,1,1)

     Every P(m,1,0) orbit for m = 1..m_max (in and out of phase, existing or not) and the
    P(1,1,1) orbits of the impacting model, with admissibility, stability and multipliers.

    Args:
        body (RattleRequestWithDesign | RattleRequestWithModel): Rattle-orbit analysis of one pump
            in the impacting limit.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | RattleResponse]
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
    body: RattleRequestWithDesign | RattleRequestWithModel,
) -> ErrorResponse | RattleResponse | None:
    """Rattle orbits P(m,1,0) and P(1,1,1)

     Every P(m,1,0) orbit for m = 1..m_max (in and out of phase, existing or not) and the
    P(1,1,1) orbits of the impacting model, with admissibility, stability and multipliers.

    Args:
        body (RattleRequestWithDesign | RattleRequestWithModel): Rattle-orbit analysis of one pump
            in the impacting limit.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | RattleResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: RattleRequestWithDesign | RattleRequestWithModel,
) -> Response[ErrorResponse | RattleResponse]:
    """Rattle orbits P(m,1,0) and P(1,1,1)

     Every P(m,1,0) orbit for m = 1..m_max (in and out of phase, existing or not) and the
    P(1,1,1) orbits of the impacting model, with admissibility, stability and multipliers.

    Args:
        body (RattleRequestWithDesign | RattleRequestWithModel): Rattle-orbit analysis of one pump
            in the impacting limit.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | RattleResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: RattleRequestWithDesign | RattleRequestWithModel,
) -> ErrorResponse | RattleResponse | None:
    """Rattle orbits P(m,1,0) and P(1,1,1)

     Every P(m,1,0) orbit for m = 1..m_max (in and out of phase, existing or not) and the
    P(1,1,1) orbits of the impacting model, with admissibility, stability and multipliers.

    Args:
        body (RattleRequestWithDesign | RattleRequestWithModel): Rattle-orbit analysis of one pump
            in the impacting limit.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | RattleResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
