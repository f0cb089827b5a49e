"""Semantic checks a schema cannot express: known types, arity, ports, prompts, subtrees, names."""

from __future__ import annotations

from collections import Counter

import jinja2
import networkx as nx

from .errors import ConfigError, did_you_mean
from .prompts import template_error, variables
from .registry import NodeRegistry
from .source import pointer_join
from .spec import NodeSpec, TreeSpec

GLOBAL_VARS = ("history", "user_input", "domain")
ANSWER_BY_TYPE_PARAM = {"llm_check": "yes_no", "confirm": "yes_no", "llm_choice": "letter", "knowno": "letter",
                        "shortlist": "letter", "llm_text": "text", "llm_json": "json", "plan_edit": "json"}


def check_tree(tree: TreeSpec, registry: NodeRegistry) -> list[ConfigError]:
    """Every semantic error of a schema-valid tree (and its prompt set)."""
    errors: list[ConfigError] = []
    nodes = list(tree.all_nodes())
    errors += _types_and_arity(tree, nodes, registry)
    errors += _names(tree, [tree.root, *tree.subtrees.values()])
    errors += _subtrees(tree, nodes)
    written = written_keys(nodes, registry) | set(tree.blackboard)
    errors += _ports(tree, nodes, registry, written)
    errors += _prompts(tree, nodes, registry, written)
    return errors


def _err(tree: TreeSpec, node: NodeSpec, key: str | None, message: str, hint: str = "") -> ConfigError:
    pointer = pointer_join(node.pointer, key) if key else node.pointer
    return tree.doc.error(pointer, message, hint)


def _types_and_arity(tree, nodes, registry) -> list[ConfigError]:
    errors = []
    for node in nodes:
        manifest = registry.get(node.type)
        if manifest is None:
            errors.append(_err(tree, node, "type", f"unknown node type '{node.type}'",
                               did_you_mean(node.type, registry.types())))
            continue
        low, high = manifest.children_range
        count = len(node.children)
        if count < low or (high is not None and count > high):
            want = {(0, 0): "no children", (1, 1): "exactly one child", (1, None): "at least one child"}
            where = "children" if count else None
            errors.append(_err(tree, node, where,
                               f"{'an' if manifest.kind[0] in 'aeiou' else 'a'} {manifest.kind} node ('{node.type}') takes {want[(low, high)]}, got {count}",
                               "wrap several children in a sequence" if high == 1 and count > 1 else ""))
    return errors


def _names(tree, roots) -> list[ConfigError]:
    """Explicit names must be unique among siblings: they make the node paths."""
    errors = []
    for root in roots:
        for node in root.walk():
            counts = Counter(c.name for c in node.children if c.named)
            seen = set()
            for child in node.children:
                if child.named and counts[child.name] > 1:
                    if child.name in seen:
                        errors.append(_err(tree, child, "name", f"duplicate node name '{child.name}' among "
                                           f"the children of '{node.name}'", "give each sibling its own name"))
                    seen.add(child.name)
    return errors


def _subtrees(tree, nodes) -> list[ConfigError]:
    errors = []
    graph = nx.DiGraph()
    graph.add_nodes_from(["<root>", *tree.subtrees])
    used = set()
    owners = {id(n): "<root>" for n in tree.root.walk()}
    for name, sub in tree.subtrees.items():
        owners.update({id(n): name for n in sub.walk()})
    refs = {}
    for node in nodes:
        if node.type != "subtree" or "ref" not in node.params:
            continue
        ref = node.params["ref"]
        if ref not in tree.subtrees:
            errors.append(_err(tree, node, "ref", f"undefined subtree '{ref}'", did_you_mean(ref, tree.subtrees)))
            continue
        graph.add_edge(owners[id(node)], ref)
        refs[(owners[id(node)], ref)] = node
        if owners[id(node)] == "<root>":
            used.add(ref)
    reachable = nx.descendants(graph, "<root>")
    for name in tree.subtrees:
        if name not in reachable:
            errors.append(tree.doc.error(f"/subtrees/{name}", f"unused subtree '{name}'",
                                         "reference it with {type: subtree, ref: ...} or remove it", key=True))
    for cycle in sorted(_rotated(c) for c in nx.simple_cycles(graph)):
        closing = refs[(cycle[-1], cycle[0])]
        loop = " -> ".join([*cycle, cycle[0]])
        errors.append(_err(tree, closing, "ref", f"subtree cycle: {loop}",
                           "a subtree must not include itself"))
    return errors


