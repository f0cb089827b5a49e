"""Graphviz DOT of a checked tree, in py_trees' visual vocabulary (see ``engine.render``)."""

from __future__ import annotations

import re
from typing import Any

from ..config.spec import TreeSpec
from ..registry import NodeRegistry
from .view import STATUSES, View, category_of, expanded_view, label_lines, scalar, status_of

STATUS_COLOURS = {"SUCCESS": "green3", "FAILURE": "red", "RUNNING": "blue", "INVALID": "gray55"}

FONT = "Helvetica"
FONT_SIZE = 10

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


def _node_attributes(view: View, status: dict[str, Any] | None) -> dict[str, Any]:
    category = category_of(view)
    shape, style, fill = STYLES[category]
    attributes: dict[str, Any] = {"label": "\n".join(label_lines(view)), "shape": shape, "style": style,
                                  "fillcolor": fill}
    if view.spec.description:
        attributes["tooltip"] = view.spec.description
    state = status_of(status, view.spec.path)
    if state:
        attributes["color"] = STATUS_COLOURS[state]
        attributes["penwidth"] = 3
    return attributes


def _has_cluster(view: View) -> bool:
    return view.expanded or any(_has_cluster(c) for c in view.children)


def _emit(view: View, status, out: list[str], edges: list[tuple[str, str]], depth: int, seen: set[str]) -> str:
    """Write ``view``'s node statements (clusters nested) and collect its edges; return its node id."""
    pad = "  " * depth
    if view.expanded:
        inner = view.children[0]
        spec = view.spec
        ref = scalar(spec.params.get("ref", "?"))
        cluster: dict[str, Any] = {"label": f"{spec.name}  [subtree: {ref}]", "style": "rounded,dashed,filled",
                                   "fillcolor": "#fbfbf4", "color": "gray45", "labeljust": "l",
                                   "fontsize": FONT_SIZE}
        if spec.description:
            cluster["tooltip"] = spec.description
        state = status_of(status, spec.path)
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
    root = expanded_view(tree, registry, collapse_subtrees)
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


