from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.curves_request_with_design_parameters_item import CurvesRequestWithDesignParametersItem
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.design_in import DesignIn


T = TypeVar("T", bound="CurvesRequestWithDesign")


@_attrs_define
class CurvesRequestWithDesign:
    """CurvesRequest given by `design`. Every boundary over a rectangle of two parameters, traced as polylines.

    Attributes:
        design (DesignIn): A pump design in SI units: two shafts coupled by a 1:1 spur-gear pair with backlash.
        parameters (list[CurvesRequestWithDesignParametersItem]): The two parameters of the rectangle (model or design
            keys) [-].
        ranges (list[list[float]]): [[lo, hi], [lo, hi]] of each parameter, lo < hi [the parameters' units]; a range
            spanning more than a factor 20 is traced in log scale.
        model (None | Unset): Not allowed together with `design`: give exactly one of `design`, `model`.
        periods (list[int] | Unset): Periods m of the P(m,1,0) orbits whose boundaries are traced (1..8) [rev]. Default:
            [1, 2].
        seed (int | Unset): Seed grid points per axis for the starts [-]. Default: 24.
    """

    design: DesignIn
    parameters: list[CurvesRequestWithDesignParametersItem]
    ranges: list[list[float]]
    model: None | Unset = UNSET
    periods: list[int] | Unset = UNSET
    seed: int | Unset = UNSET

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

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_in import DesignIn

        d = dict(src_dict)
        design = DesignIn.from_dict(d.pop("design"))

        parameters = []
        _parameters = d.pop("parameters")
        for parameters_item_data in _parameters:
            parameters_item = CurvesRequestWithDesignParametersItem(parameters_item_data)

            parameters.append(parameters_item)

        ranges = []
        _ranges = d.pop("ranges")
        for ranges_item_data in _ranges:
            ranges_item = cast(list[float], ranges_item_data)

            ranges.append(ranges_item)

        model = d.pop("model", UNSET)

        periods = cast(list[int], d.pop("periods", UNSET))

        seed = d.pop("seed", UNSET)

        curves_request_with_design = cls(
            design=design,
            parameters=parameters,
            ranges=ranges,
            model=model,
            periods=periods,
            seed=seed,
        )

        return curves_request_with_design
