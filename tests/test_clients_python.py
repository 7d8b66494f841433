"""The Python client generated the way a user would (openapi-python-client 0.29.0, DEFAULT
options, from the committed openapi/openapi.json) against a live uvicorn: every JSON request body
is a named model (no ``Any``), a plot's ``.sync()`` returns the image bytes, and plc, report,
optimise, batch, a job and a plot give the values of direct solver calls. The same generation
must reproduce the committed clients/python byte for byte.

The generator runs in its own ``uv tool`` environment (from uv's cache or PyPI); its runtime
dependencies attrs, httpx and python-dateutil are in the dev dependency group."""

from __future__ import annotations

import filecmp
import importlib
import inspect
import os
import pkgutil
import shutil
import subprocess
import sys
import time
import typing
from pathlib import Path

import numpy as np
import pytest

from solver.model import Design, Model
from solver.optimise import MassConstraints, optimise_mass
from solver.orbits import pm10_orbits
from solver.plc import analyse_plc, epsilon_crit

ROOT = Path(__file__).resolve().parent.parent
SPEC = ROOT / "openapi" / "openapi.json"
COMMITTED = ROOT / "clients" / "python"
GENERATOR = "openapi-python-client==0.29.0"

MODEL = {"delta": 1.0e-4, "kappa": 1.0e3, "beta": 1.0e-4, "epsilon": 2.0e-5, "eta": 0.2,
         "zeta": 0.0}


def uv_command() -> list[str]:
    """uv itself: `uv run` names it in $UV; else uv on PATH, else the system Python's module."""
    uv = os.environ.get("UV") or shutil.which("uv")
    return [uv] if uv else [shutil.which("python3") or "python3", "-m", "uv"]


@pytest.fixture(scope="module")
def generated(tmp_path_factory) -> Path:
    """openapi-python-client with default options on the committed spec, in a temp dir."""
    out = tmp_path_factory.mktemp("pyclient") / "python"
    env = {**os.environ, "PYTHONHASHSEED": "0", "UV_NO_PROGRESS": "1"}
    proc = subprocess.run(
        [*uv_command(), "tool", "run", "--from", GENERATOR,
         "openapi-python-client", "generate", "--path", str(SPEC), "--output-path", str(out)],
        capture_output=True, text=True, timeout=280, env=env)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    # a warning means some operation or response was dropped or typed loosely; the one
    # expected: the Arrow IPC request body of POST /v1/batch, a media type the generator has no
    # body type for (skipped: its typed JSON body stays; README "Bulk formats")
    log = proc.stdout + proc.stderr
    expected = ("WARNING parsing POST /v1/batch within batch.\n\n"
                "Unsupported content type application/vnd.apache.arrow.stream\n")
    assert log.count(expected) == 1, log
    rest = log.replace(expected, "").replace(
        "Warning(s) encountered while generating. Client was generated, but some pieces may be "
        "missing", "", 1)
    assert "warning" not in rest.lower(), log
    sys.path.insert(0, str(out))
    for name in [m for m in sys.modules if m.startswith("gear_rattle_client")]:
        del sys.modules[name]
    yield out
    sys.path.remove(str(out))


@pytest.fixture(scope="module")
def gen(generated):
    return importlib.import_module("gear_rattle_client")


def _tree(root: Path) -> list[str]:
    return sorted(str(p.relative_to(root)) for p in root.rglob("*")
                  if p.is_file() and not {"__pycache__", ".ruff_cache"} & set(p.parts))


def test_committed_client_is_the_default_generation_of_the_committed_spec(generated):
    assert _tree(generated) == _tree(COMMITTED)
    _, mismatch, errors = filecmp.cmpfiles(generated, COMMITTED, _tree(generated), shallow=False)
    assert not mismatch and not errors, f"clients/python is stale: {mismatch or errors}"


def _api_modules(gen):
    api = importlib.import_module("gear_rattle_client.api")
    for info in pkgutil.walk_packages(api.__path__, "gear_rattle_client.api."):
        mod = importlib.import_module(info.name)
        if hasattr(mod, "sync_detailed"):
            yield mod


def test_every_request_body_is_a_named_model(gen):
    models = importlib.import_module("gear_rattle_client.models")
    bodies = {}
    for mod in _api_modules(gen):
        ann = inspect.signature(mod.sync_detailed).parameters.get("body")
        if ann is not None:
            bodies[mod.__name__.rsplit(".", 1)[1]] = ann.annotation
    # every operation with a JSON body (endpoints added later are checked the same way)
    assert set(bodies) >= {"analyse_plc", "analyse_rattle", "analyse_report", "analyse_batch",
                           "optimise_mass", "simulate", "submit_job", "plot_existence",
                           "plot_time_series", "plot_basins", "plot_sweep"}
    for op, ann in bodies.items():
        alternatives = typing.get_args(ann) or (ann,)
        for alt in alternatives:  # each alternative is a generated attrs model, never Any/dict
            assert inspect.isclass(alt) and alt.__module__.startswith("gear_rattle_client.models"), \
                (op, alt)
            assert getattr(models, alt.__name__) is alt
    assert {a.__name__ for a in typing.get_args(bodies["analyse_plc"])} == {
        "PlcRequestWithDesign", "PlcRequestWithModel"}


