from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..models.orbit_start_orbit import OrbitStartOrbit
from ..models.orbit_start_phase import OrbitStartPhase
from ..types import UNSET, Unset

T = TypeVar("T", bound="OrbitStart")


@_attrs_define
class OrbitStart:
    """Start on a rattle orbit of the impacting model, as listed by POST /v1/rattle.

    Attributes:
        orbit (OrbitStartOrbit): Orbit family: `P(m,1,0)` (one +beta impact every m revolutions) or `P(1,1,1)` (one
            impact on each face per revolution) [-].
        m (int | Unset): Period of a P(m,1,0) orbit [rev]. Default: 1.
        phase (OrbitStartPhase | Unset): P(m,1,0) phase: `in` (impact near sigma = 0) or `out` (near sigma = 1/2) [-].
            Default: "in".
        index (int | Unset): Which P(1,1,1) orbit, in the order of POST /v1/rattle [-]. Default: 0.
    """

    orbit: OrbitStartOrbit
    m: int | Unset = UNSET
    phase: OrbitStartPhase | Unset = UNSET
    index: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        orbit = self.orbit.value

        m = self.m

        phase: str | Unset = UNSET
        if not isinstance(self.phase, Unset):
            phase = self.phase.value

        index = self.index

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "orbit": orbit,
            }
        )
        if m is not UNSET:
            field_dict["m"] = m
        if phase is not UNSET:
            field_dict["phase"] = phase
        if index is not UNSET:
            field_dict["index"] = index

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        orbit = OrbitStartOrbit(d.pop("orbit"))

        m = d.pop("m", UNSET)

        _phase = d.pop("phase", UNSET)
        phase: OrbitStartPhase | Unset
        if isinstance(_phase, Unset):
            phase = UNSET
        else:
            phase = OrbitStartPhase(_phase)

        index = d.pop("index", UNSET)

        orbit_start = cls(
            orbit=orbit,
            m=m,
            phase=phase,
            index=index,
        )

        return orbit_start
