from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.optimise_mass_request_objective import OptimiseMassRequestObjective
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.design_in import DesignIn
    from ..models.distribution_in import DistributionIn
    from ..models.drag_law import DragLaw
    from ..models.mass_constraints_in import MassConstraintsIn


T = TypeVar("T", bound="OptimiseMassRequest")


@_attrs_define
class OptimiseMassRequest:
    """Which inertia to take off or put on each shaft: design, objective and constraints.

    Attributes:
        design (DesignIn): A pump design in SI units: two shafts coupled by a 1:1 spur-gear pair with backlash.
        objective (OptimiseMassRequestObjective | Unset): max_epsilon_crit: maximise the exact critical eccentricity;
            min_modification: the least |dI_X| + |dI_Y| reaching epsilon_crit / epsilon >= target_margin;
            max_worst_case_margin: maximise min epsilon_crit / epsilon over epsilon_range. Default: "max_epsilon_crit".
        target_margin (float | Unset): Required margin epsilon_crit / epsilon [-], > 0 (min_modification).
        epsilon_range (list[float] | Unset): Eccentricity tolerance band [epsilon_min, epsilon_max] as angles e / r
            [rad] (max_worst_case_margin).
        constraints (MassConstraintsIn | Unset): Named, optional constraints; an absent key is no constraint, except for
            the domain
            guards: without a removal limit a shaft keeps at least 1e-3 of its inertia, without an
            addition limit at most 100 times it, and an optimum on a guard is reported `unbounded`
            (no optimum exists: the optimiser would strip the shaft or make it ever heavier), with the
            limit to give in `solver.missing_limits`.
        scale_damping (bool | Unset): Scale each shaft's drag with its inertia (c_i = c_i0 I_i / I_i0); default: drag as
            designed. Default: false.
        speed_rpm_range (list[float] | Unset): Speed range [lo, hi] [rpm], 1 <= lo < hi <= 1e6: the margins become the
            worst over every speed of the range (a semi-infinite program, solved by the exchange method and verified by the
            exact envelope); max_epsilon_crit then maximises the worst epsilon_crit, min_modification reaches target_margin
            at every speed.
        drag_law (DragLaw | Unset): How each shaft's viscous drag coefficient scales with speed: c_i(N) = c_i (N /
            N0)^p,
            N0 the design's `speed_rpm`.
        eccentricity_distribution (DistributionIn | Unset): A distribution of one non-negative quantity: `rayleigh`
            (`scale`), `normal` truncated at 0
            (`mean`, `sd`) or `uniform` (`lo`, `hi`); parameters in the quantity's unit.
        min_probability_silent (float | Unset): Chance constraint: the probability that a pump drawn from
            eccentricity_distribution is silent at every speed of the range must be at least this [-], in (0, 1).
    """

    design: DesignIn
    objective: OptimiseMassRequestObjective | Unset = UNSET
    target_margin: float | Unset = UNSET
    epsilon_range: list[float] | Unset = UNSET
    constraints: MassConstraintsIn | Unset = UNSET
    scale_damping: bool | Unset = UNSET
    speed_rpm_range: list[float] | Unset = UNSET
    drag_law: DragLaw | Unset = UNSET
    eccentricity_distribution: DistributionIn | Unset = UNSET
    min_probability_silent: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        design = self.design.to_dict()

        objective: str | Unset = UNSET
        if not isinstance(self.objective, Unset):
            objective = self.objective.value

        target_margin = self.target_margin

        epsilon_range: list[float] | Unset = UNSET
        if not isinstance(self.epsilon_range, Unset):
            epsilon_range = self.epsilon_range

        constraints: dict[str, Any] | Unset = UNSET
        if not isinstance(self.constraints, Unset):
            constraints = self.constraints.to_dict()

        scale_damping = self.scale_damping

        speed_rpm_range: list[float] | Unset = UNSET
        if not isinstance(self.speed_rpm_range, Unset):
            speed_rpm_range = self.speed_rpm_range

        drag_law: dict[str, Any] | Unset = UNSET
        if not isinstance(self.drag_law, Unset):
            drag_law = self.drag_law.to_dict()

        eccentricity_distribution: dict[str, Any] | Unset = UNSET
        if not isinstance(self.eccentricity_distribution, Unset):
            eccentricity_distribution = self.eccentricity_distribution.to_dict()

        min_probability_silent = self.min_probability_silent

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "design": design,
            }
        )
        if objective is not UNSET:
            field_dict["objective"] = objective
        if target_margin is not UNSET:
            field_dict["target_margin"] = target_margin
        if epsilon_range is not UNSET:
            field_dict["epsilon_range"] = epsilon_range
        if constraints is not UNSET:
            field_dict["constraints"] = constraints
        if scale_damping is not UNSET:
            field_dict["scale_damping"] = scale_damping
        if speed_rpm_range is not UNSET:
            field_dict["speed_rpm_range"] = speed_rpm_range
        if drag_law is not UNSET:
            field_dict["drag_law"] = drag_law
        if eccentricity_distribution is not UNSET:
            field_dict["eccentricity_distribution"] = eccentricity_distribution
        if min_probability_silent is not UNSET:
            field_dict["min_probability_silent"] = min_probability_silent

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_in import DesignIn
        from ..models.distribution_in import DistributionIn
        from ..models.drag_law import DragLaw
        from ..models.mass_constraints_in import MassConstraintsIn

        d = dict(src_dict)
        design = DesignIn.from_dict(d.pop("design"))

        _objective = d.pop("objective", UNSET)
        objective: OptimiseMassRequestObjective | Unset
        if isinstance(_objective, Unset):
            objective = UNSET
        else:
            objective = OptimiseMassRequestObjective(_objective)

        target_margin = d.pop("target_margin", UNSET)

        epsilon_range = cast(list[float], d.pop("epsilon_range", UNSET))

        _constraints = d.pop("constraints", UNSET)
        constraints: MassConstraintsIn | Unset
        if isinstance(_constraints, Unset):
            constraints = UNSET
        else:
            constraints = MassConstraintsIn.from_dict(_constraints)

        scale_damping = d.pop("scale_damping", UNSET)

        speed_rpm_range = cast(list[float], d.pop("speed_rpm_range", UNSET))

        _drag_law = d.pop("drag_law", UNSET)
        drag_law: DragLaw | Unset
        if isinstance(_drag_law, Unset):
            drag_law = UNSET
        else:
            drag_law = DragLaw.from_dict(_drag_law)

        _eccentricity_distribution = d.pop("eccentricity_distribution", UNSET)
        eccentricity_distribution: DistributionIn | Unset
        if isinstance(_eccentricity_distribution, Unset):
            eccentricity_distribution = UNSET
        else:
            eccentricity_distribution = DistributionIn.from_dict(_eccentricity_distribution)

        min_probability_silent = d.pop("min_probability_silent", UNSET)

        optimise_mass_request = cls(
            design=design,
            objective=objective,
            target_margin=target_margin,
            epsilon_range=epsilon_range,
            constraints=constraints,
            scale_damping=scale_damping,
            speed_rpm_range=speed_rpm_range,
            drag_law=drag_law,
            eccentricity_distribution=eccentricity_distribution,
            min_probability_silent=min_probability_silent,
        )

        return optimise_mass_request