def test_request_models_leave_defaulted_fields_unset(gen):
    from gear_rattle_client.models import ModelIn, RattleRequestWithModel
    from gear_rattle_client.types import UNSET

    body = RattleRequestWithModel(model=ModelIn(delta=1e-4, kappa=1e3, beta=1e-4, epsilon=2e-5))
    assert body.m_max is UNSET and body.model.eta is UNSET  # the server applies its defaults
    assert body.to_dict() == {"model": {"delta": 1e-4, "kappa": 1e3, "beta": 1e-4,
                                        "epsilon": 2e-5}}


@pytest.fixture(scope="module")
def client(gen, live_server):
    with gen.Client(base_url=live_server, timeout=120.0, raise_on_unexpected_status=True) as c:
        yield c


def test_plc_through_the_client_equals_the_solver(client):
    from gear_rattle_client.api.analyses import analyse_plc as api_plc
    from gear_rattle_client.models import ModelIn, PlcRequestWithModel, PlcResponse

    res = api_plc.sync(client=client, body=PlcRequestWithModel(model=ModelIn(**MODEL)))
    assert isinstance(res, PlcResponse)
    ref = analyse_plc(Model(**MODEL))
    assert res.epsilon_crit == pytest.approx(ref.epsilon_crit, rel=1e-13)
    assert res.margin == pytest.approx(ref.epsilon_crit / MODEL["epsilon"], rel=1e-13)
    assert res.silent is bool(ref.silent)
    assert res.model.eta == MODEL["eta"]


def test_a_422_comes_back_as_the_error_model(client):
    from gear_rattle_client.api.analyses import analyse_plc as api_plc
    from gear_rattle_client.models import ErrorResponse, PlcRequestWithModel

    resp = api_plc.sync_detailed(
        client=client, body=PlcRequestWithModel.from_dict({"model": {**MODEL, "delta": -1.0}}))
    assert resp.status_code == 422 and isinstance(resp.parsed, ErrorResponse)
    assert resp.parsed.detail[0].field == "model.delta"


def test_report_through_the_client_equals_the_solver(client, design):
    from gear_rattle_client.api.analyses import analyse_report
    from gear_rattle_client.models import DesignIn, ReportRequestWithDesign, ReportResponse

    res = analyse_report.sync(
        client=client, body=ReportRequestWithDesign(design=DesignIn(**design), m_max=2))
    assert isinstance(res, ReportResponse)
    m = Design(**design).to_model()
    assert res.epsilon_crit == pytest.approx(float(epsilon_crit(m)), rel=1e-13)
    assert res.eccentricity_crit == pytest.approx(float(epsilon_crit(m)) * design["pitch_radius"],
                                                  rel=1e-13)
    ref = pm10_orbits(m, m_max=2)
    pm10 = [o for o in res.orbits if o.type_.value == "P(m,1,0)"]
    assert len(pm10) == 4
    for o in pm10:
        k = 0 if o.phase.value == "in" else 1
        assert o.exists is bool(ref.exists[o.m - 1, k])
        assert o.admissible is bool(ref.admissible[o.m - 1, k])
        if o.exists:
            assert o.sigma == pytest.approx(float(ref.sigma[o.m - 1, k]), abs=1e-12)
    assert res.verdict.value in ("silent", "coexisting", "rattle")
    assert (res.verdict.value == "rattle") is (not res.silent)


def test_optimise_mass_through_the_client_equals_the_solver(client, design):
    from gear_rattle_client.api.optimise import optimise_mass as api_optimise
    from gear_rattle_client.models import OptimiseMassRequest

    cons = {"max_removal_fraction_x": 0.2, "max_removal_fraction_y": 0.2,
            "total_change_min": 0.0, "total_change_max": 0.0}
    body = OptimiseMassRequest.from_dict({"design": design, "objective": "max_epsilon_crit",
                                          "constraints": cons})
    res = api_optimise.sync(client=client, body=body)
    ref = optimise_mass(Design(**design), MassConstraints(**cons), "max_epsilon_crit")
    assert res.status.value == ref.status == "optimal"
    assert res.epsilon_crit_after == pytest.approx(ref.epsilon_crit_after, rel=1e-9)
    assert res.epsilon_crit_after > res.epsilon_crit_before
    opt = res.design_optimised
    # a pure redistribution: the total inertia is unchanged
    assert opt.inertia_x + opt.inertia_y == pytest.approx(design["inertia_x"] + design["inertia_y"],
                                                          rel=1e-9)
    assert float(epsilon_crit(Design(**opt.to_dict()).to_model())) == pytest.approx(
        res.epsilon_crit_after, rel=1e-12)


