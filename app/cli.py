"""``gear-rattle``: serve the API, run one analysis from a JSON file, export the OpenAPI spec.

``gear-rattle plc FILE.json`` reads exactly the body ``POST /v1/plc`` takes and prints exactly
the body it returns (same parser, validation, service function and error shape); ``-`` reads
stdin. Exit status: 0 on success, 1 when the input was rejected (the 422 body is printed).
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import threading
from pathlib import Path

# Only the standard library at import: `gear-rattle plc FILE` must answer in well under a
# second, so the solver's numba/scipy/CasADi modules, matplotlib and the job machinery are
# imported by the commands that use them (benchmarks/bench_cli.py measures it).

DEFAULT_SPEC = Path(__file__).resolve().parent.parent / "openapi" / "openapi.json"

#: command -> (request model, response model or None for raw dicts), by name in app.schemas
ANALYSES: dict[str, tuple[str, str | None]] = {
    "plc": ("PlcRequest", "PlcResponse"),
    "rattle": ("RattleRequest", "RattleResponse"),
    "report": ("ReportRequest", "ReportResponse"),
    "batch": ("BatchRequest", None),
}

#: Exit status of a command-line usage error (argparse's own), also for an unreadable file.
USAGE_ERROR = 2


def _analysis(command: str):
    """(request model, service function, response model or None) of one analysis command."""
    from . import schemas, service

    request_name, response_name = ANALYSES[command]
    fn = {"plc": lambda req, s: service.plc(req), "rattle": service.rattle,
          "report": service.report, "batch": service.batch}[command]
    return (getattr(schemas, request_name), fn,
            None if response_name is None else getattr(schemas, response_name))


def run_analysis(command: str, text: bytes, settings) -> tuple[int, bytes]:
    """(HTTP-equivalent status, JSON body) for one analysis request given as JSON text."""
    from pydantic import ValidationError

    from solver.errors import SolverError

    from .errors import error_body, pydantic_details, solver_detail
    from .jsoncodec import dumps, loads

    request_model, fn, response_model = _analysis(command)
    try:
        data = loads(text)
    except json.JSONDecodeError as exc:
        return 422, dumps(
            error_body(
                pydantic_details(
                    [
                        {
                            "type": "json_invalid",
                            "loc": ("body", exc.pos),
                            "msg": "JSON decode error",
                            "ctx": {"error": exc.msg},
                        }
                    ]
                )
            )
        )
    try:
        req = request_model.model_validate(data)
        out = fn(req, settings)
    except ValidationError as exc:
        return 422, dumps(error_body(pydantic_details(exc.errors(include_url=False), ("body",))))
    except SolverError as exc:
        return 422, dumps(error_body([solver_detail(exc)]))
    if response_model is not None:  # the same response validation and serialisation as the route
        return 200, response_model.model_validate(out).model_dump_json().encode()
    return 200, dumps(out)


def openapi_json() -> str:
    """The served OpenAPI document, as committed in openapi/openapi.json."""
    from .main import create_app
    from .settings import Settings

    return json.dumps(create_app(Settings()).openapi(), indent=2, ensure_ascii=False) + "\n"


def _warm_quietly() -> None:
    try:
        from solver import warmup

        warmup.warm()
    except Exception:  # a failed warm-up only means the first request compiles instead
        logging.getLogger("gear_rattle").exception("solver warm-up failed")


def _add_job_arguments(p: argparse.ArgumentParser, argv: list[str]) -> None:
    # the job options come from app/jobs/cli.py, imported only when the command is batch
    if argv[:1] == ["batch"]:
        from .jobs import cli as jobs_cli

        jobs_cli.add_arguments(p)


def _wants_job(args: argparse.Namespace) -> bool:
    if args.file != "-" and not (getattr(args, "output", None) or getattr(args, "server", None)):
        try:
            with open(args.file, "rb"):
                pass
        except OSError:
            return False  # reported below as the one-line read error
    from .jobs import cli as jobs_cli

    return jobs_cli.wants(args)


#: Commands that read no setting (their service function takes none).
NO_SETTINGS = {"plc", "warmup", "export-openapi"}


def _settings():
    from .settings import get_settings

    return get_settings()


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = argparse.ArgumentParser(prog="gear-rattle", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("serve", help="run the HTTP service (uvicorn app.main:app)")
    # the settings (pydantic_settings) are read by the commands that use them, after parsing:
    # `gear-rattle plc FILE` needs none (tests/test_cli_imports.py)
    p.add_argument("--host", default=None, help="default: GEAR_RATTLE_HOST or 127.0.0.1")
    p.add_argument("--port", type=int, default=None, help="default: GEAR_RATTLE_PORT or 8000")
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--no-warmup", action="store_true",
                   help="do not compile the solver's kernels in the background at start-up")
    sub.add_parser("warmup", help="compile the solver's numba kernels into their on-disk cache")
    for name in ANALYSES:
        p = sub.add_parser(name, help=f"run POST /v1/{name} on a JSON file and print the response")
        p.add_argument("file", help="request JSON file, or - for stdin")
        if name == "batch":  # a job spec (with `kind`) runs as a job: app/jobs/cli.py
            _add_job_arguments(p, argv)
    p = sub.add_parser(
        "export-openapi", help="write the OpenAPI spec (default openapi/openapi.json)"
    )
    p.add_argument("-o", "--output", default=str(DEFAULT_SPEC), help="path, or - for stdout")
    args = parser.parse_args(argv)
    settings = _settings() if args.command not in NO_SETTINGS else None

    if args.command == "warmup":
        from solver import warmup

        warmup.main()
        return 0
    if args.command == "serve":
        import uvicorn

        if not args.no_warmup:
            # the kernels compile on first use (~25 s once per machine, then ~1 s from numba's
            # cache): do it while the server already answers, not in the first design request
            threading.Thread(target=_warm_quietly, name="solver-warmup", daemon=True).start()
        uvicorn.run("app.main:app", host=args.host or settings.host,
                    port=settings.port if args.port is None else args.port,
                    workers=args.workers)
        return 0
    if args.command == "export-openapi":
        text = openapi_json()
        if args.output == "-":
            sys.stdout.write(text)
        else:
            Path(args.output).write_text(text, encoding="utf-8")
            print(f"wrote {args.output}", file=sys.stderr)
        return 0
    if args.command == "batch" and _wants_job(args):
        from .jobs import cli as jobs_cli

        return jobs_cli.run(args, settings)
    try:
        text = sys.stdin.buffer.read() if args.file == "-" else Path(args.file).read_bytes()
    except OSError as exc:  # missing, unreadable, a directory: one line, no traceback
        reason = exc.strerror or type(exc).__name__
        print(f"gear-rattle {args.command}: cannot read {args.file}: {reason}", file=sys.stderr)
        return USAGE_ERROR
    status, body = run_analysis(args.command, text, settings)
    sys.stdout.buffer.write(body + b"\n")
    return 0 if status == 200 else 1


if __name__ == "__main__":
    sys.exit(main())
