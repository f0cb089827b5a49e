"""The planner (engine/domain/planner.py), edit_schema, and the plan_edit node."""

from __future__ import annotations

import json
import textwrap

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from jsonschema import Draft202012Validator

from engine.domain import load_domain
from engine.domain.edit import ALL, Edit
from engine.domain.edit_check import edit_problems
from engine.domain.plan import Plan, check_plan, edit_schema
from engine.domain.planner import PlanError, Planner, apply_edit
from engine.llm.scripted import ScriptedLLM
from engine.runtime.session import Session

KITCHEN = load_domain("kitchen")


def steps(edit: Edit) -> list[str]:
    return apply_edit(edit, KITCHEN).steps


# --------------------------------------------------------------------------------------------------
# Each kind of edit


def test_remove_drops_what_only_serves_the_item():
    assert steps(Edit("bacon_and_egg_sandwich", remove=("bacon",))) == [
        "toast_bread(2)", "fry_eggs(1)", "initiate_sandwich(toasted_bread)", "place_on_sandwich(fried_egg, 1)",
        "place_on_sandwich(toasted_bread, 1)", "serve()"]
    assert steps(Edit("pancakes_with_maple_syrup_and_berries", remove=("berries",))) == [
        "cook_pancakes(3)", "place_on_plate(cooked_pancakes, 3)", "place_on_plate(maple_syrup, 1)", "serve()"]


def test_remove_keeps_what_comes_after_a_step_that_gives_a_stocked_thing_back():
    # put_away gives the basket space back: that is no product of the books, so the later steps stay
    household = load_domain("household")
    plan = apply_edit(Edit("tidy_the_living_room", remove=("books",)), household)
    names = [c.split("(")[0] for c in plan.steps]
    assert "pick_up(books, 3)" not in plan.steps and "pick_up(shoes, 2)" in plan.steps
    assert names[-1] == "return_to_dock" and "vacuum_floor" in names
    assert check_plan(plan, household).valid


def test_remove_puts_the_base_where_the_topping_was():
    assert steps(Edit("peanut_butter_and_jelly_sandwich", remove=("jelly",))) == [
        "toast_bread(2)", "spread_on_bread(peanut_butter)", "combine_breads(toasted_bread, peanut_butter_toast)",
        "serve()"]
    assert steps(Edit("avocado_toast_with_sausage_on_the_side", remove=("avocado",))) == [
        "toast_bread(1)", "grill_sausages(1)", "place_on_plate(toasted_bread, 1)",
        "place_on_plate(grilled_sausages, 1)", "serve()"]


def test_remove_adjusts_a_step_that_serves_the_item_partly():
    planner = Planner(KITCHEN, "full_english_breakfast")
    more = planner.add(planner.base, "avocado_toast")
    assert more[2] == ("toast_bread", (3,))  # one slice more, for the avocado toast
    assert planner.remove(more, "avocado_toast") == planner.base
    assert steps(Edit("grilled_tomato_and_mushroom_bruschetta", remove=("mushrooms",))) == [
        "grill_tomatoes(2)", "toast_bread(2)", "initiate_sandwich(toasted_bread)",
        "place_on_sandwich(grilled_tomatoes, 1)", "initiate_sandwich(toasted_bread)",
        "place_on_sandwich(grilled_tomatoes, 1)", "serve()"]


def test_add_inserts_the_maker_and_the_placing_step_before_the_end():
    assert steps(Edit("pancakes_with_maple_syrup_and_berries", add=("bacon",))) == [
        "cook_pancakes(3)", "place_on_plate(cooked_pancakes, 3)", "place_on_plate(maple_syrup, 1)",
        "place_on_plate(berries, 1)", "cook_bacon(1)", "place_on_plate(fried_bacon, 1)", "serve()"]
    # A sandwich gets it on the sandwich; an item in stock needs no maker.
    assert steps(Edit("bacon_and_egg_sandwich", add=("cheese",)))[-2:] == ["place_on_sandwich(cheese, 1)",
                                                                           "serve()"]
    # How many: set; what the task already has: one more.
    assert steps(Edit("pancakes_with_maple_syrup_and_berries", add=("egg",), set={"egg": 3}))[-3:] == [
        "fry_eggs(3)", "place_on_plate(fried_egg, 3)", "serve()"]
    assert "place_on_plate(fried_egg, 2)" in steps(Edit("full_english_breakfast", add=("egg",)))


