"""The load pipeline every file kind goes through: read with positions -> validate -> check -> build.

A module of its own, below ``config/load`` (which also dispatches ``check_file`` to the loaders of every
kind), so that the domain, cases and calibration loaders use it without an import cycle.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

from ..errors import ConfigError, ConfigErrors
from . import schema, source

T = TypeVar("T")


def load_document(path: str | Path, kind: str, build: Callable[[source.Document], T], *,
                  check: Callable[[source.Document], list[ConfigError]] | None = None,
                  validate: Callable[[source.Document], list[ConfigError]] | None = None) -> T:
    """The load pipeline of a file of ``kind`` (domain, cases, calibration data): read with positions, validate
    against the kind's JSON Schema (or ``validate``), run the kind's ``check`` on a schema-valid document, then
    ``build`` it. Raises ``ConfigErrors`` with every error, each located FILE:LINE:COL with its YAML path."""
    doc = source.read(path)                                                          # phase 1: read
    errors = validate(doc) if validate else schema.validate(doc, kind)               # phase 2: validate
    if not errors and check:
        errors = check(doc)                                                          # phase 3: check
    if errors:
        raise ConfigErrors(errors)
    return build(doc)                                                                # phase 4: build
