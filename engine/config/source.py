"""Read a YAML file into plain data plus a side table of positions.

The data stays clean (dicts, lists, scalars); ``Positions.of(pointer)`` answers where a value (or a
mapping key) is. Syntax errors, duplicate keys, bad encodings and anything over a limit come back as
``ConfigError``s; no input makes this module raise anything else, hang or use unbounded memory.

Limits (docs/authoring.md, "Limits"): only regular files of at most ``MAX_FILE_BYTES`` are read; YAML
nests at most ``MAX_DEPTH`` levels; a document holds at most ``MAX_VALUES`` values, counted with every
alias expanded (so an alias bomb is refused before anything walks it); recursive aliases, control
characters, non-text keys and values that are not text, numbers, booleans, null, lists or mappings
(dates, ``!!binary``, ``!!set``, custom tags) are errors.
"""

from __future__ import annotations

import os
import re
import stat
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from ..errors import ConfigError, ConfigErrors, brief, shorten

MAX_FILE_BYTES = 1 << 20  # 1 MiB; the largest shipped file is 40 KB
MAX_DEPTH = 64            # nesting levels of lists and mappings; shipped files reach 12
MAX_VALUES = 100_000      # keys and values with aliases expanded; shipped files hold at most 2,500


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
        """A ``ConfigError`` located at ``pointer`` (at its key when ``key``)."""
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
        """The file the document was read from."""
        return self.positions.file

    def error(self, pointer: str, message: str, hint: str = "", key: bool = False,
              severity: str = "error") -> ConfigError:
        """A ``ConfigError`` located at ``pointer`` in this document (at its key when ``key``)."""
        return self.positions.error(pointer, message, hint, key=key, severity=severity)


_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml when available: about 10x faster

_YAML = "tag:yaml.org,2002:"
_PLAIN_TAGS = {_YAML + t for t in ("str", "int", "float", "bool", "null", "seq", "map")}
_MAX_INT_BITS = 14_284  # 10 ** 4300: Python refuses to print a longer integer
_NON_PRINTABLE = re.compile("[^\x09\x0A\x0D\x20-\x7E\x85\xA0-\uD7FF\uE000-\uFFFD\U00010000-\U0010FFFF]")


def _mark(node: yaml.Node | yaml.Event) -> tuple[int, int]:
    mark = node.start_mark
    assert mark is not None  # what the loader made carries its place
    return mark.line + 1, mark.column + 1


_READS_AS = {"int": "a whole number", "float": "a number", "bool": "true/false", "null": "null",
             "timestamp": "a date"}


def _tag_name(tag: str) -> str:
    return "!!" + tag[len(_YAML):] if tag.startswith(_YAML) else tag


def _reads_as(tag: str) -> str:
    return _READS_AS.get(tag[len(_YAML):], _tag_name(tag)) if tag.startswith(_YAML) else shorten(tag)


def _value_error(node: yaml.Node, loader: Any) -> str | None:
    """Why a node is not plain JSON-like data (a text, number, boolean, null, list or mapping), or None."""
    if node.tag not in _PLAIN_TAGS:
        if node.tag == _YAML + "timestamp":
            return f"{brief(node.value)} reads as a date, which no bt-action file holds"
        return f"YAML tag {shorten(_tag_name(node.tag))} is not supported here (text, numbers, true/false, " \
               "null, lists and mappings are)"
    if isinstance(node, yaml.ScalarNode):
        try:
            value = loader.construct_object(node)  # cached: construct_document reuses it
        except (ValueError, OverflowError, yaml.YAMLError) as exc:
            detail = exc.problem if isinstance(exc, yaml.MarkedYAMLError) else str(exc).split(":")[0]
            return f"cannot read {brief(node.value)} as {_tag_name(node.tag)}: {detail}"
        if isinstance(value, int) and value.bit_length() > _MAX_INT_BITS:  # 0xfff...: fine to read, not to print
            return f"{brief(node.value)} is a number of more than 4,300 digits"
    return None


def _walk(node: yaml.Node, pointer: str, positions: Positions, errors: list[ConfigError],
          seen: set[int], loader: Any) -> None:
    positions.values.setdefault(pointer, _mark(node))
    if id(node) in seen:  # an alias: already walked at its anchor
        return
    seen.add(id(node))
    problem = _value_error(node, loader)
    if problem:
        errors.append(ConfigError(positions.file, *_mark(node), pointer, problem,
                                  "quote it to make it text" if isinstance(node, yaml.ScalarNode) else ""))
        return
    if isinstance(node, yaml.MappingNode):
        first: dict[Any, tuple[int, int]] = {}
        for key_node, value_node in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            if not isinstance(key_node, yaml.ScalarNode):
                errors.append(ConfigError(positions.file, *_mark(key_node), pointer,
                                          "a key is a list or mapping here", "keys are text"))
                continue
            if key_node.tag != _YAML + "str":
                errors.append(ConfigError(positions.file, *_mark(key_node), pointer_join(pointer, key_node.value),
                                          f"key {brief(key_node.value)} reads as {_reads_as(key_node.tag)}, "
                                          "not text", "keys are text: quote it"))
                continue
            key = key_node.value
            child = pointer_join(pointer, key)
            if key in first:
                line, col = _mark(key_node)
                errors.append(ConfigError(
                    positions.file, line, col, child,
                    f"duplicate key '{shorten(key)}' (first defined at line {first[key][0]})",
                    "remove one of them; YAML keeps only the last"))
                continue
            first[key] = _mark(key_node)
            positions.keys[child] = _mark(key_node)
            _walk(value_node, child, positions, errors, seen, loader)
    elif isinstance(node, yaml.SequenceNode):
        for index, item in enumerate(node.value):
            _walk(item, pointer_join(pointer, index), positions, errors, seen, loader)


