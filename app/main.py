"""The FastAPI application: ``uvicorn app.main:app``.

Routers plug in through :data:`ROUTERS`: a new resource is one module in app/routes with an
``APIRouter`` called ``router`` and one line here.
"""

from __future__ import annotations

from fastapi import FastAPI
from fastapi.middleware.cors import CORSMiddleware

from . import __version__, errors, spec
from .middleware import BodyLimitMiddleware
from .routes import analyses, batch, health
from .settings import Settings, get_settings

ROUTERS = [
    health.router,
    analyses.router,
    batch.router,
    __import__("app.routes.optimise", fromlist=["router"]).router,
    __import__("app.routes.plots", fromlist=["router"]).router,
    __import__("app.routes.web", fromlist=["router"]).router,
    __import__("app.routes.docs", fromlist=["router"]).router,
    __import__("app.routes.simulate", fromlist=["router"]).router,
    __import__("app.routes.downloads", fromlist=["router"]).router,
    __import__("app.routes.jobs", fromlist=["router"]).router,
    __import__("app.routes.envelope", fromlist=["router"]).router,
    __import__("app.routes.plots_envelope", fromlist=["router"]).router,
    __import__("app.routes.continuation", fromlist=["router"]).router,
    __import__("app.routes.plots_boundaries", fromlist=["router"]).router,
    __import__("app.routes.boundaries", fromlist=["router"]).router,
]

TAGS = [
    {"name": "service", "description": "Liveness."},
    {"name": "analyses", "description": "One pump per request: silent margin, rattle orbits, report."},
    {"name": "batch", "description": "Many pumps per request, vectorised."},
    {"name": "envelope", "description": "The silent margin over a speed range and over production."},
    {"name": "boundaries", "description": "Design-space boundaries: every event along one parameter "
                                          "(found from its own defining condition), orbit branches "
                                          "followed through a parameter range, and boundaries "
                                          "traced over two parameters."},
    {"name": "plots", "description": "Figures (PNG or SVG): existence diagram, time series, "
                                     "basins, sweep heat map."},
]

DESCRIPTION = """\
Gear rattle in Roots-blower vacuum pumps (Mason, Homer, Wilson): does a pump design have a
silent operating state, by how much margin, and which rattle orbits coexist with it?

Describe a pump either by its `design` (SI units) or by its non-dimensional `model`; every
response echoes the `model` used and which reduction of the two-shaft equations is exact.
Units are given in square brackets, `[-]` for pure numbers. No response carries NaN or
Infinity: a quantity that is not defined (or is unbounded) is `null`.
"""


def create_app(settings: Settings | None = None) -> FastAPI:
    """Build the app; ``settings`` defaults to the environment (GEAR_RATTLE_*)."""
    settings = settings or get_settings()
    # /docs and /redoc are served from local assets by app/routes/docs.py (no CDN)
    app = FastAPI(title="gear-rattle", version=__version__, description=DESCRIPTION,
                  openapi_tags=TAGS, docs_url=None, redoc_url=None)
    app.dependency_overrides[get_settings] = lambda: settings
    errors.install(app)
    spec.install(app)
    for router in ROUTERS:
        app.include_router(router)
    # the last added is outermost: CORS wraps the body limit, so a 413 still carries CORS headers
    app.add_middleware(BodyLimitMiddleware, max_bytes=settings.max_body_bytes,
                       large_bytes=settings.offload_body_bytes,
                       max_large=settings.max_large_bodies,
                       large_wait=settings.large_body_wait_seconds,
                       idle_timeout=settings.body_idle_timeout_seconds,
                       read_timeout=settings.body_read_timeout_seconds)
    if settings.cors_origins:
        app.add_middleware(CORSMiddleware, allow_origins=settings.cors_origins,
                           allow_methods=["GET", "POST", "DELETE"], allow_headers=["*"])
    app.state.settings = settings
    return app


app = create_app()
