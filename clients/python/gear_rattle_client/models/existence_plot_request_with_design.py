from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.design_in import DesignIn


T = TypeVar("T", bound="ExistencePlotRequestWithDesign")


@_attrs_define
class ExistencePlotRequestWithDesign:
    """ExistencePlotRequest given by `design`. The existence diagram (the paper's Figure 4) of one pump: epsilon against
    delta at the
    pump's beta, eta, zeta and kappa, with the pump's own (delta, epsilon) marked.

        Attributes:
            design (DesignIn): A pump design in SI units: two shafts coupled by a 1:1 spur-gear pair with backlash.
            model (None | Unset): Not allowed together with `design`: give exactly one of `design`, `model`.
            periods (list[int] | Unset): Periods m [revolutions] of the P(m,1,0) orbits, one panel each (1 to 4 panels, m in
                1..8). Default: [1, 2].
            delta_range (list[float] | Unset): [lo, hi] of the damping axis delta [-], each in 1e-12 to 1e6 (either order;
                lo = hi widens to a decade either side); default 1.5 decades either side of the pump.
            epsilon_range (list[float] | Unset): [lo, hi] of the eccentricity axis epsilon [rad], each in 1e-18 to 1 (either
                order); default from below the lowest existence bound to above beta.
            grid (int | Unset): Grid points per axis [-] of the exact admissibility map. Default: 60.
            width (int | Unset): Image width [px] (PNG at 100 dpi; SVG the same size in pt * 100/72). Default: 800.
    """

    design: DesignIn
    model: None | Unset = UNSET
    periods: list[int] | Unset = UNSET
    delta_range: list[float] | Unset = UNSET
    epsilon_range: list[float] | Unset = UNSET
    grid: int | Unset = UNSET
    width: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        design = self.design.to_dict()

        model = self.model

        periods: list[int] | Unset = UNSET
        if not isinstance(self.periods, Unset):
            periods = self.periods

        delta_range: list[float] | Unset = UNSET
        if not isinstance(self.delta_range, Unset):
            delta_range = self.delta_range

        epsilon_range: list[float] | Unset = UNSET
        if not isinstance(self.epsilon_range, Unset):
            epsilon_range = self.epsilon_range

        grid = self.grid

        width = self.width

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "design": design,
            }
        )
        if model is not UNSET:
            field_dict["model"] = model
        if periods is not UNSET:
            field_dict["periods"] = periods
        if delta_range is not UNSET:
            field_dict["delta_range"] = delta_range
        if epsilon_range is not UNSET:
            field_dict["epsilon_range"] = epsilon_range
        if grid is not UNSET:
            field_dict["grid"] = grid
        if width is not UNSET:
            field_dict["width"] = width

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_in import DesignIn

        d = dict(src_dict)
        design = DesignIn.from_dict(d.pop("design"))

        model = d.pop("model", UNSET)

        periods = cast(list[int], d.pop("periods", UNSET))

        delta_range = cast(list[float], d.pop("delta_range", UNSET))

        epsilon_range = cast(list[float], d.pop("epsilon_range", UNSET))

        grid = d.pop("grid", UNSET)

        width = d.pop("width", UNSET)

        existence_plot_request_with_design = cls(
            design=design,
            model=model,
            periods=periods,
            delta_range=delta_range,
            epsilon_range=epsilon_range,
            grid=grid,
            width=width,
        )

        return existence_plot_request_with_design
