"""The shipped trees load, check and build into py_trees trees of the expected shape."""

import py_trees
import pytest

from engine.config.load import load_and_build, load_tree
from engine.errors import NodeExecutionError


def _names(behaviour):
    return [child.name for child in behaviour.children]


def test_bt_action_tree_has_the_papers_decision_structure(registry):
    built = load_and_build("trees/bt_action.yaml", registry)
    root = built.root
    assert isinstance(root, py_trees.composites.Selector)
    # the paper's five branches, after the answer to a question about a task's parameter (none in the paper)
    assert _names(root) == ["answer to parameter question", "answer to proposal", "ambiguous", "clear", "new plan",
                            "fallback"]
    ambiguous = root.children[2]
    assert [type(c).__name__ for c in ambiguous.children] == ["LLMCheck", "LLMText", "Say", "AwaitUser"]
    clear = root.children[3]
    mapping = clear.children[1]  # the map_known_task subtree, expanded
    assert mapping.name == "known task mapping"
    one_candidate = mapping.children[0]
    assert type(one_candidate.children[0]).__name__ == "KnowNo"


def test_modification_subtree_is_defined_once_and_built_at_each_use(registry):
    spec = load_tree("trees/bt_action.yaml", registry)
    uses = [n for n in spec.all_nodes() if n.type == "subtree" and n.params["ref"] == "modification"]
    assert len(uses) == 2, "used in the Clear branch (known but modified) and the new-plan branch"
    built = load_and_build("trees/bt_action.yaml", registry)
    generators = [path for path, b in built.behaviours.items() if b.name == "generate plan"]
    # one instance per use of `modification`, including the use nested inside map_known_task (used twice)
    assert len(generators) == 3
    assert len(set(generators)) == 3
    assert len({id(built.behaviours[p]) for p in generators}) == 3


def test_node_paths_are_unique_and_stable(registry):
    first = load_and_build("trees/bt_action.yaml", registry)
    second = load_and_build("trees/bt_action.yaml", registry)
    assert list(first.behaviours) == list(second.behaviours)
    assert "understand_instruction/ambiguous/is_ambiguous" in first.behaviours
    assert first.namespace != second.namespace, "each build gets its own blackboard namespace"


def test_baseline_is_a_one_node_tree(registry):
    built = load_and_build("trees/baseline.yaml", registry)
    assert type(built.root).__name__ == "SinglePrompt"
    assert built.root.children == []


def test_llm_leaf_ticked_without_a_runtime_raises_a_clear_error(registry):
    built = load_and_build("trees/bt_action.yaml", registry)
    leaf = built.behaviours["understand_instruction/ambiguous/is_ambiguous"]
    with pytest.raises(NodeExecutionError, match="Session"):
        leaf.update()


def test_substitutions_replace_nodes_by_path_glob(registry):
    built = load_and_build("trees/bt_action.yaml", registry, substitutions={
        "understand_instruction/ambiguous/is_*": lambda spec: py_trees.behaviours.Success(name=spec.name)})
    node = built.behaviours["understand_instruction/ambiguous/is_ambiguous"]
    assert isinstance(node, py_trees.behaviours.Success)


def test_blackboard_defaults_are_written_in_the_trees_namespace(tmp_path, registry):
    tree = tmp_path / "t.yaml"
    tree.write_text("tree: t\nblackboard:\n  mood: {default: calm}\nroot: {type: check_key, key: mood, value: calm}\n")
    built = load_and_build(tree, registry)
    built.tree.tick()
    assert built.root.status == py_trees.common.Status.SUCCESS
    client = py_trees.blackboard.Client(name="probe", namespace=built.namespace)
    client.register_key("mood", access=py_trees.common.Access.READ)
    assert client.mood == "calm"
