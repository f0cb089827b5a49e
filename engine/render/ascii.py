"""The terminal (ASCII) view of a checked tree."""

from __future__ import annotations

from typing import Any

from ..config.spec import TreeSpec
from ..registry import NodeRegistry
from .view import View, excerpt, expanded_view, prompt_of, scalar, status_of

ASCII_SYMBOLS = {"sequence": "[-]", "sequence_memory": "{-}", "selector": "[o]", "selector_memory": "{o}",
                 "parallel": "/_/", "composite": "[?]", "decorator": "-^-", "leaf": "-->", "subtree": "-S-"}



# --------------------------------------------------------------------------------------------------
# ASCII


def _ascii_symbol(view: View) -> str:
    kind, spec = view.kind, view.spec
    if kind == "composite":
        if spec.type in ("sequence", "selector"):
            return ASCII_SYMBOLS[spec.type + ("_memory" if spec.params.get("memory") else "")]
        return ASCII_SYMBOLS.get(spec.type, ASCII_SYMBOLS["composite"])
    if kind == "decorator":
        return ASCII_SYMBOLS["decorator"]
    if kind == "subtree":
        return ASCII_SYMBOLS["subtree"]
    return ASCII_SYMBOLS["leaf"]


def _ascii_marks(view: View) -> str:
    spec, manifest, kind = view.spec, view.manifest, view.kind
    params = spec.params
    if manifest is None:
        return f" (unknown type: {spec.type})"
    if kind == "subtree":
        return f" (subtree: {scalar(params.get('ref', '?'))}{'; ' + view.note if view.note else ''})"
    if manifest.llm:
        prompt = prompt_of(view)
        return f" (llm: {prompt})" if prompt else " (llm)"
    if kind == "decorator":
        args = ", ".join(f"{k}={scalar(v)}" for k, v in params.items())
        return f" ({spec.type}{': ' + args if args else ''})" if spec.name != spec.type or args else ""
    if spec.type == "parallel":
        return f" ({scalar(params.get('policy', 'success_on_all'))})"
    if spec.type == "say":
        return f" \u201c{excerpt(params.get('text', ''))}\u201d"
    return ""


def to_ascii(tree: TreeSpec, registry: NodeRegistry, *, collapse_subtrees: bool = False,
             status: dict[str, Any] | None = None) -> str:
    """A terminal view in py_trees' ``display.unicode_tree`` style, one node per line.

    ``[-]`` sequence, ``[o]`` selector (``{-}``/``{o}`` with memory), ``/_/`` parallel, ``-^-``
    decorator, ``-->`` leaf, ``-S-`` subtree use (its copy indented below unless collapsed);
    ``(llm: prompt)`` marks LLM nodes; with ``status``, ``[STATUS]`` follows a node's name.
    """
    lines: list[str] = []

    def walk(view: View, depth: int) -> None:
        name = " ".join(view.spec.name.split())
        state = status_of(status, view.spec.path)
        mark = f" [{state}]" if state else ""
        lines.append(f"{'    ' * depth}{_ascii_symbol(view)} {name}{mark}{_ascii_marks(view)}")
        for child in view.children:
            walk(child, depth + 1)

    walk(expanded_view(tree, registry, collapse_subtrees), 0)
    return "\n".join(lines) + "\n"


