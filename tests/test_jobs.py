"""/v1/jobs in process (TestClient, local process pool): lifecycle, progress, cancel, results
equal to the single-analysis responses and to direct solver calls, limits, bad specs, API keys,
NDJSON, sweep sampling and summaries."""

from __future__ import annotations

import time

import numpy as np
import orjson
import pytest
from fastapi.testclient import TestClient

from app.jobs import plan
from app.main import create_app
from app.schemas import EXAMPLE_DESIGN, EXAMPLE_MODEL
from app.settings import Settings
from solver.model import Design
from solver.plc import analyse_plc

FINAL = ("done", "failed", "cancelled")


@pytest.fixture
def make(tmp_path):
    clients = []

    def _make(**overrides) -> TestClient:
        settings = Settings(db_path=str(tmp_path / "jobs.sqlite3"), **overrides)
        c = TestClient(create_app(settings))
        c.__enter__()
        clients.append(c)
        return c

    yield _make
    for c in clients:
        c.__exit__(None, None, None)


@pytest.fixture
def client(make) -> TestClient:
    return make()


def wait(c: TestClient, job_id: str, timeout: float = 60, headers=None) -> dict:
    t0 = time.time()
    while time.time() - t0 < timeout:
        job = c.get(f"/v1/jobs/{job_id}", headers=headers).json()
        if job["status"] in FINAL:
            return job
        time.sleep(0.02)
    raise AssertionError(f"job {job_id} not finished after {timeout} s: {job}")


def all_results(c: TestClient, job_id: str, headers=None) -> list[dict]:
    r = c.get(f"/v1/jobs/{job_id}/results", params={"format": "ndjson"}, headers=headers)
    assert r.status_code == 200 and r.headers["content-type"].startswith("application/x-ndjson")
    return [orjson.loads(line) for line in r.content.splitlines()]


SWEEP = {"kind": "sweep", "base": {"design": EXAMPLE_DESIGN},
         "axes": {"eccentricity": {"start": 1e-7, "stop": 3e-6, "num": 30},
                  "inertia_x": {"values": [0.04, 0.06, 0.08]}},
         "analysis": "plc"}


def test_batch_lifecycle_results_equal_single_responses(client):
    items = [{"design": EXAMPLE_DESIGN}, {"model": EXAMPLE_MODEL},
             {"model": {**EXAMPLE_MODEL, "delta": -1.0}}, "not an object",
             {"design": {**EXAMPLE_DESIGN, "eccentricity": 0.0}}]
    r = client.post("/v1/jobs", json={"kind": "batch", "analysis": "plc", "items": items})
    assert r.status_code == 202
    job = r.json()
    assert job["status"] in ("queued", "running") and job["progress"]["total"] == 5
    job = wait(client, job["id"])
    assert job["status"] == "done" and job["progress"]["done"] == 5 and job["failed_items"] == 2
    assert job["progress"]["eta_seconds"] == 0 and job["expires_at"] > job["finished_at"]
    results = client.get(f"/v1/jobs/{job['id']}/results").json()["results"]
    for item, res in zip(items, results):
        single = client.post("/v1/plc", json=item)
        if single.status_code == 200:
            assert res == single.json()
        else:
            assert res["error"]["field"] == single.json()["detail"][0]["field"].removeprefix("body.")
    assert [j["id"] for j in client.get("/v1/jobs").json()["jobs"]] == [job["id"]]


def test_rattle_batch_equals_single_route(client):
    items = [{"model": EXAMPLE_MODEL, "m_max": 1}, {"model": {**EXAMPLE_MODEL, "eta": 0.0},
                                                    "m_max": 2}, {"model": EXAMPLE_MODEL, "m_max": 0}]
    job = client.post("/v1/jobs", json={"kind": "batch", "analysis": "rattle", "items": items,
                                        "chunk_size": 1}).json()
    job = wait(client, job["id"])
    assert job["status"] == "done" and job["progress"]["chunks_total"] == 3
    results = all_results(client, job["id"])
    assert results[0] == client.post("/v1/rattle", json=items[0]).json()
    assert results[1] == client.post("/v1/rattle", json=items[1]).json()
    assert results[2]["error"]["field"] == "m_max"


