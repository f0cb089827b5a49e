"""The domain model and loader (engine/domain/), its schema, and the shipped kitchen domain."""

from __future__ import annotations

import json
import textwrap
from pathlib import Path

import pytest
from jsonschema import Draft202012Validator

from engine.domain import (Action, Domain, Param, available_domains, check_domain_file, load_domain, parse_call,
                           resolve_domain)
from engine.domain.plan import Plan, check_plan, parse_plan
from engine.domain.simulation import Run, run
from engine.errors import ConfigErrors

ROOT = Path(__file__).resolve().parent.parent
KITCHEN = ROOT / "domains" / "kitchen" / "domain.yaml"
SCHEMA = ROOT / "schemas" / "domain.schema.json"
INVALID = ROOT / "tests" / "cases" / "invalid"

REFERENCE_ACTIONS = {
    "combine_breads", "cook_pancakes", "cook_quesadilla", "cook_rice", "fry_vegetables", "cook_bacon",
    "fry_eggs", "grill_mushrooms", "grill_sausages", "grill_tomatoes", "heat_beans",
    "initiate_sandwich", "inspect_cleanliness", "mop_floor", "place_on_plate", "place_on_sandwich",
    "prepare_tortilla", "report_completion", "retrieve_cleaning_supplies", "return_supplies", "serve",
    "spread_on_bread", "toast_bread", "vacuum_floor",
}
REFERENCE_ITEMS = [
    "avocado", "avocado_toast", "bacon", "beans", "berries", "bread", "cheese", "cooked_quesadilla",
    "cooked_pancakes", "cooked_rice", "egg", "fried_bacon", "fried_egg", "fried_vegetables",
    "grilled_mushrooms", "grilled_sausages", "grilled_tomatoes", "heated_beans", "jelly", "jelly_toast",
    "maple_syrup", "mushrooms", "peanut_butter", "peanut_butter_toast", "prepared_tortilla", "sausages",
    "toasted_bread", "tomatoes", "tortilla",
]
REFERENCE_TASKS = [
    "bacon and egg sandwich", "avocado toast with sausage on the side",
    "peanut butter and jelly sandwich", "vegetable stir fry with rice",
    "pancakes with maple syrup and berries", "full English breakfast",
    "tortilla with tomatoes beans and egg (huevos rancheros)", "bean and cheese quesadilla",
    "grilled tomato and mushroom bruschetta", "clean living room floor",
]


@pytest.fixture(scope="module")
def kitchen() -> Domain:
    return load_domain(KITCHEN)


# --------------------------------------------------------------------------------------------------
# The stock simulation is the engine's own (engine/domain/simulation.py, which check_plan runs)


def simulate(domain: Domain, calls: list[tuple[str, list]]) -> Run:
    """Replay calls (action name, arguments) against the domain's stock with the engine's simulation."""
    return run([(domain.actions[name], args) for name, args in calls], domain.items)


def first_shortage(domain: Domain, calls: list[tuple[str, list]]) -> str:
    """The item of the first step that uses more of an item than there is (the test fails if none does)."""
    shortages = simulate(domain, calls).shortages
    assert shortages, "no step is short of anything"
    return shortages[0].item


def task_calls(domain: Domain, task_id: str) -> list[tuple[str, list]]:
    return [(step.action, list(step.args)) for step in domain.tasks[task_id].steps]


# --------------------------------------------------------------------------------------------------
# The kitchen domain


def test_kitchen_file_has_no_errors():
    assert check_domain_file(KITCHEN) == []


def test_kitchen_starts_with_the_schema_modeline():
    assert KITCHEN.read_text(encoding="utf-8").splitlines()[0] == \
        "# yaml-language-server: $schema=../../schemas/domain.schema.json"


def test_kitchen_counts(kitchen):
    assert kitchen.name == "kitchen"
    assert len(kitchen.actions) == 24
    assert set(kitchen.actions) == REFERENCE_ACTIONS
    assert len(kitchen.items) >= 29
    assert list(kitchen.items)[:29] == REFERENCE_ITEMS
    assert len(kitchen.tasks) == 10
    assert [t.title for t in kitchen.tasks.values()] == REFERENCE_TASKS


