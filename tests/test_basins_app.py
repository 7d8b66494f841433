"""Basins over HTTP (issue 13, item 3): the basin figure of a silent pump shows its silent basin,
a finished basins job is drawn by `job_id` (owned by its API key like every job route), and
`unsettled` is what the service says about a start it could not identify."""

from __future__ import annotations

import io
import time

import numpy as np
import pytest
from fastapi.testclient import TestClient
from PIL import Image

from app import plots
from app.main import create_app
from app.settings import Settings
from solver.model import Model
from solver.simulate import basins

SILENT = {"delta": 1e-2, "kappa": 1e3, "beta": 1e-2, "epsilon": 1e-5}
COEXISTING = {"delta": 1e-2, "kappa": 1e3, "beta": 1e-2, "epsilon": 1e-3}
PLC_RGB = np.array([0x56, 0xB4, 0xE9])       # the first basin colour: PLC's
UNSETTLED_RGB = np.array([0xDD, 0xDD, 0xDD])


@pytest.fixture
def make(tmp_path):
    clients = []

    def _make(**overrides) -> TestClient:
        c = TestClient(create_app(Settings(db_path=str(tmp_path / "jobs.sqlite3"), **overrides)))
        c.__enter__()
        clients.append(c)
        return c

    yield _make
    for c in clients:
        c.__exit__(None, None, None)


def _rgb(content: bytes) -> np.ndarray:
    img = Image.open(io.BytesIO(content))
    assert img.format == "PNG"
    return np.asarray(img.convert("RGB")).reshape(-1, 3).astype(int)


def _share(rgb: np.ndarray, colour: np.ndarray) -> float:
    return float(np.mean(np.all(np.abs(rgb - colour) <= 2, axis=1)))


def _wait(c, job_id, headers=None, timeout=120.0) -> dict:
    t0 = time.time()
    while time.time() - t0 < timeout:
        job = c.get(f"/v1/jobs/{job_id}", headers=headers).json()
        if job["status"] in ("done", "failed", "cancelled"):
            return job
        time.sleep(0.05)
    raise AssertionError(f"job {job_id} not finished: {job}")


def test_silent_pump_figure_shows_its_silent_basin(make):
    """With the figure's default budget (2000 revolutions per start) every start of the silent
    pump is proven PLC: the map is one PLC region, no start unsettled; the old 60 + 20
    revolutions leave all of them unsettled (grey), never `other`."""
    data = plots.basin_data(Model(**SILENT), 8, 8, 20, 1980)
    assert data.counts == {"PLC": 64} and data.revolutions == 2000
    c = make()
    r = c.post("/v1/plots/basins", json={"model": SILENT})
    assert r.status_code == 200 and r.headers["content-type"] == "image/png"
    rgb = _rgb(r.content)
    assert _share(rgb, PLC_RGB) > 0.3 and _share(rgb, UNSETTLED_RGB) < 0.01
    short = c.post("/v1/plots/basins", json={"model": SILENT, "periods": 20,
                                              "transient_periods": 60})
    assert short.status_code == 200
    rgb = _rgb(short.content)
    assert _share(rgb, UNSETTLED_RGB) > 0.3 and _share(rgb, PLC_RGB) < 0.01


def test_basin_figure_work_cap_and_choice_of_source(make):
    c = make()
    r = c.post("/v1/plots/basins", json={"model": SILENT, "n_phi": 12, "n_psi": 12,
                                          "transient_periods": 5000})
    assert r.status_code == 422
    (d,) = r.json()["detail"]
    assert d["field"] == "transient_periods" and d["value"] == 5000 and "640000" in d["rule"]
    r = c.post("/v1/plots/basins", json={"model": SILENT, "job_id": "j_1"})
    assert r.status_code == 422 and "exactly one of 'design', 'model' or 'job_id'" in r.text
    assert c.post("/v1/plots/basins", json={}).status_code == 422
    r = c.post("/v1/plots/basins", json={"job_id": "j_no such"})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "job_id"
    assert c.post("/v1/plots/basins", json={"job_id": "j_0123456789abcdef"}).status_code == 404


