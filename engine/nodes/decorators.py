"""py_trees decorators, one child each."""

from __future__ import annotations

import py_trees
from py_trees import decorators as d

from ..registry import NodeManifest, NodeRegistry

_SIMPLE = {
    "inverter": (d.Inverter, "Swap the child's success and failure."),
    "failure_is_success": (d.FailureIsSuccess, "Report the child's failure as success."),
    "failure_is_running": (d.FailureIsRunning, "Report the child's failure as running."),
    "success_is_failure": (d.SuccessIsFailure, "Report the child's success as failure."),
    "success_is_running": (d.SuccessIsRunning, "Report the child's success as running."),
    "running_is_failure": (d.RunningIsFailure, "Report the child's running as failure."),
    "running_is_success": (d.RunningIsSuccess, "Report the child's running as success."),
}


def _count(description: str, minimum: int = 1) -> dict:
    return {"type": "integer", "minimum": minimum, "description": description}


def register(registry: NodeRegistry) -> None:
    """Register the decorators: py_trees' simple ones, retry, repeat, timeout, oneshot."""
    for type_name, (cls, description) in _SIMPLE.items():
        registry.register(NodeManifest(
            type_name, "decorator", description,
            lambda spec, children, context, cls=cls: cls(name=spec.name, child=children[0])))
    registry.register(NodeManifest(
        "retry", "decorator", "Re-run the child after a failure, up to `attempts` failures in all.",
        lambda spec, children, context: d.Retry(name=spec.name, child=children[0],
                                                num_failures=spec.params["attempts"]),
        params={"attempts": _count("Failures allowed before the retry itself fails.")}, required=("attempts",)))
    registry.register(NodeManifest(
        "repeat", "decorator", "Re-run the child until it has succeeded `times` times; fail on a failure.",
        lambda spec, children, context: d.Repeat(name=spec.name, child=children[0],
                                                 num_success=spec.params["times"]),
        params={"times": _count("Successes needed.")}, required=("times",)))
    registry.register(NodeManifest(
        "timeout", "decorator", "Fail the child if it is still running after `seconds`.",
        lambda spec, children, context: d.Timeout(name=spec.name, child=children[0],
                                                  duration=spec.params["seconds"]),
        params={"seconds": {"type": "number", "exclusiveMinimum": 0, "description": "Time limit in seconds."}},
        required=("seconds",)))
    registry.register(NodeManifest(
        "oneshot", "decorator", "Run the child to completion once, then keep returning that result.",
        lambda spec, children, context: d.OneShot(
            name=spec.name, child=children[0],
            policy=py_trees.common.OneShotPolicy.ON_COMPLETION
            if spec.params.get("policy", "on_completion") == "on_completion"
            else py_trees.common.OneShotPolicy.ON_SUCCESSFUL_COMPLETION),
        params={"policy": {"enum": ["on_completion", "on_success"], "default": "on_completion",
                           "description": "Latch after any completion, or only after a success."}}))
