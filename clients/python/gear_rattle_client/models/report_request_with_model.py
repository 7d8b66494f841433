from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.model_in import ModelIn


T = TypeVar("T", bound="ReportRequestWithModel")


@_attrs_define
class ReportRequestWithModel:
    """ReportRequest given by `model`. Silent-operation and rattle analysis of one pump, with a verdict.

    Attributes:
        model (ModelIn): The non-dimensional pump model (physics.md): time in revolutions, angles in radians.
        design (None | Unset): Not allowed together with `model`: give exactly one of `design`, `model`.
        m_max (int | Unset): Largest period m [revolutions] of the P(m,1,0) orbits listed; capped by
            GEAR_RATTLE_MAX_M_MAX. Default: 4.
        margins (bool | Unset): Also give `margins`: the distance to the nearest boundary along each parameter, up and
            down (about 0.1-0.5 s per pump). Default: true.
    """

    model: ModelIn
    design: None | Unset = UNSET
    m_max: int | Unset = UNSET
    margins: bool | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        model = self.model.to_dict()

        design = self.design

        m_max = self.m_max

        margins = self.margins

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "model": model,
            }
        )
        if design is not UNSET:
            field_dict["design"] = design
        if m_max is not UNSET:
            field_dict["m_max"] = m_max
        if margins is not UNSET:
            field_dict["margins"] = margins

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_in import ModelIn

        d = dict(src_dict)
        model = ModelIn.from_dict(d.pop("model"))

        design = d.pop("design", UNSET)

        m_max = d.pop("m_max", UNSET)

        margins = d.pop("margins", UNSET)

        report_request_with_model = cls(
            model=model,
            design=design,
            m_max=m_max,
            margins=margins,
        )

        return report_request_with_model
