"""Diagrams: golden DOT of the shipped trees, determinism, escaping, formats, the missing-``dot`` error.

Regenerate the golden files after a deliberate change to a shipped tree or to the renderer with
``BT_ACTION_UPDATE_GOLDEN=1 pytest tests/test_render.py`` and read the diff before committing it.
"""

from __future__ import annotations

import html
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from engine.config import source
from engine.config.load import load_tree
from engine.config.spec import NodeSpec, TreeSpec, tree_spec
from engine.errors import EngineError
from engine.registry import default_registry
from engine.render import STATUS_COLOURS, quote, render, to_ascii, to_dot

ROOT = Path(__file__).resolve().parent.parent
TREES = ROOT / "trees"
GOLDEN = Path(__file__).resolve().parent / "golden"
UPDATE = os.environ.get("BT_ACTION_UPDATE_GOLDEN") == "1"
HAS_DOT = shutil.which("dot") is not None
needs_dot = pytest.mark.skipif(not HAS_DOT, reason="Graphviz `dot` is not installed (apt-get install -y graphviz)")

GOLDENS = {  # golden file -> (tree file, to_dot options)
    "bt_action.dot": ("bt_action.yaml", {}),
    "bt_action_collapsed.dot": ("bt_action.yaml", {"collapse_subtrees": True}),
    "baseline.dot": ("baseline.yaml", {}),
}

# A tree that is hard to draw: quotes, backslashes, Graphviz escapes, braces, Jinja2, HTML-ish text,
# newlines, memory, a parallel, a decorator with parameters and a subtree used twice (once nested).
NASTY = r"""
tree: nasty
description: 'A "tricky" tree \ with {braces}'
root:
  type: sequence
  name: 'say "hi" \N {x} <b>|y|'
  memory: true
  children:
    - type: say
      name: 'back\slash\'
      text: "Line one\nLine \"two\" {% if x %}{{ x }}{% endif %} \\l \\N <tag> | end\\"
    - type: parallel
      name: par
      policy: success_on_one
      children:
        - {type: retry, name: try again, attempts: 3, children: [{type: success}]}
        - {type: check_key, name: "is {a}", key: a, value: "q\"uote"}
        - {type: subtree, name: first use, ref: inner}
    - {type: subtree, name: second use, ref: outer}
subtrees:
  outer:
    type: selector
    name: outer body
    children:
      - {type: subtree, name: nested use, ref: inner}
      - {type: failure}
  inner:
    type: sequence
    name: 'inner "body"'
    children:
      - {type: set_key, name: 'set {{ a }}', key: a, value: 1}
      - {type: running}
"""


@pytest.fixture(scope="module")
def registry():
    return default_registry()


@pytest.fixture(scope="module")
def shipped(registry):
    return {name: load_tree(TREES / name, registry) for name in ("bt_action.yaml", "baseline.yaml")}


@pytest.fixture()
def nasty(tmp_path) -> TreeSpec:
    """The spec of ``NASTY`` (structure only: the renderer needs no prompts and no checks)."""
    path = tmp_path / "nasty.yaml"
    path.write_text(NASTY, encoding="utf-8")
    return tree_spec(source.read(path))


def expanded_paths(tree: TreeSpec, node: NodeSpec, old: str = "", new: str = "") -> list[tuple[str, NodeSpec]]:
    """(path, spec) of every node as drawn expanded, subtree uses included, worked out independently."""
    path = new + node.path[len(old):]
    if node.type == "subtree":
        ref = node.params["ref"]
        return [(path, node), *expanded_paths(tree, tree.subtrees[ref], ref, path)]
    found = [(path, node)]
    for child in node.children:
        found += expanded_paths(tree, child, old, new)
    return found


def node_ids(dot: str) -> list[str]:
    return [m.replace('\\"', '"') for m in re.findall(r'^\s*"((?:[^"\\]|\\.)*)" \[', dot, re.M)]


def node_line(dot: str, path: str) -> str:
    line = next((l for l in dot.splitlines() if l.strip().startswith(quote(path) + " [")), None)
    assert line is not None, f"no node '{path}'"
    return line


