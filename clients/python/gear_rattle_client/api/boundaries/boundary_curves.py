from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.curves_request_with_design import CurvesRequestWithDesign
from ...models.curves_request_with_model import CurvesRequestWithModel
from ...models.curves_response import CurvesResponse
from ...models.error_response import ErrorResponse
from ...types import Response


def _get_kwargs(
    *,
    body: CurvesRequestWithDesign | CurvesRequestWithModel,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/boundaries/curves",
    }

    if isinstance(body, CurvesRequestWithDesign):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> CurvesResponse | ErrorResponse | None:
    if response.status_code == 200:
        response_200 = CurvesResponse.from_dict(response.json())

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
) -> Response[CurvesResponse | ErrorResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: CurvesRequestWithDesign | CurvesRequestWithModel,
) -> Response[CurvesResponse | ErrorResponse]:
    """Every boundary over a rectangle of two parameters

     Every boundary (PLC margin = 1, P(m,1,0) existence folds, admissibility on each face,
    period doubling and torus of both phases) over the rectangle, each a polyline traced by
    continuing its defining condition in the two parameters; every vertex satisfies its
    condition to 1e-9. `reason` is `complete` when every sign change on the seed grid is
    explained by a curve.

    Args:
        body (CurvesRequestWithDesign | CurvesRequestWithModel): Every boundary over a rectangle
            of two parameters, traced as polylines.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CurvesResponse | ErrorResponse]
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
    body: CurvesRequestWithDesign | CurvesRequestWithModel,
) -> CurvesResponse | ErrorResponse | None:
    """Every boundary over a rectangle of two parameters

     Every boundary (PLC margin = 1, P(m,1,0) existence folds, admissibility on each face,
    period doubling and torus of both phases) over the rectangle, each a polyline traced by
    continuing its defining condition in the two parameters; every vertex satisfies its
    condition to 1e-9. `reason` is `complete` when every sign change on the seed grid is
    explained by a curve.

    Args:
        body (CurvesRequestWithDesign | CurvesRequestWithModel): Every boundary over a rectangle
            of two parameters, traced as polylines.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CurvesResponse | ErrorResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: CurvesRequestWithDesign | CurvesRequestWithModel,
) -> Response[CurvesResponse | ErrorResponse]:
    """Every boundary over a rectangle of two parameters

     Every boundary (PLC margin = 1, P(m,1,0) existence folds, admissibility on each face,
    period doubling and torus of both phases) over the rectangle, each a polyline traced by
    continuing its defining condition in the two parameters; every vertex satisfies its
    condition to 1e-9. `reason` is `complete` when every sign change on the seed grid is
    explained by a curve.

    Args:
        body (CurvesRequestWithDesign | CurvesRequestWithModel): Every boundary over a rectangle
            of two parameters, traced as polylines.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CurvesResponse | ErrorResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: CurvesRequestWithDesign | CurvesRequestWithModel,
) -> CurvesResponse | ErrorResponse | None:
    """Every boundary over a rectangle of two parameters

     Every boundary (PLC margin = 1, P(m,1,0) existence folds, admissibility on each face,
    period doubling and torus of both phases) over the rectangle, each a polyline traced by
    continuing its defining condition in the two parameters; every vertex satisfies its
    condition to 1e-9. `reason` is `complete` when every sign change on the seed grid is
    explained by a curve.

    Args:
        body (CurvesRequestWithDesign | CurvesRequestWithModel): Every boundary over a rectangle
            of two parameters, traced as polylines.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CurvesResponse | ErrorResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
