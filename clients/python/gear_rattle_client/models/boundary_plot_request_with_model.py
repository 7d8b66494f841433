from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.boundary_plot_request_with_model_parameters_item import BoundaryPlotRequestWithModelParametersItem
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.model_in import ModelIn


T = TypeVar("T", bound="BoundaryPlotRequestWithModel")


@_attrs_define
class BoundaryPlotRequestWithModel:
    """BoundaryPlotRequest given by `model`. The two-parameter boundary plot (the body of POST /v1/boundaries/curves).

    Attributes:
        model (ModelIn): The non-dimensional pump model (physics.md): time in revolutions, angles in radians.
        parameters (list[BoundaryPlotRequestWithModelParametersItem]): The two parameters of the rectangle (model or
            design keys) [-].
        ranges (list[list[float]]): [[lo, hi], [lo, hi]] of each parameter, lo < hi [the parameters' units]; a range
            spanning more than a factor 20 is traced in log scale.
        design (None | Unset): Not allowed together with `model`: give exactly one of `design`, `model`.
        periods (list[int] | Unset): Periods m of the P(m,1,0) orbits whose boundaries are traced (1..8) [rev]. Default:
            [1, 2].
        seed (int | Unset): Seed grid points per axis for the starts [-]. Default: 24.
        width (int | Unset): Image width [px] (PNG at 100 dpi; SVG the same size in pt * 100/72). Default: 800.
    """

    model: ModelIn
    parameters: list[BoundaryPlotRequestWithModelParametersItem]
    ranges: list[list[float]]
    design: None | Unset = UNSET
    periods: list[int] | Unset = UNSET
    seed: int | Unset = UNSET
    width: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        model = self.model.to_dict()

        parameters = []
        for parameters_item_data in self.parameters:
            parameters_item = parameters_item_data.value
            parameters.append(parameters_item)

        ranges = []
        for ranges_item_data in self.ranges:
            ranges_item = ranges_item_data

            ranges.append(ranges_item)

        design = self.design

        periods: list[int] | Unset = UNSET
        if not isinstance(self.periods, Unset):
            periods = self.periods

        seed = self.seed

        width = self.width

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "model": model,
                "parameters": parameters,
                "ranges": ranges,
            }
        )
        if design is not UNSET:
            field_dict["design"] = design
        if periods is not UNSET:
            field_dict["periods"] = periods
        if seed is not UNSET:
            field_dict["seed"] = seed
        if width is not UNSET:
            field_dict["width"] = width

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_in import ModelIn

        d = dict(src_dict)
        model = ModelIn.from_dict(d.pop("model"))

        parameters = []
        _parameters = d.pop("parameters")
        for parameters_item_data in _parameters:
            parameters_item = BoundaryPlotRequestWithModelParametersItem(parameters_item_data)

            parameters.append(parameters_item)

        ranges = []
        _ranges = d.pop("ranges")
        for ranges_item_data in _ranges:
            ranges_item = cast(list[float], ranges_item_data)

            ranges.append(ranges_item)

        design = d.pop("design", UNSET)

        periods = cast(list[int], d.pop("periods", UNSET))

        seed = d.pop("seed", UNSET)

        width = d.pop("width", UNSET)

        boundary_plot_request_with_model = cls(
            model=model,
            parameters=parameters,
            ranges=ranges,
            design=design,
            periods=periods,
            seed=seed,
            width=width,
        )

        return boundary_plot_request_with_model
