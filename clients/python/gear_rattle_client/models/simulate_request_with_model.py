from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..models.simulate_request_with_model_stiffness import SimulateRequestWithModelStiffness
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.initial_state import InitialState
    from ..models.model_in import ModelIn
    from ..models.orbit_start import OrbitStart
    from ..models.ramp_drag_law import RampDragLaw
    from ..models.ramp_in import RampIn


T = TypeVar("T", bound="SimulateRequestWithModel")


@_attrs_define
class SimulateRequestWithModel:
    """SimulateRequest given by `model`. One pump, one initial state: simulate and classify where the motion ends up.

    Attributes:
        model (ModelIn): The non-dimensional pump model (physics.md): time in revolutions, angles in radians.
        design (None | Unset): Not allowed together with `model`: give exactly one of `design`, `model`.
        stiffness (SimulateRequestWithModelStiffness | Unset): Mesh model: `finite` (stiffness kappa, eqs. (1), (6)) or
            `impact` (the impacting limit kappa -> infinity of section 3). Default: "finite".
        initial (InitialState | Literal['plc'] | OrbitStart | Unset): `plc` (the exact silent steady state; its rigid
            limit for `impact`), an explicit state {phi, psi, z}, or a rattle orbit {orbit, m, phase | index} (its state
            carried along the exact flight to an integer time). Default: "plc".
        periods (int | Unset): Revolutions in the statistics window [rev]; periods + transient_periods at most 100000,
            and for the finite model (periods + transient_periods) x mesh cycles per revolution at most 5e+07. One request
            computes for at most 5 s (a 422 naming periods beyond; longer runs: a simulate job, POST /v1/jobs). Default:
            100.
        transient_periods (int | Unset): Revolutions discarded before the window [rev]; counts towards the caps of
            `periods`. Default: 0.
        points (int | Unset): Samples of the returned series over the window [-]. Default: 500.
        restitution (float | Unset): Impact restitution r in (0, 1] (impacting model) [-]. Default: 1.0.
        ramp (RampIn | Unset): A slow speed ramp in dimensional time (design requests only): from speed_rpm_start to
            speed_rpm_end in duration_s, held for hold_s, then (with back) back to speed_rpm_start.
        drag_law (RampDragLaw | Unset): Drag law along the ramp: c_i(N) = c_i (N / speed_rpm)^exponent.
    """

    model: ModelIn
    design: None | Unset = UNSET
    stiffness: SimulateRequestWithModelStiffness | Unset = UNSET
    initial: InitialState | Literal["plc"] | OrbitStart | Unset = UNSET
    periods: int | Unset = UNSET
    transient_periods: int | Unset = UNSET
    points: int | Unset = UNSET
    restitution: float | Unset = UNSET
    ramp: RampIn | Unset = UNSET
    drag_law: RampDragLaw | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.initial_state import InitialState
        from ..models.orbit_start import OrbitStart

        model = self.model.to_dict()

        design = self.design

        stiffness: str | Unset = UNSET
        if not isinstance(self.stiffness, Unset):
            stiffness = self.stiffness.value

        initial: dict[str, Any] | Literal["plc"] | Unset
        if isinstance(self.initial, Unset):
            initial = UNSET
        elif isinstance(self.initial, InitialState):
            initial = self.initial.to_dict()
        elif isinstance(self.initial, OrbitStart):
            initial = self.initial.to_dict()
        else:
            initial = self.initial

        periods = self.periods

        transient_periods = self.transient_periods

        points = self.points

        restitution = self.restitution

        ramp: dict[str, Any] | Unset = UNSET
        if not isinstance(self.ramp, Unset):
            ramp = self.ramp.to_dict()

        drag_law: dict[str, Any] | Unset = UNSET
        if not isinstance(self.drag_law, Unset):
            drag_law = self.drag_law.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "model": model,
            }
        )
        if design is not UNSET:
            field_dict["design"] = design
        if stiffness is not UNSET:
            field_dict["stiffness"] = stiffness
        if initial is not UNSET:
            field_dict["initial"] = initial
        if periods is not UNSET:
            field_dict["periods"] = periods
        if transient_periods is not UNSET:
            field_dict["transient_periods"] = transient_periods
        if points is not UNSET:
            field_dict["points"] = points
        if restitution is not UNSET:
            field_dict["restitution"] = restitution
        if ramp is not UNSET:
            field_dict["ramp"] = ramp
        if drag_law is not UNSET:
            field_dict["drag_law"] = drag_law

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.initial_state import InitialState
        from ..models.model_in import ModelIn
        from ..models.orbit_start import OrbitStart
        from ..models.ramp_drag_law import RampDragLaw
        from ..models.ramp_in import RampIn

        d = dict(src_dict)
        model = ModelIn.from_dict(d.pop("model"))

        design = d.pop("design", UNSET)

        _stiffness = d.pop("stiffness", UNSET)
        stiffness: SimulateRequestWithModelStiffness | Unset
        if isinstance(_stiffness, Unset):
            stiffness = UNSET
        else:
            stiffness = SimulateRequestWithModelStiffness(_stiffness)

        def _parse_initial(data: object) -> InitialState | Literal["plc"] | OrbitStart | Unset:
            if isinstance(data, Unset):
                return data
            initial_type_0 = cast(Literal["plc"], data)
            if initial_type_0 != "plc":
                raise ValueError(f"initial_type_0 must match const 'plc', got '{initial_type_0}'")
            return initial_type_0
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                initial_type_1 = InitialState.from_dict(data)

                return initial_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            initial_type_2 = OrbitStart.from_dict(data)

            return initial_type_2

        initial = _parse_initial(d.pop("initial", UNSET))

        periods = d.pop("periods", UNSET)

        transient_periods = d.pop("transient_periods", UNSET)

        points = d.pop("points", UNSET)

        restitution = d.pop("restitution", UNSET)

        _ramp = d.pop("ramp", UNSET)
        ramp: RampIn | Unset
        if isinstance(_ramp, Unset):
            ramp = UNSET
        else:
            ramp = RampIn.from_dict(_ramp)

        _drag_law = d.pop("drag_law", UNSET)
        drag_law: RampDragLaw | Unset
        if isinstance(_drag_law, Unset):
            drag_law = UNSET
        else:
            drag_law = RampDragLaw.from_dict(_drag_law)

        simulate_request_with_model = cls(
            model=model,
            design=design,
            stiffness=stiffness,
            initial=initial,
            periods=periods,
            transient_periods=transient_periods,
            points=points,
            restitution=restitution,
            ramp=ramp,
            drag_law=drag_law,
        )

        return simulate_request_with_model
