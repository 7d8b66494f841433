"""The gear-rattle CLI reads the API's request JSON and prints the API's response JSON."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from app.cli import DEFAULT_SPEC, main

REPO = DEFAULT_SPEC.parent.parent


def _run(capsys, *argv) -> tuple[int, dict]:
    code = main(list(argv))
    return code, json.loads(capsys.readouterr().out)


@pytest.mark.parametrize("command", ["plc", "report", "rattle"])
def test_cli_prints_what_the_route_returns(capsys, client, tmp_path, design, command):
    body = {"design": design, "m_max": 2} if command != "plc" else {"design": design}
    f = tmp_path / "req.json"
    f.write_text(json.dumps(body))
    code, out = _run(capsys, command, str(f))
    assert code == 0
    assert out == client.post(f"/v1/{command}", json=body).json()


def test_cli_batch_matches_route(capsys, client, tmp_path, model):
    body = {"analysis": "plc", "items": [{"model": model}, {"model": {"delta": 1}}]}
    f = tmp_path / "batch.json"
    f.write_text(json.dumps(body))
    code, out = _run(capsys, "batch", str(f))
    assert code == 0 and out == client.post("/v1/batch", json=body).json()


@pytest.mark.parametrize("text", ['{"model": {"delta": -1}}', '{"model": ',
                                  '{"model": {"delta": NaN, "kappa": 1, "beta": 1, "epsilon": 0}}'])
def test_cli_rejects_bad_input_with_the_routes_422_body(capsys, client, tmp_path, text):
    f = tmp_path / "bad.json"
    f.write_text(text)
    code, out = _run(capsys, "plc", str(f))
    assert code == 1
    assert out == client.post("/v1/plc", content=text,
                              headers={"content-type": "application/json"}).json()


def test_cli_reads_stdin_as_installed_script(model):
    r = subprocess.run([sys.executable, "-m", "app.cli", "plc", "-"], input=json.dumps({"model": model}),
                       capture_output=True, text=True, cwd=REPO, timeout=120)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["reduction"] == "2dof"


def test_export_openapi_writes_the_served_spec(tmp_path, capsys):
    from app.main import create_app
    from app.settings import Settings

    out = tmp_path / "spec.json"
    assert main(["export-openapi", "-o", str(out)]) == 0
    assert json.loads(out.read_text()) == create_app(Settings()).openapi()


def test_warmup_runs_every_compiled_path(capsys):
    """`gear-rattle warmup` goes through each compiled analysis once and says so."""
    assert main(["warmup"]) == 0
    out = capsys.readouterr().out
    for step in ("P(m,1,0) table", "P(1,1,1) search", "simulate, impacting", "simulate, finite",
                 "basins, impacting", "basins, finite", "basins, threaded"):
        assert f"{step}: " in out


@pytest.mark.parametrize("command", ["plc", "rattle", "report", "batch"])
@pytest.mark.parametrize("what", ["missing", "directory"])
def test_unreadable_file_is_one_line_and_exit_status_2(tmp_path, command, what):
    path = tmp_path / "missing.json" if what == "missing" else tmp_path
    proc = subprocess.run([sys.executable, "-m", "app.cli", command, str(path)], cwd=REPO,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and proc.stdout == ""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr
    assert lines[0].startswith(f"gear-rattle {command}: cannot read {path}")
    assert ("No such file" if what == "missing" else "Is a directory") in lines[0]


def test_plc_command_loads_no_compiler_plotting_or_optimiser():
    """What made `gear-rattle plc` take seconds: numba, scipy, matplotlib and CasADi were
    imported at start-up. The plc path must not import any of them (bench_cli.py times it)."""
    code = ("import sys, io, json; from app.cli import main; sys.stdin = io.TextIOWrapper("
            "io.BytesIO(json.dumps({'model': {'delta': 1e-4, 'kappa': 1e3, 'beta': 1e-4, "
            "'epsilon': 2e-5}}).encode())); rc = main(['plc', '-']); "
            "heavy = sorted({m.split('.')[0] for m in sys.modules} & "
            "{'numba', 'scipy', 'matplotlib', 'casadi', 'dask', 'llvmlite'}); "
            "print(json.dumps({'rc': rc, 'heavy': heavy}), file=sys.stderr)")
    proc = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True,
                          text=True, timeout=120)
    out = json.loads(proc.stderr.strip().splitlines()[-1])
    assert out == {"rc": 0, "heavy": []}
    assert json.loads(proc.stdout)["epsilon_crit"] == pytest.approx(3.120267008371084e-05,
                                                                    rel=1e-14)
