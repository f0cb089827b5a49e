"""Diagrams of a checked tree: Graphviz DOT (and SVG/PNG through ``dot``) and a terminal view.

Everything here works from the ``TreeSpec`` alone, so drawing a tree needs no LLM, no prompts and no
py_trees objects. ``to_dot`` and ``to_ascii`` are pure: the same tree gives byte-identical text.

Visual vocabulary (py_trees' own, ``py_trees.display``, plus marks for what this engine adds):

==================  ===============================================================================
selector            octagon, cyan; ``(memory)`` under the name when ``memory: true``
sequence            box, orange; ``(memory)`` likewise
parallel            parallelogram, gold; its policy under the name
decorator           ellipse, ghostwhite; its type (and parameters) under the name
condition           ellipse, gray
action              rounded box, gray; ``say`` nodes show a short excerpt of their text in quotes
LLM node            lightskyblue fill (same shape as its kind: ellipse condition, rounded-box action)
                    with ``[type: prompt]`` under the name
subtree use         expanded (default): a dashed cluster ``subtree: NAME`` around a fresh copy of the
                    subtree; collapsed: one ``component`` node, wheat
status (optional)   border colour: SUCCESS green, FAILURE red, RUNNING blue, INVALID grey
==================  ===============================================================================

Siblings are drawn left to right in YAML order (their priority); where a subtree cluster lies below,
invisible clusters keep Graphviz from reordering them.

Node ids are the node paths (the ones errors and traces use). A subtree's nodes get the path of the
subtree node as prefix, exactly as ``engine.config.build`` names their behaviours, so two uses of one subtree
have distinct ids and a trace's ``{path: status}`` colours the right copy.
"""

from __future__ import annotations

import re
import shutil
import textwrap
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..config.spec import NodeSpec, TreeSpec, expand
from ..errors import EngineError
from ..registry import NodeManifest, NodeRegistry

FORMATS = ("dot", "svg", "png", "ascii")
SUFFIXES = {".dot": "dot", ".gv": "dot", ".svg": "svg", ".png": "png", ".txt": "ascii"}
STATUSES = ("SUCCESS", "FAILURE", "RUNNING", "INVALID")
STATUS_COLOURS = {"SUCCESS": "green3", "FAILURE": "red", "RUNNING": "blue", "INVALID": "gray55"}

FONT = "Helvetica"
FONT_SIZE = 10
EXCERPT = 44  # characters of a say node's text shown in its label
WRAP = 26  # characters per line of an excerpt

# category -> (shape, style, fill colour); py_trees' colours for composites and decorators
STYLES: dict[str, tuple[str, str, str]] = {
    "selector": ("octagon", "filled", "cyan"),
    "sequence": ("box", "filled", "orange"),
    "parallel": ("parallelogram", "filled", "gold"),
    "composite": ("box", "filled", "orange"),  # a plugin's own composite type
    "decorator": ("ellipse", "filled", "ghostwhite"),
    "condition": ("ellipse", "filled", "gray"),
    "action": ("box", "rounded,filled", "gray"),
    "llm condition": ("ellipse", "filled", "lightskyblue"),
    "llm action": ("box", "rounded,filled", "lightskyblue"),
    "subtree": ("component", "filled", "wheat"),
    "unknown": ("ellipse", "dashed", "white"),
}

LEGEND_COLUMNS = 3
LEGEND = (  # (category, label), drawn LEGEND_COLUMNS to a row
    ("selector", "selector\n(fallback)"),
    ("sequence", "sequence"),
    ("parallel", "parallel"),
    ("decorator", "decorator"),
    ("condition", "condition"),
    ("action", "action"),
    ("llm condition", "LLM condition\n[type: prompt]"),
    ("llm action", "LLM action\n[type: prompt]"),
    ("subtree", "subtree\n(collapsed)"),
)

ASCII_SYMBOLS = {"sequence": "[-]", "sequence_memory": "{-}", "selector": "[o]", "selector_memory": "{o}",
                 "parallel": "/_/", "composite": "[?]", "decorator": "-^-", "leaf": "-->", "subtree": "-S-"}


# --------------------------------------------------------------------------------------------------
# The expanded view both renderers walk


@dataclass
class _View:
    """One drawable node: a spec, what it is, and (for an expanded subtree use) the instance it holds."""

    spec: NodeSpec
    manifest: NodeManifest | None
    children: list[_View] = field(default_factory=list)
    expanded: bool = False  # a subtree use drawn as a cluster around its instance (children[0])
    note: str = ""  # why a subtree use could not be expanded

    @property
    def kind(self) -> str:
        return self.manifest.kind if self.manifest else "unknown"


