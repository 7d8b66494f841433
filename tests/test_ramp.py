"""Run-up and run-down (solver/simulate/ramp.py) against the quasi-static envelope and solve_ivp.

References: the exact PLC analysis at each speed (solver.plc via the envelope's drag law), the
derived ramp margin margin(N) (1 + I_Y dOmega/dt / (c_Y(N) Omega)), and an independent
scipy.integrate.solve_ivp (DOP853) integration of the shaft equations in (q, u, v, alpha) with
terminal events at Phi = +-beta. Tolerances are stated on each assertion.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from solver.envelope import eccentricity_crit_at
from solver.errors import DomainError
from solver.model import Design
from solver.simulate.ramp import Ramp, margin_at_speed, ramp_margin, simulate_ramp

# delta = 0.01, kappa = 1e3, eta = 0.2, beta = 0.015, epsilon = 0.0024 at 3000 rpm: margin 1.36
# there, falling through 1 near 4000 rpm (viscous drag), with stable rattle orbits coexisting
PUMP = Design(0.06, 0.04, 0.025, 0.025, 5e7, 0.05, 1.5e-3, 1.2e-4, 3000.0)


def test_margin_at_speed_is_the_envelope():
    n = np.array([1000.0, 3000.0, 4500.0, 9000.0])
    for p in (-1.0, 0.0, 1.0):
        ours = margin_at_speed(PUMP, n, p)
        env = eccentricity_crit_at(PUMP, n, p) / PUMP.eccentricity
        np.testing.assert_allclose(ours, env, rtol=1e-13)


@pytest.mark.parametrize("duration", [15.0, 60.0])
def test_run_up_loses_silence_where_the_ramp_margin_crosses_one(duration):
    """The jump sits on the root of the derived ramp margin (to 0.05 % of the speed), while the
    envelope's root (margin = 1 at constant speed) is off by the first-order ramp term
    I_Y dOmega/dt / (c_Y Omega), which is several per cent here."""
    res = simulate_ramp(PUMP, Ramp(3000.0, 5000.0, duration), 0.0)
    up = [j for j in res.jumps if j.direction == "up"]
    assert len(up) == 1 and up[0].from_state == "silent" and up[0].to_state == "rattling"
    leg = res.quasi_static[0]
    n_env, = leg["margin_one_speeds"]
    n_ramp, = leg["ramp_margin_one_speeds"]
    assert abs(up[0].speed_rpm - n_ramp) < 5e-4 * n_ramp
    acc = leg["acceleration_rpm_per_s"]
    shift = PUMP.inertia_y * acc / (PUMP.damping_y * n_env)      # first-order margin change
    assert n_ramp - n_env > 0.5 * shift * n_env                   # run-up: later than the envelope
    assert abs(up[0].speed_rpm - n_env) > 10 * abs(up[0].speed_rpm - n_ramp)


def test_jump_error_against_the_envelope_shrinks_with_the_ramp_rate():
    """Slower ramps jump closer to the envelope's margin = 1 speed, in proportion to the rate."""
    errs = []
    for duration in (15.0, 30.0, 60.0):
        res = simulate_ramp(PUMP, Ramp(3000.0, 5000.0, duration, back=False), 0.0)
        n_env = res.quasi_static[0]["margin_one_speeds"][0]
        errs.append(res.jumps[0].speed_rpm - n_env)
    ratios = np.array(errs[:-1]) / np.array(errs[1:])
    np.testing.assert_allclose(ratios, 2.0, rtol=0.05)             # first order in the rate


def test_silent_revolutions_only_where_the_ramp_margin_exceeds_one():
    res = simulate_ramp(PUMP, Ramp(3000.0, 5000.0, 30.0), -1.0)
    t = res.revolution_time_s
    acc = Ramp(3000.0, 5000.0, 30.0).acceleration(t)
    m = ramp_margin(PUMP, res.revolution_speed_rpm, acc, -1.0)
    assert res.revolution_silent.any() and (~res.revolution_silent).any()
    assert np.all(m[res.revolution_silent] > 1.0 - 1e-3)


