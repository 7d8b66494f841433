"""The app's layering (architecture: routes, CLI and jobs -> service -> schemas) and the one
registry of job analyses (app/jobs/analyses.py) that the job-spec schema and the plan read."""

from __future__ import annotations

import ast
import json

from conftest import REPO

from app.jobs import analyses, plan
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
    """The job-spec schema's `analysis` enums are the registry's names (a batch: every
    analysis; a sweep: those that may be swept), and every sweepable analysis has its own
    option rule in the sweep's `allOf`."""
    # the committed spec (tests/test_app_openapi.py: equal to the served one)
    schemas = json.loads((REPO / "openapi" / "openapi.json").read_text())["components"]["schemas"]
    batch = schemas["BatchJobSpec"]["properties"]["analysis"]["enum"]
    assert batch == list(analyses.REGISTRY)
    sweepable = [n for n, a in analyses.REGISTRY.items() if a.sweep]
    sweep = schemas["SweepJobSpec"]["properties"]["analysis"]["enum"]
    assert sweep == sweepable
    ruled = [r["if"]["properties"]["analysis"]["const"] for r in schemas["SweepJobSpec"]["allOf"]
             if "analysis" in r.get("if", {}).get("properties", {})]
    assert ruled == sweepable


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
