from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.branch_point_phase_type_0 import BranchPointPhaseType0

if TYPE_CHECKING:
    from ..models.multiplier import Multiplier


T = TypeVar("T", bound="BranchPoint")


@_attrs_define
class BranchPoint:
    """One orbit on the branch.

    Attributes:
        value (float): Parameter value [the parameter's unit].
        sigma (float | None): Impact phase in [0, 1) [rev]; P(m,1,0) only.
        sigma_a (float | None): Phase of the first impact [rev] (+beta for P(1,1,1), the first +beta impact for
            P(2m,2,0)); null for P(m,1,0).
        sigma_b (float | None): Phase of the second impact [rev] (-beta for P(1,1,1), the second +beta impact for
            P(2m,2,0)); null for P(m,1,0).
        phase (BranchPointPhaseType0 | None): P(m,1,0): in phase (cos 2 pi sigma > 0) or out of phase; null otherwise.
        impact_velocity (float): |Psi| at the first impact [rad/rev].
        impact_velocity_b (float | None): |Psi| at the second impact [rad/rev]; null for P(m,1,0).
        min_phi (float): Minimum of Phi over the period (exact flight extremes) [rad].
        max_phi (float): Maximum of Phi over the period [rad].
        admissible (bool): The orbit stays inside the freeplay band between impacts and arrives at each face from inside
            [-].
        stable (bool): Admissible and every multiplier inside the unit circle [-].
        multipliers (list[Multiplier]): Floquet multipliers of the period's impact map, largest modulus first [-].
    """

    value: float
    sigma: float | None
    sigma_a: float | None
    sigma_b: float | None
    phase: BranchPointPhaseType0 | None
    impact_velocity: float
    impact_velocity_b: float | None
    min_phi: float
    max_phi: float
    admissible: bool
    stable: bool
    multipliers: list[Multiplier]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        value = self.value

        sigma: float | None
        sigma = self.sigma

        sigma_a: float | None
        sigma_a = self.sigma_a

        sigma_b: float | None
        sigma_b = self.sigma_b

        phase: None | str
        if isinstance(self.phase, BranchPointPhaseType0):
            phase = self.phase.value
        else:
            phase = self.phase

        impact_velocity = self.impact_velocity

        impact_velocity_b: float | None
        impact_velocity_b = self.impact_velocity_b

        min_phi = self.min_phi

        max_phi = self.max_phi

        admissible = self.admissible

        stable = self.stable

        multipliers = []
        for multipliers_item_data in self.multipliers:
            multipliers_item = multipliers_item_data.to_dict()
            multipliers.append(multipliers_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "value": value,
                "sigma": sigma,
                "sigma_a": sigma_a,
                "sigma_b": sigma_b,
                "phase": phase,
                "impact_velocity": impact_velocity,
                "impact_velocity_b": impact_velocity_b,
                "min_phi": min_phi,
                "max_phi": max_phi,
                "admissible": admissible,
                "stable": stable,
                "multipliers": multipliers,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.multiplier import Multiplier

        d = dict(src_dict)
        value = d.pop("value")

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

        def _parse_phase(data: object) -> BranchPointPhaseType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                phase_type_0 = BranchPointPhaseType0(data)

                return phase_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BranchPointPhaseType0 | None, data)

        phase = _parse_phase(d.pop("phase"))

        impact_velocity = d.pop("impact_velocity")

        def _parse_impact_velocity_b(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        impact_velocity_b = _parse_impact_velocity_b(d.pop("impact_velocity_b"))

        min_phi = d.pop("min_phi")

        max_phi = d.pop("max_phi")

        admissible = d.pop("admissible")

        stable = d.pop("stable")

        multipliers = []
        _multipliers = d.pop("multipliers")
        for multipliers_item_data in _multipliers:
            multipliers_item = Multiplier.from_dict(multipliers_item_data)

            multipliers.append(multipliers_item)

        branch_point = cls(
            value=value,
            sigma=sigma,
            sigma_a=sigma_a,
            sigma_b=sigma_b,
            phase=phase,
            impact_velocity=impact_velocity,
            impact_velocity_b=impact_velocity_b,
            min_phi=min_phi,
            max_phi=max_phi,
            admissible=admissible,
            stable=stable,
            multipliers=multipliers,
        )

        branch_point.additional_properties = d
        return branch_point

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
