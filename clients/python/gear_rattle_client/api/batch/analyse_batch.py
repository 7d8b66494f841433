from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.batch_request_with_columns import BatchRequestWithColumns
from ...models.batch_request_with_design_columns import BatchRequestWithDesignColumns
from ...models.batch_request_with_items import BatchRequestWithItems
from ...models.batch_response import BatchResponse
from ...models.error_response import ErrorResponse
from ...types import Response


def _get_kwargs(
    *,
    body: BatchRequestWithColumns | BatchRequestWithDesignColumns | BatchRequestWithItems,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/batch",
    }

    if isinstance(body, BatchRequestWithItems):
        _kwargs["json"] = body.to_dict()
    elif isinstance(body, BatchRequestWithColumns):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> BatchResponse | ErrorResponse | None:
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


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[BatchResponse | ErrorResponse]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: BatchRequestWithColumns | BatchRequestWithDesignColumns | BatchRequestWithItems,
) -> Response[BatchResponse | ErrorResponse]:
    """Many analyses in one request

     `items`: results in request order, each shaped like the single-analysis response; an
    invalid item carries its own `error` (field, value, rule) and the others are unaffected.
    `columns` / `design_columns`: one array per field in, one array per output field out
    (plc only; the fast path for 10^5 designs).

    Arrow IPC (`application/vnd.apache.arrow.stream`): the columnar form may be sent as an
    Arrow stream instead of JSON, one column per array (any design key makes it
    `design_columns`, else `columns`; schema metadata `analysis`, default plc), with the same
    rules and the same 422 bodies. `Accept: application/vnd.apache.arrow.stream` returns the
    result as an Arrow stream (output columns with dotted names such as `closed_forms.eq7`,
    non-finite values as nulls; schema metadata `gear_rattle.version`, `gear_rattle.analysis`,
    `gear_rattle.form`, `gear_rattle.count`, `gear_rattle.failed`), from either body.

    Args:
        body (BatchRequestWithColumns | BatchRequestWithDesignColumns | BatchRequestWithItems):
            Many analyses in one request: exactly one of `items` (each shaped like one analysis
            request),
            `columns` (models as arrays) or `design_columns` (designs as arrays; plc only).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[BatchResponse | ErrorResponse]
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
    body: BatchRequestWithColumns | BatchRequestWithDesignColumns | BatchRequestWithItems,
) -> BatchResponse | ErrorResponse | None:
    """Many analyses in one request

     `items`: results in request order, each shaped like the single-analysis response; an
    invalid item carries its own `error` (field, value, rule) and the others are unaffected.
    `columns` / `design_columns`: one array per field in, one array per output field out
    (plc only; the fast path for 10^5 designs).

    Arrow IPC (`application/vnd.apache.arrow.stream`): the columnar form may be sent as an
    Arrow stream instead of JSON, one column per array (any design key makes it
    `design_columns`, else `columns`; schema metadata `analysis`, default plc), with the same
    rules and the same 422 bodies. `Accept: application/vnd.apache.arrow.stream` returns the
    result as an Arrow stream (output columns with dotted names such as `closed_forms.eq7`,
    non-finite values as nulls; schema metadata `gear_rattle.version`, `gear_rattle.analysis`,
    `gear_rattle.form`, `gear_rattle.count`, `gear_rattle.failed`), from either body.

    Args:
        body (BatchRequestWithColumns | BatchRequestWithDesignColumns | BatchRequestWithItems):
            Many analyses in one request: exactly one of `items` (each shaped like one analysis
            request),
            `columns` (models as arrays) or `design_columns` (designs as arrays; plc only).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        BatchResponse | ErrorResponse
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: BatchRequestWithColumns | BatchRequestWithDesignColumns | BatchRequestWithItems,
) -> Response[BatchResponse | ErrorResponse]:
    """Many analyses in one request

     `items`: results in request order, each shaped like the single-analysis response; an
    invalid item carries its own `error` (field, value, rule) and the others are unaffected.
    `columns` / `design_columns`: one array per field in, one array per output field out
    (plc only; the fast path for 10^5 designs).

    Arrow IPC (`application/vnd.apache.arrow.stream`): the columnar form may be sent as an
    Arrow stream instead of JSON, one column per array (any design key makes it
    `design_columns`, else `columns`; schema metadata `analysis`, default plc), with the same
    rules and the same 422 bodies. `Accept: application/vnd.apache.arrow.stream` returns the
    result as an Arrow stream (output columns with dotted names such as `closed_forms.eq7`,
    non-finite values as nulls; schema metadata `gear_rattle.version`, `gear_rattle.analysis`,
    `gear_rattle.form`, `gear_rattle.count`, `gear_rattle.failed`), from either body.

    Args:
        body (BatchRequestWithColumns | BatchRequestWithDesignColumns | BatchRequestWithItems):
            Many analyses in one request: exactly one of `items` (each shaped like one analysis
            request),
            `columns` (models as arrays) or `design_columns` (designs as arrays; plc only).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[BatchResponse | ErrorResponse]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: BatchRequestWithColumns | BatchRequestWithDesignColumns | BatchRequestWithItems,
) -> BatchResponse | ErrorResponse | None:
    """Many analyses in one request

     `items`: results in request order, each shaped like the single-analysis response; an
    invalid item carries its own `error` (field, value, rule) and the others are unaffected.
    `columns` / `design_columns`: one array per field in, one array per output field out
    (plc only; the fast path for 10^5 designs).

    Arrow IPC (`application/vnd.apache.arrow.stream`): the columnar form may be sent as an
    Arrow stream instead of JSON, one column per array (any design key makes it
    `design_columns`, else `columns`; schema metadata `analysis`, default plc), with the same
    rules and the same 422 bodies. `Accept: application/vnd.apache.arrow.stream` returns the
    result as an Arrow stream (output columns with dotted names such as `closed_forms.eq7`,
    non-finite values as nulls; schema metadata `gear_rattle.version`, `gear_rattle.analysis`,
    `gear_rattle.form`, `gear_rattle.count`, `gear_rattle.failed`), from either body.

    Args:
        body (BatchRequestWithColumns | BatchRequestWithDesignColumns | BatchRequestWithItems):
            Many analyses in one request: exactly one of `items` (each shaped like one analysis
            request),
            `columns` (models as arrays) or `design_columns` (designs as arrays; plc only).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        BatchResponse | ErrorResponse
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