def run_dot(text: str, fmt: str = "svg") -> str:
    result = subprocess.run(["dot", f"-T{fmt}"], input=text, capture_output=True, text=True, timeout=60)
    assert result.returncode == 0 and "Warning" not in result.stderr and "Error" not in result.stderr, result.stderr
    return result.stdout


# --------------------------------------------------------------------------------------------------
# Golden files


@pytest.mark.parametrize("golden", sorted(GOLDENS))
def test_golden(golden, shipped, registry):
    tree_file, options = GOLDENS[golden]
    actual = to_dot(shipped[tree_file], registry, **options)
    path = GOLDEN / golden
    if UPDATE:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(actual, encoding="utf-8")
    assert path.is_file(), f"{path} is missing; run with BT_ACTION_UPDATE_GOLDEN=1"
    assert actual == path.read_text(encoding="utf-8"), (
        f"{golden} differs from the renderer's output; if the change is meant, rerun with "
        "BT_ACTION_UPDATE_GOLDEN=1 and read the diff")


def test_golden_expanded_has_every_node_and_a_cluster_per_subtree_use(shipped):
    tree = shipped["bt_action.yaml"]
    dot = (GOLDEN / "bt_action.dot").read_text(encoding="utf-8")
    ids = node_ids(dot)
    assert len(ids) == len(set(ids)), "node ids must be unique"
    drawn = set(ids)
    uses = {}
    for path, node in expanded_paths(tree, tree.root):
        if node.type == "subtree":
            uses[path] = node.params["ref"]
        else:
            assert path in drawn, f"node {path} ({node.name}) missing"
    tree_ids = [i for i in ids if not i.startswith("legend:")]
    assert len(tree_ids) == len(expanded_paths(tree, tree.root)) - len(uses)
    clusters = re.findall(r'subgraph "cluster_subtree:([^"]+)" \{\n\s*graph \[label="([^"]*)"', dot)
    assert dict((p, label.split("[subtree: ")[1].rstrip("]")) for p, label in clusters) == uses
    by_ref = {}
    for path, ref in uses.items():
        by_ref.setdefault(ref, []).append(path)
    # each use is its own copy: modification is used three times (once inside each map_known_task copy)
    assert len(by_ref["map_known_task"]) == 2 and len(by_ref["modification"]) == 3
    for paths in by_ref.values():
        assert len(set(paths)) == len(paths)
        roots = {f"{p}/{tree.subtrees[uses[p]].path.split('/', 1)[1]}" for p in paths}
        assert roots <= drawn and len(roots) == len(paths)


def test_golden_collapsed_draws_each_use_as_one_node(shipped):
    tree = shipped["bt_action.yaml"]
    dot = (GOLDEN / "bt_action_collapsed.dot").read_text(encoding="utf-8")
    assert "cluster_subtree:" not in dot
    expected = [node.path for node in tree.root.walk()]
    assert [i for i in node_ids(dot) if not i.startswith("legend:")] == expected
    for node in tree.root.walk():
        if node.type == "subtree":
            line = node_line(dot, node.path)
            assert 'shape="component"' in line and f"[subtree: {node.params['ref']}]" in line


def test_golden_baseline(shipped):
    dot = (GOLDEN / "baseline.dot").read_text(encoding="utf-8")
    line = node_line(dot, "baseline")
    assert 'fillcolor="lightskyblue"' in line and "[single_prompt: baseline]" in line


@needs_dot
@pytest.mark.parametrize("golden", sorted(GOLDENS))
def test_golden_is_valid_graphviz(golden):
    svg = run_dot((GOLDEN / golden).read_text(encoding="utf-8"))
    assert "<svg" in svg


def assert_siblings_in_order(dot: str) -> None:
    layout = json.loads(run_dot(dot, "json"))
    names, x = {}, {}
    for obj in layout["objects"]:
        if "pos" in obj and "nodes" not in obj:
            names[obj["_gvid"]] = obj["name"]
            x[obj["name"]] = float(obj["pos"].split(",")[0])
    children: dict[str, list[str]] = {}
    for edge in layout.get("edges", []):
        if edge.get("style") != "invis":
            children.setdefault(names[edge["tail"]], []).append(names[edge["head"]])
    assert children
    for parent, kids in children.items():
        positions = [x[k] for k in kids]
        assert positions == sorted(positions), f"children of {parent} drawn out of order: {kids}"


