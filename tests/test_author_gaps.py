"""Issue 13 item 7, the gaps a new domain author hit: choice parameters, count-only limits, ``run --model
oracle`` and the evaluation report's per-turn plan, trace and notes."""

import json
import re
from pathlib import Path

from engine.cli import main
from engine.config.load import check_file
from engine.domain import load_domain
from engine.domain.edit import ALL, Edit
from engine.domain.plan import Plan, check_plan, parse_plan
from engine.domain.planner import apply_edit
from engine.llm.scripted import ScriptedLLM
from engine.runtime.session import Session

ORACLE_SCRIPT = """domain: kitchen
tree: bt_action_plus
turns:
  - user: I'd like pancakes with maple syrup but no berries please
    expect: {category: modification, task: pancakes_with_maple_syrup_and_berries, plan: {omits: [berries]}}
  - user: yes please
    labels: {user_agrees: true}
    expect: {category: modification, done: true}
"""


# -- eval's report.json: plan, trace and notes per turn -----------------------------------------------


def test_the_eval_report_keeps_each_turns_plan_trace_and_notes(tmp_path):
    assert main(["eval", "--domain", "kitchen", "--model", "oracle", "--tree", "bt_action_plus", "--tag", "core18",
                 "-o", str(tmp_path)]) == 0
    report = json.loads((tmp_path / "report.json").read_text(encoding="utf-8"))
    turns = [t for case in report["trees"][0]["cases"] for t in case["turns"]]
    assert turns and all({"plan", "trace", "notes"} <= set(t) for t in turns)
    modifications = [t for t in turns if t["expected"] == "modification" and t["plan"]]
    assert modifications, "a modification turn carries the plan it proposed"
    assert all(isinstance(s["action"], str) for t in modifications for s in t["plan"]["sequence"])
    for t in turns:
        assert t["trace"] and all(entry.rsplit(" ", 1)[1] in ("SUCCESS", "FAILURE", "RUNNING", "INVALID")
                                  for entry in t["trace"])
        assert all("node" in n and "trace" not in n for n in t["notes"]), "notes do not repeat the trace"
    assert any(n["node"].endswith("ground_in_catalogue") and "decision" in n for t in turns for n in t["notes"]), \
        "grounding's notes are kept"


# kitchen-core18 cannot be replayed until its cassette is recorded again (bt_action's decline_out_of_scope
# prompt changed before this; tests/test_eval_recorded.py fails on it too), so it keeps the older format
NOT_REPLAYABLE = {Path("docs/results/kitchen-core18/report.json")}


def test_the_recorded_reports_carry_plan_trace_and_notes():
    for path in set(Path("docs/results").glob("**/report.json")) - NOT_REPLAYABLE:
        report = json.loads(path.read_text(encoding="utf-8"))
        turns = [t for tree in report["trees"] for case in tree["cases"] for t in case["turns"]]
        assert turns and all({"plan", "trace", "notes"} <= set(t) and t["trace"] for t in turns), path


# -- run --model oracle --------------------------------------------------------------------------------


def test_run_with_the_oracle_plays_a_labelled_script(tmp_path, capsys):
    script = tmp_path / "dialogue.yaml"
    script.write_text(ORACLE_SCRIPT, encoding="utf-8")
    out = tmp_path / "replies.json"
    assert main(["run", "--script", str(script), "--model", "oracle", "--no-transcript", "-o", str(out)]) == 0
    replies = json.loads(out.read_text(encoding="utf-8"))
    assert [r["user"] for r in replies] == ["I'd like pancakes with maple syrup but no berries please", "yes please"]
    assert replies[0]["category"] == "modification" and not replies[0]["done"] and replies[0]["proposal"]
    assert replies[1]["done"], "the oracle agreed to the proposal, as the label says"
    steps = [s["action"] for s in replies[1]["plan"]["sequence"]]
    assert steps and not any("berries" in s for s in steps)


def test_run_with_the_oracle_says_what_an_unlabelled_script_lacks(tmp_path, capsys):
    script = tmp_path / "plain.yaml"
    script.write_text("turns:\n  - I'm hungry\n", encoding="utf-8")
    assert main(["run", "--script", str(script), "--model", "oracle", "--no-transcript"]) == 2
    err = capsys.readouterr().err
    assert "turn 1" in err and "expect: {category:" in err


# -- choice parameters and count-only limits (the garage domain of docs/authoring-domains.md) ---------

GARAGE = re.search(r"<!-- example: garage -->\n```yaml\n(.*?)```",
                   Path("docs/authoring-domains.md").read_text(encoding="utf-8"), re.DOTALL).group(1)


