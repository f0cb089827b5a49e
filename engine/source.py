"""Read a YAML file into plain data plus a side table of positions.

The data stays clean (dicts, lists, scalars); ``Positions.of(pointer)`` answers where a value (or a
mapping key) is. Syntax errors, duplicate keys and bad encodings come back as ``ConfigError``s.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from .errors import ConfigError, ConfigErrors


def pointer_join(base: str, part: str | int) -> str:
    """Append one reference token to a JSON Pointer (RFC 6901 escaping)."""
    token = str(part).replace("~", "~0").replace("/", "~1")
    return f"{base}/{token}"


def pointer_parts(pointer: str) -> list[str]:
    """Split a JSON Pointer into unescaped tokens."""
    if not pointer:
        return []
    return [p.replace("~1", "/").replace("~0", "~") for p in pointer.split("/")[1:]]


@dataclass
class Positions:
    """1-based (line, column) of every value and mapping key, by JSON Pointer."""

    file: str
    values: dict[str, tuple[int, int]] = field(default_factory=dict)
    keys: dict[str, tuple[int, int]] = field(default_factory=dict)

    def of(self, pointer: str, key: bool = False) -> tuple[int, int]:
        """Position of the value at ``pointer`` (or of its key), falling back to the nearest parent."""
        table = self.keys if key else self.values
        probe = pointer
        while True:
            if probe in table:
                return table[probe]
            if probe in self.values:
                return self.values[probe]
            if not probe:
                return (1, 1)
            probe = probe.rsplit("/", 1)[0]

    def error(self, pointer: str, message: str, hint: str = "", key: bool = False,
              severity: str = "error") -> ConfigError:
        line, column = self.of(pointer, key=key)
        return ConfigError(self.file, line, column, pointer, message, hint, severity)


@dataclass
class Document:
    """A file's data with its positions."""

    path: Path
    data: Any
    positions: Positions

    @property
    def name(self) -> str:
        return self.positions.file

    def error(self, pointer: str, message: str, hint: str = "", key: bool = False,
              severity: str = "error") -> ConfigError:
        return self.positions.error(pointer, message, hint, key=key, severity=severity)


_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml when available: about 10x faster


def _mark(node: yaml.Node) -> tuple[int, int]:
    return node.start_mark.line + 1, node.start_mark.column + 1


def _walk(node: yaml.Node, pointer: str, positions: Positions, errors: list[ConfigError],
          seen: set[int]) -> None:
    positions.values.setdefault(pointer, _mark(node))
    if id(node) in seen:  # an alias: already walked at its anchor
        return
    seen.add(id(node))
    if isinstance(node, yaml.MappingNode):
        first: dict[Any, tuple[int, int]] = {}
        for key_node, value_node in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = key_node.value if isinstance(key_node, yaml.ScalarNode) else str(key_node.value)
            child = pointer_join(pointer, key)
            if key in first:
                line, col = _mark(key_node)
                errors.append(ConfigError(
                    positions.file, line, col, child,
                    f"duplicate key '{key}' (first defined at line {first[key][0]})",
                    "remove one of them; YAML keeps only the last"))
                continue
            first[key] = _mark(key_node)
            positions.keys[child] = _mark(key_node)
            _walk(value_node, child, positions, errors, seen)
    elif isinstance(node, yaml.SequenceNode):
        for index, item in enumerate(node.value):
            _walk(item, pointer_join(pointer, index), positions, errors, seen)


def parse(text: str, name: str, loader_class: type = _Loader) -> tuple[Any, Positions]:
    """Parse YAML text; raise ``ConfigErrors`` for syntax errors or duplicate keys.

    libyaml parses; a syntax error is re-read with PyYAML's own parser, whose messages say more.
    """
    positions = Positions(name)
    errors: list[ConfigError] = []
    loader = loader_class(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None, positions
        _walk(node, "", positions, errors, set())
        data = loader.construct_document(node)
    except yaml.MarkedYAMLError as exc:
        if loader_class is not yaml.SafeLoader:
            loader.dispose()
            return parse(text, name, yaml.SafeLoader)
        mark = exc.problem_mark or exc.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (0, 0)
        problem = exc.problem or exc.context or "invalid YAML"
        raise ConfigErrors([ConfigError(name, line, col, "", f"YAML syntax error: {problem}",
                                        "check the indentation and quoting here")]) from None
    finally:
        loader.dispose()
    if errors:
        raise ConfigErrors(errors)
    return data, positions


def read(path: str | Path) -> Document:
    """Read one YAML file (UTF-8) into a ``Document``; raise ``ConfigErrors`` on any problem."""
    path = Path(path)
    name = str(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise ConfigErrors([ConfigError(name, 0, 0, "", f"cannot read file: {exc.strerror}",
                                        "check the path")]) from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        before = raw[: exc.start]
        line = before.count(b"\n") + 1
        column = exc.start - (before.rfind(b"\n") + 1) + 1
        raise ConfigErrors([ConfigError(
            name, line, column, "", f"file is not UTF-8 (byte 0x{raw[exc.start]:02x})",
            "save the file as UTF-8")]) from None
    data, positions = parse(text, name)
    return Document(path, data, positions)
