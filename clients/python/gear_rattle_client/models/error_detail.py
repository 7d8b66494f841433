from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ErrorDetail")


@_attrs_define
class ErrorDetail:
    """One problem with a request.

    Attributes:
        type_ (str): Machine-readable error type (pydantic's, or domain_error, body_too_large, ...).
        loc (list[int | str]): Location of the field, from `body`.
        field (str): Dotted path of the offending field.
        value (Any): The value received (non-finite numbers as strings, large inputs elided).
        rule (str): The rule it broke.
        msg (str): Human-readable message: field = value: rule.
    """

    type_: str
    loc: list[int | str]
    field: str
    value: Any
    rule: str
    msg: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        type_ = self.type_

        loc = []
        for loc_item_data in self.loc:
            loc_item: int | str
            loc_item = loc_item_data
            loc.append(loc_item)

        field = self.field

        value = self.value

        rule = self.rule

        msg = self.msg

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "type": type_,
                "loc": loc,
                "field": field,
                "value": value,
                "rule": rule,
                "msg": msg,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        type_ = d.pop("type")

        loc = []
        _loc = d.pop("loc")
        for loc_item_data in _loc:

            def _parse_loc_item(data: object) -> int | str:
                return cast(int | str, data)

            loc_item = _parse_loc_item(loc_item_data)

            loc.append(loc_item)

        field = d.pop("field")

        value = d.pop("value")

        rule = d.pop("rule")

        msg = d.pop("msg")

        error_detail = cls(
            type_=type_,
            loc=loc,
            field=field,
            value=value,
            rule=rule,
            msg=msg,
        )

        error_detail.additional_properties = d
        return error_detail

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
