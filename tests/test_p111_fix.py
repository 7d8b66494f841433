"""Issue 11 follow-ups: P(1,1,1) events of a pump whose Y shaft has no drag (zeta -> 1)."""

import numpy as np

from solver.boundaries import conditions as C
from solver.boundaries.events import one_parameter_events
from solver.model import MODEL_FIELDS, Model
from solver.orbits import p111_orbits_batch

ZETA_ONE = 1.0 - 2.0 ** -53    # one ulp below 1: lam_Y = 1.4e-20


def _p111(events, kind=None):
    return [e for e in events if e.orbit == "P(1,1,1)" and (kind is None or e.kind == kind)]


def test_zeta_one_ulp_below_one_has_one_fold_pair_not_hundreds():
    """zeta = 1 - 2^-53 (lam_Y = 1.4e-20): E(u) -> e* on both sides of u = 1/2 and is flat there
    to its rounding; its noise gave ~250 spurious fold pairs (15 s, 'budget' over HTTP). The
    rounding-gauged fold cancellation (p111_events._resolved_folds) leaves the one fold pair.
    Independent check: the certified search at zeta = 1 - 1e-8 (lam_Y = 1.25e-12, where it
    still certifies; the orbits depend smoothly on lam_Y) finds 2 orbits at 6.7e-5 and 4 at 6.9e-5,
    so exactly one pair is born between, and the same search at the two zetas places it at the
    same epsilon to 1e-4 (relative)."""
    ev = one_parameter_events(Model(1e-4, 1000.0, 1e-4, 2e-5, 0.2, ZETA_ONE), "epsilon", 0.0, 1e-3)
    ex = _p111(ev, "existence")
    assert len(ex) == 2, ex
    assert all(e.becomes == "exists" for e in ex)
    assert ex[0].value == ex[1].value
    e_fold = ex[0].value
    assert 6.7e-5 < e_fold < 6.9e-5
    # the certified search (an independent computation) at lam_Y = 1.25e-12
    eps = np.array([6.7e-5, 6.9e-5])
    mm = C._unchecked({k: np.array([getattr(Model(1e-4, 1000.0, 1e-4, e, 0.2, 1 - 1e-8), k)
                                    for e in eps], float) for k in MODEL_FIELDS})
    below, above = p111_orbits_batch(mm)
    assert [len(below), len(above)] == [2, 4]
    # the pair born: the two orbits above that have no partner below (sigma_A 0.4775, 0.5225)
    born = sorted(o["sigma_a"] for o in above
                  if min(abs(o["sigma_a"] - b["sigma_a"]) for b in below) > 1e-3)
    np.testing.assert_allclose(born, [0.47752, 0.52249], atol=1e-4)
    # ranked among the orbits the graph resolves (those two only: the orbits within ~1e-12 of
    # u_A = 1/2, sigma_A ~ 1/2 and ~ 1, are below its resolution, README): indices 0 and 1
    assert sorted(e.index for e in ex) == [0, 1]
    ev8 = one_parameter_events(Model(1e-4, 1000.0, 1e-4, 2e-5, 0.2, 1 - 1e-8), "epsilon", 0.0, 1e-3)
    ex8 = _p111(ev8, "existence")
    assert len(ex8) == 2
    assert abs(ex8[0].value / e_fold - 1) < 1e-4
    # the other P(1,1,1) events are those of zeta = 1 - 1e-8 (same kinds, values to 1e-6)
    rest = sorted((e.kind, e.face or "", e.becomes) for e in _p111(ev) if e.kind != "existence")
    rest8 = sorted((e.kind, e.face or "", e.becomes) for e in _p111(ev8) if e.kind != "existence")
    assert rest == rest8 and len(rest) == 8
    v = np.sort([e.value for e in _p111(ev) if e.kind != "existence"])
    v8 = np.sort([e.value for e in _p111(ev8) if e.kind != "existence"])
    np.testing.assert_allclose(v, v8, rtol=1e-6)
