"""The composer (engine/domain/compose.py), the steps a request asks for by action (engine/grounding/actions.py)
and the compose_plan node: plans built from actions, not from a known task."""

import pytest

from engine.domain import load_domain
from engine.domain.compose import compose
from engine.domain.plan import check_plan, parse_plan
from engine.domain.planner import PlanError
from engine.grounding import ground
from engine.grounding.actions import asked_steps, context_items
from engine.llm.scripted import ScriptedLLM
from engine.runtime.session import Session

HOUSEHOLD = load_domain("household")
BARISTA = load_domain("barista")


def base(domain, task):
    return [(s.action, tuple(s.args)) for s in domain.tasks[task].steps]


def test_what_a_step_needs_is_made_first_and_what_it_leaves_is_given_back():
    plan = compose([("mop_floor", ("kitchen_floor",))], HOUSEHOLD)
    assert plan.steps == ["fetch(mop)", "mop_floor(kitchen_floor)", "put_away(carried_mop, 1)", "return_to_dock()"]
    assert check_plan(plan, HOUSEHOLD).valid
    # a carried thing is made by picking it up, in the amount the step takes
    assert compose([("place_on", ("carried_books", 3, "desk"))], HOUSEHOLD).steps == [
        "pick_up(books, 3)", "place_on(carried_books, 3, desk)", "return_to_dock()"]


def test_steps_after_a_known_task_close_once():
    plan = compose([("mop_floor", ("hallway_floor",))], HOUSEHOLD, base(HOUSEHOLD, "vacuum_downstairs"))
    assert plan.steps[:4] == [s.text for s in HOUSEHOLD.tasks["vacuum_downstairs"].steps][:4]
    assert plan.steps[4:] == ["fetch(mop)", "mop_floor(hallway_floor)", "put_away(carried_mop, 1)", "return_to_dock()"]
    # the drink the americano leaves is served by the closing step, after the sugar
    sweet = compose([("add_sugar", (1,))], BARISTA, base(BARISTA, "americano"))
    assert sweet.steps[-2:] == ["add_sugar(1)", "serve_drink(1)"] and check_plan(sweet, BARISTA).valid


def test_what_cannot_be_chained_is_refused_with_a_reason():
    with pytest.raises(PlanError, match="no step was asked for"):
        compose([], HOUSEHOLD)
    with pytest.raises(PlanError, match="toys"):  # nine toys to put away, eight in the house
        compose([("put_away", ("carried_toys", 8)), ("put_away", ("carried_toys", 1))], HOUSEHOLD)


@pytest.mark.parametrize("text, steps", [
    ("Mop the kitchen floor for me.", [("mop_floor", ("kitchen_floor",))]),
    ("Could you vacuum just the hallway?", [("vacuum_floor", ("hallway_floor",))]),
    ("bring me the blanket", [("hand_over", ("carried_blanket", 1))]),  # a verb of the description: "Brings"
    ("Pick up three books", [("pick_up", ("books", 3))]),  # the count said
    ("Pick up the shoes", [("pick_up", ("shoes", 2))]),  # the count the domain's tasks use
    ("Run the dishwasher", [("run_dishwasher", ())]),  # no item parameter: every word of its name said
    ("Mop please", []),  # no floor named: the step does not fit
    ("The mop is in the cupboard", []),  # the tool named, no verb of an action
])
def test_asked_steps(text, steps):
    assert asked_steps(ground(text, HOUSEHOLD), HOUSEHOLD) == steps


def test_items_named_to_say_where_are_context():
    assert context_items(ground("bring me the blanket from the lounge", HOUSEHOLD), HOUSEHOLD) == {"living_room_floor"}
    assert context_items(ground("vacuum the lounge", HOUSEHOLD), HOUSEHOLD) == set()


TO_A_CHANGE = {"*is_ambiguous": "no", "*is_known_task": "no", "*is_physical_request": "yes", "*is_capable": "yes",
               "*really_needs_new_plan": "yes", "*is_feasible": "yes", "*plan_named_edit": "not json",
               "*explain_plan": "I will mop the kitchen floor. Shall I go ahead?", "*user_agrees": "yes"}


def test_the_tree_proposes_a_composed_plan_and_runs_it_once_accepted():
    s = Session("bt_action_plus", "household", ScriptedLLM(TO_A_CHANGE))
    first = s.send("Mop the kitchen floor for me.")
    assert first.category == "modification" and not first.done
    assert parse_plan(first.proposal).steps[1] == "mop_floor(kitchen_floor)"
    assert not any(c.node.endswith("generate_plan") for c in first.calls), "composed, not written by the model"
    second = s.send("yes please")
    assert second.done and second.plan == first.proposal


def test_a_request_naming_something_the_plan_leaves_out_is_not_composed():
    s = Session("bt_action_plus", "household", ScriptedLLM({**TO_A_CHANGE, "*generate_plan": "not json"}))
    reply = s.send("Mop the kitchen floor and the toys.")  # toys: nothing mops them
    assert reply.proposal is None or "toys" in " ".join(parse_plan(reply.proposal).steps)