def test_hysteresis_run_down_stays_rattling():
    """Silent at the start, rattling from the up-jump on, and still rattling at the start speed
    after the run-down: the coexisting rattle orbit keeps the pump (start-up history)."""
    res = simulate_ramp(PUMP, Ramp(3000.0, 5000.0, 30.0), 0.0)
    assert res.initial_state == "silent" and res.final_state == "rattling"
    assert [j.to_state for j in res.jumps] == ["rattling"]
    assert margin_at_speed(PUMP, 3000.0, 0.0) > 1.3                 # silence was possible


def _reference(design, ramp, p, t_end_s, y0, reg0):
    """solve_ivp of the shaft equations in (q, u, v, alpha), design time units, events at
    Phi = +-beta; returns the contact-change times [s] and regimes."""
    m = design.to_model()
    eta, kap, beta, eps = float(m.eta), float(m.kappa), float(m.beta), float(m.epsilon)
    dx0, dy0 = float(m.delta_x), float(m.delta_y)
    tp = float(design.period)
    tk, nk = ramp.knots()

    def nu(tau):
        t = tau * tp
        return 2 * math.pi * np.interp(t, tk, nk) / design.speed_rpm

    def nudot(tau):
        return 2 * math.pi * float(ramp.acceleration(tau * tp)) * tp / design.speed_rpm

    def rhs(reg):
        def f(tau, y):
            q, u, v, a = y
            n = nu(tau)
            sc = (n / (2 * math.pi)) ** p
            torque = (dx0 + dy0) * sc * n + 2 * nudot(tau)
            phi = q + eps * math.cos(a)
            bb = (phi - reg * beta) if reg else 0.0
            return [u - v, (torque - dx0 * sc * u - kap * bb) / (1 + eta),
                    (-dy0 * sc * v + kap * bb) / (1 - eta), u]
        return f

    q, w, u, a = y0
    y = np.array([q, u, u - w, a])
    tau, reg, out = 0.0, reg0, []
    t_end = t_end_s / tp
    while tau < t_end:
        if reg == 0:
            ev = [lambda t, yy: yy[0] + eps * math.cos(yy[3]) - beta,
                  lambda t, yy: yy[0] + eps * math.cos(yy[3]) + beta]
            ev[0].terminal, ev[0].direction = True, 1
            ev[1].terminal, ev[1].direction = True, -1
        else:
            ev = [lambda t, yy, r=reg: yy[0] + eps * math.cos(yy[3]) - r * beta]
            ev[0].terminal, ev[0].direction = True, -reg
        sol = solve_ivp(rhs(reg), (tau, t_end), y, method="DOP853", rtol=1e-11,
                        atol=[1e-14, 1e-12, 1e-12, 1e-12], events=ev, max_step=0.01)
        hits = [(te[0], i) for i, te in enumerate(sol.t_events) if len(te)]
        if not hits:
            break
        tau, i = min(hits)
        y = sol.y_events[i][0].copy()
        reg = (1 if i == 0 else -1) if reg == 0 else 0
        out.append((tau * tp, reg))
    return out


def test_ramp_matches_solve_ivp():
    """A short fast ramp from an explicit rattling start: the first 10 contact changes agree
    with solve_ivp to 1e-8 s (0.5 ppm of a revolution's 15 ms) and the first 30 enter the same
    regimes. The rattle is sensitive to its state (differences grow about 2x per impact, as in
    solver.simulate's findings), so later changes of two correct integrations drift apart."""
    from solver.simulate import ramp as rm
    ramp = Ramp(3900.0, 4600.0, 1.0, back=False)
    res = simulate_ramp(PUMP, ramp, 0.5, initial={"phi": 0.0155, "psi": 0.0})
    s = rm._setup(PUMP, ramp, 0.5)
    y0, reg0 = rm._explicit_state(s, 0.0155, 0.0)
    ref = _reference(PUMP, ramp, 0.5, 0.2, y0, reg0)
    ours = list(zip(res.change_time_s, res.change_regime))
    assert len(ref) >= 30 and len(ours) >= 30
    np.testing.assert_allclose([t for t, _ in ours[:10]], [t for t, _ in ref[:10]], atol=1e-8)
    assert [int(r) for _, r in ours[:30]] == [r for _, r in ref[:30]]