def test_grid_sweep_equals_direct_solver_and_single_route(client):
    job = wait(client, client.post("/v1/jobs", json={**SWEEP, "chunk_size": 7}).json()["id"])
    assert job["status"] == "done" and job["progress"]["total"] == 90
    assert job["progress"]["chunks_total"] == 13
    rows = all_results(client, job["id"])
    assert [r["index"] for r in rows] == list(range(90))
    # grid order: axis order as given, last axis fastest
    ecc = np.repeat(np.linspace(1e-7, 3e-6, 30), 3)
    ix = np.tile([0.04, 0.06, 0.08], 30)
    assert [r["inputs"]["eccentricity"] for r in rows] == ecc.tolist()
    assert [r["inputs"]["inertia_x"] for r in rows] == ix.tolist()
    d = {k: np.full(90, v) for k, v in EXAMPLE_DESIGN.items()}
    d.update(eccentricity=ecc, inertia_x=ix)
    direct = analyse_plc(Design(**d).to_model())
    assert [r["result"]["epsilon_crit"] for r in rows] == direct.epsilon_crit.tolist()
    assert [r["result"]["silent"] for r in rows] == direct.silent.tolist()
    for k in (0, 41, 89):  # the whole single-analysis response, sample by sample
        body = {"design": {**EXAMPLE_DESIGN, "eccentricity": ecc[k], "inertia_x": ix[k]}}
        single = client.post("/v1/plc", json=body).json()
        assert rows[k]["result"].keys() == single.keys()
        for key, v in single.items():
            assert rows[k]["result"][key] == (pytest.approx(v, rel=1e-13, abs=0)
                                             if isinstance(v, float) else v), key


def test_progress_is_monotone_and_reaches_total(client):
    spec = {**SWEEP, "axes": {"eccentricity": {"start": 1e-7, "stop": 3e-6, "num": 400},
                              "speed_rpm": {"start": 1000.0, "stop": 6000.0, "num": 500}},
            "outputs": ["epsilon_crit"], "chunk_size": 1000}
    job_id = client.post("/v1/jobs", json=spec).json()["id"]
    seen, etas = [], []
    while True:
        job = client.get(f"/v1/jobs/{job_id}").json()
        seen.append(job["progress"]["done"])
        etas.append(job["progress"]["eta_seconds"])
        if job["status"] in FINAL:
            break
        time.sleep(0.01)
    assert job["status"] == "done"
    assert all(a <= b for a, b in zip(seen, seen[1:])) and seen[-1] == 200_000
    assert len(set(seen)) > 2, seen  # it was observed part-way
    assert job["progress"]["chunks_done"] == 200 and etas[-1] == 0
    assert any(e is not None and e > 0 for e in etas[:-1])


def test_cancel_stops_at_the_next_chunk(client):
    spec = {**SWEEP, "axes": {"eccentricity": {"start": 1e-7, "stop": 3e-6, "num": 1000},
                              "speed_rpm": {"start": 1000.0, "stop": 6000.0, "num": 1000}},
            "outputs": ["epsilon_crit"], "chunk_size": 500}
    job_id = client.post("/v1/jobs", json=spec).json()["id"]
    # until chunk 0 is stored: with 2 workers chunk 1 can be the first to finish, and results
    # are served as the finished prefix from item 0
    while client.get(f"/v1/jobs/{job_id}/results", params={"limit": 1}).json()["available"] == 0:
        time.sleep(0.01)
    r = client.delete(f"/v1/jobs/{job_id}")
    assert r.status_code == 200 and r.json()["status"] == "cancelled"
    done = r.json()["progress"]["done"]
    time.sleep(0.5)
    after = client.get(f"/v1/jobs/{job_id}").json()
    assert after["status"] == "cancelled" and after["progress"]["done"] == done < 1_000_000
    page = client.get(f"/v1/jobs/{job_id}/results", params={"limit": 10}).json()
    assert page["count"] == 10 and page["status"] == "cancelled"  # finished chunks stay readable
    # cancelling a finished job changes nothing; purge deletes it
    assert client.delete(f"/v1/jobs/{job_id}").json()["status"] == "cancelled"
    assert client.delete(f"/v1/jobs/{job_id}", params={"purge": True}).status_code == 200
    assert client.get(f"/v1/jobs/{job_id}").status_code == 404


