from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.boundaries_request_with_model_parameter import BoundariesRequestWithModelParameter
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.model_in import ModelIn


T = TypeVar("T", bound="BoundariesRequestWithModel")


@_attrs_define
class BoundariesRequestWithModel:
    """BoundariesRequest given by `model`. One pump and one parameter swept over a range: every event where its state
    changes.

        Attributes:
            model (ModelIn): The non-dimensional pump model (physics.md): time in revolutions, angles in radians.
            parameter (BoundariesRequestWithModelParameter): The parameter swept: a model key (moves that quantity alone) or
                a design key (moves every model quantity that depends on it; speed moves delta and kappa together); design keys
                need a `design` pump. Units: delta [-], kappa [-], beta [rad], epsilon [rad], eta [-], zeta [-], inertia_x [kg
                m^2], inertia_y [kg m^2], damping_x [N m s/rad], damping_y [N m s/rad], mesh_stiffness [N/m], pitch_radius [m],
                backlash [m], eccentricity [m], speed_rpm [1/min].
            range_ (list[float]): [lo, hi] of the parameter [the parameter's unit], lo < hi, inside the parameter's accepted
                range (that of the `design`/`model` field of the same name; eta, zeta in (-1, 1)).
            design (None | Unset): Not allowed together with `model`: give exactly one of `design`, `model`.
            m_max (int | Unset): Largest period m [revolutions] of the P(m,1,0) orbits whose events are listed; capped by
                GEAR_RATTLE_MAX_M_MAX. Default: 4.
            p111 (bool | Unset): Also list the P(1,1,1) events (existence folds, admissibility and stability changes):
                slower, within the request's compute budget. Set explicitly to true, a P(1,1,1) search past the budget is a 422
                naming `range`; left at its default, the response then carries the other events with `p111_status` = "budget".
                Default: true.
    """

    model: ModelIn
    parameter: BoundariesRequestWithModelParameter
    range_: list[float]
    design: None | Unset = UNSET
    m_max: int | Unset = UNSET
    p111: bool | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        model = self.model.to_dict()

        parameter = self.parameter.value

        range_ = self.range_

        design = self.design

        m_max = self.m_max

        p111 = self.p111

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "model": model,
                "parameter": parameter,
                "range": range_,
            }
        )
        if design is not UNSET:
            field_dict["design"] = design
        if m_max is not UNSET:
            field_dict["m_max"] = m_max
        if p111 is not UNSET:
            field_dict["p111"] = p111

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_in import ModelIn

        d = dict(src_dict)
        model = ModelIn.from_dict(d.pop("model"))

        parameter = BoundariesRequestWithModelParameter(d.pop("parameter"))

        range_ = cast(list[float], d.pop("range"))

        design = d.pop("design", UNSET)

        m_max = d.pop("m_max", UNSET)

        p111 = d.pop("p111", UNSET)

        boundaries_request_with_model = cls(
            model=model,
            parameter=parameter,
            range_=range_,
            design=design,
            m_max=m_max,
            p111=p111,
        )

        return boundaries_request_with_model
