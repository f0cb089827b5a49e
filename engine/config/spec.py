"""Typed node and tree specs: the checked configuration, with paths and pointers for errors."""

from __future__ import annotations

import dataclasses
import re
from dataclasses import dataclass, field
from typing import Any

from ..registry import RESERVED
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
        declares: the parameters a subtree definition's top node declares (``params:``), by name.
        doc: the document the node is written in (an imported subtree's is another file).
        definition: for a subtree use, once loaded: the subtree it inserts, parameters filled and keys
            remapped, with the paths of its definition (``expand`` puts them under the use).
    """

    type: str
    name: str
    path: str
    pointer: str
    params: dict[str, Any]
    children: list[NodeSpec] = field(default_factory=list)
    description: str = ""
    named: bool = False
    declares: dict[str, SubtreeParam] = field(default_factory=dict)
    doc: Document | None = field(default=None, repr=False, compare=False)
    definition: NodeSpec | None = field(default=None, repr=False, compare=False)

    def error(self, at: str | tuple[str, ...] | None, message: str, hint: str = "", **kw: Any):
        """A located ``ConfigError`` at this node, or at its parameter ``at`` (a tuple: a path into it)."""
        pointer = self.pointer
        for part in (at,) if isinstance(at, str) else at or ():
            pointer = pointer_join(pointer, part)
        assert self.doc is not None, "a NodeSpec made without its document has no place to report at"
        return self.doc.error(pointer, message, hint, **kw)

    def walk(self):
        """This node and all its descendants, depth first."""
        yield self
        for child in self.children:
            yield from child.walk()


@dataclass
class SubtreeParam:
    """A parameter a subtree definition declares; a use fills it with ``with: {name: value}``."""

    name: str
    description: str = ""
    default: Any = None
    has_default: bool = False
    pointer: str = ""


@dataclass
class BlackboardKey:
    """A blackboard key a tree declares: its name, description and default."""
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
    prompts: Any = None  # engine.config.prompts.PromptSet once loaded
    prompts_pointer: str = "/prompts"
    description: str = ""
    warnings: list = field(default_factory=list)  # ConfigErrors of severity "warning" found while loading

    def all_nodes(self):
        """Every node once: the root's, each subtree definition's that takes no parameters, and those of
        every subtree use's instance (parameters filled, keys remapped; imported subtrees included)."""
        seen: set[int] = set()
        tops = [self.root, *(s for s in self.subtrees.values() if not s.declares)]
        for top in tops:  # grows: each use's instance is visited after the definitions
            if id(top) in seen:
                continue
            for node in top.walk():
                if id(node) not in seen:
                    seen.add(id(node))
                    yield node
                    if node.definition is not None:
                        tops.append(node.definition)


def rebase(spec: NodeSpec, old: str, new: str) -> NodeSpec:
    """A copy of ``spec`` whose paths start with ``new`` instead of ``old``."""
    path = new + spec.path[len(old):]
    return dataclasses.replace(spec, path=path, children=[rebase(c, old, new) for c in spec.children])


def expand(tree: TreeSpec, use: NodeSpec) -> NodeSpec | None:
    """What a subtree use inserts, with its paths under the use's path: the instance the loader resolved,
    else (a spec not loaded) the local definition it names; None when there is none."""
    definition = use.definition or tree.subtrees.get(str(use.params.get("ref", "")))
    if definition is None:
        return None
    return rebase(definition, definition.path.split("/")[0], use.path)


def node_spec(data: dict, pointer: str, parent_path: str, index: int | None = None,
              doc: Document | None = None) -> NodeSpec:
    """Build a NodeSpec tree from schema-valid data (paths derived from names or types)."""
    type_name = str(data.get("type", "?"))
    name = str(data.get("name") or type_name)
    segment = slug(name) if data.get("name") else (type_name if index is None else f"{type_name}{index}")
    path = f"{parent_path}/{segment}" if parent_path else segment
    params = {k: v for k, v in data.items() if k not in RESERVED}
    declares = {key: SubtreeParam(key, str((value or {}).get("description", "")), (value or {}).get("default"),
                                  "default" in (value or {}), pointer_join(pointer_join(pointer, "params"), key))
                for key, value in (data.get("params") or {}).items()}
    spec = NodeSpec(type_name, name, path, pointer, params, description=str(data.get("description", "")),
                    named=bool(data.get("name")), declares=declares, doc=doc)
    children = data.get("children") or []
    if isinstance(children, list):
        child_pointer = pointer_join(pointer, "children")
        spec.children = [node_spec(child, pointer_join(child_pointer, i), path, i, doc)
                         for i, child in enumerate(children) if isinstance(child, dict)]
    return spec


def tree_spec(doc: Document) -> TreeSpec:
    """Turn a schema-valid tree document into a ``TreeSpec``."""
    data = doc.data
    root = node_spec(data["root"], "/root", "", doc=doc)
    subtrees = {name: node_spec(body, f"/subtrees/{name}", name, doc=doc)
                for name, body in (data.get("subtrees") or {}).items()}
    keys = {}
    for key, value in (data.get("blackboard") or {}).items():
        value = value or {}
        keys[key] = BlackboardKey(key, value.get("description", ""), value.get("default"),
                                  pointer_join("/blackboard", key), "default" in value)
    return TreeSpec(str(data["tree"]), doc, root, subtrees, keys, description=data.get("description", ""))
