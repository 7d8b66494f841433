from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.envelope_response_probability_method_type_0 import EnvelopeResponseProbabilityMethodType0
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.certificate_out import CertificateOut
    from ..models.coexistence_out import CoexistenceOut
    from ..models.curve_out import CurveOut
    from ..models.drag_law import DragLaw
    from ..models.worst_point_out import WorstPointOut


T = TypeVar("T", bound="EnvelopeResponse")


@_attrs_define
class EnvelopeResponse:
    """The operating envelope of one design.

    Attributes:
        speed_rpm (list[float]): The speed range [lo, hi] [rpm].
        drag_law (DragLaw): How each shaft's viscous drag coefficient scales with speed: c_i(N) = c_i (N / N0)^p,
            N0 the design's `speed_rpm`.
        worst (WorstPointOut): The global minimum of the margin over the speed range (exact, not a grid point).
        silent_everywhere (bool): margin > 1 at every speed of the range.
        curve (CurveOut): The margin along speed (for plotting): equal-length arrays sorted by speed.
        rattle_speeds (list[list[float]]): Every interval [lo, hi] [rpm] where margin < 1, sorted; interior ends located
            to full double precision (far inside 1e-10 relative), range ends where the margin is < 1 there.
        probability_silent (float | None): Probability that a pump drawn from the distribution is silent at every speed
            of the range [-]; null without a distribution.
        probability_standard_error (float | None): Standard error of probability_silent [-]: 0 for the closed form; the
            spread of the scramblings for quasi-Monte Carlo.
        probability_method (EnvelopeResponseProbabilityMethodType0 | None): closed_form (one distributed quantity, the
            eccentricity) or qmc.
        probability_samples (int): Pumps sampled by quasi-Monte Carlo [-] (0 for the closed form).
        certificate (CertificateOut): Size of the proof that `worst` is the global minimum (branch and bound on interval
            enclosures of the curve and its first two derivatives in log-speed).
        coexistence (list[CoexistenceOut] | None | Unset): With `coexistence` in the request: every speed interval where
            the silent state and an admissible stable rattle orbit both exist (which state the pump is in depends on its
            history), sorted; null when not asked.
    """

    speed_rpm: list[float]
    drag_law: DragLaw
    worst: WorstPointOut
    silent_everywhere: bool
    curve: CurveOut
    rattle_speeds: list[list[float]]
    probability_silent: float | None
    probability_standard_error: float | None
    probability_method: EnvelopeResponseProbabilityMethodType0 | None
    probability_samples: int
    certificate: CertificateOut
    coexistence: list[CoexistenceOut] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        speed_rpm = self.speed_rpm

        drag_law = self.drag_law.to_dict()

        worst = self.worst.to_dict()

        silent_everywhere = self.silent_everywhere

        curve = self.curve.to_dict()

        rattle_speeds = []
        for rattle_speeds_item_data in self.rattle_speeds:
            rattle_speeds_item = rattle_speeds_item_data

            rattle_speeds.append(rattle_speeds_item)

        probability_silent: float | None
        probability_silent = self.probability_silent

        probability_standard_error: float | None
        probability_standard_error = self.probability_standard_error

        probability_method: None | str
        if isinstance(self.probability_method, EnvelopeResponseProbabilityMethodType0):
            probability_method = self.probability_method.value
        else:
            probability_method = self.probability_method

        probability_samples = self.probability_samples

        certificate = self.certificate.to_dict()

        coexistence: list[dict[str, Any]] | None | Unset
        if isinstance(self.coexistence, Unset):
            coexistence = UNSET
        elif isinstance(self.coexistence, list):
            coexistence = []
            for coexistence_type_0_item_data in self.coexistence:
                coexistence_type_0_item = coexistence_type_0_item_data.to_dict()
                coexistence.append(coexistence_type_0_item)

        else:
            coexistence = self.coexistence

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "speed_rpm": speed_rpm,
                "drag_law": drag_law,
                "worst": worst,
                "silent_everywhere": silent_everywhere,
                "curve": curve,
                "rattle_speeds": rattle_speeds,
                "probability_silent": probability_silent,
                "probability_standard_error": probability_standard_error,
                "probability_method": probability_method,
                "probability_samples": probability_samples,
                "certificate": certificate,
            }
        )
        if coexistence is not UNSET:
            field_dict["coexistence"] = coexistence

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.certificate_out import CertificateOut
        from ..models.coexistence_out import CoexistenceOut
        from ..models.curve_out import CurveOut
        from ..models.drag_law import DragLaw
        from ..models.worst_point_out import WorstPointOut

        d = dict(src_dict)
        speed_rpm = cast(list[float], d.pop("speed_rpm"))

        drag_law = DragLaw.from_dict(d.pop("drag_law"))

        worst = WorstPointOut.from_dict(d.pop("worst"))

        silent_everywhere = d.pop("silent_everywhere")

        curve = CurveOut.from_dict(d.pop("curve"))

        rattle_speeds = []
        _rattle_speeds = d.pop("rattle_speeds")
        for rattle_speeds_item_data in _rattle_speeds:
            rattle_speeds_item = cast(list[float], rattle_speeds_item_data)

            rattle_speeds.append(rattle_speeds_item)

        def _parse_probability_silent(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        probability_silent = _parse_probability_silent(d.pop("probability_silent"))

        def _parse_probability_standard_error(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        probability_standard_error = _parse_probability_standard_error(d.pop("probability_standard_error"))

        def _parse_probability_method(data: object) -> EnvelopeResponseProbabilityMethodType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                probability_method_type_0 = EnvelopeResponseProbabilityMethodType0(data)

                return probability_method_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EnvelopeResponseProbabilityMethodType0 | None, data)

        probability_method = _parse_probability_method(d.pop("probability_method"))

        probability_samples = d.pop("probability_samples")

        certificate = CertificateOut.from_dict(d.pop("certificate"))

        def _parse_coexistence(data: object) -> list[CoexistenceOut] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                coexistence_type_0 = []
                _coexistence_type_0 = data
                for coexistence_type_0_item_data in _coexistence_type_0:
                    coexistence_type_0_item = CoexistenceOut.from_dict(coexistence_type_0_item_data)

                    coexistence_type_0.append(coexistence_type_0_item)

                return coexistence_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[CoexistenceOut] | None | Unset, data)

        coexistence = _parse_coexistence(d.pop("coexistence", UNSET))

        envelope_response = cls(
            speed_rpm=speed_rpm,
            drag_law=drag_law,
            worst=worst,
            silent_everywhere=silent_everywhere,
            curve=curve,
            rattle_speeds=rattle_speeds,
            probability_silent=probability_silent,
            probability_standard_error=probability_standard_error,
            probability_method=probability_method,
            probability_samples=probability_samples,
            certificate=certificate,
            coexistence=coexistence,
        )

        envelope_response.additional_properties = d
        return envelope_response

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
