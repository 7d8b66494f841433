from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="DesignIn")


@_attrs_define
class DesignIn:
    """A pump design in SI units: two shafts coupled by a 1:1 spur-gear pair with backlash.

    Attributes:
        inertia_x (float): Inertia of the motor-driven shaft X assembly [kg m^2], 1e-06 to 10000.
        inertia_y (float): Inertia of the gear-driven shaft Y assembly [kg m^2], 1e-06 to 10000.
        damping_x (float): Viscous drag coefficient on shaft X [N m s/rad], 1e-09 to 1000.
        damping_y (float): Viscous drag coefficient on shaft Y [N m s/rad], 1e-09 to 1000.
        mesh_stiffness (float): Gear mesh stiffness at the pitch line [N/m], 1 to 1e+12.
        pitch_radius (float): Pitch radius of the 1:1 gears [m], 0.001 to 10.
        backlash (float): Full backlash width at the pitch line [m], 1e-09 to 0.01.
        eccentricity (float): Transmission-error amplitude from eccentric gear mounting [m], 0 to 0.01.
        speed_rpm (float): Shaft speed [1/min], 1 to 1e+06.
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

        design_in = cls(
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

        return design_in
