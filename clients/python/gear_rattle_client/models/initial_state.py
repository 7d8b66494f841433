from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="InitialState")


@_attrs_define
class InitialState:
    """An explicit initial state in the (Phi, Psi, Z) coordinates of eq. (6), at tau = 0.

    Attributes:
        phi (float): Relative displacement Phi = theta_X - theta_Y + e(0) [rad], -1 to 1 (beta is at most 1 rad); within
            [-beta, beta] for the impacting model.
        psi (float): Relative velocity Psi = Phi' [rad/rev], -1000 to 1000.
        z (float | Unset): Sum of the shaft speeds Z = theta_X' + theta_Y' [rad/rev], -1000 to 1000; 4 pi (both shafts
            at one revolution per revolution) if absent. Default: 12.566370614359172.
    """

    phi: float
    psi: float
    z: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        phi = self.phi

        psi = self.psi

        z = self.z

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "phi": phi,
                "psi": psi,
            }
        )
        if z is not UNSET:
            field_dict["z"] = z

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        phi = d.pop("phi")

        psi = d.pop("psi")

        z = d.pop("z", UNSET)

        initial_state = cls(
            phi=phi,
            psi=psi,
            z=z,
        )

        return initial_state
