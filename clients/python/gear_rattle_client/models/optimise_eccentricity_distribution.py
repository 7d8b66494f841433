from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..models.optimise_eccentricity_distribution_kind import OptimiseEccentricityDistributionKind
from ..types import UNSET, Unset

T = TypeVar("T", bound="OptimiseEccentricityDistribution")


@_attrs_define
class OptimiseEccentricityDistribution:
    """Production spread of the eccentricity e [m] (one distributed quantity).

    Attributes:
        kind (OptimiseEccentricityDistributionKind): rayleigh (scale), normal truncated at 0 (mean, std) or uniform
            (low, high) [-].
        scale (float | Unset): Rayleigh scale [m], > 0.
        mean (float | Unset): Normal mean [m] (before truncation at 0).
        std (float | Unset): Normal standard deviation [m], > 0.
        low (float | Unset): Uniform lower end [m], >= 0.
        high (float | Unset): Uniform upper end [m], > low.
    """

    kind: OptimiseEccentricityDistributionKind
    scale: float | Unset = UNSET
    mean: float | Unset = UNSET
    std: float | Unset = UNSET
    low: float | Unset = UNSET
    high: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind.value

        scale = self.scale

        mean = self.mean

        std = self.std

        low = self.low

        high = self.high

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
            }
        )
        if scale is not UNSET:
            field_dict["scale"] = scale
        if mean is not UNSET:
            field_dict["mean"] = mean
        if std is not UNSET:
            field_dict["std"] = std
        if low is not UNSET:
            field_dict["low"] = low
        if high is not UNSET:
            field_dict["high"] = high

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = OptimiseEccentricityDistributionKind(d.pop("kind"))

        scale = d.pop("scale", UNSET)

        mean = d.pop("mean", UNSET)

        std = d.pop("std", UNSET)

        low = d.pop("low", UNSET)

        high = d.pop("high", UNSET)

        optimise_eccentricity_distribution = cls(
            kind=kind,
            scale=scale,
            mean=mean,
            std=std,
            low=low,
            high=high,
        )

        return optimise_eccentricity_distribution
