"""The served OpenAPI document, shaped so that code generators with default options keep types.

The pydantic request models validate exactly as before (the 422s do not change); only the
document that describes them is rewritten, once, when it is first built:

1. **Exclusive groups as named variants.** A request that takes exactly one of several keys
   (``design`` / ``model``; ``items`` / ``columns`` / ``design_columns``; an axis's ``values`` /
   ``start``+``stop``) is described by pydantic as one object with an anonymous
   ``oneOf: [{required, not}]``. openapi-python-client turns that into ``Any`` and
   openapi-typescript into ``unknown | unknown``. Here each alternative becomes its own named
   component (``PlcRequestWithDesign``, ``PlcRequestWithModel``, ...) in which its key is
   required and every excluded key is a property whose schema admits no value
   (:data:`FORBIDDEN`: ``model?: never`` in TypeScript, ``model: None | Unset`` in Python), and
   the original name becomes ``oneOf`` the variants. A body with both keys, or neither, then
   fails ``tsc --strict``.
2. **Defaults belong to the server.** A property with a ``default`` in a schema that only
   requests use is optional on the wire, but openapi-typescript (``defaultNonNullable``, on by
   default) makes every defaulted property required. The default is moved into the
   description ("Default: ..."), so it stays documented and the property stays optional.
3. **Responses always carry every field.** In schemas that only responses use, a property with
   a default is always serialised, so it is listed as required (what FastAPI's
   ``separate_input_output_schemas`` does for models with defaults): generated response types
   have no ``Unset`` / optional members for them.

The result is what ``openapi/openapi.json`` holds; ``tests/test_clients_*.py`` generate both
clients from it with default options.
"""

from __future__ import annotations

import copy
import json
from typing import Any

#: A property schema that no value satisfies (``not: {}``), written so that both generators
#: see it as "absent": openapi-typescript makes ``null & boolean`` (= ``never``), and
#: openapi-python-client a ``None | Unset`` attribute.
FORBIDDEN_NOTE = "Not allowed together with `{given}`: give exactly one of {keys}."


def _forbidden(given: str, keys: list[str]) -> dict:
    return {
        "not": {},
        "type": "null",
        "allOf": [{"type": "boolean"}],
        "description": FORBIDDEN_NOTE.format(given=given, keys=", ".join(f"`{k}`" for k in keys)),
    }


def _camel(key: str) -> str:
    return "".join(part.capitalize() for part in key.split("_"))


def _exclusive_members(schema: dict) -> list[dict] | None:
    """The ``oneOf`` members of an exclusive-group object schema, or None if it is not one."""
    members = schema.get("oneOf")
    if not members or "properties" not in schema:
        return None
    for m in members:
        if "$ref" in m or not m.get("required") or "not" not in m:
            return None
        if set(m) - {"required", "not", "properties"}:
            return None
    return members


def _not_keys(node: Any) -> set[str]:
    """Every key named in a ``required`` list inside ``not`` (also through anyOf)."""
    out: set[str] = set()
    if isinstance(node, dict):
        out.update(node.get("required", ()))
        for sub in node.get("anyOf", ()):
            out |= _not_keys(sub)
    return out


def _split_exclusive(schemas: dict[str, dict]) -> dict[str, list[dict]]:
    """Split every exclusive-group schema in place; returns {name: [variant refs]}."""
    split: dict[str, list[dict]] = {}
    for name in list(schemas):
        schema = schemas[name]
        members = _exclusive_members(schema)
        if members is None:
            continue
        group = sorted({k for m in members for k in m["required"]} | {
            k for m in members for k in _not_keys(m["not"])})
        base = {k: v for k, v in schema.items() if k not in ("oneOf", "examples", "title")}
        refs = []
        for m in members:
            given = [k for k in m["required"] if k not in schema.get("required", ())]
            vname = name + "With" + "".join(_camel(k) for k in given)
            v = copy.deepcopy(base)
            v["title"] = vname
            v["description"] = (f"{name} given by {' and '.join(f'`{k}`' for k in given)}. "
                                + schema.get("description", ""))
            v["required"] = list(dict.fromkeys([*schema.get("required", ()), *m["required"]]))
            for key in _not_keys(m["not"]) - set(m["required"]):
                v["properties"][key] = _forbidden(given[0], group)
            for key, extra in m.get("properties", {}).items():
                v["properties"][key] = {**v["properties"][key], **extra}
            examples = [e for e in schema.get("examples", ()) if all(k in e for k in given)]
            if examples:
                v["examples"] = examples
            schemas[vname] = v
            refs.append({"$ref": f"#/components/schemas/{vname}"})
        schemas[name] = {
            "oneOf": refs,
            "title": schema.get("title", name),
            "description": schema.get("description", ""),
            **({"examples": schema["examples"]} if "examples" in schema else {}),
        }
        split[name] = refs
    return split