def test_kitchen_persona_limits_and_plan_end(kitchen):
    assert kitchen.persona.name == "Gregory"
    assert kitchen.persona.greeting.startswith("Hello! I am Gregory")
    assert kitchen.persona.greeting.endswith("How can I help you today?")
    assert kitchen.limits.max_quantity == 10
    assert kitchen.limits.max_steps == 30
    assert kitchen.plan_end == ("serve", "report_completion")
    assert kitchen.path == KITCHEN


def test_kitchen_items_have_known_kinds_and_raw_ones_are_stocked(kitchen):
    for item in kitchen.items.values():
        assert item.kind in kitchen.item_kinds, item
        assert item.description
        if item.kind in ("ingredient", "spread", "topping"):
            assert item.stock > 0, item
        else:
            assert item.stock == 0, item
    assert kitchen.items["egg"].stock == 12
    for name, word in [("egg", "eggs"), ("toasted_bread", "toast"), ("maple_syrup", "syrup"),
                       ("sausages", "sausage"), ("jelly", "jam"), ("cooked_pancakes", "pancakes")]:
        assert word in kitchen.items[name].synonyms


def test_kitchen_number_params_are_bounded_by_the_limit(kitchen):
    for action in kitchen.actions.values():
        for param in action.params:
            if param.type == "number":
                assert 1 <= param.min <= param.max <= kitchen.limits.max_quantity, action.signature


def test_task_ids_are_snake_case_titles(kitchen):
    import re
    for task in kitchen.tasks.values():
        assert task.id == re.sub(r"[^a-z0-9]+", "_", task.title.lower()).strip("_")


def test_task_aliases(kitchen):
    aliases = {a for t in kitchen.tasks.values() for a in t.aliases}
    for alias in ["PB&J", "huevos rancheros", "full breakfast", "bruschetta", "stir fry", "quesadilla",
                  "avocado toast", "pancakes"]:
        assert alias in aliases
    assert kitchen.find_task("pb&j").id == "peanut_butter_and_jelly_sandwich"
    assert kitchen.find_task("Full English Breakfast").id == "full_english_breakfast"
    assert kitchen.find_task("bacon_and_egg_sandwich").title == "bacon and egg sandwich"
    assert kitchen.find_task("a pizza") is None


@pytest.mark.parametrize("task_id", [
    "bacon_and_egg_sandwich", "avocado_toast_with_sausage_on_the_side",
    "peanut_butter_and_jelly_sandwich", "vegetable_stir_fry_with_rice",
    "pancakes_with_maple_syrup_and_berries", "full_english_breakfast",
    "tortilla_with_tomatoes_beans_and_egg_huevos_rancheros", "bean_and_cheese_quesadilla",
    "grilled_tomato_and_mushroom_bruschetta", "clean_living_room_floor"])
def test_every_task_parses_checks_and_simulates(kitchen, task_id):
    task = kitchen.tasks[task_id]
    assert task.steps
    for index, step in enumerate(task.steps):
        assert parse_call(step.text) == (step.action, list(step.args))
        assert kitchen.check_call(step.text) == []
        assert step.pointer == f"/tasks/{task_id}/steps/{index}"
    assert task.steps[-1].action in kitchen.plan_end
    assert len(task.steps) <= kitchen.limits.max_steps
    assert check_plan(Plan([step.text for step in task.steps]), kitchen).messages() == []
    result = simulate(kitchen, task_calls(kitchen, task_id))
    assert result.shortages == []  # nothing is used before it exists
    final = result.stock
    # Quantities add up: nothing cooked or toasted is left over and the tools are put back.
    leftovers = {name: n for name, n in final.items()
                 if n and kitchen.items[name].kind in ("prepared", "toast", "equipment")}
    assert leftovers == {}, leftovers


