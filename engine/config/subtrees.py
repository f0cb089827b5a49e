"""Subtree uses resolved at load: local and cross-file references, parameters, key remapping, cycles.

A use ``{type: subtree, ref: NAME}`` inserts a definition of the same tree; ``ref: FILE#NAME`` one of
another tree file (``FILE`` relative to the using file, or a shipped tree's name), run with the using
tree's prompts and blackboard. A definition may declare ``params:`` that its nodes use as ``${name}`` and
a use fills with ``with:``; ``remap: {inner: outer}`` renames the blackboard keys its nodes read and write
through ports. Each use gets its instance on ``NodeSpec.definition``; every bad reference is reported
FILE:LINE:COL with a pointer.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable
from typing import Any

import jinja2
import networkx as nx

from ..errors import ConfigError, brief, did_you_mean
from ..registry import NodeRegistry
from .prompts import variables
from .schema import PLACEHOLDER, validate_node
from .spec import NodeSpec, TreeSpec

# (the using tree's document, FILE as written, the use) -> the file's spec, or the errors saying why not
OpenTree = Callable[[Any, str, NodeSpec], tuple[TreeSpec | None, list[ConfigError]]]
ROOT = "<root>"


class _Resolver:
    def __init__(self, tree: TreeSpec, registry: NodeRegistry, open_tree: OpenTree):
        self.tree, self.registry, self.open_tree = tree, registry, open_tree
        self.errors: list[ConfigError] = []
        self.graph: nx.DiGraph[str] = nx.DiGraph()
        self.targets: dict[tuple[int, str], tuple[TreeSpec, str]] = {}  # (doc, use pointer) -> (file, name)
        self.closing: dict[tuple[str, str], tuple[NodeSpec, TreeSpec]] = {}
        self.files: dict[tuple[str, str], TreeSpec | None] = {}  # (using file, FILE) -> its spec
        self.by_path = {os.path.realpath(tree.doc.path): tree}  # each file read once; this tree is itself

    def label(self, scope: TreeSpec, name: str) -> str:
        return name if scope is self.tree else f"{scope.doc.path.name}#{name}"

    # -- the reference graph ------------------------------------------------------------------------

    def collect(self) -> None:
        """Every reference reachable from this tree, the files it names read once; unknown names reported."""
        todo = [(self.tree, ROOT, self.tree.root), *((self.tree, n, d) for n, d in self.tree.subtrees.items())]
        done = {(id(self.tree), n) for _, n, _ in todo}
        for scope, owner, top in todo:
            self.graph.add_node(self.label(scope, owner))
            for node in top.walk():
                if node.declares and node is not top or (node.declares and owner == ROOT):
                    self.errors.append(node.error("params", "only a subtree definition's top node "
                                            "declares params", "move `params:` to the top of the definition",
                                            key=True))
                if node.type != "subtree" or not isinstance(node.params.get("ref"), str):
                    continue
                found = self.target(scope, node)
                if found is None:
                    continue
                target, name = found
                self.targets[(id(node.doc or scope.doc), node.pointer)] = found
                edge = (self.label(scope, owner), self.label(target, name))
                self.graph.add_edge(*edge)
                self.closing[edge] = (node, scope)
                if (id(target), name) not in done:
                    done.add((id(target), name))
                    todo.append((target, name, target.subtrees[name]))

    def target(self, scope: TreeSpec, use: NodeSpec) -> tuple[TreeSpec, str] | None:
        file, _, name = use.params["ref"].rpartition("#")
        target = scope
        if file:
            key = (str(scope.doc.path), file)
            if key not in self.files:
                opened, errors = self.open_tree(scope.doc, file, use)
                self.errors += errors
                self.files[key] = opened and self.by_path.setdefault(os.path.realpath(opened.doc.path), opened)
            opened_spec = self.files[key]
            if opened_spec is None:
                return None
            target = opened_spec
        if name not in target.subtrees:
            where = f" in {target.doc.path.name}" if file else ""
            self.errors.append(use.error("ref", f"undefined subtree '{name}'{where}",
                                    did_you_mean(name, target.subtrees) if target.subtrees
                                    else f"{target.doc.path.name} defines no subtrees"))
            return None
        return target, name

    def unused_and_cycles(self) -> bool:
        """Report local definitions the root never reaches and every cycle; True when there is a cycle."""
        reachable = nx.descendants(self.graph, ROOT)
        for name in self.tree.subtrees:
            if name not in reachable:
                self.errors.append(self.tree.doc.error(f"/subtrees/{name}", f"unused subtree '{name}'",
                                                       "reference it with {type: subtree, ref: ...} or remove it",
                                                       key=True))
        own = f"{self.tree.doc.path.name}#"
        cycles = []
        for cycle in nx.simple_cycles(self.graph):
            across = any("#" in name for name in cycle)  # then every name is shown with its file
            shown = {name: own + name if across and "#" not in name else name for name in cycle}
            start = cycle.index(min(cycle, key=shown.__getitem__))  # reports do not depend on graph iteration order
            cycles.append([shown[n] for n in cycle[start:] + cycle[:start]] + [cycle[start - 1], cycle[start]])
        for *loop, last, first in sorted(cycles):
            use, scope = self.closing[(last, first)]
            self.errors.append(use.error("ref", f"subtree cycle: {' -> '.join([*loop, loop[0]])}",
                                         "a subtree must not include itself"))
        return bool(cycles)

    # -- instances ----------------------------------------------------------------------------------

    def instance(self, node: NodeSpec, scope: TreeSpec, values: dict[str, Any], declared: dict) -> NodeSpec:
        """``node`` with ``${name}`` filled from ``values`` (a copy when there are values), uses resolved."""
        params = node.params
        if values or any(PLACEHOLDER.search(s) for s in _strings(params)):
            params = {k: self.fill(node, scope, k, v, values, declared) for k, v in params.items()}
        children = [self.instance(c, scope, values, declared) for c in node.children]
        if values:
            node = dataclasses.replace(node, params=params, children=children)
        else:
            node.children = children
        if node.type == "subtree" and (id(node.doc or scope.doc), node.pointer) in self.targets:
            node.definition = self.use(node, scope)
        return node

    def fill(self, node, scope, key, value, values, declared):
        if isinstance(value, dict):
            return {k: self.fill(node, scope, key, v, values, declared) for k, v in value.items()}
        if isinstance(value, list):
            return [self.fill(node, scope, key, v, values, declared) for v in value]
        if not isinstance(value, str):
            return value
        for name in PLACEHOLDER.findall(value):
            if name not in declared:
                self.errors.append(node.error(key, f"unknown subtree parameter '${{{name}}}'",
                                        did_you_mean(name, declared) if declared
                                        else "declare it under `params:` at the top of the subtree definition"))
        whole = PLACEHOLDER.fullmatch(value)
        if whole:
            return values.get(whole.group(1), value)
        return PLACEHOLDER.sub(lambda m: str(values.get(m.group(1), m.group(0))), value)

    def use(self, use: NodeSpec, scope: TreeSpec) -> NodeSpec:
        """The instance one use inserts: parameters checked and filled, then keys remapped."""
        target, name = self.targets[(id(use.doc or scope.doc), use.pointer)]
        definition = target.subtrees[name]
        given = use.params.get("with") or {}
        for key in given:
            if key not in definition.declares:
                self.errors.append(use.error(("with", key), f"subtree '{name}' has no "
                                        f"parameter '{key}'", did_you_mean(key, definition.declares)
                                        if definition.declares else f"'{name}' declares no params", key=True))
        values = {}
        for key, param in definition.declares.items():
            if key in given:
                values[key] = given[key]
            elif param.has_default:
                values[key] = param.default
            else:
                self.errors.append(use.error("with" if "with" in use.params else "ref",
                                        f"subtree '{name}' needs parameter '{key}'",
                                        f"add `with: {{{key}: ...}}`" + (f" ({param.description})"
                                                                        if param.description else "")))
        instance = self.instance(definition, target, values, definition.declares)
        if values:
            self.check_filled(instance, definition, use, scope, given)
        remap = use.params.get("remap") or {}
        return self.remapped(instance, use, scope, remap) if remap else instance

    def check_filled(self, instance: NodeSpec, definition: NodeSpec, use: NodeSpec, scope: TreeSpec,
                     given: dict) -> None:
        """Filled values must suit the parameters they fill (the schema skipped ``${name}``)."""
        for node, raw in zip(_nodes(instance), _nodes(definition)):
            manifest = self.registry.get(node.type)
            if manifest is None:
                continue
            for error in validate_node(manifest, {"type": node.type, **node.params}):
                key = str(error.absolute_path[0]) if error.absolute_path else ""
                written = PLACEHOLDER.fullmatch(str(raw.params.get(key, "")))
                if written is None:
                    continue
                param = written.group(1)
                where = ("with", param) if param in given else None
                self.errors.append(use.error(where, f"parameter '{param}' = {brief(error.instance)} "
                                        f"does not suit '{key}' of node '{raw.path}': {error.message[:160]}",
                                        (manifest.params.get(key) or {}).get("description", "")[:120]))

    def remapped(self, instance: NodeSpec, use: NodeSpec, scope: TreeSpec, remap: dict[str, str]) -> NodeSpec:
        """The instance with its port keys renamed; a key no port of it uses, or one a template reads
        (templates see keys by their own names), is an error at ``remap``."""
        ported: set[str] = set()
        templated: dict[str, NodeSpec] = {}
        for node in _nodes(instance, into_uses=True):
            manifest = self.registry.get(node.type)
            for port in manifest.ports if manifest else ():
                if node.params.get(port.name, port.default):
                    ported.add(node.params.get(port.name, port.default))
            for name in self.template_vars(node, manifest):
                templated.setdefault(name, node)
        for key in remap:
            where = ("remap", key)
            if key not in ported:
                self.errors.append(use.error(where, f"remap of '{key}': no node of subtree "
                                        f"'{use.params['ref']}' reads or writes it",
                                        did_you_mean(key, ported) if ported else "it uses no blackboard keys",
                                        key=True))
            elif key in templated:
                self.errors.append(use.error(where, f"remap of '{key}': node '{templated[key].path}' "
                                        "reads it in a template, which sees keys by their own names",
                                        "remap keys passed through ports only", key=True))
        return _renamed(instance, remap, self.registry)

    def template_vars(self, node: NodeSpec, manifest) -> set[str]:
        sources = [str(node.params[p]) for p in (manifest.template_params if manifest else ()) if p in node.params]
        prompts = self.tree.prompts
        for param in manifest.prompt_params if manifest else ():
            prompt = prompts.prompts.get(node.params.get(param)) if prompts else None
            sources += [prompt.user] if prompt else []
        found: set[str] = set()
        for text in sources:
            try:
                found |= variables(text)
            except jinja2.TemplateSyntaxError:  # reported by the checks
                pass
        return found


def _strings(value: Any):
    if isinstance(value, str):
        yield value
    elif isinstance(value, dict | list):
        for item in value.values() if isinstance(value, dict) else value:
            yield from _strings(item)


def _nodes(node: NodeSpec, into_uses: bool = False):
    """``node`` and its descendants; with ``into_uses``, also the instances its subtree uses insert."""
    yield node
    for child in (*node.children, *((node.definition,) if into_uses and node.definition else ())):
        yield from _nodes(child, into_uses)


def _renamed(node: NodeSpec, remap: dict[str, str], registry: NodeRegistry) -> NodeSpec:
    manifest = registry.get(node.type)
    params = dict(node.params)
    for port in manifest.ports if manifest else ():
        key = params.get(port.name, port.default)
        if key in remap:
            params[port.name] = remap[key]
    definition = _renamed(node.definition, remap, registry) if node.definition else None
    return dataclasses.replace(node, params=params, definition=definition,
                               children=[_renamed(c, remap, registry) for c in node.children])


def resolve(tree: TreeSpec, registry: NodeRegistry, open_tree: OpenTree) -> list[ConfigError]:
    """Resolve every subtree use of ``tree`` (sets ``NodeSpec.definition``); the errors found."""
    resolver = _Resolver(tree, registry, open_tree)
    resolver.collect()
    if not resolver.unused_and_cycles():
        resolver.instance(tree.root, tree, {}, {})
        for definition in tree.subtrees.values():  # unused ones too, so that the checks see their nodes
            if not definition.declares:
                resolver.instance(definition, tree, {}, {})
    return resolver.errors
