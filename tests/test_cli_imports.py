"""`gear-rattle plc FILE` loads neither FastAPI nor anything else it does not need (issue 14,
item 5: the CLI answers in under a second warm; benchmarks/bench_cli.py measures it). Checked in
a fresh interpreter, since this test process has imported everything already."""

from __future__ import annotations

import json
import subprocess
import sys

from conftest import REPO

#: Top-level packages the plc path must not import (web framework, settings loader, the orbit
#: solver's compiled kernels, plotting, the optimiser, Arrow, the HTTP client).
NOT_NEEDED = ("fastapi", "starlette", "pydantic_settings", "uvicorn", "anyio", "httpx", "numba",
              "scipy", "matplotlib", "casadi", "pyarrow", "dask")

PROBE = """
import json, sys
import app.cli
rc = app.cli.main(["plc", sys.argv[1]])
loaded = sorted({m.split(".")[0] for m in sys.modules} & set(json.loads(sys.argv[2])))
print(json.dumps({"rc": rc, "loaded": loaded}), flush=True)
"""


def _probe(tmp_path, body: dict) -> dict:
    f = tmp_path / "req.json"
    f.write_text(json.dumps(body))
    run = subprocess.run([sys.executable, "-c", PROBE, str(f), json.dumps(NOT_NEEDED)],
                         cwd=REPO, capture_output=True, text=True, timeout=120, check=False)
    assert run.returncode == 0, run.stderr[-2000:]
    body, summary = run.stdout.strip().splitlines()  # the command's output, then the probe's
    return {**json.loads(summary), "body": json.loads(body)}


def test_cli_plc_imports_no_fastapi_nor_settings_loader(tmp_path):
    got = _probe(tmp_path, {"model": {"delta": 1e-4, "kappa": 1e3, "beta": 1e-4, "epsilon": 2e-5}})
    assert got["rc"] == 0 and got["loaded"] == []
    # the answer is the real one: eq. (7) closed form beside the computed threshold
    body = got["body"]
    assert body["silent"] is True and body["reduction"] == "1dof"
    assert abs(body["epsilon_crit"] - body["closed_forms"]["eq7"]) <= 1e-12 * body["epsilon_crit"]


def test_cli_plc_rejected_input_still_imports_no_fastapi(tmp_path):
    # the error path (pydantic details, the 422 body) formats without FastAPI too
    got = _probe(tmp_path, {"model": {"delta": -1.0, "kappa": 1e3, "beta": 1e-4, "epsilon": 0.0}})
    assert got["rc"] == 1 and got["loaded"] == []
    (d,) = got["body"]["detail"]
    assert d["field"] == "model.delta" and d["value"] == -1.0 and d["type"] == "greater_than_equal"