def test_an_action_that_always_places_one_item_adds_removes_and_sets_it():
    # add_sugar consumes {sugar: $spoons, drink: 1} and passes the drink on: it places sugar, by count.
    barista = load_domain("barista")
    sweet = apply_edit(Edit("americano", add=("sugar",)), barista).steps
    assert sweet[-2:] == ["add_sugar(1)", "serve_drink(1)"]
    assert apply_edit(Edit("flat_white", add=("sugar",), set={"sugar": 2}), barista).steps[-2] == "add_sugar(2)"
    assert "add_chocolate(2)" in apply_edit(Edit("mocha", scale={"chocolate_powder": 2.0}), barista).steps
    assert not any(s.startswith("add_chocolate") for s in
                   apply_edit(Edit("mocha", remove=("chocolate_powder",)), barista).steps)
    # An action that uses up a count of one item and passes nothing on (serving the order) places nothing.
    with pytest.raises(PlanError, match="none of my steps can add drink"):
        apply_edit(Edit("americano", add=("drink",)), barista)


def test_add_makes_what_the_item_needs():
    assert steps(Edit("vegetable_stir_fry_with_rice", add=("avocado_toast",)))[-4:] == [
        "toast_bread(1)", "spread_on_bread(avocado)", "place_on_plate(avocado_toast, 1)", "serve()"]


def test_swap_as_an_argument_renames_what_it_makes():
    assert steps(Edit("peanut_butter_and_jelly_sandwich", swap=(("jelly", "avocado"),))) == [
        "toast_bread(2)", "spread_on_bread(peanut_butter)", "spread_on_bread(avocado)",
        "combine_breads(avocado_toast, peanut_butter_toast)", "serve()"]


def test_swap_puts_the_new_item_where_the_old_one_was():
    assert steps(Edit("bacon_and_egg_sandwich", swap=(("bacon", "sausages"),))) == [
        "toast_bread(2)", "fry_eggs(1)", "initiate_sandwich(toasted_bread)", "place_on_sandwich(fried_egg, 1)",
        "grill_sausages(2)", "place_on_sandwich(grilled_sausages, 2)", "place_on_sandwich(toasted_bread, 1)",
        "serve()"]
    assert steps(Edit("vegetable_stir_fry_with_rice", swap=(("rice", "bread"),))) == [
        "fry_vegetables(1)", "toast_bread(1)", "place_on_plate(toasted_bread, 1)",
        "place_on_plate(fried_vegetables, 1)", "serve()"]


def test_scale_an_item_and_everything():
    assert steps(Edit("bacon_and_egg_sandwich", scale={"bacon": 2}))[4:6] == [
        "cook_bacon(4)", "place_on_sandwich(fried_bacon, 4)"]
    assert steps(Edit("grilled_tomato_and_mushroom_bruschetta", scale={"grilled_tomatoes": 2}))[0] == \
        "grill_tomatoes(4)"
    assert steps(Edit("peanut_butter_and_jelly_sandwich", scale={ALL: 2})) == [
        "toast_bread(4)", "spread_on_bread(peanut_butter)", "spread_on_bread(peanut_butter)",
        "spread_on_bread(jelly)", "spread_on_bread(jelly)", "combine_breads(jelly_toast, peanut_butter_toast)",
        "combine_breads(jelly_toast, peanut_butter_toast)", "serve()"]
    assert steps(Edit("pancakes_with_maple_syrup_and_berries", scale={"cooked_pancakes": 0.5}))[:2] == [
        "cook_pancakes(2)", "place_on_plate(cooked_pancakes, 2)"]


