"""The one registry: YAML ``type:`` name -> node manifest (kind, ports, params, how to build it).

Built-in node types are registered by ``engine.nodes.register(registry)``, the same call a plugin
makes; plugins are found through the ``bt_action.nodes`` entry-point group.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from importlib.metadata import entry_points
from typing import Any

from .errors import RegistrationError

KINDS = ("composite", "decorator", "condition", "action", "subtree")
# What a node asks the model for (``NodeManifest.answers``): a calibrated yes/no, the option probabilities of a
# KNOWNO prediction set, one option's letter, free text, or JSON.
ANSWERS = ("yes_no", "options", "letter", "text", "json")
RESERVED = ("type", "name", "description", "children", "params")
_TYPE_NAME = re.compile(r"^[a-z][a-z0-9_]*$")


@dataclass(frozen=True)
class Port:
    """A blackboard key a node reads (``in``) or writes (``out``), named by a parameter."""

    name: str
    direction: str
    description: str
    default: str | None = None

    def __post_init__(self) -> None:
        if self.direction not in ("in", "out"):
            raise RegistrationError(f"port '{self.name}': direction must be 'in' or 'out'")


@dataclass(frozen=True)
class NodeManifest:
    """Everything the loader, checker, renderer and docs need to know about a node type.

    Attributes:
        type: the YAML ``type:`` name.
        kind: composite, decorator, condition, action or subtree.
        description: one sentence for ``bt-action nodes`` and editor help.
        build: ``build(spec, children, context) -> py_trees Behaviour``.
        params: JSON Schema of each parameter (ports included), by name.
        required: parameters that must be given.
        ports: blackboard keys read or written, each named by a parameter.
        prompt_params: parameters whose value names a prompt in the tree's prompt file.
        template_params: parameters whose value is an inline Jinja2 template.
        template_vars: extra variables this node offers to its prompt or templates.
        llm: whether ticking the node calls an LLM (drawn distinctly).
        answers: what the node asks the model for, one of ``ANSWERS`` (None: nothing, or an answer of
            any shape): ``yes_no`` nodes get calibrated thresholds and ``options`` nodes a KNOWNO q-hat from
            ``bt-action calibrate``, the oracle answers each kind from labels, and the checker requires the
            node's prompts to declare the matching ``answer:`` (``prompt_answer``).
    """

    type: str
    kind: str
    description: str
    build: Callable[..., Any]
    params: dict[str, dict[str, Any]] = field(default_factory=dict)
    required: tuple[str, ...] = ()
    ports: tuple[Port, ...] = ()
    prompt_params: tuple[str, ...] = ()
    template_params: tuple[str, ...] = ()
    template_vars: tuple[str, ...] = ()
    llm: bool = False
    answers: str | None = None

    @property
    def prompt_answer(self) -> str | None:
        """The ``answer:`` the node's prompts must declare (an ``options`` node's prompt answers a letter)."""
        return "letter" if self.answers == "options" else self.answers

    @property
    def children_range(self) -> tuple[int, int | None]:
        """(minimum, maximum) number of children; maximum None means unbounded."""
        return {"composite": (1, None), "decorator": (1, 1)}.get(self.kind, (0, 0))

    def params_schema(self) -> dict[str, Any]:
        """JSON Schema of a node spec of this type (reserved keys plus parameters)."""
        properties: dict[str, Any] = {
            "type": {"const": self.type, "description": self.description},
            "name": {"$ref": "#/$defs/name"},
            "description": {"type": "string", "description": "Free text for readers and diagrams."},
        }
        properties["children"] = {"$ref": "#/$defs/children"}  # arity by kind is checked later
        properties["params"] = {"$ref": "#/$defs/params"}  # only on a subtree definition's top node (checked)
        properties.update(self.params)
        return {"title": self.type, "description": self.description, "type": "object",
                "properties": properties, "required": ["type", *self.required],
                "additionalProperties": False}


class NodeRegistry:
    """Maps node type names to manifests; refuses duplicates and malformed manifests."""

    def __init__(self) -> None:
        self._manifests: dict[str, NodeManifest] = {}

    def register(self, manifest: NodeManifest) -> NodeManifest:
        """Add a node type. Raises ``RegistrationError`` on a duplicate or a malformed manifest."""
        if not _TYPE_NAME.match(manifest.type):
            raise RegistrationError(f"node type name '{manifest.type}' must match {_TYPE_NAME.pattern}")
        if manifest.type in self._manifests:
            raise RegistrationError(f"node type '{manifest.type}' is already registered")
        if manifest.kind not in KINDS:
            raise RegistrationError(f"node type '{manifest.type}': kind must be one of {', '.join(KINDS)}")
        if not manifest.description:
            raise RegistrationError(f"node type '{manifest.type}' needs a description")
        if manifest.answers is not None and manifest.answers not in ANSWERS:
            raise RegistrationError(f"node type '{manifest.type}': answers must be one of {', '.join(ANSWERS)}")
        named = set(manifest.params)
        for param in (*manifest.required, *manifest.prompt_params, *manifest.template_params,
                      *(p.name for p in manifest.ports)):
            if param not in named:
                raise RegistrationError(f"node type '{manifest.type}': '{param}' is not in its params")
        clash = named & set(RESERVED)
        if clash:
            raise RegistrationError(f"node type '{manifest.type}': reserved key(s) {sorted(clash)} as params")
        self._manifests[manifest.type] = manifest
        return manifest

    def get(self, type_name: str) -> NodeManifest | None:
        """The manifest of ``type_name``, or None."""
        return self._manifests.get(type_name)

    def manifest(self, type_name: str) -> NodeManifest:
        """The manifest of ``type_name``, known to be registered (``KeyError`` if it is not)."""
        return self._manifests[type_name]

    def __contains__(self, type_name: str) -> bool:
        return type_name in self._manifests

    def __iter__(self) -> Iterator[NodeManifest]:
        return iter(sorted(self._manifests.values(), key=lambda m: (KINDS.index(m.kind), m.type)))

    def types(self) -> list[str]:
        """The registered type names, sorted."""
        return sorted(self._manifests)


def default_registry(plugins: bool = True) -> NodeRegistry:
    """A registry with the built-in node types and, unless disabled, every installed plugin's."""
    from . import nodes

    registry = NodeRegistry()
    nodes.register(registry)
    if plugins:
        for entry in entry_points(group="bt_action.nodes"):
            entry.load()(registry)
    return registry
