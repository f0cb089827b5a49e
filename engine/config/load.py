"""The only module that knows the phase order: read -> validate -> check -> build.

Each phase collects every error it finds; for trees the next phase runs only when the previous one found
none. Domains (``engine.domain.check_domain_file``) also run their semantic checks on the parts that passed the
schema, so one pass shows every error.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from ..errors import ConfigError, ConfigErrors, EngineError, did_you_mean, shorten
from ..registry import NodeRegistry, default_registry
from . import schema, source
from .build import BuiltTree, Substitution, build
from .pipeline import load_document  # noqa: F401 - the pipeline of domains, cases and calibration data
from .check import check_tree
from .prompts import PromptSet, prompt_set
from .resources import trees_dir
from .source import pointer_join
from .spec import TreeSpec, tree_spec
from .subtrees import OpenTree, resolve

# Top-level key -> file kind, most distinctive first (cases and calibration files also name their `domain`).
FILE_KINDS = {"tree": "tree", "cases": "cases", "examples": "calibration", "prompts": "prompts", "domain": "domain"}


def detect_kind(doc: source.Document) -> str | None:
    """Which kind of file a document is, from its top-level key."""
    if isinstance(doc.data, dict):
        for key, kind in FILE_KINDS.items():
            if key in doc.data:
                return kind
    return None


def _inside(path: Path, roots: list[Path]) -> bool:
    try:
        real = Path(os.path.realpath(path))
        return any(real.is_relative_to(os.path.realpath(root)) for root in roots)
    except (OSError, ValueError):  # a NUL character, a name too long
        return False


def _named_file(doc: source.Document, pointer: str, value: str, kind: str, what: str,
                shipped: bool = False) -> tuple[source.Document | None, list[ConfigError]]:
    """The file of ``kind`` a document names at ``pointer``: a .yaml file inside its folder (sub-folders
    included) or among the shipped trees (with ``shipped``, also a shipped tree by name). Nothing of
    another file is shown."""
    folder, shown = doc.path.parent, shorten(value)

    def refused(message: str, hint: str = "") -> tuple[None, list[ConfigError]]:
        return None, [doc.error(pointer, message, hint or f"paths are relative to {folder}/")]

    path = folder / value
    if shipped and path.suffix not in (".yaml", ".yml") and re.fullmatch(r"[a-z][a-z0-9_]*", value):
        path = trees_dir() / f"{value}.yaml"
        if not path.is_file():
            return refused(f"{what} '{shown}' not found", did_you_mean(value, (p.stem for p in trees_dir().glob(
                "*.yaml"))) + f"; or name a file: {value}.yaml")
    if path.suffix not in (".yaml", ".yml"):
        return refused(f"{what} '{shown}' is not a .yaml or .yml file")
    if not _inside(path, [folder, trees_dir()]):
        return refused(f"{what} '{shown}' is outside the tree's folder", f"keep {what}s in {folder}/ or below "
                       f"it, or name the shipped {'prompts' if kind == 'prompts' else 'trees'}")
    if not os.path.exists(path):
        return refused(f"{what} '{shown}' not found")
    try:
        found = source.read(path)
    except ConfigErrors as exc:  # errors about the file itself are reported where the tree names it
        return None, [e if e.line else refused(f"{what} '{shown}': {e.message}", e.hint)[1][0] for e in exc]
    if detect_kind(found) != kind:
        return refused(f"'{shown}' is not a {what} (it has no top-level '{kind}' key)",
                       "a prompt file holds `system:` and `prompts:`" if kind == "prompts" else "")
    return found, []


def _open_tree(registry: NodeRegistry) -> OpenTree:
    """How ``engine.config.subtrees`` opens the file of ``ref: FILE#NAME``: read and validated, not checked
    (its subtrees are checked as instances in the using tree)."""
    def open_tree(doc: source.Document, value: str, use) -> tuple[TreeSpec | None, list[ConfigError]]:
        found, errors = _named_file(doc, pointer_join(use.pointer, "ref"), value, "tree", "tree file",
                                    shipped=True)
        if errors or found is None:
            return None, errors
        errors = schema.validate_tree(found, registry)
        return (None if errors else tree_spec(found)), errors
    return open_tree


def _read_prompts(tree_doc: source.Document) -> tuple[PromptSet | None, list[ConfigError]]:
    value = tree_doc.data.get("prompts")
    if value is None:
        return None, []
    if isinstance(value, dict):
        return prompt_set(tree_doc, value, base="/prompts"), []
    doc, errors = _named_file(tree_doc, "/prompts", value, "prompts", "prompt file")
    if doc is None:
        return None, errors
    errors = schema.validate(doc, "prompts")
    return (None if errors else prompt_set(doc, doc.data)), errors


def load_tree(path: str | Path, registry: NodeRegistry | None = None) -> TreeSpec:
    """Read, validate and check a tree with its prompts. Raises ``ConfigErrors`` with every error."""
    return _load_tree(source.read(path), registry or default_registry())          # phase 1: read


def _load_tree(doc: source.Document, registry: NodeRegistry) -> TreeSpec:
    errors = schema.validate_tree(doc, registry)                                    # phase 2: validate
    prompts, prompt_errors = _read_prompts(doc) if not errors else (None, [])
    errors += prompt_errors
    if errors:
        raise ConfigErrors(errors)
    tree = tree_spec(doc)
    tree.prompts = prompts
    found = resolve(tree, registry, _open_tree(registry))                            # phase 3: check
    found = list(dict.fromkeys(found + check_tree(tree, registry)))
    tree.warnings = [e for e in found if e.severity == "warning"]
    if len(tree.warnings) < len(found):
        raise ConfigErrors(found)
    return tree


def load_and_build(path: str | Path, registry: NodeRegistry | None = None,
                   substitutions: dict[str, Substitution] | None = None) -> BuiltTree:
    """All four phases: a built py_trees tree, or ``ConfigErrors``."""
    registry = registry or default_registry()
    return build(load_tree(path, registry), registry, substitutions)              # phase 4: build


def files_to_check(path: str | Path) -> list[Path]:
    """The files ``validate`` checks for one argument: a file itself; a domain folder's domain, cases and
    calibration files (those it has); a folder without a domain is kept, for ``check_file`` to report."""
    from ..domain import DOMAIN_FILE
    from ..evaluation.cases import CASES_FILE
    from ..runtime.calibration_data import DATA_FILE

    path = Path(path)
    if not path.is_dir() or not (path / DOMAIN_FILE).is_file():
        return [path]
    return [path / name for name in (DOMAIN_FILE, CASES_FILE, DATA_FILE) if (path / name).exists()]


def check_file(path: str | Path, registry: NodeRegistry | None = None) -> list[ConfigError]:
    """Every error in one file of any kind (tree, domain, prompts, cases); never raises for config."""
    if Path(path).is_dir():
        return [ConfigError(str(path), 0, 0, "", "a folder without domain.yaml",
                            "validate takes YAML files, or domain folders")]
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
            return _load_tree(doc, registry or default_registry()).warnings
        elif kind == "domain":
            from ..domain import check_document
            return check_document(doc)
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
    from ..domain import load_domain

    beside = doc.path.parent / "domain.yaml"
    named = doc.data.get("domain")
    if not beside.is_file() and not named:
        return []
    try:
        domain = load_domain(beside if beside.is_file() else named)
    except (EngineError, OSError):  # a domain not installed here: only the schema can be checked
        return []
    if kind == "cases":
        from ..evaluation.cases import check_cases
        return check_cases(doc, domain)
    from ..runtime.calibration_data import check_examples
    return check_examples(doc, domain)