def test_a_step_beyond_its_bound_is_split():
    assert steps(Edit("vegetable_stir_fry_with_rice", scale={ALL: 5}))[:4] == [
        "cook_rice(4)", "cook_rice(1)", "fry_vegetables(4)", "fry_vegetables(1)"]
    assert steps(Edit("bacon_and_egg_sandwich", set={"fried_bacon": 6}))[4:7] == [
        "cook_bacon(6)", "place_on_sandwich(fried_bacon, 4)", "place_on_sandwich(fried_bacon, 2)"]


def test_the_title_says_what_changed():
    assert apply_edit(Edit("bacon_and_egg_sandwich", remove=("bacon",)), KITCHEN).title == \
        "bacon and egg sandwich without bacon"


@pytest.mark.parametrize("edit, message", [
    (Edit("bean_and_cheese_quesadilla", remove=("cheese",)),
     "without cheese nothing of bean and cheese quesadilla is left: cook_quesadilla() needs it"),
    (Edit("bean_and_cheese_quesadilla", scale={"cheese": 0.5}),
     "bean and cheese quesadilla always uses the same amount of cheese"),
    (Edit("bean_and_cheese_quesadilla", swap=(("beans", "vegetables"),)), "beans cannot be swapped"),
    (Edit("clean_living_room_floor", scale={ALL: 2}), "clean living room floor has no quantity to scale"),
    (Edit("pancakes_with_maple_syrup_and_berries", remove=("bacon",)),
     "pancakes with maple syrup and berries has no bacon to leave out"),
    (Edit("pancakes_with_maple_syrup_and_berries", add=("jelly",)), "none of my steps can add jelly"),
    (Edit("full_english_breakfast", scale={ALL: 5}), "this would need 10 sausages and there are only 8 in stock"),
    (Edit("pancakes_with_maple_syrup_and_berries", scale={"maple_syrup": 7}),
     "this would need 7 maple syrup and there are only 6 in stock; ask for less"),
    (Edit("full_english_breakfast", set={"fried_egg": 11}),
     "11 fried egg is more than the 10 of one thing a plan may hold"),
    (Edit("pancakes", remove=("berries",)), "unknown task 'pancakes'"),
    (Edit("pancakes_with_maple_syrup_and_berries", remove=("berry",)), "unknown item 'berry'"),
])
def test_what_cannot_be_done_is_refused_with_a_reason(edit, message):
    with pytest.raises(PlanError, match=message.replace("(", r"\(").replace(")", r"\)")):
        apply_edit(edit, KITCHEN)


# --------------------------------------------------------------------------------------------------
# Every task x every edit kind: a valid plan that does what was asked, or a reasoned refusal


def _edits(task_id: str):
    planner = Planner(KITCHEN, task_id)
    base = planner.base
    placed = sorted({p[0] for s in base if (p := planner.placement(s))})
    placeable = sorted(i for i in KITCHEN.items if planner.placeable_form(i))
    for item in sorted({i for s in base for i in planner.net(s)}):
        yield Edit(task_id, remove=(item,))
    for item in placeable:
        if not planner.mentions(base, item):
            yield Edit(task_id, add=(item,))
    for item in placed:
        yield Edit(task_id, scale={item: 2})
        yield Edit(task_id, set={item: 1})
        for new in placeable:
            if new != item and not planner.mentions(base, new):
                yield Edit(task_id, swap=((item, new),))
    yield Edit(task_id, scale={ALL: 2})


EDITS = [edit for task_id in KITCHEN.tasks for edit in _edits(task_id)]


def test_every_edit_of_every_task_is_planned_right_or_refused_for_a_reason():
    planned, refused = 0, []
    for edit in EDITS:
        try:
            plan = apply_edit(edit, KITCHEN)
        except PlanError as exc:
            refused.append(f"{edit.describe()}: {exc}")
            continue
        planned += 1
        assert check_plan(plan, KITCHEN).valid, edit.describe()
        assert edit_problems(plan, edit, KITCHEN) == [], (edit.describe(), plan.steps)
    # Refused: leaving out what a task cannot do without, and scaling a task with no quantities.
    assert all("nothing of" in r or "has no quantity to scale" in r for r in refused), refused
    assert len(refused) == 15 and planned == len(EDITS) - 15 > 800


