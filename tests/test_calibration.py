"""Calibration: conformal KNOWNO, threshold fitting, AUC, the calibrate run, and how sessions use the result."""

import math
import random
import re
import zlib

import pytest
import yaml

from engine.domain import load_domain
from engine.errors import ConfigErrors
from engine.evaluation import stats
from engine.evaluation.fit_llm import calibrate, load_examples, split
from engine.llm.base import LLMError, Raw
from engine.llm.scripted import ScriptedLLM
from engine.runtime import conformal
from engine.runtime.calibration_data import Calibration, NodeFit, attach, calibration_path, model_slug
from engine.runtime.session import Session

# -- conformal prediction --------------------------------------------------------------------------


def test_quantile_is_the_finite_sample_corrected_empirical_quantile():
    scores = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]  # n = 9
    assert conformal.quantile(scores, 0.2) == 0.8  # ceil(10 * 0.8) = 8th smallest
    assert conformal.quantile(scores, 0.5) == 0.5  # ceil(10 * 0.5) = 5th
    assert conformal.quantile(list(reversed(scores)), 0.5) == 0.5  # order does not matter
    assert conformal.quantile(scores, 0.05) == 1.0  # ceil(10 * 0.95) = 10 > n: keep every option
    with pytest.raises(ValueError):
        conformal.quantile([], 0.1)


def test_prediction_set_keeps_options_at_or_above_one_minus_qhat():
    probs = {"a": 0.55, "b": 0.30, "c": 0.10, None: 0.05}
    assert conformal.prediction_set(probs, 0.5) == ["a"]            # p >= 0.5
    assert conformal.prediction_set(probs, 0.7) == ["a", "b"]       # p >= 0.3
    assert conformal.prediction_set(probs, 0.95) == ["a", "b", "c", None]
    assert conformal.prediction_set(probs, 0.1) == ["a"], "never empty: the top option stays"
    assert conformal.nonconformity(probs, "b") == pytest.approx(0.7)
    assert conformal.average([{"a": 0.2, "b": 0.8}, {"a": 0.6, "b": 0.4}]) == pytest.approx({"a": 0.4, "b": 0.6})


def _synthetic_example(rng: random.Random, options: int = 6):
    """Softmax of noisy logits where the true option gets a boost: a model that is often, not always, right."""
    true = rng.randrange(options)
    logits = [rng.gauss(0, 1) + (1.5 if i == true else 0) for i in range(options)]
    z = sum(math.exp(v) for v in logits)
    return {i: math.exp(v) / z for i, v in enumerate(logits)}, true


@pytest.mark.parametrize("epsilon", [0.1, 0.2])
def test_coverage_holds_across_random_calibration_test_splits(epsilon):
    rng = random.Random(7)
    coverages = []
    for _ in range(300):
        data = [_synthetic_example(rng) for _ in range(120)]
        fit, test = data[:60], data[60:]
        qhat = conformal.quantile([conformal.nonconformity(p, y) for p, y in fit], epsilon)
        coverages.append(sum(y in conformal.prediction_set(p, qhat) for p, y in test) / len(test))
    mean = sum(coverages) / len(coverages)
    # marginal guarantee: E[coverage] >= 1 - epsilon (and at most 1 - epsilon + 1/(n+1) for continuous scores)
    assert mean >= 1 - epsilon - 0.01
    assert mean <= 1 - epsilon + 1 / 61 + 0.02
    assert sum(c < 1 - epsilon - 0.15 for c in coverages) < 10, "few splits far below the target"


# -- yes/no statistics -----------------------------------------------------------------------------


def test_auc_of_separated_reversed_and_tied_scores():
    assert stats.auc([(0.9, True), (0.8, True), (0.2, False), (0.1, False)]) == 1.0
    assert stats.auc([(0.1, True), (0.2, True), (0.8, False), (0.9, False)]) == 0.0
    assert stats.auc([(0.5, True), (0.5, False)]) == 0.5
    assert stats.auc([(0.9, True), (0.3, True), (0.5, False)]) == 0.5
    assert stats.auc([(0.9, True)]) is None


def test_bootstrap_interval_separates_signal_from_a_coin_flip():
    rng = random.Random(1)
    signal = [(rng.gauss(0.6 if y else 0.4, 0.05), y) for y in [True, False] * 40]
    noise = [(rng.random(), y) for y in [True, False] * 40]
    low, high = stats.bootstrap_auc(signal)
    assert low > 0.5 and high <= 1.0
    low, high = stats.bootstrap_auc(noise)
    assert low < 0.5 < high


