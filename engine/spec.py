"""Typed node and tree specs: the checked configuration, with paths and pointers for errors."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

from .registry import RESERVED
from .source import Document, pointer_join


def slug(text: str) -> str:
    """A path segment: lower case, words joined by underscores."""
    return re.sub(r"[^a-z0-9]+", "_", text.lower()).strip("_") or "node"


@dataclass
class NodeSpec:
    """One node of a tree as written in YAML.

    Attributes:
        type: registered type name.
        name: display name (defaults to the type).
        path: stable id, e.g. ``understand/ambiguous/is_ambiguous``; unique within a tree.
        pointer: JSON Pointer of the node in its document.
        params: every key except the reserved ones.
        children: child specs in order.
        description: free text.
    """

    type: str
    name: str
    path: str
    pointer: str
    params: dict[str, Any]
    children: list[NodeSpec] = field(default_factory=list)
    description: str = ""
    named: bool = False

    def walk(self):
        """This node and all its descendants, depth first."""
        yield self
        for child in self.children:
            yield from child.walk()


@dataclass
class BlackboardKey:
    name: str
    description: str = ""
    default: Any = None
    pointer: str = ""
    has_default: bool = False


@dataclass
class TreeSpec:
    """A tree document: root, named subtrees, declared blackboard keys and its prompt set."""

    name: str
    doc: Document
    root: NodeSpec
    subtrees: dict[str, NodeSpec]
    blackboard: dict[str, BlackboardKey]
    prompts: Any = None  # engine.prompts.PromptSet once loaded
    prompts_pointer: str = "/prompts"
    description: str = ""
    warnings: list = field(default_factory=list)  # ConfigErrors of severity "warning" found while loading

    def all_nodes(self):
        """Every node of the root and of every subtree definition."""
        yield from self.root.walk()
        for sub in self.subtrees.values():
            yield from sub.walk()


def node_spec(data: dict, pointer: str, parent_path: str, index: int | None = None) -> NodeSpec:
    """Build a NodeSpec tree from schema-valid data (paths derived from names or types)."""
    type_name = str(data.get("type", "?"))
    name = str(data.get("name") or type_name)
    segment = slug(name) if data.get("name") else (type_name if index is None else f"{type_name}{index}")
    path = f"{parent_path}/{segment}" if parent_path else segment
    params = {k: v for k, v in data.items() if k not in RESERVED}
    spec = NodeSpec(type_name, name, path, pointer, params, description=str(data.get("description", "")),
                    named=bool(data.get("name")))
    children = data.get("children") or []
    if isinstance(children, list):
        child_pointer = pointer_join(pointer, "children")
        spec.children = [node_spec(child, pointer_join(child_pointer, i), path, i)
                         for i, child in enumerate(children) if isinstance(child, dict)]
    return spec


def tree_spec(doc: Document) -> TreeSpec:
    """Turn a schema-valid tree document into a ``TreeSpec``."""
    data = doc.data
    root = node_spec(data["root"], "/root", "")
    subtrees = {name: node_spec(body, f"/subtrees/{name}", name)
                for name, body in (data.get("subtrees") or {}).items()}
    keys = {}
    for key, value in (data.get("blackboard") or {}).items():
        value = value or {}
        keys[key] = BlackboardKey(key, value.get("description", ""), value.get("default"),
                                  pointer_join("/blackboard", key), "default" in value)
    return TreeSpec(str(data["tree"]), doc, root, subtrees, keys, description=data.get("description", ""))