def garage(tmp_path, text=GARAGE):
    path = tmp_path / "garage" / "domain.yaml"
    path.parent.mkdir(exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def test_a_domain_with_choice_and_measure_parameters_loads(tmp_path):
    domain = load_domain(garage(tmp_path))
    park, rinse, wash = domain.actions["park"], domain.actions["rinse"], domain.actions["wash"]
    assert park.params[0].type == "choice" and park.params[0].values == ("front", "rear")
    assert [p.unit for p in rinse.params] == ["bar", "seconds"] and not rinse.params[0].is_count
    assert wash.params[0].is_count and rinse.params[1].max > domain.limits.max_quantity
    catalogue = domain.catalogue()
    assert "park(side: choice of front|rear)" in catalogue
    assert "rinse(pressure: number 20..150 bar, duration: number 10..300 seconds)" in catalogue


def test_an_unknown_choice_value_in_a_task_step_is_located(tmp_path):
    path = garage(tmp_path, GARAGE.replace("      - park(rear)", "      - park(sideways)"))
    errors = [str(e) for e in check_file(path)]
    line = GARAGE.splitlines().index("      - park(rear)") + 1
    assert any(e.startswith(f"{path}:{line}:9: error: /tasks/full_service/steps/2:")
               and "side must be front or rear, got 'sideways'" in e for e in errors), errors


def test_check_plan_refuses_a_bad_choice_value_and_passes_the_good_one(tmp_path):
    domain = load_domain(garage(tmp_path))
    bad = check_plan(parse_plan({"sequence": [{"step": "1", "action": "park(sideways)"},
                                              {"step": "2", "action": "hand_over()"}]}), domain)
    assert not bad.valid and any("side must be front or rear" in m for m in bad.messages())
    assert check_plan(Plan(["park(rear)", "hand_over()"]), domain).valid


class Recorder:
    def __init__(self):
        self.runs = []

    def execute(self, plan, task, domain):
        self.runs.append(list(plan.steps))


def test_a_bad_choice_value_never_reaches_the_executor(tmp_path):
    path = garage(tmp_path)
    for value, runs in (("sideways", False), ("rear", True)):
        plan = json.dumps({"sequence": [{"step": "1", "action": f"park({value})"},
                                        {"step": "2", "action": "hand_over()"}]})
        executor = Recorder()
        session = Session("baseline", path, ScriptedLLM({"*": f"Sure! Here is the new sequence: {plan}"}),
                          executor=executor)
        reply = session.send("park it the other way round")
        assert executor.runs == ([[f"park({value})", "hand_over()"]] if runs else []), value
        assert reply.done is runs


def test_a_measure_may_exceed_max_quantity_but_a_count_may_not(tmp_path):
    domain = load_domain(garage(tmp_path))
    assert check_plan(Plan(["rinse(150, 300)", "hand_over()"]), domain).valid, "300 seconds is no count"
    assert not check_plan(Plan(["wash(5)", "hand_over()"]), domain).valid, "5 passes is over the count limit"
    counted = garage(tmp_path, GARAGE.replace("{name: duration, type: number, unit: seconds,",
                                              "{name: duration, type: number,"))
    assert any("max 300 exceeds limits.max_quantity (4)" in str(e) for e in check_file(counted))


def test_a_measure_cannot_be_an_effects_quantity(tmp_path):
    path = garage(tmp_path, GARAGE.replace("    consumes: {soap: $passes}",
                                           "    consumes: {soap: $passes}\n  soak:\n    description: Soaks.\n"
                                           "    params:\n      - {name: secs, type: number, unit: seconds, min: 1, "
                                           "max: 60}\n    consumes: {soap: $secs}"))
    assert any("'$secs' is a measure (in seconds), not a count" in str(e) for e in check_file(path))


def test_the_planner_scales_counts_and_passes_choices_and_measures_through(tmp_path):
    domain = load_domain(garage(tmp_path))
    plan = apply_edit(Edit("full_service", scale={ALL: 2.0}), domain)
    assert plan.steps == ["wash(4)", "rinse(120, 90)", "park(rear)", "hand_over()"]


def test_a_measure_said_in_a_request_sets_its_parameter_and_is_no_count(tmp_path):
    from engine.grounding import decide, ground
    from engine.grounding.actions import asked_steps

    domain = load_domain(garage(tmp_path))
    g = ground("Wash it and rinse it at 100 bar.", domain)
    assert g.quantities[0]["of"] == "measure" and not g.stray and not g.unknown
    assert asked_steps(g, domain) == [("wash", (2,)), ("rinse", (100, 90))]  # not "100 is more than 4"
    minutes = asked_steps(ground("Rinse it for two minutes.", domain), domain)
    assert minutes == [("rinse", (120, 120))]  # minutes in the parameter's seconds
    beyond = decide(ground("Rinse at 200 bar.", domain), domain)  # no thing asked for "bar": a bound
    assert beyond.category == "infeasible" and beyond.reason == "200 bar is outside what I can rinse with (20 to 150 bar)"
    long = decide(ground("Please rinse the car for 10 minutes.", domain), domain)
    assert long.reason == "600 seconds is outside what I can rinse with (10 to 300 seconds)"


def test_a_request_for_another_action_is_no_pick_of_an_offered_task(tmp_path):
    from engine.grounding import decide, ground

    domain = load_domain(garage(tmp_path))
    offered = ["full_service", "quick_park"]
    assert decide(ground("Please rinse the car for two minutes.", domain, offered=offered), domain) is None
    picked = decide(ground("park it", domain, offered=offered), domain)  # its own verb: a pick
    assert picked.category == "clear" and picked.task == "quick_park"
