from http import HTTPStatus
from io import BytesIO
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.envelope_plot_request import EnvelopePlotRequest
from ...models.error_response import ErrorResponse
from ...models.plot_envelope_format_type_0 import PlotEnvelopeFormatType0
from ...types import UNSET, File, Response, Unset


def _get_kwargs(
    *,
    body: EnvelopePlotRequest,
    format_: None | PlotEnvelopeFormatType0 | Unset = UNSET,
    accept: None | str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(accept, Unset):
        headers["accept"] = accept

    params: dict[str, Any] = {}

    json_format_: None | str | Unset
    if isinstance(format_, Unset):
        json_format_ = UNSET
    elif isinstance(format_, PlotEnvelopeFormatType0):
        json_format_ = format_.value
    else:
        json_format_ = format_
    params["format"] = json_format_

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/plots/envelope",
        "params": params,
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorResponse | File | None:
    if response.status_code == 200:
        response_200 = File(payload=BytesIO(response.content))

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
) -> Response[ErrorResponse | File]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: EnvelopePlotRequest,
    format_: None | PlotEnvelopeFormatType0 | Unset = UNSET,
    accept: None | str | Unset = UNSET,
) -> Response[ErrorResponse | File]:
    """Margin against speed with the rattle speeds

     The margin (log axis) against speed: margin = 1, the rattle intervals shaded, the exact
    worst point and the given run-up / run-down jumps marked; with `coexistence`, the speeds
    where a stable rattle orbit coexists with the silent state hatched. `X-Pump-Point`: the
    worst point.

    Args:
        format_ (None | PlotEnvelopeFormatType0 | Unset): Image format; overrides the Accept
            header. Default png.
        accept (None | str | Unset): image/png or image/svg+xml (used when `format` is not given).
        body (EnvelopePlotRequest): The margin against speed, rattle intervals shaded, the exact
            worst point and the given
            jumps marked.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | File]
    """

    kwargs = _get_kwargs(
        body=body,
        format_=format_,
        accept=accept,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient | Client,
    body: EnvelopePlotRequest,
    format_: None | PlotEnvelopeFormatType0 | Unset = UNSET,
    accept: None | str | Unset = UNSET,
) -> ErrorResponse | File | None:
    """Margin against speed with the rattle speeds

     The margin (log axis) against speed: margin = 1, the rattle intervals shaded, the exact
    worst point and the given run-up / run-down jumps marked; with `coexistence`, the speeds
    where a stable rattle orbit coexists with the silent state hatched. `X-Pump-Point`: the
    worst point.

    Args:
        format_ (None | PlotEnvelopeFormatType0 | Unset): Image format; overrides the Accept
            header. Default png.
        accept (None | str | Unset): image/png or image/svg+xml (used when `format` is not given).
        body (EnvelopePlotRequest): The margin against speed, rattle intervals shaded, the exact
            worst point and the given
            jumps marked.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | File
    """

    return sync_detailed(
        client=client,
        body=body,
        format_=format_,
        accept=accept,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: EnvelopePlotRequest,
    format_: None | PlotEnvelopeFormatType0 | Unset = UNSET,
    accept: None | str | Unset = UNSET,
) -> Response[ErrorResponse | File]:
    """Margin against speed with the rattle speeds

     The margin (log axis) against speed: margin = 1, the rattle intervals shaded, the exact
    worst point and the given run-up / run-down jumps marked; with `coexistence`, the speeds
    where a stable rattle orbit coexists with the silent state hatched. `X-Pump-Point`: the
    worst point.

    Args:
        format_ (None | PlotEnvelopeFormatType0 | Unset): Image format; overrides the Accept
            header. Default png.
        accept (None | str | Unset): image/png or image/svg+xml (used when `format` is not given).
        body (EnvelopePlotRequest): The margin against speed, rattle intervals shaded, the exact
            worst point and the given
            jumps marked.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorResponse | File]
    """

    kwargs = _get_kwargs(
        body=body,
        format_=format_,
        accept=accept,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: EnvelopePlotRequest,
    format_: None | PlotEnvelopeFormatType0 | Unset = UNSET,
    accept: None | str | Unset = UNSET,
) -> ErrorResponse | File | None:
    """Margin against speed with the rattle speeds

     The margin (log axis) against speed: margin = 1, the rattle intervals shaded, the exact
    worst point and the given run-up / run-down jumps marked; with `coexistence`, the speeds
    where a stable rattle orbit coexists with the silent state hatched. `X-Pump-Point`: the
    worst point.

    Args:
        format_ (None | PlotEnvelopeFormatType0 | Unset): Image format; overrides the Accept
            header. Default png.
        accept (None | str | Unset): image/png or image/svg+xml (used when `format` is not given).
        body (EnvelopePlotRequest): The margin against speed, rattle intervals shaded, the exact
            worst point and the given
            jumps marked.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorResponse | File
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
            format_=format_,
            accept=accept,
        )
    ).parsed