def _view(spec: NodeSpec, tree: TreeSpec, registry: NodeRegistry, collapse: bool, stack: tuple[str, ...]) -> _View:
    manifest = registry.get(spec.type)
    view = _View(spec, manifest)
    if spec.type == "subtree" and (manifest is None or manifest.kind == "subtree"):
        ref = str(spec.params.get("ref", ""))
        instance = expand(tree, spec)
        if instance is None:
            view.note = f"undefined subtree '{ref}'"
        elif ref in stack:
            view.note = "recursive: " + " -> ".join([*stack[stack.index(ref):], ref])
        elif not collapse:
            view.children = [_view(instance, tree, registry, collapse, (*stack, ref))]
            view.expanded = True
        return view
    view.children = [_view(child, tree, registry, collapse, stack) for child in spec.children]
    return view


def _views(tree: TreeSpec, registry: NodeRegistry, collapse: bool) -> _View:
    return _view(tree.root, tree, registry, collapse, ())


# --------------------------------------------------------------------------------------------------
# Labels


def _category(view: _View) -> str:
    kind, manifest = view.kind, view.manifest
    if kind == "composite":
        return view.spec.type if view.spec.type in ("selector", "sequence", "parallel") else "composite"
    if kind in ("condition", "action"):
        return f"llm {kind}" if manifest.llm else kind
    return kind  # decorator, subtree, unknown


def _scalar(value: Any) -> str:
    if isinstance(value, bool):
        return str(value).lower()
    if value is None:
        return "null"
    return str(value)


def _excerpt(text: str, limit: int = EXCERPT) -> str:
    """The start of a text on one line; a Jinja2 tag is kept whole or left out, never cut in half."""
    text = " ".join(str(text).split())
    if len(text) <= limit:
        return text
    cut = text[:limit - 3]
    opened = max(cut.rfind("{{"), cut.rfind("{%"), cut.rfind("{#"))
    if opened > max(cut.rfind("}}"), cut.rfind("%}"), cut.rfind("#}")):
        cut = cut[:opened]
    return cut.rstrip() + "..."


def _prompt(view: _View) -> str | None:
    manifest, params = view.manifest, view.spec.params
    if manifest is None:
        return None
    for param in manifest.prompt_params or ("prompt",):
        if param in params:
            return _scalar(params[param])
    return None


def _detail(view: _View) -> list[str]:
    """Lines under the name: what the node is and the parameter that matters most."""
    spec, manifest, kind = view.spec, view.manifest, view.kind
    params = spec.params
    if manifest is None:
        return [f"[unknown type: {spec.type}]"]
    if kind == "subtree":
        lines = [f"[subtree: {_scalar(params.get('ref', '?'))}]"]
        return lines + ([f"({view.note})"] if view.note else [])
    if kind == "composite":
        lines = []
        if spec.type == "parallel":
            policy = _scalar(params.get("policy", "success_on_all"))
            lines.append(policy + (", synchronised" if params.get("synchronise") else ""))
        if params.get("memory"):
            lines.append("(memory)")
        if spec.type not in ("selector", "sequence", "parallel"):
            lines.insert(0, f"[{spec.type}]")  # a plugin's composite: say which
        return lines
    if kind == "decorator":
        args = ", ".join(f"{k}={_scalar(v)}" for k, v in params.items())
        return [f"[{spec.type}{': ' + args if args else ''}]"] if spec.name != spec.type or args else []
    if manifest.llm:
        prompt = _prompt(view)
        return [f"[{spec.type}: {prompt}]" if prompt else f"[{spec.type}]"]
    if spec.type == "say":
        text = _excerpt(params.get("text", ""))
        return textwrap.wrap(f"\u201c{text}\u201d", WRAP, break_long_words=True, break_on_hyphens=False) or ['""']
    if spec.type == "check_key":
        op = _scalar(params.get("op", "=="))
        return [f"[{params.get('key', '?')} {op} {_scalar(params.get('value'))}]"]
    key = next((params[p] for p in ("key", "plan", "task") if p in params), None)
    if key is not None:
        return [f"[{spec.type}: {_scalar(key)}]"]
    return [f"[{spec.type}]"] if spec.name != spec.type else []


def _label_lines(view: _View) -> list[str]:
    return [view.spec.name, *_detail(view)]


