"""Task parameters (issue 24): the schema, the model (`Task.bind`, defaults), the domain checks and hint, the
`fill_parameters` node in a conversation, cases' `params`/`asks`, and the documented example domain, validated
and evaluated with the oracle on both shipped trees."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from engine.cli import main
from engine.config.load import check_file, load_tree
from engine.domain import load_domain
from engine.domain.model import step_refs, substitute
from engine.evaluation.cases import load_cases
from engine.evaluation.evaluate import NullExecutor, evaluate
from engine.evaluation.oracle import OracleLLM
from engine.grounding import ground
from engine.grounding.values import read_values
from engine.llm.scripted import ScriptedLLM
from engine.nodes.parameters import question
from engine.runtime.session import Session

ROOT = Path(__file__).resolve().parent.parent
DOC = (ROOT / "docs" / "authoring.md").read_text(encoding="utf-8")
DOMAIN = re.search(r"<!-- example: breakfast -->\n```yaml\n(.*?)```", DOC, re.DOTALL).group(1)
CASES = re.search(r"<!-- example: breakfast-cases -->\n```yaml\n(.*?)```", DOC, re.DOTALL).group(1)
TREES = ROOT / "trees"


@pytest.fixture
def folder(tmp_path) -> Path:
    place = tmp_path / "breakfast"
    place.mkdir()
    (place / "domain.yaml").write_text(DOMAIN, encoding="utf-8")
    (place / "cases.yaml").write_text(CASES, encoding="utf-8")
    return place


@pytest.fixture
def domain(folder):
    return load_domain(folder)


def _with(tmp_path: Path, edit) -> list[str]:
    """The errors and warnings of the documented domain changed by ``edit`` (a function of its data)."""
    data = yaml.safe_load(DOMAIN)
    edit(data)
    path = tmp_path / "domain.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return [str(e) for e in check_file(path)]


# -- the model -------------------------------------------------------------------------------------


def test_steps_bind_the_defaults_else_the_first_value(domain):
    task = domain.tasks["cook_bacon"]
    assert [p.name for p in task.params] == ["pan", "slices"]
    assert task.allowed["pan"] == ("frying_pan", "grill_pan") and task.allowed["slices"] == (1, 2, 3, 4, 5, 6)
    assert [s.text for s in task.steps] == ["fetch(frying_pan)", "cook_bacon(2, frying_pan)", "serve()"]
    assert task.steps[1].args == (2, "frying_pan") and task.steps[1].pointer == "/tasks/cook_bacon/steps/1"
    assert task.templates == ("fetch($pan)", "cook_bacon($slices, $pan)", "serve()")
    assert [p.name for p in task.open_params({})] == ["pan"]
    assert task.open_params({"pan": "grill_pan"}) == []


def test_bind_gives_the_concrete_steps(domain):
    task = domain.tasks["cook_bacon"]
    assert [s.text for s in task.bind({"pan": "grill_pan", "slices": 4})] == \
        ["fetch(grill_pan)", "cook_bacon(4, grill_pan)", "serve()"]
    assert task.bind({"pan": "grill_pan"})[1].args == (2, "grill_pan")
    assert task.complete({"pan": "grill_pan"}) == {"pan": "grill_pan", "slices": 2}
    with pytest.raises(ValueError, match="pan of task 'cook_bacon' must be frying_pan or grill_pan"):
        task.bind({"pan": "wok"})
    with pytest.raises(ValueError, match="no parameter 'pot'"):
        task.bind({"pot": "grill_pan"})
    assert domain.tasks["toast"].bind({}) == domain.tasks["toast"].steps  # no parameters: the steps as they are


def test_placeholders_inside_names_and_whole_arguments():
    assert step_refs("brew(${tea}_leaves, $cups)") == ["tea", "cups"]
    assert substitute("brew(${tea}_leaves, $cups)", {"tea": "green", "cups": 2}) == "brew(green_leaves, 2)"


# -- the checks ------------------------------------------------------------------------------------


def test_the_documented_domain_validates_and_its_cases_load(folder, domain):
    assert check_file(folder / "domain.yaml") == []
    assert check_file(folder / "cases.yaml") == []
    cases = load_cases(domain, folder / "cases.yaml")
    first = cases[0].turns[0].expect
    assert first.params == {"pan": "grill_pan", "slices": 2}
    assert cases[1].turns[0].expect.asks == "pan"


def test_an_unknown_parameter_in_a_step_is_located(tmp_path):
    def edit(data):
        data["tasks"]["cook_bacon"]["steps"][1] = "cook_bacon($slices, $pna)"
    errors = _with(tmp_path, edit)
    assert any(re.search(r"domain\.yaml:\d+:\d+: error: /tasks/cook_bacon/steps/1: unknown parameter '\$pna' "
                         r"\(did you mean '\$pan'\?\)", e) for e in errors), errors


def test_a_default_must_be_allowed(tmp_path):
    def edit(data):
        data["tasks"]["cook_bacon"]["params"][0]["default"] = "wok"
    errors = _with(tmp_path, edit)
    assert any("error: /tasks/cook_bacon/params/0/default: default 'wok' is not a value 'pan' allows" in e
               for e in errors), errors


def test_every_value_is_checked_and_the_failing_one_named(tmp_path):
    def edit(data):  # the frying pan is fine, the wok is not a tool
        data["items"]["wok"] = {"kind": "prepared", "description": "A wok."}
        data["tasks"]["cook_bacon"]["params"][0]["one_of"] = ["frying_pan", "wok"]
    errors = _with(tmp_path, edit)
    assert any("/tasks/cook_bacon/steps/0: fetch: pan must be an item of kind tool, got 'wok' (prepared) "
               "(when pan is wok)" in e for e in errors), errors
    assert not any("frying_pan" in e and "when" in e for e in errors), errors


def test_values_beyond_a_limit_are_found_in_the_combinations(tmp_path):
    def edit(data):  # 6 slices need 6 bacon: stock 5 fails only for the largest values
        data["items"]["bacon"]["stock"] = 5
    errors = _with(tmp_path, edit)
    assert any("/tasks/cook_bacon/steps/1" in e and "slices is 6" in e for e in errors), errors


def test_two_tasks_one_item_apart_get_a_hint_not_an_error(tmp_path, capsys):
    def edit(data):
        data["tasks"]["bacon_fry"] = {"title": "fried bacon", "description": "In the frying pan.",
                                      "steps": ["fetch(frying_pan)", "cook_bacon(2, frying_pan)", "serve()"]}
        data["tasks"]["bacon_grill"] = {"title": "grilled bacon", "description": "In the grill pan.",
                                        "steps": ["fetch(grill_pan)", "cook_bacon(2, grill_pan)", "serve()"]}
    found = _with(tmp_path, edit)
    assert any(re.search(r"warning: /tasks/bacon_grill: tasks 'bacon_fry' and 'bacon_grill' differ only by "
                         r"frying_pan/grill_pan: declare one task with a parameter", e) for e in found), found
    assert all(": warning: " in e for e in found), found
    load_domain(tmp_path / "domain.yaml")  # a warning does not stop the domain loading
    assert main(["validate", str(tmp_path / "domain.yaml")]) == 0
    assert "differ only by frying_pan/grill_pan" in capsys.readouterr().err


def test_an_unused_parameter_is_a_warning(tmp_path):
    def edit(data):
        data["tasks"]["toast"]["params"] = [{"name": "slices", "type": "number", "min": 1, "max": 4, "default": 2}]
    assert any("warning: /tasks/toast/params/0/name: parameter 'slices' is not used by any step" in e
               for e in _with(tmp_path, edit))


def test_cases_name_known_parameters_and_values(folder):
    (folder / "cases.yaml").write_text(CASES.replace("params: {pan: grill_pan, slices: 2}", "params: {pan: wok}")
                                       .replace("asks: pan, category", "asks: pot, category"), encoding="utf-8")
    errors = [str(e) for e in check_file(folder / "cases.yaml")]
    assert any("/cases/0/turns/0/expect/params/pan: pan of task 'cook_bacon' must be frying_pan or grill_pan, "
               "got 'wok'" in e for e in errors), errors
    assert any("/cases/1/turns/0/expect/asks: no parameter 'pot' in any task (known: pan, slices)" in e
               for e in errors), errors


def test_calibration_examples_may_carry_params(folder):
    path = folder / "calibration.yaml"
    path.write_text("domain: breakfast\nexamples:\n"
                    "  - {id: a, user: bacon in the grill pan, category: clear, task: cook_bacon, "
                    "params: {pan: grill_pan}}\n"
                    "  - {id: b, user: bacon in a wok, category: clear, task: cook_bacon, params: {pan: wok}}\n",
                    encoding="utf-8")
    errors = [str(e) for e in check_file(path)]
    assert len(errors) == 1 and "/examples/1/params/pan: pan of task 'cook_bacon' must be" in errors[0], errors


# -- reading values --------------------------------------------------------------------------------


@pytest.mark.parametrize("text, asking, values", [
    ("cook bacon in the grill pan", None, {"pan": "grill_pan"}),
    ("cook 3 slices of bacon in the skillet", None, {"pan": "frying_pan", "slices": 3}),
    ("cook bacon", None, {}),
    ("the grill one", None, {}),          # a word of one value's name only counts as an answer
    ("the grill one", "pan", {"pan": "grill_pan"}),
    ("grill pan", "pan", {"pan": "grill_pan"}),
    ("the second", "pan", {"pan": "grill_pan"}),
    ("the first one please", "pan", {"pan": "frying_pan"}),
    ("2", "pan", {"pan": "grill_pan"}),
    ("four", "slices", {"slices": 4}),
])
def test_read_values(domain, text, asking, values):
    assert read_values(ground(text, domain), domain.tasks["cook_bacon"], domain, asking=asking).values == values


def test_several_values_or_one_beyond_the_bounds_are_not_read(domain):
    task = domain.tasks["cook_bacon"]
    read = read_values(ground("cook bacon in the frying pan or the grill pan", domain), task, domain)
    assert read.values == {} and read.several == ("pan",)
    read = read_values(ground("cook 9 slices of bacon in the grill pan", domain), task, domain)
    assert read.values == {"pan": "grill_pan"} and read.beyond == {"slices": 9}


def test_the_question(domain):
    task = domain.tasks["cook_bacon"]
    assert question(task, task.params[0]) == "Which pan: the frying pan or the grill pan?"
    assert question(task, task.params[1]) == "How many slices (1 to 6)?"


# -- in a conversation -----------------------------------------------------------------------------


class Recorder:
    def __init__(self):
        self.runs = []

    def execute(self, plan, task, domain):
        self.runs.append((task.id if task else None, list(plan.steps)))


def _session(domain, tree="bt_action_plus.yaml"):
    executor = Recorder()
    return Session(load_tree(TREES / tree), domain, ScriptedLLM({}), executor=executor), executor


def test_a_named_value_runs_bound(domain):
    session, executor = _session(domain)
    reply = session.send("Could you cook bacon in the grill pan?")
    assert reply.done and reply.task == "cook_bacon" and reply.params == {"pan": "grill_pan", "slices": 2}
    assert executor.runs == [("cook_bacon", ["fetch(grill_pan)", "cook_bacon(2, grill_pan)", "serve()"])]
    assert reply.text == "Great, I will cook bacon (grill pan, 2 slices) now."  # cook_bacon acts: an imperative


def test_an_open_parameter_is_asked_about_and_the_answer_runs_it(domain):
    session, executor = _session(domain)
    reply = session.send("cook 4 slices of bacon")
    assert not reply.done and reply.category == "ambiguous" and executor.runs == []
    assert reply.text == "Which pan: the frying pan or the grill pan?"
    reply = session.send("the grill one")
    assert reply.done and reply.params == {"pan": "grill_pan", "slices": 4}  # the slices said first are kept
    assert executor.runs == [("cook_bacon", ["fetch(grill_pan)", "cook_bacon(4, grill_pan)", "serve()"])]


def test_an_answer_that_is_no_value_is_a_new_request(domain):
    session, executor = _session(domain)
    session.send("cook bacon")
    reply = session.send("toast please")
    assert reply.done and reply.task == "toast" and reply.params is None
    assert executor.runs == [("toast", ["toast_bread(2)", "serve()"])]


def test_a_tree_without_the_node_runs_the_defaults(domain, tmp_path):
    tree = tmp_path / "plain.yaml"
    tree.write_text("tree: plain\nprompts: {prompts: {}}\nroot:\n  type: sequence\n  children:\n"
                    "    - {type: ground_request}\n    - {type: catalogue_guard, decides: clear, task: task}\n"
                    "    - {type: execute, task: task, category: clear}\n", encoding="utf-8")
    executor = Recorder()
    session = Session(load_tree(tree), domain, ScriptedLLM({}), executor=executor)
    reply = session.send("cook bacon in the grill pan")
    assert reply.done and executor.runs == [("cook_bacon", ["fetch(frying_pan)", "cook_bacon(2, frying_pan)",
                                                            "serve()"])]


# -- evaluation ------------------------------------------------------------------------------------


@pytest.mark.parametrize("tree", ["bt_action_plus.yaml", "bt_action.yaml"])
def test_the_oracle_passes_every_case(domain, folder, tree):
    spec = load_tree(TREES / tree)
    result = evaluate(spec, domain, OracleLLM(spec, domain), load_cases(domain, folder / "cases.yaml"))
    assert result.failures() == [] and result.summary()["passed"] == 5


def test_a_tree_without_the_node_misses_the_params_cases(domain, folder, tmp_path):
    """The baseline has no fill_parameters: a named value is not read, an open one takes the first value."""
    spec = load_tree(TREES / "baseline.yaml")
    result = evaluate(spec, domain, OracleLLM(spec, domain), load_cases(domain, folder / "cases.yaml"))
    failed = {f["case"] for f in result.failures()}
    assert "no-parameters" not in failed and {"names-the-pan", "asked-for-the-pan"} <= failed


def test_params_and_asks_are_judged(domain, folder):
    spec = load_tree(TREES / "bt_action_plus.yaml")
    cases = load_cases(domain, folder / "cases.yaml")
    wrong = CASES.replace("params: {pan: grill_pan, slices: 2}", "params: {pan: frying_pan}") \
        .replace("expect: {asks: pan}", "expect: {executes: cook_bacon}")
    (folder / "cases.yaml").write_text(wrong, encoding="utf-8")
    failures = evaluate(spec, domain, OracleLLM(spec, domain), load_cases(domain, folder / "cases.yaml")).failures()
    said = [f for failure in failures for f in failure["failures"]]
    assert "params: expected pan frying_pan, got grill_pan" in said
    assert "executes: expected cook_bacon, got nothing" in said
    assert len(cases) == 5


def test_validate_and_eval_commands(folder, tmp_path, capsys):
    assert main(["validate", str(folder)]) == 0
    out = tmp_path / "report"
    assert main(["eval", "--tree", str(TREES / "bt_action_plus.yaml"), "--domain", str(folder), "--model", "oracle",
                 "--min-accuracy", "1.0", "-o", str(out)]) == 0


def test_shipped_domains_have_no_task_params():
    for name in ("kitchen", "barista", "household"):
        domain = load_domain(name)
        assert all(not t.params for t in domain.tasks.values())
        assert [str(e) for e in check_file(ROOT / "domains" / name / "domain.yaml")] == []


def test_execute_without_the_node_in_session_notes_no_params(domain):
    session = Session(load_tree(TREES / "bt_action_plus.yaml"), domain, ScriptedLLM({}), executor=NullExecutor())
    reply = session.send("toast please")
    assert reply.done and reply.params is None and "params" not in reply.as_dict()


def test_a_word_of_the_tasks_own_name_names_no_value(tmp_path):
    data = yaml.safe_load(DOMAIN)
    data["tasks"]["cook_bacon"]["title"] = "cook bacon in a pan"
    data["items"]["frying_pan"]["synonyms"] = ["skillet", "pan"]
    (tmp_path / "domain.yaml").write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    domain = load_domain(tmp_path)
    task = domain.tasks["cook_bacon"]
    assert read_values(ground("cook bacon in a pan", domain), task, domain).values == {}  # asked, not the frying pan
    assert read_values(ground("cook bacon in a pan, the skillet", domain), task, domain).values == {"pan": "frying_pan"}


# -- the hotel's kinds of answer (issue: parameters decided poorly) --------------------------------------------


def _counted_domain(tmp_path, title="bring hangers"):
    """The documented domain with a task whose count is called ``count`` ("bring hangers", 1..4)."""
    data = yaml.safe_load(DOMAIN)
    data["items"]["hanger"] = {"kind": "ingredient", "description": "A coat hanger.", "stock": 8}
    data["actions"]["bring_things"] = {"description": "Fetch some things.",
                                      "params": [{"name": "n", "type": "number", "min": 1, "max": 4}],
                                      "consumes": {"hanger": "$n"}}
    data["tasks"]["bring_hangers"] = {"title": title, "description": "Brings coat hangers.",
                                      "params": [{"name": "count", "type": "number", "min": 1, "max": 4,
                                                  "default": 2, "description": "how many"}],
                                      "steps": ["bring_things($count)", "serve()"]}
    (tmp_path / "domain.yaml").write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return load_domain(tmp_path)


def test_a_count_beyond_its_bounds_is_declined_with_the_bound(tmp_path):
    domain = _counted_domain(tmp_path)
    task = domain.tasks["bring_hangers"]
    assert question(task, task.params[0]) == "How many hangers (1 to 4)?"  # never "How many count"
    session, executor = _session(domain)
    reply = session.send("bring five hangers please")  # within the domain's limit of 6
    assert reply.category == "infeasible" and not reply.done and executor.runs == []
    assert reply.text == "I'm sorry, but I can't do that. 5 hangers is outside what I can bring (1 to 4 hangers)."
    reply = session.send("bring 3 hangers")
    assert reply.done and reply.params == {"count": 3} and reply.text == "Great, I will bring hangers (3 hangers) now."


def test_doing_is_decided_over_the_catalogue(tmp_path):
    domain = _counted_domain(tmp_path, title="fetch hangers")  # no "the"/"a" after the verb; fetch acts
    assert domain.tasks["bring_hangers"].doing and domain.tasks["cook_bacon"].doing
    assert not domain.tasks["toast"].doing  # one word names a thing
    data = yaml.safe_load(DOMAIN)
    data["tasks"]["cook_pancakes"] = {"title": "cook pancakes", "description": "Pancakes.", "steps": ["serve()"]}
    data["tasks"]["cook_the_eggs"] = {"title": "cook the eggs", "description": "Eggs.", "steps": ["serve()"]}
    data["tasks"]["curtains"] = {"title": "open or close the curtains", "description": "Curtains.",
                                 "steps": ["serve()"]}
    (tmp_path / "domain.yaml").write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    tasks = load_domain(tmp_path).tasks
    assert tasks["cook_pancakes"].doing and tasks["cook_the_eggs"].doing and tasks["curtains"].doing
    for name in ("kitchen", "barista", "household"):  # the shipped titles read as they did
        assert [t.doing for t in load_domain(name).tasks.values()] == \
            [t.imperative is None or t.imperative for t in load_domain(name).tasks.values()]


@pytest.fixture(scope="module")
def hotel():
    return load_domain("hotel")


@pytest.mark.parametrize("asked, text, value", [
    ("Which position: open or closed?", "open them", "open"),
    ("Which position: open or closed?", "close them", "closed"),
    ("Which position: open or closed?", "no, close them", "closed"),
])
def test_a_verb_form_or_a_yes_no_answer_fills_a_choice(hotel, asked, text, value):
    task = hotel.tasks["set_the_curtains"]
    assert read_values(ground(text, hotel), task, hotel, asking="position").values == {"position": value}


def test_a_request_naming_a_choice_by_its_verb_runs_with_it(hotel):
    session = Session(load_tree(TREES / "bt_action_plus.yaml"), hotel, ScriptedLLM({}), executor=NullExecutor())
    reply = session.send("open the curtains")
    assert reply.done and reply.task == "set_the_curtains" and reply.params == {"position": "open"}
    assert reply.text == "Great, I will open or close the curtains (open) now."  # an imperative title


@pytest.mark.parametrize("text, asking, value", [
    ("yes, a feather one", "pillow", "feather_pillow"),
    ("the second one", "pillow", "foam_pillow"),
    ("the memory foam", "pillow", "memory_foam_pillow"),
    ("the foam", "pillow", "foam_pillow"),  # the whole of foam pillow's own words, not part of memory foam's
])
def test_an_answer_by_position_or_a_distinctive_word_fills_it(hotel, text, asking, value):
    task = hotel.tasks["bring_a_pillow"]
    assert read_values(ground(text, hotel), task, hotel, asking=asking).values.get("pillow") == value


def test_a_yes_with_a_value_after_a_guess_fills_it(hotel):
    session = Session(load_tree(TREES / "bt_action_plus.yaml"), hotel, ScriptedLLM({}), executor=NullExecutor())
    session.situate([("user", "da pillow"), ("robot", "Did you mean bring a pillow?")])
    reply = session.send("yes, a feather one")
    assert reply.done and reply.task == "bring_a_pillow" and reply.params == {"pillow": "feather_pillow", "count": 1}