def test_simulation_catches_the_reference_inconsistencies(kitchen):
    # The reference's avocado toast: grills 2 sausages, plates 1, never plates the toast.
    reference = [("toast_bread", [1]), ("grill_sausages", [2]), ("spread_on_bread", ["avocado"]),
                 ("place_on_plate", ["grilled_sausages", 1]), ("serve", [])]
    result = simulate(kitchen, reference)
    assert result.shortages == []
    assert result.stock["grilled_sausages"] == 1 and result.stock["avocado_toast"] == 1
    # The reference's quesadilla plates the tortilla before cooking it.
    assert first_shortage(kitchen, [("heat_beans", [1]), ("prepare_tortilla", [1]),
                                    ("place_on_plate", ["prepared_tortilla", 1]),
                                    ("place_on_plate", ["heated_beans", 1]), ("place_on_plate", ["cheese", 1]),
                                    ("cook_quesadilla", []), ("place_on_plate", ["cooked_quesadilla", 1])]) \
        == "prepared_tortilla"
    # Plating a fried egg that was never fried; vacuuming without the supplies.
    assert first_shortage(kitchen, [("place_on_plate", ["fried_egg", 1])]) == "fried_egg"
    assert first_shortage(kitchen, [("vacuum_floor", [])]) == "cleaning_supplies"
    assert first_shortage(kitchen, [("cook_bacon", [1]), ("place_on_sandwich", ["fried_bacon", 1])]) == "sandwich"


def test_bind_resolves_params_templates_and_adds_collisions(kitchen):
    assert kitchen.actions["toast_bread"].bind([3]) == ({"bread": 3}, {"toasted_bread": 3})
    assert kitchen.actions["spread_on_bread"].bind(["jelly"]) == (
        {"toasted_bread": 1, "jelly": 1}, {"jelly_toast": 1})
    assert kitchen.actions["combine_breads"].bind(["jelly_toast", "jelly_toast"]) == (
        {"jelly_toast": 2}, {"sandwich": 1})
    assert kitchen.actions["place_on_sandwich"].bind(["fried_egg", 2]) == (
        {"fried_egg": 2, "sandwich": 1}, {"sandwich": 1})
    assert kitchen.actions["serve"].bind([]) == ({}, {})


def test_signatures(kitchen):
    assert kitchen.actions["toast_bread"].signature == "toast_bread(count: number 1..6)"
    assert kitchen.actions["serve"].signature == "serve()"
    assert kitchen.actions["initiate_sandwich"].signature == "initiate_sandwich(base: one of toasted_bread)"
    assert kitchen.actions["place_on_plate"].signature == \
        "place_on_plate(item: item of kind prepared|toast|topping, count: number 1..10)"
    assert Action("x", "d", (Param("thing", "item"),)).signature == "x(thing: item)"


def test_check_call_messages(kitchen):
    def problems(text):
        return [tuple(p) for p in kitchen.check_call(text)]

    assert problems("toast_bread(2)") == []
    assert problems("toast_breads(2)") == [("unknown action 'toast_breads'", "did you mean 'toast_bread'?")]
    assert problems("toast_bread(2, 3)") == [
        ("toast_bread takes 1 argument (count: number 1..6), got 2", "")]
    assert problems("serve(1)") == [("serve takes no arguments, got 1", "")]
    assert problems("place_on_plate(fried_egg)") == [
        ("place_on_plate takes 2 arguments (item: item of kind prepared|toast|topping, "
         "count: number 1..10), got 1", "")]
    assert problems("toast_bread(0)") == [("toast_bread: count must be between 1 and 6, got 0", "")]
    assert problems("toast_bread(1.5)") == [
        ("toast_bread: count must be a whole number, got 1.5", "use a whole number from 1 to 6")]
    assert problems("toast_bread(two)") == [("toast_bread: count must be a number, got 'two'", "")]
    assert problems("place_on_plate(fried_eggs, 1)") == [
        ("unknown item 'fried_eggs'", "did you mean 'fried_egg'?")]
    assert problems("place_on_plate(toast, 1)") == [  # a synonym is not an item name
        ("unknown item 'toast'", "did you mean 'toasted_bread'?")]
    assert problems("place_on_plate(bacon, 2)") == [
        ("place_on_plate: item must be an item of kind prepared, toast or topping, got 'bacon' "
         "(ingredient)", "did you mean 'fried_bacon'?")]
    assert problems("initiate_sandwich(bread)") == [
        ("initiate_sandwich: base must be one of toasted_bread, got 'bread'", "")]
    assert problems("place_on_plate(1, 1)") == [("place_on_plate: item must be an item, got 1", "")]
    assert problems("toast_bread(2") == [
        ("cannot parse 'toast_bread(2': missing ')'", "write each step as a call: action(arg, arg)")]


