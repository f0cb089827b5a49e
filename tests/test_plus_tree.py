"""bt_action_plus on a scripted LLM: grounding decides without the LLM, the planner writes edits, the repair
loop feeds the checker's messages back, and uninformative checks make the robot ask."""

import json

import pytest

from engine.config.load import load_tree
from engine.domain import load_domain
from engine.domain.planner import Edit, PlanError
from engine.domain.plan import check_plan, parse_plan
from engine.llm.scripted import ScriptedLLM
from engine.runtime.calibration_data import Calibration, NodeFit, prompt_fingerprint
from engine.runtime.session import Session
from engine.semantic.fit import NoLLM, heads_alone

TREE = "bt_action_plus"


def session(script=None, **kw):
    return Session(TREE, "kitchen", ScriptedLLM(script or {}), **kw)


def test_named_known_task_runs_without_an_llm_call():
    reply = session().send("Could I have the bacon and egg sandwich, please?")
    assert (reply.category, reply.task, reply.done, reply.llm_calls) == ("clear", "bacon_and_egg_sandwich", True, 0)


def test_grounded_edit_is_planned_checked_explained_and_confirmed():
    s = session({"*user_agrees": "yes"})
    first = s.send("pancakes with maple syrup and berries but without the berries")
    assert first.category == "modification" and not first.done and first.llm_calls == 0
    assert "without berries" in first.text and first.text.endswith("Shall I go ahead?")
    plan = parse_plan(first.proposal)
    assert check_plan(plan, s.domain).valid and not any("berries" in step for step in plan.steps)
    second = s.send("yes please")
    assert second.done and second.plan == first.proposal and second.llm_calls == 1


def test_missing_item_is_declined_with_the_reason_and_no_call():
    reply = session().send("pancakes with goat cheese")
    assert reply.category == "infeasible" and reply.llm_calls == 0
    assert "goat cheese" in reply.text.lower()


def test_model_named_edit_goes_through_the_planner():
    edit = json.dumps({"base_task": "full_english_breakfast", "remove": ["heated_beans"]})
    s = session({"*is_ambiguous": "no", "*is_known_task": "no", "*is_physical_request": "yes", "*is_capable": "yes",
                 "*really_needs_new_plan": "yes", "*is_feasible": "yes", "*plan_named_edit": edit,
                 "*explain_plan": "A full breakfast, without beans. Does that sound good?"})
    reply = s.send("the big fry-up thing but hold the legumes")
    assert reply.category == "modification" and reply.proposal is not None
    assert not any("beans" in step for step in parse_plan(reply.proposal).steps)
    assert not any(c.node.endswith("generate_plan") for c in reply.calls), "no plan writing when the edit plans"


BROKEN = json.dumps({"sequence": [{"step": "1", "action": "cook_bacon(500)"}, {"step": "2", "action": "serve()"}]})
GOOD = json.dumps({"sequence": [{"step": "1", "action": "cook_bacon(2)"},
                                {"step": "2", "action": "place_on_plate(fried_bacon, 2)"},
                                {"step": "3", "action": "serve()"}]})
TO_GENERATION = {"*is_ambiguous": "no", "*is_known_task": "no", "*is_physical_request": "yes", "*is_capable": "yes",
                 "*really_needs_new_plan": "yes", "*is_feasible": "yes",
                 "*plan_named_edit": json.dumps({"base_task": "bean_and_cheese_quesadilla", "remove": ["cheese"]}),
                 "*explain_plan": "Just bacon. Does that sound good?"}


def test_repair_loop_feeds_the_problems_back_until_the_plan_checks():
    script = {**TO_GENERATION, "*plan_named_edit": "not json", "*generate_plan": [BROKEN, GOOD]}
    llm = ScriptedLLM(script)
    reply = Session(TREE, "kitchen", llm).send("some bacon on a plate")
    assert reply.category == "modification" and parse_plan(reply.proposal).steps[0] == "cook_bacon(2)"
    prompts = [m for node, m in llm.seen if node.endswith("generate_plan")]
    assert len(prompts) == 2
    assert "cook_bacon(500)" not in prompts[0][-1]["content"]
    assert "Your previous attempt had these problems" in prompts[1][-1]["content"]
    assert "500" in prompts[1][-1]["content"], "the checker's message about the bound goes back"


