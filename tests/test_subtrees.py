"""Cross-file subtrees with parameters and key remapping (engine/config/subtrees.py): what they build, and a
located error (FILE:LINE:COL, pointer) for every bad reference."""

from pathlib import Path

import pytest

from engine.config.load import check_file, load_and_build, load_tree
from engine.config.spec import expand

FIXTURE = Path("tests/subtrees/uses_library.yaml")
LIB = """\
tree: lib
blackboard:
  plan: {description: A proposal.}
root:
  type: selector
  children:
    - {type: subtree, name: forget, ref: forget_key}
    - {type: subtree, name: ask, ref: confirm_then, with: {question: "Shall I?"}}
subtrees:
  confirm_then:
    params:
      question: {description: What to ask.}
      category: {default: ambiguous}
    type: sequence
    name: confirm then
    children:
      - {type: say, name: ask, text: "${question}", category: "${category}"}
      - {type: await_user, name: wait}
  forget_key:
    type: sequence
    name: forget key
    children:
      - {type: key_exists, name: is set, key: plan}
      - {type: say, name: tell, text: "I had {{ plan }}."}
      - {type: unset_key, name: unset, key: plan}
"""


def _write(folder: Path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_text(text, encoding="utf-8")
    return folder / next(iter(files))


def _use(line: str, blackboard: str = "") -> str:
    return f"tree: user\n{blackboard}root:\n  type: selector\n  children:\n    - {line}\n"


def _located(errors, path: Path, snippet: str, message: str):
    """The one error whose message has ``message``, at the line and column where ``snippet`` starts."""
    found = [e for e in errors if message in e.message]
    assert len(found) == 1, [str(e) for e in errors]
    lines = path.read_text(encoding="utf-8").splitlines()
    line = next(i for i, text in enumerate(lines, 1) if snippet in text)
    assert (Path(found[0].file).resolve(), found[0].line, found[0].column) == \
        (path.resolve(), line, lines[line - 1].index(snippet) + 1), str(found[0])
    return found[0]


def test_the_fixture_fills_parameters_remaps_keys_and_reads_a_shipped_tree():
    tree, built = load_tree(FIXTURE), load_and_build(FIXTURE)
    spec = {}

    def walk(node):
        spec[node.path] = node
        for child in [expand(tree, node)] if node.type == "subtree" else node.children:
            walk(child)

    walk(tree.root)
    assert set(spec) == set(built.behaviours)  # the build names its behaviours by the same paths
    assert spec["root/ask_first/confirm_then/ask"].params == {"text": "Are you sure?", "category": "ambiguous"}
    assert spec["root/ask_again/confirm_then/ask"].params == {"text": "Really?", "category": "fallback"}
    assert spec["root/forget_draft/forget_key/is_set"].params["key"] == "draft"
    assert spec["root/forget_draft/forget_key/unset"].params["key"] == "draft"
    assert spec["root/candidates/offer_candidates/say_candidates"].doc.path.name == "bt_action.yaml"
    # the library itself still reads `plan`: the fixture's remapping changed a copy
    lib = load_tree(Path("tests/subtrees/lib/dialogue.yaml"))
    assert lib.subtrees["forget_key"].children[0].params["key"] == "plan"


def test_the_plus_tree_uses_the_paper_trees_question_among_candidates():
    plus = load_tree("trees/bt_action_plus.yaml")
    uses = [n for n in plus.root.walk() if n.params.get("ref") == "bt_action.yaml#offer_candidates"]
    assert uses and all(u.definition.doc.path.name == "bt_action.yaml" for u in uses)
    assert "offer_candidates" not in plus.subtrees


def test_an_unknown_file_is_located_at_the_reference(tmp_path):
    path = _write(tmp_path, {"user.yaml": _use("{type: subtree, ref: nope.yaml#x}")})
    _located(check_file(path), path, "nope.yaml#x", "tree file 'nope.yaml' not found")


def test_an_unknown_shipped_tree_name_says_what_it_meant(tmp_path):
    path = _write(tmp_path, {"user.yaml": _use("{type: subtree, ref: bt_actoin#offer_candidates}")})
    error = _located(check_file(path), path, "bt_actoin#", "tree file 'bt_actoin' not found")
    assert "bt_action" in error.hint


def test_a_file_outside_the_folder_is_refused(tmp_path):
    _write(tmp_path, {"lib.yaml": LIB})
    path = _write(tmp_path, {"sub/user.yaml": _use("{type: subtree, ref: ../lib.yaml#forget_key}")})
    _located(check_file(path), path, "../lib", "is outside the tree's folder")


def test_an_unknown_subtree_of_another_file_says_what_it_meant(tmp_path):
    _write(tmp_path, {"lib.yaml": LIB})
    path = _write(tmp_path, {"user.yaml": _use("{type: subtree, ref: lib.yaml#confirm_thn, with: {question: q}}")})
    error = _located(check_file(path), path, "lib.yaml#confirm_thn", "undefined subtree 'confirm_thn' in lib.yaml")
    assert "confirm_then" in error.hint


def test_a_cycle_across_files_is_located_where_it_closes(tmp_path):
    a = _write(tmp_path, {"a.yaml": _use("{type: subtree, ref: b.yaml#x}") + (
        "subtrees:\n  y:\n    type: sequence\n    children:\n      - {type: subtree, ref: b.yaml#x}\n")})
    b = _write(tmp_path, {"b.yaml": "tree: b\nroot: {type: subtree, ref: x}\nsubtrees:\n"
                                    "  x:\n    type: sequence\n    children:\n      - {type: subtree, ref: a.yaml#y}\n"})
    error = _located(check_file(a), b, "a.yaml#y}", "subtree cycle: a.yaml#y -> b.yaml#x -> a.yaml#y")
    assert error.pointer == "/subtrees/x/children/0/ref"


@pytest.mark.parametrize("use, snippet, message, hint", [
    ("{type: subtree, ref: lib.yaml#confirm_then}", "lib.yaml#confirm_then",
     "subtree 'confirm_then' needs parameter 'question'", "What to ask"),
    ("{type: subtree, ref: lib.yaml#confirm_then, with: {question: q, categroy: fallback}}", "categroy",
     "subtree 'confirm_then' has no parameter 'categroy'", "category"),
    ("{type: subtree, ref: lib.yaml#confirm_then, with: {question: q, category: nonsense}}", "nonsense",
     "parameter 'category' = 'nonsense' does not suit 'category' of node 'confirm_then/confirm_then/ask'", ""),
    ("{type: subtree, ref: lib.yaml#forget_key, remap: {pla: draft}}", "pla:",
     "remap of 'pla': no node of subtree 'lib.yaml#forget_key' reads or writes it", "plan"),
])
def test_wrong_parameters_and_remapping_are_located_at_the_use(tmp_path, use, snippet, message, hint):
    _write(tmp_path, {"lib.yaml": LIB})
    path = _write(tmp_path, {"user.yaml": _use(use, "blackboard:\n  draft: {}\n  plan: {}\n")})
    assert hint in _located(check_file(path), path, snippet, message).hint


def test_a_key_a_template_reads_cannot_be_remapped(tmp_path):
    _write(tmp_path, {"lib.yaml": LIB})  # its `tell` says "I had {{ plan }}."
    path = _write(tmp_path, {"user.yaml": _use("{type: subtree, ref: lib.yaml#forget_key, remap: {plan: draft}}",
                                               "blackboard:\n  draft: {}\n")})
    _located(check_file(path), path, "plan: draft", "remap of 'plan': node 'forget_key/forget_key/tell' reads it "
                                                    "in a template")


def test_a_parameter_the_definition_does_not_declare_is_located_where_it_is_used(tmp_path):
    lib = LIB.replace('text: "${question}"', 'text: "${questoin}"')
    _write(tmp_path, {"lib.yaml": lib})
    path = _write(tmp_path, {"user.yaml": _use("{type: subtree, ref: lib.yaml#confirm_then, with: {question: q}}")})
    error = _located(check_file(path), tmp_path / "lib.yaml", '"${questoin}"',
                     "unknown subtree parameter '${questoin}'")
    assert "question" in error.hint


def test_params_belong_on_a_definitions_top_node(tmp_path):
    path = _write(tmp_path, {"user.yaml": "tree: user\nroot:\n  type: sequence\n  children:\n"
                                          "    - {type: subtree, ref: s}\nsubtrees:\n  s:\n    type: sequence\n"
                                          "    children:\n      - {type: await_user, params: {x: {}}}\n"})
    _located(check_file(path), path, "params: {x", "only a subtree definition's top node declares params")


def test_a_placeholder_outside_a_subtree_definition_is_a_schema_error(tmp_path):
    path = _write(tmp_path, {"user.yaml": _use('{type: say, text: hi, category: "${category}"}')})
    _located(check_file(path), path, '"${category}"', "is not one of the allowed values")


def test_a_local_subtree_is_unchanged_by_resolution():
    paper = load_tree("trees/bt_action.yaml")
    uses = [n for n in paper.all_nodes() if n.type == "subtree"]
    assert uses and all(u.definition is paper.subtrees[u.params["ref"]] for u in uses)  # shared, not copied
