"""JSON Schema validation of YAML documents, every error at once, with positions."""

from __future__ import annotations

import json
import re
from functools import cache
from typing import Any

from jsonschema import Draft202012Validator
from jsonschema.exceptions import ValidationError, best_match
from referencing import Registry, Resource

from .errors import ConfigError, did_you_mean
from .resources import schemas_dir
from .source import Document, pointer_join

SCHEMA_NAMES = ("tree", "prompts", "domain", "cases")


@cache
def load_schema(name: str) -> dict[str, Any]:
    """A shipped schema by short name (``tree``, ``prompts``, ``domain``, ``cases``)."""
    path = schemas_dir() / f"{name}.schema.json"
    return json.loads(path.read_text(encoding="utf-8"))


@cache
def _validator(name: str) -> Draft202012Validator:
    resources = [(load_schema(n)["$id"], Resource.from_contents(load_schema(n))) for n in SCHEMA_NAMES
                 if (schemas_dir() / f"{n}.schema.json").is_file()]
    registry = Registry().with_resources(resources)
    return Draft202012Validator(load_schema(name), registry=registry)


def _pointer(error: ValidationError) -> str:
    pointer = ""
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


def _convert(doc: Document, error: ValidationError) -> list[ConfigError]:
    error = _leaf(error)
    pointer = _pointer(error)
    hint = ""
    if error.validator == "additionalProperties" and isinstance(error.instance, dict):
        allowed = list(error.schema.get("properties", {}))
        extras = [k for k in error.instance if k not in allowed
                  and not any(re.search(p, k) for p in error.schema.get("patternProperties", {}))]
        return [doc.error(pointer_join(pointer, k), f"unknown property '{k}'",
                          did_you_mean(k, allowed) or "remove it", key=True) for k in extras]
    if error.validator == "required":
        missing = error.message.split("'")[1] if "'" in error.message else error.message
        return [doc.error(pointer, f"missing required property '{missing}'",
                          _describe(error.schema, missing))]
    if error.validator == "enum":
        return [doc.error(pointer, f"{error.instance!r} is not one of the allowed values",
                          did_you_mean(str(error.instance), map(str, error.validator_value)))]
    if error.validator == "const":
        return [doc.error(pointer, f"expected {error.validator_value!r}, got {error.instance!r}")]
    description = error.schema.get("description", "") if isinstance(error.schema, dict) else ""
    return [doc.error(pointer, error.message, description[:120])]


def _describe(schema: dict, prop: str) -> str:
    description = schema.get("properties", {}).get(prop, {}).get("description", "")
    return f"{prop}: {description}" if description else f"add '{prop}'"


def validate(doc: Document, schema_name: str) -> list[ConfigError]:
    """Every schema violation in ``doc``, as positioned errors (empty when valid)."""
    errors: list[ConfigError] = []
    for error in _validator(schema_name).iter_errors(doc.data):
        errors.extend(_convert(doc, error))
    return errors
