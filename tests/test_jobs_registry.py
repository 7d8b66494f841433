"""The app's layering (architecture: routes, CLI and jobs -> service -> schemas) and the one
registry of job analyses (app/jobs/analyses.py) that the job-spec schema and the plan read."""

from __future__ import annotations

import ast
import json
import time

import pytest
from conftest import REPO
from fastapi.testclient import TestClient

from app.jobs import analyses, plan
from app.main import create_app
from app.schemas import EXAMPLE_DESIGN
from app.settings import Settings

APP = REPO / "app"


def _imports(path) -> set[str]:
    """Every module a file imports, as absolute dotted names (relative imports resolved)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = ".".join(path.relative_to(REPO).with_suffix("").parts[:-1])
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parts = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*parts, base] if base else parts)
            out.add(base)
            out.update(f"{base}.{a.name}" for a in node.names)
    return out


def test_no_job_service_schemas_or_cli_module_imports_a_route():
    """Every analysis has one home below the routes: jobs, services, schemas and the CLI never
    import app.routes (they once took the optimise and simulate models and logic from there)."""
    below = [*(APP / "jobs").glob("*.py"), *APP.glob("service*.py"), *APP.glob("schemas*.py"),
             APP / "cli.py"]
    assert len(below) >= 20
    offenders = {p.relative_to(REPO).as_posix(): sorted(m for m in _imports(p)
                                                        if m.startswith("app.routes"))
                 for p in below}
    assert {k: v for k, v in offenders.items() if v} == {}
    # the scan resolves relative imports: it sees main.py's `from .routes import ...`
    assert "app.routes.health" in _imports(APP / "main.py")


def test_job_spec_schema_lists_the_registry():
    """The job-spec schema's `analysis` enums (batch and sweep) are the registry's names, every
    analysis has its own option rule in the sweep's `allOf`, and the batch's `items` names each
    analysis' request model."""
    # the committed spec (tests/test_app_openapi.py: equal to the served one)
    schemas = json.loads((REPO / "openapi" / "openapi.json").read_text())["components"]["schemas"]
    names = list(analyses.REGISTRY)
    assert {"continuation", "curves", "boundaries", "simulate", "optimise"} <= set(names)
    batch = schemas["BatchJobSpec"]["properties"]
    assert batch["analysis"]["enum"] == names
    for n, a in analyses.REGISTRY.items():
        assert f"{n}: {a.request.__name__}" in batch["items"]["description"]
    assert schemas["SweepJobSpec"]["properties"]["analysis"]["enum"] == names
    ruled = [r["if"]["properties"]["analysis"]["const"] for r in schemas["SweepJobSpec"]["allOf"]
             if "analysis" in r.get("if", {}).get("properties", {})]
    assert ruled == names


def test_plan_reads_chunks_limits_and_budgets_from_the_registry():
    """Chunk sizes, item limits, per-item wall-clock allowances and result-size estimates come
    from each analysis' registry entry (values as before the registry: plc 10^5 items a batch
    chunk and 2.5 x 10^5 a sweep chunk, envelope 25000, slow analyses 4)."""
    s = Settings()
    assert plan._chunk(analyses.REGISTRY["plc"], sweep=False) == 100_000
    assert plan._chunk(analyses.REGISTRY["plc"], sweep=True) == 250_000
    assert plan._chunk(analyses.REGISTRY["envelope"], sweep=True) == 25_000
    for name, a in analyses.REGISTRY.items():
        if a.orbit:
            assert plan._chunk(a, sweep=False) == plan._chunk(a, sweep=True) == 4, name
            assert plan._limit(a, s)[1] == "GEAR_RATTLE_JOBS_MAX_ORBIT_ITEMS", name
        else:
            assert plan._limit(a, s)[1] == "GEAR_RATTLE_JOBS_MAX_ITEMS", name
        spec = {"kind": "batch", "analysis": name, "total": 3, "items": [{}] * 3}
        assert plan.chunk_budget(spec, 3, s) == s.jobs_chunk_budget_seconds + 3 * (
            a.item_seconds * s.jobs_item_budget_factor), name
        assert plan.estimate_bytes(spec) == 3 * a.row_bytes({}), name
    # a batch is sized by the largest size option of its items (rattle: m_max)
    spec = {"kind": "batch", "analysis": "rattle", "total": 2,
            "items": [{"m_max": 2}, {"m_max": 20}]}
    assert plan.estimate_bytes(spec) == 2 * (2_000 + 1_400 * (2 * 20 + 4))
    assert plan.chunk_budget({"kind": "basins", "analysis": "basins"}, 1, s) == (
        s.jobs_chunk_budget_seconds + plan.BASIN_ROW_SECONDS * s.jobs_item_budget_factor)


