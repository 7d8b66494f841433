from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.model_in import ModelIn


T = TypeVar("T", bound="PlcRequestWithModel")


@_attrs_define
class PlcRequestWithModel:
    """PlcRequest given by `model`. Silent-operation (PLC) analysis of one pump.

    Attributes:
        model (ModelIn): The non-dimensional pump model (physics.md): time in revolutions, angles in radians.
        design (None | Unset): Not allowed together with `model`: give exactly one of `design`, `model`.
    """

    model: ModelIn
    design: None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        model = self.model.to_dict()

        design = self.design

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "model": model,
            }
        )
        if design is not UNSET:
            field_dict["design"] = design

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_in import ModelIn

        d = dict(src_dict)
        model = ModelIn.from_dict(d.pop("model"))

        design = d.pop("design", UNSET)

        plc_request_with_model = cls(
            model=model,
            design=design,
        )

        return plc_request_with_model