def test_paging_and_ndjson_agree(client):
    job = wait(client, client.post("/v1/jobs", json={**SWEEP, "chunk_size": 8,
                                                     "outputs": ["margin"]}).json()["id"])
    pages, offset = [], 0
    while offset is not None:
        page = client.get(f"/v1/jobs/{job['id']}/results",
                          params={"offset": offset, "limit": 25}).json()
        assert page["total"] == 90 and page["available"] == 90
        pages += page["results"]
        offset = page["next_offset"]
    assert pages == all_results(client, job["id"])
    r = client.get(f"/v1/jobs/{job['id']}/results", headers={"Accept": "application/x-ndjson"},
                   params={"offset": 85})
    assert [orjson.loads(x)["index"] for x in r.content.splitlines()] == [85, 86, 87, 88, 89]
    assert set(pages[0]["result"]) == {"margin"}


def test_rows_read_in_slices_equal_whole_chunks(client, monkeypatch):
    from app.jobs import service, work

    job = wait(client, client.post("/v1/jobs", json={**SWEEP, "chunk_size": 40}).json()["id"])
    store = client.app.state.jobs.store
    reader = service.inputs_of(client.app.state.jobs, store.get(job["id"]))
    whole = [r for _, _, data in store.iter_chunks(job["id"]) for r in work.rows_of(data, reader)]
    assert [r["index"] for r in whole] == list(range(90))
    monkeypatch.setattr(service, "STREAM_ROWS", 7)  # NDJSON in slices across chunk borders
    assert all_results(client, job["id"]) == whole
    r = client.get(f"/v1/jobs/{job['id']}/results", params={"format": "ndjson", "offset": 33,
                                                           "limit": 45})
    assert [orjson.loads(x) for x in r.content.splitlines()] == whole[33:78]
    page = client.get(f"/v1/jobs/{job['id']}/results", params={"offset": 38, "limit": 5}).json()
    assert page["results"] == whole[38:43]  # across the border of chunks 0 and 1


def test_unknown_job_is_404(client):
    for method, path in (("get", "/v1/jobs/j_nope"), ("get", "/v1/jobs/j_nope/results"),
                         ("get", "/v1/jobs/j_nope/summary"), ("delete", "/v1/jobs/j_nope")):
        r = getattr(client, method)(path)
        assert r.status_code == 404, path
        assert r.json()["detail"][0]["rule"] == "no job 'j_nope'"


