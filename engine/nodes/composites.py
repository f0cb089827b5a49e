"""py_trees composites: sequence, selector, parallel."""

from __future__ import annotations

import py_trees

from ..registry import NodeManifest, NodeRegistry

MEMORY = {"type": "boolean", "default": False,
          "description": "Resume from the running child on the next tick (true) or restart from the first (false)."}


def _parallel(spec, children, context):
    synchronise = spec.params.get("synchronise", False)
    policy = (py_trees.common.ParallelPolicy.SuccessOnAll(synchronise=synchronise)
              if spec.params.get("policy", "success_on_all") == "success_on_all"
              else py_trees.common.ParallelPolicy.SuccessOnOne())
    return py_trees.composites.Parallel(name=spec.name, policy=policy, children=children)


def register(registry: NodeRegistry) -> None:
    """Register the composites: sequence, selector, parallel."""
    registry.register(NodeManifest(
        "sequence", "composite", "Tick children in order; fail at the first failure, succeed when all succeed.",
        lambda spec, children, context: py_trees.composites.Sequence(
            name=spec.name, memory=spec.params.get("memory", False), children=children),
        params={"memory": MEMORY}))
    registry.register(NodeManifest(
        "selector", "composite", "Tick children in order until one does not fail (a fallback).",
        lambda spec, children, context: py_trees.composites.Selector(
            name=spec.name, memory=spec.params.get("memory", False), children=children),
        params={"memory": MEMORY}))
    registry.register(NodeManifest(
        "parallel", "composite", "Tick every child each tick; the policy decides success.", _parallel,
        params={"policy": {"enum": ["success_on_all", "success_on_one"], "default": "success_on_all",
                           "description": "Succeed when all children succeed, or when one does."},
                "synchronise": {"type": "boolean", "default": False,
                                "description": "With success_on_all: do not re-tick children that succeeded."}}))
