"""POST /v1/batch in Apache Arrow IPC (issue 14, item 4): an Arrow stream body and an Arrow
response (content negotiation beside JSON) give the JSON columnar path's numbers bit for bit,
carry the service version as schema metadata, and every bad input is the JSON path's 422 (same
type, field, value and rule), never a 500."""

from __future__ import annotations

import decimal
import json
import os

import numpy as np
import pyarrow as pa
import pytest
from conftest import make_client

from app import __version__, bulk

ARROW = "application/vnd.apache.arrow.stream"
MODEL = {"delta": [1e-4, 2e-4, 5e-3], "kappa": [1e3, 1e3, 50.0], "beta": [1e-4, 1e-4, 3e-4],
         "epsilon": [2e-5, 0.0, 1e-6]}


def stream(cols: dict, metadata: dict | None = None, compression=None) -> bytes:
    tbl = pa.table(cols)
    if metadata:
        tbl = tbl.replace_schema_metadata(metadata)
    sink = pa.BufferOutputStream()
    opts = pa.ipc.IpcWriteOptions(compression=compression)
    with pa.ipc.new_stream(sink, tbl.schema, options=opts) as w:
        w.write_table(tbl)
    return sink.getvalue().to_pybytes()


def read(content: bytes) -> pa.Table:
    return pa.ipc.open_stream(content).read_all()


def designs(n: int, seed: int) -> dict[str, np.ndarray]:
    """Random designs over the accepted ranges' interesting part, some with no eccentricity
    (unbounded margin: nulls in the results) and some far from silent."""
    rng = np.random.default_rng(seed)
    d = {"inertia_x": rng.uniform(0.01, 0.1, n), "inertia_y": rng.uniform(0.01, 0.1, n),
         "damping_x": rng.uniform(1e-4, 1e-3, n), "damping_y": rng.uniform(1e-4, 1e-3, n),
         "mesh_stiffness": 10 ** rng.uniform(6, 9, n), "pitch_radius": rng.uniform(0.02, 0.1, n),
         "backlash": rng.uniform(1e-5, 1e-4, n), "eccentricity": rng.uniform(0, 4e-5, n),
         "speed_rpm": rng.uniform(500, 8000, n)}
    d["eccentricity"][::7] = 0.0
    return d


def json_columns(out: dict) -> dict[str, np.ndarray]:
    """The JSON response's columns flattened to dotted names, null as NaN."""
    flat: dict[str, np.ndarray] = {}
    for k, v in out["columns"].items():
        for kk, vv in (v.items() if isinstance(v, dict) else [("", v)]):
            name = f"{k}.{kk}" if kk else k
            flat[name] = (np.array(vv) if k == "reduction" or isinstance(vv[0], bool)
                          else np.array([np.nan if x is None else x for x in vv], dtype=float))
    return flat


def arrow_columns(tbl: pa.Table) -> dict[str, np.ndarray]:
    return {n: tbl.column(n).to_numpy(zero_copy_only=False) for n in tbl.schema.names}


def assert_same(a: dict[str, np.ndarray], b: dict[str, np.ndarray]) -> None:
    assert list(a) == list(b)
    for k in a:
        assert a[k].dtype.kind == b[k].dtype.kind or {a[k].dtype.kind, b[k].dtype.kind} <= {
            "U", "O"}, k
        if a[k].dtype.kind == "f":
            assert np.array_equal(a[k], b[k], equal_nan=True), k  # bit for bit, NaN positions
            assert np.array_equal(np.signbit(a[k]), np.signbit(b[k])), k
        else:
            assert np.array_equal(a[k].astype(str) if a[k].dtype.kind in "UO" else a[k],
                                  b[k].astype(str) if b[k].dtype.kind in "UO" else b[k]), k


@pytest.fixture(scope="module")
def app_client():
    # the default settings: a 10^4-row body (720 kB) goes through the offload worker process
    with make_client() as c:
        yield c


