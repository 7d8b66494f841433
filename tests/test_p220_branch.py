"""The example's doubled branch P(2,2,0) near epsilon = 6.4e-05: no branch point but a fold pair.

The coarse continuation (README example, 200 points) reports a "fold" (det(I - J) through zero)
between two points of the doubled branch, bracketed but not located, with the tangent's epsilon
component positive at both ends. Followed with 8x shorter steps from the point before, the
doubled branch passes: det(I - J) stays negative (its nearest approach to zero is ~1e-5, the
closest real multiplier stays below +1) and epsilon keeps growing. The point after the bracket lies
on another sheet: followed back, it turns at an existence fold (epsilon minimum, det(I - J) = 0
there, located on the tangent's epsilon component), where a second pair of doubled orbits is
born: an imperfect (unfolded) branch point, as for P(1,1,1) (damping breaks the mirror symmetry).
The coarse step jumped across the gap between the two sheets."""

import time

import numpy as np

from solver.boundaries import continuation as K
from solver.boundaries.params import along
from solver.model import Model

MODEL = Model(1e-4, 1e3, 1e-4, 2e-5, 0.2)


def _doubled():
    br = K.continue_orbit(MODEL, "epsilon", (1e-9, 1e-4),
                          {"orbit": "P(m,1,0)", "m": 1, "phase": "in"}, points=200, wall_seconds=60)
    ch = br.children[0]
    prob = K._Problem(along(MODEL, "epsilon"), ch.spec, 1e-9, 1e-4)
    return ch, prob


def _y(prob, ch, k):
    return np.concatenate([ch.states[k].ravel(), [prob.scaled(ch.values[k])]])


def _fold_test(prob, y):
    return K._point_tests(prob, y, "fold")


def test_doubled_branch_fold_near_6_4e_05_is_a_fold_pair_not_a_branch_point(monkeypatch):
    # the coarse march as it was before steps crossing a multiplier test's zero were refined
    # (REFINE_FRACTION): it jumps to the other sheet, which this test then examines
    monkeypatch.setattr(K, "REFINE_FRACTION", np.inf)
    ch, prob = _doubled()
    ev = [e for e in ch.events if e["kind"] == "fold"]
    assert len(ev) == 1 and not ev[0]["located"] and 6.2e-5 < ev[0]["value"] < 6.7e-5
    k = int(np.floor(ev[0]["position"]))
    ya, yb = _y(prob, ch, k), _y(prob, ch, k + 1)
    assert _fold_test(prob, ya) < 0 < _fold_test(prob, yb)
    assert ch.tangents[k][-1] > 0.1 and ch.tangents[k + 1][-1] > 0.1
    deadline = time.monotonic() + 120
    # 1. the doubled branch from the point before, in short steps: no +1 crossing, no turn
    ys, ts, _ = K._march(prob, ya, ch.tangents[k], 40, 0.002, deadline)
    eps = np.array([prob.value(y) for y in ys])
    fold = np.array([_fold_test(prob, y) for y in ys])
    tp = np.array([t[-1] for t in ts])
    assert eps[-1] > ch.values[k + 1]                 # it passes the coarse bracket
    assert np.all(fold < -5e-6), fold.max()           # det(I - J) never reaches zero
    assert np.all(tp > 0.01) and np.all(np.diff(eps) > 0)
    # 2. the point after, followed back: an existence fold (epsilon minimum) with det(I - J) = 0
    yr, tr, _ = K._march(prob, yb, -ch.tangents[k + 1], 40, 0.002, deadline)
    tpr = np.array([t[-1] for t in tr])
    j = int(np.nonzero(np.sign(tpr[:-1]) != np.sign(tpr[1:]))[0][0])
    t_ref = tr[j]
    y_f = K._locate_between(prob, yr[j], yr[j + 1], lambda y: float(prob.tangent(y, t_ref)[-1]),
                            t=t_ref)
    assert y_f is not None and not isinstance(y_f, K._Unlocated)
    e_fold = float(prob.value(y_f))
    ef_all = np.array([prob.value(y) for y in yr])
    assert np.all(ef_all >= e_fold * (1 - 1e-12))    # a minimum of epsilon on that sheet
    scale = max(abs(_fold_test(prob, yr[0])), abs(_fold_test(prob, yr[-1])))
    assert abs(_fold_test(prob, y_f)) < 1e-3 * scale  # a multiplier +1 there (the fold itself)
    # the fold lies inside the coarse bracket but off the followed branch
    assert ch.values[k] < e_fold < ch.values[k + 1]
    assert abs(e_fold - 6.3950815123e-5) < 1e-14, e_fold
    # independent of the located point: a 10x finer march across the fold comes down to it
    yz, _, _ = K._march(prob, yr[max(j - 1, 0)], tr[max(j - 1, 0)], 60, 0.0002, deadline)
    ez = np.array([prob.value(y) for y in yz])
    assert ez.min() >= e_fold * (1 - 1e-12) and ez.min() < e_fold * (1 + 1e-6), ez.min()
    # 3. three distinct doubled orbits just above the fold (the branch and the new pair)
    e3 = e_fold * (1 + 2e-3)
    pts = []
    for seq in (ys, yr[:j + 1], yr[j + 1:]):
        i = int(np.argmin([abs(prob.value(y) - e3) for y in seq]))
        y3, _ = prob.correct(seq[i], None, fix_p=prob.scaled(e3))
        assert y3 is not None and np.max(np.abs(prob.f(y3))) < 1e-9
        pts.append(y3[:-1])
    d = [np.max(np.abs(pts[a] - pts[b])) for a, b in ((0, 1), (0, 2), (1, 2))]
    assert min(d) > 1e-4, d


def test_refined_march_stays_on_the_doubled_branch_and_equals_a_fine_continuation():
    """With steps that cross a multiplier test's zero refined (the default), the 200-point
    continuation stays on the doubled branch: no fold near 6.4e-05, and its events are those of
    an 8x finer continuation (1600 points), each located, to 1e-10 relative."""
    ch, _ = _doubled()
    fine = K.continue_orbit(MODEL, "epsilon", (1e-9, 1e-4),
                            {"orbit": "P(m,1,0)", "m": 1, "phase": "in"}, points=1600,
                            wall_seconds=120).children[0]
    got = [(e["kind"], e["value"]) for e in ch.events]
    want = [(e["kind"], e["value"]) for e in fine.events]
    assert [k for k, _ in got] == [k for k, _ in want] == ["period_doubling"] * 3
    assert all(e["located"] for e in ch.events)
    for (_, a), (_, b) in zip(got, want):
        assert abs(a - b) < 1e-10 * b, (a, b)
    assert abs(got[2][1] - 6.8286394780e-5) < 1e-14