@needs_dot
@pytest.mark.parametrize("golden", ["bt_action.dot", "bt_action_collapsed.dot"])
def test_children_are_drawn_left_to_right_in_yaml_order(golden):
    """A selector's order is its priority: Graphviz must not reorder siblings (it does next to clusters
    unless the renderer prevents it)."""
    assert_siblings_in_order((GOLDEN / golden).read_text(encoding="utf-8"))


@needs_dot
def test_children_in_order_around_nested_subtrees(nasty, registry):
    assert_siblings_in_order(to_dot(nasty, registry))


# --------------------------------------------------------------------------------------------------
# Content and determinism


def test_deterministic(shipped, registry):
    tree = shipped["bt_action.yaml"]
    first = to_dot(tree, registry)
    assert to_dot(tree, registry) == first
    again = load_tree(TREES / "bt_action.yaml", default_registry())
    assert to_dot(again, default_registry()) == first
    assert not re.search(r"0x[0-9a-f]{6,}|\bid\(", first)
    assert to_ascii(tree, registry) == to_ascii(again, registry)


def test_node_ids_are_paths_as_built(shipped, registry):
    """Status from a run (keyed by the built behaviours' paths) must land on the drawn nodes."""
    from engine.config.build import build

    tree = shipped["bt_action.yaml"]
    built = build(tree, registry)
    dot = to_dot(tree, registry)
    drawn = set(node_ids(dot)) | set(re.findall(r'subgraph "cluster_subtree:([^"]+)"', dot))
    assert set(built.behaviours) <= drawn


def test_llm_nodes_are_distinct_and_show_their_prompt(shipped, registry):
    dot = to_dot(shipped["bt_action.yaml"], registry)
    line = node_line(dot, "understand_instruction/ambiguous/is_ambiguous")
    assert 'label="is ambiguous\\n[llm_check: ambiguity]"' in line
    assert 'fillcolor="lightskyblue"' in line and 'shape="ellipse"' in line
    plain_condition = node_line(dot, "understand_instruction/answer_to_proposal/plan_proposed")
    assert 'fillcolor="gray"' in plain_condition and 'shape="ellipse"' in plain_condition
    action = node_line(dot, "understand_instruction/ambiguous/wait_for_clarification")
    assert 'shape="box"' in action and 'style="rounded,filled"' in action
    say = node_line(dot, "understand_instruction/ambiguous/ask_follow_up")
    assert "{{ reply }}" in say
    assert 'shape="octagon"' in node_line(dot, "understand_instruction") and 'fillcolor="cyan"' in dot
    assert 'shape="box", style="filled", fillcolor="orange"' in node_line(dot, "understand_instruction/clear")


def test_legend(shipped, registry):
    tree = shipped["baseline.yaml"]
    with_legend = to_dot(tree, registry)
    assert '"cluster_legend"' in with_legend
    for category in ("selector", "sequence", "parallel", "decorator", "condition", "action", "llm condition",
                     "llm action", "subtree"):
        assert f'"legend:{category}"' in with_legend
    assert "cluster_legend" not in to_dot(tree, registry, legend=False)


def test_ascii_lists_every_node(shipped, registry):
    tree = shipped["bt_action.yaml"]
    text = to_ascii(tree, registry)
    lines = text.splitlines()
    assert lines[0] == "[o] understand instruction"
    assert len(lines) == len(expanded_paths(tree, tree.root))
    for _, node in expanded_paths(tree, tree.root):
        assert any(f" {node.name}" in line for line in lines), node.name
    assert "    [-] ambiguous" in lines
    assert "        --> is ambiguous (llm: ambiguity)" in lines
    assert any(line.strip() == "-^- not feasible (inverter)" for line in lines)
    assert any(line.strip() == "-S- make new plan (subtree: modification)" for line in lines)
    collapsed = to_ascii(tree, registry, collapse_subtrees=True).splitlines()
    assert len(collapsed) == len(list(tree.root.walk()))
    assert "known task mapping" not in "\n".join(collapsed)
    assert to_ascii(shipped["baseline.yaml"], registry) == "--> baseline (llm: baseline)\n"