def test_lookup_item(kitchen):
    assert kitchen.lookup_item("toast").name == "toasted_bread"
    assert kitchen.lookup_item("Eggs").name == "egg"
    assert kitchen.lookup_item("maple syrup").name == "maple_syrup"
    assert kitchen.lookup_item("bread").name == "bread"
    assert kitchen.lookup_item("caviar") is None


# --------------------------------------------------------------------------------------------------
# parse_call


@pytest.mark.parametrize("text, expected", [
    ("serve()", ("serve", [])),
    ("serve( )", ("serve", [])),
    ("  toast_bread( 2 )  ", ("toast_bread", [2])),
    ("place_on_plate(fried_egg,1)", ("place_on_plate", ["fried_egg", 1])),
    ("place_on_plate( fried_egg ,  1 )", ("place_on_plate", ["fried_egg", 1])),
    ("toast_bread(-1)", ("toast_bread", [-1])),
    ("toast_bread(007)", ("toast_bread", [7])),
    ("toast_bread(1.5)", ("toast_bread", [1.5])),
    ("combine_breads(jelly_toast, peanut_butter_toast)",
     ("combine_breads", ["jelly_toast", "peanut_butter_toast"])),
    ("Serve()", ("Serve", [])),
])
def test_parse_call(text, expected):
    assert parse_call(text) == expected
    name, args = parse_call(text)
    assert all(type(a) in (int, float, str) for a in args)


@pytest.mark.parametrize("text, message", [
    ("", "the step is empty"),
    ("   ", "the step is empty"),
    ("serve", "missing '(' after 'serve'"),
    ("toast_bread(2", "missing ')'"),
    ("serve();", "unexpected text after ')': ';'"),
    ("toast_bread(2) toast_bread(3)", "unexpected text after ')': 'toast_bread(3)'"),
    ("toast_bread((2))", "unexpected '(' inside the arguments"),
    ("toast_bread(2,)", "argument 2 is empty"),
    ("toast_bread(,2)", "argument 1 is empty"),
    ("place_on_plate(fried egg, 1)", "argument 1 'fried egg' is not a number or a name"),
    ("place_on_plate('fried_egg', 1)", "argument 1 \"'fried_egg'\" is not a number or a name"),
    ("2toast(1)", "'2toast' is not an action name"),
    ("toast bread(1)", "'toast bread' is not an action name"),
    (None, "expected a call written as text, got None"),
    (3, "expected a call written as text, got 3"),
])
def test_parse_call_rejects(text, message):
    with pytest.raises(ValueError) as info:
        parse_call(text)
    assert str(info.value) == message


# --------------------------------------------------------------------------------------------------
# Prompt context


def test_template_context(kitchen):
    context = kitchen.template_context()
    assert context["name"] == "kitchen"
    assert context["persona"]["name"] == "Gregory"
    assert context["limits"] == {"max_quantity": 10, "max_steps": 30}
    assert len(context["tasks"]) == 10 and len(context["actions"]) == 24
    assert context["tasks"][0]["steps"][0] == "toast_bread(2)"
    assert {"id", "title", "description", "aliases", "steps"} <= set(context["tasks"][0])
    assert {"name", "signature", "description"} <= set(context["actions"][0])
    assert {"name", "kind", "description"} <= set(context["items"][0])
    json.dumps(context)  # plain data only


