"""Loading a domain file: read (positions), validate (JSON Schema), the semantic checks, and only then the
frozen model."""

from __future__ import annotations

from pathlib import Path

from ..config.pipeline import load_document
from ..config.source import Document, pointer_join, read
from ..errors import ConfigError, ConfigErrors
from .checks import check_document
from .find import domain_file, resolve_domain
from .model import Domain, Persona, build_action, build_item, build_task, limits_of, mapping


def _validate(doc: Document) -> list[ConfigError]:
    """Schema and semantic checks in one pass (so one run shows every error), once the file is a domain."""
    if not isinstance(doc.data, dict) or "domain" not in doc.data:  # not a domain: show nothing of it
        return [doc.error("", "not a domain file: it has no top-level 'domain' key",
                          "a domain file starts with `domain: NAME`")]
    return check_document(doc)


def _errors(doc: Document) -> list[ConfigError]:
    """What stops a domain loading: the errors of ``_validate`` (its warnings are for ``validate`` to show)."""
    return [e for e in _validate(doc) if e.severity == "error"]


def _load(path: str | Path) -> tuple[Document | None, list[ConfigError]]:
    try:
        doc = read(domain_file(path))
    except ConfigErrors as exc:
        return None, list(exc.errors)
    return doc, _validate(doc)



def check_domain_file(path: str | Path) -> list[ConfigError]:
    """Every error in a domain file (or folder): read, schema, semantic checks. Never raises for them."""
    return _load(path)[1]


def load_domain(path: str | Path) -> Domain:
    """Load a domain from a ``domain.yaml``, a folder holding one, or a shipped domain's name.

    Raises ``ConfigErrors`` with every problem found.
    """
    return load_document(domain_file(resolve_domain(path)), "domain", _build, validate=_errors)


def _build(doc: Document) -> Domain:
    data = doc.data
    persona = data["persona"]
    items = {name: build_item(name, raw) for name, raw in data["items"].items()}
    # The checks passed: every action builds.
    actions = {name: action for name, raw in data["actions"].items()
               if (action := build_action(name, raw)) is not None}
    tasks = {task_id: build_task(task_id, raw, items, pointer_join("/tasks", task_id))
             for task_id, raw in data["tasks"].items()}
    return Domain(
        name=data["domain"],
        title=data["title"],
        persona=Persona(persona["name"], persona["role"], persona["greeting"]),
        limits=limits_of(data),
        plan_end=tuple(mapping(data.get("plans")).get("end_with", ())),
        plan_use_up=tuple(mapping(data.get("plans")).get("use_up", ())),
        vague_words=tuple(data.get("vague_words", ())),
        item_kinds=dict(data["item_kinds"]),
        items=items,
        actions=actions,
        tasks=tasks,
        path=doc.path,
    )