def test_batch_through_the_client_equals_the_vectorised_solver(client):
    from gear_rattle_client.api.batch import analyse_batch
    from gear_rattle_client.models import BatchRequestWithItems

    eps = [1e-5, 2e-5, 4e-5]
    items = [{"model": {**MODEL, "epsilon": e}} for e in eps] + [{"model": {"delta": 1.0}}]
    res = analyse_batch.sync(client=client, body=BatchRequestWithItems.from_dict(
        {"analysis": "plc", "items": items}))
    assert res.count == 4 and res.failed == 1
    # epsilon_crit does not depend on epsilon: one value, three verdicts
    ref = np.broadcast_to(epsilon_crit(Model(MODEL["delta"], MODEL["kappa"], MODEL["beta"],
                                             np.array(eps), MODEL["eta"])), (3,))
    got = [r.epsilon_crit for r in res.results[:3]]
    np.testing.assert_allclose(got, ref, rtol=1e-13)
    assert [r.silent for r in res.results[:3]] == [e < ref[0] for e in eps]
    assert res.results[3].error.field.startswith("model")


def test_existence_plot_through_the_client(client):
    from gear_rattle_client.api.plots import plot_existence
    from gear_rattle_client.models import ExistencePlotRequestWithModel, PlotExistenceFormatType0
    from gear_rattle_client.types import File

    body = ExistencePlotRequestWithModel.from_dict({"model": MODEL, "grid": 20})
    resp = plot_existence.sync_detailed(client=client, body=body)
    assert resp.status_code == 200
    assert resp.headers["content-type"] == "image/png"
    assert len(resp.headers["x-pump-point"].split(";")) == 2
    # .sync() returns the image itself (the response declares application/octet-stream too)
    image = plot_existence.sync(client=client, body=body)
    assert isinstance(image, File)
    png = image.payload.read()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000
    svg = plot_existence.sync(client=client, body=body, format_=PlotExistenceFormatType0.SVG).payload.read()
    assert svg.lstrip().startswith(b"<?xml") and b"<svg" in svg[:2000]


def _jobs_api():
    from gear_rattle_client.api.jobs import get_job, get_job_results, submit_job
    from gear_rattle_client.models import BatchJobSpec

    return get_job, get_job_results, submit_job, BatchJobSpec


def test_batch_job_through_the_client_equals_the_solver(client):
    get_job, get_job_results, submit_job, BatchJobSpec = _jobs_api()
    eps = [1e-5, 3e-5, 5e-5]
    spec = BatchJobSpec.from_dict({"kind": "batch", "analysis": "plc",
                                   "items": [{"model": {**MODEL, "epsilon": e}} for e in eps]})
    job = submit_job.sync(client=client, body=spec)
    assert job.status.value in ("queued", "running", "done")
    deadline = time.monotonic() + 60
    while job.status.value in ("queued", "running"):
        assert time.monotonic() < deadline, "job did not finish in 60 s"
        time.sleep(0.2)
        job = get_job.sync(job.id, client=client)
    assert job.status.value == "done" and job.progress.done == job.progress.total
    page = get_job_results.sync(job.id, client=client)
    assert page.total == 3 and page.count == 3
    # epsilon_crit does not depend on epsilon: one value, three verdicts
    ref = np.broadcast_to(epsilon_crit(Model(MODEL["delta"], MODEL["kappa"], MODEL["beta"],
                                             np.array(eps), MODEL["eta"])), (3,))
    got = [r.to_dict()["epsilon_crit"] for r in page.results]
    np.testing.assert_allclose(got, ref, rtol=1e-13)
    assert [r.to_dict()["silent"] for r in page.results] == [e < ref[0] for e in eps]


def test_design_tool_example_makes_the_pump_silent_and_saves_the_plots(live_server, tmp_path,
                                                                         capsys, gen):
    import importlib.util

    path = Path(__file__).resolve().parent.parent / "examples" / "design_tool.py"
    spec = importlib.util.spec_from_file_location("design_tool", path)
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    assert tool.main(["--url", live_server, "--out", str(tmp_path), "--margin", "1.1"]) == 0
    text = capsys.readouterr().out
    assert "as designed: verdict rattle" in text and "margin 1.100" in text
    before = float(epsilon_crit(Design(**tool.PUMP).to_model()))
    assert tool.PUMP["eccentricity"] / tool.PUMP["pitch_radius"] > before  # it rattled
    for name in ("existence_before", "existence_after", "time_series_before", "time_series_after"):
        data = (tmp_path / f"{name}.png").read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