# --------------------------------------------------------------------------------------------------
# DOT

_BAD_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f]")


def quote(text: str) -> str:
    """A DOT double-quoted string whose *label* reads exactly ``text`` (newlines become line breaks).

    Backslashes are doubled (so ``\\N`` or ``\\l`` in a tree's text is not a Graphviz escape), quotes
    are escaped, control characters dropped; braces, ``<`` and ``|`` need nothing in a quoted
    non-record label.
    """
    text = _BAD_CONTROL.sub("", str(text).replace("\r\n", "\n").replace("\t", " "))
    text = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    return f'"{text}"'


def _quote_id(text: str) -> str:
    """A DOT id: like a label, but a newline is kept as a literal ``\\n`` pair of characters."""
    return quote(str(text).replace("\n", " "))


def _attrs(attributes: dict[str, Any]) -> str:
    return ", ".join(f"{k}={v if isinstance(v, (int, float)) else quote(v)}" for k, v in attributes.items())


def _status_of(status: dict[str, Any] | None, path: str) -> str | None:
    if not status or path not in status:
        return None
    value = status[path]
    value = getattr(value, "value", value)  # a py_trees.common.Status
    name = str(value).upper()
    if name not in STATUSES:
        raise EngineError(f"status of '{path}': '{value}' is not one of {', '.join(STATUSES)}")
    return name


def _node_attributes(view: _View, status: dict[str, Any] | None) -> dict[str, Any]:
    category = _category(view)
    shape, style, fill = STYLES[category]
    attributes: dict[str, Any] = {"label": "\n".join(_label_lines(view)), "shape": shape, "style": style,
                                  "fillcolor": fill}
    if view.spec.description:
        attributes["tooltip"] = view.spec.description
    state = _status_of(status, view.spec.path)
    if state:
        attributes["color"] = STATUS_COLOURS[state]
        attributes["penwidth"] = 3
    return attributes


def _has_cluster(view: _View) -> bool:
    return view.expanded or any(_has_cluster(c) for c in view.children)


def _emit(view: _View, status, out: list[str], edges: list[tuple[str, str]], depth: int, seen: set[str]) -> str:
    """Write ``view``'s node statements (clusters nested) and collect its edges; return its node id."""
    pad = "  " * depth
    if view.expanded:
        inner = view.children[0]
        spec = view.spec
        ref = _scalar(spec.params.get("ref", "?"))
        cluster: dict[str, Any] = {"label": f"{spec.name}  [subtree: {ref}]", "style": "rounded,dashed,filled",
                                   "fillcolor": "#fbfbf4", "color": "gray45", "labeljust": "l",
                                   "fontsize": FONT_SIZE}
        if spec.description:
            cluster["tooltip"] = spec.description
        state = _status_of(status, spec.path)
        if state:
            cluster.update(color=STATUS_COLOURS[state], penwidth=3)
        out.append(f"{pad}subgraph {_quote_id('cluster_subtree:' + spec.path)} {{")
        out.append(f"{pad}  graph [{_attrs(cluster)}];")
        inner_id = _emit(inner, status, out, edges, depth + 1, seen)
        out.append(f"{pad}}}")
        return inner_id
    node_id = view.spec.path
    while node_id in seen:  # paths are unique in a checked tree; stay drawable if not
        node_id += "~"
    seen.add(node_id)
    out.append(f"{pad}{_quote_id(node_id)} [{_attrs(_node_attributes(view, status))}];")
    # Graphviz does not honour ``ordering=out`` around clusters. Siblings keep their YAML order (which is
    # their priority) when, wherever a subtree cluster lies below, each sibling's branch sits in an
    # invisible cluster of its own.
    wrap = len(view.children) > 1 and any(_has_cluster(child) for child in view.children)
    for child in view.children:
        slot = len(edges)  # edges in pre-order: this one before the child's own
        edges.append((node_id, ""))
        if wrap and not child.expanded:
            out.append(f"{pad}subgraph {_quote_id('cluster_order:' + child.spec.path)} {{")
            out.append(f"{pad}  graph [{_attrs({'style': 'invis', 'label': '', 'margin': 0})}];")
            child_id = _emit(child, status, out, edges, depth + 1, seen)
            out.append(f"{pad}}}")
        else:
            child_id = _emit(child, status, out, edges, depth, seen)
        edges[slot] = (node_id, child_id)
    return node_id


