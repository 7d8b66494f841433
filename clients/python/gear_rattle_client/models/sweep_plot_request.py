from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.sweep_axis_in import SweepAxisIn
    from ..models.sweep_point_in import SweepPointIn


T = TypeVar("T", bound="SweepPlotRequest")


@_attrs_define
class SweepPlotRequest:
    """A heat map of sweep results given as (x, y, z) points, e.g. from POST /v1/batch or a
    sweep job. Points on a full grid (every x with every y) are drawn as cells with optional
    contour lines; scattered points (random, LHS, Sobol sampling) as coloured markers.

        Attributes:
            x_axis (SweepAxisIn): How one quantity of a sweep is shown: its symbol or name, unit and scale.
            y_axis (SweepAxisIn): How one quantity of a sweep is shown: its symbol or name, unit and scale.
            z_axis (SweepAxisIn): How one quantity of a sweep is shown: its symbol or name, unit and scale.
            points (list[SweepPointIn]): The sweep results, in any order.
            contours (list[float] | Unset): Contour levels of z [in z_axis.unit] (grid sweeps), e.g. margin 1, the silent
                boundary.
            point (list[float] | Unset): A point to mark, [x, y] [in the axes' units].
            title (str | Unset): Figure title. Default: "".
            width (int | Unset): Image width [px] (PNG at 100 dpi; SVG the same size in pt * 100/72). Default: 800.
    """

    x_axis: SweepAxisIn
    y_axis: SweepAxisIn
    z_axis: SweepAxisIn
    points: list[SweepPointIn]
    contours: list[float] | Unset = UNSET
    point: list[float] | Unset = UNSET
    title: str | Unset = UNSET
    width: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        x_axis = self.x_axis.to_dict()

        y_axis = self.y_axis.to_dict()

        z_axis = self.z_axis.to_dict()

        points = []
        for points_item_data in self.points:
            points_item = points_item_data.to_dict()
            points.append(points_item)

        contours: list[float] | Unset = UNSET
        if not isinstance(self.contours, Unset):
            contours = self.contours

        point: list[float] | Unset = UNSET
        if not isinstance(self.point, Unset):
            point = self.point

        title = self.title

        width = self.width

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "x_axis": x_axis,
                "y_axis": y_axis,
                "z_axis": z_axis,
                "points": points,
            }
        )
        if contours is not UNSET:
            field_dict["contours"] = contours
        if point is not UNSET:
            field_dict["point"] = point
        if title is not UNSET:
            field_dict["title"] = title
        if width is not UNSET:
            field_dict["width"] = width

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.sweep_axis_in import SweepAxisIn
        from ..models.sweep_point_in import SweepPointIn

        d = dict(src_dict)
        x_axis = SweepAxisIn.from_dict(d.pop("x_axis"))

        y_axis = SweepAxisIn.from_dict(d.pop("y_axis"))

        z_axis = SweepAxisIn.from_dict(d.pop("z_axis"))

        points = []
        _points = d.pop("points")
        for points_item_data in _points:
            points_item = SweepPointIn.from_dict(points_item_data)

            points.append(points_item)

        contours = cast(list[float], d.pop("contours", UNSET))

        point = cast(list[float], d.pop("point", UNSET))

        title = d.pop("title", UNSET)

        width = d.pop("width", UNSET)

        sweep_plot_request = cls(
            x_axis=x_axis,
            y_axis=y_axis,
            z_axis=z_axis,
            points=points,
            contours=contours,
            point=point,
            title=title,
            width=width,
        )

        return sweep_plot_request
