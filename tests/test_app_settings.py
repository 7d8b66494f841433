"""Settings come from GEAR_RATTLE_* environment variables, with embedded defaults."""

from __future__ import annotations

import pytest

from app.main import create_app
from app.settings import Settings


def test_defaults_serve_on_localhost_8000(monkeypatch):
    monkeypatch.delenv("GEAR_RATTLE_DB_PATH", raising=False)  # tests/conftest.py sets it
    s = Settings(_env_file=None)
    assert (s.host, s.port) == ("127.0.0.1", 8000)
    assert s.max_batch_items == 10_000 and s.max_m_max == 20 and s.cors_origins == []
    assert s.db_path == "gear_rattle.sqlite3" and s.dask_address is None and s.api_keys == []


def test_environment_overrides(monkeypatch):
    monkeypatch.setenv("GEAR_RATTLE_PORT", "9001")
    monkeypatch.setenv("GEAR_RATTLE_MAX_BATCH_ITEMS", "7")
    monkeypatch.setenv("GEAR_RATTLE_CORS_ORIGINS", "https://a.example, https://b.example")
    monkeypatch.setenv("GEAR_RATTLE_API_KEYS", '["k1", "k2"]')
    monkeypatch.setenv("GEAR_RATTLE_DASK_ADDRESS", "tcp://scheduler:8786")
    s = Settings()
    assert s.port == 9001 and s.max_batch_items == 7
    assert s.cors_origins == ["https://a.example", "https://b.example"]
    assert s.api_keys == ["k1", "k2"] and s.dask_address == "tcp://scheduler:8786"


def test_m_max_setting_cannot_exceed_the_published_limit():
    with pytest.raises(ValueError):
        Settings(max_m_max=21)


def test_cors_origins_are_honoured():
    from fastapi.testclient import TestClient

    c = TestClient(create_app(Settings(cors_origins=["https://cad.example"])))
    r = c.options("/v1/plc", headers={"Origin": "https://cad.example",
                                      "Access-Control-Request-Method": "POST"})
    assert r.headers["access-control-allow-origin"] == "https://cad.example"
    r = c.get("/healthz", headers={"Origin": "https://evil.example"})
    assert "access-control-allow-origin" not in r.headers


def test_oversized_body_413_still_carries_cors_headers():
    from fastapi.testclient import TestClient

    c = TestClient(create_app(Settings(cors_origins=["https://cad.example"], max_body_bytes=1024)))
    r = c.post("/v1/plc", content=b"{" + b" " * 2000 + b"}",
               headers={"Origin": "https://cad.example", "content-type": "application/json"})
    assert r.status_code == 413
    assert r.headers["access-control-allow-origin"] == "https://cad.example"