def test_arrow_equals_json_bit_for_bit_for_10k_random_designs(app_client):
    cols = designs(10_000, seed=14)
    j = app_client.post("/v1/batch", json={"design_columns": {k: v.tolist() for k, v in
                                                             cols.items()}})
    assert j.status_code == 200, j.text[:500]
    ref = json_columns(j.json())
    nulls = np.isnan(ref["margin"])
    assert 0 < nulls.sum() < 10_000 and not ref["silent"].all()  # both kinds of rows present

    body = stream(cols)
    assert len(body) >= 256 * 1024  # the offloaded path
    both = app_client.post("/v1/batch", content=body,
                           headers={"content-type": ARROW, "accept": ARROW})
    assert both.status_code == 200 and both.headers["content-type"] == ARROW
    tbl = read(both.content)
    assert tbl.num_rows == 10_000
    assert_same(ref, arrow_columns(tbl))
    meta = tbl.schema.metadata
    assert meta[b"gear_rattle.version"] == __version__.encode()
    assert meta[b"gear_rattle.form"] == b"design_columns" and meta[b"gear_rattle.count"] == b"10000"
    # non-finite results are nulls, as JSON writes them
    assert tbl.column("margin").null_count == int(nulls.sum())

    # Arrow body, JSON answer; JSON body, Arrow answer
    aj = app_client.post("/v1/batch", content=body, headers={"content-type": ARROW})
    assert aj.headers["content-type"] == "application/json" and aj.content == j.content
    ja = app_client.post("/v1/batch", content=j.request.content,
                         headers={"content-type": "application/json", "accept": ARROW})
    assert read(ja.content).equals(tbl, check_metadata=True)


def test_model_columns_with_integer_chunks_and_asymmetry(client):
    n = 300
    rng = np.random.default_rng(3)
    cols = {"delta": rng.uniform(1e-5, 1e-2, n), "kappa": rng.integers(10, 5000, n),
            "beta": rng.uniform(1e-5, 1e-3, n), "epsilon": rng.uniform(0, 1e-4, n),
            "eta": rng.uniform(-0.9, 0.9, n), "zeta": rng.uniform(-0.5, 0.5, n)}
    j = client.post("/v1/batch", json={"columns": {k: v.tolist() for k, v in cols.items()}})
    # two record batches, kappa as int32: the same request
    tbl = pa.table({**cols, "kappa": pa.array(cols["kappa"], pa.int32())})
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, tbl.schema) as w:
        for part in tbl.to_batches(max_chunksize=128):
            w.write_batch(part)
    a = client.post("/v1/batch", content=sink.getvalue().to_pybytes(),
                    headers={"content-type": ARROW, "accept": f"application/json;q=0.5, {ARROW}"})
    assert a.status_code == 200, a.text[:500]
    out = read(a.content)
    assert "eccentricity_crit" not in out.schema.names
    assert out.schema.metadata[b"gear_rattle.form"] == b"columns"
    assert_same(json_columns(j.json()), arrow_columns(out))


def json_and_arrow_422(client, form: str, cols: dict, arrow_cols: dict | None = None,
                       meta: dict | None = None) -> dict:
    body = {**({"analysis": meta["analysis"]} if meta else {}), form: cols}
    # json.dumps writes non-finite floats as the bare tokens Infinity / NaN, which the JSON path
    # parses and then rejects by the same rule as the Arrow path's inf / NaN
    j = client.post("/v1/batch", content=json.dumps(body).encode(),
                    headers={"content-type": "application/json"})
    a = client.post("/v1/batch", content=stream(arrow_cols or cols, meta),
                    headers={"content-type": ARROW, "accept": ARROW})
    assert j.status_code == a.status_code == 422, (j.text, a.text)
    assert a.headers["content-type"] == "application/json"
    assert a.json() == j.json()
    return a.json()["detail"]


def test_bad_values_are_the_json_paths_422(client):
    bad = {**MODEL, "delta": [1e-4, -1.0, -2.0], "epsilon": [0.0, 0.0, float("inf")],
           "eta": [0.0, 1.0, 0.5]}
    d = json_and_arrow_422(client, "columns", bad)
    assert d[0]["field"] == "columns.delta.1" and d[0]["value"] == -1.0  # the first bad value
    assert [x["type"] for x in d[1:]] == ["finite_number", "less_than"]
    d = json_and_arrow_422(client, "columns", {**MODEL, "beta": [1e-4, float("nan"), 1e-4]})
    assert d[0]["field"] == "columns.beta.1" and d[0]["type"] == "finite_number"
    # nulls, strings, booleans, lists: the JSON path's float_type at the first value
    for col in (pa.array([1e3, None, 1e3]), pa.array(["a", "b", "c"]), pa.array([True] * 3),
                pa.array([[1.0]] * 3)):
        arrow = {**MODEL, "kappa": col}
        d = json_and_arrow_422(client, "columns", {**MODEL, "kappa": col.to_pylist()}, arrow)
        assert d[0]["type"] == "float_type" and d[0]["field"].startswith("columns.kappa.")
    # missing and extra columns, the form chosen by the column names
    d = json_and_arrow_422(client, "columns", {"delta": [1.0], "kappa": [1.0], "foo": [1.0]})
    assert [x["type"] for x in d] == ["missing", "missing", "extra_forbidden"]
    wide = {**{k: [1.0] * 30 for k in MODEL}, "speed_rpm": [0.5] * 30, "zz": [0.0] * 30}
    d = json_and_arrow_422(client, "design_columns", wide)
    assert d[-1]["field"] == "design_columns.zz" and d[-1]["value"].startswith("an array of 30")


