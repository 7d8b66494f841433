from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.design_in import DesignIn


T = TypeVar("T", bound="ReportRequestWithDesign")


@_attrs_define
class ReportRequestWithDesign:
    """ReportRequest given by `design`. Silent-operation and rattle analysis of one pump, with a verdict.

    Attributes:
        design (DesignIn): A pump design in SI units: two shafts coupled by a 1:1 spur-gear pair with backlash.
        model (None | Unset): Not allowed together with `design`: give exactly one of `design`, `model`.
        m_max (int | Unset): Largest period m [revolutions] of the P(m,1,0) orbits listed; capped by
            GEAR_RATTLE_MAX_M_MAX. Default: 4.
        margins (bool | Unset): Also give `margins`: the distance to the nearest boundary along each parameter, up and
            down (about 0.1-0.5 s per pump). Default: true.
    """

    design: DesignIn
    model: None | Unset = UNSET
    m_max: int | Unset = UNSET
    margins: bool | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        design = self.design.to_dict()

        model = self.model

        m_max = self.m_max

        margins = self.margins

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "design": design,
            }
        )
        if model is not UNSET:
            field_dict["model"] = model
        if m_max is not UNSET:
            field_dict["m_max"] = m_max
        if margins is not UNSET:
            field_dict["margins"] = margins

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_in import DesignIn

        d = dict(src_dict)
        design = DesignIn.from_dict(d.pop("design"))

        model = d.pop("model", UNSET)

        m_max = d.pop("m_max", UNSET)

        margins = d.pop("margins", UNSET)

        report_request_with_design = cls(
            design=design,
            model=model,
            m_max=m_max,
            margins=margins,
        )

        return report_request_with_design
