"""Regressions found by schemathesis on /v1/boundaries, pinned at the solver."""

import numpy as np

from solver.boundaries.events import one_parameter_events
from solver.model import Model


def test_p111_graph_with_an_overdamped_model_is_answered_not_a_zero_division():
    # delta = 999999: det M(u) underflows to 0 on the P(1,1,1) graph; the compiled kernel raised
    # ZeroDivisionError (a 500). The answer: the silent state is never lost in the range
    # (epsilon_crit ~ delta / pi), and no orbit exists at such damping.
    ev = one_parameter_events(Model(999999.0, 1000.0, 1e-4, 2e-5, 0.2, 0.0), "epsilon", 0.0, 1e-3)
    assert ev == []
    # the same pump with ordinary damping still has its events (the fix changed nothing there)
    ev = one_parameter_events(Model(1e-4, 1000.0, 1e-4, 2e-5, 0.2, 0.0), "epsilon", 0.0, 1e-3,
                              p111=False)
    assert {e.kind for e in ev} >= {"plc", "existence"}
    assert all(np.isfinite(e.value) for e in ev)
