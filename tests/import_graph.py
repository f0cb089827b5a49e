"""The ``engine`` package's import graph, read with ``ast`` (nothing is imported).

Each edge is ``importer -> imported`` between modules of the package, marked ``lazy`` when the import
statement sits inside a function (it runs at call time, so it cannot close a cycle while modules load).
Importing ``engine.a.b`` from outside ``engine.a`` also runs ``engine/a/__init__.py``, so such an import
adds an edge to the package ``engine.a`` as well (never to ``engine`` itself, whose ``__init__`` every
module shares, nor to a package from its own modules, for which it is already loading).
Used by tests/test_imports.py and benchmarks/draw_imports.py.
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
