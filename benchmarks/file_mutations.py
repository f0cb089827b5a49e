"""Fuzzed inputs for the loaders: seeded mutations of every shipped YAML file, and hostile specials.

Shared by tests/test_fuzz.py (a bounded sample, in CI) and benchmarks/bench_fuzz.py (10,000+ inputs).
``check(case, folder)`` writes one input and loads it the way ``bt-action validate`` does (then builds a
tree, or loads a domain, that validated); the contract is that it returns errors every one of which is
located (``FILE:LINE:COL``, or only ``FILE`` for a problem with the file itself), or nothing, and never
raises, within ``SECONDS`` and ``MEGABYTES`` (the bounds the limits in engine/config/source.py give).
"""

from __future__ import annotations

import os
import random
import time
import tracemalloc
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import yaml

from engine.config.source import MAX_DEPTH, MAX_FILE_BYTES
from engine.errors import ConfigError, ConfigErrors

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = sorted([*ROOT.glob("trees/*.yaml"), *ROOT.glob("trees/prompts/*.yaml"), *ROOT.glob("domains/*/*.yaml")])
SECONDS = 10.0   # the most one input may take to load (measured worst, a 1 MiB file of errors: about 3 s)
MEGABYTES = 512  # the most Python memory one input may allocate (traced for the specials)
FILE_LEVEL = ("cannot read file", "file is larger than", "a folder without")  # errors about the file itself

HOSTILE_LINES = [
    "1: x", "~: x", "yes: x", "1.5: x", "? [a, b]\n: x", "n: 2001-13-45", "n: !!float abc", "n: !!binary aGk=",
    "n: !python/object:os.system x", "n: !!set {a, b}", "n: " + "9" * 4301, "n: " + "9" * 4300, "n: 1e999",
    "n: -.inf", "n: .nan", "n: 0x" + "f" * 500, "a: &a [x, x]", "b: *a", "b: *undefined", "<<: *a", "<<: [1, 2]",
    "n: &r [*r]", "n: " + "[" * 70 + "]" * 70, "n: \"\\0\\x1b\"", "n: '" + "x" * 5000 + "'", "prompts: /dev/zero",
    "prompts: " + "p" * 300 + ".yaml", "prompts: ../../../../etc/passwd", "prompts: \"a\\0b.yaml\"",
    "prompts: prompts", "domain: /dev/zero", "domain: " + "d" * 300, "---", "--- !!map", "%YAML 1.1", "...",
    "  - \t", "'unclosed", "{{ x }}: y", "text: \"{{ ''.__class__ }}\"", "type: subtree\nref: root",
]
CONTROL = [bytes([b]) for b in [*range(0, 9), 11, 12, *range(14, 32), 127]] + ["\u2028".encode(), b"\xef\xbb\xbf",
                                                                                b"\xff", b"\xc3"]


@dataclass
class Case:
    """One input: the bytes of a file written at ``relpath`` in a fresh folder (or a special ``setup``)."""

    name: str
    relpath: str
    data: bytes = b""
    setup: Callable[[Path], None] | None = None


def _lines(text: str) -> list[str]:
    return text.split("\n")


