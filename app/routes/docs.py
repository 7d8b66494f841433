"""GET /docs (Swagger UI) and /redoc (ReDoc) from local assets: both pages work without internet.

FastAPI's own pages load Swagger UI and ReDoc from a CDN, so behind a firewall they stay blank.
The same pages are built here with FastAPI's HTML helpers, pointing at the JavaScript and CSS
that the maintained package ``fastapi-offline`` ships (Swagger UI: Apache-2.0, ReDoc: MIT, the
package: MIT), served from /docs-assets/. ReDoc is told not to fetch Google fonts.
Not part of the OpenAPI spec.
"""

from __future__ import annotations

from importlib.resources import files

from fastapi import APIRouter, HTTPException, Request
from fastapi.openapi.docs import (get_redoc_html, get_swagger_ui_html,
                                  get_swagger_ui_oauth2_redirect_html)
from fastapi.responses import FileResponse, HTMLResponse

ASSETS_URL = "/docs-assets"
ASSETS = {"swagger-ui-bundle.js": "text/javascript; charset=utf-8",
          "swagger-ui.css": "text/css; charset=utf-8",
          "redoc.standalone.js": "text/javascript; charset=utf-8",
          "favicon.png": "image/png"}
OAUTH2_REDIRECT = "/docs/oauth2-redirect"

router = APIRouter(include_in_schema=False)


def _asset_dir():
    return files("fastapi_offline") / "static"


def _url(request: Request, path: str) -> str:
    return f"{request.scope.get('root_path', '')}{path}"


@router.get("/docs")
def swagger_ui(request: Request) -> HTMLResponse:
    app = request.app
    return get_swagger_ui_html(
        openapi_url=_url(request, app.openapi_url), title=f"{app.title} - Swagger UI",
        oauth2_redirect_url=_url(request, OAUTH2_REDIRECT),
        swagger_js_url=_url(request, f"{ASSETS_URL}/swagger-ui-bundle.js"),
        swagger_css_url=_url(request, f"{ASSETS_URL}/swagger-ui.css"),
        swagger_favicon_url=_url(request, f"{ASSETS_URL}/favicon.png"),
        swagger_ui_parameters=app.swagger_ui_parameters)


@router.get(OAUTH2_REDIRECT)
def swagger_ui_redirect() -> HTMLResponse:
    return get_swagger_ui_oauth2_redirect_html()


@router.get("/redoc")
def redoc(request: Request) -> HTMLResponse:
    app = request.app
    return get_redoc_html(
        openapi_url=_url(request, app.openapi_url), title=f"{app.title} - ReDoc",
        redoc_js_url=_url(request, f"{ASSETS_URL}/redoc.standalone.js"),
        redoc_favicon_url=_url(request, f"{ASSETS_URL}/favicon.png"), with_google_fonts=False)


@router.get(ASSETS_URL + "/{name}")
def asset(name: str) -> FileResponse:
    if name not in ASSETS:  # only the four shipped files: no traversal
        raise HTTPException(404, f"no documentation asset {name!r}")
    return FileResponse(str(_asset_dir() / name), media_type=ASSETS[name],
                        headers={"cache-control": "public, max-age=86400"})