def test_edit_problems_sees_a_plan_that_ignores_the_edit():
    # An LLM-written plan that kept the berries it was asked to leave out (research/embedded-llm.md, 5).
    base = Plan([s.text for s in KITCHEN.tasks["pancakes_with_maple_syrup_and_berries"].steps])
    edit = Edit("pancakes_with_maple_syrup_and_berries", remove=("berries",), scale={"maple_syrup": 2})
    assert check_plan(base, KITCHEN).valid
    assert edit_problems(base, edit, KITCHEN) == ["berries is still in the plan", "1 maple_syrup instead of 2"]
    assert edit_problems(apply_edit(edit, KITCHEN), edit, KITCHEN) == []


# --------------------------------------------------------------------------------------------------
# edit_schema is Edit.as_dict's shape


_item = st.sampled_from(sorted(KITCHEN.items))
_edit = st.builds(
    Edit, st.sampled_from(sorted(KITCHEN.tasks)), st.lists(_item, max_size=3, unique=True).map(tuple),
    st.lists(_item, max_size=3, unique=True).map(tuple), st.lists(st.tuples(_item, _item), max_size=2).map(tuple),
    st.dictionaries(st.sampled_from([ALL, *sorted(KITCHEN.items)]), st.sampled_from([0.5, 2.0, 3.0]), max_size=2),
    st.dictionaries(_item, st.integers(1, 10), max_size=2))


@settings(max_examples=100, deadline=None)
@given(_edit)
def test_edit_schema_accepts_every_edit_and_round_trips(edit):
    Draft202012Validator(edit_schema(KITCHEN)).validate(edit.as_dict())
    assert Edit.from_dict(json.loads(json.dumps(edit.as_dict()))) == edit


@pytest.mark.parametrize("value", [
    {"remove": ["bacon"]},
    {"base_task": "pancakes"},
    {"base_task": "full_english_breakfast", "remove": ["caviar"]},
    {"base_task": "full_english_breakfast", "swap": [{"old": "bacon"}]},
    {"base_task": "full_english_breakfast", "scale": {"caviar": 2}},
    {"base_task": "full_english_breakfast", "scale": {"bacon": 0}},
    {"base_task": "full_english_breakfast", "set": {"bacon": 11}},
    {"base_task": "full_english_breakfast", "set": {ALL: 2}},
    {"base_task": "full_english_breakfast", "why": "because"},
])
def test_edit_schema_refuses_what_is_not_an_edit_of_this_domain(value):
    assert list(Draft202012Validator(edit_schema(KITCHEN)).iter_errors(value))


# --------------------------------------------------------------------------------------------------
# The plan_edit node


TREE = """\
tree: edit_test
prompts: prompts.yaml
root:
  type: selector
  children:
    - type: sequence
      name: accepted
      children:
        - {type: key_exists, name: proposed, key: plan}
        - {type: execute, name: run it, plan: plan, category: modification}
    - type: sequence
      name: edit
      children:
        - {type: plan_edit, name: plan edit, prompt: propose_edit}
        - {type: validate_plan, name: check it}
        - {type: say, name: propose it, text: Shall I?, category: modification}
        - {type: await_user, name: wait}
    - {type: say, name: sorry, text: "Sorry: {{ plan_errors | join('; ') }}", category: infeasible}
"""
PROMPTS = """\
system: "You are {{ domain.persona.name }}."
prompts:
  propose_edit:
    answer: json
    user: "{{ history }}\\nWhich known task, and what should change? Answer with JSON."
"""


class Recorder:
    def __init__(self):
        self.runs = []

    def execute(self, plan, task, domain):
        self.runs.append(list(plan.steps))


@pytest.fixture
def tree(tmp_path):
    (tmp_path / "prompts.yaml").write_text(PROMPTS, encoding="utf-8")
    (tmp_path / "tree.yaml").write_text(textwrap.dedent(TREE), encoding="utf-8")
    return tmp_path / "tree.yaml"