def _structural(rng: random.Random, text: str) -> str:
    """Parse, change one value deep inside (type, key, deletion, duplication), dump again."""
    data = yaml.safe_load(text)
    path, node = [], data
    while isinstance(node, (dict, list)) and node and rng.random() < 0.8:
        key = rng.choice(list(node)) if isinstance(node, dict) else rng.randrange(len(node))
        path.append((node, key))
        node = node[key]
    if not path:
        return text
    parent, key = path[-1]
    choice = rng.randrange(7)
    if choice == 0:
        del parent[key]
    elif choice == 1:
        parent[key] = rng.choice([None, 0, -1, 10 ** 6, 1.5, True, "", "x" * 300, [], {}, [1, "a"], {"a": None}])
    elif choice == 2 and isinstance(parent, dict):
        parent[rng.choice(["", "type", "name", "children", "x" + str(key), str(key).upper()])] = parent.pop(key)
    elif choice == 3:
        parent[key] = [node, node] if rng.random() < 0.5 else {"nested": node}
    elif choice == 4 and isinstance(parent, list):
        parent.insert(rng.randrange(len(parent) + 1), node)
    elif choice == 5 and isinstance(node, str):
        parent[key] = rng.choice([node[: len(node) // 2], node * 3, node.upper(), "{{ " + node + " }}", node + "(1)"])
    else:
        parent[key] = rng.choice(list(data.values())) if isinstance(data, dict) else None
    return yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=1000)


def mutate(rng: random.Random, text: str) -> bytes:
    """One seeded mutation of a file's text: bytes, lines, hostile lines, or the parsed structure."""
    kind = rng.randrange(8)
    raw = text.encode("utf-8")
    at = rng.randrange(len(raw) + 1)
    if kind == 0:  # a byte flipped, inserted or removed
        byte = rng.choice(CONTROL + [bytes([rng.randrange(256)]), b":", b"-", b" ", b"\n", b"'", b'"', b"{", b"&", b"*"])
        return raw[:at] + byte + raw[at + rng.randrange(2):]
    if kind == 1:  # cut short, or a span removed or repeated
        end = min(len(raw), at + rng.randrange(1, 400))
        return rng.choice([raw[:at], raw[:at] + raw[end:], raw[:end] + raw[at:end] + raw[end:]])
    lines = _lines(text)
    line = rng.randrange(len(lines))
    if kind == 2:  # a line deleted, repeated, moved or re-indented
        moved = lines.pop(line)
        lines.insert(rng.randrange(len(lines) + 1), rng.choice([moved, " " + moved, moved.lstrip(), moved * 2]))
        if rng.random() < 0.5:
            lines.insert(line, moved)
    elif kind in (3, 4):  # a hostile line, at the indentation of its neighbour
        indent = lines[line][: len(lines[line]) - len(lines[line].lstrip())]
        lines.insert(line, "\n".join(indent + part for part in rng.choice(HOSTILE_LINES).split("\n")))
    elif kind == 5:  # a value replaced by a hostile scalar
        head, sep, _ = lines[line].partition(": ")
        lines[line] = head + (sep or ": ") + rng.choice(["~", "yes", "-1", "1e999", "[]", "{}", "*a", "&a x",
                                                         "!!str", "'", "\"\\u0000\"", "9" * 5000, "{{ x"])
    else:
        try:
            return _structural(rng, text).encode("utf-8")
        except Exception:  # noqa: BLE001 - PyYAML cannot read this text: mutate its bytes instead
            return raw[:at] + b"\n" + raw[at:]
    return "\n".join(lines).encode("utf-8")


def _relpath(path: Path) -> str:
    """Where a mutated copy of a shipped file goes in its folder: trees keep their prompts beside them."""
    rel = path.relative_to(ROOT)
    return f"prompts/{rel.name}" if rel.parts[:2] == ("trees", "prompts") else rel.name


def mutations(count: int, seed: int = 0) -> Iterator[Case]:
    """``count`` mutated copies of the shipped files, in turn, from a seeded generator."""
    rng = random.Random(seed)
    texts = [(path, path.read_text(encoding="utf-8")) for path in SHIPPED]
    for index in range(count):
        path, text = texts[index % len(texts)]
        data = mutate(rng, text)
        for _ in range(rng.choice([0, 0, 1, 2])):  # sometimes several mutations at once
            data = mutate(rng, data.decode("utf-8", "replace"))
        yield Case(f"{path.relative_to(ROOT)}#{index}", _relpath(path), data)


def _bomb(levels: int, width: int = 9) -> bytes:
    lines = ["tree: bomb", f"l0: &l0 [{', '.join(['x'] * width)}]"]
    lines += [f"l{i}: &l{i} [{', '.join([f'*l{i - 1}'] * width)}]" for i in range(1, levels)]
    return ("\n".join(lines) + f"\nroot: *l{levels - 1}\n").encode()


def _nested_nodes(depth: int) -> bytes:
    text = "{type: say, text: hi}"
    for _ in range(depth):
        text = "{type: sequence, children: [%s]}" % text
    return f"tree: deep\nroot: {text}\n".encode()


def specials(big: bool = True) -> list[Case]:
    """Hostile inputs: alias bombs, recursion, deep nesting, control bytes, huge numbers and strings,
    special files. ``big=False`` leaves out the inputs near the size limits (seconds each)."""
    tree = (ROOT / "trees/bt_action.yaml").read_text(encoding="utf-8")
    cases = [Case(f"bomb-{n}-levels", "t.yaml", _bomb(n)) for n in range(1, 10)]
    cases += [Case("bomb-wide", "t.yaml", _bomb(2, 320)), Case("merge-bomb", "t.yaml", b"tree: m\na: &a {x: 1}\n"
               + b"".join(b"b%d: &b%d {<<: [%s]}\n" % (i, i, b"*a" if i == 0 else b", ".join([b"*b%d" % (i - 1)] * 9))
                          for i in range(8)) + b"root: *b7\n")]
    cases += [Case("recursive-alias", "t.yaml", b"tree: r\nroot: &n {type: sequence, children: [*n]}\n"),
              Case("recursive-mapping", "t.yaml", b"tree: r\nroot: &n {type: sequence, self: *n}\n")]
    for depth in (MAX_DEPTH - 2, MAX_DEPTH, MAX_DEPTH + 1, 1001, 20000):
        cases.append(Case(f"flow-depth-{depth}", "t.yaml", b"tree: d\nroot: " + b"[" * depth + b"]" * depth + b"\n"))
        cases.append(Case(f"block-depth-{depth}", "t.yaml", b"tree: d\n" + b"".join(
            b" " * i + b"k:\n" for i in range(min(depth, 3000))) + b" " * min(depth, 3000) + b"x: 1\n"))
    cases += [Case(f"nested-nodes-{n}", "t.yaml", _nested_nodes(n)) for n in (10, 30, 31, 32, 200, 1000)]
    cases += [Case(f"control-{byte!r}", "t.yaml", tree[:300].encode() + byte + tree[300:].encode())
              for byte in CONTROL]
    cases += [Case(f"key-{key}", "t.yaml", f"tree: k\nroot: {{type: say, text: hi}}\n{key}: x\n".encode())
              for key in ("1", "~", "yes", "1.5", "2001-01-01", "[a]", "{a: 1}", "!!binary aGk=")]
    for value in ("2001-13-45", "!!float abc", "9" * 4301, "-" + "9" * 4301, "!!int 0x" + "f" * 4000, "!!timestamp x",
                  "1e999", "!!python/name:os.system", "!!binary ====", "\"\\ud800\"", "'" + "x" * 500_000 + "'"):
        cases.append(Case(f"value-{value[:20]}", "t.yaml", f"tree: v\nroot: {{type: say, text: {value}}}\n".encode()))
    for prompts in ("/dev/zero", "/dev/urandom", "fifo.yaml", "dir.yaml", "loop.yaml", "/proc/self/environ",
                    "../../../../etc/passwd", "p" * 300 + ".yaml", "a\\0b.yaml", "zero.yaml", "x/" * 2000 + "p.yaml"):
        cases.append(Case(f"prompts-{prompts[:24]}", "t.yaml", f"tree: p\nprompts: \"{prompts}\"\nroot: "
                          "{type: say, text: hi}\n".encode(), _make_specials))
    for target in ("fifo.yaml", "zero.yaml", "dir.yaml", "loop.yaml", "dangling.yaml", "empty.yaml", "bom.yaml",
                   "utf16.yaml", "big.yaml"):
        cases.append(Case(f"file-{target}", target, setup=_make_specials))
    if big:
        cases += [Case("many-keys", "t.yaml", b"tree: k\nroot: {type: say, text: hi}\n"
                       + b"".join(b"k%d: %d\n" % (i, i) for i in range(49_000))),
                  Case("long-list", "t.yaml", b"tree: k\nroot: {type: say, text: hi}\nblackboard: {x: {default: ["
                       + b", ".join(b"%d" % i for i in range(99_000)) + b"]}}\n"),
                  Case("too-many-values", "t.yaml", b"tree: k\nx: [" + b", ".join([b"1"] * 100_001) + b"]\n"),
                  Case("domain-many-items", "domain.yaml", (ROOT / "domains/kitchen/domain.yaml").read_bytes().replace(
                      b"items:\n", b"items:\n" + b"".join(b"  thing%d: {kind: 7}\n" % i for i in range(24_000)), 1))]
    return cases


def _make_specials(folder: Path) -> None:
    """Special files in ``folder``: a FIFO, device links, a folder, a symlink loop, odd encodings, a big file."""
    os.mkfifo(folder / "fifo.yaml")
    (folder / "zero.yaml").symlink_to("/dev/zero")
    (folder / "dir.yaml").mkdir()
    (folder / "loop.yaml").symlink_to(folder / "loop.yaml")
    (folder / "dangling.yaml").symlink_to(folder / "nowhere.yaml")
    (folder / "empty.yaml").write_bytes(b"")
    (folder / "bom.yaml").write_bytes(b"\xef\xbb\xbftree: b\nroot: {type: say, text: hi}\n")
    (folder / "utf16.yaml").write_bytes("tree: u\nroot: {type: say, text: hi}\n".encode("utf-16"))
    with (folder / "big.yaml").open("wb") as file:
        file.truncate(MAX_FILE_BYTES + 1)


@dataclass
class Outcome:
    """What one input did: ``errors`` (None when it raised), ``problem`` (a traceback or an unlocated error)."""

    case: Case
    errors: list[ConfigError] | None
    seconds: float
    megabytes: float | None = None
    problem: str = ""


def _load(path: Path) -> list[ConfigError]:
    """Load one file as ``validate`` does; a tree or domain that validates is also built or loaded."""
    from engine.config.load import check_file, detect_kind, load_and_build
    from engine.config.source import read
    from engine.domain import load_domain

    errors = check_file(path)
    if not any(e.severity == "error" for e in errors):
        kind = detect_kind(read(path))
        try:
            if kind == "tree":
                load_and_build(path)
            elif kind == "domain":
                load_domain(path)
        except ConfigErrors as exc:
            return list(exc)
    return errors


def check(case: Case, folder: Path, trace_memory: bool = False) -> Outcome:
    """Write ``case`` into the empty ``folder`` and load it; the outcome says whether it kept the contract."""
    import traceback

    (folder / "prompts").mkdir()
    for shipped in (ROOT / "trees/prompts").glob("*.yaml"):  # the trees' prompts, unless the case replaces one
        (folder / "prompts" / shipped.name).symlink_to(shipped)
    target = folder / case.relpath
    if case.setup:
        case.setup(folder)
    if case.data or not case.setup:
        if target.is_symlink():
            target.unlink()
        target.write_bytes(case.data)
    if case.relpath.startswith("prompts/"):  # a prompt file is checked alone and through its tree
        (folder / "tree.yaml").write_bytes((ROOT / "trees" / Path(case.relpath).name).read_bytes())
    paths = [target, *([folder / "tree.yaml"] * case.relpath.startswith("prompts/"))]
    started = time.perf_counter()
    try:
        errors = [e for p in paths for e in _load(p)]
        problem = next((f"unlocated: {e}" for e in errors if e.line < 1 and not e.message.startswith(FILE_LEVEL)), "")
    except Exception:  # noqa: BLE001 - the contract under test: nothing but located errors
        errors, problem = None, traceback.format_exc()
    seconds = time.perf_counter() - started
    megabytes = None
    if trace_memory and errors is not None:  # again, traced (tracing is several times slower: not timed)
        tracemalloc.start()
        for p in paths:
            _load(p)
        megabytes = tracemalloc.get_traced_memory()[1] / 2 ** 20
        tracemalloc.stop()
    return Outcome(case, errors, seconds, megabytes, problem)
