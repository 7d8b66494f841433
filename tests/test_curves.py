"""Two-parameter boundary curves (solver.boundaries.curves): vertices on their conditions, no
boundary missed by a brute-force grid, the existence curve against (18) in closed form, and fold
points and closed curves on a synthetic condition."""

import numpy as np
import pytest

from solver.boundaries import conditions as cond
from solver.boundaries import curves as cv
from solver.model import Design, Model

PUMP = Model(1e-4, 1e3, 1e-4, 2e-5, 0.2, 0.0)
RECT = ("delta", (1e-5, 3e-3), "epsilon", (1e-10, 5e-4))


@pytest.fixture(scope="module")
def fig4():
    return cv.boundary_curves(PUMP, *RECT, ms=(1, 2), wall_seconds=120)


def _conditions_at(values, curve):
    """The curve's condition evaluated independently (conditions.py on Models built here)."""
    d, e = values[:, 0], values[:, 1]
    mod = Model(d, PUMP.kappa, PUMP.beta, e, PUMP.eta, PUMP.zeta)
    if curve["kind"] == "plc":
        return cond.plc(mod)
    if curve["kind"] == "existence":
        return cond.pm10_existence(mod, curve["m"])[:, curve["m"] - 1]
    pm = cond.pm10_conditions(mod, curve["m"])
    k = 0 if curve["phase"] == "in" else 1
    if curve["kind"] == "admissibility":
        arr = pm.minus_face if curve["face"] == "minus" else pm.plus_face
    else:
        arr = getattr(pm, curve["kind"])
    return arr[:, curve["m"] - 1, k]


def test_every_vertex_satisfies_its_condition(fig4):
    """|F| <= 1e-9 at every vertex of every curve, evaluated independently of the tracer."""
    assert fig4["reason"] == "complete"
    kinds = {c["kind"] for c in fig4["curves"]}
    assert {"plc", "existence", "admissibility", "period_doubling"} <= kinds
    for c in fig4["curves"]:
        f = _conditions_at(np.asarray(c["values"]), c)
        assert np.all(np.abs(f) <= 1e-9), c["name"]


def test_existence_curve_is_eq18_closed_form(fig4):
    """The existence curves lie on epsilon = |rhs of (18)|(delta) to 1e-9 relative."""
    for c in fig4["curves"]:
        if c["kind"] != "existence":
            continue
        v = np.asarray(c["values"])
        ref = cond.pm10_fold_epsilon(Model(v[:, 0], PUMP.kappa, PUMP.beta, v[:, 1], PUMP.eta,
                                           PUMP.zeta), c["m"])[:, c["m"] - 1]
        np.testing.assert_allclose(v[:, 1], ref, rtol=1e-9)


def test_brute_force_grid_finds_no_unexplained_sign_change(fig4):
    """On an 81 x 81 grid over the rectangle, every cell edge where a condition changes sign is
    crossed by a returned curve of that condition (or its root lies within the chord's sagitta,
    2.5e-3 of the scaled square, of one)."""
    plane = cv.Plane(PUMP, *RECT, (1, 2))
    a, b, col, fa, fb = cv._crossings(plane, 81)
    assert len(a) > 100
    curves = [{"column": c["column"], "z": plane.scaled(*np.asarray(c["values"]).T)}
              for c in fig4["curves"]]
    ok = cv.explained(curves, a, b, col, fa, fb)
    missing = {plane.conds[int(c)].name for c in col[~ok]}
    assert ok.all(), missing


def test_design_rectangle_speed_and_eccentricity():
    """Speed and eccentricity in design units: the PLC curve is eccentricity = eccentricity_crit
    at each speed (solver.plc), to 1e-9 relative."""
    from solver.plc import epsilon_crit
    des = Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, 1e-6, 3000.0)
    res = cv.boundary_curves(des, "speed_rpm", (1000.0, 6000.0), "eccentricity", (1e-8, 4e-6),
                             ms=(1,), wall_seconds=120)
    plc = [c for c in res["curves"] if c["kind"] == "plc"]
    assert plc
    for c in plc:
        v = np.asarray(c["values"])
        mods = Design(0.06, 0.04, 2.5e-4, 2.5e-4, 5e7, 0.05, 2e-5, v[:, 1], v[:, 0]).to_model()
        np.testing.assert_allclose(v[:, 1] / 0.05, epsilon_crit(mods), rtol=1e-9)


class _Synthetic(cv.Plane):
    """A plane whose one condition is a circle and a line: folds in both coordinates, a closed
    curve, and an open curve from edge to edge."""

    def __init__(self):
        super().__init__(PUMP, *RECT, (1,))
        self.conds = [cv.Condition("circle", "circle", None, None, None, None, 0),
                      cv.Condition("line", "line", None, None, None, None, 1)]

    def evaluate(self, z):
        z = np.clip(np.asarray(z, float), 0, 1)
        self.evaluations += 1
        circle = (z[:, 0] - 0.5) ** 2 + (z[:, 1] - 0.45) ** 2 - 0.3 ** 2
        line = z[:, 1] - 0.1 - 0.3 * z[:, 0] ** 2
        return np.column_stack([circle, line])


def test_tracer_closes_circles_and_passes_folds():
    """A circle (two folds in each coordinate) comes back closed with every vertex on it to
    1e-11; a parabola runs from edge to edge."""
    res = cv.boundary_curves(None, *RECT, plane=_Synthetic(), seed=12)
    circ = [c for c in res["curves"] if c["name"] == "circle"]
    assert len(circ) == 1 and circ[0]["closed"]
    z = circ[0]["z"]
    np.testing.assert_allclose(np.hypot(z[:, 0] - 0.5, z[:, 1] - 0.45), 0.3, atol=1e-11)
    ang = np.unwrap(np.arctan2(z[:, 1] - 0.45, z[:, 0] - 0.5))
    assert abs(abs(ang[-1] - ang[0]) - 2 * np.pi) < 0.2
    line = [c for c in res["curves"] if c["name"] == "line"]
    assert len(line) == 1 and line[0]["ends"] == ["edge", "edge"]
    np.testing.assert_allclose(np.sort(line[0]["z"][[0, -1], 0]), [0.0, 1.0], atol=1e-12)
