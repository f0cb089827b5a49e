"""docs/writing-nodes.md is true: its plugin code registers, its trees load and tick, its outputs are printed.

The doc's ```python blocks are modules named by their first line (``# bt_stock/nodes.py``); its ```yaml
blocks that start ``# plugin tree: FILE`` are trees needing the plugin (``tests/test_docs.py`` skips them);
its ```console blocks are a ``$ bt-action ...`` command and the exact output. The plugin goes into fresh
registries only: the default registry of other tests never sees it.
"""

import re
import shlex
import sys
import types
from dataclasses import replace
from pathlib import Path

import pytest

import engine.registry
from engine.cli import main
from engine.config.load import check_file, load_tree
from engine.domain import load_domain
from engine.llm.scripted import ScriptedLLM
from engine.registry import default_registry
from engine.runtime.session import Session

DOC = Path(__file__).resolve().parents[1] / "docs" / "writing-nodes.md"
TEXT = DOC.read_text(encoding="utf-8")
MODULES = {block.split("\n", 1)[0].removeprefix("# ").strip(): block
           for block in re.findall(r"```python\n(.*?)```", TEXT, re.DOTALL)}
PLUGIN_TREE = re.compile(r"# plugin tree: (\S+)")
TREES = {PLUGIN_TREE.match(block).group(1): block
         for block in re.findall(r"```yaml\n(.*?)```", TEXT, re.DOTALL) if PLUGIN_TREE.match(block)}
CONSOLE = [block.split("\n", 1) for block in re.findall(r"```console\n(.*?)```", TEXT, re.DOTALL)]


def plugin_module() -> types.ModuleType:
    """The doc's ``bt_stock/nodes.py``, executed in a fresh module."""
    module = types.ModuleType("bt_stock.nodes")
    exec(compile(MODULES["bt_stock/nodes.py"], "docs/writing-nodes.md:bt_stock/nodes.py", "exec"), module.__dict__)
    return module


def plugin_registry() -> engine.registry.NodeRegistry:
    """The built-in node types plus the doc's plugin, in a registry of its own."""
    registry = default_registry(plugins=False)
    plugin_module().register(registry)
    return registry


@pytest.fixture
def trees(tmp_path, monkeypatch):
    """A folder holding the doc's plugin trees, as the working directory."""
    for name, block in TREES.items():
        (tmp_path / name).write_text(block, encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_the_doc_has_the_blocks_this_test_reads():
    assert set(MODULES) == {"bt_stock/nodes.py", "tests/test_stock.py"}
    assert set(TREES) == {"syrup.yaml", "broken.yaml"}
    assert [command for command, _ in CONSOLE] == ["$ bt-action nodes item_in_stock",
                                                   "$ bt-action validate broken.yaml",
                                                   "$ bt-action render-diagram syrup.yaml --format ascii"]


def test_the_plugin_registers_into_a_fresh_registry_only():
    manifest = plugin_registry().get("item_in_stock")
    assert (manifest.kind, manifest.required, manifest.template_params) == ("condition", ("item",), ("item",))
    assert [(p.name, p.direction, p.default) for p in manifest.ports] == [("output", "out", "in_stock")]
    assert "item_in_stock" not in default_registry(plugins=False)


def _session(domain, answer):
    return Session(Path("syrup.yaml"), domain, ScriptedLLM({"*/asks_for_syrup": answer}), registry=plugin_registry())


def test_the_tree_ticks_in_a_session_and_the_node_reads_the_stock(trees):
    assert check_file("syrup.yaml", plugin_registry()) == []
    with _session("kitchen", "yes") as session:
        reply = session.send("Is there any maple syrup left?")
        assert session.blackboard_values()["syrup_left"] == 6
    assert (reply.text, reply.category, reply.error) == ("Yes, 6 servings of maple syrup are left.", "clear", None)
    assert dict(reply.trace)["robot/syrup/answer/in_stock/enough_syrup"] == "SUCCESS"
    assert reply.llm_calls == 1, "the LLM check only: item_in_stock asks no model"

    kitchen = load_domain("kitchen")
    scarce = replace(kitchen, items={**kitchen.items, "maple_syrup": replace(kitchen.items["maple_syrup"], stock=1)})
    with _session(scarce, "yes") as session:
        reply = session.send("Any syrup?")
    assert dict(reply.trace)["robot/syrup/answer/in_stock/enough_syrup"] == "FAILURE"
    assert (reply.text, reply.category) == ("Sorry, we are out of maple syrup.", "infeasible")


def test_the_docs_own_tests_pass(trees, monkeypatch):
    package = types.ModuleType("bt_stock")
    package.nodes = plugin_module()
    monkeypatch.setitem(sys.modules, "bt_stock", package)
    monkeypatch.setitem(sys.modules, "bt_stock.nodes", package.nodes)
    namespace = {"__name__": "test_stock", "__file__": str(trees / "test_stock.py")}
    exec(compile(MODULES["tests/test_stock.py"], "docs/writing-nodes.md:tests/test_stock.py", "exec"), namespace)
    tests = [value for name, value in namespace.items() if name.startswith("test_")]
    assert len(tests) == 3
    for test in tests:
        test()


class _EntryPoint:
    """Stands for the plugin's installed ``bt_action.nodes`` entry point."""

    def load(self):
        return plugin_module().register


@pytest.mark.parametrize("command, expected", CONSOLE, ids=[c.split()[2] for c, _ in CONSOLE])
def test_the_commands_print_what_the_doc_shows(command, expected, trees, monkeypatch, capsys):
    monkeypatch.setattr(engine.registry, "entry_points",
                        lambda group: [_EntryPoint()] if group == "bt_action.nodes" else [])
    argv = shlex.split(command.removeprefix("$ "))[1:]
    code = main(argv)
    captured = capsys.readouterr()
    assert (captured.out + captured.err).rstrip("\n") == expected.rstrip("\n")
    assert code == (1 if argv[0] == "validate" else 0)


def test_the_broken_tree_shows_the_schema_error_the_doc_quotes(trees):
    Path("bounds.yaml").write_text(TREES["syrup.yaml"].replace("at_least: 2", "at_least: 0"), encoding="utf-8")
    errors = [str(e) for e in check_file("bounds.yaml", plugin_registry())]
    assert len(errors) == 1 and errors[0].endswith("/at_least: 0 is less than the minimum of 1 (How many are needed.)")
    assert "/at_least: 0 is less than the minimum of 1 (How many are needed.)" in " ".join(TEXT.split())
    with pytest.raises(Exception):
        load_tree("bounds.yaml", plugin_registry())
