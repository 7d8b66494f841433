from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.quantity_distribution import QuantityDistribution


T = TypeVar("T", bound="ProductionSpread")


@_attrs_define
class ProductionSpread:
    """Several design quantities distributed independently over production: probability_silent by
    quasi-Monte Carlo (scrambled Sobol' points, several independent scramblings).

        Attributes:
            distributions (list[QuantityDistribution]): The distributed quantities, each at most once; the others keep the
                design's values.
            samples (int | Unset): Sobol' points per scrambling [-], a power of 2, 64 to 16384. Default: 1024.
            scramblings (int | Unset): Independent scramblings [-], 2 to 32 (their spread gives the standard error).
                Default: 8.
            seed (int | Unset): Seed of the scramblings [-]. Default: 0.
    """

    distributions: list[QuantityDistribution]
    samples: int | Unset = UNSET
    scramblings: int | Unset = UNSET
    seed: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        distributions = []
        for distributions_item_data in self.distributions:
            distributions_item = distributions_item_data.to_dict()
            distributions.append(distributions_item)

        samples = self.samples

        scramblings = self.scramblings

        seed = self.seed

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "distributions": distributions,
            }
        )
        if samples is not UNSET:
            field_dict["samples"] = samples
        if scramblings is not UNSET:
            field_dict["scramblings"] = scramblings
        if seed is not UNSET:
            field_dict["seed"] = seed

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.quantity_distribution import QuantityDistribution

        d = dict(src_dict)
        distributions = []
        _distributions = d.pop("distributions")
        for distributions_item_data in _distributions:
            distributions_item = QuantityDistribution.from_dict(distributions_item_data)

            distributions.append(distributions_item)

        samples = d.pop("samples", UNSET)

        scramblings = d.pop("scramblings", UNSET)

        seed = d.pop("seed", UNSET)

        production_spread = cls(
            distributions=distributions,
            samples=samples,
            scramblings=scramblings,
            seed=seed,
        )

        return production_spread
