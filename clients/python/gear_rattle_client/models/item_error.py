from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.item_error_info import ItemErrorInfo


T = TypeVar("T", bound="ItemError")


@_attrs_define
class ItemError:
    """A batch item that failed; the other items are unaffected.

    Attributes:
        error (ItemErrorInfo): What was wrong with one batch item.
        errors (list[ItemErrorInfo]): Every problem found.
    """

    error: ItemErrorInfo
    errors: list[ItemErrorInfo]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        error = self.error.to_dict()

        errors = []
        for errors_item_data in self.errors:
            errors_item = errors_item_data.to_dict()
            errors.append(errors_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "error": error,
                "errors": errors,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.item_error_info import ItemErrorInfo

        d = dict(src_dict)
        error = ItemErrorInfo.from_dict(d.pop("error"))

        errors = []
        _errors = d.pop("errors")
        for errors_item_data in _errors:
            errors_item = ItemErrorInfo.from_dict(errors_item_data)

            errors.append(errors_item)

        item_error = cls(
            error=error,
            errors=errors,
        )

        item_error.additional_properties = d
        return item_error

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
