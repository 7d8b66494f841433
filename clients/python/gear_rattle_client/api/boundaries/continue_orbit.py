from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.continuation_request_with_design import ContinuationRequestWithDesign
from ...models.continuation_request_with_model import ContinuationRequestWithModel
from ...models.continuation_response import ContinuationResponse
from ...models.error_response import ErrorResponse
from ...types import Response


def _get_kwargs(
    *,
    body: ContinuationRequestWithDesign | ContinuationRequestWithModel,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/continuation",
    }

    if isinstance(body, ContinuationRequestWithDesign):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ContinuationResponse | ErrorResponse | None:
    if response.status_code == 200:
        response_200 = ContinuationResponse.from_dict(response.json())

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
) -> Response[ContinuationResponse | ErrorResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: ContinuationRequestWithDesign | ContinuationRequestWithModel,
) -> Response[ContinuationResponse | ErrorResponse]:
    """Follow a rattle orbit through a parameter range

     Pseudo-arclength continuation of one orbit branch (P(m,1,0) through its existence fold
    into the other phase, or P(1,1,1)) in any model or design parameter, with every point's
    sigma, impact velocity, exact min/max Phi, admissibility, stability and multipliers, and the
    events on the branch (existence folds, admissibility changes, period doubling, fold, torus)
    located on their own conditions. At each period doubling the doubled branch P(2m,2,0) is
    followed too (`branches`). At most 5 s of computing: a branch cut by the budget ends with
    reason `budget`.

    Args:
        body (ContinuationRequestWithDesign | ContinuationRequestWithModel): Follow one orbit
            branch through a parameter range (pseudo-arclength, through folds).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ContinuationResponse | ErrorResponse]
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
    body: ContinuationRequestWithDesign | ContinuationRequestWithModel,
) -> ContinuationResponse | ErrorResponse | None:
    """Follow a rattle orbit through a parameter range

     Pseudo-arclength continuation of one orbit branch (P(m,1,0) through its existence fold
    into the other phase, or P(1,1,1)) in any model or design parameter, with every point's
    sigma, impact velocity, exact min/max Phi, admissibility, stability and multipliers, and the
    events on the branch (existence folds, admissibility changes, period doubling, fold, torus)
    located on their own conditions. At each period doubling the doubled branch P(2m,2,0) is
    followed too (`branches`). At most 5 s of computing: a branch cut by the budget ends with
    reason `budget`.

    Args:
        body (ContinuationRequestWithDesign | ContinuationRequestWithModel): Follow one orbit
            branch through a parameter range (pseudo-arclength, through folds).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ContinuationResponse | ErrorResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: ContinuationRequestWithDesign | ContinuationRequestWithModel,
) -> Response[ContinuationResponse | ErrorResponse]:
    """Follow a rattle orbit through a parameter range

     Pseudo-arclength continuation of one orbit branch (P(m,1,0) through its existence fold
    into the other phase, or P(1,1,1)) in any model or design parameter, with every point's
    sigma, impact velocity, exact min/max Phi, admissibility, stability and multipliers, and the
    events on the branch (existence folds, admissibility changes, period doubling, fold, torus)
    located on their own conditions. At each period doubling the doubled branch P(2m,2,0) is
    followed too (`branches`). At most 5 s of computing: a branch cut by the budget ends with
    reason `budget`.

    Args:
        body (ContinuationRequestWithDesign | ContinuationRequestWithModel): Follow one orbit
            branch through a parameter range (pseudo-arclength, through folds).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ContinuationResponse | ErrorResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: ContinuationRequestWithDesign | ContinuationRequestWithModel,
) -> ContinuationResponse | ErrorResponse | None:
    """Follow a rattle orbit through a parameter range

     Pseudo-arclength continuation of one orbit branch (P(m,1,0) through its existence fold
    into the other phase, or P(1,1,1)) in any model or design parameter, with every point's
    sigma, impact velocity, exact min/max Phi, admissibility, stability and multipliers, and the
    events on the branch (existence folds, admissibility changes, period doubling, fold, torus)
    located on their own conditions. At each period doubling the doubled branch P(2m,2,0) is
    followed too (`branches`). At most 5 s of computing: a branch cut by the budget ends with
    reason `budget`.

    Args:
        body (ContinuationRequestWithDesign | ContinuationRequestWithModel): Follow one orbit
            branch through a parameter range (pseudo-arclength, through folds).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ContinuationResponse | ErrorResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
