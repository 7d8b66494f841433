"""GET /v1/jobs/{id}/results/download: a job's results as Arrow IPC, Parquet and CSV, each
equal to the JSON results bit for bit and carrying the service version, spec and seed."""

from __future__ import annotations

import io
import json
import math
import struct
import time

import httpx
import orjson
import pyarrow as pa
import pyarrow.csv as pcsv
import pyarrow.parquet as pq
import pytest

from app import __version__
from app.bulk import flatten

MODEL = {"delta": 1.0e-4, "kappa": 1.0e3, "beta": 1.0e-4, "epsilon": 2.0e-5, "eta": 0.2}


def _wait(url: str, job_id: str) -> dict:
    deadline = time.monotonic() + 120
    while True:
        job = httpx.get(f"{url}/v1/jobs/{job_id}", timeout=30).json()
        if job["status"] not in ("queued", "running"):
            return job
        assert time.monotonic() < deadline, job
        time.sleep(0.2)


@pytest.fixture(scope="module")
def sweep(live_server):
    spec = {"kind": "sweep", "analysis": "plc", "base": {"model": MODEL}, "sampling": "random",
            "seed": 12345, "samples": 40,
            "axes": {"epsilon": {"start": 1e-6, "stop": 8e-5}, "eta": {"start": -0.5, "stop": 0.5}}}
    r = httpx.post(f"{live_server}/v1/jobs", json=spec, timeout=60)
    assert r.status_code == 202, r.text
    job = _wait(live_server, r.json()["id"])
    assert job["status"] == "done"
    results = httpx.get(f"{live_server}/v1/jobs/{job['id']}/results",
                        params={"limit": 1000}, timeout=60).json()["results"]
    return live_server, job["id"], spec, results


@pytest.fixture(scope="module")
def batch_with_errors(live_server):
    spec = {"kind": "batch", "analysis": "report",
            "items": [{"model": MODEL, "m_max": 2}, {"model": {**MODEL, "delta": -1.0}},
                      {"model": {**MODEL, "epsilon": 0.0}, "m_max": 1}]}
    r = httpx.post(f"{live_server}/v1/jobs", json=spec, timeout=60)
    assert r.status_code == 202, r.text
    job = _wait(live_server, r.json()["id"])
    results = httpx.get(f"{live_server}/v1/jobs/{job['id']}/results", timeout=60).json()
    return live_server, job["id"], results["results"]


def _bits(v):
    return struct.pack("<d", v) if isinstance(v, float) else v


def _same(table: pa.Table, results: list[dict]) -> None:
    """Every flattened JSON field equals the table's cell, floats compared by their bits."""
    rows = table.to_pylist()
    assert len(rows) == len(results)
    for got, want in zip(rows, results):
        flat = flatten(want)
        assert set(flat) <= set(got)
        for k, v in flat.items():
            cell = got[k]
            if isinstance(v, str) and isinstance(cell, str) and not isinstance(v, bool):
                assert cell == v, k
            elif isinstance(v, (int, float)) and not isinstance(v, bool) \
                    and isinstance(cell, str):  # a mixed-kind column: JSON text
                assert orjson.loads(cell) == v, k
            elif type(cell) is int and type(v) is float:  # CSV: 1000.0 is written "1000"
                assert _bits(float(cell)) == _bits(v), k
            else:
                assert _bits(cell) == _bits(v) or (type(v) is int and float(v) == cell), k
        for k in set(got) - set(flat):
            assert got[k] is None, k  # columns other rows have are null here


def _download(url, job_id, fmt):
    r = httpx.get(f"{url}/v1/jobs/{job_id}/results/download", params={"format": fmt},
                  timeout=60)
    assert r.status_code == 200, r.text
    return r


@pytest.mark.parametrize("fmt", ["arrow", "parquet"])
def test_arrow_and_parquet_equal_the_json_results_and_carry_provenance(sweep, fmt):
    url, job_id, spec, results = sweep
    r = _download(url, job_id, fmt)
    assert r.headers["content-type"] == {"arrow": "application/vnd.apache.arrow.stream",
                                         "parquet": "application/vnd.apache.parquet"}[fmt]
    tbl = (pa.ipc.open_stream(r.content).read_all() if fmt == "arrow"
           else pq.read_table(io.BytesIO(r.content)))
    assert tbl.num_rows == 40
    # a sweep result is {index, inputs, result}: flattened to dotted columns
    assert tbl.schema.field("result.epsilon_crit").type == pa.float64()
    assert tbl.schema.field("result.model.epsilon").type == pa.float64()
    assert tbl.schema.field("inputs.eta").type == pa.float64()
    _same(tbl, results)
    meta = {k.decode(): v.decode() for k, v in tbl.schema.metadata.items()
            if k.startswith(b"gear_rattle.")}
    assert meta["gear_rattle.version"] == __version__
    assert meta["gear_rattle.seed"] == "12345"
    stored = json.loads(meta["gear_rattle.spec"])
    assert stored["seed"] == 12345 and "eta" in json.dumps(stored["axes"])
    assert stored["kind"] == "sweep" and stored["analysis"] == "plc"


def test_csv_equals_the_json_results_and_carries_provenance(sweep):
    url, job_id, spec, results = sweep
    text = _download(url, job_id, "csv").content
    lines = text.split(b"\n")
    comments = [ln for ln in lines if ln.startswith(b"# ")]
    meta = dict(ln[2:].decode().split(": ", 1) for ln in comments)
    assert meta["gear_rattle.version"] == __version__ and meta["gear_rattle.seed"] == "12345"
    assert json.loads(meta["gear_rattle.spec"])["samples"] == 40
    body = b"\n".join(ln for ln in lines if not ln.startswith(b"# "))
    tbl = pcsv.read_csv(io.BytesIO(body))
    # CSV has no schema: columns are re-inferred, and the doubles must still be exact
    _same(tbl, results)


def test_batch_results_with_orbits_and_item_errors_round_trip(batch_with_errors):
    url, job_id, results = batch_with_errors
    flat = [flatten(r) for r in results]
    orbits_key = next(k for k in flat[0] if k.endswith("orbits"))
    assert any(k.endswith("error.field") for k in flat[1])
    tbl = pa.ipc.open_stream(_download(url, job_id, "arrow").content).read_all()
    _same(tbl, results)
    # lists travel as exact JSON text
    assert json.loads(tbl.column(orbits_key)[0].as_py()) == json.loads(flat[0][orbits_key])
    pre = orbits_key[: -len("orbits")]
    assert tbl.column(pre + "margin")[2].as_py() is None
    assert tbl.column(pre + "margin_unbounded")[2].as_py() is True
    assert not math.isnan(tbl.column(pre + "epsilon_crit")[0].as_py())


def test_unknown_job_and_format(live_server):
    assert httpx.get(f"{live_server}/v1/jobs/nope/results/download",
                     timeout=30).status_code == 404
    r = httpx.get(f"{live_server}/v1/jobs/nope/results/download", params={"format": "xlsx"},
                  timeout=30)
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == "query.format"
