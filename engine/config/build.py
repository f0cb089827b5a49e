"""Checked tree spec -> ``py_trees.trees.BehaviourTree``, with subtrees expanded and test substitutions."""

from __future__ import annotations

import fnmatch
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field

import py_trees

from ..registry import NodeRegistry
from .spec import NodeSpec, TreeSpec, expand, rebase

__all__ = ["BuildContext", "BuiltTree", "Substitution", "build", "rebase"]

Substitution = Callable[[NodeSpec], py_trees.behaviour.Behaviour]


@dataclass
class BuiltTree:
    """A built tree: the py_trees tree, the spec it came from and its behaviours by node path."""

    tree: py_trees.trees.BehaviourTree
    spec: TreeSpec
    namespace: str
    behaviours: dict[str, py_trees.behaviour.Behaviour] = field(default_factory=dict)

    @property
    def root(self) -> py_trees.behaviour.Behaviour:
        """The root behaviour of the py_trees tree."""
        return self.tree.root


class BuildContext:
    """What node builders may use: the tree, the registry, the blackboard namespace."""

    def __init__(self, tree: TreeSpec, registry: NodeRegistry, namespace: str,
                 substitutions: dict[str, Substitution] | None = None):
        self.tree, self.registry, self.namespace = tree, registry, namespace
        self.substitutions = substitutions or {}
        self.behaviours: dict[str, py_trees.behaviour.Behaviour] = {}

    def build_node(self, spec: NodeSpec) -> py_trees.behaviour.Behaviour:
        """The behaviour of ``spec`` with its children (or a substitute whose pattern matches its path), kept by path."""
        for pattern, make in self.substitutions.items():
            if fnmatch.fnmatchcase(spec.path, pattern):
                behaviour = make(spec)
                break
        else:
            children = [self.build_node(child) for child in spec.children]
            manifest = self.registry.get(spec.type)
            assert manifest is not None, spec.type  # the checks passed: every node type is registered
            behaviour = manifest.build(spec, children, self)
        self.behaviours[spec.path] = behaviour
        return behaviour

    def build_subtree(self, node: NodeSpec) -> py_trees.behaviour.Behaviour:
        """Expand ``{type: subtree, ref: X}``: a fresh instance of X, with paths under the subtree node."""
        instance = expand(self.tree, node)
        assert instance is not None, node.path  # the checks passed: every subtree use names a definition
        return self.build_node(instance)


def build(tree: TreeSpec, registry: NodeRegistry, substitutions: dict[str, Substitution] | None = None,
          namespace: str | None = None) -> BuiltTree:
    """Build a checked tree. Each build has its own blackboard namespace (one per session)."""
    namespace = namespace or f"/bt_{uuid.uuid4().hex[:8]}"
    context = BuildContext(tree, registry, namespace, substitutions)
    root = context.build_node(tree.root)
    blackboard = py_trees.blackboard.Client(name=f"{tree.name}-defaults", namespace=namespace)
    for key in tree.blackboard.values():
        if key.has_default:
            blackboard.register_key(key.name, access=py_trees.common.Access.WRITE)
            blackboard.set(key.name, key.default)
    blackboard.unregister(clear=False)  # the values stay; a client left registered would outlive the session
    return BuiltTree(py_trees.trees.BehaviourTree(root), tree, namespace, context.behaviours)
