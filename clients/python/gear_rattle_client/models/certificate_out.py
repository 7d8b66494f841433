from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="CertificateOut")


@_attrs_define
class CertificateOut:
    """Size of the proof that `worst` is the global minimum (branch and bound on interval
    enclosures of the curve and its first two derivatives in log-speed).

        Attributes:
            cells (int): Speed cells examined [-].
            stationary_points (int): Interior local minima located by Newton on d(ln margin)/d(ln N) [-].
    """

    cells: int
    stationary_points: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        cells = self.cells

        stationary_points = self.stationary_points

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "cells": cells,
                "stationary_points": stationary_points,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        cells = d.pop("cells")

        stationary_points = d.pop("stationary_points")

        certificate_out = cls(
            cells=cells,
            stationary_points=stationary_points,
        )

        certificate_out.additional_properties = d
        return certificate_out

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
