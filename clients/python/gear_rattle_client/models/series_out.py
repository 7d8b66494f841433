from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="SeriesOut")


@_attrs_define
class SeriesOut:
    """The motion at equally spaced times over the statistics window.

    Attributes:
        tau (list[float]): Times [rev].
        phi (list[float]): Relative displacement Phi [rad].
        psi (list[float]): Relative velocity Psi [rad/rev].
        z (list[float]): Sum of the shaft speeds Z [rad/rev].
        regime (list[int]): +1 X drives Y (or stuck at +beta), 0 freeplay, -1 Y drives X [-].
    """

    tau: list[float]
    phi: list[float]
    psi: list[float]
    z: list[float]
    regime: list[int]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        tau = self.tau

        phi = self.phi

        psi = self.psi

        z = self.z

        regime = self.regime

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "tau": tau,
                "phi": phi,
                "psi": psi,
                "z": z,
                "regime": regime,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        tau = cast(list[float], d.pop("tau"))

        phi = cast(list[float], d.pop("phi"))

        psi = cast(list[float], d.pop("psi"))

        z = cast(list[float], d.pop("z"))

        regime = cast(list[int], d.pop("regime"))

        series_out = cls(
            tau=tau,
            phi=phi,
            psi=psi,
            z=z,
            regime=regime,
        )

        series_out.additional_properties = d
        return series_out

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
