"""JSON Schema validation of YAML documents, every error at once, with positions."""

from __future__ import annotations

import json
import re
from collections.abc import Mapping
from functools import cache
from typing import Any

from jsonschema import Draft202012Validator
from jsonschema.exceptions import ValidationError, best_match
from referencing import Registry, Resource

from ..errors import ConfigError, brief, did_you_mean, shorten
from .resources import schemas_dir
from .source import Document, pointer_join

SCHEMA_NAMES = ("tree", "prompts", "domain", "cases", "calibration")
TREE_ID = "https://bt-action.dev/schemas/tree.schema.json"
TREE_TOP: dict[str, Any] = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "$id": TREE_ID,
    "title": "bt-action tree",
    "description": "A behaviour tree in YAML: its root node, named subtrees, blackboard keys and prompts. "
                   "Generated from the node registry by `bt-action schema tree`.",
    "type": "object",
    "required": ["tree", "root"],
    "additionalProperties": False,
    "properties": {
        "tree": {"type": "string", "pattern": "^[a-z][a-z0-9_]*$", "description": "The tree's id."},
        "description": {"type": "string", "description": "What this tree is for."},
        "prompts": {"description": "Path of the prompt file (relative to this file), or the prompts inline.",
                    "oneOf": [{"type": "string"}, {"$ref": "prompts.schema.json"}]},
        "blackboard": {
            "type": "object", "description": "Blackboard keys the tree declares, with defaults.",
            "propertyNames": {"pattern": "^[a-z][a-z0-9_]*$"},
            "additionalProperties": {
                "type": ["object", "null"], "additionalProperties": False,
                "properties": {"description": {"type": "string", "description": "What the key holds."},
                               "default": {"description": "Value at the start of a session."}}}},
        "on_error": {"type": "string", "description": "What the robot says when an LLM call fails "
                     "(provider error, timeout, unusable answer, call budget); the turn then ends."},
        "root": {"$ref": "#/$defs/node", "description": "The root node."},
        "subtrees": {"type": "object", "description": "Subtrees defined once, used with {type: subtree, ref: NAME}.",
                     "propertyNames": {"pattern": "^[a-z][a-z0-9_]*$"},
                     "additionalProperties": {"$ref": "#/$defs/node"}},
    },
}


SUBTREE_PARAMS: dict[str, Any] = {
    "type": "object", "propertyNames": {"pattern": "^[a-z][a-z0-9_]*$"},
    "description": "Parameters of this subtree definition (only on its top node); its nodes use them as "
                   "`${name}` in parameter values, and each use fills them with `with: {name: value}`.",
    "additionalProperties": {
        "type": ["object", "null"], "additionalProperties": False,
        "properties": {"description": {"type": "string", "description": "What the parameter sets."},
                       "default": {"description": "Value when a use does not give one."}}}}
PLACEHOLDER = re.compile(r"\$\{([a-z][a-z0-9_]*)\}")  # a subtree parameter in a node's parameter value


@cache
def load_schema(name: str) -> dict[str, Any]:
    """A shipped schema by short name (``tree``, ``prompts``, ``domain``, ``cases``)."""
    path = schemas_dir() / f"{name}.schema.json"
    return json.loads(path.read_text(encoding="utf-8"))


def _resources(extra: dict[str, Any] | None = None) -> Registry:
    schemas = {n: load_schema(n) for n in SCHEMA_NAMES if (schemas_dir() / f"{n}.schema.json").is_file()}
    if extra:
        schemas.update(extra)
    return Registry().with_resources([(s["$id"], Resource.from_contents(s)) for s in schemas.values()])


@cache
def _validator(name: str) -> Draft202012Validator:
    return Draft202012Validator(load_schema(name), registry=_resources())


def tree_schema(registry: Any) -> dict[str, Any]:
    """The tree schema generated from a node registry (the shipped file is this, for the built-ins)."""
    manifests = list(registry)
    defs: dict[str, Any] = {
        "name": {"type": "string", "minLength": 1,
                 "description": "Display name; also makes the node's path, so it is unique among siblings."},
        "children": {"type": "array", "items": {"$ref": "#/$defs/node"},
                     "description": "Child nodes, ticked in order."},
        "params": SUBTREE_PARAMS,
        "node": {
            "title": "node", "type": "object", "required": ["type"],
            "description": "A behaviour-tree node; `type` picks what it is (see `bt-action nodes`).",
            "properties": {"type": {"type": "string", "description": "Registered node type.",
                                    "examples": [m.type for m in manifests]}},
            "allOf": [{"if": {"properties": {"type": {"const": m.type}}, "required": ["type"]},
                       "then": {"$ref": f"#/$defs/{m.type}"}} for m in manifests]},
    }
    for manifest in manifests:
        defs[manifest.type] = manifest.params_schema()
    return {**TREE_TOP, "$defs": defs}


GENERIC_NODE = {"type": "object", "required": ["type"],
                "properties": {"type": {"type": "string"}, "children": {"type": "array", "items": {"$ref": "#/$defs/node"}}}}


@cache
def _tree_shape_validator() -> Draft202012Validator:
    """The tree's top level with generic nodes; each node's own schema is applied by its type, in code."""
    schema = {**TREE_TOP, "$defs": {"node": GENERIC_NODE}}
    return Draft202012Validator(schema, registry=_resources({"tree": schema}))


_NODE_VALIDATORS: dict[int, tuple[Any, Draft202012Validator]] = {}


