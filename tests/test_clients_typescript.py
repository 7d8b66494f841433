"""The generated TypeScript client (clients/typescript: openapi-typescript 7.13 types with
DEFAULT options, typescript 5.9, openapi-fetch) on Node against a live uvicorn.

The committed schema.d.ts must be exactly what the generator makes of openapi/openapi.json with
no options; valid requests (a model without its defaulted eta, zeta) compile under
``tsc --strict`` and invalid ones (both design and model, neither, a wrong type) do not; a small
driver (test/drive.ts, run with tsx) goes through plc, report, optimise, batch, a job and a plot,
and the numbers it got back are checked here against direct solver calls.

.ci/run installs the client's npm dependencies from its package-lock.json; a checkout without
them gets them here with `npm ci` (skipped only when Node/npm are not installed at all)."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from solver.model import Design, Model
from solver.optimise import MassConstraints, optimise_mass
from solver.orbits import pm10_orbits
from solver.plc import epsilon_crit

TS = Path(__file__).resolve().parent.parent / "clients" / "typescript"
NPM, NODE = shutil.which("npm"), shutil.which("node")
pytestmark = pytest.mark.skipif(NPM is None or NODE is None, reason="Node/npm not installed")

MODEL = {"delta": 1.0e-4, "kappa": 1.0e3, "beta": 1.0e-4, "epsilon": 2.0e-5, "eta": 0.2,
         "zeta": 0.0}
DESIGN_TS = ("{ inertia_x: 0.06, inertia_y: 0.04, damping_x: 2.5e-4, damping_y: 2.5e-4, "
             "mesh_stiffness: 5e7, pitch_radius: 0.05, backlash: 2e-5, eccentricity: 1e-6, "
             "speed_rpm: 3000 }")
MODEL_TS = "{ delta: 1e-4, kappa: 1e3, beta: 1e-4, epsilon: 2e-5 }"


@pytest.fixture(scope="module")
def node_modules():
    if not (TS / "node_modules" / ".bin" / "tsx").exists():
        subprocess.run([NPM, "ci", "--no-audit", "--no-fund", "--loglevel=error"], cwd=TS,
                       check=True, timeout=300)
    return TS / "node_modules" / ".bin"


def test_generated_types_match_the_committed_spec_and_typecheck(node_modules, tmp_path):
    # the committed schema.d.ts is what openapi-typescript, with no options, makes of the spec
    out = tmp_path / "schema.d.ts"
    subprocess.run([str(node_modules / "openapi-typescript"), "../../openapi/openapi.json",
                    "-o", str(out)], cwd=TS, check=True, capture_output=True, timeout=120)
    assert out.read_text() == (TS / "src" / "schema.d.ts").read_text(), \
        "clients/typescript/src/schema.d.ts is stale: run clients/generate.sh"
    proc = subprocess.run([str(node_modules / "tsc"), "--noEmit", "-p", "."], cwd=TS,
                          capture_output=True, text=True, timeout=180)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def _tsc(node_modules, tmp_path: Path, name: str, body: str) -> subprocess.CompletedProcess:
    """tsc --strict on one file that types ``body`` against the committed schema."""
    src = tmp_path / f"{name}.ts"
    schema = (TS / "src" / "schema").as_posix()
    src.write_text(f'import type {{ components, paths }} from "{schema}";\n'
                   'type S = components["schemas"];\n' + body + "\n")
    return subprocess.run([str(node_modules / "tsc"), "--strict", "--noEmit", "--skipLibCheck",
                           "--target", "ES2022", "--moduleResolution", "bundler", "--module",
                           "esnext", str(src)], capture_output=True, text=True, timeout=180)


VALID = {
    "plc_model_without_defaults": f'export const a: S["PlcRequest"] = {{ model: {MODEL_TS} }};',
    "rattle_design": f'export const a: S["RattleRequest"] = {{ design: {DESIGN_TS}, m_max: 3 }};',
    "simulate_model": f'export const a: S["SimulateRequest"] = {{ model: {MODEL_TS} }};',
    "plot_basins": f'export const a: S["BasinPlotRequest"] = {{ model: {MODEL_TS} }};',
    "batch_columns": 'export const a: S["BatchRequest"] = { columns: { delta: [1e-4], '
                     'kappa: [1e3], beta: [1e-4], epsilon: [2e-5] } };',
    "route_body": 'export const a: paths["/v1/report"]["post"]["requestBody"]["content"]'
                  f'["application/json"] = {{ model: {MODEL_TS} }};',
    # responses carry every field: eta is a number there, never undefined
    "response_eta": 'export const f = (r: S["PlcResponse"]): number => r.model.eta;',
    "response_m_max": 'export const f = (r: S["RattleResponse"]): number => r.m_max;',
}
INVALID = {
    "both": f'export const a: S["PlcRequest"] = {{ design: {DESIGN_TS}, model: {MODEL_TS} }};',
    "neither": 'export const a: S["RattleRequest"] = { m_max: 3 };',
    "both_in_route_body": 'export const a: paths["/v1/simulate"]["post"]["requestBody"]'
                          f'["content"]["application/json"] = {{ design: {DESIGN_TS}, '
                          f'model: {MODEL_TS} }};',
    "model_missing_epsilon": 'export const a: S["PlcRequest"] = '
                             '{ model: { delta: 1e-4, kappa: 1e3, beta: 1e-4 } };',
    "string_for_number": 'export const a: S["PlcRequest"] = '
                         '{ model: { delta: "1e-4", kappa: 1e3, beta: 1e-4, epsilon: 0 } };',
    "batch_items_and_columns": 'export const a: S["BatchRequest"] = { items: [], columns: '
                               '{ delta: [1e-4], kappa: [1e3], beta: [1e-4], epsilon: [0] } };',
    "axis_values_and_start": 'export const a: S["Axis"] = { values: [1], start: 0, stop: 1 };',
}


@pytest.mark.parametrize("name", VALID)
def test_valid_requests_compile_strict(node_modules, tmp_path, name):
    proc = _tsc(node_modules, tmp_path, name, VALID[name])
    assert proc.returncode == 0, proc.stdout + proc.stderr


@pytest.mark.parametrize("name", INVALID)
def test_invalid_requests_do_not_compile(node_modules, tmp_path, name):
    proc = _tsc(node_modules, tmp_path, name, INVALID[name])
    assert proc.returncode != 0 and "error TS2" in proc.stdout, proc.stdout + proc.stderr


@pytest.fixture(scope="module")
def driven(node_modules, live_server) -> dict:
    proc = subprocess.run([str(node_modules / "tsx"), "test/drive.ts", live_server], cwd=TS,
                          capture_output=True, text=True, timeout=180)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


def test_plc_and_its_422(driven):
    ref = float(epsilon_crit(Model(**MODEL)))
    assert driven["plc"]["epsilon_crit"] == pytest.approx(ref, rel=1e-13)
    assert driven["plc"]["margin"] == pytest.approx(ref / MODEL["epsilon"], rel=1e-13)
    assert driven["plc"]["silent"] is (MODEL["epsilon"] < ref)
    assert driven["plc_422"] == {"status": 422, "field": "model.delta"}


def test_report(driven, design):
    m = Design(**design).to_model()
    rep = driven["report"]
    assert rep["epsilon_crit"] == pytest.approx(float(epsilon_crit(m)), rel=1e-13)
    assert rep["eccentricity_crit"] == pytest.approx(float(epsilon_crit(m)) * design["pitch_radius"],
                                                     rel=1e-13)
    ref = pm10_orbits(m, m_max=2)
    pm10 = [o for o in rep["orbits"] if o["type"] == "P(m,1,0)"]
    assert len(pm10) == 4
    for o in pm10:
        k = 0 if o["phase"] == "in" else 1
        assert o["exists"] is bool(ref.exists[o["m"] - 1, k])
        assert o["admissible"] is bool(ref.admissible[o["m"] - 1, k])
        if o["exists"]:
            assert o["sigma"] == pytest.approx(float(ref.sigma[o["m"] - 1, k]), abs=1e-12)
    assert (rep["verdict"] == "rattle") is (not rep["silent"])


def test_optimise(driven, design):
    cons = {"max_removal_fraction_x": 0.2, "max_removal_fraction_y": 0.2,
            "total_change_min": 0.0, "total_change_max": 0.0}
    ref = optimise_mass(Design(**design), MassConstraints(**cons), "max_epsilon_crit")
    opt = driven["optimise"]
    assert opt["status"] == ref.status == "optimal"
    assert opt["epsilon_crit_after"] == pytest.approx(ref.epsilon_crit_after, rel=1e-9)
    assert float(epsilon_crit(Design(**opt["design_optimised"]).to_model())) == pytest.approx(
        opt["epsilon_crit_after"], rel=1e-12)


def test_batch_and_job(driven):
    ref = float(epsilon_crit(Model(**MODEL)))  # epsilon_crit does not depend on epsilon
    assert driven["batch"]["count"] == 3 and driven["batch"]["failed"] == 0
    np.testing.assert_allclose(driven["batch"]["epsilon_crit"], [ref] * 3, rtol=1e-13)
    job = driven["job"]
    assert job["status"] == "done" and job["done"] == job["total"]
    np.testing.assert_allclose(job["epsilon_crit"], [ref] * 3, rtol=1e-13)


def test_svg_plot(driven):
    plot = driven["plot"]
    assert plot["status"] == 200 and plot["content_type"] == "image/svg+xml"
    assert plot["starts_with_svg"] and len(plot["point"].split(";")) == 2
