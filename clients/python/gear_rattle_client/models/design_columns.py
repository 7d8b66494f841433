from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="DesignColumns")


@_attrs_define
class DesignColumns:
    """Designs as columns: one equal-length array per key of DesignIn (same units and rules).

    Attributes:
        inertia_x (list[float]): Shaft X inertias [kg m^2], 1e-06 to 10000.
        inertia_y (list[float]): Shaft Y inertias [kg m^2], 1e-06 to 10000.
        damping_x (list[float]): Shaft X drags [N m s/rad], 1e-09 to 1000.
        damping_y (list[float]): Shaft Y drags [N m s/rad], 1e-09 to 1000.
        mesh_stiffness (list[float]): Mesh stiffnesses [N/m], 1 to 1e+12.
        pitch_radius (list[float]): Pitch radii [m], 0.001 to 10.
        backlash (list[float]): Full backlash widths [m], 1e-09 to 0.01.
        eccentricity (list[float]): Eccentricities [m], 0 to 0.01.
        speed_rpm (list[float]): Shaft speeds [1/min], 1 to 1e+06.
    """

    inertia_x: list[float]
    inertia_y: list[float]
    damping_x: list[float]
    damping_y: list[float]
    mesh_stiffness: list[float]
    pitch_radius: list[float]
    backlash: list[float]
    eccentricity: list[float]
    speed_rpm: list[float]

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
        inertia_x = cast(list[float], d.pop("inertia_x"))

        inertia_y = cast(list[float], d.pop("inertia_y"))

        damping_x = cast(list[float], d.pop("damping_x"))

        damping_y = cast(list[float], d.pop("damping_y"))

        mesh_stiffness = cast(list[float], d.pop("mesh_stiffness"))

        pitch_radius = cast(list[float], d.pop("pitch_radius"))

        backlash = cast(list[float], d.pop("backlash"))

        eccentricity = cast(list[float], d.pop("eccentricity"))

        speed_rpm = cast(list[float], d.pop("speed_rpm"))

        design_columns = cls(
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

        return design_columns