def test_finished_basins_job_is_drawn_by_job_id_for_its_owner_only(make):
    """A basins job's rows are the solver's map (each start identified as in basins()), the
    figure of the job is drawn from them, and only the key that created the job can draw it;
    an unfinished or non-basins job is a 422 naming job_id."""
    c = make(api_keys=["alice-key", "bob-key"])
    alice, bob = {"X-API-Key": "alice-key"}, {"X-API-Key": "bob-key"}
    spec = {"kind": "basins", "model": COEXISTING, "n_phi": 5, "n_psi": 4, "periods": 50,
            "transient_periods": 2950}
    job = c.post("/v1/jobs", json=spec, headers=alice).json()
    assert _wait(c, job["id"], alice)["status"] == "done"
    rows = c.get(f"/v1/jobs/{job['id']}/results", headers=alice).json()["results"]
    direct = basins(Model(**COEXISTING), n_phi=5, n_psi=4, periods=50, transient_periods=2950)
    assert [r["types"] for r in rows] == direct.types.astype(str).tolist()
    ident = np.array([[np.nan if x is None else x for x in r["identified_at"]] for r in rows])
    np.testing.assert_array_equal(ident, direct.identified_at)
    assert "PLC" in direct.counts and any(k.startswith("P(") for k in direct.counts)
    r = c.post("/v1/plots/basins", json={"job_id": job["id"]}, headers=alice)
    assert r.status_code == 200 and r.headers["content-type"] == "image/png"
    assert _share(_rgb(r.content), PLC_RGB) > 0.05
    data = plots.basin_data_from_job({**spec, "phi_range": [-1e-2, 1e-2],
                                      "model_used": {"beta": 1e-2}}, rows)
    assert data.types.tolist() == direct.types.astype(str).tolist()
    assert data.revolutions == 3000 and data.basin_stability == direct.basin_stability
    assert c.post("/v1/plots/basins", json={"job_id": job["id"]}, headers=bob).status_code == 404
    assert c.post("/v1/plots/basins", json={"job_id": job["id"]}).status_code == 401
    sweep = c.post("/v1/jobs", headers=alice, json={
        "kind": "sweep", "base": {"model": COEXISTING}, "analysis": "plc",
        "axes": {"epsilon": {"values": [1e-4, 2e-4]}}}).json()
    r = c.post("/v1/plots/basins", json={"job_id": sweep["id"]}, headers=alice)
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "job_id"
    assert "sweep job" in r.json()["detail"][0]["rule"]


def test_simulate_reports_unsettled_not_other(make):
    """The example pump (report verdict silent) keeps rattling without repeating from starts in
    the band (seen for 4e4 revolutions, README science notes): POST /v1/simulate calls its
    window `unsettled`, not `other`; the silent state itself is PLC."""
    c = make()
    model = {"delta": 1e-4, "kappa": 1e3, "beta": 1e-4, "epsilon": 2e-5, "eta": 0.2}
    r = c.post("/v1/simulate", json={"model": model, "stiffness": "impact",
                                      "initial": {"phi": 0.0, "psi": 0.0}, "periods": 50,
                                      "transient_periods": 200, "points": 2})
    assert r.status_code == 200
    att = r.json()["attractor"]
    assert att["type"] == "unsettled" and att["m"] is None and att["impacts_per_revolution"] > 0.5
    r = c.post("/v1/simulate", json={"model": model, "periods": 5, "points": 2})
    assert r.json()["attractor"]["type"] == "PLC"


def test_basin_colours_keep_plc_apart():
    """PLC's colour is never given to a rattle attractor, unsettled is grey, and 22 periodic
    attractors get 22 different colours (a 40 x 40 map of the coexisting pump has 12)."""
    kinds = ["PLC"] + [f"P({m},{n},0)" for m in range(1, 10) for n in range(1, 4)] + ["unsettled"]
    cols = plots._basin_colours(kinds)
    assert cols[0] == "#56B4E9" and cols[-1] == "#DDDDDD"
    assert len(set(cols[1:23])) == 22 and "#56B4E9" not in cols[1:]
