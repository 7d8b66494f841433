from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="CoexistenceIn")


@_attrs_define
class CoexistenceIn:
    """Ask for the speed intervals where an admissible stable rattle orbit coexists with the
    silent state (the rattle side of the envelope).

        Attributes:
            m_max (int | Unset): Largest period m [revolutions] of the P(m,1,0) orbits searched, 1 to 8. Default: 4.
            p111 (bool | Unset): Also search P(1,1,1) (torque reversal; slower, within the request's 5 s budget). Default:
                false.
    """

    m_max: int | Unset = UNSET
    p111: bool | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        m_max = self.m_max

        p111 = self.p111

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if m_max is not UNSET:
            field_dict["m_max"] = m_max
        if p111 is not UNSET:
            field_dict["p111"] = p111

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        m_max = d.pop("m_max", UNSET)

        p111 = d.pop("p111", UNSET)

        coexistence_in = cls(
            m_max=m_max,
            p111=p111,
        )

        return coexistence_in
