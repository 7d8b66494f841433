from enum import Enum


class QuantityDistributionQuantity(str, Enum):
    BACKLASH = "backlash"
    DAMPING_X = "damping_x"
    DAMPING_Y = "damping_y"
    ECCENTRICITY = "eccentricity"
    INERTIA_X = "inertia_x"
    INERTIA_Y = "inertia_y"
    MESH_STIFFNESS = "mesh_stiffness"
    PITCH_RADIUS = "pitch_radius"

    def __str__(self) -> str:
        return str(self.value)
