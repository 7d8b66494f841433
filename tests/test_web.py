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
import numpy as np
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


#: No network but this machine: every host name except 127.0.0.1 fails to resolve, so a page
#: that needs a CDN (FastAPI's default /docs) cannot load it.
OFFLINE = "--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE 127.0.0.1"


def chromium(url: str, *extra: str, budget_ms: int = 30000) -> subprocess.CompletedProcess:
    """Headless Chromium on ``url`` with the network blocked (virtual time waits for fetches)."""
    with tempfile.TemporaryDirectory(prefix="gear-rattle-chromium-") as profile:
        proc = subprocess.run(
            [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
             "--no-first-run", "--disable-background-networking", "--disable-component-update",
             "--disable-sync", "--disable-dev-shm-usage", f"--user-data-dir={profile}", OFFLINE,
             f"--virtual-time-budget={budget_ms}", *extra, url],
            capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc


def dump_dom(url: str) -> str:
    """The DOM after the page's scripts ran."""
    return chromium(url, "--dump-dom").stdout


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
    imgs = re.findall(r'<img id="plot-(?:existence|series)"[^>]*>', dom)
    assert len(imgs) == 2 and all('data-state="done"' in i and 'src="blob:' in i for i in imgs)
    assert re.search(r'data-point="0\.\d+,0\.\d+;0\.\d+,0\.\d+"', imgs[0])
    # the time-series caption says where the run starts, truthfully
    caption = _text(dom, "series-caption")
    assert ("from the silent state" in caption) is report["silent"]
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


# ---------------------------------------------------------------------------------------------
# /docs and /redoc without internet


def test_docs_pages_reference_only_local_assets(client):
    for path in ("/docs", "/redoc"):
        html = client.get(path).text
        urls = re.findall(r'(?:src|href|url)\s*[=:]\s*["\']([^"\']+)', html)
        assert urls and all(u.startswith("/") for u in urls), (path, urls)
        assert "http://" not in html and "https://" not in html
    for name in ("swagger-ui-bundle.js", "swagger-ui.css", "redoc.standalone.js"):
        r = client.get(f"/docs-assets/{name}")
        assert r.status_code == 200 and len(r.content) > 100_000
    assert client.get("/docs-assets/..%2Fcore.py").status_code == 404


@needs_chromium
def test_the_network_is_really_blocked():
    """Control: under OFFLINE a script from a CDN does not load (so the tests below would see a
    blank page if /docs still needed one)."""
    page = ("data:text/html,<script src='https://cdn.jsdelivr.net/npm/swagger-ui-dist@5/"
            "swagger-ui-bundle.js'></script><body><p id='x'></p><script>"
            "document.getElementById('x').textContent = typeof SwaggerUIBundle</script>")
    assert _text(dump_dom(page), "x") == "undefined"


@needs_chromium
def test_swagger_ui_renders_offline_and_expands_an_operation(live_server):
    # deepLinking (FastAPI's default) opens the operation named in the fragment
    dom = dump_dom(f"{live_server}/docs#/analyses/analysePlc")
    assert 'class="swagger-ui"' in dom
    assert len(re.findall(r'class="opblock opblock-(?:post|get|delete)', dom)) >= 15
    opened = re.findall(r'id="operations-analyses-analysePlc"[^>]*class="[^"]*is-open', dom) or \
        re.findall(r'class="[^"]*is-open[^"]*"[^>]*id="operations-analyses-analysePlc"', dom)
    assert opened, "the /v1/plc operation is not expanded"
    assert "opblock-body" in dom and "Request body" in dom and "inertia_x" in dom


@needs_chromium
def test_redoc_renders_offline_with_the_operation(live_server):
    dom = dump_dom(f"{live_server}/redoc#operation/analysePlc")
    assert "Silent-operation margin (permanent linear contact)" in dom
    assert "PlcRequestWithDesign" in dom and "PlcRequestWithModel" in dom  # the oneOf tabs
    assert "REQUEST BODY SCHEMA" in dom.upper() and "epsilon_crit" in dom


# ---------------------------------------------------------------------------------------------
# The explorer as a tool: what is visible, truthful plots, both attractors of a coexisting pump


def screenshot(url: str, path, size=(1100, 900)) -> "np.ndarray":
    import numpy as np
    from PIL import Image

    chromium(url, f"--screenshot={path}", f"--window-size={size[0]},{size[1]}",
             "--hide-scrollbars", budget_ms=5000)
    return np.asarray(Image.open(path).convert("L"), dtype=float)


@needs_chromium
@pytest.mark.parametrize("kind, other", [("design", "model"), ("model", "design")])
def test_only_the_chosen_input_group_is_laid_out(live_server, kind, other):
    dom = dump_dom(f"{live_server}/?kind={kind}")
    # computed by the page from getClientRects(): what the browser laid out, not the attribute
    assert re.search(rf'<body[^>]*data-visible-groups="{kind}"', dom), \
        re.search(r"<body[^>]*>", dom).group(0)
    assert 'id="m_max" name="m_max" type="number" min="1" max="20"' in dom


@needs_chromium
def test_screenshots_of_the_two_groups_differ_only_in_the_fields(live_server, tmp_path):
    design = screenshot(f"{live_server}/?kind=design", tmp_path / "design.png")
    model = screenshot(f"{live_server}/?kind=model", tmp_path / "model.png")
    again = screenshot(f"{live_server}/?kind=design", tmp_path / "design2.png")
    assert design.shape == model.shape
    assert np.array_equal(design, again)  # the rendering is deterministic
    header = slice(0, 120)  # title and intro: the same in both
    assert np.array_equal(design[header], model[header])
    fields = slice(180, 330)  # the input rows: different labels, and a row less for the model
    assert np.mean(design[fields] != model[fields]) > 0.02

    def last_ink_row(img):  # the bottom of the page's content (the URL-parameters line)
        return int(np.nonzero((img < 128).any(axis=1))[0].max())

    # one group at a time: the design group (9 inputs, 3 rows) is taller than the model group
    # (6 inputs, 2 rows) by one row of labelled inputs (~48 px); with both groups shown the
    # page would be two to three rows (~100-150 px) taller instead
    assert 30 <= last_ink_row(design) - last_ink_row(model) <= 70


@needs_chromium
def test_a_coexisting_pump_shows_both_attractors(live_server):
    model = {"delta": 1e-4, "kappa": 1e3, "beta": 1e-3, "epsilon": 5e-6, "eta": 0.0,
             "zeta": 0.0}
    report = httpx.post(f"{live_server}/v1/report", json={"model": model, "m_max": 3},
                        timeout=120).json()
    assert report["verdict"] == "coexisting"
    stable = next(o for o in report["orbits"]
                  if o["type"] == "P(m,1,0)" and o["admissible"] and o["stable"])
    query = "&".join(f"{k}={v!r}" for k, v in model.items())
    dom = chromium(f"{live_server}/?auto=1&kind=model&m_max=3&{query}", "--dump-dom",
                   budget_ms=90000).stdout
    assert re.search(r'<body[^>]*data-state="done"', dom), _text(dom, "status")
    assert re.search(r'<figure id="rattle-figure"(?![^>]*hidden)', dom)
    assert re.search(r'<img id="plot-rattle"[^>]*data-state="done"', dom)
    phase = {"in": "in phase", "out": "out of phase"}[stable["phase"]]
    assert f'P({stable["m"]},1,0) {phase}' in _text(dom, "rattle-caption")
    assert "the non-dimensional model" in _text(dom, "analysed")


def test_url_parameters_are_documented_on_the_page(client):
    html = client.get("/").text
    for key in ("kind", "request", "m_max", "auto=1", "inertia_x", "delta", "span", "p111=1"):
        assert f"<code>{key}" in html


# ---------------------------------------------------------------------------------------------
# The boundaries panel: nearest events along each parameter from /v1/boundaries, and the margin
# over a speed range from /v1/envelope


def _search_range(parameter: str, value: float, span: float = 10.0) -> list[float]:
    """The range the page asks for: [value/span, value*span] inside the accepted range."""
    from solver.boundaries.params import parameter_range

    lo, hi, _ = parameter_range(parameter)
    return [lo, hi] if value <= 0 else [max(lo, value / span), min(hi, value * span)]


def _cell(dom: str, parameter: str, column: str) -> str:
    row = re.search(rf'<tr id="bnd-{parameter}"[^>]*data-state="(\w+)"[^>]*>(.*)', dom, re.S)
    assert row, f"no boundaries row for {parameter}"
    assert row.group(1) == "done", (parameter, row.group(1), row.group(2)[:600])
    cell = re.search(rf'<td class="{column}">(.*?)</td>', row.group(2), re.S)
    assert cell, (parameter, column)
    return cell.group(1)


def _span(cell: str, cls: str) -> str:
    m = re.search(rf'<span class="{cls}">([^<]*)</span>', cell)
    assert m, (cls, cell)
    return m.group(1)


OTHER = {"silent": "rattle", "rattle": "silent", "exists": "gone", "gone": "exists",
         "admissible": "inadmissible", "inadmissible": "admissible", "stable": "unstable",
         "unstable": "stable"}


def _what(e: dict, column: str) -> str:
    """The page's line for one event (orbit, kind, face, the state on the far side)."""
    orbit = "PLC (silent state)" if e["orbit"] == "PLC" else \
        f'P({e["m"]},1,0) {"in" if e["phase"] == "in" else "out of"} phase' \
        if e["orbit"] == "P(m,1,0)" else f'P(1,1,1) #{e["index"]}'
    kind = {"plc": "margin = 1", "existence": "existence fold", "admissibility": "admissibility",
            "period_doubling": "period doubling", "fold": "fold (multiplier +1)",
            "torus": "torus"}[e["kind"]]
    if e["face"]:
        kind += f' ({e["face"]} face)'
    state = f'{e["becomes"]} above' if column == "above" else f'{OTHER[e["becomes"]]} below'
    return f"{orbit}: {kind}, {state}"


def _with_unit(text: str, unit: str) -> float:
    if unit == "-":
        return float(text)
    number, shown = text.split(" ", 1)
    assert shown == unit, (text, unit)
    return float(number)


def _check_nearest(dom: str, answer: dict) -> int:
    """The panel's nearest events below and above equal the API's (the nearest one's value and
    relative change, and every event within 1e-6 relative of it), and the full list."""
    p, v, unit = answer["parameter"], answer["value"], answer["unit"]
    assert _with_unit(_cell(dom, p, "own"), unit) == pytest.approx(v, rel=1e-3)
    found = 0
    for column, events in (("below", [e for e in answer["events"] if e["value"] < v][::-1]),
                           ("above", [e for e in answer["events"] if e["value"] > v])):
        cell = _cell(dom, p, column)
        if not events:
            assert _span(cell, "ev-none") == "none in range", (p, column, cell)
            continue
        e = events[0]
        found += 1
        assert _with_unit(_span(cell, "ev-value"), unit) == pytest.approx(e["value"], rel=1e-3)
        change = _span(cell, "ev-dist")
        assert change.endswith(" %")
        assert float(change[:-2]) == pytest.approx(100 * (e["value"] - v) / v, rel=5e-3, abs=0.05)
        assert (change[0] == "+") is (column == "above")
        here = [x for x in events if abs(x["value"] - e["value"]) <= 1e-6 * abs(e["value"])]
        shown = re.findall(r'<span class="ev-what">([^<]*)</span>', cell)
        assert shown == [_what(x, column) for x in here], (p, column)
    # every event is in the <details> list, in the API's order
    listed = re.findall(r"<tr><td>([^<]+)</td>", _cell_details(dom, p))
    assert [_with_unit(t, unit) for t in listed] == pytest.approx(
        [e["value"] for e in answer["events"]], rel=1e-3)
    return found


def _check_margins(dom: str, report: dict, parameters) -> None:
    """The margins column shows the report's own margin sentences, down then up."""
    import html

    for p in parameters:
        cell = _cell(dom, p, "margins")
        for d in ("down", "up"):
            g = next(g for g in report["margins"] if g["parameter"] == p and g["direction"] == d)
            if g["event"] is None:  # the report found none in its range: one short line
                assert f'<span class="margin-{d} ev-none" title="{html.escape(g["text"])}">' \
                    f"{d}: none in range</span>" in cell, (p, d, cell)
            else:
                assert html.unescape(_span(cell, f"margin-{d}")) == g["text"], (p, d)


def _cell_details(dom: str, parameter: str) -> str:
    row = dom[dom.index(f'<tr id="bnd-{parameter}"'):]
    return row[row.index('<details class="all-events"'):row.index("</details>")]


def _boundaries(live_server, pump: dict, parameters, m_max: int) -> list[dict]:
    key = "design" if "design" in pump else "model"
    out = []
    with httpx.Client(timeout=60) as c:
        for p in parameters:
            body = {**pump, "parameter": p, "range": _search_range(p, pump[key][p]),
                    "m_max": m_max, "p111": False}
            r = c.post(f"{live_server}/v1/boundaries", json=body)
            assert r.status_code == 200, r.text
            out.append(r.json())
    return out


@needs_chromium
def test_boundaries_panel_of_a_design_equals_the_api(live_server, design, tmp_path):
    params = ["eccentricity", "speed_rpm", "backlash", "mesh_stiffness", "inertia_x",
              "inertia_y", "damping_x", "damping_y", "pitch_radius"]
    answers = _boundaries(live_server, {"design": design}, params, m_max=3)
    query = "&".join(f"{k}={v!r}" for k, v in design.items())
    dom = chromium(f"{live_server}/?auto=1&kind=design&m_max=3&{query}", "--dump-dom",
                   budget_ms=90000).stdout
    assert re.search(r'<body[^>]*data-state="done"', dom), _text(dom, "status")
    assert re.search(r'<section id="boundaries" data-state="done"', dom)  # shown, not hidden
    assert re.findall(r'<tr id="bnd-(\w+)"', dom) == params
    found = sum(_check_nearest(dom, a) for a in answers)
    assert found >= 8  # the example design has events on both sides of most parameters
    report = httpx.post(f"{live_server}/v1/report", json={"design": design, "m_max": 3},
                        timeout=60).json()
    _check_margins(dom, report, params)
    assert "P(m,1,0) with m ≤ 3" in _text(dom, "bnd-what")
    # the margin over speed_rpm/10 .. speed_rpm*10 from /v1/envelope, and its plot
    n = design["speed_rpm"]
    env = httpx.post(f"{live_server}/v1/envelope", json={
        "design": design, "speed_rpm": [n / 10, n * 10], "drag_law": {"exponent": 0.0},
        "points": 0}, timeout=60).json()
    worst = re.match(r"worst margin (\S+) at (\S+) rpm \(eccentricity_crit (\S+) m\)$",
                     _text(dom, "env-worst"))
    assert worst, _text(dom, "env-worst")
    assert [float(x) for x in worst.groups()] == pytest.approx(
        [env["worst"]["margin"], env["worst"]["speed_rpm"], env["worst"]["eccentricity_crit"]],
        rel=1e-3)
    rattle = _text(dom, "env-rattle")
    assert not env["silent_everywhere"] and rattle.startswith("rattle speeds [rpm]: ")
    shown = [[float(x) for x in iv.split("–")] for iv in rattle.split(": ")[1].split(", ")]
    assert np.allclose(shown, env["rattle_speeds"], rtol=1e-4, atol=0)
    assert re.search(r'<img id="plot-envelope"[^>]*data-state="done"', dom)


@needs_chromium
def test_boundaries_panel_of_a_model(live_server):
    params = ["epsilon", "kappa", "beta", "delta"]
    answers = _boundaries(live_server, {"model": MODEL}, params, m_max=2)
    query = "&".join(f"{k}={v!r}" for k, v in MODEL.items())
    dom = dump_dom(f"{live_server}/?auto=1&kind=model&m_max=2&{query}")
    assert re.search(r'<body[^>]*data-state="done"', dom), _text(dom, "status")
    assert re.findall(r'<tr id="bnd-(\w+)"', dom) == params
    assert sum(_check_nearest(dom, a) for a in answers) >= 4
    report = httpx.post(f"{live_server}/v1/report", json={"model": MODEL, "m_max": 2},
                        timeout=60).json()
    _check_margins(dom, report, params)
    assert re.search(r'<div id="envelope" hidden', dom)  # a model has no speed to move


@needs_chromium
def test_boundaries_panel_shows_a_422_as_text(live_server):
    """span = 1 asks for [value, value]: every row shows the API's 422, the rest of the page
    (verdict, plots) is intact."""
    query = "&".join(f"{k}={v!r}" for k, v in MODEL.items())
    dom = dump_dom(f"{live_server}/?auto=1&kind=model&m_max=2&span=1&{query}")
    assert re.search(r'<body[^>]*data-state="done"', dom), _text(dom, "status")
    assert _text(dom, "verdict") in ("silent", "coexisting", "rattle")
    for p in ("epsilon", "kappa", "beta", "delta"):
        row = re.search(rf'<tr id="bnd-{p}"[^>]*data-state="error".*?'
                        r'<td class="state error">([^<]*)</td>', dom, re.S)
        assert row, p
        assert row.group(1).startswith("422: range = [") and \
            row.group(1).endswith("must be increasing: range[0] &lt; range[1]"), row.group(1)


def test_the_pages_parameter_ranges_are_the_solvers():
    from pathlib import Path

    from solver.boundaries.params import DESIGN_RANGE, MODEL_RANGE

    js = (Path(__file__).resolve().parent.parent / "app/static/app.js").read_text()
    block = re.search(r"const RANGE = \{(.*?)\};", js, re.S).group(1)
    page = {k: [float(a), float(b)] for k, a, b in
            re.findall(r"(\w+): \[([-\d.e]+), ([-\d.e]+)\]", block)}
    assert page == {k: list(v) for k, v in {**DESIGN_RANGE, **MODEL_RANGE}.items()}
