"""The expanded view of a checked tree that both renderers walk (subtree uses expanded or collapsed), and
the labels of its nodes."""

from __future__ import annotations

import textwrap
from dataclasses import dataclass, field
from typing import Any

from ..config.spec import NodeSpec, TreeSpec, expand
from ..errors import EngineError
from ..registry import NodeManifest, NodeRegistry

STATUSES = ("SUCCESS", "FAILURE", "RUNNING", "INVALID")
EXCERPT = 44  # characters of a say node's text shown in its label
WRAP = 26  # characters per line of an excerpt


# --------------------------------------------------------------------------------------------------
# The expanded view both renderers walk


@dataclass
class View:
    """One drawable node: a spec, what it is, and (for an expanded subtree use) the instance it holds."""

    spec: NodeSpec
    manifest: NodeManifest | None
    children: list[View] = field(default_factory=list)
    expanded: bool = False  # a subtree use drawn as a cluster around its instance (children[0])
    note: str = ""  # why a subtree use could not be expanded

    @property
    def kind(self) -> str:
        """The node's kind (composite, decorator, condition, action, subtree), or "unknown"."""
        return self.manifest.kind if self.manifest else "unknown"


def _view(spec: NodeSpec, tree: TreeSpec, registry: NodeRegistry, collapse: bool, stack: tuple[str, ...]) -> View:
    manifest = registry.get(spec.type)
    view = View(spec, manifest)
    if spec.type == "subtree" and (manifest is None or manifest.kind == "subtree"):
        ref = str(spec.params.get("ref", ""))
        instance = expand(tree, spec)
        if instance is None:
            view.note = f"undefined subtree '{ref}'"
        elif ref in stack:
            view.note = "recursive: " + " -> ".join([*stack[stack.index(ref):], ref])
        elif not collapse:
            view.children = [_view(instance, tree, registry, collapse, (*stack, ref))]
            view.expanded = True
        return view
    view.children = [_view(child, tree, registry, collapse, stack) for child in spec.children]
    return view


def expanded_view(tree: TreeSpec, registry: NodeRegistry, collapse: bool) -> View:
    """The view of the whole tree, subtree uses expanded unless ``collapse``."""
    return _view(tree.root, tree, registry, collapse, ())


# --------------------------------------------------------------------------------------------------
# Labels


def category_of(view: View) -> str:
    """How a node is drawn: its composite type, an (llm) condition or action, or its kind."""
    kind, manifest = view.kind, view.manifest
    if kind == "composite":
        return view.spec.type if view.spec.type in ("selector", "sequence", "parallel") else "composite"
    if kind in ("condition", "action"):
        return f"llm {kind}" if manifest is not None and manifest.llm else kind
    return kind  # decorator, subtree, unknown


def scalar(value: Any) -> str:
    """A parameter value as a label shows it (YAML spelling of booleans and null)."""
    if isinstance(value, bool):
        return str(value).lower()
    if value is None:
        return "null"
    return str(value)


def excerpt(text: str, limit: int = EXCERPT) -> str:
    """The start of a text on one line; a Jinja2 tag is kept whole or left out, never cut in half."""
    text = " ".join(str(text).split())
    if len(text) <= limit:
        return text
    cut = text[:limit - 3]
    opened = max(cut.rfind("{{"), cut.rfind("{%"), cut.rfind("{#"))
    if opened > max(cut.rfind("}}"), cut.rfind("%}"), cut.rfind("#}")):
        cut = cut[:opened]
    return cut.rstrip() + "..."


def prompt_of(view: View) -> str | None:
    """The name of the node's prompt, or None."""
    manifest, params = view.manifest, view.spec.params
    if manifest is None:
        return None
    for param in manifest.prompt_params or ("prompt",):
        if param in params:
            return scalar(params[param])
    return None


def _detail(view: View) -> list[str]:
    """Lines under the name: what the node is and the parameter that matters most."""
    spec, manifest, kind = view.spec, view.manifest, view.kind
    params = spec.params
    if manifest is None:
        return [f"[unknown type: {spec.type}]"]
    if kind == "subtree":
        lines = [f"[subtree: {scalar(params.get('ref', '?'))}]"]
        return lines + ([f"({view.note})"] if view.note else [])
    if kind == "composite":
        lines = []
        if spec.type == "parallel":
            policy = scalar(params.get("policy", "success_on_all"))
            lines.append(policy + (", synchronised" if params.get("synchronise") else ""))
        if params.get("memory"):
            lines.append("(memory)")
        if spec.type not in ("selector", "sequence", "parallel"):
            lines.insert(0, f"[{spec.type}]")  # a plugin's composite: say which
        return lines
    if kind == "decorator":
        args = ", ".join(f"{k}={scalar(v)}" for k, v in params.items())
        return [f"[{spec.type}{': ' + args if args else ''}]"] if spec.name != spec.type or args else []
    if manifest.llm:
        prompt = prompt_of(view)
        return [f"[{spec.type}: {prompt}]" if prompt else f"[{spec.type}]"]
    if spec.type == "say":
        text = excerpt(params.get("text", ""))
        return textwrap.wrap(f"\u201c{text}\u201d", WRAP, break_long_words=True, break_on_hyphens=False) or ['""']
    if spec.type == "check_key":
        op = scalar(params.get("op", "=="))
        return [f"[{params.get('key', '?')} {op} {scalar(params.get('value'))}]"]
    key = next((params[p] for p in ("key", "plan", "task") if p in params), None)
    if key is not None:
        return [f"[{spec.type}: {scalar(key)}]"]
    return [f"[{spec.type}]"] if spec.name != spec.type else []


def label_lines(view: View) -> list[str]:
    """The node's label: its name, then its detail lines."""
    return [view.spec.name, *_detail(view)]


def status_of(status: dict[str, Any] | None, path: str) -> str | None:
    """The node's status at ``path`` in upper case, or None; EngineError when it is not a py_trees status."""
    if not status or path not in status:
        return None
    value = status[path]
    value = getattr(value, "value", value)  # a py_trees.common.Status
    name = str(value).upper()
    if name not in STATUSES:
        raise EngineError(f"status of '{path}': '{value}' is not one of {', '.join(STATUSES)}")
    return name
