from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..models.series_plot_request_with_model_initial import SeriesPlotRequestWithModelInitial
from ..models.series_plot_request_with_model_phase import SeriesPlotRequestWithModelPhase
from ..models.series_plot_request_with_model_stiffness import SeriesPlotRequestWithModelStiffness
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.model_in import ModelIn
    from ..models.state_in import StateIn


T = TypeVar("T", bound="SeriesPlotRequestWithModel")


@_attrs_define
class SeriesPlotRequestWithModel:
    """SeriesPlotRequest given by `model`. A time series of Phi with the +-beta lines (the paper's Figure 5).

    Attributes:
        model (ModelIn): The non-dimensional pump model (physics.md): time in revolutions, angles in radians.
        design (None | Unset): Not allowed together with `model`: give exactly one of `design`, `model`.
        initial (SeriesPlotRequestWithModelInitial | Unset): orbit: start on the P(m,1,0) orbit(s) (both phases that
            exist unless `phase` is given; the stable one grey and thick, the other black, as in Figure 5; when none exists,
            the run from the silent state, labelled so); plc: the silent steady state; state: `state`. Default: "orbit".
        m (int | Unset): Period m [revolutions] of the orbit to start on. Default: 1.
        phase (SeriesPlotRequestWithModelPhase | Unset): Only this P(m,1,0) phase; default both.
        state (StateIn | Unset): An initial state of the simulation.
        stiffness (SeriesPlotRequestWithModelStiffness | Unset): impact: the impacting model (kappa -> infinity, section
            3); finite: the finite mesh stiffness kappa. Default: "impact".
        periods (int | Unset): Revolutions shown [rev]. Default: 4.
        transient_periods (int | Unset): Revolutions simulated before those shown [rev]. Default: 0.
        points (int | Unset): Samples of Phi over the revolutions shown [-]. Default: 1500.
        width (int | Unset): Image width [px] (PNG at 100 dpi; SVG the same size in pt * 100/72). Default: 800.
    """

    model: ModelIn
    design: None | Unset = UNSET
    initial: SeriesPlotRequestWithModelInitial | Unset = UNSET
    m: int | Unset = UNSET
    phase: SeriesPlotRequestWithModelPhase | Unset = UNSET
    state: StateIn | Unset = UNSET
    stiffness: SeriesPlotRequestWithModelStiffness | Unset = UNSET
    periods: int | Unset = UNSET
    transient_periods: int | Unset = UNSET
    points: int | Unset = UNSET
    width: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        model = self.model.to_dict()

        design = self.design

        initial: str | Unset = UNSET
        if not isinstance(self.initial, Unset):
            initial = self.initial.value

        m = self.m

        phase: str | Unset = UNSET
        if not isinstance(self.phase, Unset):
            phase = self.phase.value

        state: dict[str, Any] | Unset = UNSET
        if not isinstance(self.state, Unset):
            state = self.state.to_dict()

        stiffness: str | Unset = UNSET
        if not isinstance(self.stiffness, Unset):
            stiffness = self.stiffness.value

        periods = self.periods

        transient_periods = self.transient_periods

        points = self.points

        width = self.width

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "model": model,
            }
        )
        if design is not UNSET:
            field_dict["design"] = design
        if initial is not UNSET:
            field_dict["initial"] = initial
        if m is not UNSET:
            field_dict["m"] = m
        if phase is not UNSET:
            field_dict["phase"] = phase
        if state is not UNSET:
            field_dict["state"] = state
        if stiffness is not UNSET:
            field_dict["stiffness"] = stiffness
        if periods is not UNSET:
            field_dict["periods"] = periods
        if transient_periods is not UNSET:
            field_dict["transient_periods"] = transient_periods
        if points is not UNSET:
            field_dict["points"] = points
        if width is not UNSET:
            field_dict["width"] = width

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_in import ModelIn
        from ..models.state_in import StateIn

        d = dict(src_dict)
        model = ModelIn.from_dict(d.pop("model"))

        design = d.pop("design", UNSET)

        _initial = d.pop("initial", UNSET)
        initial: SeriesPlotRequestWithModelInitial | Unset
        if isinstance(_initial, Unset):
            initial = UNSET
        else:
            initial = SeriesPlotRequestWithModelInitial(_initial)

        m = d.pop("m", UNSET)

        _phase = d.pop("phase", UNSET)
        phase: SeriesPlotRequestWithModelPhase | Unset
        if isinstance(_phase, Unset):
            phase = UNSET
        else:
            phase = SeriesPlotRequestWithModelPhase(_phase)

        _state = d.pop("state", UNSET)
        state: StateIn | Unset
        if isinstance(_state, Unset):
            state = UNSET
        else:
            state = StateIn.from_dict(_state)

        _stiffness = d.pop("stiffness", UNSET)
        stiffness: SeriesPlotRequestWithModelStiffness | Unset
        if isinstance(_stiffness, Unset):
            stiffness = UNSET
        else:
            stiffness = SeriesPlotRequestWithModelStiffness(_stiffness)

        periods = d.pop("periods", UNSET)

        transient_periods = d.pop("transient_periods", UNSET)

        points = d.pop("points", UNSET)

        width = d.pop("width", UNSET)

        series_plot_request_with_model = cls(
            model=model,
            design=design,
            initial=initial,
            m=m,
            phase=phase,
            state=state,
            stiffness=stiffness,
            periods=periods,
            transient_periods=transient_periods,
            points=points,
            width=width,
        )

        return series_plot_request_with_model
