"""Wall time of `gear-rattle plc FILE` (warm: every module already byte-compiled), beside the
bare interpreter and `import numpy, pydantic` measured in the same run.

"Warm" needs Python's byte-code cache, its default. With PYTHONDONTWRITEBYTECODE=1 (this build
machine sets it) and no cache written, every run recompiles every imported module from source
(~0.6 s more here): the priming run below is made with that variable removed, so that it writes
the caches, which every later run reads (the variable only stops writing).

    python3 -m uv run --frozen python benchmarks/bench_cli.py [--repeat 7]

Prints the median of each and the CLI's overhead over the interpreter's start-up.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BODY = {"model": {"delta": 1e-4, "kappa": 1e3, "beta": 1e-4, "epsilon": 2e-5}}


def timed(cmd: list[str], repeat: int, env=None) -> float:
    runs = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, env=env)
        runs.append(time.perf_counter() - t0)
    return statistics.median(runs)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(BODY, f)
    py = sys.executable
    cached = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    cmd = [py, "-m", "app.cli", "plc", f.name]
    subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, env=cached)  # write the caches
    bare = timed([py, "-c", "pass"], args.repeat)
    base = timed([py, "-c", "import numpy, pydantic"], args.repeat)
    cli = timed(cmd, args.repeat)
    print(f"python -c pass                     {bare:7.3f} s")
    print(f"python -c 'import numpy, pydantic' {base:7.3f} s")
    print(f"gear-rattle plc FILE               {cli:7.3f} s   ({cli - bare:.3f} s over the "
          f"interpreter, {cli / base:.2f} x numpy+pydantic; target < 1 s warm)")

if __name__ == "__main__":
    main()
