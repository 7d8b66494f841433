"""Design -> non-dimensional model, which reduction is exact, and validation.

Conventions follow ``physics.md`` and the paper's section 1.2. With Ibar = (I_X + I_Y)/2,
cbar = (c_X + c_Y)/2 and T_p = 60/N:

=========  ===================================  =========================================
symbol     meaning                              from the design
=========  ===================================  =========================================
delta      rescaled mean damping                cbar T_p / Ibar
kappa      rescaled mesh stiffness              k r^2 T_p^2 / Ibar
beta       half backlash as an angle            b / (2 r)
epsilon    eccentricity as an angle             e / r
eta        inertia asymmetry, (5)               (I_X - I_Y) / (I_X + I_Y)
zeta       damping asymmetry (derived here)     (c_X - c_Y) / (c_X + c_Y)
=========  ===================================  =========================================

``zeta`` is our addition, the mirror of the paper's eta for the drag coefficients:
c_X = cbar (1 + zeta), c_Y = cbar (1 - zeta). With it the non-dimensional shaft equations are
exactly (derived from (2), (3) by t = T_p tau and division by Ibar)::

    (1 + eta) theta_X'' + delta (1 + zeta) theta_X' + kappa B(Phi) = 4 pi delta
    (1 - eta) theta_Y'' + delta (1 - zeta) theta_Y' - kappa B(Phi) = 0

where 4 pi delta is the mean motor torque T = (c_X + c_Y) 2 pi / T_p, and
Phi = theta_X - theta_Y + epsilon cos(2 pi tau). For zeta = 0 this is the paper's 2-dof
model (6) (c = c_X = c_Y, so delta = c T_p / Ibar as in physics.md). For zeta = eta
(c_X/I_X = c_Y/I_Y) the Phi equation decouples into the 1-dof form (4):
``Phi'' + delta Phi' + 2 kappa/(1 - eta^2) B(Phi) = 4 pi delta/(1 + eta) + e'' + delta e'``;
for eta = 0 this is (4) exactly as printed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from .errors import DomainError

#: Relative tolerance under which two ratios count as equal for the choice of reduction.
REDUCTION_RTOL = 1e-12

DESIGN_FIELDS = (
    "inertia_x", "inertia_y", "damping_x", "damping_y", "mesh_stiffness",
    "pitch_radius", "backlash", "eccentricity", "speed_rpm",
)
MODEL_FIELDS = ("delta", "kappa", "beta", "epsilon", "eta", "zeta")
_MODEL_RULES = {"delta": {"positive": True}, "kappa": {"positive": True},
                "beta": {"positive": True}, "epsilon": {"nonnegative": True},
                "eta": {"open_unit": True}, "zeta": {"open_unit": True}}


def _first_bad(values: np.ndarray, bad: np.ndarray) -> float:
    return float(np.asarray(values)[bad].flat[0]) if np.ndim(values) else float(values)


def _check(name: str, value: Any, *, positive: bool = False, nonnegative: bool = False,
           open_unit: bool = False):
    """Validate one quantity (scalar or array); return a float or a float array."""
    if isinstance(value, (float, int)) and not isinstance(value, bool):
        # plain numbers (one design per HTTP request): the same rules without numpy's overhead
        v = float(value)
        if not math.isfinite(v):
            raise DomainError(name, v, "must be a finite number")
        if positive and not v > 0:
            raise DomainError(name, v, "must be > 0")
        if nonnegative and not v >= 0:
            raise DomainError(name, v, "must be >= 0")
        if open_unit and not abs(v) < 1:
            raise DomainError(name, v, "must lie in the open interval (-1, 1)")
        return v
    arr = np.asarray(value, dtype=float)
    bad = ~np.isfinite(arr)
    if np.any(bad):
        raise DomainError(name, _first_bad(arr, bad), "must be a finite number")
    if positive and np.any(bad := ~(arr > 0)):
        raise DomainError(name, _first_bad(arr, bad), "must be > 0")
    if nonnegative and np.any(bad := ~(arr >= 0)):
        raise DomainError(name, _first_bad(arr, bad), "must be >= 0")
    if open_unit and np.any(bad := ~(np.abs(arr) < 1)):
        raise DomainError(name, _first_bad(arr, bad), "must lie in the open interval (-1, 1)")
    return arr


_REDUCTIONS = np.array(["1dof", "2dof", "general"])


@dataclass(frozen=True)
class Model:
    """Non-dimensional pump model (scalars or broadcastable numpy arrays).

    Attributes
    ----------
    delta : rescaled mean damping cbar T_p / Ibar [-], > 0
    kappa : rescaled mesh stiffness k r^2 T_p^2 / Ibar [-], > 0
    beta : half backlash b / (2 r) [rad], > 0
    epsilon : eccentricity e / r [rad], >= 0
    eta : inertia asymmetry (I_X - I_Y)/(I_X + I_Y), (5) [-], in (-1, 1)
    zeta : damping asymmetry (c_X - c_Y)/(c_X + c_Y) [-], in (-1, 1)
    """

    delta: Any
    kappa: Any
    beta: Any
    epsilon: Any
    eta: Any = 0.0
    zeta: Any = 0.0

    def __post_init__(self) -> None:
        for name in MODEL_FIELDS:
            arr = _check(name, getattr(self, name), **_MODEL_RULES[name])
            object.__setattr__(self, name, arr if type(arr) is float or arr.ndim else float(arr))

    @property
    def delta_x(self):
        """Rescaled drag of shaft X, c_X T_p / Ibar = delta (1 + zeta)."""
        return self.delta * (1 + np.asarray(self.zeta))

    @property
    def delta_y(self):
        """Rescaled drag of shaft Y, c_Y T_p / Ibar = delta (1 - zeta)."""
        return self.delta * (1 - np.asarray(self.zeta))

    @property
    def reduction(self):
        """Which reduction of the two-shaft system is exact: ``"1dof"``, ``"2dof"`` or ``"general"``.

        1-dof (4) when c_X/I_X = c_Y/I_Y, i.e. zeta = eta; 2-dof (6) when c_X = c_Y, i.e. zeta = 0.
        """
        eta, zeta = np.asarray(self.eta), np.asarray(self.zeta)
        one = np.abs(zeta - eta) <= REDUCTION_RTOL * np.maximum(1.0, np.abs(eta))
        two = np.abs(zeta) <= REDUCTION_RTOL
        # the labels by integer code: np.where over strings takes 2-4x as long for 10^5 rows
        out = _REDUCTIONS[np.where(one, 0, np.where(two, 1, 2))]
        return str(out) if out.ndim == 0 else out

    def as_dict(self) -> dict:
        return {f: getattr(self, f) for f in MODEL_FIELDS}

    def broadcast(self) -> "Model":
        """The same model with every field broadcast to one common array shape."""
        arrs = np.broadcast_arrays(*(np.asarray(getattr(self, f), dtype=float) for f in MODEL_FIELDS))
        return Model(*arrs)


@dataclass(frozen=True)
class Design:
    """A pump design in SI units (scalars or broadcastable arrays).

    Attributes
    ----------
    inertia_x, inertia_y : shaft assembly inertias [kg m^2], > 0 (X is motor driven)
    damping_x, damping_y : viscous drag coefficients [N m s/rad], > 0
    mesh_stiffness : gear mesh stiffness at the pitch line [N/m], > 0
    pitch_radius : pitch radius of the 1:1 gears [m], > 0
    backlash : full backlash width at the pitch line [m], > 0
    eccentricity : transmission-error amplitude [m], >= 0
    speed_rpm : shaft speed [1/min], > 0
    """

    inertia_x: Any
    inertia_y: Any
    damping_x: Any
    damping_y: Any
    mesh_stiffness: Any
    pitch_radius: Any
    backlash: Any
    eccentricity: Any
    speed_rpm: Any

    def __post_init__(self) -> None:
        for name in DESIGN_FIELDS:
            arr = _check(name, getattr(self, name), nonnegative=(name == "eccentricity"),
                         positive=(name != "eccentricity"))
            object.__setattr__(self, name, arr if type(arr) is float or arr.ndim else float(arr))

    @property
    def period(self):
        """Revolution period T_p = 60 / N [s]."""
        return 60.0 / np.asarray(self.speed_rpm)

    def to_model(self) -> Model:
        """The non-dimensional model of this design (module docstring, (5))."""
        vals = [getattr(self, f) for f in DESIGN_FIELDS]
        if not all(type(v) is float for v in vals):   # plain floats: the same IEEE arithmetic
            vals = [np.asarray(v) for v in vals]
        ix, iy, cx, cy, k, r, b, e, n = vals
        tp = 60.0 / n                                                     # period T_p [s]
        ibar = 0.5 * (ix + iy)
        delta = 0.5 * (cx + cy) * tp / ibar
        # r * r, not r**2: Python's float pow differs from x * x (numpy's square) in ~1e-3 of
        # cases by an ulp, and one design must give the same bits as the same row of a batch
        kappa = k * (r * r) * (tp * tp) / ibar
        beta = b / (2.0 * r)
        epsilon = e / r
        eta = (ix - iy) / (ix + iy)                                       # (5)
        zeta = (cx - cy) / (cx + cy)                                      # derived: mirror of (5)
        return Model(delta, kappa, beta, epsilon, eta, zeta)

    def as_dict(self) -> dict:
        return {f: getattr(self, f) for f in DESIGN_FIELDS}

    def replace(self, **changes) -> "Design":
        d = self.as_dict()
        d.update(changes)
        return Design(**d)


def as_model(obj) -> Model:
    """Accept a :class:`Model`, a :class:`Design`, or a mapping with either set of keys."""
    if isinstance(obj, Model):
        return obj
    if isinstance(obj, Design):
        return obj.to_model()
    if isinstance(obj, dict):
        if set(obj) <= set(MODEL_FIELDS):
            return Model(**obj)
        return Design(**obj).to_model()
    raise TypeError(f"expected Model, Design or dict, got {type(obj).__name__}")
