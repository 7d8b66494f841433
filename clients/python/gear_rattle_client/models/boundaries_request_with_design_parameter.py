from enum import Enum


class BoundariesRequestWithDesignParameter(str, Enum):
    BACKLASH = "backlash"
    BETA = "beta"
    DAMPING_X = "damping_x"
    DAMPING_Y = "damping_y"
    DELTA = "delta"
    ECCENTRICITY = "eccentricity"
    EPSILON = "epsilon"
    ETA = "eta"
    INERTIA_X = "inertia_x"
    INERTIA_Y = "inertia_y"
    KAPPA = "kappa"
    MESH_STIFFNESS = "mesh_stiffness"
    PITCH_RADIUS = "pitch_radius"
    SPEED_RPM = "speed_rpm"
    ZETA = "zeta"

    def __str__(self) -> str:
        return str(self.value)