@pytest.mark.parametrize("kw, field", [
    (dict(speed_rpm_start=0.5, speed_rpm_end=3000, duration_s=1), "ramp.speed_rpm_start"),
    (dict(speed_rpm_start=3000, speed_rpm_end=2e6, duration_s=1), "ramp.speed_rpm_end"),
    (dict(speed_rpm_start=3000, speed_rpm_end=3000, duration_s=1), "ramp.speed_rpm_end"),
    (dict(speed_rpm_start=3000, speed_rpm_end=4000, duration_s=0), "ramp.duration_s"),
    (dict(speed_rpm_start=3000, speed_rpm_end=4000, duration_s=1, hold_s=-1), "ramp.hold_s"),
])
def test_bad_ramps_raise_domain_error(kw, field):
    with pytest.raises(DomainError) as e:
        Ramp(**kw)
    assert e.value.quantity == field


def test_bad_exponent_and_oversized_ramp_raise_domain_error():
    with pytest.raises(DomainError) as e:
        simulate_ramp(PUMP, Ramp(3000, 4000, 1), 3.5)
    assert e.value.quantity == "drag_law.exponent"
    with pytest.raises(DomainError) as e:
        simulate_ramp(PUMP, Ramp(3000, 4000, 1e5), 0.0)
    assert e.value.quantity == "ramp.duration_s"


def test_simulate_route_with_a_ramp_and_its_422s():
    from fastapi.testclient import TestClient

    from app.main import app
    c = TestClient(app)
    d = {k: float(v) for k, v in PUMP.as_dict().items()}
    r = c.post("/v1/simulate", json={"design": d, "ramp": {"speed_rpm_start": 3000,
                                                            "speed_rpm_end": 5000,
                                                            "duration_s": 30}, "points": 5})
    assert r.status_code == 200
    body = r.json()
    up = body["jumps"][0]
    assert up["direction"] == "up" and up["to_state"] == "rattling"
    n_ramp = body["quasi_static"][0]["ramp_margin_one_speeds"][0]
    assert abs(up["speed_rpm"] - n_ramp) < 5e-4 * n_ramp
    for ramp, field in (({"speed_rpm_start": 3000, "speed_rpm_end": 3000, "duration_s": 3},
                         "ramp.speed_rpm_end"),
                        ({"speed_rpm_start": 3000, "speed_rpm_end": 5000, "duration_s": 3000},
                         "ramp.duration_s")):
        r = c.post("/v1/simulate", json={"design": d, "ramp": ramp})
        assert r.status_code == 422 and r.json()["detail"][0]["field"] == field


def test_ramp_job_analysis_equals_the_route(tmp_path):
    import time as _time

    import orjson
    from fastapi.testclient import TestClient

    from app.main import create_app
    from app.settings import Settings
    d = {k: float(v) for k, v in PUMP.as_dict().items()}
    item = {"design": d, "ramp": {"speed_rpm_start": 3000, "speed_rpm_end": 4500,
                                  "duration_s": 5, "back": False}, "points": 8}
    with TestClient(create_app(Settings(db_path=str(tmp_path / "j.sqlite3")))) as c:
        jid = c.post("/v1/jobs", json={"kind": "batch", "analysis": "simulate_ramp",
                                       "items": [item, {"design": d}]}).json()["id"]
        t0 = _time.time()
        while c.get(f"/v1/jobs/{jid}").json()["status"] not in ("done", "failed", "cancelled"):
            assert _time.time() - t0 < 120
            _time.sleep(0.05)
        rows = [orjson.loads(x) for x in c.get(f"/v1/jobs/{jid}/results",
                                                params={"format": "ndjson"}).content.splitlines()]
        assert rows[0] == c.post("/v1/simulate", json=item).json()
        assert rows[1]["error"]["field"] == "ramp"


