from collections.abc import Mapping
from typing import Any, TypeVar, Optional, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.optimise_mass_response_objective import OptimiseMassResponseObjective
from ..models.optimise_mass_response_reduction import OptimiseMassResponseReduction
from ..models.optimise_mass_response_status import OptimiseMassResponseStatus
from ..types import UNSET, Unset
from typing import cast
from typing import cast, Union
from typing import Union

if TYPE_CHECKING:
  from ..models.active_constraint_out import ActiveConstraintOut
  from ..models.optimise_mass_response_rattle_check_type_0 import OptimiseMassResponseRattleCheckType0
  from ..models.model_out import ModelOut
  from ..models.design_out import DesignOut
  from ..models.solver_info_out import SolverInfoOut





T = TypeVar("T", bound="OptimiseMassResponse")



@_attrs_define
class OptimiseMassResponse:
    """ Optimal inertia changes, epsilon_crit and margins before and after, active constraints.

        Attributes:
            status (OptimiseMassResponseStatus): Same as solver.status.
            objective (OptimiseMassResponseObjective): The objective solved.
            design_optimised (Union['DesignOut', None]): The design with the optimal inertias (and drags, with
                scale_damping); null unless optimal.
            delta_inertia_x (Union[None, float]): Inertia change on shaft X, dI_X [kg m^2].
            delta_inertia_y (Union[None, float]): Inertia change on shaft Y, dI_Y [kg m^2].
            epsilon_crit_before (Union[None, float]): Exact critical eccentricity of the design [rad].
            epsilon_crit_after (Union[None, float]): Exact critical eccentricity after [rad].
            eccentricity_crit_before (Union[None, float]): epsilon_crit_before * pitch_radius [m].
            eccentricity_crit_after (Union[None, float]): epsilon_crit_after * pitch_radius [m].
            margin_before (Union[None, float]): epsilon_crit / epsilon of the design [-]; null when unbounded (eccentricity
                0).
            margin_after (Union[None, float]): epsilon_crit / epsilon after [-]; null when unbounded.
            margin_unbounded (bool): True when the eccentricity is 0: the margins are infinite.
            worst_case_margin_before (Union[None, float]): min epsilon_crit / epsilon over epsilon_range, design [-]
                (max_worst_case_margin).
            worst_case_margin_after (Union[None, float]): The same after [-].
            objective_value (Union[None, float]): At the optimum: epsilon_crit [rad], the modification |dI_X| + |dI_Y| [kg
                m^2], or the worst-case margin [-].
            active_constraints (list['ActiveConstraintOut']): Constraints active at the optimum, with multipliers.
            solver (SolverInfoOut): How the answer was found (IPOPT via CasADi).
            model (ModelOut): The non-dimensional model the analysis used (echoed in every response).
            model_optimised (Union['ModelOut', None]): The model of design_optimised.
            reduction (OptimiseMassResponseReduction): Which reduction is exact for the design: 1-dof (4), 2-dof (6) or
                general.
            rattle_check (Union['OptimiseMassResponseRattleCheckType0', None, Unset]): Exact check of the optimum with the
                rattle-orbit solver when rattle_m_max is given and that solver is available: one_sided (bool), two_sided_orbits,
                min_clearance = min(min_phi) + beta [rad].
     """

    status: OptimiseMassResponseStatus
    objective: OptimiseMassResponseObjective
    design_optimised: Union['DesignOut', None]
    delta_inertia_x: Union[None, float]
    delta_inertia_y: Union[None, float]
    epsilon_crit_before: Union[None, float]
    epsilon_crit_after: Union[None, float]
    eccentricity_crit_before: Union[None, float]
    eccentricity_crit_after: Union[None, float]
    margin_before: Union[None, float]
    margin_after: Union[None, float]
    margin_unbounded: bool
    worst_case_margin_before: Union[None, float]
    worst_case_margin_after: Union[None, float]
    objective_value: Union[None, float]
    active_constraints: list['ActiveConstraintOut']
    solver: 'SolverInfoOut'
    model: 'ModelOut'
    model_optimised: Union['ModelOut', None]
    reduction: OptimiseMassResponseReduction
    rattle_check: Union['OptimiseMassResponseRattleCheckType0', None, Unset] = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.active_constraint_out import ActiveConstraintOut
        from ..models.optimise_mass_response_rattle_check_type_0 import OptimiseMassResponseRattleCheckType0
        from ..models.model_out import ModelOut
        from ..models.design_out import DesignOut
        from ..models.solver_info_out import SolverInfoOut
        status = self.status.value

        objective = self.objective.value

        design_optimised: Union[None, dict[str, Any]]
        if isinstance(self.design_optimised, DesignOut):
            design_optimised = self.design_optimised.to_dict()
        else:
            design_optimised = self.design_optimised

        delta_inertia_x: Union[None, float]
        delta_inertia_x = self.delta_inertia_x

        delta_inertia_y: Union[None, float]
        delta_inertia_y = self.delta_inertia_y

        epsilon_crit_before: Union[None, float]
        epsilon_crit_before = self.epsilon_crit_before

        epsilon_crit_after: Union[None, float]
        epsilon_crit_after = self.epsilon_crit_after

        eccentricity_crit_before: Union[None, float]
        eccentricity_crit_before = self.eccentricity_crit_before

        eccentricity_crit_after: Union[None, float]
        eccentricity_crit_after = self.eccentricity_crit_after

        margin_before: Union[None, float]
        margin_before = self.margin_before

        margin_after: Union[None, float]
        margin_after = self.margin_after

        margin_unbounded = self.margin_unbounded

        worst_case_margin_before: Union[None, float]
        worst_case_margin_before = self.worst_case_margin_before

        worst_case_margin_after: Union[None, float]
        worst_case_margin_after = self.worst_case_margin_after

        objective_value: Union[None, float]
        objective_value = self.objective_value

        active_constraints = []
        for active_constraints_item_data in self.active_constraints:
            active_constraints_item = active_constraints_item_data.to_dict()
            active_constraints.append(active_constraints_item)



        solver = self.solver.to_dict()

        model = self.model.to_dict()

        model_optimised: Union[None, dict[str, Any]]
        if isinstance(self.model_optimised, ModelOut):
            model_optimised = self.model_optimised.to_dict()
        else:
            model_optimised = self.model_optimised

        reduction = self.reduction.value

        rattle_check: Union[None, Unset, dict[str, Any]]
        if isinstance(self.rattle_check, Unset):
            rattle_check = UNSET
        elif isinstance(self.rattle_check, OptimiseMassResponseRattleCheckType0):
            rattle_check = self.rattle_check.to_dict()
        else:
            rattle_check = self.rattle_check


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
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
            "solver": solver,
            "model": model,
            "model_optimised": model_optimised,
            "reduction": reduction,
        })
        if rattle_check is not UNSET:
            field_dict["rattle_check"] = rattle_check

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.active_constraint_out import ActiveConstraintOut
        from ..models.optimise_mass_response_rattle_check_type_0 import OptimiseMassResponseRattleCheckType0
        from ..models.model_out import ModelOut
        from ..models.design_out import DesignOut
        from ..models.solver_info_out import SolverInfoOut
        d = dict(src_dict)
        status = OptimiseMassResponseStatus(d.pop("status"))




        objective = OptimiseMassResponseObjective(d.pop("objective"))




        def _parse_design_optimised(data: object) -> Union['DesignOut', None]:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                design_optimised_type_0 = DesignOut.from_dict(data)



                return design_optimised_type_0
            except: # noqa: E722
                pass
            return cast(Union['DesignOut', None], data)

        design_optimised = _parse_design_optimised(d.pop("design_optimised"))


        def _parse_delta_inertia_x(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        delta_inertia_x = _parse_delta_inertia_x(d.pop("delta_inertia_x"))


        def _parse_delta_inertia_y(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        delta_inertia_y = _parse_delta_inertia_y(d.pop("delta_inertia_y"))


        def _parse_epsilon_crit_before(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        epsilon_crit_before = _parse_epsilon_crit_before(d.pop("epsilon_crit_before"))


        def _parse_epsilon_crit_after(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        epsilon_crit_after = _parse_epsilon_crit_after(d.pop("epsilon_crit_after"))


        def _parse_eccentricity_crit_before(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        eccentricity_crit_before = _parse_eccentricity_crit_before(d.pop("eccentricity_crit_before"))


        def _parse_eccentricity_crit_after(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        eccentricity_crit_after = _parse_eccentricity_crit_after(d.pop("eccentricity_crit_after"))


        def _parse_margin_before(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        margin_before = _parse_margin_before(d.pop("margin_before"))


        def _parse_margin_after(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        margin_after = _parse_margin_after(d.pop("margin_after"))


        margin_unbounded = d.pop("margin_unbounded")

        def _parse_worst_case_margin_before(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        worst_case_margin_before = _parse_worst_case_margin_before(d.pop("worst_case_margin_before"))


        def _parse_worst_case_margin_after(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        worst_case_margin_after = _parse_worst_case_margin_after(d.pop("worst_case_margin_after"))


        def _parse_objective_value(data: object) -> Union[None, float]:
            if data is None:
                return data
            return cast(Union[None, float], data)

        objective_value = _parse_objective_value(d.pop("objective_value"))


        active_constraints = []
        _active_constraints = d.pop("active_constraints")
        for active_constraints_item_data in (_active_constraints):
            active_constraints_item = ActiveConstraintOut.from_dict(active_constraints_item_data)



            active_constraints.append(active_constraints_item)


        solver = SolverInfoOut.from_dict(d.pop("solver"))




        model = ModelOut.from_dict(d.pop("model"))




        def _parse_model_optimised(data: object) -> Union['ModelOut', None]:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                model_optimised_type_0 = ModelOut.from_dict(data)



                return model_optimised_type_0
            except: # noqa: E722
                pass
            return cast(Union['ModelOut', None], data)

        model_optimised = _parse_model_optimised(d.pop("model_optimised"))


        reduction = OptimiseMassResponseReduction(d.pop("reduction"))




        def _parse_rattle_check(data: object) -> Union['OptimiseMassResponseRattleCheckType0', None, Unset]:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                rattle_check_type_0 = OptimiseMassResponseRattleCheckType0.from_dict(data)



                return rattle_check_type_0
            except: # noqa: E722
                pass
            return cast(Union['OptimiseMassResponseRattleCheckType0', None, Unset], data)

        rattle_check = _parse_rattle_check(d.pop("rattle_check", UNSET))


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
            solver=solver,
            model=model,
            model_optimised=model_optimised,
            reduction=reduction,
            rattle_check=rattle_check,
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