def test_catalogue_is_deterministic_and_complete(kitchen):
    catalogue = kitchen.template_context()["catalogue"]
    assert catalogue == load_domain(KITCHEN).template_context()["catalogue"]
    for number, task in enumerate(kitchen.tasks.values(), 1):
        assert f"{number}. {task.title}: {task.description}" in catalogue
    for action in kitchen.actions.values():
        assert action.signature in catalogue
    for item in kitchen.items.values():
        assert f"- {item.name} ({item.kind})" in catalogue
    assert catalogue.index("Known tasks:") < catalogue.index("Actions:") < catalogue.index("Items:")


def test_template_context_renders_in_strict_jinja(kitchen):
    import jinja2
    env = jinja2.Environment(undefined=jinja2.StrictUndefined)
    text = env.from_string("You are {{ domain.persona.name }}, {{ domain.persona.role }}.\n"
                           "{{ domain.catalogue }}\n{% for t in domain.tasks %}{{ t.title }};{% endfor %}"
                           ).render(domain=kitchen.template_context())
    assert text.startswith("You are Gregory, a kitchen assistant robot")
    assert "clean living room floor;" in text


# --------------------------------------------------------------------------------------------------
# Finding domains


def test_available_and_resolve(tmp_path):
    assert available_domains()["kitchen"] == KITCHEN
    assert resolve_domain("kitchen") == KITCHEN
    assert resolve_domain(KITCHEN.parent) == KITCHEN
    assert resolve_domain(str(KITCHEN)) == KITCHEN
    assert load_domain("kitchen").name == "kitchen"
    assert load_domain(KITCHEN.parent).name == "kitchen"
    with pytest.raises(ConfigErrors) as info:
        resolve_domain("kichen")
    assert "unknown domain 'kichen'" in str(info.value)
    assert "did you mean 'kitchen'?" in str(info.value)
    assert "known domains: barista, hotel, household, kitchen;" in str(info.value)
    with pytest.raises(ConfigErrors, match="folder has no domain.yaml"):
        resolve_domain(tmp_path)


# --------------------------------------------------------------------------------------------------
# The schema itself


def _walk_properties(schema, where="#"):
    if isinstance(schema, dict):
        for name, sub in schema.get("properties", {}).items():
            yield f"{where}/properties/{name}", sub
        for key, sub in schema.items():
            if isinstance(sub, (dict, list)):
                yield from _walk_properties(sub, f"{where}/{key}")
    elif isinstance(schema, list):
        for index, sub in enumerate(schema):
            yield from _walk_properties(sub, f"{where}/{index}")


def test_schema_is_valid_and_documented():
    schema = json.loads(SCHEMA.read_text(encoding="utf-8"))
    Draft202012Validator.check_schema(schema)
    assert schema["$id"] == "https://bt-action.dev/schemas/domain.schema.json"
    for where, sub in _walk_properties(schema):
        assert sub.get("title") and sub.get("description"), where
    for name, sub in schema["$defs"].items():
        assert sub.get("title") and sub.get("description"), name
    text = SCHEMA.read_text(encoding="utf-8")
    for keyword in ("prefixItems", "$dynamicRef", "unevaluatedProperties", "unevaluatedItems"):
        assert keyword not in text
    for word in ("kitchen", "toast", "bread", "egg", "serve"):  # nothing domain-specific
        assert word not in text.lower(), word


# --------------------------------------------------------------------------------------------------
# Invalid domains


