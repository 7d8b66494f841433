from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="ModelColumns")


@_attrs_define
class ModelColumns:
    """Models as columns: one equal-length array per key of ModelIn (eta, zeta default to 0).

    Attributes:
        delta (list[float]): Rescaled damping [-], 1e-12 to 1e+06.
        kappa (list[float]): Rescaled stiffness [-], 1e-12 to 1e+15.
        beta (list[float]): Half backlash [rad], 1e-12 to 1.
        epsilon (list[float]): Eccentricity [rad], 0 to 1.
        eta (list[float] | Unset): Inertia asymmetry [-], in (-1, 1); omitted: all 0.
        zeta (list[float] | Unset): Damping asymmetry [-], in (-1, 1); omitted: all 0.
    """

    delta: list[float]
    kappa: list[float]
    beta: list[float]
    epsilon: list[float]
    eta: list[float] | Unset = UNSET
    zeta: list[float] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        delta = self.delta

        kappa = self.kappa

        beta = self.beta

        epsilon = self.epsilon

        eta: list[float] | Unset = UNSET
        if not isinstance(self.eta, Unset):
            eta = self.eta

        zeta: list[float] | Unset = UNSET
        if not isinstance(self.zeta, Unset):
            zeta = self.zeta

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "delta": delta,
                "kappa": kappa,
                "beta": beta,
                "epsilon": epsilon,
            }
        )
        if eta is not UNSET:
            field_dict["eta"] = eta
        if zeta is not UNSET:
            field_dict["zeta"] = zeta

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        delta = cast(list[float], d.pop("delta"))

        kappa = cast(list[float], d.pop("kappa"))

        beta = cast(list[float], d.pop("beta"))

        epsilon = cast(list[float], d.pop("epsilon"))

        eta = cast(list[float], d.pop("eta", UNSET))

        zeta = cast(list[float], d.pop("zeta", UNSET))

        model_columns = cls(
            delta=delta,
            kappa=kappa,
            beta=beta,
            epsilon=epsilon,
            eta=eta,
            zeta=zeta,
        )

        return model_columns