@pytest.mark.parametrize("spec, field, rule", [
    ({"kind": "sweep", "base": {"design": EXAMPLE_DESIGN}, "axes": {"delta": {"values": [1.0]}}},
     "axes.delta", "not a field of the base design"),
    ({"kind": "sweep", "base": {"design": EXAMPLE_DESIGN},
      "axes": {"inertia_x": {"start": -1.0, "stop": 1.0, "num": 3}}},
     "axes.inertia_x.start", "inertia_x must lie in"),
    ({"kind": "sweep", "base": {"model": EXAMPLE_MODEL},
      "axes": {"epsilon": {"start": 0.0, "stop": 1e-4, "num": 3, "scale": "log"}}},
     "axes.epsilon.start", "log-scaled axis"),
    ({"kind": "sweep", "base": {"model": EXAMPLE_MODEL},
      "axes": {"epsilon": {"start": 0.0, "stop": 1e-4}}}, "axes.epsilon.num", "needs 'num'"),
    ({"kind": "sweep", "base": {"model": EXAMPLE_MODEL}, "sampling": "lhs",
      "axes": {"epsilon": {"start": 0.0, "stop": 1e-4}}}, "samples", "required"),
    ({"kind": "sweep", "base": {"model": EXAMPLE_MODEL}, "outputs": ["verdict"],
      "axes": {"epsilon": {"values": [1e-5]}}}, "outputs.0", "not a response field of 'plc'"),
    ({"kind": "sweep", "base": {"model": EXAMPLE_MODEL}, "analysis": "rattle",
      "options": {"m_max": 99}, "axes": {"epsilon": {"values": [1e-5]}}}, "options.m_max",
     "less than or equal to 20"),
    ({"kind": "sweep", "base": {"model": EXAMPLE_MODEL}, "analysis": "optimise",
      "axes": {"epsilon": {"values": [1e-5]}}}, "base.model", "needs a base design"),
    ({"kind": "batch", "items": []}, "batch.items", "at least 1 item"),
    ({"kind": "nope", "items": [{}]}, "body", "using 'kind'"),
    ({"kind": "batch", "items": [{}], "bogus": 1}, "batch.bogus", "Extra inputs"),
    ({"kind": "basins", "model": EXAMPLE_MODEL, "phi_range": [-2.0, 1.0], "n_phi": 2, "n_psi": 2,
      "periods": 1, "transient_periods": 0}, "basins.phi_range.0", "greater than or equal to -1"),
])
def test_bad_spec_is_422_naming_field_value_and_rule(client, spec, field, rule):
    r = client.post("/v1/jobs", json=spec)
    assert r.status_code == 422, r.json()
    d = r.json()["detail"][0]
    assert d["field"] == field and rule in d["rule"] and "value" in d, d


def test_simulate_batch_equals_single_route(client):
    from app.jobs import analyses

    assert analyses.get("simulate") is not None
    items = [{"model": EXAMPLE_MODEL, "stiffness": "impact", "periods": 4, "points": 8},
             {"model": EXAMPLE_MODEL, "periods": 0}]
    job = wait(client, client.post("/v1/jobs", json={"kind": "batch", "analysis": "simulate",
                                                     "items": items}).json()["id"])
    results = all_results(client, job["id"])
    assert results[0] == client.post("/v1/simulate", json=items[0]).json()
    assert results[1]["error"]["field"] == "periods" and job["failed_items"] == 1


def test_limits_413_and_429(make):
    c = make(jobs_max_items=50, jobs_max_orbit_items=2, jobs_max_queued=1)
    r = c.post("/v1/jobs", json=SWEEP)  # 90 samples > 50
    assert r.status_code == 413 and r.json()["detail"][0]["field"] == "axes"
    r = c.post("/v1/jobs", json={"kind": "batch", "analysis": "rattle",
                                 "items": [{"model": EXAMPLE_MODEL}] * 3})
    assert r.status_code == 413 and "GEAR_RATTLE_JOBS_MAX_ORBIT_ITEMS" in r.json()["detail"][0]["rule"]
    r = c.post("/v1/jobs", json={**SWEEP, "sampling": "random", "samples": 51})
    assert r.status_code == 413 and r.json()["detail"][0]["field"] == "samples"
    big = {**SWEEP, "sampling": "random", "samples": 50, "chunk_size": 1}
    first = c.post("/v1/jobs", json=big)
    assert first.status_code == 202
    second = c.post("/v1/jobs", json=big)
    if c.get(f"/v1/jobs/{first.json()['id']}").json()["status"] in ("queued", "running"):
        assert second.status_code == 429 and second.json()["detail"][0]["value"] == 1


