"""Envelope figures (app/plots_envelope.py, /v1/plots/envelope, /v1/plots/production): the dip
drawn at its true depth, rattle intervals and jumps as given, PNG and SVG, bad input a 422."""

import copy
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from app.plots_envelope import Jump, margin_curve_data, production_data
from app.routes.plots_envelope import EnvelopePlotRequest, ProductionPlotRequest
from solver.envelope import Distribution, envelope
from solver.model import Design

PUMP = Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, 1e-6, 3000.0)
ENV_EX = EnvelopePlotRequest.model_config["json_schema_extra"]["examples"][0]
PROD_EX = ProductionPlotRequest.model_config["json_schema_extra"]["examples"][0]


@pytest.fixture(scope="module")
def client():
    return TestClient(create_app())


def test_margin_curve_draws_the_dip_at_its_exact_depth():
    """The drawn curve's minimum is the exact worst margin (rel. 1e-12), over 10 times below what a
    1500-point grid alone shows, and its points inside the rattle intervals are below 1."""
    env = envelope(PUMP, (1000.0, 30000.0), 1.0, 0)
    data = margin_curve_data(PUMP, env, [Jump(14200.0, "up", "rattle")])
    assert data.margin.min() == pytest.approx(env.worst_margin, rel=1e-12)
    grid = np.linspace(1000.0, 30000.0, 1500)
    on_grid = np.isin(data.speed_rpm, grid)
    assert data.margin[on_grid].min() > 10 * env.worst_margin
    (a, b), = env.rattle_speeds
    inside = (data.speed_rpm > a) & (data.speed_rpm < b)
    assert np.all(data.margin[inside] < 1) and np.all(data.margin[~inside & (data.speed_rpm != a)
                                                                 & (data.speed_rpm != b)] > 1)


def test_production_margins_reproduce_the_probability():
    """Closed form: the stratified sample's fraction with margin > 1 equals probability_silent to
    1 / sample; QMC: the sampled pumps' fraction within 5 binomial sd of the estimate."""
    env = envelope(PUMP, (1000.0, 6000.0), 0.0, 0, Distribution("rayleigh", scale=8e-7),
                   production_sample=5000)
    d = production_data(env)
    assert abs(np.mean(d.margins > 1) - env.probability_silent) <= 1.0 / 5000
    env = envelope(PUMP, (1000.0, 6000.0), 0.0, 0, distributions={
        "eccentricity": Distribution("rayleigh", scale=8e-7),
        "damping_y": Distribution("normal", mean=2.5e-4, sd=4e-5)}, samples=512, scramblings=4)
    d = production_data(env)
    p = env.probability_silent
    assert abs(np.mean(d.margins > 1) - p) < 5 * np.sqrt(p * (1 - p) / d.margins.size)


def test_envelope_plot_png_and_svg_with_the_worst_point_header(client):
    r = client.post("/v1/plots/envelope", json=ENV_EX)
    assert r.status_code == 200 and r.headers["content-type"] == "image/png"
    assert r.content[:8] == b"\x89PNG\r\n\x1a\n"
    x, y = (float(v) for v in r.headers["x-pump-point"].split(","))
    # worst point at 21793 rpm of 1000..30000 (x ~ 0.72 of the axes), at the bottom of a log axis
    assert 0.6 < x < 0.85 and 0.75 < y < 0.95
    r = client.post("/v1/plots/envelope?format=svg", json=ENV_EX)
    assert r.status_code == 200 and r.headers["content-type"] == "image/svg+xml"
    assert ET.fromstring(r.content).tag.endswith("svg")
    r = client.post("/v1/plots/envelope", json=ENV_EX, headers={"accept": "image/svg+xml"})
    assert r.headers["content-type"] == "image/svg+xml"


def test_production_plot_png_and_svg(client):
    r = client.post("/v1/plots/production", json=PROD_EX)
    assert r.status_code == 200 and r.content[:4] == b"\x89PNG"
    assert r.headers["x-pump-point"] == ""
    body = copy.deepcopy(PROD_EX)
    del body["eccentricity_distribution"]
    body["production"] = {"distributions": [
        {"quantity": "eccentricity", "kind": "uniform", "lo": 1e-7, "hi": 3e-6},
        {"quantity": "inertia_x", "kind": "normal", "mean": 0.06, "sd": 0.005}],
        "samples": 256, "scramblings": 2}
    r = client.post("/v1/plots/production?format=svg", json=body)
    assert r.status_code == 200 and ET.fromstring(r.content).tag.endswith("svg")


@pytest.mark.parametrize("change,field", [
    ({"jumps": [{"speed_rpm": 50000.0, "direction": "up", "becomes": "rattle"}]}, "jumps"),
    ({"jumps": [{"speed_rpm": 5000.0, "direction": "sideways", "becomes": "rattle"}]}, "jumps.0.direction"),
    ({"width": 10}, "width"),
    ({"speed_rpm": [3000.0, 1000.0]}, "speed_rpm"),
])
def test_bad_envelope_plot_input_is_a_422(client, change, field):
    r = client.post("/v1/plots/envelope", json={**ENV_EX, **change})
    assert r.status_code == 422 and r.json()["detail"][0]["field"] == field


def test_production_plot_without_a_distribution_is_a_422(client):
    body = {k: v for k, v in PROD_EX.items() if k != "eccentricity_distribution"}
    r = client.post("/v1/plots/production", json=body)
    assert r.status_code == 422 and "needs eccentricity_distribution" in r.json()["detail"][0]["rule"]
