"""No import cycles in ``engine``: the module-level imports form a DAG (read with ``ast``, see import_graph.py).

An import inside a function runs when the function is called, after every module has loaded, so it may
point back up the graph. Those that close a cycle are listed here, each with why it is lazy; a new one
fails the test until it is either removed or listed with its reason.
"""

from __future__ import annotations

import networkx as nx
from import_graph import eager, import_graph, to_dot

ALLOWED_LAZY = {
    # the registry fills itself with the built-in nodes on first use; the nodes register through it.
    ("engine.registry", "engine.nodes"): "registry.default_registry -> nodes.register",
    # the semantic scorer embeds the domain's calibration requests on first use (its neighbour features).
    ("engine.runtime.scoring", "engine.evaluation.fit_llm"): "scoring.Scorer._bank -> fit_llm.load_examples",
    # a session learns the blackboard keys its tree writes when it starts (to save and restore them).
    ("engine.runtime.session", "engine.config.check"): "session._known_keys -> check.written_keys",
}


def lazy_cycle_edges(graph: nx.DiGraph) -> set[tuple[str, str]]:
    """Function-level imports that close a cycle of the whole graph."""
    return {(a, b) for a, b, lazy in graph.edges(data="lazy") if lazy and nx.has_path(graph, b, a)}


def test_module_level_imports_have_no_cycle():
    cycles = [" -> ".join([*c, c[0]]) for c in nx.simple_cycles(eager(import_graph()))]
    assert cycles == [], "import cycles among module-level imports:\n" + "\n".join(cycles)


def test_every_lazy_import_that_closes_a_cycle_is_listed_with_its_reason():
    assert lazy_cycle_edges(import_graph()) == set(ALLOWED_LAZY)


def test_the_graph_sees_the_imports():
    graph = import_graph()
    assert graph.has_edge("engine.config.load", "engine.config.check") and not graph["engine.config.load"]["engine.config.check"]["lazy"]
    assert graph["engine.config.load"]["engine.domain"]["lazy"]  # `from .domain import load_domain` in a function
    assert graph.has_edge("engine.nodes.llm", "engine.nodes.base")  # relative import inside a package
    assert graph.has_edge("engine.evaluation.fit_llm", "engine.nodes")  # a submodule from outside loads its package


def test_a_cycle_is_found(tmp_path):
    package = tmp_path / "engine"
    (package / "sub").mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "a.py").write_text("from .sub import b\n")
    (package / "sub" / "__init__.py").write_text("")
    (package / "sub" / "b.py").write_text("import engine.c\n")
    (package / "c.py").write_text("def f():\n    from . import a\n\nfrom .a import x\n")
    graph = import_graph(package)
    assert sorted(map(sorted, nx.simple_cycles(eager(graph)))) == [["engine.a", "engine.c", "engine.sub.b"]]
    assert graph.has_edge("engine.a", "engine.sub")
    assert not graph["engine.c"]["engine.a"]["lazy"]  # lazy only when every import of the pair is


def test_every_module_has_a_layer_in_the_diagram():
    dot = to_dot(import_graph())  # raises for a module docs/architecture.md does not place
    assert '"config/load" -> "config/check";' in dot and '"registry" -> "nodes" [style=dashed' in dot
