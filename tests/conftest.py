"""Shared fixtures of the service tests (tests/test_app_*.py)."""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx
import pytest
from fastapi.testclient import TestClient

REPO = Path(__file__).resolve().parent.parent

# Apps built with default settings (and live servers, which inherit the environment) keep their
# job store in a temporary directory, not in the checkout's working directory, where a store
# left by one run would be resumed by the next.
_STORE_DIR = tempfile.mkdtemp(prefix="gear-rattle-tests-")
os.environ.setdefault("GEAR_RATTLE_DB_PATH", os.path.join(_STORE_DIR, "gear_rattle.sqlite3"))


def pytest_sessionfinish(session, exitstatus):
    shutil.rmtree(_STORE_DIR, ignore_errors=True)


@pytest.fixture
def design() -> dict:
    """A typical pump: eta = 0.2, equal drags (2-dof reduction), silent with margin ~1.6."""
    from app.schemas import EXAMPLE_DESIGN

    return dict(EXAMPLE_DESIGN)


@pytest.fixture
def model() -> dict:
    from app.schemas import EXAMPLE_MODEL

    return dict(EXAMPLE_MODEL)


def make_client(**overrides) -> TestClient:
    """In-process client; imports app lazily so that solver tests never depend on it."""
    from app.main import create_app
    from app.settings import Settings

    return TestClient(create_app(Settings(**overrides)), raise_server_exceptions=True)


@pytest.fixture
def client() -> TestClient:
    """In-process client of an app with the embedded default settings."""
    with make_client() as c:
        yield c


@pytest.fixture
def small_client() -> TestClient:
    """An app with small limits, for the 413/422 size tests."""
    with make_client(max_body_bytes=4096, max_batch_items=3, max_batch_orbit_items=2,
                     max_columnar_rows=5, max_m_max=6) as c:
        yield c


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="session")
def live_server():
    """A real uvicorn on a free port (subprocess); yields its base URL, killed at the end."""
    port = free_port()
    env = {**os.environ, "GEAR_RATTLE_PORT": str(port)}
    proc = subprocess.Popen(
        [sys.executable, "-m", "uvicorn", "app.main:app", "--host", "127.0.0.1",
         "--port", str(port), "--log-level", "warning"],
        cwd=REPO, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    url = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 60
        while True:
            if proc.poll() is not None:
                raise RuntimeError(f"uvicorn exited: {proc.stderr.read().decode()[-2000:]}")
            try:
                if httpx.get(url + "/healthz", timeout=1).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            if time.monotonic() > deadline:
                raise RuntimeError("uvicorn did not answer /healthz within 60 s")
            time.sleep(0.1)
        yield url
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
