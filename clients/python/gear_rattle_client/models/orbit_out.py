from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.orbit_out_phase_type_0 import OrbitOutPhaseType0
from ..models.orbit_out_type import OrbitOutType

if TYPE_CHECKING:
    from ..models.multiplier import Multiplier
    from ..models.orbit_out_asymptotic import OrbitOutAsymptotic


T = TypeVar("T", bound="OrbitOut")


@_attrs_define
class OrbitOut:
    """One periodic impacting orbit: P(m,1,0) (one impact at +beta per m revolutions) or
    P(1,1,1) (one impact at each side per revolution: torque reversal).

        Attributes:
            type_ (OrbitOutType): Orbit family.
            m (int): Period [revolutions].
            phase (None | OrbitOutPhaseType0): P(m,1,0) solution: in phase (sigma near 0) or out of phase (near 1/2); null
                for P(1,1,1).
            exists (bool): The orbit's defining equations have a solution ((18): |arcsin arg| <= 1).
            admissible (bool): The solution stays inside the freeplay band between impacts: a real motion of the pump.
            sigma (float | None): Impact phase in [0, 1) [revolutions]; P(m,1,0) only.
            sigma_a (float | None): Impact phase at +beta [revolutions]; P(1,1,1) only.
            sigma_b (float | None): Impact phase at -beta [revolutions]; P(1,1,1) only.
            impact_velocity (float | None): Relative velocity |Psi| at the +beta impact [rad/revolution].
            impact_velocity_b (float | None): Relative velocity |Psi| at the -beta impact [rad/revolution]; P(1,1,1) only.
            min_phi (float | None): Minimum of Phi over the flight(s) [rad].
            max_phi (float | None): Maximum of Phi over the flight(s) [rad].
            stable (bool | None): All multipliers inside the unit circle; null when not admissible.
            multipliers (list[Multiplier]): Floquet multipliers of the impact-to-impact map [-]; empty if not applicable.
            near_boundary (bool): The orbit lies within 1e-9 (relative) of an existence or admissibility boundary (a near-
                degenerate or fold-pair root, a flight within 1e-9 of +-beta, a grazing approach): a change of the inputs in
                their last digits may add, remove or re-classify it [-].
            asymptotic (OrbitOutAsymptotic): The paper's asymptotic values ((19), (22)/(23)) beside the exact ones, keyed by
                quantity and equation [units as the matching exact field].
    """

    type_: OrbitOutType
    m: int
    phase: None | OrbitOutPhaseType0
    exists: bool
    admissible: bool
    sigma: float | None
    sigma_a: float | None
    sigma_b: float | None
    impact_velocity: float | None
    impact_velocity_b: float | None
    min_phi: float | None
    max_phi: float | None
    stable: bool | None
    multipliers: list[Multiplier]
    near_boundary: bool
    asymptotic: OrbitOutAsymptotic
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_.value

        m = self.m

        phase: None | str
        if isinstance(self.phase, OrbitOutPhaseType0):
            phase = self.phase.value
        else:
            phase = self.phase

        exists = self.exists

        admissible = self.admissible

        sigma: float | None
        sigma = self.sigma

        sigma_a: float | None
        sigma_a = self.sigma_a

        sigma_b: float | None
        sigma_b = self.sigma_b

        impact_velocity: float | None
        impact_velocity = self.impact_velocity

        impact_velocity_b: float | None
        impact_velocity_b = self.impact_velocity_b

        min_phi: float | None
        min_phi = self.min_phi

        max_phi: float | None
        max_phi = self.max_phi

        stable: bool | None
        stable = self.stable

        multipliers = []
        for multipliers_item_data in self.multipliers:
            multipliers_item = multipliers_item_data.to_dict()
            multipliers.append(multipliers_item)

        near_boundary = self.near_boundary

        asymptotic = self.asymptotic.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "type": type_,
                "m": m,
                "phase": phase,
                "exists": exists,
                "admissible": admissible,
                "sigma": sigma,
                "sigma_a": sigma_a,
                "sigma_b": sigma_b,
                "impact_velocity": impact_velocity,
                "impact_velocity_b": impact_velocity_b,
                "min_phi": min_phi,
                "max_phi": max_phi,
                "stable": stable,
                "multipliers": multipliers,
                "near_boundary": near_boundary,
                "asymptotic": asymptotic,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.multiplier import Multiplier
        from ..models.orbit_out_asymptotic import OrbitOutAsymptotic

        d = dict(src_dict)
        type_ = OrbitOutType(d.pop("type"))

        m = d.pop("m")

        def _parse_phase(data: object) -> None | OrbitOutPhaseType0:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                phase_type_0 = OrbitOutPhaseType0(data)

                return phase_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OrbitOutPhaseType0, data)

        phase = _parse_phase(d.pop("phase"))

        exists = d.pop("exists")

        admissible = d.pop("admissible")

        def _parse_sigma(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        sigma = _parse_sigma(d.pop("sigma"))

        def _parse_sigma_a(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        sigma_a = _parse_sigma_a(d.pop("sigma_a"))

        def _parse_sigma_b(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        sigma_b = _parse_sigma_b(d.pop("sigma_b"))

        def _parse_impact_velocity(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        impact_velocity = _parse_impact_velocity(d.pop("impact_velocity"))

        def _parse_impact_velocity_b(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        impact_velocity_b = _parse_impact_velocity_b(d.pop("impact_velocity_b"))

        def _parse_min_phi(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        min_phi = _parse_min_phi(d.pop("min_phi"))

        def _parse_max_phi(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_phi = _parse_max_phi(d.pop("max_phi"))

        def _parse_stable(data: object) -> bool | None:
            if data is None:
                return data
            return cast(bool | None, data)

        stable = _parse_stable(d.pop("stable"))

        multipliers = []
        _multipliers = d.pop("multipliers")
        for multipliers_item_data in _multipliers:
            multipliers_item = Multiplier.from_dict(multipliers_item_data)

            multipliers.append(multipliers_item)

        near_boundary = d.pop("near_boundary")

        asymptotic = OrbitOutAsymptotic.from_dict(d.pop("asymptotic"))

        orbit_out = cls(
            type_=type_,
            m=m,
            phase=phase,
            exists=exists,
            admissible=admissible,
            sigma=sigma,
            sigma_a=sigma_a,
            sigma_b=sigma_b,
            impact_velocity=impact_velocity,
            impact_velocity_b=impact_velocity_b,
            min_phi=min_phi,
            max_phi=max_phi,
            stable=stable,
            multipliers=multipliers,
            near_boundary=near_boundary,
            asymptotic=asymptotic,
        )

        orbit_out.additional_properties = d
        return orbit_out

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
