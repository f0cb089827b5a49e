"""BehaviorTree.CPP v4 XML interchange: shipped trees round-trip, the model is complete, errors are located."""

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import py_trees
import pytest
import yaml
from py_trees.parsers.behaviour_tree_xml import parse_behaviour_tree_xml
from py_trees.ports import PortInformation, PortsMixin

from engine.cli import main
from engine.config.load import load_tree
from engine.errors import ConfigErrors
from engine.interchange import export_btcpp, import_btcpp, tree_yaml

SHIPPED = ["baseline", "bt_action", "bt_action_plus"]
# Every composite and decorator with values that are not defaults, and values JSON could misread
EVERY_KIND = """
tree: every_kind
description: Each composite and decorator, with parameters.
blackboard:
  flag: {description: A flag., default: {nested: [1, "two"]}}
  word: {default: "true"}
  empty: {}
root:
  type: sequence
  memory: true
  children:
    - type: selector
      name: choose
      memory: true
      children:
        - {type: parallel, policy: success_on_one, synchronise: true, children: [{type: success}, {type: running}]}
        - {type: parallel, children: [{type: failure, description: never}]}
    - {type: oneshot, policy: on_success, children: [{type: set_key, key: flag, value: {a: [1, 2]}}]}
    - {type: oneshot, children: [{type: set_key, key: word, value: "42"}]}
    - {type: timeout, seconds: 0.25, children: [{type: retry, attempts: 3, children: [{type: success}]}]}
    - {type: repeat, times: 2, children: [{type: inverter, children: [{type: check_key, key: word, value: "true"}]}]}
    - {type: failure_is_success, children: [{type: success_is_failure, children: [{type: key_exists, key: flag}]}]}
    - {type: success_is_running, children: [{type: failure_is_running, children: [{type: success}]}]}
    - {type: running_is_failure, children: [{type: running_is_success, children: [{type: unset_key, key: word}]}]}
    - {type: subtree, name: again, ref: tail}
subtrees:
  tail:
    type: sequence
    children: [{type: check_key, key: word, value: "{x}", op: "!="}, {type: success}]
"""


def _round_trip(tmp_path: Path, source: Path) -> tuple:
    """The tree loaded from source, and loaded again after YAML -> XML -> YAML (beside the shipped files)."""
    for shipped in Path("trees").iterdir():
        (tmp_path / shipped.name).symlink_to(shipped.resolve())
    original = load_tree(source)
    xml = export_btcpp(original)
    imported = tmp_path / f"imported_{source.name}"
    imported.write_text(tree_yaml(import_btcpp(xml, "tree.xml"), "tree.xml"), encoding="utf-8")
    return original, load_tree(imported), xml, imported


def _same_spec(a, b) -> None:
    assert (a.name, a.description, a.blackboard) == (b.name, b.description, b.blackboard)
    assert a.root == b.root
    assert a.subtrees == b.subtrees


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_tree_round_trips_to_the_same_spec(name, tmp_path):
    original, again, _, imported = _round_trip(tmp_path, Path(f"trees/{name}.yaml"))
    _same_spec(original, again)
    assert yaml.safe_load(imported.read_text()) == yaml.safe_load(Path(f"trees/{name}.yaml").read_text())


def test_every_composite_and_decorator_round_trips(tmp_path):
    source = tmp_path / "every.yaml"
    source.write_text(EVERY_KIND, encoding="utf-8")
    (tmp_path / "src").mkdir()
    original, again, xml, imported = _round_trip(tmp_path / "src", source)
    _same_spec(original, again)
    assert yaml.safe_load(imported.read_text()) == yaml.safe_load(EVERY_KIND)
    for native in ("<Sequence>", "<Fallback name=\"choose\">", 'success_count="1"', 'success_count="-1"',
                   '_synchronise="true"', 'num_attempts="3"', 'msec="250"', 'num_cycles="2"', "<Inverter>",
                   "<ForceSuccess>", "<ForceFailure>", "<KeepRunningUntilFailure>", 'then_skip="false"',
                   '<Oneshot policy="on_success">', "<FailureIsRunning>", "<AlwaysSuccess />",
                   '<CheckKey key="{word}" value="&quot;true&quot;" />', '_description="never"', 'value="json:{&quot;a&quot;: [1, 2]}"'):
        assert native in xml