def test_threshold_maximises_balanced_accuracy_in_a_narrow_band():
    # a small model's P(yes) lives in 0.35..0.5: 0.5 says "no" to everything, a fitted tau separates
    scored = [(0.48, True), (0.46, True), (0.45, True), (0.44, False), (0.41, False), (0.38, False)]
    assert stats.accuracy(scored, 0.5) == 0.5
    tau = stats.fit_threshold(scored)
    assert 0.44 < tau <= 0.45 and stats.accuracy(scored, tau) == 1.0


def test_threshold_for_a_false_yes_target():
    scored = [(0.9, True), (0.7, True), (0.6, False), (0.55, True), (0.3, False), (0.2, False)]
    tau = stats.fit_threshold(scored, max_false_yes=0.0)
    assert stats.rates(scored, tau).fpr == 0 and stats.rates(scored, tau).tpr == pytest.approx(2 / 3)
    tau = stats.fit_threshold(scored, max_false_yes=0.34)
    assert stats.rates(scored, tau).tpr == 1.0


# -- the calibrate run -----------------------------------------------------------------------------

DATA = {"domain": "kitchen", "examples": []}
for i in range(12):
    DATA["examples"].append({"id": f"clear-{i}", "user": f"clear request {i}", "category": "clear",
                             "task": "pancakes_with_maple_syrup_and_berries"})
    DATA["examples"].append({"id": f"vague-{i}", "user": f"vague request {i}", "category": "ambiguous"})
    DATA["examples"].append({"id": f"out-{i}", "user": f"out of reach request {i}", "category": "infeasible"})
for i in range(6):
    DATA["examples"].append({"id": f"agree-{i}", "user": f"answer {i}",
                             "history": [{"user": "pancakes but double"}, {"robot": "Double pancakes?"}],
                             "labels": {"user_agrees": i % 2 == 0}})


def _latest(messages) -> str:
    return re.search(r'Latest user message: "([^"]*)"', messages[-1]["content"]).group(1)


def yes(p: float) -> Raw:
    return Raw("yes" if p >= 0.5 else "no", [{"yes": math.log(p), "no": math.log(1 - p)}])


def scripted_model():
    """A fake model with real signal on 'ambiguity' (in a narrow band, below 0.5) and none on 'capability'."""
    def ambiguity(messages):
        return yes(0.45 if _latest(messages).startswith("vague") else 0.35)

    def capability(messages):
        # unrelated to the label; crc32, not hash(), whose value changes from run to run (PYTHONHASHSEED)
        return yes(0.4 + (zlib.crc32(_latest(messages).encode()) % 7) / 100)

    def agrees(messages):
        n = int(_latest(messages).split()[-1])
        return yes(0.7 if n % 2 == 0 else 0.3)

    def letters(messages):
        text = messages[-1]["content"]
        pancakes = re.search(r"^([A-Z])\) pancakes", text, re.MULTILINE).group(1)
        none = re.search(r"^([A-Z])\) none of these", text, re.MULTILINE).group(1)
        target = pancakes if _latest(messages).startswith("clear") else none
        return Raw(target, [{target: math.log(0.6), "A" if target != "A" else "B": math.log(0.3)}])

    return ScriptedLLM({"*is_ambiguous": ambiguity, "*is_capable": capability, "*user_agrees": agrees,
                        "*knowno*": letters}, default=yes(0.5))


@pytest.fixture
def data_file(tmp_path):
    path = tmp_path / "calibration.yaml"
    path.write_text(yaml.safe_dump(DATA), encoding="utf-8")
    return path


def test_calibrate_fits_thresholds_flags_uninformative_nodes_and_fits_qhat(data_file):
    kitchen = load_domain("kitchen")
    result = calibrate("trees/bt_action.yaml", kitchen, scripted_model(), epsilon=0.2, data=data_file)
    nodes = result.calibration.nodes
    assert 0.35 < nodes["ambiguity"].threshold <= 0.45 and nodes["ambiguity"].informative
    assert nodes["ambiguity"].accuracy_at_half < nodes["ambiguity"].accuracy_calibrated == 1.0
    assert not nodes["capability"].informative
    assert nodes["capability"].auc_ci[0] <= 0.5 <= nodes["capability"].auc_ci[1]
    assert nodes["user_agrees"].informative and nodes["user_agrees"].n == len(
        [e for e in split(load_examples(kitchen, data_file)[0], 0.4, 0)[0] if e.id.startswith("agree")])
    fit = result.calibration.knowno["task_options"]
    assert fit.qhat == pytest.approx(1 / 3, abs=1e-3)  # every nonconformity is 1 - 0.6 / 0.9
    assert fit.coverage == 1.0 and fit.set_size == 1.0
    text = result.text()
    assert "UNINFORMATIVE" in text and "coverage" in text and "task_options" in text