def test_an_invalid_spec_over_the_size_limit_gets_its_422_first(make):
    """A spec beyond the size limit that is invalid anyway is refused for what is wrong with it
    (422 naming the field), not with the 413 a client could cure by making it smaller."""
    c = make(jobs_max_items=50)
    r = c.post("/v1/jobs", json={**SWEEP, "options": {"m_max": 0}})  # 90 samples > 50
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "options.m_max"
    r = c.post("/v1/jobs", json={**SWEEP, "outputs": ["no_such_output"]})
    assert r.status_code == 422 and r.json()["detail"][0]["field"].startswith("outputs")
    r = c.post("/v1/jobs", json={"kind": "basins", "model": {**EXAMPLE_MODEL, "eta": 1.5},
                                 "n_phi": 1000, "n_psi": 1000})
    assert r.status_code == 422, r.text


def test_idempotency_key_returns_the_first_job(client):
    h = {"Idempotency-Key": "study-42"}
    a = client.post("/v1/jobs", json=SWEEP, headers=h)
    b = client.post("/v1/jobs", json=SWEEP, headers=h)
    assert a.status_code == 202 and b.status_code == 200 and a.json()["id"] == b.json()["id"]


def test_api_keys_isolate_jobs(make):
    c = make(api_keys=["alice-key", "bob-key"])
    alice, bob = {"X-API-Key": "alice-key"}, {"X-API-Key": "bob-key"}
    assert c.post("/v1/jobs", json=SWEEP).status_code == 401
    assert c.post("/v1/jobs", json=SWEEP, headers={"X-API-Key": "mallory"}).status_code == 401
    assert c.get("/v1/jobs").status_code == 401
    job = c.post("/v1/jobs", json=SWEEP, headers=alice).json()
    wait(c, job["id"], headers=alice)
    for path in ("", "/results", "/summary"):
        assert c.get(f"/v1/jobs/{job['id']}{path}", headers=bob).status_code == 404
        assert c.get(f"/v1/jobs/{job['id']}{path}", headers=alice).status_code == 200
    assert c.delete(f"/v1/jobs/{job['id']}", headers=bob).status_code == 404
    assert c.get("/v1/jobs", headers=bob).json()["count"] == 0
    assert [j["id"] for j in c.get("/v1/jobs", headers=alice).json()["jobs"]] == [job["id"]]
    assert c.post("/v1/plc", json={"model": EXAMPLE_MODEL}).status_code == 200  # analyses stay open


def test_retention_purges_finished_jobs(make):
    c = make(jobs_retention_days=1.0 / 86400)  # one second
    job = wait(c, c.post("/v1/jobs", json=SWEEP).json()["id"])
    assert job["expires_at"] == pytest.approx(job["finished_at"] + 1.0)
    t0 = time.time()
    while c.get(f"/v1/jobs/{job['id']}").status_code == 200:
        assert time.time() - t0 < 10, "not purged"
        time.sleep(0.1)
    assert c.get(f"/v1/jobs/{job['id']}/results").status_code == 404


# --------------------------------------------------------------------------------------------
# Sampling and summaries


def _resolved(sampling: str, n: int, seed: int = 3) -> dict:
    from app.jobs.specs import SweepJobSpec

    spec = SweepJobSpec.model_validate({
        "kind": "sweep", "base": {"model": EXAMPLE_MODEL}, "sampling": sampling, "samples": n,
        "seed": seed, "axes": {"epsilon": {"start": 1e-6, "stop": 1e-4, "scale": "log"},
                               "kappa": {"start": 100.0, "stop": 2000.0},
                               "eta": {"values": [-0.2, 0.0, 0.2]}}})
    return plan.resolve(spec, Settings())