def test_analysis_metadata_is_the_json_analysis(client):
    d = json_and_arrow_422(client, "columns", MODEL, meta={"analysis": "rattle"})
    assert "supports analysis 'plc' only, got 'rattle'" in d[0]["rule"]
    d = json_and_arrow_422(client, "columns", MODEL, meta={"analysis": "nope"})
    assert d[0]["field"] == "analysis" and d[0]["value"] == "nope"
    ok = client.post("/v1/batch", content=stream(MODEL, {"analysis": "plc"}),
                     headers={"content-type": ARROW})
    assert ok.status_code == 200 and ok.json()["count"] == 3


def test_row_cap_and_body_cap_as_for_json(small_client):
    cols = {k: [v[0]] * 6 for k, v in MODEL.items()}
    j = small_client.post("/v1/batch", json={"columns": cols})
    a = small_client.post("/v1/batch", content=stream(cols), headers={"content-type": ARROW})
    assert a.status_code == j.status_code == 422 and a.json() == j.json()
    assert a.json()["detail"][0]["rule"].startswith("at most 5 rows")
    big = stream({k: [v[0]] * 200 for k, v in MODEL.items()})
    assert len(big) > 4096
    r = small_client.post("/v1/batch", content=big, headers={"content-type": ARROW})
    assert r.status_code == 413 and r.json()["detail"][0]["type"] == "body_too_large"


@pytest.mark.parametrize("body,type_", [
    (b"", "arrow_invalid"),
    (b"not an arrow stream at all", "arrow_invalid"),
    (stream(MODEL)[:150], "arrow_invalid"),
    (stream(MODEL, compression="zstd"), "arrow_compressed"),
    (stream(MODEL, compression="lz4"), "arrow_compressed"),
])
def test_malformed_or_compressed_stream_is_a_422(client, body, type_):
    r = client.post("/v1/batch", content=body, headers={"content-type": ARROW})
    assert r.status_code == 422
    (d,) = r.json()["detail"]
    assert d["type"] == type_ and d["field"] == "body" and d["value"] == f"{len(body)} bytes"


def test_duplicate_decimal_and_dictionary_columns(client):
    tbl = pa.Table.from_arrays([pa.array([1e-4])] * 5, names=["delta", "kappa", "beta", "epsilon",
                                                              "delta"])
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, tbl.schema) as w:
        w.write_table(tbl)
    r = client.post("/v1/batch", content=sink.getvalue().to_pybytes(),
                    headers={"content-type": ARROW})
    assert r.status_code == 422 and r.json()["detail"][0]["type"] == "duplicate_key"
    dec = {**MODEL, "beta": pa.array([decimal.Decimal("0.0001")] * 3)}
    r = client.post("/v1/batch", content=stream(dec), headers={"content-type": ARROW})
    (d,) = r.json()["detail"]
    assert r.status_code == 422 and d["field"] == "columns.beta" and "decimal" in d["value"]
    enc = {**MODEL, "kappa": pa.array(MODEL["kappa"]).dictionary_encode()}
    r = client.post("/v1/batch", content=stream(enc), headers={"content-type": ARROW})
    assert r.status_code == 200 and r.json()["columns"]["model"]["kappa"] == MODEL["kappa"]