@pytest.mark.parametrize("name", SHIPPED)
def test_exported_xml_has_a_model_entry_per_node_type_with_its_ports(name):
    root = ET.fromstring(export_btcpp(load_tree(f"trees/{name}.yaml")))
    assert root.tag == "root" and root.get("BTCPP_format") == "4" and root.get("main_tree_to_execute") == name
    model = {e.get("ID"): e for e in root.find("TreeNodesModel") if e.tag != "SubTree"}
    used = [node for tree in root.findall("BehaviorTree") for node in tree.iter() if node.tag not in
            ("BehaviorTree", "SubTree")]
    assert used and set(model) == {node.tag for node in used}
    for node in used:
        entry = model[node.tag]
        assert entry.tag in ("Action", "Condition", "Decorator", "Control")
        assert (entry.tag == "Control") == (len(node) > 1 or node.tag.startswith("Reactive"))
        declared = {p.get("name"): p.tag for p in entry}
        for attribute, value in node.attrib.items():
            if attribute == "name" or attribute.startswith("_"):
                continue
            assert attribute in declared, (node.tag, attribute)
            if re.fullmatch(r"\{\w+\}", value):
                assert declared[attribute] in ("input_port", "output_port")
    subtree_ids = {tree.get("ID") for tree in root.findall("BehaviorTree")}
    assert {use.get("ID") for use in root.iter("SubTree") if use.get("_autoremap")} <= subtree_ids


def _py_trees_registry(xml: str) -> dict:
    """Stand-in py_trees classes for each node ID of the model, with the ports it declares (nothing else)."""
    bases = {"Control": py_trees.composites.Sequence, "Decorator": py_trees.decorators.PassThrough,
             "Action": py_trees.behaviours.Success, "Condition": py_trees.behaviours.Success}
    types = {"int": int, "double": float, "bool": bool}
    registry = {}
    for entry in ET.fromstring(xml).find("TreeNodesModel"):
        if entry.tag not in bases:
            continue
        ports = {tag: {p.get("name"): PortInformation(types.get(p.get("type"), str), required=False)
                       for p in entry if p.tag == tag} for tag in ("input_port", "output_port")}

        def init(self, name, behaviour_class_name=None, base=bases[entry.tag], **kwargs):
            kept = {k: v for k, v in kwargs.items() if k in ("child", "children")}
            if base is py_trees.composites.Sequence:
                kept["memory"] = False
            super(type(self), self).__init__(name=name, behaviour_class_name=behaviour_class_name, **kept)

        registry[entry.get("ID")] = type(entry.get("ID"), (PortsMixin, bases[entry.tag]),
                                         {"INPUT_PORTS": ports["input_port"], "OUTPUT_PORTS": ports["output_port"],
                                          "__init__": init}, register=False)
    return registry


@pytest.mark.parametrize("name", SHIPPED)
def test_py_trees_xml_parser_builds_the_export(name, tmp_path):
    """py_trees' own BT.CPP parser builds the export given classes for its node IDs. It refuses any attribute
    with more than one pair of braces, so the Jinja templates in texts are neutralised first."""
    xml = export_btcpp(load_tree(f"trees/{name}.yaml"))
    path = tmp_path / "tree.xml"
    path.write_text(re.sub(r"\{\{|\{%", "((", re.sub(r"\}\}|%\}", "))", xml)), encoding="utf-8")
    tree = parse_behaviour_tree_xml(str(path), node_registry=_py_trees_registry(xml))
    names = {node.name.rsplit(".", 1)[-1] for node in tree.iterate()}
    assert {n.name for n in load_tree(f"trees/{name}.yaml").root.walk() if n.named and n.type != "subtree"} <= names


