"""The BT.CPP side of bt-action's node types: built-ins that behave as ours, custom IDs, attribute values."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from typing import Any

from ..registry import NodeRegistry

REFERENCE = re.compile(r"\{([^{}]*)\}")
JSON_PREFIX = "json:"


@dataclass(frozen=True)
class Native:
    """A BT.CPP built-in node that behaves as one of our node types with some parameter values.

    Attributes:
        type: our node type.
        id: the BT.CPP node ID.
        when: our parameter values (defaults filled in) that this ID stands for.
        fixed: the BT.CPP attributes this ID takes for them.
        rename: (our parameter, BT.CPP port) pairs whose values are whole numbers.
        scale: BT.CPP's value is ours times this (Timeout counts milliseconds).
    """

    type: str
    id: str
    when: tuple[tuple[str, Any], ...] = ()
    fixed: tuple[tuple[str, str], ...] = ()
    rename: tuple[tuple[str, str], ...] = ()
    scale: int = 1


# A sequence or selector without memory re-ticks from its first child: BT.CPP's Reactive* nodes; BT.CPP's
# Sequence and Fallback resume at the running child, as ours do with `memory: true`.
NATIVE = (
    Native("sequence", "ReactiveSequence", (("memory", False),)),
    Native("sequence", "Sequence", (("memory", True),)),
    Native("selector", "ReactiveFallback", (("memory", False),)),
    Native("selector", "Fallback", (("memory", True),)),
    Native("parallel", "Parallel", (("policy", "success_on_all"),), (("success_count", "-1"), ("failure_count", "1"))),
    Native("parallel", "Parallel", (("policy", "success_on_one"),), (("success_count", "1"), ("failure_count", "1"))),
    Native("inverter", "Inverter"),
    Native("failure_is_success", "ForceSuccess"),
    Native("success_is_failure", "ForceFailure"),
    Native("success_is_running", "KeepRunningUntilFailure"),
    Native("retry", "RetryUntilSuccessful", rename=(("attempts", "num_attempts"),)),
    Native("repeat", "Repeat", rename=(("times", "num_cycles"),)),
    Native("timeout", "Timeout", rename=(("seconds", "msec"),), scale=1000),
    Native("oneshot", "RunOnce", (("policy", "on_completion"),), (("then_skip", "false"),)),
    Native("success", "AlwaysSuccess"),
    Native("failure", "AlwaysFailure"),
)
# BT.CPP's defaults of the fixed attributes, so that a file leaving one out reads as BT.CPP reads it
BTCPP_DEFAULTS = {"Parallel": {"success_count": "-1", "failure_count": "1"}, "RunOnce": {"then_skip": "true"}}
# Other BT.CPP built-ins: a custom node must not take their IDs
BTCPP_BUILTINS = frozenset((
    "SequenceWithMemory", "AsyncSequence", "AsyncFallback", "ParallelAll", "IfThenElse", "WhileDoElse", "TryCatch",
    "Switch2", "Switch3", "Switch4", "Switch5", "Switch6", "ManualSelector", "Delay", "Precondition",
    "SkipUnlessUpdated", "WaitValueUpdate", "LoopInt", "LoopBool", "LoopDouble", "LoopString", "Script",
    "ScriptCondition", "SetBlackboard", "UnsetBlackboard", "Sleep", "WasEntryUpdated", "SubTree", "BehaviorTree",
    *(native.id for native in NATIVE)))


def custom_ids(registry: NodeRegistry) -> dict[str, str]:
    """Our node type -> the ID of its custom BT.CPP node: CamelCase, or the type itself where that is taken."""
    taken, ids = set(BTCPP_BUILTINS), {}
    for manifest in registry:
        camel = "".join(part.capitalize() for part in manifest.type.split("_"))
        ids[manifest.type] = manifest.type if camel in taken else camel  # a type name starts lower case: free
        taken.add(ids[manifest.type])
    return ids


def text_only(schema: dict) -> bool:
    """Whether the schema takes only strings (a string, or an enum of strings)."""
    enum = schema.get("enum")
    return schema.get("type") == "string" or (enum is not None and all(isinstance(v, str) for v in enum))


def _reads_as_other(text: str) -> bool:
    """Whether an attribute holding ``text`` would be read as something else than this string."""
    if REFERENCE.fullmatch(text) or text.startswith(JSON_PREFIX):
        return True
    try:
        json.loads(text)
    except ValueError:
        return False
    return True


def encode(value: Any, schema: dict) -> str:
    """An attribute value: text parameters as they are, other values as JSON unless a plain string (a mapping
    as ``json:{...}``, which BT.CPP reads as JSON, where ``{...}`` alone would be a blackboard reference)."""
    if isinstance(value, str) and (text_only(schema) or not _reads_as_other(value)):
        return value
    return (JSON_PREFIX if isinstance(value, dict) else "") + json.dumps(value, ensure_ascii=False)


def decode(text: str, schema: dict) -> Any:
    """The value ``encode`` wrote as ``text`` for a parameter of this JSON Schema."""
    if text_only(schema):
        return text
    try:
        return json.loads(text.removeprefix(JSON_PREFIX))
    except ValueError:
        return text
