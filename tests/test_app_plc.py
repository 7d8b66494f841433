"""POST /v1/plc and GET /healthz, in process: answers equal the solver's own values."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from app import __version__
from solver.model import Design, Model
from solver.plc import analyse_plc

REL = 1e-12  # the route reshapes solver floats only; JSON round-trips doubles exactly


def test_healthz_reports_ok_and_version(client):
    r = client.get("/healthz")
    assert r.status_code == 200
    assert r.json() == {"status": "ok", "version": __version__}


def _assert_matches_solver(body: dict, res, m: Model):
    assert body["epsilon_crit"] == pytest.approx(res.epsilon_crit, rel=REL)
    assert body["mean_gap"] == pytest.approx(res.mean_gap, rel=REL)
    assert body["amplitude"] == pytest.approx(res.amplitude, rel=REL)
    assert body["min_gap"] == pytest.approx(res.min_gap, rel=REL)
    assert body["silent"] is bool(res.silent)
    assert body["reduction"] == res.reduction
    for key, value in res.closed_forms.items():
        assert body["closed_forms"][key] == pytest.approx(value, rel=REL), key
    for key, value in m.as_dict().items():
        assert body["model"][key] == pytest.approx(value, rel=REL, abs=1e-300), key


def test_plc_design_matches_solver_and_gives_eccentricity_crit(client, design):
    r = client.post("/v1/plc", json={"design": design})
    assert r.status_code == 200, r.text
    body = r.json()
    m = Design(**design).to_model()
    res = analyse_plc(m)
    _assert_matches_solver(body, res, m)
    assert body["margin"] == pytest.approx(res.margin, rel=REL)
    assert body["margin_unbounded"] is False
    # eccentricity_crit [m] = epsilon_crit [rad] * pitch radius [m]
    assert body["eccentricity_crit"] == pytest.approx(res.epsilon_crit * design["pitch_radius"], rel=REL)
    assert body["reduction"] == "2dof"


def test_plc_model_matches_solver_and_has_no_eccentricity_crit(client, model):
    r = client.post("/v1/plc", json={"model": model})
    assert r.status_code == 200, r.text
    body = r.json()
    m = Model(**model)
    _assert_matches_solver(body, analyse_plc(m), m)
    assert body["eccentricity_crit"] is None


def test_plc_model_defaults_eta_and_zeta_to_zero_1dof(client):
    r = client.post("/v1/plc", json={"model": {"delta": 1e-4, "kappa": 1e3, "beta": 1e-4,
                                               "epsilon": 1e-5}})
    body = r.json()
    assert body["model"]["eta"] == 0.0 and body["model"]["zeta"] == 0.0
    assert body["reduction"] == "1dof"
    m = Model(1e-4, 1e3, 1e-4, 1e-5)
    _assert_matches_solver(body, analyse_plc(m), m)


@pytest.mark.parametrize("damping_y, reduction", [(2.5e-4 * 0.04 / 0.06, "1dof"),
                                                   (2.5e-4, "2dof"), (1e-4, "general")])
def test_plc_reports_the_exact_reduction(client, design, damping_y, reduction):
    # 1-dof (4) when c_X/I_X = c_Y/I_Y, 2-dof (6) when c_X = c_Y, general otherwise
    design["damping_y"] = damping_y
    body = client.post("/v1/plc", json={"design": design}).json()
    assert body["reduction"] == reduction == Design(**design).to_model().reduction


def test_plc_perfect_gear_margin_unbounded_is_json_safe(client, model):
    model["epsilon"] = 0.0
    r = client.post("/v1/plc", json={"model": model})
    assert r.status_code == 200
    assert "Infinity" not in r.text and "NaN" not in r.text
    body = r.json()
    assert body["margin"] is None and body["margin_unbounded"] is True
    assert body["silent"] is True and body["amplitude"] == 0.0


def test_plc_nonfinite_closed_form_is_null(client):
    # (10) as printed takes the square root of a negative number at small kappa, large eta
    m = {"delta": 1e-3, "kappa": 1e-3, "beta": 1e-4, "epsilon": 1e-6, "eta": 0.9}
    assert math.isnan(analyse_plc(Model(**m)).closed_forms["eq10_printed"])
    r = client.post("/v1/plc", json={"model": m})
    assert r.status_code == 200
    assert "NaN" not in r.text
    assert r.json()["closed_forms"]["eq10_printed"] is None
    assert r.json()["closed_forms"]["eq10_corrected"] is not None


def test_plc_rattling_design_is_not_silent(client, design):
    design["eccentricity"] = 1e-5  # margin ~0.16
    body = client.post("/v1/plc", json={"design": design}).json()
    assert body["silent"] is False and body["margin"] < 1
    assert body["min_gap"] < 0


def test_plc_response_is_valid_json_without_nonfinite_tokens(client, model):
    text = client.post("/v1/plc", json={"model": model}).text
    json.loads(text, parse_constant=lambda c: pytest.fail(f"non-finite {c} in response"))
    assert np.isfinite(json.loads(text)["epsilon_crit"])