TINY = """\
domain: tiny
title: Tiny
persona: {name: Robo, role: a test robot, greeting: Hi!}
plans: {end_with: [serve]}
item_kinds: {raw: Raw food., done: Cooked food.}
items:
  egg: {kind: raw, description: An egg., stock: 2}
  fried_egg: {kind: done, description: A fried egg.}
actions:
  fry_eggs:
    description: Fries eggs.
    params: [{name: count, type: number, min: 1, max: 2}]
    consumes: {egg: $count}
    produces: {fried_egg: $count}
  place_on_plate:
    description: Plates food.
    params: [{name: food, type: item, kinds: [done]}, {name: count, type: number, min: 1, max: 2}]
    consumes: {$food: $count}
  serve: {description: Serves.}
tasks:
  egg:
    title: fried egg
    aliases: [egg]
    description: Fries an egg.
    steps:
      - fry_eggs(1)
      - place_on_plate(fried_egg, 1)
      - serve()
"""


def errors_of(tmp_path, monkeypatch, text):
    monkeypatch.chdir(tmp_path)
    Path("domain.yaml").write_text(textwrap.dedent(text), encoding="utf-8")
    return [str(e) for e in check_domain_file("domain.yaml")]


def test_tiny_domain_is_valid(tmp_path, monkeypatch):
    assert errors_of(tmp_path, monkeypatch, TINY) == []
    domain = load_domain(tmp_path)
    assert domain.limits.max_quantity == 10 and domain.limits.max_steps == 30  # defaults
    assert domain.items["fried_egg"].stock == 0 and domain.items["egg"].synonyms == ()
    result = simulate(domain, task_calls(domain, "egg"))
    assert result.shortages == [] and result.stock["egg"] == 1


@pytest.mark.parametrize("old, new, expected", [
    ("title: Tiny\n", "", [
        "domain.yaml:1:1: error: /: missing required property 'title' (title: Human-readable name "
        "of the domain.)"]),
    ("stock: 2}", "stock: -1}", [
        "domain.yaml:7:49: error: /items/egg/stock: -1 is less than the minimum of 0 (How many units "
        "are available before a plan starts. Default 0: the item must be produced by an action "
        "first.)"]),
    ("  serve: {description: Serves.}", "  serve: {description: Serves., params: [], effects: {}}", [
        "domain.yaml:19:45: error: /actions/serve/effects: unknown property 'effects' "
        "(known: consumes, description, params, produces)"]),
    ("{egg: $count}", "{eggs: $count}", [
        "domain.yaml:13:16: error: /actions/fry_eggs/consumes/eggs: unknown item 'eggs' "
        "(did you mean 'egg'?)"]),
    ("{fried_egg: $count}", "{fried_egg: $cuont}", [
        "domain.yaml:14:27: error: /actions/fry_eggs/produces/fried_egg: unknown parameter '$cuont' "
        "(did you mean '$count'?)"]),
    ("{$food: $count}", "{$food: $food}", [
        "domain.yaml:18:23: error: /actions/place_on_plate/consumes/$food: '$food' is an item "
        "parameter; a quantity must be a number or a number parameter"]),
    ("{$food: $count}", "{$count: 1}", [
        "domain.yaml:18:16: error: /actions/place_on_plate/consumes/$count: '$count' is a number "
        "parameter; an effect's key must name an item (use the parameter as the quantity instead)"]),
    ("kinds: [done]", "kinds: [cooked]", [
        "domain.yaml:17:47: error: /actions/place_on_plate/params/0/kinds/0: unknown item kind "
        "'cooked' (known: done, raw)"]),
    ("kinds: [done]", "kinds: [done], one_of: [fried_egg]", [
        "domain.yaml:17:54: error: /actions/place_on_plate/params/0/one_of: give either 'kinds' or "
        "'one_of', not both (one_of lists the items themselves)"]),
    ("min: 1, max: 2}]\n    consumes: {egg", "min: 1, max: 20}]\n    consumes: {egg", [
        "domain.yaml:12:55: error: /actions/fry_eggs/params/0/max: max 20 exceeds "
        "limits.max_quantity (10) (lower max or raise limits.max_quantity)"]),
    ("{kind: raw, description: An egg.", "{kind: rwa, description: An egg.", [
        "domain.yaml:7:15: error: /items/egg/kind: unknown item kind 'rwa' (did you mean 'raw'?)"]),
    ("end_with: [serve]", "end_with: [serve_it]", [
        "domain.yaml:4:20: error: /plans/end_with/0: unknown action 'serve_it' (did you mean 'serve'?)"]),
    ("      - fry_eggs(1)\n", "      - fry_egg(1)\n", [
        "domain.yaml:26:9: error: /tasks/egg/steps/0: unknown action 'fry_egg' (did you mean "
        "'fry_eggs'?)",
    ]),
    ("      - fry_eggs(1)\n", "      - fry_eggs(3)\n", [
        "domain.yaml:26:9: error: /tasks/egg/steps/0: fry_eggs: count must be between 1 and 2, got 3"]),
    ("place_on_plate(fried_egg, 1)", "place_on_plate(egg, 1)", [
        "domain.yaml:27:9: error: /tasks/egg/steps/1: place_on_plate: food must be an item of kind "
        "done, got 'egg' (raw)"]),
    ("      - serve()\n", "      - serve\n", [
        "domain.yaml:28:9: error: /tasks/egg/steps/2: cannot parse 'serve': missing '(' after 'serve' "
        "(write each step as a call: action(arg, arg))"]),
    ("      - serve()\n", "", [
        "domain.yaml:27:9: error: /tasks/egg/steps/1: a task must end with serve, not "
        "'place_on_plate' (add a final step calling serve)"]),
    ("    steps:\n      - fry_eggs(1)\n      - place_on_plate(fried_egg, 1)\n      - serve()\n",
     "    steps: []\n", [
         "domain.yaml:25:12: error: /tasks/egg/steps: task 'egg' has no steps (add the calls that "
         "perform it)"]),
    ("  fried_egg: {kind: done, description: A fried egg.}",
     "  fried_egg: {kind: done, description: A fried egg., synonyms: [Egg]}", [
         "domain.yaml:8:65: error: /items/fried_egg/synonyms/0: synonym 'Egg' already names item "
         "'egg' (a word may name only one item)"]),
])
def test_invalid_domain(tmp_path, monkeypatch, old, new, expected):
    assert TINY.count(old) == 1
    assert errors_of(tmp_path, monkeypatch, TINY.replace(old, new)) == expected


