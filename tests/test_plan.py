"""check_plan (engine/domain/plan.py) and the stock simulation behind it (engine/domain/simulation.py)."""

from __future__ import annotations

import pytest

from engine.domain import load_domain
from engine.domain.plan import Plan, check_plan, parse_plan, read_plan
from engine.domain.simulation import makers, run, template, users

KITCHEN = load_domain("kitchen")


def problems(*steps: str) -> list[str]:
    return check_plan(Plan(list(steps)), KITCHEN).messages()


@pytest.mark.parametrize("task_id", sorted(KITCHEN.tasks))
def test_every_known_task_passes(task_id):
    steps = [s.text for s in KITCHEN.tasks[task_id].steps]
    assert problems(*steps) == []
    assert run([(KITCHEN.actions[s.action], s.args) for s in KITCHEN.tasks[task_id].steps],
               KITCHEN.items, KITCHEN.plan_use_up).ok


# --------------------------------------------------------------------------------------------------
# What the reference's validator lets through (../shared/reference/bt_llm/NOTES.md, section 4)

# The reference's deliberately broken sample: its valid "western breakfast sandwich" with four errors
# (unknown toast_breads, unknown fry_egg, fried_eggs is not an item, grill_sausages with 2 arguments).
# Reconstructed from the notes' description; the second argument of grill_sausages is not recorded.
BROKEN = ["toast_breads(2)", "fry_egg(1)", "initiate_sandwich(toasted_bread)", "place_on_sandwich(fried_eggs, 1)",
          "cook_bacon(2)", "place_on_sandwich(fried_bacon, 2)", "place_on_sandwich(toasted_bread, 1)",
          "grill_sausages(2, 1)", "place_on_plate(grilled_sausages, 1)", "serve()"]


def test_the_reference_broken_sequence_fails_with_each_of_its_errors():
    found = problems(*BROKEN)
    for expected in [
        "step 1: toast_breads(2): unknown action 'toast_breads' (did you mean 'toast_bread'?)",
        "step 2: fry_egg(1): unknown action 'fry_egg' (did you mean 'fry_eggs'?)",
        "step 4: place_on_sandwich(fried_eggs, 1): unknown item 'fried_eggs' (did you mean 'fried_egg'?)",
        "step 8: grill_sausages(2, 1): grill_sausages takes 1 argument (count: number 1..6), got 2",
    ]:
        assert expected in found
    # What the wrong steps leave missing is traced back to them rather than reported as something else.
    assert ("step 3: initiate_sandwich(toasted_bread) needs 1 toasted_bread but none has been made yet "
            "(step 1, toast_breads(2), is wrong and may be meant to make it: fix step 1)") in found
    assert ("step 9: place_on_plate(grilled_sausages, 1) needs 1 grilled_sausages but none has been made yet "
            "(step 8, grill_sausages(2, 1), is wrong and may be meant to make it: fix step 8)") in found
    assert len(found) == 7


def test_the_reference_valid_sample_leaves_a_sausage_over():
    fixed = ["toast_bread(2)", "fry_eggs(1)", *BROKEN[2:3], "place_on_sandwich(fried_egg, 1)", *BROKEN[4:7],
             "grill_sausages(2)", *BROKEN[8:]]
    assert problems(*fixed) == [
        "step 8: grill_sausages(2) makes grilled_sausages, but 1 of the 2 made is left over at the end (use it "
        "up with place_on_plate(grilled_sausages, count) or place_on_sandwich(grilled_sausages, count), or "
        "make fewer)"]


@pytest.mark.parametrize("steps, expected", [
    (["cook_bacon(500)", "place_on_plate(fried_bacon, 1)", "serve()"],
     ["step 1: cook_bacon(500): cook_bacon: count must be between 1 and 8, got 500",
      "step 2: place_on_plate(fried_bacon, 1) needs 1 fried_bacon but none has been made yet (step 1, "
      "cook_bacon(500), is wrong and may be meant to make it: fix step 1)"]),
    (["cook_bacon(0)", "serve()"], ["step 1: cook_bacon(0): cook_bacon: count must be between 1 and 8, got 0"]),
    (["place_on_plate(bacon, 2)", "serve()"],
     ["step 1: place_on_plate(bacon, 2): place_on_plate: item must be an item of kind prepared, toast or "
      "topping, got 'bacon' (ingredient) (did you mean 'fried_bacon'?)"]),
    ([], ["the plan has no steps (write the calls that perform the task: it ends with serve() or "
          "report_completion())"]),
    (["place_on_plate(grilled_tomatoes, 1)", "serve()"],
     ["step 1: place_on_plate(grilled_tomatoes, 1) needs 1 grilled_tomatoes but none has been made yet "
      "(grill_tomatoes(count) makes grilled_tomatoes: add it before this step)"]),
    (["cook_bacon(2)", "place_on_plate(fried_bacon, 2)"], ["step 2: the plan must end with serve() or "
                                                           "report_completion()"]),
])
def test_what_the_reference_accepts_is_refused(steps, expected):
    assert problems(*steps) == expected


