from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="StateIn")


@_attrs_define
class StateIn:
    """An initial state of the simulation.

    Attributes:
        phi (float): Relative angle Phi [rad], -1 to 1 (within +-beta for the impacting model).
        psi (float): Relative velocity Psi = Phi' [rad/rev], -1000 to 1000.
        z (float | Unset): Z = theta_X' + theta_Y' [rad/rev], -1000 to 1000; default 4 pi. Default: 12.566370614359172.
        tau (float | Unset): Start time tau [rev]. Default: 0.0.
    """

    phi: float
    psi: float
    z: float | Unset = UNSET
    tau: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        phi = self.phi

        psi = self.psi

        z = self.z

        tau = self.tau

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "phi": phi,
                "psi": psi,
            }
        )
        if z is not UNSET:
            field_dict["z"] = z
        if tau is not UNSET:
            field_dict["tau"] = tau

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        phi = d.pop("phi")

        psi = d.pop("psi")

        z = d.pop("z", UNSET)

        tau = d.pop("tau", UNSET)

        state_in = cls(
            phi=phi,
            psi=psi,
            z=z,
            tau=tau,
        )

        return state_in