def _rotated(cycle: list[str]) -> list[str]:
    """A cycle starting at its smallest name, so reports do not depend on graph iteration order."""
    start = cycle.index(min(cycle))
    return cycle[start:] + cycle[:start]


def written_keys(nodes, registry) -> set[str]:
    keys = set()
    for node in nodes:
        manifest = registry.get(node.type)
        for port in manifest.ports if manifest else ():
            key = node.params.get(port.name, port.default)
            if port.direction == "out" and key:
                keys.add(key)
    return keys


def _ports(tree, nodes, registry, written) -> list[ConfigError]:
    errors = []
    for node in nodes:
        manifest = registry.get(node.type)
        for port in manifest.ports if manifest else ():
            key = node.params.get(port.name)
            if port.direction == "in" and key and key not in written:
                errors.append(_err(tree, node, port.name,
                                   f"blackboard key '{key}' is read here but never written or declared",
                                   did_you_mean(key, written) if written else "declare it under blackboard:"))
    return errors


def _template_errors(tree, node, pointer_doc, pointer, source, visible, what, own=False) -> list[ConfigError]:
    try:
        names = variables(source)
    except jinja2.TemplateSyntaxError as exc:  # a prompt's is reported once by the prompt set's own check
        return [template_error(pointer_doc, pointer, exc)] if own else []
    errors = []
    for name in sorted(names - visible):
        errors.append(pointer_doc.error(
            pointer, f"{what} uses variable '{name}', which node '{node.path}' cannot see",
            did_you_mean(name, visible)))
    return errors


def _prompts(tree, nodes, registry, written) -> list[ConfigError]:
    errors = []
    prompts = tree.prompts
    used = set()
    for node in nodes:
        manifest = registry.get(node.type)
        if manifest is None:
            continue
        visible = set(GLOBAL_VARS) | written | set(manifest.template_vars)
        for param in manifest.template_params:
            if param in node.params:
                errors += _template_errors(tree, node, tree.doc, pointer_join(node.pointer, param),
                                           str(node.params[param]), visible, f"'{param}'", own=True)
        for param in manifest.prompt_params:
            name = node.params.get(param)
            if name is None:
                continue
            if prompts is None:
                errors.append(_err(tree, node, param, f"prompt '{name}' used but the tree has no prompts",
                                   "add `prompts: <file>` at the top of the tree"))
                continue
            prompt = prompts.prompts.get(name)
            if prompt is None:
                errors.append(_err(tree, node, param, f"undefined prompt '{name}'",
                                   did_you_mean(name, prompts.prompts)))
                continue
            used.add(name)
            expected = ANSWER_BY_TYPE_PARAM.get(node.type)
            if expected and prompt.answer != expected:
                errors.append(_err(tree, node, param, f"prompt '{name}' answers '{prompt.answer}' but a "
                                   f"'{node.type}' node needs '{expected}'", f"set answer: {expected} in the prompt"))
            errors += _template_errors(tree, node, prompts.doc, prompts.pointer("prompts", name, "user"),
                                       prompt.user, visible, f"prompt '{name}'")
            errors += _template_errors(tree, node, prompts.doc, prompts.pointer("system"), prompts.system,
                                       visible, "the shared system prompt")
    if prompts is not None:
        errors += prompts.syntax_errors()
        for name, prompt in prompts.prompts.items():
            if name not in used:
                shared = prompts.doc is not tree.doc  # a prompt file may serve several trees
                errors.append(prompts.doc.error(
                    prompt.pointer, f"unused prompt '{name}'" + (" in this tree" if shared else ""),
                    "fine if another tree uses it" if shared else "use it in a node or remove it", key=True,
                    severity="warning" if shared else "error"))
    return errors