def test_the_reference_tasks_that_needed_a_fix_fail_as_written():
    # Avocado toast: grills 2 sausages, plates 1 and never plates the toast.
    assert problems("toast_bread(1)", "grill_sausages(2)", "spread_on_bread(avocado)",
                    "place_on_plate(grilled_sausages, 1)", "serve()") == [
        "step 2: grill_sausages(2) makes grilled_sausages, but 1 of the 2 made is left over at the end (use it "
        "up with place_on_plate(grilled_sausages, count) or place_on_sandwich(grilled_sausages, count), or "
        "make fewer)",
        "step 3: spread_on_bread(avocado) makes avocado_toast, but it is left over at the end (use it up with "
        "combine_breads(avocado_toast, second), place_on_plate(avocado_toast, count) or "
        "place_on_sandwich(avocado_toast, count), or remove this step)"]
    # Quesadilla: plates the tortilla, beans and cheese, then cooks a quesadilla from them.
    found = problems("heat_beans(1)", "prepare_tortilla(1)", "place_on_plate(prepared_tortilla, 1)",
                     "place_on_plate(heated_beans, 1)", "place_on_plate(cheese, 1)", "cook_quesadilla()",
                     "place_on_plate(cooked_quesadilla, 1)", "serve()")
    assert found[0].startswith("step 6: cook_quesadilla() needs 1 prepared_tortilla but what was made of it "
                               "is used up by then")


# --------------------------------------------------------------------------------------------------
# Messages per step


def test_a_missing_step_says_which_action_to_add():
    assert problems("fry_eggs(1)", "toast_bread(1)", "place_on_plate(fried_egg, 1)", "place_on_plate(fried_bacon, 2)",
                    "place_on_plate(toasted_bread, 1)", "serve()") == [
        "step 4: place_on_plate(fried_bacon, 2) needs 2 fried_bacon but none has been made yet "
        "(cook_bacon(count) makes fried_bacon: add it before this step)"]


def test_steps_in_the_wrong_order_say_which_step_to_move():
    assert problems("place_on_plate(fried_bacon, 2)", "cook_bacon(2)", "serve()") == [
        "step 1: place_on_plate(fried_bacon, 2) needs 2 fried_bacon but none has been made yet (step 2, "
        "cook_bacon(2), makes fried_bacon only later: move it before this step)"]


def test_quantities_that_do_not_add_up():
    assert problems("cook_bacon(2)", "place_on_plate(fried_bacon, 3)", "serve()") == [
        "step 2: place_on_plate(fried_bacon, 3) needs 3 fried_bacon but only 2 are available by then "
        "(cook_bacon(count) makes more fried_bacon: add it before this step, or use fewer)"]
    assert problems("cook_bacon(3)", "place_on_plate(fried_bacon, 2)", "serve()") == [
        "step 1: cook_bacon(3) makes fried_bacon, but 1 of the 3 made is left over at the end (use it up with "
        "place_on_plate(fried_bacon, count) or place_on_sandwich(fried_bacon, count), or make fewer)"]


def test_stock_runs_out():
    assert problems("fry_eggs(6)", "fry_eggs(6)", "fry_eggs(1)", "place_on_plate(fried_egg, 10)",
                    "place_on_plate(fried_egg, 3)", "serve()") == [
        "step 3: fry_eggs(1) needs 1 egg but all 12 in stock are used up by then (nothing makes more egg: use "
        "less of it in the steps before)",
        "step 3: fry_eggs(1) brings fried_egg to 13, more than the 10 of one thing a plan may hold (ask for fewer)"]


def test_no_plan_holds_more_of_an_item_than_grounding_and_the_planner_allow():
    """One limit: grounding refuses 12 fried eggs and the planner will not plan them, so no plan may hold them."""
    from engine.domain.edit import Edit
    from engine.domain.planner import PlanError, apply_edit
    from engine.grounding import decide, ground

    assert problems("fry_eggs(6)", "fry_eggs(6)", "place_on_plate(fried_egg, 10)", "place_on_plate(fried_egg, 2)",
                    "serve()") == [
        "step 2: fry_eggs(6) brings fried_egg to 12, more than the 10 of one thing a plan may hold (ask for fewer)",
        "step 2: fry_eggs(6) brings egg to 12, more than the 10 of one thing a plan may hold (ask for fewer)"]
    assert problems("fry_eggs(5)", "place_on_plate(fried_egg, 5)", "fry_eggs(5)", "place_on_plate(fried_egg, 5)",
                    "serve()") == [], "ten in all, never more than ten at once"
    assert decide(ground("12 fried eggs", KITCHEN), KITCHEN).category == "infeasible"
    with pytest.raises(PlanError, match="12 fried egg is more than the 10"):
        apply_edit(Edit("bacon_and_egg_sandwich", set={"fried_egg": 12}), KITCHEN)


