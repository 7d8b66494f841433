from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="AttractorOut")


@_attrs_define
class AttractorOut:
    """Classification and statistics of the motion in the statistics window.

    Attributes:
        type_ (str): `PLC` (silent, proven: at the end of the run the teeth provably never lose contact again; impacting
            model: stuck at +beta for ever), `P(m,n+,n-)` (the impacts of the window recur with period m <= 8 revolutions to
            tolerance, n+- impacts per period on +-beta), or `unsettled` (neither within the run: a transient still running
            or a motion that does not repeat; run longer, e.g. a larger transient_periods). `other`, of earlier versions, is
            no longer produced [-].
        m (int | None): Period in revolutions; null for PLC and unsettled [rev].
        impacts_per_period_plus (int): Impacts per period on the +beta face [-].
        impacts_per_period_minus (int): Impacts per period on the -beta face (torque reversal) [-].
        impacts_per_revolution (float): Impacts in the window per revolution [1/rev].
        max_impact_velocity (float): Largest impact speed |Psi| [rad/rev].
        rms_impact_velocity (float): RMS impact speed [rad/rev].
        fraction_out_of_contact (float): Share of the window spent in freeplay [-].
        energy_dissipated_per_revolution (float | None): Kinetic energy lost in impacts per revolution [Ibar
            rad^2/T_p^2]; null for the finite model.
        chatter (bool): Impacts accumulated past the chatter cap with the teeth pulling apart (run stopped) [-].
    """

    type_: str
    m: int | None
    impacts_per_period_plus: int
    impacts_per_period_minus: int
    impacts_per_revolution: float
    max_impact_velocity: float
    rms_impact_velocity: float
    fraction_out_of_contact: float
    energy_dissipated_per_revolution: float | None
    chatter: bool
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        m: int | None
        m = self.m

        impacts_per_period_plus = self.impacts_per_period_plus

        impacts_per_period_minus = self.impacts_per_period_minus

        impacts_per_revolution = self.impacts_per_revolution

        max_impact_velocity = self.max_impact_velocity

        rms_impact_velocity = self.rms_impact_velocity

        fraction_out_of_contact = self.fraction_out_of_contact

        energy_dissipated_per_revolution: float | None
        energy_dissipated_per_revolution = self.energy_dissipated_per_revolution

        chatter = self.chatter

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "type": type_,
                "m": m,
                "impacts_per_period_plus": impacts_per_period_plus,
                "impacts_per_period_minus": impacts_per_period_minus,
                "impacts_per_revolution": impacts_per_revolution,
                "max_impact_velocity": max_impact_velocity,
                "rms_impact_velocity": rms_impact_velocity,
                "fraction_out_of_contact": fraction_out_of_contact,
                "energy_dissipated_per_revolution": energy_dissipated_per_revolution,
                "chatter": chatter,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        type_ = d.pop("type")

        def _parse_m(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        m = _parse_m(d.pop("m"))

        impacts_per_period_plus = d.pop("impacts_per_period_plus")

        impacts_per_period_minus = d.pop("impacts_per_period_minus")

        impacts_per_revolution = d.pop("impacts_per_revolution")

        max_impact_velocity = d.pop("max_impact_velocity")

        rms_impact_velocity = d.pop("rms_impact_velocity")

        fraction_out_of_contact = d.pop("fraction_out_of_contact")

        def _parse_energy_dissipated_per_revolution(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        energy_dissipated_per_revolution = _parse_energy_dissipated_per_revolution(
            d.pop("energy_dissipated_per_revolution")
        )

        chatter = d.pop("chatter")

        attractor_out = cls(
            type_=type_,
            m=m,
            impacts_per_period_plus=impacts_per_period_plus,
            impacts_per_period_minus=impacts_per_period_minus,
            impacts_per_revolution=impacts_per_revolution,
            max_impact_velocity=max_impact_velocity,
            rms_impact_velocity=rms_impact_velocity,
            fraction_out_of_contact=fraction_out_of_contact,
            energy_dissipated_per_revolution=energy_dissipated_per_revolution,
            chatter=chatter,
        )

        attractor_out.additional_properties = d
        return attractor_out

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
