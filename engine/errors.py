"""The engine's error hierarchy.

``ConfigError`` is a mistake in a user's YAML and carries where it is; ``ConfigErrors`` carries all of
them from one load. ``RegistrationError`` is a mistake in Python code that registers nodes.
"""

from __future__ import annotations

import difflib
import reprlib
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

SHOWN_CHARS = 60  # the most characters of a user's value quoted in a message


def shorten(text: str, limit: int = SHOWN_CHARS) -> str:
    """``text`` cut to ``limit`` characters, marked with '...' when cut."""
    return text if len(text) <= limit else text[: max(limit - 3, 1)] + "..."


_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxstring, _REPR.maxother = 3, SHOWN_CHARS, SHOWN_CHARS
_REPR.maxlist = _REPR.maxtuple = _REPR.maxdict = _REPR.maxset = 4


def brief(value: Any) -> str:
    """A short repr of a user's value for a message: never the whole of a big (or alias-expanded) value."""
    try:
        return shorten(_REPR.repr(value), 2 * SHOWN_CHARS)
    except ValueError:  # an int too long to print
        return f"<an integer of about {value.bit_length() * 0.30103:.0f} digits>" if isinstance(value, int) else "<value>"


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
        # the last guard against a huge key or value in the printed line (callers already shorten values)
        text = f"{where}: {self.severity}: {shorten(self.pointer or '/', 200)}: {shorten(self.message, 1000)}"
        return f"{text} ({shorten(self.hint, 500)})" if self.hint else text

    def sort_key(self) -> tuple:
        """Order by file, position, pointer, message."""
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
    choices = sorted(set(map(str, choices)))
    close = difflib.get_close_matches(str(word)[:200], choices, n=1, cutoff=0.6)
    if close:
        return f"did you mean '{close[0]}'?"
    if not choices:
        return ""
    shown = ", ".join(choices[:8]) + (", ..." if len(choices) > 8 else "")
    return f"known: {shown}"
