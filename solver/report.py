"""Report: silent-operation analysis and rattle orbits combined into one verdict.

Verdicts (physics.md, "What the numbers mean to a pump designer"):

- ``"rattle"``: no silent (PLC) state exists, epsilon >= epsilon_crit: the pump must rattle;
- ``"coexisting"``: a silent state exists *and* some rattle orbit is admissible and stable, so
  which one the pump sits in depends on its history (start-up state);
- ``"silent"``: a silent state exists and no admissible stable rattle orbit was found.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .model import as_model
from .orbits import Orbit, rattle_orbits
from .plc import PLCResult, analyse_plc

VERDICTS = ("silent", "coexisting", "rattle")


def has_stable_rattle(orbits) -> bool:
    """True when some orbit is admissible and stable (``stable is True``; None means unknown)."""
    return any(o.admissible and o.stable is True for o in orbits)


def verdict(silent, stable_rattle):
    """The verdict from ``silent`` and ``stable_rattle`` (bools or boolean arrays, broadcast)."""
    out = np.where(
        np.asarray(silent, bool),
        np.where(np.asarray(stable_rattle, bool), "coexisting", "silent"),
        "rattle",
    )
    return str(out) if out.ndim == 0 else out


def verdict_reason(v: str) -> str:
    """One sentence a pump designer can read."""
    return {
        "silent": "A silent (permanent-contact) state exists and no admissible stable rattle "
        "orbit was found: the pump runs quietly.",
        "coexisting": "A silent state exists, but so does an admissible stable rattle orbit: "
        "which one the pump settles in depends on its start-up history.",
        "rattle": "No silent state exists at this eccentricity (margin <= 1): the pump rattles.",
    }[v]


@dataclass(frozen=True)
class Report:
    """Silent-operation and rattle analysis of one scalar model.

    Attributes
    ----------
    plc : the :class:`~solver.plc.PLCResult`
    orbits : list of :class:`~solver.orbits.Orbit`
    verdict : "silent", "coexisting" or "rattle"
    """

    plc: PLCResult
    orbits: list[Orbit]
    verdict: str


def analyse_report(model, m_max: int = 4) -> Report:
    """PLC analysis, rattle orbits up to ``m_max`` and the verdict for one scalar model."""
    m = as_model(model)
    plc = analyse_plc(m)
    orbits = rattle_orbits(m, m_max=m_max)
    return Report(plc=plc, orbits=orbits, verdict=verdict(plc.silent, has_stable_rattle(orbits)))