def test_corrupted_streams_never_give_a_500(client):
    base = bytearray(stream({**MODEL, "eta": pa.array([0.1, 0.2, 0.1]).dictionary_encode()}))
    rng = np.random.default_rng(5)
    seen = set()
    for _ in range(150):
        x = bytearray(base)
        for i in rng.integers(0, len(x), rng.integers(1, 4)):
            x[i] = int(rng.integers(0, 256))
        r = client.post("/v1/batch", content=bytes(x), headers={"content-type": ARROW})
        assert r.status_code in (200, 422), r.text[:300]
        seen.add(r.status_code)
    assert seen == {200, 422}


def test_items_form_answers_in_arrow_too(client, design, model):
    r = client.post("/v1/batch", json={"items": [{"design": design}, {"model": model},
                                                 {"model": {**model, "delta": -1}}]},
                    headers={"accept": ARROW})
    tbl = read(r.content)
    assert tbl.num_rows == 3 and tbl.schema.metadata[b"gear_rattle.failed"] == b"1"
    j = client.post("/v1/batch", json={"items": [{"design": design}, {"model": model}]}).json()
    assert tbl.column("epsilon_crit").to_pylist()[:2] == [x["epsilon_crit"] for x in j["results"]]
    assert tbl.column("error.field").to_pylist()[2] == "model.delta"


@pytest.mark.parametrize("accept,arrow", [
    (None, False), ("", False), ("*/*", False), ("application/json", False),
    (ARROW, True), (f"{ARROW}, */*", True), (f"{ARROW}, application/json", False),
    (f"application/json;q=0.9, {ARROW}", True), (f"{ARROW};q=0, */*", False),
    (f"{ARROW};q=0.5, */*;q=0.4", True), (f"{ARROW};q=x", False), ("text/csv", False),
])
def test_content_negotiation(accept, arrow):
    assert bulk.wants_arrow(accept) is arrow


def test_offload_moves_large_bodies_and_answers_as_memory_files(monkeypatch, tmp_path):
    """app.offload's file transport (run here in-process): a large body read from its file, a
    large answer written to one; without a usable /dev/shm both go through the pipe."""
    from app import offload
    from app.settings import Settings

    cols = designs(20_000, seed=1)
    body = stream(cols)
    assert len(body) >= offload.FILE_BYTES
    scope = {"type": "http", "asgi": {"version": "3.0"}, "http_version": "1.1", "method": "POST",
             "scheme": "http", "path": "/v1/batch", "raw_path": b"/v1/batch", "root_path": "",
             "query_string": b"", "headers": [(b"content-type", ARROW.encode()),
                                              (b"accept", ARROW.encode())],
             "client": None, "server": None}
    settings = Settings(offload_body_bytes=0)
    monkeypatch.setattr(offload, "_SHM", str(tmp_path))
    path = offload._write_file(body, "gear-rattle-body-")
    assert path is not None and path.startswith(str(tmp_path))
    status, _, content, answer, size = offload.serve_files(settings, scope, None, path)
    assert status == 200 and content is None and answer.startswith(str(tmp_path))
    with offload._take_file(answer) as f:
        via_file = f.read()
    assert len(via_file) == size and read(via_file).num_rows == 20_000
    os.unlink(path)
    assert sorted(os.listdir(tmp_path)) == []  # the answer file went when it was opened
    monkeypatch.setattr(offload, "_SHM", str(tmp_path / "missing"))
    assert offload._write_file(body, "gear-rattle-body-") is None
    status, _, content, answer, size = offload.serve_files(settings, scope, body, None)
    assert answer is None and content == via_file


def test_an_answer_file_nobody_awaits_is_removed(tmp_path):
    from concurrent.futures import Future

    from app import offload

    path = tmp_path / "gear-rattle-answer-x"
    path.write_bytes(b"answer")
    done = Future()
    done.set_result((200, [], None, str(path), 6))
    offload._drop_answer_file(done)
    assert not path.exists()
    failed = Future()
    failed.set_exception(RuntimeError("worker failed"))
    offload._drop_answer_file(failed)  # nothing to remove, no error


