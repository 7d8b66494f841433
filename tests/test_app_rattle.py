"""POST /v1/rattle and /v1/report, and solver/report.py's verdict.

Route answers are compared with a direct solver call (never hard-coded numbers), and the
response shaping (complex multipliers, nulls, verdicts) is checked on hand-made orbits.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import app.service as service
from solver.model import Design, Model
from solver.orbits import Orbit, rattle_orbits
from solver.plc import analyse_plc
from solver.report import analyse_report, has_stable_rattle, verdict

REL = 1e-12


def _orbit(**kw) -> Orbit:
    base = dict(type="P(m,1,0)", m=1, phase="out", exists=True, admissible=True, sigma=0.5,
                impact_velocity=1e-3, min_phi=-5e-5, max_phi=1e-4, stable=True,
                multipliers=(complex(0.9, 0.1), complex(0.9, -0.1)))
    base.update(kw)
    return Orbit(**base)


def _solver_orbits(m: Model, m_max: int):
    return rattle_orbits(m, m_max=m_max)


def _same(a, b) -> bool:
    if a is None or b is None:
        return a is None and b is None or (b is not None and not math.isfinite(b) and a is None)
    if isinstance(b, (bool, str)):
        return a == b
    return a == pytest.approx(b, rel=REL, abs=1e-300)


def _assert_orbits_match(body_orbits: list[dict], orbits: list[Orbit]):
    assert len(body_orbits) == len(orbits)
    for got, want in zip(body_orbits, orbits):
        for key in ("type", "m", "phase", "exists", "admissible", "stable", "sigma", "sigma_a",
                    "sigma_b", "impact_velocity", "impact_velocity_b", "min_phi", "max_phi"):
            assert _same(got[key], getattr(want, key)), (key, got[key], getattr(want, key))
        assert len(got["multipliers"]) == len(want.multipliers)
        for g, z in zip(got["multipliers"], want.multipliers):
            assert g["real"] == pytest.approx(complex(z).real, rel=REL, abs=1e-300)
            assert g["imag"] == pytest.approx(complex(z).imag, rel=REL, abs=1e-300)
            assert g["abs"] == pytest.approx(abs(complex(z)), rel=REL)


def test_rattle_model_matches_solver(client, model):
    m = Model(**model)
    orbits = _solver_orbits(m, 3)
    r = client.post("/v1/rattle", json={"model": model, "m_max": 3})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["m_max"] == 3 and body["reduction"] == m.reduction
    _assert_orbits_match(body["orbits"], orbits)
    # every P(m,1,0) for m = 1..m_max, both phases, is listed (api.md)
    listed = {(o["m"], o["phase"]) for o in body["orbits"] if o["type"] == "P(m,1,0)"}
    assert listed == {(k, p) for k in (1, 2, 3) for p in ("in", "out")}


def test_rattle_design_defaults_m_max_4_and_echoes_model(client, design):
    m = Design(**design).to_model()
    orbits = _solver_orbits(m, 4)
    body = client.post("/v1/rattle", json={"design": design}).json()
    assert body["m_max"] == 4
    assert body["model"]["kappa"] == pytest.approx(m.kappa, rel=REL)
    _assert_orbits_match(body["orbits"], orbits)


def test_report_matches_solver_report(client, design):
    m = Design(**design).to_model()
    _solver_orbits(m, 2)
    rep = analyse_report(m, m_max=2)
    body = client.post("/v1/report", json={"design": design, "m_max": 2}).json()
    assert body["verdict"] == rep.verdict
    assert body["epsilon_crit"] == pytest.approx(rep.plc.epsilon_crit, rel=REL)
    assert body["silent"] is bool(rep.plc.silent)
    assert body["eccentricity_crit"] == pytest.approx(rep.plc.epsilon_crit * design["pitch_radius"],
                                                      rel=REL)
    _assert_orbits_match(body["orbits"], rep.orbits)
    assert body["verdict_reason"]


def test_report_is_plc_plus_rattle(client, model):
    _solver_orbits(Model(**model), 2)
    plc = client.post("/v1/plc", json={"model": model}).json()
    rattle = client.post("/v1/rattle", json={"model": model, "m_max": 2}).json()
    report = client.post("/v1/report", json={"model": model, "m_max": 2}).json()
    assert {k: report[k] for k in plc} == plc
    assert {k: report[k] for k in rattle} == rattle


def test_rattle_shapes_complex_multipliers_and_nulls(client, model, monkeypatch):
    orbits = [_orbit(), _orbit(phase="in", admissible=False, stable=None, multipliers=(),
                               min_phi=float("nan")),
              _orbit(type="P(1,1,1)", phase=None, sigma=None, sigma_a=0.1, sigma_b=0.6,
                     impact_velocity_b=2e-3, multipliers=np.array([1.5 + 0j, 0.2 - 0.3j]),
                     stable=False, asymptotic={"x": np.float64(np.inf), "flag": np.bool_(True)})]
    import solver.orbits

    monkeypatch.setattr(solver.orbits, "rattle_orbits", lambda m, m_max=4: orbits)
    r = client.post("/v1/rattle", json={"model": model})
    assert r.status_code == 200, r.text
    assert "NaN" not in r.text and "Infinity" not in r.text
    got = r.json()["orbits"]
    assert got[0]["multipliers"][0] == {"real": 0.9, "imag": 0.1, "abs": abs(0.9 + 0.1j)}
    assert got[1]["min_phi"] is None and got[1]["stable"] is None and got[1]["multipliers"] == []
    assert got[2]["phase"] is None and got[2]["sigma_b"] == 0.6
    assert got[2]["multipliers"][1] == {"real": 0.2, "imag": -0.3, "abs": abs(0.2 - 0.3j)}
    assert got[2]["asymptotic"] == {"x": None, "flag": True}


@pytest.mark.parametrize("epsilon_factor, orbits, expected", [
    (0.5, [], "silent"),
    (0.5, [_orbit(stable=False)], "silent"),
    (0.5, [_orbit(admissible=False, stable=None)], "silent"),
    (0.5, [_orbit(stable=False), _orbit(stable=True)], "coexisting"),
    (2.0, [_orbit(stable=True)], "rattle"),
    (2.0, [], "rattle"),
])
def test_report_verdict_on_given_orbits(client, model, monkeypatch, epsilon_factor, orbits, expected):
    model["epsilon"] = epsilon_factor * analyse_plc(Model(**model)).epsilon_crit
    import solver.orbits

    # service imports rattle_orbits lazily, from solver.orbits
    monkeypatch.setattr(solver.orbits, "rattle_orbits", lambda m, m_max=4: orbits)
    body = client.post("/v1/report", json={"model": model}).json()
    assert body["verdict"] == expected
    assert body["silent"] is (epsilon_factor < 1)


def test_verdict_is_vectorised():
    out = verdict(np.array([True, True, False]), np.array([False, True, True]))
    assert out.tolist() == ["silent", "coexisting", "rattle"]
    assert verdict(True, False) == "silent"


def test_has_stable_rattle_needs_admissible_and_stable_true():
    assert not has_stable_rattle([_orbit(admissible=False, stable=True)])
    assert not has_stable_rattle([_orbit(stable=None)])
    assert has_stable_rattle([_orbit(stable=False), _orbit(stable=True)])
