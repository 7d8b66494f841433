from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.curve_face_type_0 import CurveFaceType0
from ..models.curve_kind import CurveKind
from ..models.curve_phase_type_0 import CurvePhaseType0

T = TypeVar("T", bound="Curve")


@_attrs_define
class Curve:
    """One boundary as a polyline.

    Attributes:
        name (str): Condition name [-].
        kind (CurveKind): Event kind of the boundary [-].
        orbit (None | str): Orbit family (PLC for the silent bound) [-].
        m (int | None): Period [rev].
        phase (CurvePhaseType0 | None): P(m,1,0) phase [-].
        face (CurveFaceType0 | None): Admissibility face [-].
        values (list[list[float]]): Vertices [[p1, p2], ...] [the parameters' units]; each satisfies the condition to
            1e-9.
        closed (bool): The curve closes on itself [-].
        ends (list[str]): Why each end stops: edge (of the rectangle), undefined (the orbit stops existing), closed,
            singular, budget.
        max_residual (float): Largest |condition| at the vertices [-].
    """

    name: str
    kind: CurveKind
    orbit: None | str
    m: int | None
    phase: CurvePhaseType0 | None
    face: CurveFaceType0 | None
    values: list[list[float]]
    closed: bool
    ends: list[str]
    max_residual: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        kind = self.kind.value

        orbit: None | str
        orbit = self.orbit

        m: int | None
        m = self.m

        phase: None | str
        if isinstance(self.phase, CurvePhaseType0):
            phase = self.phase.value
        else:
            phase = self.phase

        face: None | str
        if isinstance(self.face, CurveFaceType0):
            face = self.face.value
        else:
            face = self.face

        values = []
        for values_item_data in self.values:
            values_item = values_item_data

            values.append(values_item)

        closed = self.closed

        ends = self.ends

        max_residual = self.max_residual

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "name": name,
                "kind": kind,
                "orbit": orbit,
                "m": m,
                "phase": phase,
                "face": face,
                "values": values,
                "closed": closed,
                "ends": ends,
                "max_residual": max_residual,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = d.pop("name")

        kind = CurveKind(d.pop("kind"))

        def _parse_orbit(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        orbit = _parse_orbit(d.pop("orbit"))

        def _parse_m(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        m = _parse_m(d.pop("m"))

        def _parse_phase(data: object) -> CurvePhaseType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                phase_type_0 = CurvePhaseType0(data)

                return phase_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CurvePhaseType0 | None, data)

        phase = _parse_phase(d.pop("phase"))

        def _parse_face(data: object) -> CurveFaceType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                face_type_0 = CurveFaceType0(data)

                return face_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CurveFaceType0 | None, data)

        face = _parse_face(d.pop("face"))

        values = []
        _values = d.pop("values")
        for values_item_data in _values:
            values_item = cast(list[float], values_item_data)

            values.append(values_item)

        closed = d.pop("closed")

        ends = cast(list[str], d.pop("ends"))

        max_residual = d.pop("max_residual")

        curve = cls(
            name=name,
            kind=kind,
            orbit=orbit,
            m=m,
            phase=phase,
            face=face,
            values=values,
            closed=closed,
            ends=ends,
            max_residual=max_residual,
        )

        curve.additional_properties = d
        return curve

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
