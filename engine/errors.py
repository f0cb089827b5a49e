"""The engine's error hierarchy.

``ConfigError`` is a mistake in a user's YAML and carries where it is; ``ConfigErrors`` carries all of
them from one load. ``RegistrationError`` is a mistake in Python code that registers nodes.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable
from dataclasses import dataclass


class EngineError(Exception):
    """Base class of every error the engine raises on purpose."""


@dataclass(frozen=True)
class ConfigError:
    """One mistake in a configuration file, printed like a compiler diagnostic.

    Attributes:
        file: the file's path as given by the user.
        line: 1-based line, or 0 when unknown.
        column: 1-based column, or 0 when unknown.
        pointer: RFC 6901 JSON Pointer to the offending value ("" for the whole document).
        message: what is wrong.
        hint: what to do about it (optional).
        severity: "error" or "warning".
    """

    file: str
    line: int
    column: int
    pointer: str
    message: str
    hint: str = ""
    severity: str = "error"

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}:{self.column}" if self.line else self.file
        text = f"{where}: {self.severity}: {self.pointer or '/'}: {self.message}"
        return f"{text} ({self.hint})" if self.hint else text

    def sort_key(self) -> tuple:
        return (self.file, self.line, self.column, self.pointer, self.message)


class ConfigErrors(EngineError):
    """Every error found while loading; raised only after a phase has collected all of them."""

    def __init__(self, errors: Iterable[ConfigError]):
        self.errors = sorted(set(errors), key=ConfigError.sort_key)
        super().__init__("\n".join(str(e) for e in self.errors))

    def __iter__(self):
        return iter(self.errors)

    def __len__(self) -> int:
        return len(self.errors)


class RegistrationError(EngineError):
    """A node type was registered wrongly (a programming mistake, not a YAML one)."""


class NodeExecutionError(EngineError):
    """A node failed at tick time in a way its tree declares no branch for."""

    def __init__(self, path: str, type_name: str, cause: BaseException | str):
        self.path, self.type_name, self.cause = path, type_name, cause
        super().__init__(f"{path} ({type_name}): {cause}")


def did_you_mean(word: str, choices: Iterable[str]) -> str:
    """A hint naming the closest known choice, or listing a few known ones."""
    choices = sorted(set(choices))
    close = difflib.get_close_matches(word, choices, n=1, cutoff=0.6)
    if close:
        return f"did you mean '{close[0]}'?"
    if not choices:
        return ""
    shown = ", ".join(choices[:8]) + (", ..." if len(choices) > 8 else "")
    return f"known: {shown}"
