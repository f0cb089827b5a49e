"""Issue 13 item 7, the gaps a new domain author hit: choice parameters, count-only limits, ``run --model
oracle`` and the evaluation report's per-turn plan, trace and notes."""

import json
from pathlib import Path

from engine.cli import main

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
