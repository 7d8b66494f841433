from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.rattle_response_reduction import RattleResponseReduction

if TYPE_CHECKING:
    from ..models.model_out import ModelOut
    from ..models.orbit_out import OrbitOut


T = TypeVar("T", bound="RattleResponse")


@_attrs_define
class RattleResponse:
    """Rattle orbits of the impacting model (kappa -> infinity), with admissibility and stability.

    Attributes:
        m_max (int): Largest period listed [revolutions].
        orbits (list[OrbitOut]): Every P(m,1,0) for m = 1..m_max, both phases, existing or not; then the P(1,1,1) orbits
            found.
        model (ModelOut): The non-dimensional model the analysis used (echoed in every response).
        reduction (RattleResponseReduction): Which reduction is exact: 1-dof (4), 2-dof (6) or general.
    """

    m_max: int
    orbits: list[OrbitOut]
    model: ModelOut
    reduction: RattleResponseReduction
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        m_max = self.m_max

        orbits = []
        for orbits_item_data in self.orbits:
            orbits_item = orbits_item_data.to_dict()
            orbits.append(orbits_item)

        model = self.model.to_dict()

        reduction = self.reduction.value

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "m_max": m_max,
                "orbits": orbits,
                "model": model,
                "reduction": reduction,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_out import ModelOut
        from ..models.orbit_out import OrbitOut

        d = dict(src_dict)
        m_max = d.pop("m_max")

        orbits = []
        _orbits = d.pop("orbits")
        for orbits_item_data in _orbits:
            orbits_item = OrbitOut.from_dict(orbits_item_data)

            orbits.append(orbits_item)

        model = ModelOut.from_dict(d.pop("model"))

        reduction = RattleResponseReduction(d.pop("reduction"))

        rattle_response = cls(
            m_max=m_max,
            orbits=orbits,
            model=model,
            reduction=reduction,
        )

        rattle_response.additional_properties = d
        return rattle_response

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
