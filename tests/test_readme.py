"""The README's examples are real: every `$ curl ...` command in its console blocks, run against a
live server, prints what the README shows (JSON compared parsed, anything else verbatim)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess

from conftest import REPO


def _commands():
    text = (REPO / "README.md").read_text(encoding="utf-8")
    for block in re.findall(r"```console\n(.*?)```", text, re.S):
        for part in re.split(r"^\$ ", block, flags=re.M)[1:]:
            cmd, _, shown = part.partition("\n")
            yield cmd, shown.strip()


def test_readme_curl_examples_print_what_the_readme_shows(live_server):
    assert shutil.which("curl"), "the README's examples need curl"
    cmds = list(_commands())
    assert len(cmds) >= 7 and all(c.startswith("curl ") for c, _ in cmds)
    for cmd, shown in cmds:
        run = cmd.replace("http://127.0.0.1:8000", live_server)
        out = subprocess.run(["bash", "-c", run], capture_output=True, text=True, timeout=120)
        assert out.returncode == 0, (cmd, out.stderr)
        got = out.stdout.strip()
        try:
            assert json.loads(got) == json.loads(shown), cmd
        except json.JSONDecodeError:
            assert got == shown, cmd
