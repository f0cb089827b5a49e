import pytest

from engine.errors import RegistrationError
from engine.registry import NodeManifest, NodeRegistry, default_registry

BT_ACTION_LEAVES = {"llm_check", "llm_choice", "llm_text", "llm_json", "say", "await_user", "confirm",
                    "knowno", "validate_plan", "execute"}


def _dummy(type_name="thing", kind="action", **kw):
    return NodeManifest(type_name, kind, "A test node.", lambda spec, children, context: None, **kw)


def test_builtins_cover_composites_decorators_blackboard_and_bt_action_leaves(registry):
    types = set(registry.types())
    assert {"sequence", "selector", "parallel"} <= types
    assert {"inverter", "retry", "timeout", "repeat", "oneshot"} <= types
    assert {"check_key", "set_key", "unset_key", "key_exists", "subtree"} <= types
    assert BT_ACTION_LEAVES <= types


def test_manifests_declare_kind_ports_and_params(registry):
    check = registry.get("llm_check")
    assert check.kind == "condition" and check.llm
    assert "prompt" in check.required and "prompt" in check.prompt_params
    assert {p.name for p in check.ports} == {"output", "reason"}
    assert registry.get("inverter").children_range == (1, 1)
    assert registry.get("sequence").children_range == (1, None)
    assert registry.get("say").children_range == (0, 0)


def test_duplicate_registration_is_refused(registry):
    with pytest.raises(RegistrationError, match="already registered"):
        registry.register(_dummy("sequence", "composite"))


@pytest.mark.parametrize("manifest, message", [
    (_dummy("Bad-Name"), "must match"),
    (_dummy(kind="gadget"), "kind must be one of"),
    (NodeManifest("nodesc", "action", "", lambda *a: None), "needs a description"),
    (_dummy(required=("missing",)), "'missing' is not in its params"),
    (_dummy(params={"name": {"type": "string"}}), "reserved"),
])
def test_malformed_manifests_are_refused(manifest, message):
    with pytest.raises(RegistrationError, match=message):
        NodeRegistry().register(manifest)


def test_a_plugin_registers_through_the_same_call_and_gets_validated(tmp_path):
    registry = default_registry(plugins=False)
    registry.register(_dummy("wave_arm", params={"times": {"type": "integer", "minimum": 1}}, required=("times",)))
    from engine.config.schema import tree_schema

    schema = tree_schema(registry)
    assert schema["$defs"]["wave_arm"]["required"] == ["type", "times"]
    tree = tmp_path / "t.yaml"
    tree.write_text("tree: t\nroot: {type: wave_arm, times: 0}\n")
    from engine.config.load import check_file

    errors = check_file(tree, registry)
    assert [e.pointer for e in errors] == ["/root/times"]


def test_shipped_tree_schema_is_the_one_generated_from_the_registry(registry):
    import json

    from engine.config.resources import schemas_dir
    from engine.config.schema import tree_schema

    shipped = json.loads((schemas_dir() / "tree.schema.json").read_text())
    assert shipped == tree_schema(registry), "run: bt-action schema tree --write"


FORBIDDEN_KEYWORDS = {"prefixItems", "$dynamicRef", "$dynamicAnchor", "unevaluatedProperties", "unevaluatedItems"}


def _keywords(node):
    if isinstance(node, dict):
        for key, value in node.items():
            yield key
            if key not in ("properties", "$defs"):
                yield from _keywords(value)
            else:
                for sub in value.values():
                    yield from _keywords(sub)
    elif isinstance(node, list):
        for item in node:
            yield from _keywords(item)


@pytest.mark.parametrize("name", ["tree", "prompts", "domain", "cases"])
def test_schemas_use_editor_friendly_draft_2020_12_with_help_text(name):
    import json

    from jsonschema import Draft202012Validator

    from engine.config.resources import schemas_dir

    schema = json.loads((schemas_dir() / f"{name}.schema.json").read_text())
    Draft202012Validator.check_schema(schema)
    assert schema["$schema"].endswith("2020-12/schema")
    assert schema["title"] and schema["description"]
    assert not FORBIDDEN_KEYWORDS & set(_keywords(schema))
    for prop, sub in schema["properties"].items():
        assert "description" in sub, f"{name}: property '{prop}' has no description"
