from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.mass_constraints_in_rattle_form import MassConstraintsInRattleForm
from ..types import UNSET, Unset

T = TypeVar("T", bound="MassConstraintsIn")


@_attrs_define
class MassConstraintsIn:
    """Named, optional constraints; an absent key is no constraint, except for the domain
    guards: without a removal limit a shaft keeps at least 1e-3 of its inertia, without an
    addition limit at most 100 times it, and an optimum on a guard is reported `unbounded`
    (no optimum exists: the optimiser would strip the shaft or make it ever heavier), with the
    limit to give in `solver.missing_limits`.

        Attributes:
            max_removal_fraction_x (float | Unset): Largest inertia that may be removed from shaft X, as a fraction of its
                design inertia [-], in [0, 1) (structural integrity).
            max_removal_fraction_y (float | Unset): Largest inertia that may be removed from shaft Y, as a fraction of its
                design inertia [-], in [0, 1).
            max_addition_x (float | Unset): Largest inertia that may be added to shaft X [kg m^2], >= 0.
            max_addition_y (float | Unset): Largest inertia that may be added to shaft Y [kg m^2], >= 0.
            total_change_min (float | Unset): Lower bound on dI_X + dI_Y [kg m^2]; with total_change_max = 0 too, a pure
                redistribution.
            total_change_max (float | Unset): Upper bound on dI_X + dI_Y [kg m^2].
            kappa_min_factor (float | Unset): Keep kappa >= kappa_min_factor * 2 pi^2 [-] (away from the mesh resonance
                kappa = 2 pi^2).
            kappa_max_factor (float | Unset): Keep kappa <= kappa_max_factor * 2 pi^2 [-].
            kappa_avoid_band (list[float] | Unset): Keep kappa outside (lo * 2 pi^2, hi * 2 pi^2) [-]: [lo, hi] with 0 < lo
                < hi.
            rattle_m_max (int | Unset): Every P(m,1,0) rattle orbit with m <= rattle_m_max stays one-sided (never reaches
                -beta: no torque reversal), to leading order in delta (see rattle_form) [-].
            rattle_form (MassConstraintsInRattleForm | Unset): Bound used for rattle_m_max: leading_order (default) bounds
                the whole leading-order flight, which equals (22) for odd m and corrects (22)-(23) for even m where the flight
                is deepest away from mid-flight; eq22_23 uses the paper's (22)-(23) as printed. The optimum is checked with the
                exact orbit solver in `rattle_check`. Default: "leading_order".
    """

    max_removal_fraction_x: float | Unset = UNSET
    max_removal_fraction_y: float | Unset = UNSET
    max_addition_x: float | Unset = UNSET
    max_addition_y: float | Unset = UNSET
    total_change_min: float | Unset = UNSET
    total_change_max: float | Unset = UNSET
    kappa_min_factor: float | Unset = UNSET
    kappa_max_factor: float | Unset = UNSET
    kappa_avoid_band: list[float] | Unset = UNSET
    rattle_m_max: int | Unset = UNSET
    rattle_form: MassConstraintsInRattleForm | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        max_removal_fraction_x = self.max_removal_fraction_x

        max_removal_fraction_y = self.max_removal_fraction_y

        max_addition_x = self.max_addition_x

        max_addition_y = self.max_addition_y

        total_change_min = self.total_change_min

        total_change_max = self.total_change_max

        kappa_min_factor = self.kappa_min_factor

        kappa_max_factor = self.kappa_max_factor

        kappa_avoid_band: list[float] | Unset = UNSET
        if not isinstance(self.kappa_avoid_band, Unset):
            kappa_avoid_band = self.kappa_avoid_band

        rattle_m_max = self.rattle_m_max

        rattle_form: str | Unset = UNSET
        if not isinstance(self.rattle_form, Unset):
            rattle_form = self.rattle_form.value

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if max_removal_fraction_x is not UNSET:
            field_dict["max_removal_fraction_x"] = max_removal_fraction_x
        if max_removal_fraction_y is not UNSET:
            field_dict["max_removal_fraction_y"] = max_removal_fraction_y
        if max_addition_x is not UNSET:
            field_dict["max_addition_x"] = max_addition_x
        if max_addition_y is not UNSET:
            field_dict["max_addition_y"] = max_addition_y
        if total_change_min is not UNSET:
            field_dict["total_change_min"] = total_change_min
        if total_change_max is not UNSET:
            field_dict["total_change_max"] = total_change_max
        if kappa_min_factor is not UNSET:
            field_dict["kappa_min_factor"] = kappa_min_factor
        if kappa_max_factor is not UNSET:
            field_dict["kappa_max_factor"] = kappa_max_factor
        if kappa_avoid_band is not UNSET:
            field_dict["kappa_avoid_band"] = kappa_avoid_band
        if rattle_m_max is not UNSET:
            field_dict["rattle_m_max"] = rattle_m_max
        if rattle_form is not UNSET:
            field_dict["rattle_form"] = rattle_form

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_removal_fraction_x = d.pop("max_removal_fraction_x", UNSET)

        max_removal_fraction_y = d.pop("max_removal_fraction_y", UNSET)

        max_addition_x = d.pop("max_addition_x", UNSET)

        max_addition_y = d.pop("max_addition_y", UNSET)

        total_change_min = d.pop("total_change_min", UNSET)

        total_change_max = d.pop("total_change_max", UNSET)

        kappa_min_factor = d.pop("kappa_min_factor", UNSET)

        kappa_max_factor = d.pop("kappa_max_factor", UNSET)

        kappa_avoid_band = cast(list[float], d.pop("kappa_avoid_band", UNSET))

        rattle_m_max = d.pop("rattle_m_max", UNSET)

        _rattle_form = d.pop("rattle_form", UNSET)
        rattle_form: MassConstraintsInRattleForm | Unset
        if isinstance(_rattle_form, Unset):
            rattle_form = UNSET
        else:
            rattle_form = MassConstraintsInRattleForm(_rattle_form)

        mass_constraints_in = cls(
            max_removal_fraction_x=max_removal_fraction_x,
            max_removal_fraction_y=max_removal_fraction_y,
            max_addition_x=max_addition_x,
            max_addition_y=max_addition_y,
            total_change_min=total_change_min,
            total_change_max=total_change_max,
            kappa_min_factor=kappa_min_factor,
            kappa_max_factor=kappa_max_factor,
            kappa_avoid_band=kappa_avoid_band,
            rattle_m_max=rattle_m_max,
            rattle_form=rattle_form,
        )

        return mass_constraints_in