# --------------------------------------------------------------------------------------------
# continuation and curves as job analyses (issue 11): each item as its single POST answers it

MODEL = {"delta": 1e-4, "kappa": 1e3, "beta": 1e-4, "epsilon": 2e-5, "eta": 0.2, "zeta": 0.0}
P110 = {"orbit": "P(m,1,0)", "m": 1, "phase": "in"}


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    settings = Settings(db_path=str(tmp_path_factory.mktemp("jobs") / "jobs.sqlite3"))
    with TestClient(create_app(settings)) as c:
        yield c


def _results(c: TestClient, body: dict, timeout: float = 120.0) -> tuple[dict, list[dict]]:
    r = c.post("/v1/jobs", json=body)
    assert r.status_code == 202, r.text
    job_id, t0 = r.json()["id"], time.monotonic()
    while (job := c.get(f"/v1/jobs/{job_id}").json())["status"] not in ("done", "failed",
                                                                          "cancelled"):
        assert time.monotonic() - t0 < timeout, job
        time.sleep(0.05)
    assert job["status"] == "done", job
    page = c.get(f"/v1/jobs/{job_id}/results").json()
    return job, page["results"]


def test_continuation_batch_job_equals_the_single_posts(client):
    """Three continuation items (a P(2,1,0) branch along epsilon, a P(1,1,0) branch along the
    design speed, a P(1,1,1) branch along eta) give exactly the POST /v1/continuation bodies,
    number for number; an invalid item (points 1) and one outside the domain (range from -1)
    each carry their own error, with the field the single POST names."""
    good = [{"model": MODEL, "parameter": "epsilon", "range": [1e-9, 1e-4],
             "orbit": {"orbit": "P(m,1,0)", "m": 2, "phase": "out"}, "points": 40,
             "switch": False},
            {"design": EXAMPLE_DESIGN, "parameter": "speed_rpm", "range": [2000.0, 4000.0],
             "orbit": P110, "points": 40},
            {"model": MODEL, "parameter": "eta", "range": [-0.5, 0.5],
             "orbit": {"orbit": "P(1,1,1)", "index": 0}, "points": 30}]
    bad = [{**good[0], "points": 1}, {**good[0], "range": [-1.0, 1e-4]}]
    job, rows = _results(client, {"kind": "batch", "analysis": "continuation",
                                  "items": [good[0], bad[0], good[1], bad[1], good[2]]})
    assert job["progress"]["total"] == 5 and job["failed_items"] == 2
    for got, item in zip([rows[0], rows[2], rows[4]], good):
        want = client.post("/v1/continuation", json=item)
        assert want.status_code == 200
        assert got == want.json()
        assert got["reason"] in ("range", "points") and len(got["points"]) >= 10
    for got, item in zip([rows[1], rows[3]], bad):
        want = client.post("/v1/continuation", json=item)
        assert want.status_code == 422
        field = want.json()["detail"][0]["field"]
        assert got["error"]["field"] == field and field in ("points", "range")


def test_curves_batch_job_equals_the_single_posts(client):
    """Two curves items (Fig. 4's delta-epsilon rectangle for m = 1, and speed against
    eccentricity of a design) give exactly the POST /v1/boundaries/curves bodies; a rectangle
    with the same parameter twice carries its own error."""
    good = [{"model": MODEL, "parameters": ["delta", "epsilon"],
             "ranges": [[1e-5, 3e-3], [1e-10, 5e-4]], "periods": [1], "seed": 8},
            {"design": EXAMPLE_DESIGN, "parameters": ["speed_rpm", "eccentricity"],
             "ranges": [[1000.0, 6000.0], [1e-7, 5e-6]], "periods": [1], "seed": 8}]
    bad = {**good[0], "parameters": ["delta", "delta"]}
    job, rows = _results(client, {"kind": "batch", "analysis": "curves",
                                  "items": [good[0], good[1], bad]})
    assert job["failed_items"] == 1
    for got, item in zip(rows, good):
        want = client.post("/v1/boundaries/curves", json=item)
        assert want.status_code == 200
        assert got == want.json()
        assert got["reason"] == "complete" and "plc" in {c["name"] for c in got["curves"]}
    assert "existence P(1,1,0)" in {c["name"] for c in rows[0]["curves"]}
    want = client.post("/v1/boundaries/curves", json=bad)
    assert want.status_code == 422
    assert rows[2]["error"]["field"] == want.json()["detail"][0]["field"]


