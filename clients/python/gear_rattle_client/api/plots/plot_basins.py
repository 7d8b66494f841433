from http import HTTPStatus
from io import BytesIO
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.basin_plot_request_with_design import BasinPlotRequestWithDesign
from ...models.basin_plot_request_with_job_id import BasinPlotRequestWithJobId
from ...models.basin_plot_request_with_model import BasinPlotRequestWithModel
from ...models.error_response import ErrorResponse
from ...models.plot_basins_format_type_0 import PlotBasinsFormatType0
from ...types import UNSET, File, Response, Unset


def _get_kwargs(
    *,
    body: BasinPlotRequestWithDesign | BasinPlotRequestWithJobId | BasinPlotRequestWithModel,
    format_: None | PlotBasinsFormatType0 | Unset = UNSET,
    accept: None | str | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(accept, Unset):
        headers["accept"] = accept

    if not isinstance(x_api_key, Unset):
        headers["x-api-key"] = x_api_key

    params: dict[str, Any] = {}

    json_format_: None | str | Unset
    if isinstance(format_, Unset):
        json_format_ = UNSET
    elif isinstance(format_, PlotBasinsFormatType0):
        json_format_ = format_.value
    else:
        json_format_ = format_
    params["format"] = json_format_

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/plots/basins",
        "params": params,
    }

    if isinstance(body, BasinPlotRequestWithDesign):
        _kwargs["json"] = body.to_dict()
    elif isinstance(body, BasinPlotRequestWithModel):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorResponse | File | None:
    if response.status_code == 200:
        response_200 = File(payload=BytesIO(response.content))

        return response_200

    if response.status_code == 404:
        response_404 = ErrorResponse.from_dict(response.json())

        return response_404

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
    body: BasinPlotRequestWithDesign | BasinPlotRequestWithJobId | BasinPlotRequestWithModel,
    format_: None | PlotBasinsFormatType0 | Unset = UNSET,
    accept: None | str | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> Response[ErrorResponse | File]:
    """Basins of attraction

     Which attractor (silent PLC, P(m,n+,n-), or `unsettled`: not identified within the
    start's revolutions) each initial (Phi, Psi) at tau = 0 ends on, from
    solver.simulate.basins, one colour per attractor with its count of starts. Each start runs
    until identified, so a silent pump shows its silent basin once the revolutions cover its
    transients. A map of a `design` or `model` has the compute budget of one request (that of
    POST /v1/simulate): one that needs longer is a 422 naming `n_phi`; finer or longer maps are
    a basins job (POST /v1/jobs), drawn here with `job_id`.

    Args:
        format_ (None | PlotBasinsFormatType0 | Unset): Image format; overrides the Accept header.
            Default png.
        accept (None | str | Unset): image/png or image/svg+xml (used when `format` is not given).
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set), needed with
            `job_id`: a job is visible only to the key that created it.
        body (BasinPlotRequestWithDesign | BasinPlotRequestWithJobId | BasinPlotRequestWithModel):
            A basin-of-attraction map (impacting or finite-stiffness model) over initial (Phi, Psi):
            exactly one of `design`, `model` (the map is computed within the request's compute budget:
            at most 12 x 12 starts and 640000 start-revolutions) or `job_id` (a finished basins job of
            POST /v1/jobs, up to 200 x 200 starts, drawn as stored). Each start runs until its
            attractor is identified (proven PLC, or a periodic impact sequence) or its revolutions are
            spent (`unsettled`).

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
        x_api_key=x_api_key,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient | Client,
    body: BasinPlotRequestWithDesign | BasinPlotRequestWithJobId | BasinPlotRequestWithModel,
    format_: None | PlotBasinsFormatType0 | Unset = UNSET,
    accept: None | str | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> ErrorResponse | File | None:
    """Basins of attraction

     Which attractor (silent PLC, P(m,n+,n-), or `unsettled`: not identified within the
    start's revolutions) each initial (Phi, Psi) at tau = 0 ends on, from
    solver.simulate.basins, one colour per attractor with its count of starts. Each start runs
    until identified, so a silent pump shows its silent basin once the revolutions cover its
    transients. A map of a `design` or `model` has the compute budget of one request (that of
    POST /v1/simulate): one that needs longer is a 422 naming `n_phi`; finer or longer maps are
    a basins job (POST /v1/jobs), drawn here with `job_id`.

    Args:
        format_ (None | PlotBasinsFormatType0 | Unset): Image format; overrides the Accept header.
            Default png.
        accept (None | str | Unset): image/png or image/svg+xml (used when `format` is not given).
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set), needed with
            `job_id`: a job is visible only to the key that created it.
        body (BasinPlotRequestWithDesign | BasinPlotRequestWithJobId | BasinPlotRequestWithModel):
            A basin-of-attraction map (impacting or finite-stiffness model) over initial (Phi, Psi):
            exactly one of `design`, `model` (the map is computed within the request's compute budget:
            at most 12 x 12 starts and 640000 start-revolutions) or `job_id` (a finished basins job of
            POST /v1/jobs, up to 200 x 200 starts, drawn as stored). Each start runs until its
            attractor is identified (proven PLC, or a periodic impact sequence) or its revolutions are
            spent (`unsettled`).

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
        x_api_key=x_api_key,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: BasinPlotRequestWithDesign | BasinPlotRequestWithJobId | BasinPlotRequestWithModel,
    format_: None | PlotBasinsFormatType0 | Unset = UNSET,
    accept: None | str | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> Response[ErrorResponse | File]:
    """Basins of attraction

     Which attractor (silent PLC, P(m,n+,n-), or `unsettled`: not identified within the
    start's revolutions) each initial (Phi, Psi) at tau = 0 ends on, from
    solver.simulate.basins, one colour per attractor with its count of starts. Each start runs
    until identified, so a silent pump shows its silent basin once the revolutions cover its
    transients. A map of a `design` or `model` has the compute budget of one request (that of
    POST /v1/simulate): one that needs longer is a 422 naming `n_phi`; finer or longer maps are
    a basins job (POST /v1/jobs), drawn here with `job_id`.

    Args:
        format_ (None | PlotBasinsFormatType0 | Unset): Image format; overrides the Accept header.
            Default png.
        accept (None | str | Unset): image/png or image/svg+xml (used when `format` is not given).
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set), needed with
            `job_id`: a job is visible only to the key that created it.
        body (BasinPlotRequestWithDesign | BasinPlotRequestWithJobId | BasinPlotRequestWithModel):
            A basin-of-attraction map (impacting or finite-stiffness model) over initial (Phi, Psi):
            exactly one of `design`, `model` (the map is computed within the request's compute budget:
            at most 12 x 12 starts and 640000 start-revolutions) or `job_id` (a finished basins job of
            POST /v1/jobs, up to 200 x 200 starts, drawn as stored). Each start runs until its
            attractor is identified (proven PLC, or a periodic impact sequence) or its revolutions are
            spent (`unsettled`).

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
        x_api_key=x_api_key,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: BasinPlotRequestWithDesign | BasinPlotRequestWithJobId | BasinPlotRequestWithModel,
    format_: None | PlotBasinsFormatType0 | Unset = UNSET,
    accept: None | str | Unset = UNSET,
    x_api_key: None | str | Unset = UNSET,
) -> ErrorResponse | File | None:
    """Basins of attraction

     Which attractor (silent PLC, P(m,n+,n-), or `unsettled`: not identified within the
    start's revolutions) each initial (Phi, Psi) at tau = 0 ends on, from
    solver.simulate.basins, one colour per attractor with its count of starts. Each start runs
    until identified, so a silent pump shows its silent basin once the revolutions cover its
    transients. A map of a `design` or `model` has the compute budget of one request (that of
    POST /v1/simulate): one that needs longer is a 422 naming `n_phi`; finer or longer maps are
    a basins job (POST /v1/jobs), drawn here with `job_id`.

    Args:
        format_ (None | PlotBasinsFormatType0 | Unset): Image format; overrides the Accept header.
            Default png.
        accept (None | str | Unset): image/png or image/svg+xml (used when `format` is not given).
        x_api_key (None | str | Unset): API key (when GEAR_RATTLE_API_KEYS is set), needed with
            `job_id`: a job is visible only to the key that created it.
        body (BasinPlotRequestWithDesign | BasinPlotRequestWithJobId | BasinPlotRequestWithModel):
            A basin-of-attraction map (impacting or finite-stiffness model) over initial (Phi, Psi):
            exactly one of `design`, `model` (the map is computed within the request's compute budget:
            at most 12 x 12 starts and 640000 start-revolutions) or `job_id` (a finished basins job of
            POST /v1/jobs, up to 200 x 200 starts, drawn as stored). Each start runs until its
            attractor is identified (proven PLC, or a periodic impact sequence) or its revolutions are
            spent (`unsettled`).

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
            x_api_key=x_api_key,
        )
    ).parsed
