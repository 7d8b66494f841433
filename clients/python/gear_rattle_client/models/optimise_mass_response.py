from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.optimise_mass_response_objective import OptimiseMassResponseObjective
from ..models.optimise_mass_response_reduction import OptimiseMassResponseReduction
from ..models.optimise_mass_response_status import OptimiseMassResponseStatus

if TYPE_CHECKING:
    from ..models.active_constraint_out import ActiveConstraintOut
    from ..models.design_out import DesignOut
    from ..models.model_out import ModelOut
    from ..models.optimise_mass_response_rattle_check_type_0 import OptimiseMassResponseRattleCheckType0
    from ..models.solver_info_out import SolverInfoOut
    from ..models.speed_robust_out import SpeedRobustOut


T = TypeVar("T", bound="OptimiseMassResponse")


@_attrs_define
class OptimiseMassResponse:
    """Optimal inertia changes, epsilon_crit and margins before and after, active constraints.

    Attributes:
        status (OptimiseMassResponseStatus): Same as solver.status.
        objective (OptimiseMassResponseObjective): The objective solved.
        design_optimised (DesignOut | None): The design with the optimal inertias (and drags, with scale_damping); null
            unless optimal.
        delta_inertia_x (float | None): Inertia change on shaft X, dI_X [kg m^2].
        delta_inertia_y (float | None): Inertia change on shaft Y, dI_Y [kg m^2].
        epsilon_crit_before (float | None): Exact critical eccentricity of the design [rad].
        epsilon_crit_after (float | None): Exact critical eccentricity after [rad].
        eccentricity_crit_before (float | None): epsilon_crit_before * pitch_radius [m].
        eccentricity_crit_after (float | None): epsilon_crit_after * pitch_radius [m].
        margin_before (float | None): epsilon_crit / epsilon of the design [-]; null when unbounded (eccentricity 0).
        margin_after (float | None): epsilon_crit / epsilon after [-]; null when unbounded.
        margin_unbounded (bool): True when the eccentricity is 0: the margins are infinite.
        worst_case_margin_before (float | None): min epsilon_crit / epsilon over epsilon_range, design [-]
            (max_worst_case_margin).
        worst_case_margin_after (float | None): The same after [-].
        objective_value (float | None): At the optimum: epsilon_crit [rad], the modification |dI_X| + |dI_Y| [kg m^2],
            or the worst-case margin [-].
        active_constraints (list[ActiveConstraintOut]): Constraints active at the optimum, with multipliers.
        rattle_check (None | OptimiseMassResponseRattleCheckType0): Exact check of the optimum with the rattle-orbit
            solver when rattle_m_max is given and that solver is available: one_sided (bool), two_sided_orbits,
            min_clearance = min(min_phi) + beta [rad].
        solver (SolverInfoOut): How the answer was found (IPOPT via CasADi).
        speed_robust (None | SpeedRobustOut): With speed_rpm_range, eccentricity_distribution or min_probability_silent:
            worst speeds and exact worst values.
        model (ModelOut): The non-dimensional model the analysis used (echoed in every response).
        model_optimised (ModelOut | None): The model of design_optimised.
        reduction (OptimiseMassResponseReduction): Which reduction is exact for the design: 1-dof (4), 2-dof (6) or
            general.
    """

    status: OptimiseMassResponseStatus
    objective: OptimiseMassResponseObjective
    design_optimised: DesignOut | None
    delta_inertia_x: float | None
    delta_inertia_y: float | None
    epsilon_crit_before: float | None
    epsilon_crit_after: float | None
    eccentricity_crit_before: float | None
    eccentricity_crit_after: float | None
    margin_before: float | None
    margin_after: float | None
    margin_unbounded: bool
    worst_case_margin_before: float | None
    worst_case_margin_after: float | None
    objective_value: float | None
    active_constraints: list[ActiveConstraintOut]
    rattle_check: None | OptimiseMassResponseRattleCheckType0
    solver: SolverInfoOut
    speed_robust: None | SpeedRobustOut
    model: ModelOut
    model_optimised: ModelOut | None
    reduction: OptimiseMassResponseReduction
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.design_out import DesignOut
        from ..models.model_out import ModelOut
        from ..models.optimise_mass_response_rattle_check_type_0 import OptimiseMassResponseRattleCheckType0
        from ..models.speed_robust_out import SpeedRobustOut

        status = self.status.value

        objective = self.objective.value

        design_optimised: dict[str, Any] | None
        if isinstance(self.design_optimised, DesignOut):
            design_optimised = self.design_optimised.to_dict()
        else:
            design_optimised = self.design_optimised

        delta_inertia_x: float | None
        delta_inertia_x = self.delta_inertia_x

        delta_inertia_y: float | None
        delta_inertia_y = self.delta_inertia_y

        epsilon_crit_before: float | None
        epsilon_crit_before = self.epsilon_crit_before

        epsilon_crit_after: float | None
        epsilon_crit_after = self.epsilon_crit_after

        eccentricity_crit_before: float | None
        eccentricity_crit_before = self.eccentricity_crit_before

        eccentricity_crit_after: float | None
        eccentricity_crit_after = self.eccentricity_crit_after

        margin_before: float | None
        margin_before = self.margin_before

        margin_after: float | None
        margin_after = self.margin_after

        margin_unbounded = self.margin_unbounded

        worst_case_margin_before: float | None
        worst_case_margin_before = self.worst_case_margin_before

        worst_case_margin_after: float | None
        worst_case_margin_after = self.worst_case_margin_after

        objective_value: float | None
        objective_value = self.objective_value

        active_constraints = []
        for active_constraints_item_data in self.active_constraints:
            active_constraints_item = active_constraints_item_data.to_dict()
            active_constraints.append(active_constraints_item)

        rattle_check: dict[str, Any] | None
        if isinstance(self.rattle_check, OptimiseMassResponseRattleCheckType0):
            rattle_check = self.rattle_check.to_dict()
        else:
            rattle_check = self.rattle_check

        solver = self.solver.to_dict()

        speed_robust: dict[str, Any] | None
        if isinstance(self.speed_robust, SpeedRobustOut):
            speed_robust = self.speed_robust.to_dict()
        else:
            speed_robust = self.speed_robust

        model = self.model.to_dict()

        model_optimised: dict[str, Any] | None
        if isinstance(self.model_optimised, ModelOut):
            model_optimised = self.model_optimised.to_dict()
        else:
            model_optimised = self.model_optimised

        reduction = self.reduction.value

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "status": status,
                "objective": objective,
                "design_optimised": design_optimised,
                "delta_inertia_x": delta_inertia_x,
                "delta_inertia_y": delta_inertia_y,
                "epsilon_crit_before": epsilon_crit_before,
                "epsilon_crit_after": epsilon_crit_after,
                "eccentricity_crit_before": eccentricity_crit_before,
                "eccentricity_crit_after": eccentricity_crit_after,
                "margin_before": margin_before,
                "margin_after": margin_after,
                "margin_unbounded": margin_unbounded,
                "worst_case_margin_before": worst_case_margin_before,
                "worst_case_margin_after": worst_case_margin_after,
                "objective_value": objective_value,
                "active_constraints": active_constraints,
                "rattle_check": rattle_check,
                "solver": solver,
                "speed_robust": speed_robust,
                "model": model,
                "model_optimised": model_optimised,
                "reduction": reduction,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.active_constraint_out import ActiveConstraintOut
        from ..models.design_out import DesignOut
        from ..models.model_out import ModelOut
        from ..models.optimise_mass_response_rattle_check_type_0 import OptimiseMassResponseRattleCheckType0
        from ..models.solver_info_out import SolverInfoOut
        from ..models.speed_robust_out import SpeedRobustOut

        d = dict(src_dict)
        status = OptimiseMassResponseStatus(d.pop("status"))

        objective = OptimiseMassResponseObjective(d.pop("objective"))

        def _parse_design_optimised(data: object) -> DesignOut | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                design_optimised_type_0 = DesignOut.from_dict(data)

                return design_optimised_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DesignOut | None, data)

        design_optimised = _parse_design_optimised(d.pop("design_optimised"))

        def _parse_delta_inertia_x(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        delta_inertia_x = _parse_delta_inertia_x(d.pop("delta_inertia_x"))

        def _parse_delta_inertia_y(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        delta_inertia_y = _parse_delta_inertia_y(d.pop("delta_inertia_y"))

        def _parse_epsilon_crit_before(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        epsilon_crit_before = _parse_epsilon_crit_before(d.pop("epsilon_crit_before"))

        def _parse_epsilon_crit_after(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        epsilon_crit_after = _parse_epsilon_crit_after(d.pop("epsilon_crit_after"))

        def _parse_eccentricity_crit_before(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        eccentricity_crit_before = _parse_eccentricity_crit_before(d.pop("eccentricity_crit_before"))

        def _parse_eccentricity_crit_after(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        eccentricity_crit_after = _parse_eccentricity_crit_after(d.pop("eccentricity_crit_after"))

        def _parse_margin_before(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        margin_before = _parse_margin_before(d.pop("margin_before"))

        def _parse_margin_after(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        margin_after = _parse_margin_after(d.pop("margin_after"))

        margin_unbounded = d.pop("margin_unbounded")

        def _parse_worst_case_margin_before(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        worst_case_margin_before = _parse_worst_case_margin_before(d.pop("worst_case_margin_before"))

        def _parse_worst_case_margin_after(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        worst_case_margin_after = _parse_worst_case_margin_after(d.pop("worst_case_margin_after"))

        def _parse_objective_value(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        objective_value = _parse_objective_value(d.pop("objective_value"))

        active_constraints = []
        _active_constraints = d.pop("active_constraints")
        for active_constraints_item_data in _active_constraints:
            active_constraints_item = ActiveConstraintOut.from_dict(active_constraints_item_data)

            active_constraints.append(active_constraints_item)

        def _parse_rattle_check(data: object) -> None | OptimiseMassResponseRattleCheckType0:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                rattle_check_type_0 = OptimiseMassResponseRattleCheckType0.from_dict(data)

                return rattle_check_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OptimiseMassResponseRattleCheckType0, data)

        rattle_check = _parse_rattle_check(d.pop("rattle_check"))

        solver = SolverInfoOut.from_dict(d.pop("solver"))

        def _parse_speed_robust(data: object) -> None | SpeedRobustOut:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                speed_robust_type_0 = SpeedRobustOut.from_dict(data)

                return speed_robust_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SpeedRobustOut, data)

        speed_robust = _parse_speed_robust(d.pop("speed_robust"))

        model = ModelOut.from_dict(d.pop("model"))

        def _parse_model_optimised(data: object) -> ModelOut | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                model_optimised_type_0 = ModelOut.from_dict(data)

                return model_optimised_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ModelOut | None, data)

        model_optimised = _parse_model_optimised(d.pop("model_optimised"))

        reduction = OptimiseMassResponseReduction(d.pop("reduction"))

        optimise_mass_response = cls(
            status=status,
            objective=objective,
            design_optimised=design_optimised,
            delta_inertia_x=delta_inertia_x,
            delta_inertia_y=delta_inertia_y,
            epsilon_crit_before=epsilon_crit_before,
            epsilon_crit_after=epsilon_crit_after,
            eccentricity_crit_before=eccentricity_crit_before,
            eccentricity_crit_after=eccentricity_crit_after,
            margin_before=margin_before,
            margin_after=margin_after,
            margin_unbounded=margin_unbounded,
            worst_case_margin_before=worst_case_margin_before,
            worst_case_margin_after=worst_case_margin_after,
            objective_value=objective_value,
            active_constraints=active_constraints,
            rattle_check=rattle_check,
            solver=solver,
            speed_robust=speed_robust,
            model=model,
            model_optimised=model_optimised,
            reduction=reduction,
        )

        optimise_mass_response.additional_properties = d
        return optimise_mass_response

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
