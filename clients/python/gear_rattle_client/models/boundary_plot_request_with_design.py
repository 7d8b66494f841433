from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.boundary_plot_request_with_design_parameters_item import BoundaryPlotRequestWithDesignParametersItem
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.design_in import DesignIn


T = TypeVar("T", bound="BoundaryPlotRequestWithDesign")


@_attrs_define
class BoundaryPlotRequestWithDesign:
    """BoundaryPlotRequest given by `design`. The two-parameter boundary plot (the body of POST /v1/boundaries/curves).

    Attributes:
        design (DesignIn): A pump design in SI units: two shafts coupled by a 1:1 spur-gear pair with backlash.
        parameters (list[BoundaryPlotRequestWithDesignParametersItem]): The two parameters of the rectangle (model or
            design keys) [-].
        ranges (list[list[float]]): [[lo, hi], [lo, hi]] of each parameter, lo < hi [the parameters' units]; a range
            spanning more than a factor 20 is traced in log scale.
        model (None | Unset): Not allowed together with `design`: give exactly one of `design`, `model`.
        periods (list[int] | Unset): Periods m of the P(m,1,0) orbits whose boundaries are traced (1..8) [rev]. Default:
            [1, 2].
        seed (int | Unset): Seed grid points per axis for the starts [-]. Default: 24.
        width (int | Unset): Image width [px] (PNG at 100 dpi; SVG the same size in pt * 100/72). Default: 800.
    """

    design: DesignIn
    parameters: list[BoundaryPlotRequestWithDesignParametersItem]
    ranges: list[list[float]]
    model: None | Unset = UNSET
    periods: list[int] | Unset = UNSET
    seed: int | Unset = UNSET
    width: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        design = self.design.to_dict()

        parameters = []
        for parameters_item_data in self.parameters:
            parameters_item = parameters_item_data.value
            parameters.append(parameters_item)

        ranges = []
        for ranges_item_data in self.ranges:
            ranges_item = ranges_item_data

            ranges.append(ranges_item)

        model = self.model

        periods: list[int] | Unset = UNSET
        if not isinstance(self.periods, Unset):
            periods = self.periods

        seed = self.seed

        width = self.width

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "design": design,
                "parameters": parameters,
                "ranges": ranges,
            }
        )
        if model is not UNSET:
            field_dict["model"] = model
        if periods is not UNSET:
            field_dict["periods"] = periods
        if seed is not UNSET:
            field_dict["seed"] = seed
        if width is not UNSET:
            field_dict["width"] = width

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_in import DesignIn

        d = dict(src_dict)
        design = DesignIn.from_dict(d.pop("design"))

        parameters = []
        _parameters = d.pop("parameters")
        for parameters_item_data in _parameters:
            parameters_item = BoundaryPlotRequestWithDesignParametersItem(parameters_item_data)

            parameters.append(parameters_item)

        ranges = []
        _ranges = d.pop("ranges")
        for ranges_item_data in _ranges:
            ranges_item = cast(list[float], ranges_item_data)

            ranges.append(ranges_item)

        model = d.pop("model", UNSET)

        periods = cast(list[int], d.pop("periods", UNSET))

        seed = d.pop("seed", UNSET)

        width = d.pop("width", UNSET)

        boundary_plot_request_with_design = cls(
            design=design,
            parameters=parameters,
            ranges=ranges,
            model=model,
            periods=periods,
            seed=seed,
            width=width,
        )

        return boundary_plot_request_with_design
