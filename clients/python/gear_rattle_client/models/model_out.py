from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ModelOut")


@_attrs_define
class ModelOut:
    """The non-dimensional model the analysis used (echoed in every response).

    Attributes:
        delta (float): Rescaled mean damping [-].
        kappa (float): Rescaled mesh stiffness [-].
        beta (float): Half backlash as an angle [rad].
        epsilon (float): Eccentricity as an angle [rad].
        eta (float): Inertia asymmetry [-].
        zeta (float): Damping asymmetry [-].
    """

    delta: float
    kappa: float
    beta: float
    epsilon: float
    eta: float
    zeta: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        delta = self.delta

        kappa = self.kappa

        beta = self.beta

        epsilon = self.epsilon

        eta = self.eta

        zeta = self.zeta

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "delta": delta,
                "kappa": kappa,
                "beta": beta,
                "epsilon": epsilon,
                "eta": eta,
                "zeta": zeta,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        delta = d.pop("delta")

        kappa = d.pop("kappa")

        beta = d.pop("beta")

        epsilon = d.pop("epsilon")

        eta = d.pop("eta")

        zeta = d.pop("zeta")

        model_out = cls(
            delta=delta,
            kappa=kappa,
            beta=beta,
            epsilon=epsilon,
            eta=eta,
            zeta=zeta,
        )

        model_out.additional_properties = d
        return model_out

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
