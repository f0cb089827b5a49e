"""The ``engine`` package's import graph, read with ``ast`` (nothing is imported).

Each edge is ``importer -> imported`` between modules of the package, marked ``lazy`` when the import
statement sits inside a function (it runs at call time, so it cannot close a cycle while modules load).
Importing ``engine.a.b`` from outside ``engine.a`` also runs ``engine/a/__init__.py``, so such an import
adds an edge to the package ``engine.a`` as well (never to ``engine`` itself, whose ``__init__`` every
module shares, nor to a package from its own modules, for which it is already loading).
Used by tests/test_imports.py; run as a script, it draws docs/imports.svg.
"""

from __future__ import annotations

import ast
from pathlib import Path

import networkx as nx

PACKAGE = "engine"
ROOT = Path(__file__).resolve().parent.parent / PACKAGE


def modules(root: Path = ROOT) -> dict[str, Path]:
    """Every module of the package by dotted name (packages by their ``__init__.py``)."""
    found = {}
    for path in sorted(root.rglob("*.py")):
        parts = path.relative_to(root.parent).with_suffix("").parts
        found[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return found


def _targets(node: ast.Import | ast.ImportFrom, module: str, is_package: bool, known: set[str]) -> set[str]:
    """The package's modules one import statement loads."""
    if isinstance(node, ast.Import):
        names = [alias.name for alias in node.names]
    else:
        base = module if is_package else module.rpartition(".")[0]
        for _ in range(node.level - 1):
            base = base.rpartition(".")[0]
        source = ".".join(p for p in (base if node.level else "", node.module or "") if p)
        names = [f"{source}.{alias.name}" if f"{source}.{alias.name}" in known else source for alias in node.names]
    loaded = set()
    for name in names:
        while name and name not in known:  # `import engine.a.b.func`-like names: the longest module prefix
            name = name.rpartition(".")[0]
        loaded.add(name)
        parent = name.rpartition(".")[0]
        while parent and parent != PACKAGE and not module.startswith(parent + "."):
            loaded.add(parent)
            parent = parent.rpartition(".")[0]
    return loaded - {module}


def import_graph(root: Path = ROOT) -> nx.DiGraph:
    """Modules as nodes; an edge per importing pair, ``lazy=True`` only when every such import is in a function."""
    known = modules(root)
    graph = nx.DiGraph()
    graph.add_nodes_from(known)
    for module, path in known.items():
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        lazy_nodes = {id(n) for f in ast.walk(tree) if isinstance(f, (ast.FunctionDef, ast.AsyncFunctionDef))
                      for n in ast.walk(f)}
        for node in ast.walk(tree):
            if not isinstance(node, (ast.Import, ast.ImportFrom)):
                continue
            lazy = id(node) in lazy_nodes
            for target in _targets(node, module, path.name == "__init__.py", set(known)):
                if graph.has_edge(module, target):
                    graph[module][target]["lazy"] = graph[module][target]["lazy"] and lazy
                else:
                    graph.add_edge(module, target, lazy=lazy)
    return graph


def eager(graph: nx.DiGraph) -> nx.DiGraph:
    """The subgraph of module-level imports (those that run while a module loads)."""
    return graph.edge_subgraph([(a, b) for a, b, lazy in graph.edges(data="lazy") if not lazy]).copy()


FOLDERS = ("config", "domain", "runtime", "evaluation")  # the layers that are folders of engine/
LAYERS = {  # layer -> what it holds besides its own folder's modules, in the order docs/architecture.md gives them
    "config": ["errors", "registry"],
    "domain": ["grounding"],
    "llm": ["llm"],
    "runtime": ["nodes", "semantic"],
    "evaluation": [],
    "presentation": ["render", "interchange", "cli", "server", "__main__"],
}


def _short(module: str) -> str:
    """The box a module is drawn in: ``engine.config.load`` -> ``config/load`` (a module of a layer folder),
    ``engine.nodes.llm`` -> ``nodes`` (any other subpackage is drawn as one box)."""
    parts = module.split(".")[1:]
    if not parts:
        return PACKAGE
    return "/".join(parts[:2]) if parts[0] in FOLDERS else parts[0]


def _layer(box: str) -> str | None:
    folder = box.partition("/")[0]
    if folder in FOLDERS:
        return folder
    return next((layer for layer, names in LAYERS.items() if box in names), None)


FOUNDATION = ("errors", "config/source", "config/resources")  # imported nearly everywhere: drawn without their edges


def to_dot(graph: nx.DiGraph) -> str:
    """The package's imports as DOT: a box per module or subpackage, a cluster per layer, module-level
    imports solid, lazy (function-level) ones dashed; without the edges into ``FOUNDATION`` and the
    command line's lazy ones (it loads each command's modules when the command runs)."""
    # a layer folder whose __init__ imports nothing is loaded by every import of its modules: no box of its own
    hollow = {f"{PACKAGE}.{f}" for f in FOLDERS if graph.has_node(f"{PACKAGE}.{f}") and not graph.out_degree(f"{PACKAGE}.{f}")}
    edges: dict[tuple[str, str], bool] = {}
    for a, b, lazy in graph.edges(data="lazy"):
        key = (_short(a), _short(b))
        if b not in hollow and key[0] != key[1] and PACKAGE not in key and key[1] not in FOUNDATION and not (lazy and key[0] == "cli"):
            edges[key] = edges.get(key, True) and lazy
    lines = ["digraph imports {", '  graph [rankdir=BT, fontname="Helvetica", fontsize=11, ranksep=0.5];',
             '  node [shape=box, style="rounded,filled", fillcolor="#f4f4f4", fontname="Helvetica", fontsize=10];',
             '  edge [color="#555555", arrowsize=0.6];']
    present = {_short(m) for m in graph if m not in hollow} - {PACKAGE}
    missing = sorted(box for box in present if _layer(box) is None)
    if missing:
        raise ValueError(f"modules in no layer of LAYERS: {missing}")
    for layer, names in LAYERS.items():
        lines.append(f'  subgraph "cluster_{layer}" {{ label="{layer}"; style="rounded"; color="#999999";')
        own = sorted(box for box in present if box.partition("/")[0] == layer and box != layer)
        lines += [f'    "{box}" [label="{box.partition("/")[2]}"];' for box in own]
        lines += [f'    "{layer}" [label="__init__"];'] if layer in FOLDERS and layer in present else []
        lines += [f'    "{n}";' for n in names if n in present]
        lines.append("  }")
    for (a, b), lazy in sorted(edges.items()):
        lines.append(f'  "{a}" -> "{b}"' + (' [style=dashed, color="#aaaaaa"];' if lazy else ";"))
    lines.append("}")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":  # python tests/import_graph.py docs/imports.svg
    import subprocess
    import sys

    out = Path(sys.argv[1] if len(sys.argv) > 1 else "docs/imports.svg")
    svg = subprocess.run(["dot", "-Tsvg"], input=to_dot(import_graph()), capture_output=True, text=True,
                         check=True).stdout
    out.write_text(svg, encoding="utf-8")
    print(f"wrote {out}")
