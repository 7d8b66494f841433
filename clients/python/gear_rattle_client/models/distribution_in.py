from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..models.distribution_in_kind import DistributionInKind
from ..types import UNSET, Unset

T = TypeVar("T", bound="DistributionIn")


@_attrs_define
class DistributionIn:
    """A distribution of one non-negative quantity: `rayleigh` (`scale`), `normal` truncated at 0
    (`mean`, `sd`) or `uniform` (`lo`, `hi`); parameters in the quantity's unit.

        Attributes:
            kind (DistributionInKind): Distribution family: rayleigh (the length of a radial offset with independent normal
                components), normal truncated at 0, or uniform.
            scale (float | Unset): Rayleigh scale s [unit of the quantity, m for eccentricity], > 0.
            mean (float | Unset): Mean of the untruncated normal [unit of the quantity].
            sd (float | Unset): Standard deviation of the untruncated normal [unit of the quantity], > 0.
            lo (float | Unset): Lower end of the uniform [unit of the quantity], >= 0.
            hi (float | Unset): Upper end of the uniform [unit of the quantity], > lo.
    """

    kind: DistributionInKind
    scale: float | Unset = UNSET
    mean: float | Unset = UNSET
    sd: float | Unset = UNSET
    lo: float | Unset = UNSET
    hi: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind.value

        scale = self.scale

        mean = self.mean

        sd = self.sd

        lo = self.lo

        hi = self.hi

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
        if sd is not UNSET:
            field_dict["sd"] = sd
        if lo is not UNSET:
            field_dict["lo"] = lo
        if hi is not UNSET:
            field_dict["hi"] = hi

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        kind = DistributionInKind(d.pop("kind"))

        scale = d.pop("scale", UNSET)

        mean = d.pop("mean", UNSET)

        sd = d.pop("sd", UNSET)

        lo = d.pop("lo", UNSET)

        hi = d.pop("hi", UNSET)

        distribution_in = cls(
            kind=kind,
            scale=scale,
            mean=mean,
            sd=sd,
            lo=lo,
            hi=hi,
        )

        return distribution_in
