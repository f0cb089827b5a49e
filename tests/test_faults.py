"""Fault injection: every fault kind at every LLM node of every shipped tree, on the shipped domains, ends
the turn on a defined branch with history, transcript and blackboard consistent, and leaves no plan
waiting for a confirmation the user has not seen (benchmarks/hardening.py; the full run is
benchmarks/bench_hardening.py)."""

import json

import py_trees
import pytest
from benchmarks.hardening import FAULTS, TREES, Checked, Recorder, fault_conversations, llm_nodes

from engine.config.load import load_tree
from engine.llm.base import LLMError
from engine.llm.scripted import ScriptedLLM
from engine.runtime.session import Session, resolve_tree

VALID_PLAN = json.dumps({"sequence": [{"step": "1", "action": "cook_pancakes(3)"},
                                      {"step": "2", "action": "place_on_plate(cooked_pancakes, 3)"},
                                      {"step": "3", "action": "place_on_plate(maple_syrup, 1)"},
                                      {"step": "4", "action": "serve()"}]})
MODIFICATION = {"*is_ambiguous": "no", "*is_known_task": "no", "*is_capable": "yes", "*is_physical_request": "yes",
                "*really_needs_new_plan": "yes", "*is_feasible": "yes. All items are available.",
                "*generate_plan": VALID_PLAN, "*user_agrees": "yes", "*extract_edit": "{}"}


@pytest.mark.parametrize("tree", TREES)
def test_every_fault_at_every_llm_node_of_every_tree_ends_on_a_defined_branch(tree):
    """Each node's faults on one of the domains in turn (the benchmark runs every domain)."""
    checked = Checked()
    covered = fault_conversations(checked, trees=(tree,), rotate=True)
    assert {name for _, name in covered} == llm_nodes(load_tree(resolve_tree(tree)))
    assert checked.faults >= len(covered) * len(FAULTS), "every fault reached its node"
    assert checked.violations == [] and checked.raised == 0
    assert set(checked.endings) <= {"ok", "provider", "timeout", "unparseable", "budget", "no_logprobs"}


def test_a_plan_whose_explanation_failed_is_never_executed():
    """Issue 12, item 4: the LLM fails while explaining a checked plan; the next message must not run it
    (bt_action_plus explains with a template when the LLM fails: the fault harness covers it)."""
    executor = Recorder()
    script = {**MODIFICATION, "*explain_plan": LLMError("provider", "connection refused")}
    s = Session("bt_action", "kitchen", ScriptedLLM(script, default="no"), executor=executor)
    first = s.send("pancakes with syrup but no berries, as a new plan")
    assert first.error and first.error.startswith("provider")
    assert not any(s._keys.exists(k) for k in s._plan_keys), "no proposal waits unseen"
    s.gateway.backend.script["*explain_plan"] = "I will cook three pancakes with syrup. OK?"
    s.send("what?")
    assert executor.runs == []


def test_the_runtime_runs_a_plan_only_once_it_was_shown():
    executor = Recorder()
    s = Session("bt_action", "kitchen", ScriptedLLM({**MODIFICATION, "*explain_plan": "Three pancakes. OK?"}),
                executor=executor)
    s.set_value("plan", json.loads(VALID_PLAN))  # a plan put on the blackboard, never said to the user
    reply = s.send("yes")
    assert executor.runs == [] and not reply.done
    assert any(n.get("problems") == ["it is not the plan the user was shown"] for n in reply.notes)
    s.send("pancakes with syrup but no berries")  # now it is proposed and said
    assert s.send("yes").done and executor.runs == [[x["action"] for x in json.loads(VALID_PLAN)["sequence"]]]


def test_a_failed_confirmation_keeps_the_shown_plan_for_the_next_answer():
    executor = Recorder()
    s = Session("bt_action", "kitchen", ScriptedLLM({**MODIFICATION, "*explain_plan": "Three pancakes. OK?",
                                                     "*user_agrees": [LLMError("timeout", "slow"), "yes"]}),
                executor=executor)
    s.send("pancakes with syrup but no berries")
    assert s.send("yes").error.startswith("timeout") and executor.runs == []
    assert s.send("yes").done and len(executor.runs) == 1, "the user did see this plan"


def test_closed_sessions_leave_nothing_on_the_blackboard():
    """Issue 12, item 14: each closed session left ~68 py_trees blackboard clients behind."""
    blackboard = py_trees.blackboard.Blackboard
    before = (len(blackboard.clients), len(blackboard.storage), len(blackboard.metadata))
    for number in range(50):
        with Session(TREES[number % 3], "kitchen", ScriptedLLM(MODIFICATION, default="no"),
                     executor=Recorder()) as s:
            s.send("pancakes with syrup but no berries")
            assert len(blackboard.clients) > before[0]
    assert (len(blackboard.clients), len(blackboard.storage), len(blackboard.metadata)) == before
