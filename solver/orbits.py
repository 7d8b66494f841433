"""Rattle orbits of the impacting model (section 3): P(m,1,0), P(1,1,1) and their stability.

Work in progress: the public interface is fixed here so that the service can be built on it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class Orbit:
    """One periodic impacting orbit (scalar model).

    Attributes
    ----------
    type : "P(m,1,0)" or "P(1,1,1)"
    m : period in revolutions
    phase : "in" or "out" for P(m,1,0); None for P(1,1,1)
    exists : the defining equations have a solution ((18): |arcsin argument| <= 1)
    admissible : the solution stays inside the freeplay band between its impacts
    sigma : impact phase in [0, 1) (P(m,1,0)); None otherwise
    sigma_a, sigma_b : impact phases at +beta and -beta (P(1,1,1)); None otherwise
    impact_velocity : relative velocity |Psi| at the +beta impact [rad per revolution]
    impact_velocity_b : |Psi| at the -beta impact (P(1,1,1)); None otherwise
    min_phi, max_phi : extremes of Phi over the flight(s) [rad]
    stable : all multipliers inside the unit circle (None when not admissible)
    multipliers : eigenvalues of the linearised impact-to-impact map (complex), empty if n/a
    asymptotic : the paper's asymptotic values ((19), (22)/(23)) evaluated beside the exact ones
    """

    type: str
    m: int
    phase: str | None
    exists: bool
    admissible: bool
    sigma: float | None = None
    sigma_a: float | None = None
    sigma_b: float | None = None
    impact_velocity: float | None = None
    impact_velocity_b: float | None = None
    min_phi: float | None = None
    max_phi: float | None = None
    stable: bool | None = None
    multipliers: tuple = ()
    asymptotic: dict = field(default_factory=dict)


def rattle_orbits(model, m_max: int = 4, p111: bool = True) -> list[Orbit]:
    """Every P(m,1,0) orbit for m = 1..m_max, both phases (existing or not), then P(1,1,1) orbits."""
    raise NotImplementedError
