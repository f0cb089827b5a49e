"""The semantic layer: reply intent, the text guard, heads as plain data, fitting, and sessions that decide
with heads (no LLM call) -- on the shipped domains and on one without heads of its own (the prior)."""

import shutil
from pathlib import Path

import numpy as np
import pytest

from engine.domain import load_domain
from engine.llm.base import LLMError
from engine.llm.scripted import ScriptedLLM
from engine.runtime import textguard
from engine.runtime.calibration_data import Calibration
from engine.runtime.session import Session, resolve_tree
from engine.semantic import read_intent
from engine.semantic.heads import Head
from engine.semantic.store import PRIOR_PATH, HeadSet, heads_path

pytest.importorskip("wordllama")


class NoModel(ScriptedLLM):
    """A back end that refuses every call: whatever is decided is decided without an LLM."""

    scorers = "auto"
    model = "no-model"

    def __init__(self):
        super().__init__({}, default=LLMError("provider", "no LLM in this test"))


def session(domain="kitchen", **kw):
    return Session("bt_action_plus", domain, NoModel(), calibration=None, **kw)


@pytest.mark.parametrize("text", ["yes please", "Sure, go ahead.", "yep", "Yes, perfect.", "Great, go ahead.",
                                  "ok do it", "sounds good"])
def test_plain_yes_reads_as_accept(text):
    assert read_intent(text).kind == "accept"


@pytest.mark.parametrize("text", ["no, make it plain", "Nope.", "No, actually, forget that.", "nah"])
def test_plain_no_reads_as_reject(text):
    assert read_intent(text).kind == "reject"


def test_yes_with_a_change_is_not_an_acceptance():
    assert read_intent("Yes, but take out the beans too.").kind == "change"
    assert read_intent("yes with oat milk", names_something=True).kind == "change"


def test_text_guard_refuses_loops_and_empties_but_passes_a_plain_question():
    loop = "The user's request is outside your capabilities. " * 15
    assert textguard.problem(loop).startswith(("repeats", "too long"))
    assert textguard.problem("   ") == "empty"
    assert textguard.problem("I can make pancakes or a quesadilla. Which would you like?") is None


def test_a_head_survives_plain_data_and_rejects_broken_numbers():
    head = Head("scalars", np.array([0.5, -1.0]), 0.25, np.array([0.0, 1.0]), np.array([1.0, 2.0]))
    again = Head.from_dict(head.as_dict())
    x = np.array([[1.0, 3.0], [0.0, 0.0]])
    assert np.allclose(head.p(x), again.p(x))
    broken = {**head.as_dict(), "scale": [1.0, 0.0]}
    with pytest.raises(ValueError):
        Head.from_dict(broken)


def test_fitting_is_deterministic_and_reproduces_the_shipped_heads():
    from engine.semantic.fit import fit_heads

    domain = load_domain("household")
    first = fit_heads(resolve_tree("bt_action"), [domain]).heads
    second = fit_heads(resolve_tree("bt_action"), [domain]).heads
    shipped = HeadSet.load(heads_path(domain.path))
    assert set(first.nodes) == set(shipped.nodes) and first.knowno.keys() == shipped.knowno.keys()
    for name, node in first.nodes.items():
        assert np.array_equal(node.head.coef, second.nodes[name].head.coef)
        assert node.threshold == pytest.approx(shipped.nodes[name].threshold, abs=1e-5)  # stored rounded
        assert np.allclose(node.head.coef, shipped.nodes[name].head.coef, atol=1e-4)


def test_the_shipped_heads_carry_signal_on_every_kitchen_check():
    heads = HeadSet.load(heads_path(load_domain("kitchen").path))
    assert heads.nodes and all(n.informative and n.auc > 0.8 for n in heads.nodes.values())
    knowno = heads.knowno["task_options"]
    assert knowno.coverage >= 0.85 and knowno.clear_set_size <= 2


def test_the_default_robot_accepts_its_own_proposal_without_any_llm_call():
    with session() as s:
        proposal = s.send("Hi Gregory, could I get pancakes with extra syrup please?")
        assert proposal.category == "modification" and not proposal.done and proposal.proposal
        reply = s.send("yes please")
    assert reply.done and reply.plan == proposal.proposal and reply.llm_calls == 0
    agrees = [n for n in reply.notes if n["node"].endswith("user_agrees")]
    assert agrees and agrees[0]["scorer"] == "intent"


def test_a_rejection_drops_the_proposal():
    with session() as s:
        s.send("Hi Gregory, could I get pancakes with extra syrup please?")
        reply = s.send("no, forget it")
    assert not reply.done and reply.plan is None and "won't" in reply.text


@pytest.mark.parametrize("text", ["Hmm, I'm not so sure about that...", "maybe", "I guess so?"])
def test_a_hesitant_answer_never_runs_the_proposal(text):
    with session() as s:
        s.send("Hi Gregory, could I get pancakes with extra syrup please?")
        reply = s.send(text)
    assert not reply.done and reply.plan is None
    agrees = [n for n in reply.notes if n["node"].endswith("user_agrees")]
    assert agrees and agrees[0]["scorer"] == "intent" and agrees[0]["p_yes"] == 0.0