def test_calibration_file_round_trips_and_is_found_for_its_model(data_file, tmp_path):
    kitchen = load_domain("kitchen")
    result = calibrate("trees/bt_action.yaml", kitchen, scripted_model(), data=data_file)
    path = result.calibration.save(tmp_path / "calibrated" / f"{model_slug('scripted')}.yaml")
    again = Calibration.load(path)
    assert again.nodes == result.calibration.nodes and again.knowno == result.calibration.knowno
    assert (again.model, again.domain, again.epsilon) == ("scripted", "kitchen", 0.15)
    assert calibration_path(kitchen.path, "replay:embedded/smollm2").name == "embedded--smollm2.yaml"


def test_model_without_logprobs_is_refused(data_file):
    with pytest.raises(LLMError, match="no log-probabilities"):
        calibrate("trees/bt_action.yaml", load_domain("kitchen"), ScriptedLLM({}, default="yes"), data=data_file)


def test_bad_calibration_data_is_reported_with_position(tmp_path):
    path = tmp_path / "calibration.yaml"
    path.write_text("examples:\n  - id: a\n    user: hi\n    task: no_such_task\n", encoding="utf-8")
    with pytest.raises(ConfigErrors) as info:
        load_examples(load_domain("kitchen"), path)
    assert "4:11: error: /examples/0/task: unknown task 'no_such_task'" in str(info.value)


# -- sessions use the calibration --------------------------------------------------------------------


def _calibration(**nodes) -> Calibration:
    from engine.config.load import load_tree
    from engine.runtime.calibration_data import prompt_fingerprint

    prompts = load_tree("trees/bt_action.yaml").prompts
    return Calibration("scripted", "kitchen", 0.15, "2026-12-12", "x", nodes={
        name: NodeFit(tau, 40, 0.8 if informative else 0.5, (0.7, 0.9) if informative else (0.4, 0.6), informative,
                      prompt_fingerprint(prompts, name)) for name, (tau, informative) in nodes.items()})


def test_calibrated_threshold_decides_and_the_trace_says_so():
    llm = ScriptedLLM({"*is_ambiguous": yes(0.42), "*follow_up*": "Which one?"})
    session = Session("bt_action", "kitchen", llm, calibration=_calibration(ambiguity=(0.4, True)))
    reply = session.send("I'm hungry")
    assert reply.category == "ambiguous"
    note = next(n for n in reply.notes if n["node"].endswith("is_ambiguous"))
    assert note["threshold"] == 0.4 and note["threshold_source"] == "calibrated" and note["decision"]


def test_uncalibrated_node_uses_one_half_and_says_so():
    session = Session("bt_action", "kitchen", ScriptedLLM({"*is_ambiguous": yes(0.42)}, default="no"))
    reply = session.send("I'm hungry")
    note = next(n for n in reply.notes if n["node"].endswith("is_ambiguous"))
    assert note["threshold"] == 0.5 and note["threshold_source"] == "uncalibrated" and not note["decision"]
    assert any("no calibration for model scripted" in w for w in session.warnings)


def test_uninformative_node_is_never_silently_trusted(tmp_path):
    tree = tmp_path / "t.yaml"
    tree.write_text(open("trees/bt_action.yaml").read().replace(
        "{type: llm_check, name: is ambiguous, prompt: ambiguity, yes_means: ambiguous}",
        "{type: llm_check, name: is ambiguous, prompt: ambiguity, yes_means: ambiguous, when_uninformative: fail}"
    ).replace("prompts: prompts/bt_action.yaml", "prompts: " + str(__import__("pathlib").Path(
        "trees/prompts/bt_action.yaml").resolve())))
    calibration = _calibration(ambiguity=(0.4, False))
    skipping = Session(tree, "kitchen", ScriptedLLM({}, default="no"), calibration=calibration)
    reply = skipping.send("I'm hungry")
    assert not any(c.node.endswith("is_ambiguous") for c in reply.calls), "no LLM call for a coin flip"
    assert any(n.get("skipped") == "uninformative for this model" for n in reply.notes)
    deciding = Session("bt_action", "kitchen", ScriptedLLM({"*is_ambiguous": yes(0.45), "*follow_up*": "Which?"},
                                                           default="no"), calibration=calibration)
    note = next(n for n in deciding.send("I'm hungry").notes if n["node"].endswith("is_ambiguous"))
    assert "coin flip" in note["threshold_source"]
    assert any("carries no signal on: ambiguity" in w for w in deciding.warnings)