def _located(name: str, line: int, column: int, message: str, hint: str = "") -> ConfigErrors:
    return ConfigErrors([ConfigError(name, line, column, "", message, hint)])


def _check_printable(text: str, name: str) -> None:
    """Control characters (NUL, ESC, ...) are not YAML: say where the first one is."""
    found = _NON_PRINTABLE.search(text)
    if found:
        at = found.start()
        line, column = text.count("\n", 0, at) + 1, at - (text.rfind("\n", 0, at) + 1) + 1
        raise _located(name, line, column, f"control character U+{ord(found.group()):04X} is not allowed in YAML",
                       "remove it; inside double quotes an escape such as \\t is fine")


def _scan(loader: Any, name: str) -> None:
    """Check depth, expanded size and recursive aliases on the event stream, before anything is built.

    Each value counts 1; an alias counts as many values as its anchor holds, so the count is the size
    of the data as anything that walks it sees it.
    """
    count = 0
    open_: list[tuple[int, str | None]] = []  # per open list or mapping: count at its start, its anchor
    sizes: dict[str, int | None] = {}         # anchor -> values it holds (None while still open)
    while loader.check_event():
        event = loader.get_event()
        if isinstance(event, yaml.AliasEvent):
            anchor = event.anchor
            assert anchor is not None  # an alias names its anchor
            size = sizes.get(anchor, 0)
            if size is None:
                raise _located(name, *_mark(event), f"alias *{shorten(anchor)} is inside its own anchor "
                               "(a recursive structure)", "copy the value instead")
            count += size
            if count > MAX_VALUES:
                raise _located(name, *_mark(event), f"aliases expand this file to more than {MAX_VALUES:,} values "
                               f"(*{shorten(anchor)} alone adds {size:,})", "write the values out, or use "
                               "fewer aliases of big anchors")
        elif isinstance(event, (yaml.ScalarEvent, yaml.CollectionStartEvent)):
            count += 1
            if isinstance(event, yaml.CollectionStartEvent):
                if len(open_) >= MAX_DEPTH:
                    raise _located(name, *_mark(event), f"lists and mappings nest more than {MAX_DEPTH} levels "
                                   "deep here", "flatten the structure")
                open_.append((count - 1, event.anchor))
                if event.anchor:
                    sizes[event.anchor] = None
            elif event.anchor:
                sizes[event.anchor] = 1
            if count > MAX_VALUES:
                raise _located(name, *_mark(event), f"the file holds more than {MAX_VALUES:,} values",
                               "split it into smaller files")
        elif isinstance(event, yaml.CollectionEndEvent):
            start, anchor = open_.pop()
            if anchor:
                sizes[anchor] = count - start


def parse(text: str, name: str, loader_class: type = _Loader) -> tuple[Any, Positions]:
    """Parse YAML text; raise ``ConfigErrors`` for syntax errors, duplicate keys or anything over a limit.

    libyaml parses; a syntax error is re-read with PyYAML's own parser, whose messages say more.
    """
    _check_printable(text, name)
    positions = Positions(name)
    errors: list[ConfigError] = []
    loader = loader_class(text)
    try:
        _scan(loader, name)
        loader.dispose()
        loader = loader_class(text)
        node = loader.get_single_node()
        if node is None:
            return None, positions
        _walk(node, "", positions, errors, set(), loader)
        if errors:
            raise ConfigErrors(errors)
        data = loader.construct_document(node)
    except yaml.MarkedYAMLError as exc:
        if loader_class is not yaml.SafeLoader:
            loader.dispose()
            return parse(text, name, yaml.SafeLoader)
        mark = exc.problem_mark or exc.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        problem = exc.problem or exc.context or "invalid YAML"
        raise _located(name, line, col, f"YAML syntax error: {shorten(problem, 200)}",
                       "check the indentation and quoting here") from None
    finally:
        loader.dispose()
    return data, positions


def _file_kind(mode: int) -> str:
    kinds = [(stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a character device"),
             (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket")]
    return next((kind for test, kind in kinds if test(mode)), "not a regular file")


def read_bytes(path: str | Path, limit: int = MAX_FILE_BYTES) -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes, else ``ConfigErrors`` naming the file.

    FIFOs, devices, folders and symlinks to them are refused, never opened for reading or read (checked
    before opening and again on the open descriptor, which is opened non-blocking); at most ``limit + 1``
    bytes are read. Nothing of the content is ever quoted.
    """
    name = str(path)

    def refused(message: str, hint: str = "check the path") -> ConfigErrors:
        return ConfigErrors([ConfigError(name, 0, 0, "", message, hint)])

    try:
        if not stat.S_ISREG(mode := os.stat(path).st_mode):
            raise refused(f"cannot read file: it is {_file_kind(mode)}", "give the path of a regular file")
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0))
        with os.fdopen(fd, "rb") as file:
            if not stat.S_ISREG(mode := os.fstat(file.fileno()).st_mode):
                raise refused(f"cannot read file: it is {_file_kind(mode)}", "give the path of a regular file")
            raw = file.read(limit + 1)
    except OSError as exc:
        raise refused(f"cannot read file: {exc.strerror or exc}") from None
    except ValueError:  # a NUL character in the path
        raise refused("cannot read file: the path contains a NUL character") from None
    if len(raw) > limit:
        raise refused(f"file is larger than {limit:,} bytes", "split it into smaller files")
    return raw


def read(path: str | Path) -> Document:
    """Read one YAML file (UTF-8) into a ``Document``; raise ``ConfigErrors`` on any problem."""
    path = Path(path)
    name = str(path)
    raw = read_bytes(path)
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
