from http import HTTPStatus
from typing import Any, Optional, Union, cast

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.batch_request_type_1 import BatchRequestType1
from ...models.batch_request_type_2 import BatchRequestType2
from ...models.batch_response import BatchResponse
from ...models.error_response import ErrorResponse
from typing import cast
from typing import cast, Union



def _get_kwargs(
    *,
    body: Union['BatchRequestType1', 'BatchRequestType2', Any],

) -> dict[str, Any]:
    headers: dict[str, Any] = {}


    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/batch",
    }

    _kwargs["json"]: Union[Any, dict[str, Any]]
    if isinstance(body, BatchRequestType1):
        _kwargs["json"] = body.to_dict()
    elif isinstance(body, BatchRequestType2):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body


    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: Union[AuthenticatedClient, Client], response: httpx.Response) -> Optional[Union[BatchResponse, ErrorResponse]]:
    if response.status_code == 200:
        response_200 = BatchResponse.from_dict(response.json())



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


def _build_response(*, client: Union[AuthenticatedClient, Client], response: httpx.Response) -> Response[Union[BatchResponse, ErrorResponse]]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: Union[AuthenticatedClient, Client],
    body: Union['BatchRequestType1', 'BatchRequestType2', Any],

) -> Response[Union[BatchResponse, ErrorResponse]]:
    """ Many analyses in one request

     `items`: results in request order, each shaped like the single-analysis response; an
    invalid item carries its own `error` (field, value, rule) and the others are unaffected.
    `columns` / `design_columns`: one array per field in, one array per output field out
    (plc only; the fast path for 10^5 designs).

    Args:
        body (Union['BatchRequestType1', 'BatchRequestType2', Any]): Many analyses in one request:
            exactly one of `items` (each shaped like one analysis request),
            `columns` (models as arrays) or `design_columns` (designs as arrays; plc only).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Union[BatchResponse, ErrorResponse]]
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
    body: Union['BatchRequestType1', 'BatchRequestType2', Any],

) -> Optional[Union[BatchResponse, ErrorResponse]]:
    """ Many analyses in one request

     `items`: results in request order, each shaped like the single-analysis response; an
    invalid item carries its own `error` (field, value, rule) and the others are unaffected.
    `columns` / `design_columns`: one array per field in, one array per output field out
    (plc only; the fast path for 10^5 designs).

    Args:
        body (Union['BatchRequestType1', 'BatchRequestType2', Any]): Many analyses in one request:
            exactly one of `items` (each shaped like one analysis request),
            `columns` (models as arrays) or `design_columns` (designs as arrays; plc only).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Union[BatchResponse, ErrorResponse]
     """


    return sync_detailed(
        client=client,
body=body,

    ).parsed

async def asyncio_detailed(
    *,
    client: Union[AuthenticatedClient, Client],
    body: Union['BatchRequestType1', 'BatchRequestType2', Any],

) -> Response[Union[BatchResponse, ErrorResponse]]:
    """ Many analyses in one request

     `items`: results in request order, each shaped like the single-analysis response; an
    invalid item carries its own `error` (field, value, rule) and the others are unaffected.
    `columns` / `design_columns`: one array per field in, one array per output field out
    (plc only; the fast path for 10^5 designs).

    Args:
        body (Union['BatchRequestType1', 'BatchRequestType2', Any]): Many analyses in one request:
            exactly one of `items` (each shaped like one analysis request),
            `columns` (models as arrays) or `design_columns` (designs as arrays; plc only).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Union[BatchResponse, ErrorResponse]]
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
    body: Union['BatchRequestType1', 'BatchRequestType2', Any],

) -> Optional[Union[BatchResponse, ErrorResponse]]:
    """ Many analyses in one request

     `items`: results in request order, each shaped like the single-analysis response; an
    invalid item carries its own `error` (field, value, rule) and the others are unaffected.
    `columns` / `design_columns`: one array per field in, one array per output field out
    (plc only; the fast path for 10^5 designs).

    Args:
        body (Union['BatchRequestType1', 'BatchRequestType2', Any]): Many analyses in one request:
            exactly one of `items` (each shaped like one analysis request),
            `columns` (models as arrays) or `design_columns` (designs as arrays; plc only).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Union[BatchResponse, ErrorResponse]
     """


    return (await asyncio_detailed(
        client=client,
body=body,

    )).parsed