def test_plan_edit_asks_the_llm_for_the_edit_and_plans_it(tree):
    recorder = Recorder()
    llm = ScriptedLLM({"*plan_edit": json.dumps({"base_task": "pancakes_with_maple_syrup_and_berries",
                                                 "remove": ["berries"]})})
    session = Session(tree, "kitchen", llm, executor=recorder)
    reply = session.send("pancakes but no berries please")
    assert reply.category == "modification" and not reply.done and not recorder.runs, "shown first"
    assert session.send("yes").done
    assert recorder.runs == [["cook_pancakes(3)", "place_on_plate(cooked_pancakes, 3)",
                              "place_on_plate(maple_syrup, 1)", "serve()"]]
    assert llm.seen[0][0].endswith("plan_edit")
    note = next(n for n in reply.notes if n["node"].endswith("plan_edit"))
    assert note["edit"] == {"base_task": "pancakes_with_maple_syrup_and_berries", "remove": ["berries"]}


def test_plan_edit_writes_why_it_cannot(tree):
    llm = ScriptedLLM({"*plan_edit": json.dumps({"base_task": "bean_and_cheese_quesadilla",
                                                 "remove": ["cheese"]})})
    reply = Session(tree, "kitchen", llm, executor=Recorder()).send("a quesadilla without cheese")
    assert reply.category == "infeasible"
    assert reply.text.startswith("Sorry: without cheese nothing of bean and cheese quesadilla is left")


def test_plan_edit_uses_the_edit_on_the_blackboard_without_an_llm_call(tmp_path):
    (tmp_path / "tree.yaml").write_text(textwrap.dedent("""\
        tree: edit_test
        root:
          type: sequence
          name: edit
          children:
            - {type: set_key, name: grounded, key: edit, value: {base_task: bacon_and_egg_sandwich, add: [cheese]}}
            - {type: plan_edit, name: plan edit}
            - {type: execute, name: run it, plan: plan, category: modification}
        """), encoding="utf-8")
    recorder = Recorder()
    reply = Session(tmp_path / "tree.yaml", "kitchen", ScriptedLLM({}), executor=recorder).send("with cheese")
    assert reply.llm_calls == 0 and not reply.done and not recorder.runs, "never shown: refused at the executor"
    assert "not the plan the user was shown" in reply.text
    session = Session(tmp_path / "tree.yaml", "kitchen", ScriptedLLM({}), executor=recorder)
    session.runtime.shown = ["toast_bread(2)"]  # another plan was shown
    assert not session.send("with cheese").done
    session.runtime.shown = None
    # what the planner writes is right: shown and accepted, it runs
    from engine.domain.edit import Edit
    from engine.domain.planner import apply_edit
    session.runtime.shown = apply_edit(Edit("bacon_and_egg_sandwich", add=("cheese",)), session.domain).steps
    reply = session.send("with cheese")
    assert reply.llm_calls == 0 and reply.done
    assert recorder.runs[0][-2:] == ["place_on_sandwich(cheese, 1)", "serve()"]


def test_an_item_no_step_places_is_added_by_doing_the_tasks_steps_on_it_too():
    """ "Vacuum downstairs and the bedroom as well": the steps on the task's own floor, done to the bedroom."""
    from engine.domain import load_domain
    from engine.domain.edit import Edit
    from engine.domain.planner import apply_edit

    household = load_domain("household")
    plan = apply_edit(Edit("vacuum_downstairs", add=("bedroom_floor",)), household)
    assert "vacuum_floor(bedroom_floor)" in plan.steps and "vacuum_floor(living_room_floor)" in plan.steps
    hotel = load_domain("hotel")
    plan = apply_edit(Edit("take_away_the_tray", add=("empty_bottles",)), hotel)
    assert plan.steps.index("take_away(empty_bottles, 1)") < plan.steps.index("drop_off(collected_empty_bottles, 1)")
    assert "take_away(room_service_tray, 1)" in plan.steps