def _flatten_discriminated(node: Any, split: dict[str, list[dict]]) -> None:
    """A discriminated ``oneOf`` whose mapping names a split schema lists its variants instead;
    a mapping can name only one schema, so such a ``discriminator`` goes (each variant still
    carries its constant discriminating property)."""
    if isinstance(node, dict):
        one_of = node.get("oneOf")
        if isinstance(one_of, list) and "discriminator" in node:
            names = [m.get("$ref", "").rsplit("/", 1)[-1] for m in one_of]
            if any(n in split for n in names):
                node["oneOf"] = [v for n, m in zip(names, one_of) for v in split.get(n, [m])]
                del node["discriminator"]
        for v in node.values():
            _flatten_discriminated(v, split)
    elif isinstance(node, list):
        for v in node:
            _flatten_discriminated(v, split)


def _refs(node: Any) -> set[str]:
    out: set[str] = set()
    if isinstance(node, dict):
        ref = node.get("$ref")
        if isinstance(ref, str) and ref.startswith("#/components/schemas/"):
            out.add(ref.rsplit("/", 1)[1])
        for v in node.values():
            out |= _refs(v)
    elif isinstance(node, list):
        for v in node:
            out |= _refs(v)
    return out


def _closure(start: set[str], schemas: dict[str, dict]) -> set[str]:
    seen, todo = set(), list(start)
    while todo:
        name = todo.pop()
        if name in seen or name not in schemas:
            continue
        seen.add(name)
        todo.extend(_refs(schemas[name]) - seen)
    return seen


def _uses(doc: dict) -> tuple[set[str], set[str]]:
    """(schemas reachable from request bodies and parameters, from responses)."""
    req, resp = set(), set()
    for ops in doc.get("paths", {}).values():
        for op in ops.values():
            if not isinstance(op, dict):
                continue
            req |= _refs(op.get("requestBody", {})) | _refs(op.get("parameters", []))
            resp |= _refs(op.get("responses", {}))
    schemas = doc["components"]["schemas"]
    return _closure(req, schemas), _closure(resp, schemas)


def _default_text(value: Any) -> str:
    return json.dumps(value, ensure_ascii=False)


def _move_defaults(schema: dict) -> None:
    for prop in schema.get("properties", {}).values():
        if isinstance(prop, dict) and "default" in prop:
            text = f"Default: {_default_text(prop.pop('default'))}."
            desc = prop.get("description", "").rstrip()
            prop["description"] = f"{desc} {text}" if desc else text


def _require_defaulted(schema: dict) -> None:
    props = schema.get("properties", {})
    extra = [k for k, p in props.items() if isinstance(p, dict) and "default" in p]
    if extra:
        schema["required"] = list(dict.fromkeys([*schema.get("required", ()), *extra]))


def generator_friendly(doc: dict) -> dict:
    """A copy of the OpenAPI document ``doc`` rewritten as the module docstring says."""
    doc = copy.deepcopy(doc)
    schemas = doc.get("components", {}).get("schemas", {})
    _flatten_discriminated(doc.get("paths", {}), _split_exclusive(schemas))
    requests, responses = _uses(doc)
    for name in requests - responses:
        _move_defaults(schemas[name])
    for name in responses - requests:
        _require_defaulted(schemas[name])
    return doc


def install(app) -> None:
    """Serve :func:`generator_friendly` of FastAPI's own document as ``app.openapi()``."""
    build = app.openapi

    def openapi() -> dict:
        if not getattr(app.state, "friendly_openapi", None):
            app.openapi_schema = None
            app.state.friendly_openapi = generator_friendly(build())
        app.openapi_schema = app.state.friendly_openapi
        return app.openapi_schema

    app.openapi = openapi