def test_after_the_last_attempt_the_robot_says_what_could_not_be_done():
    script = {**TO_GENERATION, "*plan_named_edit": "not json", "*generate_plan": [BROKEN] * 6}
    reply = session(script).send("some bacon on a plate")
    assert "could not put together steps that work" in reply.text
    assert "500" in reply.text and reply.proposal is not None and not reply.done
    assert sum(c.node.endswith("generate_plan") for c in reply.calls) == 3


def uninformative_session():
    """A session whose model calibration found no signal on the first checks: none of them is asked."""
    prompts = load_tree("trees/bt_action_plus.yaml").prompts
    coin = {name: NodeFit(0.5, 40, 0.5, (0.4, 0.6), False, prompt_fingerprint(prompts, name))
            for name in ("ambiguity", "known_task", "physical_request")}
    return session(calibration=Calibration("scripted", "kitchen", 0.15, "2026-12-12", "x", nodes=coin))


def test_uninformative_checks_are_not_asked_and_the_robot_asks_the_user():
    s = uninformative_session()
    reply = s.send("mm, dunno, hard to say")
    assert reply.category == "fallback" and reply.llm_calls == 0
    assert "I can do these" in reply.text and "bacon and egg sandwich" in reply.text


def test_a_change_the_planner_cannot_make_is_declined_with_its_reason():
    with Session(TREE, "kitchen", NoLLM(), calibration=heads_alone("kitchen")) as s:  # the offline default
        reply = s.send("pancakes with jelly on top")
    assert reply.category == "infeasible" and not reply.proposal and not reply.done
    assert reply.text == ("I'm sorry, but I can't do that: none of my steps can add jelly (nor anything made "
                          "from it). Would you like something else?")


def test_more_of_an_item_a_step_uses_a_set_amount_of_goes_on_top():
    from engine.domain.planner import apply_edit

    plan = apply_edit(Edit("bean_and_cheese_quesadilla", scale={"cheese": 2.0}), load_domain("kitchen"))
    assert "place_on_plate(cheese, 1)" in plan.steps and plan.steps[-1] == "serve()"
    with pytest.raises(PlanError, match="always uses the same amount"):
        apply_edit(Edit("bean_and_cheese_quesadilla", scale={"cheese": 0.5}), load_domain("kitchen"))


def test_tasks_named_in_part_are_offered_when_no_plan_can_be_made():
    """A request the checks call a change but that no plan settles, naming two tasks in part: they are offered
    (it was declined)."""
    script = {**TO_GENERATION, "*plan_named_edit": "not json", "*generate_plan": [BROKEN] * 6}
    s = session(script)
    reply = s.send("the mushroom one or the rice one")
    assert reply.category == "ambiguous" and s.blackboard_values().get("plan") is None, reply.text
    assert "grilled tomato and mushroom bruschetta" in reply.text and "vegetable stir fry with rice" in reply.text
    assert "bacon and egg sandwich" not in reply.text  # only what it named, not the whole catalogue


def test_one_task_named_in_part_is_asked_about_and_a_yes_runs_it():
    """On the offline default: "the peanut butter sandwich" names one task in part (every sandwich shares only
    a word it says), so the robot asks about that one; a change of it the planner cannot make keeps its
    reason."""
    with Session(TREE, "kitchen", NoLLM(), calibration=heads_alone("kitchen")) as s:
        asked = s.send("I'd like the peanut butter sandwich")
        done = s.send("yes")
    assert asked.category == "ambiguous" and asked.text == "Did you mean the peanut butter and jelly sandwich?"
    assert done.done and done.task == "peanut_butter_and_jelly_sandwich"
    with Session(TREE, "kitchen", NoLLM(), calibration=heads_alone("kitchen")) as s:
        declined = s.send("I'd like the peanut butter sandwich but with extra jelly")
    assert declined.category == "infeasible" and "always uses the same amount of jelly" in declined.text


