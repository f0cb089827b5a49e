"""The tree as the page shows it: every node by path, and the diagram."""

from __future__ import annotations

import logging
import tempfile
from pathlib import Path
from typing import Any

from ..errors import EngineError
from .events import plain

log = logging.getLogger("bt_action.server")


def node_catalogue(tree: Any, registry: Any) -> dict[str, dict[str, Any]]:
    """Every node of the built tree by path (subtree uses expanded as ``engine.config.build`` names them): type,
    kind, parameters, prompt and the blackboard keys it reads and writes."""
    from ..config.spec import expand

    out: dict[str, dict[str, Any]] = {}

    def walk(spec: Any, subtree: str | None = None) -> None:
        manifest = registry.get(spec.type)
        instance = expand(tree, spec) if manifest and manifest.kind == "subtree" else None
        if instance is not None:
            walk(instance, subtree=spec.params["ref"])
            return
        ports = manifest.ports if manifest else ()
        keys = {p.name: spec.params.get(p.name, p.default) for p in ports}
        out[spec.path] = {
            "path": spec.path, "name": spec.name, "type": spec.type, "kind": manifest.kind if manifest else None,
            "llm": bool(manifest and manifest.llm), "description": spec.description, "subtree": subtree,
            "params": plain({k: v for k, v in spec.params.items()}),
            "prompt": next((spec.params[p] for p in (manifest.prompt_params if manifest else ()) if p in spec.params),
                           None),
            "reads": sorted({keys[p.name] for p in ports if p.direction == "in" and keys[p.name]}),
            "writes": sorted({keys[p.name] for p in ports if p.direction == "out" and keys[p.name]}),
            "children": [c.path for c in spec.children]}
        for child in spec.children:
            walk(child)

    walk(tree.root)
    return out


def tree_svg(tree: Any, registry: Any) -> str | None:
    """The tree's diagram as SVG (``engine.render``; node ``<title>``s are node paths), None without graphviz."""
    from ..render import render

    with tempfile.TemporaryDirectory() as folder:
        try:
            return render(tree, registry, Path(folder) / "tree.svg", legend=False).read_text(encoding="utf-8")
        except EngineError as exc:
            log.warning("no diagram: %s", exc)
            return None


class TreeView:
    """A tree loaded once for the page: its spec, node catalogue and SVG."""

    def __init__(self, tree: str | Path | None):
        from ..config.load import load_tree
        from ..registry import default_registry
        from ..runtime.session import resolve_tree

        self.registry = default_registry()
        self.spec = load_tree(resolve_tree(tree), self.registry) if tree is not None else None
        self.nodes = node_catalogue(self.spec, self.registry) if self.spec else {}
        self.svg = tree_svg(self.spec, self.registry) if self.spec else None
