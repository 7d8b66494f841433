from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.continuation_request_with_design_parameter import ContinuationRequestWithDesignParameter
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.design_in import DesignIn
    from ..models.orbit_spec_in import OrbitSpecIn


T = TypeVar("T", bound="ContinuationRequestWithDesign")


@_attrs_define
class ContinuationRequestWithDesign:
    """ContinuationRequest given by `design`. Follow one orbit branch through a parameter range (pseudo-arclength, through
    folds).

        Attributes:
            design (DesignIn): A pump design in SI units: two shafts coupled by a 1:1 spur-gear pair with backlash.
            parameter (ContinuationRequestWithDesignParameter): The parameter moved: a model key (delta, kappa, beta,
                epsilon, eta, zeta) or a design key (needs a `design` pump); every model quantity that depends on it moves with
                it [-].
            range_ (list[float]): [lo, hi] of the parameter, lo < hi, inside its accepted range [the parameter's unit]. A
                range spanning more than a factor 20 is followed in log p.
            orbit (OrbitSpecIn): The orbit whose branch is followed: `{"orbit": "P(m,1,0)", "m", "phase"}` or
                `{"orbit": "P(1,1,1)", "index"}`.
            model (None | Unset): Not allowed together with `design`: give exactly one of `design`, `model`.
            points (int | Unset): Most points on the branch [-], 2 to 2000; the step is set so that the range is crossed in
                about this many. Default: 200.
            switch (bool | Unset): At every period doubling, also follow the doubled branch P(2m,2,0) [-]. Default: true.
    """

    design: DesignIn
    parameter: ContinuationRequestWithDesignParameter
    range_: list[float]
    orbit: OrbitSpecIn
    model: None | Unset = UNSET
    points: int | Unset = UNSET
    switch: bool | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        design = self.design.to_dict()

        parameter = self.parameter.value

        range_ = self.range_

        orbit = self.orbit.to_dict()

        model = self.model

        points = self.points

        switch = self.switch

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "design": design,
                "parameter": parameter,
                "range": range_,
                "orbit": orbit,
            }
        )
        if model is not UNSET:
            field_dict["model"] = model
        if points is not UNSET:
            field_dict["points"] = points
        if switch is not UNSET:
            field_dict["switch"] = switch

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_in import DesignIn
        from ..models.orbit_spec_in import OrbitSpecIn

        d = dict(src_dict)
        design = DesignIn.from_dict(d.pop("design"))

        parameter = ContinuationRequestWithDesignParameter(d.pop("parameter"))

        range_ = cast(list[float], d.pop("range"))

        orbit = OrbitSpecIn.from_dict(d.pop("orbit"))

        model = d.pop("model", UNSET)

        points = d.pop("points", UNSET)

        switch = d.pop("switch", UNSET)

        continuation_request_with_design = cls(
            design=design,
            parameter=parameter,
            range_=range_,
            orbit=orbit,
            model=model,
            points=points,
            switch=switch,
        )

        return continuation_request_with_design
