from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.continuation_request_with_model_parameter import ContinuationRequestWithModelParameter
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.model_in import ModelIn
    from ..models.orbit_spec_in import OrbitSpecIn


T = TypeVar("T", bound="ContinuationRequestWithModel")


@_attrs_define
class ContinuationRequestWithModel:
    """ContinuationRequest given by `model`. Follow one orbit branch through a parameter range (pseudo-arclength, through
    folds).

        Attributes:
            model (ModelIn): The non-dimensional pump model (physics.md): time in revolutions, angles in radians.
            parameter (ContinuationRequestWithModelParameter): The parameter moved: a model key (delta, kappa, beta,
                epsilon, eta, zeta) or a design key (needs a `design` pump); every model quantity that depends on it moves with
                it [-].
            range_ (list[float]): [lo, hi] of the parameter, lo < hi, inside its accepted range [the parameter's unit]. A
                range spanning more than a factor 20 is followed in log p.
            orbit (OrbitSpecIn): The orbit whose branch is followed: `{"orbit": "P(m,1,0)", "m", "phase"}` or
                `{"orbit": "P(1,1,1)", "index"}`.
            design (None | Unset): Not allowed together with `model`: give exactly one of `design`, `model`.
            points (int | Unset): Most points on the branch [-], 2 to 2000; the step is set so that the range is crossed in
                about this many. Default: 200.
            switch (bool | Unset): At every period doubling, also follow the doubled branch P(2m,2,0) [-]. Default: true.
    """

    model: ModelIn
    parameter: ContinuationRequestWithModelParameter
    range_: list[float]
    orbit: OrbitSpecIn
    design: None | Unset = UNSET
    points: int | Unset = UNSET
    switch: bool | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        model = self.model.to_dict()

        parameter = self.parameter.value

        range_ = self.range_

        orbit = self.orbit.to_dict()

        design = self.design

        points = self.points

        switch = self.switch

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "model": model,
                "parameter": parameter,
                "range": range_,
                "orbit": orbit,
            }
        )
        if design is not UNSET:
            field_dict["design"] = design
        if points is not UNSET:
            field_dict["points"] = points
        if switch is not UNSET:
            field_dict["switch"] = switch

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_in import ModelIn
        from ..models.orbit_spec_in import OrbitSpecIn

        d = dict(src_dict)
        model = ModelIn.from_dict(d.pop("model"))

        parameter = ContinuationRequestWithModelParameter(d.pop("parameter"))

        range_ = cast(list[float], d.pop("range"))

        orbit = OrbitSpecIn.from_dict(d.pop("orbit"))

        design = d.pop("design", UNSET)

        points = d.pop("points", UNSET)

        switch = d.pop("switch", UNSET)

        continuation_request_with_model = cls(
            model=model,
            parameter=parameter,
            range_=range_,
            orbit=orbit,
            design=design,
            points=points,
            switch=switch,
        )

        return continuation_request_with_model
