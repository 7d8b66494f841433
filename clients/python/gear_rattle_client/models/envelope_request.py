from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.coexistence_in import CoexistenceIn
    from ..models.design_in import DesignIn
    from ..models.distribution_in import DistributionIn
    from ..models.drag_law import DragLaw
    from ..models.production_spread import ProductionSpread


T = TypeVar("T", bound="EnvelopeRequest")


@_attrs_define
class EnvelopeRequest:
    """The silent state of one design over a speed range with a drag law, and over production.

    Attributes:
        design (DesignIn): A pump design in SI units: two shafts coupled by a 1:1 spur-gear pair with backlash.
        speed_rpm (list[float]): Speed range [lo, hi] [rpm], 1 <= lo < hi <= 1e6.
        drag_law (DragLaw | Unset): How each shaft's viscous drag coefficient scales with speed: c_i(N) = c_i (N /
            N0)^p,
            N0 the design's `speed_rpm`.
        eccentricity_distribution (DistributionIn | Unset): A distribution of one non-negative quantity: `rayleigh`
            (`scale`), `normal` truncated at 0
            (`mean`, `sd`) or `uniform` (`lo`, `hi`); parameters in the quantity's unit.
        production (ProductionSpread | Unset): Several design quantities distributed independently over production:
            probability_silent by
            quasi-Monte Carlo (scrambled Sobol' points, several independent scramblings).
        coexistence (CoexistenceIn | Unset): Ask for the speed intervals where an admissible stable rattle orbit
            coexists with the
            silent state (the rattle side of the envelope).
        points (int | Unset): Equally spaced curve speeds [-], 0 to 10000 (0: no curve); the worst point and the rattle
            ends are added. Default: 201.
    """

    design: DesignIn
    speed_rpm: list[float]
    drag_law: DragLaw | Unset = UNSET
    eccentricity_distribution: DistributionIn | Unset = UNSET
    production: ProductionSpread | Unset = UNSET
    coexistence: CoexistenceIn | Unset = UNSET
    points: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        design = self.design.to_dict()

        speed_rpm = self.speed_rpm

        drag_law: dict[str, Any] | Unset = UNSET
        if not isinstance(self.drag_law, Unset):
            drag_law = self.drag_law.to_dict()

        eccentricity_distribution: dict[str, Any] | Unset = UNSET
        if not isinstance(self.eccentricity_distribution, Unset):
            eccentricity_distribution = self.eccentricity_distribution.to_dict()

        production: dict[str, Any] | Unset = UNSET
        if not isinstance(self.production, Unset):
            production = self.production.to_dict()

        coexistence: dict[str, Any] | Unset = UNSET
        if not isinstance(self.coexistence, Unset):
            coexistence = self.coexistence.to_dict()

        points = self.points

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "design": design,
                "speed_rpm": speed_rpm,
            }
        )
        if drag_law is not UNSET:
            field_dict["drag_law"] = drag_law
        if eccentricity_distribution is not UNSET:
            field_dict["eccentricity_distribution"] = eccentricity_distribution
        if production is not UNSET:
            field_dict["production"] = production
        if coexistence is not UNSET:
            field_dict["coexistence"] = coexistence
        if points is not UNSET:
            field_dict["points"] = points

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.coexistence_in import CoexistenceIn
        from ..models.design_in import DesignIn
        from ..models.distribution_in import DistributionIn
        from ..models.drag_law import DragLaw
        from ..models.production_spread import ProductionSpread

        d = dict(src_dict)
        design = DesignIn.from_dict(d.pop("design"))

        speed_rpm = cast(list[float], d.pop("speed_rpm"))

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

        _production = d.pop("production", UNSET)
        production: ProductionSpread | Unset
        if isinstance(_production, Unset):
            production = UNSET
        else:
            production = ProductionSpread.from_dict(_production)

        _coexistence = d.pop("coexistence", UNSET)
        coexistence: CoexistenceIn | Unset
        if isinstance(_coexistence, Unset):
            coexistence = UNSET
        else:
            coexistence = CoexistenceIn.from_dict(_coexistence)

        points = d.pop("points", UNSET)

        envelope_request = cls(
            design=design,
            speed_rpm=speed_rpm,
            drag_law=drag_law,
            eccentricity_distribution=eccentricity_distribution,
            production=production,
            coexistence=coexistence,
            points=points,
        )

        return envelope_request