def _legend(out: list[str], status: dict[str, Any] | None) -> None:
    out.append('  subgraph "cluster_legend" {')
    out.append(f"    graph [{_attrs({'label': 'legend', 'style': 'rounded', 'color': 'gray70', 'fontsize': 9})}];")
    out.append(f"    node [{_attrs({'fontsize': 8, 'height': 0.25, 'margin': '0.05,0.02'})}];")
    ids = []
    for category, label in LEGEND:
        shape, style, fill = STYLES[category]
        node_id = f"legend:{category}"
        ids.append(node_id)
        out.append(f"    {_quote_id(node_id)} [{_attrs({'label': label, 'shape': shape, 'style': style, 'fillcolor': fill})}];")
    if status:
        for state in STATUSES:
            node_id = f"legend:{state}"
            ids.append(node_id)
            attributes = {"label": state, "shape": "box", "style": "rounded", "color": STATUS_COLOURS[state],
                          "penwidth": 3}
            out.append(f"    {_quote_id(node_id)} [{_attrs(attributes)}];")
    # a grid, LEGEND_COLUMNS to a row, kept in order by invisible edges
    rows = [ids[i:i + LEGEND_COLUMNS] for i in range(0, len(ids), LEGEND_COLUMNS)]
    for row in rows:
        out.append(f"    {{ rank=same; {' -> '.join(_quote_id(i) for i in row)} [style=invis]; }}")
    for upper, lower in zip(rows, rows[1:]):
        out.append(f"    {_quote_id(upper[0])} -> {_quote_id(lower[0])} [style=invis];")
    out.append("  }")


def to_dot(tree: TreeSpec, registry: NodeRegistry, *, collapse_subtrees: bool = False,
           status: dict[str, Any] | None = None, legend: bool = True) -> str:
    """DOT source of a tree: deterministic, node ids are node paths.

    Args:
        tree: a checked tree spec (``engine.config.load.load_tree``).
        registry: the registry the tree was checked with (node kinds and LLM flags).
        collapse_subtrees: draw each subtree use as one node instead of a cluster around its copy.
        status: optional ``{node path: "SUCCESS" | "FAILURE" | "RUNNING" | "INVALID"}`` (or
            ``py_trees.common.Status``) to colour node borders, e.g. with one tick's trace.
        legend: include the legend cluster.
    """
    root = _views(tree, registry, collapse_subtrees)
    title = tree.name + (f": {tree.description}" if tree.description else "")
    out = [f"digraph {_quote_id(tree.name)} {{"]
    out.append(f"  graph [{_attrs({'label': title, 'labelloc': 't', 'fontname': FONT, 'fontsize': FONT_SIZE + 2, 'rankdir': 'TB', 'ordering': 'out', 'nodesep': 0.12, 'ranksep': 0.28, 'newrank': 'true', 'compound': 'true'})}];")
    out.append(f"  node [{_attrs({'fontname': FONT, 'fontsize': FONT_SIZE, 'height': 0.3, 'margin': '0.05,0.02'})}];")
    out.append(f"  edge [{_attrs({'arrowsize': 0.5, 'color': 'gray35'})}];")
    if legend:
        _legend(out, status)
    edges: list[tuple[str, str]] = []
    _emit(root, status, out, edges, 1, set())
    out.extend(f"  {_quote_id(a)} -> {_quote_id(b)};" for a, b in edges)
    out.append("}")
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------------------------------
# ASCII


def _ascii_symbol(view: _View) -> str:
    kind, spec = view.kind, view.spec
    if kind == "composite":
        if spec.type in ("sequence", "selector"):
            return ASCII_SYMBOLS[spec.type + ("_memory" if spec.params.get("memory") else "")]
        return ASCII_SYMBOLS.get(spec.type, ASCII_SYMBOLS["composite"])
    if kind == "decorator":
        return ASCII_SYMBOLS["decorator"]
    if kind == "subtree":
        return ASCII_SYMBOLS["subtree"]
    return ASCII_SYMBOLS["leaf"]


def _ascii_marks(view: _View) -> str:
    spec, manifest, kind = view.spec, view.manifest, view.kind
    params = spec.params
    if manifest is None:
        return f" (unknown type: {spec.type})"
    if kind == "subtree":
        return f" (subtree: {_scalar(params.get('ref', '?'))}{'; ' + view.note if view.note else ''})"
    if manifest.llm:
        prompt = _prompt(view)
        return f" (llm: {prompt})" if prompt else " (llm)"
    if kind == "decorator":
        args = ", ".join(f"{k}={_scalar(v)}" for k, v in params.items())
        return f" ({spec.type}{': ' + args if args else ''})" if spec.name != spec.type or args else ""
    if spec.type == "parallel":
        return f" ({_scalar(params.get('policy', 'success_on_all'))})"
    if spec.type == "say":
        return f" \u201c{_excerpt(params.get('text', ''))}\u201d"
    return ""


