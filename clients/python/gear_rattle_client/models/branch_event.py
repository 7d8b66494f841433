from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.branch_event_face_type_0 import BranchEventFaceType0
from ..models.branch_event_kind import BranchEventKind
from ..models.branch_event_phase_type_0 import BranchEventPhaseType0

T = TypeVar("T", bound="BranchEvent")


@_attrs_define
class BranchEvent:
    """An event on the branch, in the event shape of POST /v1/boundaries.

    Attributes:
        orbit (str): Orbit family: `P(m,1,0)`, `P(1,1,1)`, or the doubled `P(2m,2,0)` and `P(2,2,2)` [-].
        m (int | None): Period [rev].
        phase (BranchEventPhaseType0 | None): P(m,1,0) phase at the event; null otherwise.
        index (int | None): P(1,1,1) index of the followed orbit; null otherwise [-].
        kind (BranchEventKind): Event kind [-].
        value (float): Parameter value, located on the event's own condition [the parameter's unit].
        becomes (str): State on the larger-parameter side: exists/gone, admissible/inadmissible, stable/unstable
            (multipliers) [-].
        face (BranchEventFaceType0 | None): Admissibility: the face touched; null otherwise.
        position (float): Where on the branch: fractional index into `points` [-].
        located (bool): The condition was solved to convergence (otherwise interpolated) [-].
    """

    orbit: str
    m: int | None
    phase: BranchEventPhaseType0 | None
    index: int | None
    kind: BranchEventKind
    value: float
    becomes: str
    face: BranchEventFaceType0 | None
    position: float
    located: bool
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        orbit = self.orbit

        m: int | None
        m = self.m

        phase: None | str
        if isinstance(self.phase, BranchEventPhaseType0):
            phase = self.phase.value
        else:
            phase = self.phase

        index: int | None
        index = self.index

        kind = self.kind.value

        value = self.value

        becomes = self.becomes

        face: None | str
        if isinstance(self.face, BranchEventFaceType0):
            face = self.face.value
        else:
            face = self.face

        position = self.position

        located = self.located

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
                "position": position,
                "located": located,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        orbit = d.pop("orbit")

        def _parse_m(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        m = _parse_m(d.pop("m"))

        def _parse_phase(data: object) -> BranchEventPhaseType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                phase_type_0 = BranchEventPhaseType0(data)

                return phase_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BranchEventPhaseType0 | None, data)

        phase = _parse_phase(d.pop("phase"))

        def _parse_index(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        index = _parse_index(d.pop("index"))

        kind = BranchEventKind(d.pop("kind"))

        value = d.pop("value")

        becomes = d.pop("becomes")

        def _parse_face(data: object) -> BranchEventFaceType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                face_type_0 = BranchEventFaceType0(data)

                return face_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BranchEventFaceType0 | None, data)

        face = _parse_face(d.pop("face"))

        position = d.pop("position")

        located = d.pop("located")

        branch_event = cls(
            orbit=orbit,
            m=m,
            phase=phase,
            index=index,
            kind=kind,
            value=value,
            becomes=becomes,
            face=face,
            position=position,
            located=located,
        )

        branch_event.additional_properties = d
        return branch_event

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
