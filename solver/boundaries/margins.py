"""Margins in every direction: how far each design parameter of a pump may move, up and down,
before the nearest boundary that changes what the pump can do (solver.boundaries.events).

A boundary counts for a margin when it changes the silent state (``plc``) or whether some
P(m,1,0) (m <= m_max) is an admissible stable orbit, i.e. a rattle state the pump can sit in;
events of orbits that are not, and stay not, real stable motions do not. P(1,1,1) is left out
here (its search is costlier; POST /v1/boundaries lists its events).

Search range per parameter (stated in every margin): a factor of 10 each way, inside the
parameter's accepted range; eta and zeta move by 0.5 each way inside (-0.99, 0.99); a zero
eccentricity (epsilon) is searched up to 10 epsilon_crit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model import DESIGN_FIELDS, MODEL_FIELDS, Design, Model
from ..plc import epsilon_crit
from . import conditions as C
from .events import Event, lines_events
from .params import OPEN_UNIT, UNITS, along, parameter_range

FACTOR = 10.0
SHIFT = 0.5
OPEN_LIMIT = 0.99


@dataclass(frozen=True)
class Margin:
    """The nearest margin-relevant boundary along one parameter, one way (module docstring).

    Attributes
    ----------
    parameter, direction : the parameter and "up" or "down"
    range : (lo, hi) searched [parameter's unit]
    value : the boundary's value, None when none in range
    factor : value / own value (None for eta, zeta, zero own value or no boundary)
    event : the :class:`Event` (None when none)
    text : one sentence
    """

    parameter: str
    direction: str
    range: tuple
    value: float | None
    factor: float | None
    event: Event | None
    text: str


def search_range(al, parameter: str) -> tuple[float, float, float]:
    """(lo, v0, hi) searched around the pump's own value v0 (module docstring)."""
    v0 = al.value
    plo, phi, open_ = parameter_range(parameter)
    if parameter in OPEN_UNIT:
        return max(-OPEN_LIMIT, v0 - SHIFT), v0, min(OPEN_LIMIT, v0 + SHIFT)
    if v0 == 0.0:
        ec = float(np.asarray(epsilon_crit(al.model)))
        scale = 1.0 if parameter == "epsilon" else float(al.design.pitch_radius)
        return 0.0, 0.0, min(phi, FACTOR * ec * scale)
    return max(plo, v0 / FACTOR), v0, min(phi, v0 * FACTOR)


def _name(m, phase):
    return f"P({m},1,0) {phase} phase"


def _attractor(e: Event) -> bool:
    """The orbit is an admissible stable motion just above the event."""
    return e.becomes != "gone" and bool(e.admissible) and bool(e.stable)


def _state_at(al, v, m_max):
    """{(m, phase): admissible and stable} and silent, at parameter value v."""
    mod = al.models(v)
    pc = C.pm10_conditions(mod, m_max)
    st = {(m, ph): bool(pc.admissible[m - 1, k] and pc.stable[m - 1, k])
          for m in range(1, m_max + 1) for k, ph in enumerate(("in", "out"))}
    return st, bool(C.plc(mod) > 0)


def _what(e: Event, up: bool, gained: bool) -> str:
    if e.orbit == "PLC":
        return "a silent state appears" if gained else "the silent state is lost"
    o = _name(e.m, e.phase)
    return (f"an admissible stable {o} appears" if gained
            else f"the admissible stable {o} is lost")


def _fmt(v):
    return f"{v:.4g}"


def pump_margins(pump, m_max: int = 4, parameters=None) -> list[Margin]:
    """Margins of ``pump`` (a Model or a Design) along each of its parameters, up and down.

    ``parameters`` defaults to the design keys for a Design and the model keys for a Model.
    """
    if parameters is None:
        parameters = DESIGN_FIELDS if isinstance(pump, Design) else MODEL_FIELDS
    alongs, ranges = [], []
    for p in parameters:
        al = along(pump, p)
        lo, v0, hi = search_range(al, p)
        alongs.append(al)
        ranges.append((lo, v0, hi))
    specs = [(al, lo, hi) for al, (lo, v0, hi) in zip(alongs, ranges) if lo < hi]
    evs = iter(lines_events(specs, m_max=m_max, p111=False))
    out = []
    for p, al, (lo, v0, hi) in zip(parameters, alongs, ranges):
        events = next(evs) if lo < hi else []
        unit = UNITS[p]
        u = "" if unit == "-" else f" {unit}"
        for direction in ("up", "down"):
            a, b = (v0, hi) if direction == "up" else (lo, v0)
            if not a < b:
                continue
            found = _nearest(al, events, v0, a, b, direction, m_max)
            if found is None:
                span = f"to {_fmt(b)}{u}" if direction == "up" else f"to {_fmt(a)}{u}"
                text = (f"{p} may {'grow' if direction == 'up' else 'fall'} {span} without "
                        f"crossing a boundary (searched [{_fmt(a)}, {_fmt(b)}]{u})")
                out.append(Margin(p, direction, (a, b), None, None, None, text))
                continue
            e, gained = found
            factor = (e.value / v0) if (v0 != 0 and p not in OPEN_UNIT) else None
            what = _what(e, direction == "up", gained)
            if factor is not None:
                amount = f"by {factor:.3g}x" if direction == "up" else f"by {1 / factor:.3g}x"
                text = (f"{p} may {'grow' if direction == 'up' else 'fall'} {amount} (to "
                        f"{_fmt(e.value)}{u}) before {what}")
            else:
                text = f"{p} may move {direction} to {_fmt(e.value)}{u} before {what}"
            out.append(Margin(p, direction, (a, b), e.value, factor, e, text))
    return out


def _nearest(al, events, v0, a, b, direction, m_max):
    """The first margin-relevant event met moving from v0 towards a (down) or b (up), with
    whether the state it changes is gained in the direction of travel."""
    inside = [e for e in events if a <= e.value <= b and e.value != v0]
    if direction == "up":
        cur, silent = _state_at(al, v0, m_max) if inside else ({}, True)
        # state just above v0: events exactly at v0 are already passed
        for e in sorted(inside, key=lambda e: e.value):
            if e.orbit == "PLC":
                return e, e.becomes == "silent"
            key = (e.m, e.phase)
            new = _attractor(e)
            if new != cur[key]:
                return e, new
            cur[key] = new
        return None
    # down: the state below an event is the state above the next lower event of the same orbit
    # (or the state at a)
    if not inside:
        return None
    low, _ = _state_at(al, a, m_max)
    by_orbit = {}
    for e in sorted(inside, key=lambda e: e.value):
        if e.orbit == "PLC":
            continue
        by_orbit.setdefault((e.m, e.phase), []).append(e)
    below = {}
    for key, lst in by_orbit.items():
        prev = low[key]
        for e in lst:
            above = _attractor(e)
            below[id(e)] = (prev, above)
            prev = above
    for e in sorted(inside, key=lambda e: -e.value):
        if e.orbit == "PLC":
            return e, e.becomes == "rattle"      # moving down across it, the silent state is gained
        pb, pa = below[id(e)]
        if pb != pa:
            return e, pb
    return None
