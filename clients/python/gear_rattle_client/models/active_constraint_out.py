from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.active_constraint_out_side import ActiveConstraintOutSide

T = TypeVar("T", bound="ActiveConstraintOut")


@_attrs_define
class ActiveConstraintOut:
    """A constraint active at the optimum, with its multiplier.

    Attributes:
        name (str): The constraint's request key (rattle rows: rattle_m<M>, and with eq22_23 also rattle_in_phase_m<M>).
        side (ActiveConstraintOutSide): Which bound of it the optimum sits on.
        bound (float): The bound's value [in `unit`].
        unit (str): Unit of `bound`: -, kg m^2 or rad.
        multiplier (float | None): d(objective_value)/d(bound) at the optimum [objective unit per bound unit]: for
            max_epsilon_crit the gain in epsilon_crit [rad] per unit of the bound; for min_modification the change of the
            least modification [kg m^2]; for max_worst_case_margin the change of the worst-case margin [-]. Rattle rows: per
            rad of half backlash beta.
    """

    name: str
    side: ActiveConstraintOutSide
    bound: float
    unit: str
    multiplier: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        side = self.side.value

        bound = self.bound

        unit = self.unit

        multiplier: float | None
        multiplier = self.multiplier

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "name": name,
                "side": side,
                "bound": bound,
                "unit": unit,
                "multiplier": multiplier,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = d.pop("name")

        side = ActiveConstraintOutSide(d.pop("side"))

        bound = d.pop("bound")

        unit = d.pop("unit")

        def _parse_multiplier(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        multiplier = _parse_multiplier(d.pop("multiplier"))

        active_constraint_out = cls(
            name=name,
            side=side,
            bound=bound,
            unit=unit,
            multiplier=multiplier,
        )

        active_constraint_out.additional_properties = d
        return active_constraint_out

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