@pytest.mark.parametrize("sampling", ["random", "lhs", "sobol"])
def test_random_samples_stay_in_bounds_and_are_reproducible(sampling):
    s = _resolved(sampling, 512)
    pts = plan.sweep_points(s)
    assert all(v.shape == (512,) for v in pts.values())
    assert np.all((pts["epsilon"] >= 1e-6) & (pts["epsilon"] <= 1e-4))
    assert np.all((pts["kappa"] >= 100.0) & (pts["kappa"] <= 2000.0))
    assert set(np.unique(pts["eta"])) <= {-0.2, 0.0, 0.2}
    again = plan.sweep_points(s, 100, 50)  # a chunk regenerates the same samples
    assert all(np.array_equal(again[k], pts[k][100:150]) for k in pts)
    if sampling == "lhs":  # one sample in each of the n strata of every axis (Latin hypercube)
        strata = np.floor((np.log10(pts["epsilon"]) + 6) / 2 * 512).astype(int)
        assert np.array_equal(np.sort(strata), np.arange(512))
    if sampling == "sobol":  # scrambled Sobol: 512 = 2^9 points fill the dyadic cells evenly
        k = np.floor((pts["kappa"] - 100.0) / 1900.0 * 16).astype(int)
        assert np.all(np.bincount(k, minlength=16) == 32)


def test_grid_size_is_the_product_of_the_axes(client):
    spec = {"kind": "sweep", "base": {"model": EXAMPLE_MODEL}, "axes": {
        "epsilon": {"start": 1e-6, "stop": 1e-4, "num": 7, "scale": "log"},
        "kappa": {"values": [100.0, 1000.0]}, "eta": {"start": -0.5, "stop": 0.5, "num": 5}}}
    job = client.post("/v1/jobs", json=spec).json()
    assert job["progress"]["total"] == 70 and job["seed"] is None
    rows = all_results(client, wait(client, job["id"])["id"])
    eps = sorted({r["inputs"]["epsilon"] for r in rows})
    assert eps == pytest.approx(np.geomspace(1e-6, 1e-4, 7).tolist(), rel=1e-15)
    assert len({tuple(r["inputs"].values()) for r in rows}) == 70


def test_random_sweep_echoes_its_seed(client):
    job = client.post("/v1/jobs", json={**SWEEP, "sampling": "lhs", "samples": 20}).json()
    assert isinstance(job["seed"], int)
    first = all_results(client, wait(client, job["id"])["id"])
    again = client.post("/v1/jobs", json={**SWEEP, "sampling": "lhs", "samples": 20,
                                          "seed": job["seed"]}).json()
    assert all_results(client, wait(client, again["id"])["id"]) == first


def test_summary_of_a_plc_grid(client):
    job = wait(client, client.post("/v1/jobs", json=SWEEP).json()["id"])
    s = client.get(f"/v1/jobs/{job['id']}/summary").json()
    rows = all_results(client, job["id"])
    silent = np.array([r["result"]["silent"] for r in rows])
    ec = np.array([r["result"]["epsilon_crit"] for r in rows])
    assert s["count"] == 90 and s["failed"] == 0
    assert s["fractions"] == {"silent": pytest.approx(silent.mean()), "coexisting": None,
                              "rattle": pytest.approx(1 - silent.mean())}
    assert s["epsilon_crit"]["min"] == ec.min() and s["epsilon_crit"]["max"] == ec.max()
    ix = {b["value"]: b for b in s["axes"][1]["bins"]}
    assert list(ix) == [0.04, 0.06, 0.08]
    for v, b in ix.items():
        sel = np.array([r["inputs"]["inertia_x"] == v for r in rows])
        assert b["count"] == 30 and b["fractions"]["silent"] == pytest.approx(silent[sel].mean())
        # epsilon_crit does not depend on the eccentricity: one value per inertia
        assert b["epsilon_crit"]["min"] == b["epsilon_crit"]["max"] == ec[sel][0]
    ecc_bins = s["axes"][0]["bins"]
    assert len(ecc_bins) == 30 and all(b["count"] == 3 for b in ecc_bins)
    # silent exactly below epsilon_crit: the small eccentricities are silent for every inertia
    assert ecc_bins[0]["fractions"]["silent"] == 1.0 and ecc_bins[-1]["fractions"]["rattle"] == 1.0


