"""Built-in node types, registered with the same call a plugin uses: ``register(registry)``."""

from __future__ import annotations

from ..registry import NodeManifest, NodeRegistry
from . import blackboard, composites, decorators
from .dialogue import AwaitUser, Confirm, Say, SinglePrompt
from .editing import ComposePlan, PlanEdit
from .grounding import AsksAnew, CatalogueGuard, GroundingAccounts, GroundRequest, ReviseProposal
from .llm import LLMCheck, LLMChoice, LLMJson, LLMText
from .parameters import FillParameters
from .planning import Execute, KnowNo, Shortlist, ValidatePlan

LEAVES = (LLMCheck, LLMChoice, LLMText, LLMJson, Say, AwaitUser, Confirm, SinglePrompt, KnowNo, ValidatePlan,
          Execute, GroundRequest, CatalogueGuard, PlanEdit, ComposePlan, Shortlist,
          GroundingAccounts, ReviseProposal, AsksAnew, FillParameters)


def _subtree(spec, children, context):
    return context.build_subtree(spec)


def register(registry: NodeRegistry) -> None:
    """Register every built-in node type."""
    composites.register(registry)
    decorators.register(registry)
    blackboard.register(registry)
    registry.register(NodeManifest(
        "subtree", "subtree", "Insert a subtree defined once under `subtrees:`, of this tree or another file.",
        _subtree,
        params={"ref": {"type": "string", "pattern": r"^([^#]+#)?[a-z][a-z0-9_]*$",
                        "description": "NAME of a subtree under this tree's `subtrees:`, or FILE#NAME: a tree "
                                       "file (relative to this one) or a shipped tree's name, then its subtree."},
                "with": {"type": "object", "description": "Values of the subtree's declared parameters, by name."},
                "remap": {"type": "object", "additionalProperties": {"type": "string",
                                                                      "pattern": "^[a-z][a-z0-9_]*$"},
                          "description": "Blackboard keys renamed for this use: {key in the subtree: key here}."}},
        required=("ref",)))
    for cls in LEAVES:
        registry.register(cls.manifest)
