from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="ModelIn")


@_attrs_define
class ModelIn:
    """The non-dimensional pump model (physics.md): time in revolutions, angles in radians.

    Attributes:
        delta (float): Rescaled mean damping cbar T_p / Ibar [-], 1e-12 to 1e+06.
        kappa (float): Rescaled mesh stiffness k r^2 T_p^2 / Ibar [-], 1e-12 to 1e+15.
        beta (float): Half backlash as an angle b / (2 r) [rad], 1e-12 to 1.
        epsilon (float): Eccentricity as an angle e / r [rad], 0 to 1.
        eta (float | Unset): Inertia asymmetry (I_X - I_Y)/(I_X + I_Y), eq. (5) [-], in (-1, 1). Default: 0.0.
        zeta (float | Unset): Damping asymmetry (c_X - c_Y)/(c_X + c_Y) [-], in (-1, 1); 0 is the paper's 2-dof model
            (6), zeta = eta its 1-dof model (4). Default: 0.0.
    """

    delta: float
    kappa: float
    beta: float
    epsilon: float
    eta: float | Unset = UNSET
    zeta: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        delta = self.delta

        kappa = self.kappa

        beta = self.beta

        epsilon = self.epsilon

        eta = self.eta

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
        delta = d.pop("delta")

        kappa = d.pop("kappa")

        beta = d.pop("beta")

        epsilon = d.pop("epsilon")

        eta = d.pop("eta", UNSET)

        zeta = d.pop("zeta", UNSET)

        model_in = cls(
            delta=delta,
            kappa=kappa,
            beta=beta,
            epsilon=epsilon,
            eta=eta,
            zeta=zeta,
        )

        return model_in
