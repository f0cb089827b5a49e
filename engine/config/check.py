"""Semantic checks a schema cannot express: known types, arity, ports, prompts, names (subtree references
are resolved, and checked, by ``engine.config.subtrees`` first; these checks see each use's instance)."""

from __future__ import annotations

from collections import Counter

import jinja2

from ..errors import ConfigError, did_you_mean
from ..registry import NodeRegistry
from .prompts import template_error, variables
from .source import pointer_join
from .spec import NodeSpec, TreeSpec

GLOBAL_VARS = ("history", "user_input", "previous_robot", "domain")


def check_tree(tree: TreeSpec, registry: NodeRegistry) -> list[ConfigError]:
    """Every semantic error of a schema-valid, resolved tree (and its prompt set), each once."""
    errors: list[ConfigError] = []
    nodes = list(tree.all_nodes())
    errors += _types_and_arity(tree, nodes, registry)
    errors += _names(tree, [tree.root, *tree.subtrees.values()])
    written = written_keys(nodes, registry) | set(tree.blackboard)
    errors += _ports(tree, nodes, registry, written)
    errors += _prompts(tree, nodes, registry, written)
    return list(dict.fromkeys(errors))  # a subtree used twice with parameters is checked in each instance


def _err(tree: TreeSpec, node: NodeSpec, key: str | None, message: str, hint: str = "") -> ConfigError:
    return node.error(key, message, hint)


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


def written_keys(nodes, registry) -> set[str]:
    """The blackboard keys the output ports of ``nodes`` write."""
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
                errors += _template_errors(tree, node, node.doc, pointer_join(node.pointer, param),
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
            expected = manifest.prompt_answer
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
