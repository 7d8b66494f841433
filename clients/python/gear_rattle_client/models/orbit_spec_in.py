from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..models.orbit_spec_in_orbit import OrbitSpecInOrbit
from ..models.orbit_spec_in_phase import OrbitSpecInPhase
from ..types import UNSET, Unset

T = TypeVar("T", bound="OrbitSpecIn")


@_attrs_define
class OrbitSpecIn:
    """The orbit whose branch is followed: `{"orbit": "P(m,1,0)", "m", "phase"}` or
    `{"orbit": "P(1,1,1)", "index"}`.

        Attributes:
            orbit (OrbitSpecInOrbit): Orbit family: `P(m,1,0)` (one +beta impact every m revolutions) or `P(1,1,1)` (one
                impact on each face per revolution) [-].
            m (int | Unset): Period of a P(m,1,0) orbit [rev]. Default: 1.
            phase (OrbitSpecInPhase | Unset): P(m,1,0) phase at the start: `in` (impact near sigma = 0) or `out` (near 1/2)
                [-]; the branch passes through its existence fold into the other phase. Default: "in".
            index (int | Unset): Which P(1,1,1) orbit, in the order of POST /v1/rattle at the start value [-]. Default: 0.
    """

    orbit: OrbitSpecInOrbit
    m: int | Unset = UNSET
    phase: OrbitSpecInPhase | Unset = UNSET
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
        orbit = OrbitSpecInOrbit(d.pop("orbit"))

        m = d.pop("m", UNSET)

        _phase = d.pop("phase", UNSET)
        phase: OrbitSpecInPhase | Unset
        if isinstance(_phase, Unset):
            phase = UNSET
        else:
            phase = OrbitSpecInPhase(_phase)

        index = d.pop("index", UNSET)

        orbit_spec_in = cls(
            orbit=orbit,
            m=m,
            phase=phase,
            index=index,
        )

        return orbit_spec_in
