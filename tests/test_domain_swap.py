"""Domain swap: the same trees and the same dialogue tests on every shipped domain, with no edit.

Each domain's persona, catalogue and limits must reach the prompts and the checks; the trees' logic (judged
by the oracle, a perfect model built from each domain's case labels) must hold on every domain.
"""

import json
import shutil

import pytest

from engine.config.load import load_tree
from engine.domain import available_domains, load_domain
from engine.domain.plan import Plan, check_plan
from engine.errors import ConfigErrors
from engine.evaluation.cases import load_cases
from engine.evaluation.evaluate import evaluate
from engine.evaluation.oracle import OracleLLM
from engine.llm.base import Raw
from engine.llm.scripted import ScriptedLLM
from engine.runtime.session import Session

DOMAINS = ["kitchen", "barista", "household", "hotel"]
TREES = ["bt_action", "bt_action_plus", "baseline"]


def test_the_shipped_domains_are_all_found():
    assert set(DOMAINS) <= set(available_domains())


def letter_of(title):
    """A KNOWNO answer: the letter of the option with this title (the options are permuted per request)."""
    def answer(messages):
        line = next(line for line in messages[-1]["content"].splitlines() if line[3:] == title)
        return Raw(line[0], [{line[0]: 0.0}])
    return answer


@pytest.mark.parametrize("tree", TREES)
@pytest.mark.parametrize("name", DOMAINS)
def test_persona_catalogue_and_limits_reach_every_prompt(name, tree):
    domain = load_domain(name)
    llm = ScriptedLLM({}, default="no")
    session = Session(tree, domain, llm)
    session.send("hmm, what would you suggest")
    assert llm.seen, "the turn asked the model something"
    system = llm.seen[0][1][0]["content"]
    assert domain.persona.name in system and str(domain.limits.max_quantity) in system
    shown = session.runtime.retrieved().tasks  # a large catalogue is cut to the message's shortlist
    assert len(shown) == len(domain.tasks) or len(shown) <= 25
    for task in shown:
        assert domain.tasks[task].title in system
    for action in {step.action for task in shown for step in domain.tasks[task].steps}:
        assert action + "(" in system
    others = {load_domain(n).persona.name for n in DOMAINS if n != name}
    assert not any(other in system for other in others), "nothing of another domain leaks in"


@pytest.mark.parametrize("name", DOMAINS)
def test_the_same_clear_dialogue_runs_the_first_known_task_of_each_domain(name):
    domain = load_domain(name)
    task = next(iter(domain.tasks.values()))
    llm = ScriptedLLM({"*is_ambiguous": "no", "*is_known_task": "yes", "*knowno_mapping": letter_of(task.title),
                       "*mapping_holds": "yes"})
    reply = Session("bt_action", domain, llm).send(f"I would like the {task.title}, please")
    assert (reply.category, reply.task, reply.done) == ("clear", task.id, True)
    assert reply.plan["sequence"][-1]["action"].split("(")[0] in domain.plan_end


@pytest.mark.parametrize("name", DOMAINS)
def test_the_same_modification_dialogue_proposes_and_executes_a_checked_plan(name):
    domain = load_domain(name)
    task = next(iter(domain.tasks.values()))
    plan = json.dumps(Plan([s.text for s in task.steps]).as_json())
    llm = ScriptedLLM({"*is_ambiguous": "no", "*is_known_task": "no", "*is_physical_request": "yes",
                       "*is_capable": "yes", "*really_needs_new_plan": "yes", "*is_feasible": "yes",
                       "*generate_plan": plan, "*explain_plan": "Here is the plan. Shall I?", "*user_agrees": "yes"})
    session = Session("bt_action", domain, llm)
    first = session.send("the first thing you know, but a little different")
    assert first.category == "modification" and first.proposal is not None and not first.done
    second = session.send("yes")
    assert second.done and second.plan == first.proposal


@pytest.mark.parametrize("name", DOMAINS)
def test_each_domains_limits_reach_the_checker(name):
    domain = load_domain(name)
    task = next(iter(domain.tasks.values()))
    steps = [s.text for s in task.steps] * (domain.limits.max_steps // len(task.steps) + 1)
    problems = check_plan(Plan(steps), domain).messages()
    assert any(f"at most {domain.limits.max_steps}" in p for p in problems)


@pytest.mark.parametrize("name", DOMAINS)
def test_a_known_task_with_an_unknown_action_fails_with_the_line_of_the_step(name, tmp_path):
    source = load_domain(name).path
    folder = tmp_path / name
    shutil.copytree(source.parent, folder)
    text = (folder / "domain.yaml").read_text(encoding="utf-8")
    task = next(iter(load_domain(name).tasks.values()))
    first = task.steps[0].text
    broken = text.replace(f"- {first}\n", "- teleport_somewhere(1)\n", 1)
    assert broken != text
    (folder / "domain.yaml").write_text(broken, encoding="utf-8")
    line = broken[:broken.index("teleport_somewhere")].count("\n") + 1
    with pytest.raises(ConfigErrors) as info:
        load_domain(folder)
    assert f"domain.yaml:{line}:" in str(info.value) and "teleport_somewhere" in str(info.value)


@pytest.mark.parametrize("tree", ["bt_action", "bt_action_plus"])
@pytest.mark.parametrize("name", DOMAINS)
def test_the_tree_logic_holds_on_every_domain(name, tree):
    """With every node answered right (the oracle), the unchanged tree gets each domain's cases right."""
    domain, spec = load_domain(name), load_tree(f"trees/{tree}.yaml")
    result = evaluate(spec, domain, OracleLLM(spec, domain), load_cases(domain))
    assert result.failures() == []