def test_a_vague_request_offers_a_few_tasks_by_name():
    with session() as s:
        reply = s.send("I am hungry, can I have something to eat?")
    titles = [t.title for t in s.domain.tasks.values()]
    offered = [t for t in titles if t in reply.text]
    assert reply.category == "ambiguous" and 2 <= len(offered) <= 4
    assert any(n.get("scorer") == "head" for n in reply.notes)


def test_a_bare_yes_out_of_the_blue_executes_nothing():
    with session() as s:
        reply = s.send("Yes, please.")
    assert not reply.done and reply.plan is None


def test_a_domain_without_heads_runs_on_the_cross_domain_prior(tmp_path):
    folder = tmp_path / "barista"
    shutil.copytree(Path("domains/barista"), folder)
    (folder / "calibrated" / "heads.yaml").unlink()
    with session(folder / "domain.yaml") as s:
        assert any("cross-domain prior" in w for w in s.warnings)
        reply = s.send("Something warm, please?")
    assert any(n.get("scorer") == "prior" for n in reply.notes) and not reply.done


def test_a_model_a_domain_never_measured_writes_only_what_is_checked_where_it_was_weak_elsewhere(tmp_path):
    from engine.runtime.calibration_data import attach
    from engine.runtime.scoring import Scorers

    folder = tmp_path / "barista"
    shutil.copytree(Path("domains/barista"), folder, ignore=shutil.ignore_patterns("calibrated"))
    domain = load_domain(folder)
    attached = attach(domain.path, "embedded/smollm2", None)
    assert attached.calibration is None and {c.domain for c in attached.elsewhere} == {"kitchen", "barista",
                                                                                      "household"}
    scorers = Scorers(domain, attached, "auto")
    says, why = scorers.model_writes("explain_plan")
    assert not says and "not calibrated on this domain" in why  # SmolLM2's texts: the templates
    assert scorers.model_writes("generate_plan", checked=True)[0]  # its plans still go to the checker
    unknown = Scorers(domain, attach(domain.path, "some/other-model", None), "auto")
    assert unknown.model_writes("explain_plan")[0]  # measured nowhere: trusted, behind the guard


def test_a_broken_heads_file_is_reported_and_ignored(tmp_path):
    folder = tmp_path / "household"
    shutil.copytree(Path("domains/household"), folder)
    (folder / "calibrated" / "heads.yaml").write_text("features: [1, 2]\nnodes: 7\n", encoding="utf-8")
    with session(folder / "domain.yaml") as s:
        assert any("invalid heads file" in w for w in s.warnings)
        assert s.send("hello").text


def test_a_broken_calibration_file_is_a_warning_not_a_crash(tmp_path):
    bad = tmp_path / "cal.yaml"
    bad.write_text("model: x\ndomain: kitchen\nepsilon: 0.1\ndate: d\ndata_hash: h\nnodes:\n  ambiguity:\n"
                   "    threshold: null\n    n: 3\n    informative: true\n    prompt_hash: p\n", encoding="utf-8")
    with pytest.raises(ValueError, match="invalid calibration file"):
        Calibration.load(bad)
    s = Session("bt_action_plus", "kitchen", NoModel(), calibration=bad)
    assert any("invalid calibration file" in w for w in s.warnings)
    assert s.send("Can I get the bacon and egg sandwich?").done


def test_the_prior_is_fitted_on_several_domains():
    prior = HeadSet.load(PRIOR_PATH)
    assert len(prior.trained_on) >= 2 and not prior.uses_neighbours
    assert all(n.informative for n in prior.nodes.values())


def test_calibrate_heads_only_writes_a_heads_file(tmp_path, capsys):
    from engine.cli import main

    out = tmp_path / "heads.yaml"
    assert main(["calibrate", "--domain", "household", "--heads-only", "-o", str(out)]) == 0
    assert "user_agrees" in capsys.readouterr().out
    assert HeadSet.load(out).trained_on == ["household"]


def test_greetings_around_a_named_task_do_not_stop_it_but_an_unknown_word_does():
    with session() as s:
        assert s.send("Evening! The bacon and egg sandwich, thanks, I'm starving.").done
    with session() as s:
        reply = s.send("The bacon and egg sandwich with kumquat jam")
    assert not reply.done and reply.plan is None


def test_small_talk_is_free_of_every_shipped_domains_words_and_trains_the_heads():
    import re

    from engine.domain import load_domain
    from engine.semantic.small_talk import small_talk

    texts = small_talk()
    assert len(texts) >= 20 and len(set(texts)) == len(texts)
    said = {w for t in texts for w in re.findall(r"[a-z]+", t.lower())}
    for name in ("kitchen", "barista", "household"):
        domain = load_domain(name)
        names = {w for item in domain.items.values() for n in (item.name, *item.synonyms)
                 for w in re.findall(r"[a-z]+", n.lower()) if len(w) > 3}
        names |= {w for t in domain.tasks.values() for w in re.findall(r"[a-z]+", t.title.lower()) if len(w) > 3}
        assert not said & names, f"small talk names {name} words: {sorted(said & names)}"
    from engine.semantic.encoder import default_encoder
    from engine.semantic.fit import samples, with_small_talk
    from engine.evaluation.fit_llm import load_examples

    kitchen = load_domain("kitchen")
    examples = load_examples(kitchen)[0]
    assert len(with_small_talk(examples)) == len(examples) + len(texts)
    assert {s.example.category for s in samples([kitchen], default_encoder())[len(examples):]} == {"fallback"}