def to_ascii(tree: TreeSpec, registry: NodeRegistry, *, collapse_subtrees: bool = False,
             status: dict[str, Any] | None = None) -> str:
    """A terminal view in py_trees' ``display.unicode_tree`` style, one node per line.

    ``[-]`` sequence, ``[o]`` selector (``{-}``/``{o}`` with memory), ``/_/`` parallel, ``-^-``
    decorator, ``-->`` leaf, ``-S-`` subtree use (its copy indented below unless collapsed);
    ``(llm: prompt)`` marks LLM nodes; with ``status``, ``[STATUS]`` follows a node's name.
    """
    lines: list[str] = []

    def walk(view: _View, depth: int) -> None:
        name = " ".join(view.spec.name.split())
        state = _status_of(status, view.spec.path)
        mark = f" [{state}]" if state else ""
        lines.append(f"{'    ' * depth}{_ascii_symbol(view)} {name}{mark}{_ascii_marks(view)}")
        for child in view.children:
            walk(child, depth + 1)

    walk(_views(tree, registry, collapse_subtrees), 0)
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------------------------------
# Files

_INSTALL = ("install Graphviz (Debian/Ubuntu: `apt-get install -y graphviz`, macOS: `brew install graphviz`, "
            "conda: `conda install graphviz`), or write a .dot file instead, which needs no Graphviz "
            "(render it later with `dot -Tsvg tree.dot -o tree.svg`)")


def _format(output: Path, fmt: str | None) -> str:
    if fmt is not None:
        name = fmt.lower().lstrip(".")
        name = {"gv": "dot", "txt": "ascii", "text": "ascii"}.get(name, name)
        if name not in FORMATS:
            raise EngineError(f"unknown diagram format '{fmt}'; supported: {', '.join(FORMATS)}")
        return name
    suffix = output.suffix.lower()
    if suffix not in SUFFIXES:
        raise EngineError(f"cannot tell the diagram format from '{output.name}'; use one of the suffixes "
                          f"{', '.join(SUFFIXES)} or pass a format ({', '.join(FORMATS)})")
    return SUFFIXES[suffix]


def render(tree: TreeSpec, registry: NodeRegistry, output: str | Path, fmt: str | None = None, **opts: Any) -> Path:
    """Write a diagram of ``tree`` to ``output`` and return its path.

    The format comes from the suffix (``.dot``/``.gv``, ``.svg``, ``.png``, ``.txt`` for the ASCII view)
    unless ``fmt`` is given. ``.dot`` and ``.txt`` need nothing else; SVG and PNG run Graphviz's ``dot``
    and raise ``EngineError`` (saying how to install it) where it is missing. ``opts`` go to
    ``to_dot`` (``collapse_subtrees``, ``status``, ``legend``) or ``to_ascii``.
    """
    output = Path(output)
    name = _format(output, fmt)
    if name == "ascii":
        opts.pop("legend", None)
        text = to_ascii(tree, registry, **opts)
        output.parent.mkdir(parents=True, exist_ok=True)
        output.write_text(text, encoding="utf-8")
        return output
    source = to_dot(tree, registry, **opts)
    if name == "dot":
        output.parent.mkdir(parents=True, exist_ok=True)
        output.write_text(source, encoding="utf-8")
        return output
    if shutil.which("dot") is None:
        raise EngineError(f"writing {name.upper()} needs Graphviz's `dot` program, which is not on PATH; {_INSTALL}")
    import graphviz

    try:
        data = graphviz.Source(source).pipe(format=name, encoding=None)
    except graphviz.ExecutableNotFound as exc:
        raise EngineError(f"writing {name.upper()} needs Graphviz's `dot` program, which could not be run "
                          f"({exc}); {_INSTALL}") from exc
    except graphviz.CalledProcessError as exc:
        stderr = exc.stderr.decode("utf-8", "replace") if isinstance(exc.stderr, bytes) else str(exc.stderr)
        raise EngineError(f"Graphviz's `dot` failed on tree '{tree.name}': {stderr.strip()}") from exc
    output.parent.mkdir(parents=True, exist_ok=True)
    output.write_bytes(data)
    return output
