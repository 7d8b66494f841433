"""A pump moved along one named design parameter: the non-dimensional models on the way.

A parameter is any model key (``delta``, ``kappa``, ``beta``, ``epsilon``, ``eta``, ``zeta``) or
any design key (``inertia_x``, ``speed_rpm``, ``backlash``, ...). Moving a design key moves every
model quantity that depends on it (solver/model.py's reduction): speed changes delta and kappa
together (T_p = 60/N: delta ~ 1/N, kappa ~ 1/N^2), an inertia changes delta, kappa and eta, a drag
changes delta and zeta, the pitch radius changes kappa, beta and epsilon. A model key moves that
quantity alone (for a design pump, after its reduction to the model).

Everything is vectorised over ``values``: one call gives the models at a whole array of values.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import DomainError
from ..model import DESIGN_FIELDS, MODEL_FIELDS, Design, Model

#: Accepted range of every parameter in its own unit (the HTTP schema's ranges: generous for any
#: real pump, narrow enough that every derived model quantity stays inside double precision).
DESIGN_RANGE = {
    "inertia_x": (1e-6, 1e4),
    "inertia_y": (1e-6, 1e4),
    "damping_x": (1e-9, 1e3),
    "damping_y": (1e-9, 1e3),
    "mesh_stiffness": (1.0, 1e12),
    "pitch_radius": (1e-3, 10.0),
    "backlash": (1e-9, 1e-2),
    "eccentricity": (0.0, 1e-2),
    "speed_rpm": (1.0, 1e6),
}
MODEL_RANGE = {
    "delta": (1e-12, 1e6),
    "kappa": (1e-12, 1e15),
    "beta": (1e-12, 1.0),
    "epsilon": (0.0, 1.0),
}
#: eta and zeta lie in the open interval (-1, 1).
OPEN_UNIT = ("eta", "zeta")

PARAMETERS = MODEL_FIELDS + DESIGN_FIELDS

UNITS = {"delta": "-", "kappa": "-", "beta": "rad", "epsilon": "rad", "eta": "-", "zeta": "-",
         "inertia_x": "kg m^2", "inertia_y": "kg m^2", "damping_x": "N m s/rad",
         "damping_y": "N m s/rad", "mesh_stiffness": "N/m", "pitch_radius": "m", "backlash": "m",
         "eccentricity": "m", "speed_rpm": "1/min"}


def parameter_range(parameter: str) -> tuple[float, float, bool]:
    """(lo, hi, open) accepted for ``parameter``; ``open`` says the ends are excluded."""
    if parameter in DESIGN_RANGE:
        return (*DESIGN_RANGE[parameter], False)
    if parameter in MODEL_RANGE:
        return (*MODEL_RANGE[parameter], False)
    if parameter in OPEN_UNIT:
        return (-1.0, 1.0, True)
    raise DomainError("parameter", parameter, f"must be one of {', '.join(PARAMETERS)}")


@dataclass(frozen=True)
class Along:
    """A pump and the parameter it moves along.

    Attributes
    ----------
    parameter : the parameter's name (a model or design key)
    design : the pump's design, or None for a pump given as a model
    model : the pump's model (the reduction of ``design`` when one is given)
    """

    parameter: str
    design: Design | None
    model: Model

    @property
    def value(self) -> float:
        """The pump's own value of the parameter, in the parameter's unit."""
        src = self.model if self.parameter in MODEL_FIELDS else self.design
        return float(getattr(src, self.parameter))

    def models(self, values) -> Model:
        """The models of the pump with the parameter set to each of ``values`` (array or scalar)."""
        v = np.asarray(values, dtype=float)
        if self.parameter in MODEL_FIELDS:
            fields = {f: getattr(self.model, f) for f in MODEL_FIELDS}
            fields[self.parameter] = v if v.ndim else float(v)
            return Model(**fields)
        d = self.design.as_dict()
        d[self.parameter] = v if v.ndim else float(v)
        return Design(**d).to_model()


def along(pump, parameter: str) -> Along:
    """``pump`` (a :class:`Model`, a :class:`Design` or a mapping of either) moved along ``parameter``.

    Raises DomainError for an unknown parameter, or a design key with a pump given as a model
    (a model has no design to move).
    """
    parameter_range(parameter)
    if isinstance(pump, dict):
        pump = Model(**pump) if set(pump) <= set(MODEL_FIELDS) else Design(**pump)
    design = pump if isinstance(pump, Design) else None
    model = pump.to_model() if design is not None else pump
    if not isinstance(model, Model):
        raise TypeError(f"expected Model, Design or dict, got {type(pump).__name__}")
    if parameter in DESIGN_FIELDS and design is None:
        raise DomainError("parameter", parameter,
                          "a design parameter needs the pump as a design, not a model")
    return Along(parameter, design, model)


def check_range(parameter: str, lo: float, hi: float) -> None:
    """A sweep range must be finite, lo < hi, and inside the parameter's accepted range."""
    plo, phi, open_ = parameter_range(parameter)
    for name, v in (("range[0]", lo), ("range[1]", hi)):
        if not np.isfinite(v):
            raise DomainError(name, v, "must be a finite number")
    if not lo < hi:
        raise DomainError("range", [lo, hi], "must be increasing: range[0] < range[1]")
    inside = (plo < lo and hi < phi) if open_ else (plo <= lo and hi <= phi)
    if not inside:
        b = "(" if open_ else "["
        e = ")" if open_ else "]"
        raise DomainError("range", [lo, hi],
                          f"{parameter} must lie in {b}{plo:g}, {phi:g}{e} [{UNITS[parameter]}]")
