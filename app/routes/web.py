"""GET /: the design explorer, a static page (app/static) that calls the JSON API from the browser.

No build step: plain HTML, CSS and JavaScript served as files. Not part of the OpenAPI spec.
"""

from __future__ import annotations

from pathlib import Path

from fastapi import APIRouter, HTTPException
from fastapi.responses import FileResponse

STATIC = Path(__file__).resolve().parent.parent / "static"
MEDIA = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
         ".css": "text/css; charset=utf-8", ".svg": "image/svg+xml"}

router = APIRouter(include_in_schema=False)


@router.get("/")
def index() -> FileResponse:
    return FileResponse(STATIC / "index.html", media_type=MEDIA[".html"])


@router.get("/static/{name}")
def static_file(name: str) -> FileResponse:
    path = STATIC / name
    # only the flat files shipped in app/static (no traversal, no directories)
    if "/" in name or "\\" in name or name.startswith(".") or not path.is_file() \
            or path.suffix not in MEDIA:
        raise HTTPException(404, f"no static file {name!r}")
    return FileResponse(path, media_type=MEDIA[path.suffix])