def test_summary_of_a_report_sweep_counts_verdicts(client):
    spec = {"kind": "sweep", "base": {"model": EXAMPLE_MODEL}, "analysis": "report",
            "options": {"m_max": 1}, "outputs": ["verdict", "epsilon_crit"],
            "axes": {"epsilon": {"values": [1e-6, 1e-4]}}, "chunk_size": 1}
    job = wait(client, client.post("/v1/jobs", json=spec).json()["id"])
    rows = all_results(client, job["id"])
    for r in rows:
        single = client.post("/v1/report", json={"model": {**EXAMPLE_MODEL,
                                                           "epsilon": r["inputs"]["epsilon"]},
                                                 "m_max": 1}).json()
        assert r["result"] == {"verdict": single["verdict"], "epsilon_crit": single["epsilon_crit"]}
    s = client.get(f"/v1/jobs/{job['id']}/summary").json()
    verdicts = [r["result"]["verdict"] for r in rows]
    assert s["fractions"] == {k: verdicts.count(k) / 2 for k in ("silent", "coexisting", "rattle")}
    assert [b["fractions"]["rattle"] for b in s["axes"][0]["bins"]] == \
        [float(v == "rattle") for v in verdicts]


def test_summary_of_a_random_sweep_bins_the_range(client):
    spec = {**SWEEP, "sampling": "random", "samples": 200, "seed": 1,
            "axes": {"eccentricity": {"start": 1e-7, "stop": 3e-6}}}
    job = wait(client, client.post("/v1/jobs", json=spec).json()["id"])
    s = client.get(f"/v1/jobs/{job['id']}/summary", params={"bins": 4}).json()
    bins = s["axes"][0]["bins"]
    assert len(bins) == 4 and sum(b["count"] for b in bins) == 200
    assert bins[0]["low"] == 1e-7 and bins[-1]["high"] == 3e-6
    assert client.get(f"/v1/jobs/{job['id']}/summary").status_code == 200
    batch = wait(client, client.post("/v1/jobs", json={"kind": "batch",
                                                       "items": [{"model": EXAMPLE_MODEL}]}).json()["id"])
    assert client.get(f"/v1/jobs/{batch['id']}/summary").status_code == 422


def test_basins_job_rows_equal_the_solver_grid(client):
    from solver.model import Model
    from solver.simulate import basins

    spec = {"kind": "basins", "model": EXAMPLE_MODEL, "n_phi": 4, "n_psi": 3, "periods": 4,
            "transient_periods": 20}
    job = wait(client, client.post("/v1/jobs", json=spec).json()["id"])
    assert job["status"] == "done" and job["progress"]["total"] == 3
    rows = all_results(client, job["id"])
    direct = basins(Model(**EXAMPLE_MODEL), n_phi=4, n_psi=3, periods=4, transient_periods=20)
    assert [r["psi"] for r in rows] == pytest.approx(direct.psi.tolist(), rel=1e-15)
    assert [r["types"] for r in rows] == direct.types.tolist()


def test_finite_stiffness_basins_job_rows_equal_the_solver_grid(client):
    """stiffness = finite runs the finite-stiffness model (its classes differ from the
    impacting model's on this grid: P(1,1,1) appears), row for row as the solver gives it;
    and its mesh-cycle cap is a 413 naming the grid."""
    from solver.model import Model
    from solver.simulate import basins

    model = {"delta": 0.02, "kappa": 1e3, "beta": 0.02, "epsilon": 2e-3}
    spec = {"kind": "basins", "model": model, "n_phi": 3, "n_psi": 2, "periods": 20,
            "transient_periods": 300, "stiffness": "finite"}
    job = wait(client, client.post("/v1/jobs", json=spec).json()["id"])
    assert job["status"] == "done", job
    rows = all_results(client, job["id"])
    direct = basins(Model(**model), n_phi=3, n_psi=2, periods=20, transient_periods=300,
                    stiffness="finite")
    impact = basins(Model(**model), n_phi=3, n_psi=2, periods=20, transient_periods=300)
    assert [r["types"] for r in rows] == direct.types.tolist()
    v = [r["max_impact_velocity"] for r in rows]
    assert v == direct.max_impact_velocity.tolist()
    assert not np.allclose(v, impact.max_impact_velocity, rtol=1e-3)  # another model indeed
    big = {**spec, "model": {**model, "kappa": 1e6}, "n_phi": 200, "n_psi": 200,
           "periods": 500, "transient_periods": 2000}
    r = client.post("/v1/jobs", json=big)
    assert r.status_code == 413 and "finite model" in r.json()["detail"][0]["rule"], r.text