def _dip_pump():
    """delta = 0.0133, kappa = 33.7 at 3000 rpm: the mesh resonance near 4000 rpm, where the
    margin dips below 1 over 3995.7-4005.7 rpm only; epsilon = 1e-5 is below the P(1,1,0)
    existence bound 0.19 delta^2 there, so the pump is silent on both sides of the dip."""
    r, ibar, tp, c = 0.05, 0.05, 0.02, 0.0133 * 0.05 / 0.02
    return Design(1.2 * ibar, 0.8 * ibar, c, c, 33.7 * ibar / (r * r * tp * tp), r, 2 * r * 0.015,
                  r * 1e-5, 3000.0)


def test_resonance_dip_entry_lags_by_the_ramp_rate():
    """Through the resonance dip the silent state is lost where the envelope's rattle interval
    starts, late by the time the resonant response needs to build up (~1/delta revolutions): the
    lag halves when the ramp is twice as slow (first order in the rate, to 10 %)."""
    from solver.envelope import rattle_intervals
    pump = _dip_pump()
    (lo, hi), = rattle_intervals(pump, 3800.0, 4200.0, pump.eccentricity, 0.0)
    lags = []
    for duration in (60.0, 120.0, 240.0):
        res = simulate_ramp(pump, Ramp(3800.0, 4200.0, duration, back=False), 0.0)
        first = res.jumps[0]
        assert first.from_state == "silent" and first.to_state == "rattling"
        lags.append(first.speed_rpm - lo)
        # silent again after the dip (no rattle orbit exists there), rattling only near it
        assert res.final_state == "silent"
        rattling = ~res.revolution_silent
        assert np.all(res.revolution_speed_rpm[rattling] > lo - 1.0)
    assert all(x > 0 for x in lags)
    np.testing.assert_allclose(np.array(lags[:-1]) / np.array(lags[1:]), 2.0, rtol=0.1)


def test_a_ramp_past_its_compute_budget_is_a_422_naming_duration():
    from app.errors import RequestDomainError
    from app.schemas_simulate import SimulateRequest
    from app.service_simulate import ramp as ramp_route
    d = {k: float(v) for k, v in PUMP.as_dict().items()}
    req = SimulateRequest.model_validate({"design": d, "ramp": {
        "speed_rpm_start": 3000, "speed_rpm_end": 5000, "duration_s": 60}})
    with pytest.raises(RequestDomainError) as e:
        ramp_route(req, wall_seconds=1e-3)
    assert e.value.loc == ("ramp", "duration_s") and e.value.value == 60.0
    assert "compute budget" in e.value.rule


def test_a_ramp_no_double_can_integrate_is_a_422_naming_ramp():
    """Found by schemathesis: duration_s = 5e-324 (schema-valid, > 0) left double precision inside
    the ramp run; it is a domain 422 naming `ramp`, not a solver error on `body`."""
    from fastapi.testclient import TestClient

    from app.main import app

    body = {"design": {"backlash": 2e-05, "damping_x": 0.00025, "damping_y": 0.00025,
                       "eccentricity": 1e-06, "inertia_x": 0.06, "inertia_y": 0.04,
                       "mesh_stiffness": 5e7, "pitch_radius": 0.05, "speed_rpm": 3000.0},
            "ramp": {"back": True, "duration_s": 5e-324, "hold_s": 0, "speed_rpm_end": 5000,
                     "speed_rpm_start": 3000}}
    r = TestClient(app).post("/v1/simulate", json=body)
    assert r.status_code == 422
    d = r.json()["detail"][0]
    assert d["type"] == "domain_error" and d["field"] == "ramp" and "integrated" in d["rule"]
