"""The design explorer at / (app/static): served by the app, and in headless Chromium it loads,
submits a design given in the URL and shows the verdict, margin, orbits and plots of /v1/report."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import tempfile
from urllib.parse import quote

import httpx
import pytest

MODEL = {"delta": 1.0e-4, "kappa": 1.0e3, "beta": 1.0e-4, "epsilon": 2.0e-5, "eta": 0.2,
         "zeta": 0.0}

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
needs_chromium = pytest.mark.skipif(CHROMIUM is None, reason="Debian package chromium not "
                                                             "installed (.ci/run installs it)")


def test_page_and_assets_are_served(client):
    r = client.get("/")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    assert 'id="pump-form"' in r.text and "/static/app.js" in r.text
    js = client.get("/static/app.js")
    assert js.status_code == 200 and "javascript" in js.headers["content-type"]
    assert "/v1/report" in js.text and "/v1/plots/existence" in js.text
    assert client.get("/static/style.css").status_code == 200
    for bad in ("/static/..%2Fmain.py", "/static/nope.js", "/static/.hidden"):
        assert client.get(bad).status_code == 404
    assert "/" not in client.get("/openapi.json").json()["paths"]


def dump_dom(url: str) -> str:
    """The DOM after the page's scripts ran (virtual time waits for its fetches)."""
    with tempfile.TemporaryDirectory(prefix="gear-rattle-chromium-") as profile:
        proc = subprocess.run(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
             "--no-first-run", "--disable-background-networking", "--disable-component-update",
             "--disable-sync", "--disable-dev-shm-usage", f"--user-data-dir={profile}",
             "--virtual-time-budget=30000", "--dump-dom", url],
            capture_output=True, text=True, timeout=90)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout


def _text(dom: str, element_id: str) -> str:
    m = re.search(rf'id="{element_id}"[^>]*>([^<]*)<', dom)
    assert m, f"no #{element_id} in the page"
    return m.group(1)


@needs_chromium
@pytest.mark.parametrize("epsilon", [2.0e-5, 8.0e-5])
def test_page_submits_a_design_and_shows_the_report(live_server, epsilon):
    model = {**MODEL, "epsilon": epsilon}
    report = httpx.post(f"{live_server}/v1/report", json={"model": model, "m_max": 3},
                        timeout=60).json()
    query = "&".join(f"{k}={v!r}" for k, v in model.items())
    dom = dump_dom(f"{live_server}/?auto=1&kind=model&m_max=3&{query}")
    assert re.search(r'<body[^>]*data-state="done"', dom), _text(dom, "status")
    assert _text(dom, "verdict") == report["verdict"]
    assert f'data-verdict="{report["verdict"]}"' in dom
    assert float(_text(dom, "margin")) == pytest.approx(report["margin"], rel=1e-3)
    assert float(_text(dom, "epsilon-crit")) == pytest.approx(report["epsilon_crit"], rel=1e-3)
    rows = re.findall(r'<tr class="(admissible|inadmissible)"', dom)
    assert len(rows) == len(report["orbits"])
    assert rows.count("admissible") == sum(o["admissible"] for o in report["orbits"])
    # both plots arrived as images, the existence diagram with the pump's point
    imgs = re.findall(r'<img id="plot-[a-z]+"[^>]*>', dom)
    assert len(imgs) == 2 and all('data-state="done"' in i and 'src="blob:' in i for i in imgs)
    assert re.search(r'data-point="0\.\d+,0\.\d+;0\.\d+,0\.\d+"', imgs[0])
    # the silent design is silent, the one with epsilon above epsilon_crit rattles
    assert (report["verdict"] == "rattle") == (epsilon > report["epsilon_crit"])


@needs_chromium
def test_page_takes_a_pasted_request_body_in_the_url(live_server, design):
    body = {"design": design, "m_max": 2}
    dom = dump_dom(f"{live_server}/?auto=1&request={quote(json.dumps(body))}")
    report = httpx.post(f"{live_server}/v1/report", json=body, timeout=60).json()
    assert _text(dom, "verdict") == report["verdict"]
    assert float(_text(dom, "eccentricity-crit")) == pytest.approx(report["eccentricity_crit"],
                                                                    rel=1e-3)
    assert len(re.findall(r'<tr class="(?:admissible|inadmissible)"', dom)) == len(report["orbits"])


@needs_chromium
def test_page_shows_the_422_of_a_bad_design(live_server):
    dom = dump_dom(f"{live_server}/?auto=1&kind=model&delta=-1")
    assert re.search(r'<body[^>]*data-state="error"', dom)
    assert "model.delta" in _text(dom, "status")