def _node_validator(manifest: Any) -> Draft202012Validator:
    """The validator of one node type's schema, built once per manifest."""
    cached = _NODE_VALIDATORS.get(id(manifest))
    if cached is None or cached[0] is not manifest:  # the manifest is kept, so its id is not reused
        schema = {**manifest.params_schema(), "$defs": {"name": {"type": "string", "minLength": 1},
                                                         "children": {"type": "array"}, "params": SUBTREE_PARAMS}}
        cached = _NODE_VALIDATORS[id(manifest)] = (manifest, Draft202012Validator(schema))
    return cached[1]


def validate_node(manifest: Any, data: dict[str, Any]) -> list[ValidationError]:
    """One node's data against its type's schema (the loader checks a subtree's filled parameters so)."""
    return list(_node_validator(manifest).iter_errors(data))


def validate_tree(doc: Document, registry: Any) -> list[ConfigError]:
    """The tree schema, applied with O(1) dispatch on each node's type (the same per-type schemas as the
    generated file, without evaluating one `if` per registered type at every node). Inside a subtree
    definition a whole value ``${name}`` stands for a parameter: its type is checked once it is filled."""
    errors = validate(doc, "tree", _tree_shape_validator())
    data = doc.data if isinstance(doc.data, dict) else {}
    stack = [("/root", data.get("root"))]
    subtrees = data.get("subtrees")
    if isinstance(subtrees, dict):
        stack += [(pointer_join("/subtrees", k), v) for k, v in subtrees.items()]
    while stack:
        pointer, node = stack.pop()
        if not isinstance(node, dict):
            continue
        manifest = registry.get(node.get("type")) if isinstance(node.get("type"), str) else None
        if manifest is not None:
            for error in _node_validator(manifest).iter_errors(node):
                leaf = _leaf(error).instance
                if pointer.startswith("/subtrees/") and isinstance(leaf, str) and PLACEHOLDER.fullmatch(leaf):
                    continue
                errors.extend(_convert(doc, error, pointer))
        children = node.get("children")
        if isinstance(children, list):
            stack += [(pointer_join(pointer_join(pointer, "children"), i), c) for i, c in enumerate(children)]
    return errors


def _pointer(error: ValidationError, base: str = "") -> str:
    pointer = base
    for part in error.absolute_path:
        pointer = pointer_join(pointer, part)
    return pointer


def _leaf(error: ValidationError) -> ValidationError:
    """For oneOf/anyOf failures, the sub-error that explains the most."""
    while error.context:
        deeper = best_match(error.context)
        if deeper is None:
            break
        error = deeper
    return error


def _convert(doc: Document, error: ValidationError, base: str = "") -> list[ConfigError]:
    error = _leaf(error)
    pointer = _pointer(error, base)
    schema = error.schema if isinstance(error.schema, Mapping) else {}  # a leaf's schema is an object
    if error.validator == "additionalProperties" and isinstance(error.instance, dict):
        allowed = list(schema.get("properties", {}))
        extras = [k for k in error.instance if k not in allowed
                  and not any(re.search(p, k) for p in schema.get("patternProperties", {}))]
        return [doc.error(pointer_join(pointer, k), f"unknown property '{shorten(k)}'",
                          did_you_mean(k, allowed) or "remove it", key=True) for k in extras]
    if error.validator == "required":
        missing = error.message.split("'")[1] if "'" in error.message else error.message
        return [doc.error(pointer, f"missing required property '{missing}'",
                          _describe(schema, missing))]
    shown = _shown(error.instance, pointer)
    if error.validator == "enum":
        return [doc.error(pointer, f"{shown} is not one of the allowed values",
                          did_you_mean(brief(error.instance), map(str, _listed(error.validator_value))))]
    if error.validator == "const":
        return [doc.error(pointer, f"expected {error.validator_value!r}, got {shown}")]
    description = error.schema.get("description", "") if isinstance(error.schema, dict) else ""
    return [doc.error(pointer, _message(error, shown), description[:120])]


def _shown(instance: Any, pointer: str) -> str:
    """How a message names the offending value: briefly, and never by content for a whole file (which
    may be any file a user pointed at, such as /etc/passwd)."""
    if pointer:
        return brief(instance)
    kinds = {str: "text", list: "a list", dict: "a mapping", type(None): "empty", bool: "true/false"}
    return f"the file ({kinds.get(type(instance), 'a number')})"


def _message(error: ValidationError, shown: str) -> str:
    """jsonschema's message with the value it starts with (the whole instance) replaced by ``shown``."""
    message, whole = error.message, repr(error.instance)
    return shown + message[len(whole):] if message.startswith(whole) else shorten(message, 300)


def _listed(value: Any) -> list[Any]:
    """An ``enum``'s values (jsonschema types ``validator_value`` loosely)."""
    return value if isinstance(value, list) else []


def _describe(schema: Mapping[str, Any], prop: str) -> str:
    description = schema.get("properties", {}).get(prop, {}).get("description", "")
    return f"{prop}: {description}" if description else f"add '{prop}'"


def validate(doc: Document, schema_name: str,
             validator: Draft202012Validator | None = None) -> list[ConfigError]:
    """Every schema violation in ``doc``, as positioned errors (empty when valid)."""
    errors: list[ConfigError] = []
    for error in (validator or _validator(schema_name)).iter_errors(doc.data):
        errors.extend(_convert(doc, error))
    return errors
