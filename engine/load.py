"""The only module that knows the phase order: read -> validate -> check -> build.

Each phase collects every error it finds; for trees the next phase runs only when the previous one found
none. Domains (``engine.domain.check_file``) also run their semantic checks on the parts that passed the
schema, so one pass shows every error.
"""

from __future__ import annotations

from pathlib import Path

from . import schema, source
from .build import BuiltTree, Substitution, build
from .check import check_tree
from .errors import ConfigError, ConfigErrors, EngineError
from .prompts import PromptSet, prompt_set
from .registry import NodeRegistry, default_registry
from .spec import TreeSpec, tree_spec

# Top-level key -> file kind, most distinctive first (cases and calibration files also name their `domain`).
KINDS = {"tree": "tree", "cases": "cases", "examples": "calibration", "prompts": "prompts", "domain": "domain"}


def detect_kind(doc: source.Document) -> str | None:
    """Which kind of file a document is, from its top-level key."""
    if isinstance(doc.data, dict):
        for key, kind in KINDS.items():
            if key in doc.data:
                return kind
    return None


def _read_prompts(tree_doc: source.Document) -> tuple[PromptSet | None, list[ConfigError]]:
    value = tree_doc.data.get("prompts")
    if value is None:
        return None, []
    if isinstance(value, dict):
        return prompt_set(tree_doc, value, base="/prompts"), []
    path = (tree_doc.path.parent / value)
    if not path.is_file():
        return None, [tree_doc.error("/prompts", f"prompt file '{value}' not found",
                                     f"paths are relative to {tree_doc.path.parent}/")]
    try:
        doc = source.read(path)
    except ConfigErrors as exc:
        return None, list(exc)
    errors = schema.validate(doc, "prompts")
    return (None if errors else prompt_set(doc, doc.data)), errors


def load_tree(path: str | Path, registry: NodeRegistry | None = None) -> TreeSpec:
    """Read, validate and check a tree with its prompts. Raises ``ConfigErrors`` with every error."""
    registry = registry or default_registry()
    doc = source.read(path)                                                         # phase 1: read
    errors = schema.validate_tree(doc, registry)                                    # phase 2: validate
    prompts, prompt_errors = _read_prompts(doc) if not errors else (None, [])
    errors += prompt_errors
    if errors:
        raise ConfigErrors(errors)
    tree = tree_spec(doc)
    tree.prompts = prompts
    found = check_tree(tree, registry)                                              # phase 3: check
    tree.warnings = [e for e in found if e.severity == "warning"]
    if len(tree.warnings) < len(found):
        raise ConfigErrors(found)
    return tree


def load_and_build(path: str | Path, registry: NodeRegistry | None = None,
                   substitutions: dict[str, Substitution] | None = None) -> BuiltTree:
    """All four phases: a built py_trees tree, or ``ConfigErrors``."""
    registry = registry or default_registry()
    return build(load_tree(path, registry), registry, substitutions)              # phase 4: build


def check_file(path: str | Path, registry: NodeRegistry | None = None) -> list[ConfigError]:
    """Every error in one file of any kind (tree, domain, prompts, cases); never raises for config."""
    try:
        doc = source.read(path)
    except ConfigErrors as exc:
        return list(exc)
    kind = detect_kind(doc)
    if kind is None:
        return [doc.error("", "not a bt-action file: expected a top-level 'tree', 'domain', 'cases', "
                              "'examples' (calibration data) or 'prompts' key", "start the file with one of them")]
    try:
        if kind == "tree":
            return load_tree(path, registry).warnings
        elif kind == "domain":
            from .domain import check_file as check_domain_file
            return check_domain_file(path)
        elif kind == "prompts":
            errors = schema.validate(doc, "prompts")
            return errors or prompt_set(doc, doc.data).syntax_errors()
        else:
            return schema.validate(doc, kind) or _check_against_domain(doc, kind)
    except ConfigErrors as exc:
        return list(exc)
    return []


def _check_against_domain(doc: source.Document, kind: str) -> list[ConfigError]:
    """Cases and calibration data name tasks, actions and items: check them against their domain (the
    ``domain.yaml`` beside the file, else the domain the file names)."""
    from .domain import load_domain

    beside = doc.path.parent / "domain.yaml"
    named = doc.data.get("domain")
    if not beside.is_file() and not named:
        return []
    try:
        domain = load_domain(beside if beside.is_file() else named)
    except (EngineError, OSError):  # a domain not installed here: only the schema can be checked
        return []
    if kind == "cases":
        from .cases import check_cases
        return check_cases(doc, domain)
    from .calibrate import check_examples
    return check_examples(doc, domain)