@pytest.mark.parametrize("xml, line, message", [
    ('<root BTCPP_format="4">\n  <BehaviorTree ID="t">\n    <Bogus/>\n  </BehaviorTree>\n</root>', 3,
     "unknown node 'Bogus'"),
    ('<root BTCPP_format="4">\n<BehaviorTree ID="t">\n<Say text="hi" colour="red"/>\n</BehaviorTree>\n</root>', 3,
     "(say) has no parameter 'colour'"),
    ('<root>\n<BehaviorTree ID="t">\n<ReactiveSequence>\n\n<LlmText prompt="p" output="reply"/>'
     '</ReactiveSequence>\n</BehaviorTree>\n</root>', 5, "port 'output' must be a blackboard reference"),
    ('<root>\n<BehaviorTree ID="t">\n<Parallel success_count="2"><AlwaysSuccess/></Parallel>\n</BehaviorTree>'
     '\n</root>', 3, 'success_count="2" failure_count="1" has no bt-action equivalent'),
    ('<root>\n<BehaviorTree ID="t">\n<Inverter/>\n</BehaviorTree>\n</root>', 3, "takes 1 children, not 0"),
    ('<root>\n<BehaviorTree ID="t">\n<SubTree ID="nowhere"/>\n</BehaviorTree>\n</root>', 3, "names no other"),
    ('<root BTCPP_format="3">\n<BehaviorTree ID="t"><AlwaysSuccess/></BehaviorTree>\n</root>', 1,
     "BTCPP_format '3' is not supported"),
    ('<root>\n<BehaviorTree ID="t">\n  <AlwaysSuccess>\n</BehaviorTree>\n</root>', 4, "not well-formed XML"),
])
def test_import_errors_are_located(xml, line, message):
    with pytest.raises(ConfigErrors) as caught:
        import_btcpp(xml, "bad.xml")
    first = caught.value.errors[0]
    assert (first.file, first.line) == ("bad.xml", line) and message in first.message
    assert str(first).startswith(f"bad.xml:{line}:") and "\n" not in str(first)


@pytest.mark.parametrize("doctype", [
    '<!DOCTYPE root [<!ENTITY x "boom">]>',
    '<!DOCTYPE root SYSTEM "file:///etc/passwd">',
    '<!DOCTYPE root [<!ENTITY a "1"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;">]>',
])
def test_hostile_xml_with_a_doctype_is_refused(doctype):
    xml = f'<?xml version="1.0"?>\n{doctype}\n<root><BehaviorTree ID="t"><Say text="&x;"/></BehaviorTree></root>'
    with pytest.raises(ConfigErrors) as caught:
        import_btcpp(xml, "evil.xml")
    assert [(e.line, "DOCTYPE is not accepted" in e.message) for e in caught.value] == [(2, True)]


def test_cli_export_then_import_writes_a_valid_tree(tmp_path, capsys):
    (tmp_path / "prompts").symlink_to(Path("trees/prompts").resolve())
    xml, back = tmp_path / "bt_action.xml", tmp_path / "bt_action.yaml"
    assert main(["export", "bt_action", "--format", "btcpp", "-o", str(xml)]) == 0
    assert main(["import", str(xml), "-o", str(back)]) == 0
    assert main(["validate", str(back)]) == 0
    assert f"{back}: ok" in capsys.readouterr().out
    xml.write_text(xml.read_text().replace("<AwaitUser ", "<AwaitUsr ", 1))
    assert main(["import", str(xml)]) == 1
    assert re.search(rf"{re.escape(str(xml))}:\d+:\d+: error: /.*/AwaitUsr\[1\]: unknown node "
                     r"'AwaitUsr' \(did you mean 'AwaitUser'\?\)", capsys.readouterr().err)


def test_the_documented_example_is_what_export_writes(tmp_path):
    section = Path("docs/authoring.md").read_text(encoding="utf-8").split("## Interchange with BehaviorTree.CPP")[1]
    tree_text, xml = re.search(r"```yaml\n(.*?)```.*?```xml\n(.*?)```", section, re.DOTALL).groups()
    (tmp_path / "prompts").symlink_to(Path("trees/prompts").resolve())
    (tmp_path / "example.yaml").write_text(tree_text, encoding="utf-8")
    assert export_btcpp(load_tree(tmp_path / "example.yaml")) == xml
