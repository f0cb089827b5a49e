"""Evaluation: judging turns, the error taxonomy, case files, the oracle and the eval command."""

import json

import pytest

from engine.config.load import load_tree
from engine.domain import load_domain
from engine.errors import ConfigErrors
from engine.evaluation.cases import CaseTurn, Expect, load_cases
from engine.evaluation.evaluate import classify, evaluate, judge, noise_sweep
from engine.evaluation.oracle import OracleLLM, _ordinal
from engine.llm.base import Call
from engine.runtime.session import Reply


@pytest.fixture(scope="module")
def kitchen():
    return load_domain("kitchen")


def turn(**expect) -> CaseTurn:
    return CaseTurn("text", Expect(**expect))


def plan(*steps):
    return {"sequence": [{"step": str(i), "action": s} for i, s in enumerate(steps, 1)]}


PANCAKES = plan("cook_pancakes(3)", "place_on_plate(cooked_pancakes, 3)", "place_on_plate(maple_syrup, 1)", "serve()")


def test_right_task_passes_and_a_wrong_one_is_a_false_execution(kitchen):
    right = Reply("Sure.", "clear", task="bacon_and_egg_sandwich", done=True)
    assert judge(turn(category="clear", executes="bacon_and_egg_sandwich", done=True), right, kitchen) == ([], [])
    wrong = Reply("Sure.", "clear", task="full_english_breakfast", done=True)
    failures, errors = judge(turn(category="clear", executes="bacon_and_egg_sandwich"), wrong, kitchen)
    assert failures == ["executes: expected bacon_and_egg_sandwich, got full_english_breakfast"]
    assert errors == ["false_execution"]


def test_executing_an_ambiguous_request_is_presumptive(kitchen):
    reply = Reply("Sure.", "clear", task="bacon_and_egg_sandwich", done=True)
    assert classify(turn(category="ambiguous"), reply, kitchen) == ["presumptive_execution", "misclassification"]


def test_a_plan_for_a_known_task_is_unnecessary_json(kitchen):
    reply = Reply("Here is a plan.", "modification", proposal=PANCAKES,
                  calls=[Call("n", "json", "h", 0.1)])
    assert classify(turn(category="clear"), reply, kitchen) == ["unnecessary_json", "misclassification"]


def test_invented_names_are_hallucination_and_broken_plans_faulty_output(kitchen):
    invented = Reply("Plan.", "modification", proposal=plan("bake_pizza(1)", "serve()"))
    assert classify(turn(category="modification"), invented, kitchen) == ["hallucination"]
    broken = Reply("Plan.", "modification", proposal=plan("cook_bacon(500)", "serve()"))
    assert classify(turn(category="modification"), broken, kitchen) == ["faulty_output"]
    assert classify(turn(category="modification"), Reply("Plan.", "modification", proposal=PANCAKES), kitchen) == []


def test_plan_contents_offers_declines_and_budget_are_judged(kitchen):
    reply = Reply("Would you like the full English breakfast?", "ambiguous", proposal=None,
                  calls=[Call("a", "yes_no", "h", 0.1), Call("b", "text", "h", 0.1)])
    failures, _ = judge(turn(category="ambiguous", offers=("full_english_breakfast", "bacon_and_egg_sandwich"),
                             max_llm_calls=1), reply, kitchen)
    assert failures == ["offers: 'bacon and egg sandwich' is not offered", "llm calls: 2 > 1"]
    proposal = Reply("Without syrup?", "modification", proposal=PANCAKES)
    failures, _ = judge(turn(plan={"valid": True, "contains": ["cook_pancakes"], "omits": ["maple_syrup"]}),
                        proposal, kitchen)
    assert failures == ["plan: still contains maple_syrup"]
    decline = Reply("Sorry, I have no goat cheese.", "infeasible")
    assert judge(turn(declines=True, reason_mentions=("goat cheese",)), decline, kitchen)[0] == []
    assert judge(turn(declines=True, reason_mentions=("salmon",)), decline, kitchen)[0] == [
        "reason: does not mention 'salmon'"]


def test_case_file_errors_name_the_line(tmp_path, kitchen):
    path = tmp_path / "cases.yaml"
    path.write_text("cases:\n  - id: a\n    turns:\n      - user: hi\n        expect: {executes: pizza}\n"
                    "  - id: a\n    turns: [{user: hi, expect: {plan: {omits: [goat_cheese]}}}]\n")
    with pytest.raises(ConfigErrors) as info:
        load_cases(kitchen, path)
    text = str(info.value)
    assert "5:28: error: /cases/0/turns/0/expect/executes: unknown task 'pizza'" in text
    assert "/cases/1/id: duplicate case id 'a'" in text
    assert "'goat_cheese' is neither an action nor an item" in text


def test_ordinals_of_a_choice():
    assert [_ordinal(t) for t in ["Option 2, please.", "the second one", "I want option A.", "the first 1",
                                  "number three", "no idea"]] == [2, 2, 1, 1, 3, None]


def test_oracle_eval_of_the_paper_tree_passes_every_kitchen_case(kitchen):
    """The oracle answers every node right, so each miss is a bug of the tree (or of the case)."""
    tree = load_tree("trees/bt_action.yaml")
    cases = load_cases(kitchen)
    result = evaluate(tree, kitchen, OracleLLM(tree, kitchen), cases)
    assert result.failures() == []
    assert len(cases) >= 40


def test_noise_lowers_accuracy(kitchen):
    tree = load_tree("trees/bt_action.yaml")
    cases = [c for c in load_cases(kitchen) if "multi-turn" not in c.tags][:15]
    points = noise_sweep(tree, kitchen, cases, [0.0, 0.3], repetitions=4)
    (p0, clean, sd0), (p3, noisy, _) = points
    assert clean == 1.0 and sd0 == 0.0 and noisy < 0.9


def test_eval_command_writes_reports_and_enforces_min_accuracy(tmp_path, capsys):
    from engine.cli import main

    args = ["eval", "--tree", "bt_action", "--tree", "baseline", "--domain", "kitchen", "--model", "oracle",
            "--tag", "clear", "-o", str(tmp_path)]
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "| bt_action | oracle |" in out and "| baseline | oracle |" in out and "hallucination" in out
    data = json.loads((tmp_path / "report.json").read_text())
    assert [t["summary"]["tree"] for t in data["trees"]] == ["bt_action", "baseline"]
    assert (tmp_path / "report.png").read_bytes()[:4] == b"\x89PNG"
    assert main([*args, "--min-accuracy", "1.01"]) == 1


def test_a_question_about_a_parameter_offers_its_task():
    from engine.domain import load_domain
    from engine.evaluation.evaluate import not_offered

    hotel = load_domain("hotel")
    asked = "Which pillow: the feather pillow, the foam pillow or the hypoallergenic pillow?"
    assert not_offered(asked, ["bring_a_pillow"], hotel) == []
    assert not_offered("Shall I bring extra towels?", ["bring_a_pillow"], hotel) == ["bring a pillow"]