def test_memory_parallel_decorator_and_nested_subtrees(nasty, registry):
    dot = to_dot(nasty, registry, legend=False)
    root = nasty.root.path
    assert "(memory)" in node_line(dot, root)
    assert 'shape="parallelogram"' in node_line(dot, f"{root}/par") and "success_on_one" in dot
    assert "[retry: attempts=3]" in node_line(dot, f"{root}/par/try_again")
    ids = node_ids(dot)
    inner_roots = [i for i in ids if i.endswith("/inner_body")]
    assert inner_roots == [f"{root}/par/first_use/inner_body", f"{root}/second_use/outer_body/nested_use/inner_body"]
    clusters = re.findall(r'subgraph "cluster_subtree:([^"]+)"', dot)
    assert clusters == [f"{root}/par/first_use", f"{root}/second_use", f"{root}/second_use/outer_body/nested_use"]
    ascii_view = to_ascii(nasty, registry)
    assert ascii_view.startswith('{-} say "hi" \\N {x} <b>|y|\n')
    assert "/_/ par (success_on_one)" in ascii_view


# --------------------------------------------------------------------------------------------------
# Escaping


def test_quote_escapes():
    assert quote('a "b" \\c\nd') == '"a \\"b\\" \\\\c\\nd"'
    assert quote("{{ x }} {% if %}") == '"{{ x }} {% if %}"'


@needs_dot
def test_hostile_labels_survive_graphviz(nasty, registry):
    dot = to_dot(nasty, registry)
    svg = html.unescape(run_dot(dot))
    for text in ('say "hi" \\N {x} <b>|y|', "back\\slash\\", "is {a}", "[a == q\"uote]", "set {{ a }}",
                 'inner "body"', 'nasty: A "tricky" tree \\ with {braces}', "{% if"):
        assert f">{text}<" in svg or text in svg, text
    run_dot(to_dot(nasty, registry, collapse_subtrees=True))


def test_say_excerpt_keeps_jinja_tags_whole(shipped, registry):
    dot = to_dot(shipped["bt_action.yaml"], registry)
    assert "{{ declin" not in dot
    assert "decline request\\n\u201cI'm sorry, but I can't do\\nthat....\u201d" in dot


def test_unchecked_trees_still_draw(tmp_path, registry):
    """Undefined or recursive subtrees (the checker's business) draw as one marked node, not a crash."""
    path = tmp_path / "odd.yaml"
    path.write_text("tree: odd\nroot: {type: subtree, name: top, ref: loop}\nsubtrees:\n"
                    "  loop: {type: sequence, name: body, children: [{type: subtree, name: again, ref: loop},"
                    " {type: subtree, name: gone, ref: nowhere}, {type: no_such_type}]}\n", encoding="utf-8")
    tree = tree_spec(source.read(path))
    dot = to_dot(tree, registry)
    assert "(recursive: loop -> loop)" in dot and "(undefined subtree 'nowhere')" in dot
    assert "[unknown type: no_such_type]" in dot
    assert re.findall(r'subgraph "cluster_subtree:([^"]+)"', dot) == ["top"]
    assert to_ascii(tree, registry).splitlines()[0] == "-S- top (subtree: loop)"
    if HAS_DOT:
        run_dot(dot)


# --------------------------------------------------------------------------------------------------
# Status


