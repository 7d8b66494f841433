from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.bifurcation_plot_request_with_model_parameter import BifurcationPlotRequestWithModelParameter
from ..models.bifurcation_plot_request_with_model_quantity import BifurcationPlotRequestWithModelQuantity
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.model_in import ModelIn
    from ..models.orbit_spec_in import OrbitSpecIn


T = TypeVar("T", bound="BifurcationPlotRequestWithModel")


@_attrs_define
class BifurcationPlotRequestWithModel:
    """BifurcationPlotRequest given by `model`. The bifurcation diagram of one orbit branch (the body of POST
    /v1/continuation).

        Attributes:
            model (ModelIn): The non-dimensional pump model (physics.md): time in revolutions, angles in radians.
            parameter (BifurcationPlotRequestWithModelParameter): The parameter moved: a model key (delta, kappa, beta,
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
            quantity (BifurcationPlotRequestWithModelQuantity | Unset): Vertical axis: impact velocity [rad/rev], min or max
                Phi [rad] or the impact phase sigma [rev]. Default: "min_phi".
            width (int | Unset): Image width [px] (PNG at 100 dpi; SVG the same size in pt * 100/72). Default: 800.
    """

    model: ModelIn
    parameter: BifurcationPlotRequestWithModelParameter
    range_: list[float]
    orbit: OrbitSpecIn
    design: None | Unset = UNSET
    points: int | Unset = UNSET
    switch: bool | Unset = UNSET
    quantity: BifurcationPlotRequestWithModelQuantity | Unset = UNSET
    width: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        model = self.model.to_dict()

        parameter = self.parameter.value

        range_ = self.range_

        orbit = self.orbit.to_dict()

        design = self.design

        points = self.points

        switch = self.switch

        quantity: str | Unset = UNSET
        if not isinstance(self.quantity, Unset):
            quantity = self.quantity.value

        width = self.width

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
        if quantity is not UNSET:
            field_dict["quantity"] = quantity
        if width is not UNSET:
            field_dict["width"] = width

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_in import ModelIn
        from ..models.orbit_spec_in import OrbitSpecIn

        d = dict(src_dict)
        model = ModelIn.from_dict(d.pop("model"))

        parameter = BifurcationPlotRequestWithModelParameter(d.pop("parameter"))

        range_ = cast(list[float], d.pop("range"))

        orbit = OrbitSpecIn.from_dict(d.pop("orbit"))

        design = d.pop("design", UNSET)

        points = d.pop("points", UNSET)

        switch = d.pop("switch", UNSET)

        _quantity = d.pop("quantity", UNSET)
        quantity: BifurcationPlotRequestWithModelQuantity | Unset
        if isinstance(_quantity, Unset):
            quantity = UNSET
        else:
            quantity = BifurcationPlotRequestWithModelQuantity(_quantity)

        width = d.pop("width", UNSET)

        bifurcation_plot_request_with_model = cls(
            model=model,
            parameter=parameter,
            range_=range_,
            orbit=orbit,
            design=design,
            points=points,
            switch=switch,
            quantity=quantity,
            width=width,
        )

        return bifurcation_plot_request_with_model