def test_stream_parts_are_the_bytes_of_the_stream_without_copying_the_columns():
    """bulk.stream_parts (the large Arrow answer) gives the same bytes as stream_bytes, for a
    table with nulls, strings and booleans, and its long parts are views of the table's own
    column buffers (no copy)."""
    n = 5_000
    v = np.linspace(0.0, 1.0, n)
    v[::7] = np.nan
    out = {"columns": {"x": v, "flag": v > 0.5, "reduction": np.where(v > 0.3, "2dof", "1dof"),
                       "model": {"delta": np.arange(n, dtype=float)}}}
    tbl = bulk.columns_table(out, {"gear_rattle.count": str(n)})
    parts, size = bulk.stream_parts(tbl)
    whole = bytes(bulk.stream_bytes(tbl))
    assert size == len(whole) and b"".join(parts) == whole
    data = np.frombuffer(tbl.column("model.delta").chunks[0].buffers()[1], dtype=np.uint8)
    assert any(np.shares_memory(np.frombuffer(p, dtype=np.uint8), data) for p in parts)
    assert read(whole).equals(tbl)


def test_large_answers_stream_a_record_batch_per_slice_with_the_unsliced_bits(app_client,
                                                                            monkeypatch):
    """Above SLICE_ROWS rows the Arrow answer is one record batch per slice of rows, each sent
    as it is computed on the thread pool: the rows are those of the unsliced computation (the
    JSON answer comes from the offload process, whose SLICE_ROWS is the default 131072)."""
    from app import service
    from app.settings import Settings

    cols = designs(10_000, seed=15)
    j = app_client.post("/v1/batch", json={"design_columns": {k: v.tolist() for k, v in
                                                             cols.items()}})
    assert j.status_code == 200
    ref = json_columns(j.json())
    assert 0 < np.isnan(ref["margin"]).sum() < 10_000

    monkeypatch.setattr(service, "SLICE_ROWS", 1000)
    a = app_client.post("/v1/batch", content=stream(cols),
                        headers={"content-type": ARROW, "accept": ARROW})
    assert a.status_code == 200 and a.headers["content-type"] == ARROW
    assert "content-length" not in a.headers  # streamed: the length is known only at the end
    batches = list(pa.ipc.open_stream(a.content))
    assert [b.num_rows for b in batches] == [1000] * 10
    tbl = pa.Table.from_batches(batches)
    assert_same(ref, arrow_columns(tbl))
    assert tbl.schema.metadata[b"gear_rattle.count"] == b"10000"
    assert tbl.schema.metadata[b"gear_rattle.version"] == __version__.encode()

    # the sliced in-process JSON path: every array equal to the unsliced one, bit for bit
    args = service.columns_model("design_columns", cols, Settings())
    sliced = service.batch_columns(*args)
    monkeypatch.setattr(service, "SLICE_ROWS", 10**9)
    whole = service.batch_columns(*args)
    flat = lambda out: json_columns({"columns": {  # noqa: E731
        k: ({kk: vv.tolist() for kk, vv in v.items()} if isinstance(v, dict) else v.tolist())
        for k, v in out["columns"].items()}})
    assert_same(flat(whole), flat(sliced))

    # a bad row in a late slice: the 422 comes before any byte of the answer, as for JSON
    bad = {k: v.copy() for k, v in cols.items()}
    bad["backlash"][9_876] = -1.0
    monkeypatch.setattr(service, "SLICE_ROWS", 1000)
    d = json_and_arrow_422(app_client, "design_columns",
                           {k: v.tolist() for k, v in bad.items()}, bad)
    assert d[0]["field"] == "design_columns.backlash.9876" and d[0]["value"] == -1.0


def test_a_stream_closed_early_cancels_the_slices_not_started(monkeypatch):
    import threading

    from app import service
    from app.routes.batch import slice_stream
    from app.settings import Settings

    gate, compute = threading.Event(), service._slice_columns

    def held(m, r, s):  # every slice but the first waits for the gate
        if s.start:
            assert gate.wait(30)
        return compute(m, r, s)

    monkeypatch.setattr(service, "SLICE_ROWS", 200)
    monkeypatch.setattr(service, "_slice_columns", held)
    n, futures = service.column_slices(*service.columns_model(
        "design_columns", designs(40_000, seed=2), Settings()))
    assert n == 40_000 and len(futures) == 200
    it = slice_stream(futures, {"gear_rattle.count": str(n)})
    first = next(it)
    assert bytes(first[:4]) == b"\xff\xff\xff\xff"  # an IPC message's continuation marker
    it.close()  # what Starlette does when the client has gone away
    gate.set()
    assert futures[0].done() and not futures[0].cancelled()
    # at most one slice per pool thread had started; the others never run
    assert sum(f.cancelled() for f in futures) >= 200 - 1 - service._threads()._max_workers