def test_duplicate_alias_and_title(tmp_path, monkeypatch):
    text = TINY + textwrap.indent(textwrap.dedent("""\
        egg_again:
          title: Fried Egg
          aliases: [one egg, EGG]
          description: Fries an egg again.
          steps: [fry_eggs(1), "place_on_plate(fried_egg, 1)", serve()]
        """), "  ")
    assert errors_of(tmp_path, monkeypatch, text) == [
        "domain.yaml:30:12: error: /tasks/egg_again/title: title 'Fried Egg' is already used by task "
        "'egg' (each task needs its own title)",
        "domain.yaml:31:24: error: /tasks/egg_again/aliases/1: alias 'EGG' is already used by task "
        "'egg' (an alias may name only one task)",
    ]


def test_all_errors_at_once_and_load_raises(tmp_path, monkeypatch):
    text = TINY.replace("stock: 2}", "stock: lots}").replace("fry_eggs(1)", "fry_eggs(9)")
    errors = errors_of(tmp_path, monkeypatch, text)
    assert len(errors) == 2
    with pytest.raises(ConfigErrors) as info:
        load_domain("domain.yaml")
    assert [str(e) for e in info.value] == errors


def test_check_file_never_raises_for_config_problems(tmp_path, monkeypatch):
    assert errors_of(tmp_path, monkeypatch, "domain: [unclosed\n")[0].startswith(
        "domain.yaml:2:1: error: /: YAML syntax error")
    assert errors_of(tmp_path, monkeypatch, "- just\n- a list\n") == [
        "domain.yaml:1:1: error: /: not a domain file: it has no top-level 'domain' key (a domain file "
        "starts with `domain: NAME`)"]
    assert check_domain_file(tmp_path / "missing.yaml")[0].message.startswith("cannot read file")


