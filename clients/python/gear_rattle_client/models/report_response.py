from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.report_response_reduction import ReportResponseReduction
from ..models.report_response_verdict import ReportResponseVerdict
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.closed_forms import ClosedForms
    from ..models.margin_out import MarginOut
    from ..models.model_out import ModelOut
    from ..models.orbit_out import OrbitOut


T = TypeVar("T", bound="ReportResponse")


@_attrs_define
class ReportResponse:
    """Everything /v1/plc and /v1/rattle return, plus the verdict.

    Attributes:
        epsilon_crit (float | None): Critical eccentricity: the largest epsilon with a silent (permanent-contact) state
            [rad], exact for any inertias and drags.
        eccentricity_crit (float | None): Critical eccentricity epsilon_crit * pitch_radius [m]; null for a `model`
            request.
        margin (float | None): epsilon_crit / epsilon [-]: above 1 a silent state exists. Null when unbounded (epsilon =
            0), see `margin_unbounded`.
        margin_unbounded (bool): True when epsilon = 0 (a perfect gear): the margin is infinite [-].
        silent (bool): A silent (permanent linear contact) state exists: epsilon < epsilon_crit.
        mean_gap (float | None): Mean contact deflection Phi_mean - beta of the silent state [rad].
        amplitude (float | None): Harmonic amplitude of Phi at this epsilon [rad].
        min_gap (float | None): Smallest Phi - beta over a revolution, mean_gap - amplitude [rad]; < 0 means the teeth
            separate.
        closed_forms (ClosedForms): The paper's printed forms for epsilon_crit evaluated for this model [rad]; null
            where a form
            is not defined (e.g. a negative square root). Reported beside the exact value, never instead.
        model (ModelOut): The non-dimensional model the analysis used (echoed in every response).
        reduction (ReportResponseReduction): Which reduction is exact: 1-dof (4), 2-dof (6) or general.
        m_max (int): Largest period listed [revolutions].
        orbits (list[OrbitOut]): Every P(m,1,0) for m = 1..m_max, both phases, existing or not; then the P(1,1,1) orbits
            found.
        verdict (ReportResponseVerdict): silent: only the silent state; coexisting: silent and an admissible stable
            rattle orbit (which one the pump sits in depends on its history); rattle: no silent state.
        verdict_reason (str): One sentence explaining the verdict.
        margins (list[MarginOut] | None | Unset): For the pump as given, the nearest boundary along each parameter (the
            design keys for a `design`, the model keys for a `model`), up and down: the silent state lost or gained, or an
            admissible stable P(m,1,0) (m <= m_max) gained or lost; null when the request set `margins` false.
    """

    epsilon_crit: float | None
    eccentricity_crit: float | None
    margin: float | None
    margin_unbounded: bool
    silent: bool
    mean_gap: float | None
    amplitude: float | None
    min_gap: float | None
    closed_forms: ClosedForms
    model: ModelOut
    reduction: ReportResponseReduction
    m_max: int
    orbits: list[OrbitOut]
    verdict: ReportResponseVerdict
    verdict_reason: str
    margins: list[MarginOut] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        epsilon_crit: float | None
        epsilon_crit = self.epsilon_crit

        eccentricity_crit: float | None
        eccentricity_crit = self.eccentricity_crit

        margin: float | None
        margin = self.margin

        margin_unbounded = self.margin_unbounded

        silent = self.silent

        mean_gap: float | None
        mean_gap = self.mean_gap

        amplitude: float | None
        amplitude = self.amplitude

        min_gap: float | None
        min_gap = self.min_gap

        closed_forms = self.closed_forms.to_dict()

        model = self.model.to_dict()

        reduction = self.reduction.value

        m_max = self.m_max

        orbits = []
        for orbits_item_data in self.orbits:
            orbits_item = orbits_item_data.to_dict()
            orbits.append(orbits_item)

        verdict = self.verdict.value

        verdict_reason = self.verdict_reason

        margins: list[dict[str, Any]] | None | Unset
        if isinstance(self.margins, Unset):
            margins = UNSET
        elif isinstance(self.margins, list):
            margins = []
            for margins_type_0_item_data in self.margins:
                margins_type_0_item = margins_type_0_item_data.to_dict()
                margins.append(margins_type_0_item)

        else:
            margins = self.margins

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "epsilon_crit": epsilon_crit,
                "eccentricity_crit": eccentricity_crit,
                "margin": margin,
                "margin_unbounded": margin_unbounded,
                "silent": silent,
                "mean_gap": mean_gap,
                "amplitude": amplitude,
                "min_gap": min_gap,
                "closed_forms": closed_forms,
                "model": model,
                "reduction": reduction,
                "m_max": m_max,
                "orbits": orbits,
                "verdict": verdict,
                "verdict_reason": verdict_reason,
            }
        )
        if margins is not UNSET:
            field_dict["margins"] = margins

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.closed_forms import ClosedForms
        from ..models.margin_out import MarginOut
        from ..models.model_out import ModelOut
        from ..models.orbit_out import OrbitOut

        d = dict(src_dict)

        def _parse_epsilon_crit(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        epsilon_crit = _parse_epsilon_crit(d.pop("epsilon_crit"))

        def _parse_eccentricity_crit(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        eccentricity_crit = _parse_eccentricity_crit(d.pop("eccentricity_crit"))

        def _parse_margin(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        margin = _parse_margin(d.pop("margin"))

        margin_unbounded = d.pop("margin_unbounded")

        silent = d.pop("silent")

        def _parse_mean_gap(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        mean_gap = _parse_mean_gap(d.pop("mean_gap"))

        def _parse_amplitude(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        amplitude = _parse_amplitude(d.pop("amplitude"))

        def _parse_min_gap(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        min_gap = _parse_min_gap(d.pop("min_gap"))

        closed_forms = ClosedForms.from_dict(d.pop("closed_forms"))

        model = ModelOut.from_dict(d.pop("model"))

        reduction = ReportResponseReduction(d.pop("reduction"))

        m_max = d.pop("m_max")

        orbits = []
        _orbits = d.pop("orbits")
        for orbits_item_data in _orbits:
            orbits_item = OrbitOut.from_dict(orbits_item_data)

            orbits.append(orbits_item)

        verdict = ReportResponseVerdict(d.pop("verdict"))

        verdict_reason = d.pop("verdict_reason")

        def _parse_margins(data: object) -> list[MarginOut] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                margins_type_0 = []
                _margins_type_0 = data
                for margins_type_0_item_data in _margins_type_0:
                    margins_type_0_item = MarginOut.from_dict(margins_type_0_item_data)

                    margins_type_0.append(margins_type_0_item)

                return margins_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[MarginOut] | None | Unset, data)

        margins = _parse_margins(d.pop("margins", UNSET))

        report_response = cls(
            epsilon_crit=epsilon_crit,
            eccentricity_crit=eccentricity_crit,
            margin=margin,
            margin_unbounded=margin_unbounded,
            silent=silent,
            mean_gap=mean_gap,
            amplitude=amplitude,
            min_gap=min_gap,
            closed_forms=closed_forms,
            model=model,
            reduction=reduction,
            m_max=m_max,
            orbits=orbits,
            verdict=verdict,
            verdict_reason=verdict_reason,
            margins=margins,
        )

        report_response.additional_properties = d
        return report_response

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
