from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.ramp_simulate_response_final_state import RampSimulateResponseFinalState
from ..models.ramp_simulate_response_initial_state import RampSimulateResponseInitialState
from ..models.ramp_simulate_response_reduction import RampSimulateResponseReduction

if TYPE_CHECKING:
    from ..models.jump_out import JumpOut
    from ..models.model_out import ModelOut
    from ..models.ramp_leg_out import RampLegOut


T = TypeVar("T", bound="RampSimulateResponse")


@_attrs_define
class RampSimulateResponse:
    """Run-up / run-down: jumps, the quasi-static prediction and a per-revolution record.

    Attributes:
        model (ModelOut): The non-dimensional model the analysis used (echoed in every response).
        reduction (RampSimulateResponseReduction): Which reduction is exact at the design speed [-].
        jumps (list[JumpOut]): Every jump between silent and rattling, in order.
        quasi_static (list[RampLegOut]): Per leg, the predicted loss speeds.
        initial_state (RampSimulateResponseInitialState): Motion over the first revolutions [-].
        final_state (RampSimulateResponseFinalState): Motion over the last revolutions [-].
        revolutions (int): Revolutions of shaft X over the schedule [-].
        contact_changes (int): Contact changes over the schedule [-].
        time_s (list[float]): Per sampled revolution: its end time [s].
        speed_rpm (list[float]): Scheduled speed [rpm].
        silent (list[bool]): Teeth on one face for the whole revolution [-].
        contact_changes_per_revolution (list[int]): Contact changes in the revolution [-].
        free_fraction (list[float]): Share of the revolution in freeplay [-].
    """

    model: ModelOut
    reduction: RampSimulateResponseReduction
    jumps: list[JumpOut]
    quasi_static: list[RampLegOut]
    initial_state: RampSimulateResponseInitialState
    final_state: RampSimulateResponseFinalState
    revolutions: int
    contact_changes: int
    time_s: list[float]
    speed_rpm: list[float]
    silent: list[bool]
    contact_changes_per_revolution: list[int]
    free_fraction: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        model = self.model.to_dict()

        reduction = self.reduction.value

        jumps = []
        for jumps_item_data in self.jumps:
            jumps_item = jumps_item_data.to_dict()
            jumps.append(jumps_item)

        quasi_static = []
        for quasi_static_item_data in self.quasi_static:
            quasi_static_item = quasi_static_item_data.to_dict()
            quasi_static.append(quasi_static_item)

        initial_state = self.initial_state.value

        final_state = self.final_state.value

        revolutions = self.revolutions

        contact_changes = self.contact_changes

        time_s = self.time_s

        speed_rpm = self.speed_rpm

        silent = self.silent

        contact_changes_per_revolution = self.contact_changes_per_revolution

        free_fraction = self.free_fraction

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "model": model,
                "reduction": reduction,
                "jumps": jumps,
                "quasi_static": quasi_static,
                "initial_state": initial_state,
                "final_state": final_state,
                "revolutions": revolutions,
                "contact_changes": contact_changes,
                "time_s": time_s,
                "speed_rpm": speed_rpm,
                "silent": silent,
                "contact_changes_per_revolution": contact_changes_per_revolution,
                "free_fraction": free_fraction,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.jump_out import JumpOut
        from ..models.model_out import ModelOut
        from ..models.ramp_leg_out import RampLegOut

        d = dict(src_dict)
        model = ModelOut.from_dict(d.pop("model"))

        reduction = RampSimulateResponseReduction(d.pop("reduction"))

        jumps = []
        _jumps = d.pop("jumps")
        for jumps_item_data in _jumps:
            jumps_item = JumpOut.from_dict(jumps_item_data)

            jumps.append(jumps_item)

        quasi_static = []
        _quasi_static = d.pop("quasi_static")
        for quasi_static_item_data in _quasi_static:
            quasi_static_item = RampLegOut.from_dict(quasi_static_item_data)

            quasi_static.append(quasi_static_item)

        initial_state = RampSimulateResponseInitialState(d.pop("initial_state"))

        final_state = RampSimulateResponseFinalState(d.pop("final_state"))

        revolutions = d.pop("revolutions")

        contact_changes = d.pop("contact_changes")

        time_s = cast(list[float], d.pop("time_s"))

        speed_rpm = cast(list[float], d.pop("speed_rpm"))

        silent = cast(list[bool], d.pop("silent"))

        contact_changes_per_revolution = cast(list[int], d.pop("contact_changes_per_revolution"))

        free_fraction = cast(list[float], d.pop("free_fraction"))

        ramp_simulate_response = cls(
            model=model,
            reduction=reduction,
            jumps=jumps,
            quasi_static=quasi_static,
            initial_state=initial_state,
            final_state=final_state,
            revolutions=revolutions,
            contact_changes=contact_changes,
            time_s=time_s,
            speed_rpm=speed_rpm,
            silent=silent,
            contact_changes_per_revolution=contact_changes_per_revolution,
            free_fraction=free_fraction,
        )

        ramp_simulate_response.additional_properties = d
        return ramp_simulate_response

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
