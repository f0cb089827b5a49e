"""Blackboard checks and writes, wrapping py_trees' own behaviours, plus constant leaves."""

from __future__ import annotations

import operator

import py_trees
from py_trees import behaviours as b

from ..registry import NodeManifest, NodeRegistry, Port
from .base import key_param

OPERATORS = {"==": operator.eq, "!=": operator.ne, "<": operator.lt, "<=": operator.le, ">": operator.gt,
             ">=": operator.ge, "in": lambda value, options: value in options}
KEY = key_param("Blackboard key (declared under the tree's `blackboard:`).")


def _abs(context, key: str) -> str:
    return f"{context.namespace}/{key}"


def register(registry: NodeRegistry) -> None:
    """Register the blackboard nodes: check_key, key_exists, set_key, unset_key."""
    registry.register(NodeManifest(
        "check_key", "condition", "Succeed when a blackboard key compares true with a value.",
        lambda spec, children, context: b.CheckBlackboardVariableValue(
            name=spec.name, check=py_trees.common.ComparisonExpression(
                _abs(context, spec.params["key"]), spec.params.get("value"),
                OPERATORS[spec.params.get("op", "==")])),
        params={"key": KEY, "value": {"description": "Value to compare with."},
                "op": {"enum": list(OPERATORS), "default": "==", "description": "Comparison operator."}},
        required=("key", "value"), ports=(Port("key", "in", "The key compared."),)))
    registry.register(NodeManifest(
        "key_exists", "condition", "Succeed when a blackboard key is set.",
        lambda spec, children, context: b.CheckBlackboardVariableExists(
            name=spec.name, variable_name=_abs(context, spec.params["key"])),
        params={"key": KEY}, required=("key",), ports=(Port("key", "in", "The key looked up."),)))
    registry.register(NodeManifest(
        "set_key", "action", "Write a value to a blackboard key and succeed.",
        lambda spec, children, context: b.SetBlackboardVariable(
            name=spec.name, variable_name=_abs(context, spec.params["key"]),
            variable_value=spec.params.get("value"), overwrite=True),
        params={"key": KEY, "value": {"description": "Value to write."}},
        required=("key", "value"), ports=(Port("key", "out", "The key written."),)))
    registry.register(NodeManifest(
        "unset_key", "action", "Remove a blackboard key (state that must not outlive its turn) and succeed.",
        lambda spec, children, context: b.UnsetBlackboardVariable(
            name=spec.name, key=_abs(context, spec.params["key"])),
        params={"key": KEY}, required=("key",), ports=(Port("key", "out", "The key removed."),)))
    for type_name, cls, description in (("success", b.Success, "Always succeed."),
                                        ("failure", b.Failure, "Always fail."),
                                        ("running", b.Running, "Always running.")):
        registry.register(NodeManifest(
            type_name, "action", description,
            lambda spec, children, context, cls=cls: cls(name=spec.name)))