def test_plc_chunk_solved_in_blocks_is_byte_identical_to_one_solver_call(monkeypatch):
    from app.jobs import work
    from app.jobs.specs import SweepJobSpec

    s = plan.resolve(SweepJobSpec.model_validate(SWEEP), Settings())
    args = ("plc", "design", s["base"], {}, None, {"grid": s, "start": 5, "count": 60}, 5,
            Settings())
    monkeypatch.setattr(work, "PLC_BLOCK", 7)  # 9 blocks, the last one ragged
    blocks, n, failed = work.sweep_chunk(*args)
    monkeypatch.setattr(work, "PLC_BLOCK", 10**6)
    whole, _, _ = work.sweep_chunk(*args)
    assert (n, failed) == (60, 0) and bytes(blocks) == bytes(whole)
    header, cols = work.decode_columns(bytes(blocks))
    pts = plan.sweep_points(s, 5, 60)
    d = {k: np.full(60, v) for k, v in EXAMPLE_DESIGN.items()}
    d.update(pts)
    res = analyse_plc(Design(**d).to_model())
    assert header["start"] == 5 and cols["epsilon_crit"].tolist() == res.epsilon_crit.tolist()
    assert cols["reduction"].tolist() == np.broadcast_to(res.reduction, (60,)).tolist()


def test_the_idle_runner_checkpoints_and_truncates_the_wal(make):
    """After a job the WAL holds its chunks; with no chunk in flight the runner checkpoints them
    into the database and truncates the WAL, and the results are still all there."""
    import os

    from app.jobs.store import IDLE_CHECKPOINT_BYTES

    c = make()
    sweep = {**SWEEP, "axes": {"eccentricity": {"start": 1e-7, "stop": 3e-6, "num": 400},
                               "speed_rpm": {"start": 1000.0, "stop": 6000.0, "num": 400}},
             "chunk_size": 40000}
    job = wait(c, c.post("/v1/jobs", json=sweep).json()["id"])
    assert job["status"] == "done"
    wal = c.app.state.jobs.store.path + "-wal"
    deadline = time.monotonic() + 10
    while os.path.getsize(wal) >= IDLE_CHECKPOINT_BYTES and time.monotonic() < deadline:
        time.sleep(0.05)
    assert os.path.getsize(wal) < IDLE_CHECKPOINT_BYTES
    rows = all_results(c, job["id"])
    assert len(rows) == 160000 and rows[-1]["result"]["epsilon_crit"] > 0


def test_a_store_with_small_pages_keeps_them(tmp_path):
    import sqlite3

    from app.jobs.store import CHECKPOINT_BYTES, PAGE_SIZE, JobStore

    old = str(tmp_path / "old.sqlite3")
    con = sqlite3.connect(old)
    con.execute("PRAGMA page_size=4096")
    con.execute("PRAGMA journal_mode=WAL")
    con.close()
    for path, page in ((old, 4096), (str(tmp_path / "new.sqlite3"), PAGE_SIZE)):
        store = JobStore(path)
        job_id, _ = store.create("", {"kind": "batch", "analysis": "plc", "total": 1}, 1)
        db = store._db()
        assert db.execute("PRAGMA page_size").fetchone()[0] == page
        assert db.execute("PRAGMA wal_autocheckpoint").fetchone()[0] == CHECKPOINT_BYTES // page
        assert store.get(job_id)["status"] == "queued"
        store.close()