def test_tools_must_be_fetched_and_put_back():
    assert problems("vacuum_floor()", "report_completion()") == [
        "step 1: vacuum_floor() needs 1 cleaning_supplies but none has been made yet "
        "(retrieve_cleaning_supplies() makes cleaning_supplies: add it before this step)"]
    assert problems("retrieve_cleaning_supplies()", "vacuum_floor()", "report_completion()") == [
        "step 1: retrieve_cleaning_supplies() makes cleaning_supplies, but it is left over at the end (use it "
        "up with return_supplies(), or remove this step)"]


def test_a_wrong_step_is_not_reported_again_by_the_simulation():
    assert problems("cook_bacon(2)", "place_on_plate(fried_bacon, 20)", "serve()") == [
        "step 1: cook_bacon(2) makes fried_bacon, but all 2 are left over at the end (step 2, "
        "place_on_plate(fried_bacon, 20), is wrong and may be meant to use it: fix step 2)",
        "step 2: place_on_plate(fried_bacon, 20): place_on_plate: count must be between 1 and 10, got 20"]


def test_too_many_steps_and_unparsable_steps():
    found = problems(*["toast_bread(1)", "place_on_plate(toasted_bread, 1)"] * 16, "serve()")
    assert found == ["the plan has 33 steps; at most 30 are allowed",
                     "step 31: toast_bread(1) brings bread to 16, more than the 10 of one thing a plan may hold "
                     "(ask for fewer)"]
    assert problems("toast_bread(2", "serve()") == [
        "step 1: toast_bread(2: cannot parse 'toast_bread(2': missing ')' (write each step as a call: "
        "action(arg, arg))"]


def test_report_as_dict():
    report = check_plan(Plan(["cook_bacon(9)", "serve()"]), KITCHEN)
    assert report.as_dict() == {"valid": False, "steps": ["cook_bacon(9)", "serve()"], "problems": [
        {"step": 1, "action": "cook_bacon(9)", "message": "cook_bacon(9): cook_bacon: count must be between 1 "
         "and 8, got 9", "hint": ""}]}
    assert check_plan(Plan([]), KITCHEN).as_dict()["problems"][0]["action"] is None


# --------------------------------------------------------------------------------------------------
# Who makes and uses an item


def test_makers_and_users():
    def names(pairs):
        return [template(action, values) for action, values in pairs]

    assert names(makers("fried_bacon", KITCHEN.actions, KITCHEN.items)) == ["cook_bacon(count)"]
    assert names(makers("jelly_toast", KITCHEN.actions, KITCHEN.items)) == ["spread_on_bread(jelly)"]
    assert names(makers("cleaning_supplies", KITCHEN.actions, KITCHEN.items)) == ["retrieve_cleaning_supplies()"]
    assert names(makers("bacon", KITCHEN.actions, KITCHEN.items)) == []
    assert names(users("cleaning_supplies", KITCHEN.actions, KITCHEN.items)) == ["return_supplies()"]
    assert names(users("toasted_bread", KITCHEN.actions, KITCHEN.items)) == [
        "combine_breads(toasted_bread, second)", "initiate_sandwich(toasted_bread)",
        "place_on_plate(toasted_bread, count)", "place_on_sandwich(toasted_bread, count)",
        "spread_on_bread(spread)"]


# --------------------------------------------------------------------------------------------------
# Reading plans


@pytest.mark.parametrize("text", [
    '{"sequence": [{"step": "1", "action": "cook_bacon(1)"}, {"step": "2", "action": "serve()"}]}',
    '{"steps": ["cook_bacon(1)", "serve()"]}',
    '["cook_bacon(1)", "serve()"]',
    "sequence:\n  - {step: '1', action: cook_bacon(1)}\n  - {step: '2', action: serve()}\n",
    "- cook_bacon(1)\n- serve()\n",
    "cook_bacon(1)\n\nserve()\n",
])
def test_read_plan_formats(text):
    assert read_plan(text).steps == ["cook_bacon(1)", "serve()"]


@pytest.mark.parametrize("text, message", [
    ("{sequence: [", "neither JSON nor YAML"),
    ('{"sequence": "serve()"}', "a plan needs a 'sequence' list of steps"),
    ('{"sequence": [{"step": "1"}]}', "step 1: expected"),
])
def test_read_plan_rejects(text, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(")):
        read_plan(text)


def test_parse_plan_keeps_the_title():
    assert parse_plan({"title": "t", "sequence": [{"step": "1", "action": "serve()"}]}).title == "t"
