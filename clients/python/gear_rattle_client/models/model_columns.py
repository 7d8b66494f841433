from collections.abc import Mapping
from typing import Any, TypeVar, Optional, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast
from typing import Union






T = TypeVar("T", bound="ModelColumns")



@_attrs_define
class ModelColumns:
    """ Models as columns: one equal-length array per key of ModelIn (eta, zeta default to 0).

        Attributes:
            delta (list[float]): Rescaled damping [-], 1e-12 to 1e+06.
            kappa (list[float]): Rescaled stiffness [-], 1e-12 to 1e+15.
            beta (list[float]): Half backlash [rad], 1e-12 to 1.
            epsilon (list[float]): Eccentricity [rad], 0 to 1.
            eta (Union[Unset, list[float]]): Inertia asymmetry [-], in (-1, 1); omitted: all 0.
            zeta (Union[Unset, list[float]]): Damping asymmetry [-], in (-1, 1); omitted: all 0.
     """

    delta: list[float]
    kappa: list[float]
    beta: list[float]
    epsilon: list[float]
    eta: Union[Unset, list[float]] = UNSET
    zeta: Union[Unset, list[float]] = UNSET





    def to_dict(self) -> dict[str, Any]:
        delta = self.delta



        kappa = self.kappa



        beta = self.beta



        epsilon = self.epsilon



        eta: Union[Unset, list[float]] = UNSET
        if not isinstance(self.eta, Unset):
            eta = self.eta



        zeta: Union[Unset, list[float]] = UNSET
        if not isinstance(self.zeta, Unset):
            zeta = self.zeta




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "delta": delta,
            "kappa": kappa,
            "beta": beta,
            "epsilon": epsilon,
        })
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

