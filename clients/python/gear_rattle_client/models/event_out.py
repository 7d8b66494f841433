from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.event_out_becomes import EventOutBecomes
from ..models.event_out_face_type_0 import EventOutFaceType0
from ..models.event_out_kind import EventOutKind
from ..models.event_out_orbit import EventOutOrbit
from ..models.event_out_phase_type_0 import EventOutPhaseType0
from ..types import UNSET, Unset

T = TypeVar("T", bound="EventOut")


@_attrs_define
class EventOut:
    """One event: a value of the parameter where something changes as it moves up.

    Attributes:
        orbit (EventOutOrbit): What changes: the silent state (PLC) or a rattle orbit.
        m (int | None): Period [revolutions]; null for PLC.
        phase (EventOutPhaseType0 | None): P(m,1,0) solution: in phase (sigma near 0) or out of phase; else null.
        index (int | None): P(1,1,1) orbit index (by sigma_A among the orbits existing beside the value) [-]; else null.
        kind (EventOutKind): plc: margin = 1; existence: the orbit is born or dies (for P(m,1,0) the fold of (18) where
            both phases meet, listed once per phase); admissibility: the orbit starts or stops touching `face`;
            period_doubling: a multiplier through -1; fold: a real multiplier through +1; torus: a complex pair through the
            unit circle.
        value (float): Parameter value of the event [the parameter's unit].
        becomes (EventOutBecomes): The state just above the value: silent/rattle (plc), exists/gone (existence),
            admissible/inadmissible (clear of that face or not), stable/unstable (every multiplier inside the unit circle or
            not).
        face (EventOutFaceType0 | None): admissibility only: minus = the flight touches -beta, plus = it returns to
            +beta between impacts; else null.
        admissible (bool | None): The orbit is admissible just above the value; null for PLC or where it is gone.
        stable (bool | None): Every multiplier of the orbit is inside the unit circle just above the value (whether or
            not admissible); null for PLC or where it is gone.
        sigma_a (float | None | Unset): P(1,1,1) only: impact phase at +beta at the event [revolutions] (at a fold,
            where the two orbits meet); else null.
        u_a (float | None | Unset): P(1,1,1) only: time from the +beta to the -beta impact at the event [revolutions];
            else null.
    """

    orbit: EventOutOrbit
    m: int | None
    phase: EventOutPhaseType0 | None
    index: int | None
    kind: EventOutKind
    value: float
    becomes: EventOutBecomes
    face: EventOutFaceType0 | None
    admissible: bool | None
    stable: bool | None
    sigma_a: float | None | Unset = UNSET
    u_a: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        orbit = self.orbit.value

        m: int | None
        m = self.m

        phase: None | str
        if isinstance(self.phase, EventOutPhaseType0):
            phase = self.phase.value
        else:
            phase = self.phase

        index: int | None
        index = self.index

        kind = self.kind.value

        value = self.value

        becomes = self.becomes.value

        face: None | str
        if isinstance(self.face, EventOutFaceType0):
            face = self.face.value
        else:
            face = self.face

        admissible: bool | None
        admissible = self.admissible

        stable: bool | None
        stable = self.stable

        sigma_a: float | None | Unset
        if isinstance(self.sigma_a, Unset):
            sigma_a = UNSET
        else:
            sigma_a = self.sigma_a

        u_a: float | None | Unset
        if isinstance(self.u_a, Unset):
            u_a = UNSET
        else:
            u_a = self.u_a

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "orbit": orbit,
                "m": m,
                "phase": phase,
                "index": index,
                "kind": kind,
                "value": value,
                "becomes": becomes,
                "face": face,
                "admissible": admissible,
                "stable": stable,
            }
        )
        if sigma_a is not UNSET:
            field_dict["sigma_a"] = sigma_a
        if u_a is not UNSET:
            field_dict["u_a"] = u_a

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        orbit = EventOutOrbit(d.pop("orbit"))

        def _parse_m(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        m = _parse_m(d.pop("m"))

        def _parse_phase(data: object) -> EventOutPhaseType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                phase_type_0 = EventOutPhaseType0(data)

                return phase_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EventOutPhaseType0 | None, data)

        phase = _parse_phase(d.pop("phase"))

        def _parse_index(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        index = _parse_index(d.pop("index"))

        kind = EventOutKind(d.pop("kind"))

        value = d.pop("value")

        becomes = EventOutBecomes(d.pop("becomes"))

        def _parse_face(data: object) -> EventOutFaceType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                face_type_0 = EventOutFaceType0(data)

                return face_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EventOutFaceType0 | None, data)

        face = _parse_face(d.pop("face"))

        def _parse_admissible(data: object) -> bool | None:
            if data is None:
                return data
            return cast(bool | None, data)

        admissible = _parse_admissible(d.pop("admissible"))

        def _parse_stable(data: object) -> bool | None:
            if data is None:
                return data
            return cast(bool | None, data)

        stable = _parse_stable(d.pop("stable"))

        def _parse_sigma_a(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sigma_a = _parse_sigma_a(d.pop("sigma_a", UNSET))

        def _parse_u_a(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        u_a = _parse_u_a(d.pop("u_a", UNSET))

        event_out = cls(
            orbit=orbit,
            m=m,
            phase=phase,
            index=index,
            kind=kind,
            value=value,
            becomes=becomes,
            face=face,
            admissible=admissible,
            stable=stable,
            sigma_a=sigma_a,
            u_a=u_a,
        )

        event_out.additional_properties = d
        return event_out

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