def test_continuation_sweep_over_a_design_key_equals_the_single_posts(client):
    """A sweep of continuation bodies over the design's eccentricity: each sample's result is
    the POST /v1/continuation body of the base design with that eccentricity (restricted to
    `outputs`)."""
    options = {"parameter": "speed_rpm", "range": [2000.0, 4000.0], "orbit": P110,
               "points": 40}
    ecc = [1e-6, 2e-6]
    job, rows = _results(client, {"kind": "sweep", "analysis": "continuation",
                                  "base": {"design": EXAMPLE_DESIGN},
                                  "axes": {"eccentricity": {"values": ecc}}, "options": options,
                                  "outputs": ["points", "events", "reason"]})
    assert [r["inputs"]["eccentricity"] for r in rows] == ecc
    for row, e in zip(rows, ecc):
        want = client.post("/v1/continuation", json={
            "design": {**EXAMPLE_DESIGN, "eccentricity": e}, **options}).json()
        assert row["result"] == {k: want[k] for k in ("points", "events", "reason")}
    # the eccentricity moves the branch: the two samples differ
    assert rows[0]["result"]["points"] != rows[1]["result"]["points"]


def test_a_continuation_sweep_with_a_bad_option_is_a_422_naming_it(client):
    """The sweep's options are validated like the first sample's request, before anything
    runs: an orbit period out of bounds is a 422 naming options.orbit.m."""
    r = client.post("/v1/jobs", json={"kind": "sweep", "analysis": "continuation",
                                      "base": {"model": MODEL},
                                      "axes": {"eta": {"values": [0.1, 0.2]}},
                                      "options": {"parameter": "epsilon", "range": [1e-9, 1e-4],
                                                  "orbit": {"orbit": "P(m,1,0)", "m": 0}}})
    assert r.status_code == 422, r.text
    d = r.json()["detail"][0]
    assert d["field"] == "options.orbit.m" and d["value"] == 0


def test_continuation_and_curves_items_stop_at_the_job_budget(monkeypatch):
    """A job item computes within its own wall-clock budget (CONTINUATION_JOB_SECONDS): past it
    a branch ends with reason `budget` and a curves answer with reason `budget`, as a request
    past its 5 s does, never a hang (the chunk's budget then bounds the whole item)."""
    from app.schemas_continuation import ContinuationRequest, CurvesRequest

    monkeypatch.setattr(analyses, "CONTINUATION_JOB_SECONDS", 1e-9)
    cont = analyses.REGISTRY["continuation"]
    req = ContinuationRequest.model_validate({"model": MODEL, "parameter": "epsilon",
                                              "range": [1e-9, 1e-4], "orbit": P110})
    assert cont.run(req, Settings())["reason"] == "budget"
    curves = analyses.REGISTRY["curves"]
    req = CurvesRequest.model_validate({"model": MODEL, "parameters": ["delta", "epsilon"],
                                        "ranges": [[1e-5, 3e-3], [1e-10, 5e-4]]})
    assert curves.run(req, Settings())["reason"] == "budget"


def test_every_analysis_request_example_in_the_spec_is_valid():
    """The examples the spec shows for each job analysis' request body (and its design/model
    variants) are valid requests of that analysis (BoundariesRequest once showed PumpRequest's,
    without `parameter` and `range`: a 422 from its own documentation)."""
    schemas = json.loads((REPO / "openapi" / "openapi.json").read_text())["components"]["schemas"]
    seen = 0
    for a in analyses.REGISTRY.values():
        name = a.request.__name__
        for variant in (name, name + "WithDesign", name + "WithModel"):
            for ex in schemas.get(variant, {}).get("examples", []):
                a.request.model_validate(ex)
                seen += 1
    assert seen >= 2 * len(set(a.request for a in analyses.REGISTRY.values()))
