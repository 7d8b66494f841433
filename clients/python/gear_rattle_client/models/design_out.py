from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="DesignOut")


@_attrs_define
class DesignOut:
    """A pump design in SI units (the keys of `design`).

    Attributes:
        inertia_x (float): Inertia of shaft X [kg m^2].
        inertia_y (float): Inertia of shaft Y [kg m^2].
        damping_x (float): Viscous drag on shaft X [N m s/rad].
        damping_y (float): Viscous drag on shaft Y [N m s/rad].
        mesh_stiffness (float): Gear mesh stiffness at the pitch line [N/m].
        pitch_radius (float): Pitch radius [m].
        backlash (float): Full backlash width at the pitch line [m].
        eccentricity (float): Transmission-error amplitude [m].
        speed_rpm (float): Shaft speed [1/min].
    """

    inertia_x: float
    inertia_y: float
    damping_x: float
    damping_y: float
    mesh_stiffness: float
    pitch_radius: float
    backlash: float
    eccentricity: float
    speed_rpm: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        inertia_x = self.inertia_x

        inertia_y = self.inertia_y

        damping_x = self.damping_x

        damping_y = self.damping_y

        mesh_stiffness = self.mesh_stiffness

        pitch_radius = self.pitch_radius

        backlash = self.backlash

        eccentricity = self.eccentricity

        speed_rpm = self.speed_rpm

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "inertia_x": inertia_x,
                "inertia_y": inertia_y,
                "damping_x": damping_x,
                "damping_y": damping_y,
                "mesh_stiffness": mesh_stiffness,
                "pitch_radius": pitch_radius,
                "backlash": backlash,
                "eccentricity": eccentricity,
                "speed_rpm": speed_rpm,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        inertia_x = d.pop("inertia_x")

        inertia_y = d.pop("inertia_y")

        damping_x = d.pop("damping_x")

        damping_y = d.pop("damping_y")

        mesh_stiffness = d.pop("mesh_stiffness")

        pitch_radius = d.pop("pitch_radius")

        backlash = d.pop("backlash")

        eccentricity = d.pop("eccentricity")

        speed_rpm = d.pop("speed_rpm")

        design_out = cls(
            inertia_x=inertia_x,
            inertia_y=inertia_y,
            damping_x=damping_x,
            damping_y=damping_y,
            mesh_stiffness=mesh_stiffness,
            pitch_radius=pitch_radius,
            backlash=backlash,
            eccentricity=eccentricity,
            speed_rpm=speed_rpm,
        )

        design_out.additional_properties = d
        return design_out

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
