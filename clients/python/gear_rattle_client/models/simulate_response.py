from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.simulate_response_reduction import SimulateResponseReduction
from ..models.simulate_response_stiffness import SimulateResponseStiffness

if TYPE_CHECKING:
    from ..models.attractor_out import AttractorOut
    from ..models.model_out import ModelOut
    from ..models.series_out import SeriesOut


T = TypeVar("T", bound="SimulateResponse")


@_attrs_define
class SimulateResponse:
    """Attractor, impacts and the downsampled motion of one simulation.

    Attributes:
        model (ModelOut): The non-dimensional model the analysis used (echoed in every response).
        reduction (SimulateResponseReduction): Which reduction is exact: 1-dof (4), 2-dof (6) or general [-].
        stiffness (SimulateResponseStiffness): Mesh model used [-].
        window (list[float]): Start and end of the statistics window [rev].
        attractor (AttractorOut): Classification and statistics of the motion in the statistics window.
        impact_times (list[float]): Impact times in the window, the last 10000 at most [rev].
        impact_velocities (list[float]): Impact speeds |Psi| [rad/rev].
        impact_faces (list[int]): Face of each impact, +1 or -1 [-].
        truncated (bool): The run stopped early (chatter) [-].
        series (SeriesOut): The motion at equally spaced times over the statistics window.
    """

    model: ModelOut
    reduction: SimulateResponseReduction
    stiffness: SimulateResponseStiffness
    window: list[float]
    attractor: AttractorOut
    impact_times: list[float]
    impact_velocities: list[float]
    impact_faces: list[int]
    truncated: bool
    series: SeriesOut
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        model = self.model.to_dict()

        reduction = self.reduction.value

        stiffness = self.stiffness.value

        window = self.window

        attractor = self.attractor.to_dict()

        impact_times = self.impact_times

        impact_velocities = self.impact_velocities

        impact_faces = self.impact_faces

        truncated = self.truncated

        series = self.series.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "model": model,
                "reduction": reduction,
                "stiffness": stiffness,
                "window": window,
                "attractor": attractor,
                "impact_times": impact_times,
                "impact_velocities": impact_velocities,
                "impact_faces": impact_faces,
                "truncated": truncated,
                "series": series,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.attractor_out import AttractorOut
        from ..models.model_out import ModelOut
        from ..models.series_out import SeriesOut

        d = dict(src_dict)
        model = ModelOut.from_dict(d.pop("model"))

        reduction = SimulateResponseReduction(d.pop("reduction"))

        stiffness = SimulateResponseStiffness(d.pop("stiffness"))

        window = cast(list[float], d.pop("window"))

        attractor = AttractorOut.from_dict(d.pop("attractor"))

        impact_times = cast(list[float], d.pop("impact_times"))

        impact_velocities = cast(list[float], d.pop("impact_velocities"))

        impact_faces = cast(list[int], d.pop("impact_faces"))

        truncated = d.pop("truncated")

        series = SeriesOut.from_dict(d.pop("series"))

        simulate_response = cls(
            model=model,
            reduction=reduction,
            stiffness=stiffness,
            window=window,
            attractor=attractor,
            impact_times=impact_times,
            impact_velocities=impact_velocities,
            impact_faces=impact_faces,
            truncated=truncated,
            series=series,
        )

        simulate_response.additional_properties = d
        return simulate_response

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
