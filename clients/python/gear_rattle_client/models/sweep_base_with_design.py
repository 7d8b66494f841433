from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.design_in import DesignIn


T = TypeVar("T", bound="SweepBaseWithDesign")


@_attrs_define
class SweepBaseWithDesign:
    """SweepBase given by `design`. The design (or model) every sample starts from: exactly one of `design` or `model`.

    Attributes:
        design (DesignIn): A pump design in SI units: two shafts coupled by a 1:1 spur-gear pair with backlash.
        model (None | Unset): Not allowed together with `design`: give exactly one of `design`, `model`.
    """

    design: DesignIn
    model: None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        design = self.design.to_dict()

        model = self.model

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "design": design,
            }
        )
        if model is not UNSET:
            field_dict["model"] = model

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_in import DesignIn

        d = dict(src_dict)
        design = DesignIn.from_dict(d.pop("design"))

        model = d.pop("model", UNSET)

        sweep_base_with_design = cls(
            design=design,
            model=model,
        )

        return sweep_base_with_design