def test_stale_prompt_and_stale_data_are_reported(tmp_path):
    from engine.config.load import load_tree

    prompts = load_tree("trees/bt_action.yaml").prompts
    calibration = _calibration(ambiguity=(0.4, True))
    calibration.nodes["ambiguity"].prompt_hash = "changed"
    attached = attach(load_domain("kitchen").path, "scripted", prompts, calibration)
    fit, status = attached.node("ambiguity")
    assert fit is None and "stale" in status
    assert any("prompt 'ambiguity' is stale" in w for w in attached.warnings)
    domain_dir = tmp_path / "d"
    domain_dir.mkdir()
    (domain_dir / "domain.yaml").write_text(open("domains/kitchen/domain.yaml").read())
    (domain_dir / "calibration.yaml").write_text("examples: []\n")
    attached = attach(domain_dir / "domain.yaml", "scripted", prompts, _calibration())
    assert any("calibration.yaml changed" in w for w in attached.warnings)


# -- the shipped calibration of the embedded model ------------------------------------------------------

EMBEDDED = "embedded/smollm2"
CASSETTE = "tests/cassettes/calibrate_kitchen_embedded.json"


@pytest.mark.parametrize("name", ["kitchen", "barista", "household"])
def test_shipped_embedded_calibration_is_reproduced_from_its_recording(name):
    from engine.llm.replay import ReplayLLM
    from engine.runtime.calibration_data import DATA_FILE, data_hash

    domain = load_domain(name)
    shipped = Calibration.load(calibration_path(domain.path, EMBEDDED))
    assert shipped.model == EMBEDDED and shipped.data_hash == data_hash(domain.path.parent / DATA_FILE)
    cassette = f"tests/cassettes/calibrate_{name}_embedded.json"
    result = calibrate("trees/bt_action.yaml", domain, ReplayLLM(cassette), epsilon=shipped.epsilon)
    assert result.calibration.nodes == shipped.nodes
    assert result.calibration.knowno == shipped.knowno


def test_the_default_chat_model_finds_its_calibration_for_both_trees():
    from engine.llm.replay import ReplayLLM

    for tree in ("bt_action", "bt_action_plus"):
        session = Session(tree, "kitchen", ReplayLLM(CASSETTE))
        assert session.calibration.calibration is not None
        assert not any("stale" in w or "no calibration" in w for w in session.warnings), session.warnings
        fit, status = session.calibration.node("ambiguity")
        assert status == "calibrated" and fit.n > 0


def test_the_tasks_an_ambiguous_request_fits_are_checked_against_the_domain(tmp_path):
    path = tmp_path / "calibration.yaml"
    path.write_text("examples:\n  - id: a\n    user: a sandwich\n    category: ambiguous\n"
                    "    fits: [bacon_and_egg_sandwich, no_such_task]\n"
                    "  - id: b\n    user: the toast\n    category: clear\n    fits: [bacon_and_egg_sandwich]\n",
                    encoding="utf-8")
    with pytest.raises(ConfigErrors) as info:
        load_examples(load_domain("kitchen"), path)
    text = str(info.value)
    assert "/examples/0/fits/1: unknown task 'no_such_task'" in text
    assert "/examples/1/fits: 'fits' lists the tasks an ambiguous request could mean" in text
    good = tmp_path / "good.yaml"
    good.write_text("examples:\n  - id: a\n    user: a sandwich\n    category: ambiguous\n"
                    "    fits: [bacon_and_egg_sandwich, peanut_butter_and_jelly_sandwich]\n", encoding="utf-8")
    example = load_examples(load_domain("kitchen"), good)[0][0]
    assert example.fits == ("bacon_and_egg_sandwich", "peanut_butter_and_jelly_sandwich")
