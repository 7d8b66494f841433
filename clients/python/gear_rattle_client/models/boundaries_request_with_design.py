from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.boundaries_request_with_design_parameter import BoundariesRequestWithDesignParameter
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.design_in import DesignIn


T = TypeVar("T", bound="BoundariesRequestWithDesign")


@_attrs_define
class BoundariesRequestWithDesign:
    """BoundariesRequest given by `design`. One pump and one parameter swept over a range: every event where its state
    changes.

        Attributes:
            design (DesignIn): A pump design in SI units: two shafts coupled by a 1:1 spur-gear pair with backlash.
            parameter (BoundariesRequestWithDesignParameter): The parameter swept: a model key (moves that quantity alone)
                or a design key (moves every model quantity that depends on it; speed moves delta and kappa together); design
                keys need a `design` pump. Units: delta [-], kappa [-], beta [rad], epsilon [rad], eta [-], zeta [-], inertia_x
                [kg m^2], inertia_y [kg m^2], damping_x [N m s/rad], damping_y [N m s/rad], mesh_stiffness [N/m], pitch_radius
                [m], backlash [m], eccentricity [m], speed_rpm [1/min].
            range_ (list[float]): [lo, hi] of the parameter [the parameter's unit], lo < hi, inside the parameter's accepted
                range (that of the `design`/`model` field of the same name; eta, zeta in (-1, 1)).
            model (None | Unset): Not allowed together with `design`: give exactly one of `design`, `model`.
            m_max (int | Unset): Largest period m [revolutions] of the P(m,1,0) orbits whose events are listed; capped by
                GEAR_RATTLE_MAX_M_MAX. Default: 4.
            p111 (bool | Unset): Also list the P(1,1,1) events (existence folds, admissibility and stability changes):
                slower, within the request's compute budget. Set explicitly to true, a P(1,1,1) search past the budget is a 422
                naming `range`; left at its default, the response then carries the other events with `p111_status` = "budget".
                Default: true.
    """

    design: DesignIn
    parameter: BoundariesRequestWithDesignParameter
    range_: list[float]
    model: None | Unset = UNSET
    m_max: int | Unset = UNSET
    p111: bool | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        design = self.design.to_dict()

        parameter = self.parameter.value

        range_ = self.range_

        model = self.model

        m_max = self.m_max

        p111 = self.p111

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "design": design,
                "parameter": parameter,
                "range": range_,
            }
        )
        if model is not UNSET:
            field_dict["model"] = model
        if m_max is not UNSET:
            field_dict["m_max"] = m_max
        if p111 is not UNSET:
            field_dict["p111"] = p111

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_in import DesignIn

        d = dict(src_dict)
        design = DesignIn.from_dict(d.pop("design"))

        parameter = BoundariesRequestWithDesignParameter(d.pop("parameter"))

        range_ = cast(list[float], d.pop("range"))

        model = d.pop("model", UNSET)

        m_max = d.pop("m_max", UNSET)

        p111 = d.pop("p111", UNSET)

        boundaries_request_with_design = cls(
            design=design,
            parameter=parameter,
            range_=range_,
            model=model,
            m_max=m_max,
            p111=p111,
        )

        return boundaries_request_with_design
