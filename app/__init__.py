"""gear-rattle service: FastAPI app, settings and CLI over the solver package."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("gear-rattle")
except PackageNotFoundError:  # running from a source tree that was never installed
    __version__ = "0.1.0"