def test_scaling_a_task_fetches_its_one_tool_once():
    from engine.domain.edit import ALL, Edit
    from engine.domain.planner import apply_edit

    steps = apply_edit(Edit("wipe_the_kitchen_counters", scale={ALL: 2.0}), HOUSEHOLD).steps
    assert steps.count("fetch(cleaning_caddy)") == 1 and steps.count("put_away(carried_cleaning_caddy, 1)") == 1
    assert sum(int(s.split(", ")[1].rstrip(")")) for s in steps if s.startswith("wipe_surface")) == 4


@pytest.mark.parametrize("domain, text, why", [
    ("household", "Wipe the kitchen counters ten times over.", "20 cleaning wipes is more than the 8"),
    ("barista", "Hot chocolate with six spoons of chocolate.", "6 chocolate is more than the 4"),  # a measure word
])
def test_a_change_beyond_the_limits_is_declined_with_why_and_no_call(domain, text, why):
    from engine.semantic.fit import NoLLM

    with Session("bt_action_plus", domain, NoLLM(), calibration=None) as s:
        reply = s.send(text)
    assert reply.category == "infeasible" and not reply.calls and why in reply.text


def test_just_one_action_of_a_known_task_is_proposed_not_run():
    from engine.semantic.fit import NoLLM

    with Session("bt_action_plus", "kitchen", NoLLM(), calibration=None) as s:
        reply = s.send("Could you just mop the living room floor? It was vacuumed yesterday.")
    assert not reply.done and reply.category == "modification"
    steps = parse_plan(reply.proposal).steps
    assert "mop_floor()" in steps and "vacuum_floor()" not in steps and steps[-1] == "report_completion()"


def test_the_closing_step_is_the_one_of_the_tasks_that_use_the_asked_actions():
    kitchen = load_domain("kitchen")
    assert compose([("mop_floor", ())], kitchen).steps == [
        "retrieve_cleaning_supplies()", "mop_floor()", "return_supplies()", "report_completion()"]


@pytest.mark.parametrize("domain, text, step", [
    ("barista", "A mocha made with oat milk.", "steam_milk(oat_milk, 2)"),  # the best reading of the task named
    ("household", "Tidy the living room and also pick up the dirty laundry.", "pick_up(dirty_laundry, 1)"),
])
def test_a_change_of_the_task_named_is_proposed_before_any_check(domain, text, step):
    from engine.semantic.fit import NoLLM

    with Session("bt_action_plus", domain, NoLLM(), calibration=None) as s:
        reply = s.send(text)
    assert reply.category == "modification" and not reply.done and step in parse_plan(reply.proposal).steps
    assert not any(n["node"].endswith("is_ambiguous") for n in reply.notes), "decided before the heads"


def test_a_vague_request_is_no_change_of_a_task_by_analogy():
    from engine.semantic.fit import NoLLM

    with Session("bt_action_plus", "kitchen", NoLLM(), calibration=None) as s:
        reply = s.send("Could I get something with eggs and maybe some toast?")
    assert reply.proposal is None or reply.category != "modification"


def test_setting_what_a_task_moves_sets_it_all_along():
    from engine.domain.edit import Edit
    from engine.domain.planner import apply_edit

    assert apply_edit(Edit("put_the_toys_away", set={"toys": 3}), HOUSEHOLD).steps == [
        "pick_up(toys, 3)", "put_away(carried_toys, 3)", "return_to_dock()"]
    assert apply_edit(Edit("take_out_the_rubbish", set={"full_bin_bag": 1}), HOUSEHOLD).steps == [
        "empty_bins(1)", "take_out_rubbish(1)", "return_to_dock()"]


@pytest.mark.parametrize("text, edit", [
    ("Fold the laundry, but just five of them.", {"set": {"folded_laundry": 5}}),
    ("Put the toys away, only the two by the door.", {"set": {"toys": 2}}),
])
def test_just_so_many_of_a_task_is_its_main_thing_set(text, edit):
    from engine.grounding import decide

    decision = decide(ground(text, HOUSEHOLD), HOUSEHOLD, lenient=True)
    assert decision.category == "modification" and decision.edit.as_dict() == {"base_task": decision.task, **edit}


def test_only_before_a_verb_and_no_need_to_leave_an_action_out_of_a_composed_plan():
    from engine.semantic.fit import NoLLM, heads_alone

    with Session("bt_action_plus", "household", NoLLM(), calibration=heads_alone("household")) as s:
        reply = s.send("Only vacuum the living room this time, no need to mop.")  # "vacuum": the verb, not the tool
    steps = parse_plan(reply.proposal).steps
    assert "vacuum_floor(living_room_floor)" in steps and not any(st.startswith("mop_floor") for st in steps)
    g = ground("Only vacuum the living room this time, no need to mop.", HOUSEHOLD)
    assert not g.doubts and "vacuum_cleaner" not in g.items  # "no need to mop" leaves mopping out, no doubt
