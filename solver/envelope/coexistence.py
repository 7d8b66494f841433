"""The rattle side of the envelope: the speed intervals where an admissible stable rattle orbit
(P(m,1,0), m <= m_max, or P(1,1,1)) coexists with the silent state, with the drag law.

Ends: every speed where the state of some orbit or of the silent state changes is an event of
:func:`solver.boundaries.events.lines_events` (PLC margin = 1, P(m,1,0) existence folds,
face touches, multipliers through -1, +1 or the unit circle; P(1,1,1) events too when asked),
each the root of its own defining condition (solver.boundaries.conditions) located by a
bracketing solver on that condition, not by bisection of a flag. The pump moves along speed
with the drag law through :class:`SpeedWithDrag` (the model at each speed is
:func:`solver.envelope.core.models_along_speed`). Between two consecutive events nothing
changes, so one evaluation per segment (at its midpoint: :func:`solver.orbits.pm10_orbits`
vectorised over the midpoints' models, and solver.plc's margin) gives the state of the whole
segment; coexisting segments next to each other are merged. Completeness is that of the events
(their module docstring); tests/test_envelope_coexistence.py checks the intervals against a
dense speed grid of the exact orbit flags.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..boundaries.events import lines_events
from ..boundaries.params import Along
from ..errors import DomainError
from ..model import Design
from ..orbits import p111_orbits
from ..orbits.pm10 import pm10_orbits
from ..plc import epsilon_crit
from .core import check_exponent, check_speed_range, drag_scale, models_along_speed


@dataclass(frozen=True)
class SpeedWithDrag(Along):
    """The pump moved along speed_rpm with the drag law c_i(N) = c_i (N/N0)^p."""

    exponent: float = 0.0

    def design_fields(self, values) -> dict:
        """Design keys (arrays) at speeds ``values`` [rpm] (the hook lines_events reads)."""
        v = np.asarray(values, float)
        f = drag_scale(v, self.design.speed_rpm, self.exponent)
        d = {k: np.full(v.shape, float(x)) for k, x in self.design.as_dict().items()}
        d.update(damping_x=float(self.design.damping_x) * f, damping_y=float(self.design.damping_y) * f,
                 speed_rpm=v)
        return d

    def models(self, values):
        return models_along_speed(self.design, values, self.exponent)


@dataclass(frozen=True)
class Coexistence:
    """Where a stable admissible rattle orbit coexists with the silent state.

    Attributes
    ----------
    intervals : list of {"speed_rpm": [lo, hi], "orbits": [names]} [rpm], sorted
    events : the events along speed (solver.boundaries.events.Event), sorted
    m_max : periods searched
    p111 : whether P(1,1,1) was searched
    """

    intervals: list
    events: list
    m_max: int
    p111: bool


def _orbit_names(pm, j) -> list[str]:
    names = []
    ok = pm.admissible[j] & pm.stable[j]
    for mi, ph in zip(*np.nonzero(ok)):
        names.append(f"P({mi + 1},1,0) {'in' if ph == 0 else 'out'}")
    return names


def coexistence(design: Design, speed_range, exponent: float = 0.0, m_max: int = 4,
                p111: bool = False, wall_seconds: float | None = None) -> Coexistence:
    """Speed intervals [rpm] where the silent state and an admissible stable P(m,1,0) (or, with
    ``p111``, P(1,1,1)) both exist (module docstring). ``wall_seconds`` bounds the P(1,1,1)
    search (solver.boundaries.events.BudgetExceeded beyond it)."""
    lo, hi = (float(x) for x in speed_range)
    check_speed_range(lo, hi)
    check_exponent(exponent)
    if not (isinstance(m_max, (int, np.integer)) and 1 <= m_max <= 8):
        raise DomainError("m_max", m_max, "must be an integer in [1, 8]")
    line = SpeedWithDrag("speed_rpm", design, design.to_model(), float(exponent))
    events = lines_events([(line, lo, hi)], m_max=int(m_max), p111=p111,
                          wall_seconds=wall_seconds)[0]
    cuts = np.unique(np.concatenate([[lo, hi], [e.value for e in events if lo < e.value < hi]]))
    mids = 0.5 * (cuts[:-1] + cuts[1:])
    models = models_along_speed(design, mids, exponent)
    silent = epsilon_crit(models) > np.asarray(models.epsilon)
    pm = pm10_orbits(models, int(m_max))
    names = []
    for j in range(mids.size):
        nj = _orbit_names(pm, j) if silent[j] else []
        if silent[j] and p111:
            mj = models_along_speed(design, float(mids[j]), exponent)
            for k, o in enumerate(p111_orbits(mj)):
                if o.get("admissible") and o.get("stable"):
                    nj.append(f"P(1,1,1) {k}")
        names.append(nj)
    intervals = []
    for j in range(mids.size):
        if not names[j]:
            continue
        if intervals and intervals[-1]["speed_rpm"][1] == float(cuts[j]):
            intervals[-1]["speed_rpm"][1] = float(cuts[j + 1])
            intervals[-1]["orbits"] = sorted(set(intervals[-1]["orbits"]) | set(names[j]))
        else:
            intervals.append({"speed_rpm": [float(cuts[j]), float(cuts[j + 1])], "orbits": sorted(names[j])})
    return Coexistence(intervals=intervals, events=events, m_max=int(m_max), p111=bool(p111))