# --------------------------------------------------------------------------------------------------
# The shared invalid fixtures (the shared runner checks them too; this keeps this file self-contained)


@pytest.mark.parametrize("fixture", sorted(p.name for p in INVALID.glob("domain_*.yaml")))
def test_invalid_fixture(fixture, monkeypatch):
    monkeypatch.chdir(ROOT)
    path = Path("tests/cases/invalid") / fixture
    expected = path.with_suffix(".expected").read_text(encoding="utf-8").splitlines()
    assert [str(e) for e in check_domain_file(path)] == expected


def test_there_are_enough_invalid_fixtures():
    assert len(list(INVALID.glob("domain_*.yaml"))) >= 12


# --------------------------------------------------------------------------------------------------
# parse_call round-trips whatever a well-formed call can hold

from hypothesis import given  # noqa: E402
from hypothesis import strategies as st

_names = st.from_regex(r"[a-z_][a-z0-9_]{0,12}", fullmatch=True)
_args = st.lists(st.one_of(st.integers(-1000, 1000), _names), max_size=4)


@given(_names, _args, st.sampled_from(["", " ", "  "]))
def test_parse_call_round_trip(name, args, space):
    text = f"{space}{name}({space}{(',' + space).join(map(str, args))}{space}){space}"
    assert parse_call(text) == (name, args)


def test_a_task_title_that_says_what_to_do_is_told_from_one_that_names_a_thing():
    from engine.domain import load_domain

    household, kitchen = load_domain("household"), load_domain("kitchen")
    assert household.tasks["take_out_the_rubbish"].doing and household.tasks["load_and_run_the_dishwasher"].doing
    assert household.tasks["vacuum_downstairs"].doing  # a verb and where
    assert not any(t.doing for t in kitchen.tasks.values())  # "bacon and egg sandwich" names a thing


def test_a_changed_doing_task_is_started_in_words_that_say_what_to_do():
    from engine.runtime.session import Session
    from engine.semantic.fit import NoLLM, heads_alone

    with Session("bt_action_plus", "household", NoLLM(), calibration=heads_alone("household")) as s:
        proposed = s.send("Tidy the living room, but leave the books where they are.")
        done = s.send("yes please")
    assert proposed.proposal and proposed.text.startswith("This is a new set of steps: tidy the living room without")
    assert done.done and done.text.endswith("Great, I will tidy the living room without books now.")


def test_replies_ask_to_do_a_doing_task_and_offer_a_thing():
    from engine.runtime.session import Session
    from engine.semantic.fit import NoLLM, heads_alone

    with Session("bt_action_plus", "household", NoLLM(), calibration=heads_alone("household")) as s:
        asked = s.send("uh the dish the um table thingy")
        done = s.send("the second one")
    assert asked.text == "Just to be sure: shall I clear the dining table, or load and run the dishwasher?"
    assert done.done and done.text.endswith("Great, I will load and run the dishwasher now.")
    with Session("bt_action_plus", "household", NoLLM(), calibration=heads_alone("household")) as s:
        toys = s.send("The kids left their toys everywhere, can you put them away?")
    assert toys.text == "Just to be sure: shall I put the toys away?"  # "put", "away": no other task meant


def test_an_action_asked_for_by_a_compound_and_a_bare_number_is_composed():
    from engine.runtime.session import Session
    from engine.semantic.fit import NoLLM, heads_alone

    with Session("bt_action_plus", "household", NoLLM(), calibration=heads_alone("household")) as s:
        asked = s.send("Water the houseplants, there are five of them.")  # houseplants: the plants of water_plants
        done = s.send("yes")
    assert asked.proposal and "water_plants(5)" in parse_plan(asked.proposal).steps
    assert done.done and done.plan == asked.proposal and done.text.endswith("Great, I will water plants now.")