def test_status_colours_borders(shipped, registry):
    import py_trees

    tree = shipped["bt_action.yaml"]
    status = {"understand_instruction": "RUNNING",
              "understand_instruction/answer_to_proposal": py_trees.common.Status.FAILURE,
              "understand_instruction/ambiguous/is_ambiguous": "success",
              "understand_instruction/clear": "INVALID",
              "understand_instruction/clear/map_to_known_task": "SUCCESS"}
    dot = to_dot(tree, registry, status=status)
    assert f'color="{STATUS_COLOURS["RUNNING"]}", penwidth=3' in node_line(dot, "understand_instruction")
    assert f'color="{STATUS_COLOURS["FAILURE"]}"' in node_line(dot, "understand_instruction/answer_to_proposal")
    assert f'color="{STATUS_COLOURS["SUCCESS"]}"' in node_line(dot, "understand_instruction/ambiguous/is_ambiguous")
    assert f'color="{STATUS_COLOURS["INVALID"]}"' in node_line(dot, "understand_instruction/clear")
    cluster = dot.split('subgraph "cluster_subtree:understand_instruction/clear/map_to_known_task" {\n')[1]
    assert f'color="{STATUS_COLOURS["SUCCESS"]}"' in cluster.splitlines()[0]
    assert '"legend:RUNNING"' in dot
    assert "penwidth" not in node_line(dot, "understand_instruction/fallback")
    assert to_dot(tree, registry, status={}) == to_dot(tree, registry)
    with pytest.raises(EngineError, match="DONE"):
        to_dot(tree, registry, status={"understand_instruction": "DONE"})
    assert "[RUNNING]" in to_ascii(tree, registry, status=status).splitlines()[0]
    if HAS_DOT:
        run_dot(dot)


# --------------------------------------------------------------------------------------------------
# Files and formats


def test_render_dot_and_ascii_need_no_graphviz(shipped, registry, tmp_path, monkeypatch):
    monkeypatch.setattr(shutil, "which", lambda *args, **kwargs: None)
    tree = shipped["bt_action.yaml"]
    out = render(tree, registry, tmp_path / "sub" / "tree.dot")
    assert out.read_text(encoding="utf-8") == to_dot(tree, registry)
    out = render(tree, registry, tmp_path / "tree.txt", collapse_subtrees=True)
    assert out.read_text(encoding="utf-8") == to_ascii(tree, registry, collapse_subtrees=True)
    out = render(tree, registry, tmp_path / "view", fmt="ascii")
    assert out == tmp_path / "view" and out.read_text(encoding="utf-8") == to_ascii(tree, registry)


@pytest.mark.parametrize("suffix", [".svg", ".png"])
def test_missing_dot_says_how_to_install(shipped, registry, tmp_path, monkeypatch, suffix):
    monkeypatch.setattr(shutil, "which", lambda *args, **kwargs: None)
    with pytest.raises(EngineError) as info:
        render(shipped["baseline.yaml"], registry, tmp_path / f"tree{suffix}")
    message = str(info.value)
    assert "apt-get install -y graphviz" in message and "brew install graphviz" in message
    assert ".dot" in message
    assert not (tmp_path / f"tree{suffix}").exists()


def test_dot_vanishing_after_the_check_says_how_to_install(shipped, registry, tmp_path, monkeypatch):
    monkeypatch.setattr(shutil, "which", lambda *args, **kwargs: "/usr/bin/dot")
    monkeypatch.setenv("PATH", str(tmp_path))  # the graphviz package finds no `dot` to run
    with pytest.raises(EngineError, match="apt-get install -y graphviz"):
        render(shipped["baseline.yaml"], registry, tmp_path / "tree.svg")


def test_unknown_format(shipped, registry, tmp_path):
    tree = shipped["baseline.yaml"]
    with pytest.raises(EngineError) as info:
        render(tree, registry, tmp_path / "tree.pdf")
    assert all(name in str(info.value) for name in ("dot", "svg", "png", "ascii"))
    with pytest.raises(EngineError, match="supported: dot, svg, png, ascii"):
        render(tree, registry, tmp_path / "tree.svg", fmt="jpeg")


@needs_dot
def test_render_svg_and_png(shipped, registry, tmp_path):
    tree = shipped["bt_action.yaml"]
    svg = render(tree, registry, tmp_path / "tree.svg")
    assert svg.stat().st_size > 1000 and "<svg" in svg.read_text(encoding="utf-8")
    png = render(tree, registry, tmp_path / "tree.png", collapse_subtrees=True)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 1000
    forced = render(tree, registry, tmp_path / "tree.image", fmt="png")
    assert forced.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