def offline(domain="kitchen"):
    return Session(TREE, domain, NoLLM(), calibration=heads_alone(domain))


def test_an_answer_that_changes_the_proposal_is_proposed_again_revised():
    with offline() as s:
        s.send("Full English without the tomatoes, please.")
        revised = s.send("Yes, but without the beans too.")
        done = s.send("yes")
    assert revised.category == "modification" and not revised.done and revised.proposal is not None
    assert revised.text == "This is a new set of steps: full English breakfast without tomatoes and beans. Shall I go ahead?"
    steps = str(done.plan)
    assert done.done and "grill_tomatoes" not in steps and "heat_beans" not in steps and "grill_sausages" in steps
    with offline("barista") as s:
        s.send("A mocha without cream")
        milk = s.send("yes but with oat milk")
    assert "without whipped cream with oat milk instead of whole milk" in milk.text and not milk.done


def test_make_it_plain_answers_a_proposal_with_the_task_as_it_is():
    with offline() as s:
        s.send("Quesadilla please, with extra cheese")
        plain = s.send("no, make it plain")
    assert plain.done and plain.task == "bean_and_cheese_quesadilla" and plain.category == "clear"


def test_a_change_of_the_proposal_that_cannot_be_made_runs_nothing_and_says_why():
    with offline() as s:
        s.send("Pancakes without berries")
        jelly = s.send("and with jelly")
        assert not jelly.done and jelly.category == "infeasible" and s.blackboard_values().get("plan") is None
    assert jelly.text == ("I'm sorry, but I can't make that change: none of my steps can add jelly (nor anything "
                          "made from it). Would you like something else?")
    with offline() as s:  # a count said again replaces the one proposed
        s.send("Could I have the bacon and egg sandwich with two eggs?")
        three = s.send("three eggs actually")
    assert "3 egg" in three.text and not three.done


def test_a_room_the_task_does_not_name_is_asked_about_not_tidied():
    with offline("household") as s:
        reply = s.send("Can you tidy the kids' room?")
    assert not reply.done and reply.text == "Just to be sure: shall I tidy the living room?"
    for text in ("Make a small portion of the stir fry.",  # "small" is no misspelt "shall"
                 "Make the full English breakfast for tomorrow morning."):  # not now
        with offline() as s:
            asked = s.send(text)
        assert not asked.done and asked.text.startswith("Just to be sure: would you like the"), text


def test_a_new_request_in_answer_to_a_proposal_is_taken_as_one():
    with offline() as s:
        s.send("Full English without the tomatoes, please.")
        other = s.send("No, I'd rather have the pancakes.")
    assert other.done and other.task == "pancakes_with_maple_syrup_and_berries"
    with offline() as s:  # a plain no still drops the proposal and asks
        s.send("Full English without the tomatoes, please.")
        no = s.send("No, actually, forget that.")
        assert not no.done and no.text == "All right, I won't do that. What would you like instead?"
        assert s.blackboard_values().get("plan") is None


def test_a_request_for_a_pick_is_an_offer_when_no_check_settles_it():
    s = uninformative_session()
    reply = s.send("hmm, what would you suggest")
    assert reply.category == "ambiguous" and reply.llm_calls == 0, reply.text
    assert reply.text.startswith("I can do these: bacon and egg sandwich") and "I'm not sure" not in reply.text


def test_a_task_named_in_full_that_no_check_takes_up_is_asked_about_not_lost():
    script = {"*is_ambiguous": "no", "*is_known_task": "no", "*is_physical_request": "no"}
    with Session(TREE, "barista", ScriptedLLM(script)) as s:
        asked = s.send("A flat white to take away.")
        done = s.send("yes please")
    assert asked.category == "ambiguous" and asked.text == "Just to be sure: would you like the flat white?"
    assert done.done and done.task == "flat_white"
    with Session(TREE, "kitchen", ScriptedLLM(script)) as s:  # a question about a task asks for none of it
        question = s.send("Can you tell me how to make pancakes?")
    assert question.category == "fallback" and not question.done
