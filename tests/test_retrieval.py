"""Catalogues of any size: the retrieved shortlist, bounded option labels, bounded prompts and listings, the
context check before a call, and heads fitted on calibration data that lacks a kind of example."""

import shutil
from pathlib import Path

import pytest
import yaml

from engine.domain import load_domain
from engine.domain.catalogue import catalogue_text, template_view
from engine.llm.base import LLMError
from engine.llm.provider import LiteLLM
from engine.llm.scripted import ScriptedLLM
from engine.runtime.retrieval import LISTED, MAX_K, MIN_K, fit_k, option_labels, rank, retrieve
from engine.runtime.session import Session

pytest.importorskip("wordllama")


def big_domain(tmp_path: Path, copies: int = 4) -> Path:
    """The kitchen with each task copied ``copies`` times under other titles (a catalogue of 10 x copies)."""
    folder = tmp_path / "bigkitchen"
    shutil.copytree(Path(load_domain("kitchen").path).parent, folder, ignore=shutil.ignore_patterns("calibrated"))
    data = yaml.safe_load((folder / "domain.yaml").read_text())
    data["domain"] = "bigkitchen"
    styles = ["", "home style", "quick", "deluxe", "classic", "weekend", "light", "hearty"]
    tasks = {}
    for task_id, task in data["tasks"].items():
        for n in range(copies):
            style = styles[n % len(styles)]
            copy = dict(task, title=f"{style} {task['title']}".strip(), aliases=[])
            tasks[f"{task_id}_{n}" if n else task_id] = copy
    data["tasks"] = tasks
    (folder / "domain.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    for name in ("cases.yaml", "calibration.yaml"):
        (folder / name).unlink()
    return folder


def test_option_labels_are_bounded_capital_letters():
    assert option_labels(3) == ["A", "B", "C"]
    assert option_labels(26)[-1] == "Z"
    with pytest.raises(ValueError, match="shortlist"):
        option_labels(27)


def test_a_small_catalogue_is_shown_whole_in_its_own_order():
    kitchen = load_domain("kitchen")
    retrieved = retrieve(kitchen, "pancakes please")
    assert retrieved.whole and list(retrieved.tasks) == list(kitchen.tasks)
    view = template_view(kitchen, kitchen.template_context(), retrieved.tasks)
    assert view["catalogue"] == kitchen.catalogue() and view["more"] == 0
    assert view["listing"] == ", ".join(t.title for t in kitchen.tasks.values())


def test_a_large_catalogue_is_cut_to_the_likeliest_tasks_with_the_named_task_first(tmp_path):
    domain = load_domain(bigkitchen := big_domain(tmp_path, 8))
    assert len(domain.tasks) == 80 and bigkitchen.is_dir()
    retrieved = retrieve(domain, "could I have the deluxe pancakes with maple syrup and berries?", k=16)
    assert len(retrieved.tasks) == 16 and not retrieved.whole and retrieved.total == 80
    assert retrieved.tasks[0] == "pancakes_with_maple_syrup_and_berries_3"  # "deluxe" is the 4th style
    assert all("pancake" in domain.tasks[t].title for t in retrieved.tasks[:8])
    assert "encoder" in retrieved.source


def test_k_is_bounded_between_the_listing_and_the_letters(tmp_path):
    domain = load_domain(big_domain(tmp_path, 8))
    assert len(retrieve(domain, "toast", k=1).tasks) == MIN_K
    assert len(retrieve(domain, "toast", k=500).tasks) == MAX_K


def test_prompts_and_listings_of_a_large_catalogue_are_bounded(tmp_path):
    domain = load_domain(big_domain(tmp_path, 8))
    base = domain.template_context()
    ranked, _ = rank(domain, "something sweet")
    view = template_view(domain, base, ranked[:16])
    assert len(view["tasks"]) == 16 and len(view["listed"]) == LISTED and view["more"] == 80 - LISTED
    assert view["listing"].count(",") == LISTED  # 12 titles and the clause saying how to find the rest
    assert "68 more" in view["listing"]
    whole = domain.catalogue()
    assert len(view["catalogue"]) < len(whole) / 2
    assert "closest to the request, of 80" in catalogue_text(domain, ranked[:16])


def test_a_turn_on_a_large_catalogue_shows_the_model_its_shortlist_only(tmp_path):
    domain = load_domain(big_domain(tmp_path, 8))
    seen = []

    def answer(messages):
        prompt = messages[-1]["content"]
        seen.append(prompt + messages[0]["content"])
        return "A" if "A)" in prompt else "no" if "unclear" in prompt else "yes"

    llm = ScriptedLLM({}, default=answer)
    with Session("bt_action", domain, llm, calibration=None, scorers="llm") as s:
        s.send("Could I get the quick avocado toast with sausage on the side?")
    options = [p for p in seen if "A)" in p]
    assert options, "KNOWNO asked the model"
    assert all("Z)" not in p and "[)" not in p for p in options)
    assert all(p.count("\n") < 120 for p in seen)


def test_recall_is_fitted_as_the_smallest_k_that_reaches_it():
    kitchen = load_domain("kitchen")
    requests = [("the bacon and egg sandwich", None, "bacon_and_egg_sandwich"),
                ("pancakes with syrup", None, "pancakes_with_maple_syrup_and_berries")]
    k, recall, n = fit_k(kitchen, requests)
    assert (k, recall, n) == (1, 1.0, 2)
    k, recall, _ = fit_k(kitchen, requests + [("something to eat", None, "avocado_toast_with_sausage_on_the_side")])
    assert k > 1 and recall >= 0.99


def test_a_prompt_too_long_for_the_context_is_refused_before_the_call(monkeypatch):
    monkeypatch.setenv("BT_ACTION_N_CTX", "50")
    llm = LiteLLM("openai/some-model", api_base="http://127.0.0.1:9")
    with pytest.raises(LLMError) as caught:
        llm.raw("tree/node", [{"role": "user", "content": "word " * 400}], max_tokens=5)
    assert caught.value.kind == "context" and "BT_ACTION_N_CTX" in str(caught.value)


def test_heads_fit_on_calibration_data_without_none_of_these(tmp_path, capsys):
    from engine.cli import main

    folder = tmp_path / "nonone"
    shutil.copytree(Path(load_domain("household").path).parent, folder, ignore=shutil.ignore_patterns("calibrated"))
    data = yaml.safe_load((folder / "calibration.yaml").read_text())
    data["domain"] = "household"
    data["examples"] = [e for e in data["examples"] if e.get("category") not in ("infeasible", "fallback") or e.get("task")]
    (folder / "calibration.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    out = tmp_path / "heads.yaml"
    assert main(["calibrate", "--domain", str(folder), "--heads-only", "-o", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "none of these" in printed and "warning:" in printed
    from engine.semantic.store import HeadSet

    heads = HeadSet.load(out)
    assert heads.knowno and heads.shortlist["k"] >= 1


def test_an_answer_is_read_against_the_options_just_offered(tmp_path):
    from engine.grounding import decide, ground

    domain = load_domain(big_domain(tmp_path, 8))
    offer = ("I found more than one thing that could fit. Which one do you mean? Option 1: deluxe pancakes with "
             "maple syrup and berries. Option 2: pancakes with maple syrup and berries. Option 3: quick bean and "
             "cheese quesadilla. Or would you like something else?")
    g = ground("the second one", domain, previous=offer)
    assert list(g.offered) == ["pancakes_with_maple_syrup_and_berries_3", "pancakes_with_maple_syrup_and_berries",
                               "bean_and_cheese_quesadilla_2"], "each option read back by its exact title"
    assert decide(g, domain).task == "pancakes_with_maple_syrup_and_berries"
    assert decide(ground("the deluxe one please", domain, previous=offer), domain, lenient=True).task == \
        "pancakes_with_maple_syrup_and_berries_3"
    assert decide(ground("the quesadilla", domain, previous=offer), domain).task == "bean_and_cheese_quesadilla_2"


def test_full_calibration_of_the_large_domain_fits_the_embedded_context():
    """Every prompt calibration sends for the 146-task hotel stays well inside a 4,096-token context."""
    import math

    from engine.evaluation.fit_llm import calibrate
    from engine.llm.base import Backend, Raw

    class Logprobs(Backend):
        model, has_logprobs = "test-logprobs", True

        def __init__(self):
            self.longest = 0

        def raw(self, node, messages, *, max_tokens, logprobs=False, schema=None):
            self.longest = max(self.longest, sum(len(m["content"]) for m in messages))
            if "A)" in messages[-1]["content"]:
                return Raw("A", [{"A": math.log(0.6), "B": math.log(0.3)}])
            return Raw("yes", [{"yes": math.log(0.7), "no": math.log(0.3)}])

    backend = Logprobs()
    result = calibrate("trees/bt_action.yaml", load_domain("hotel"), backend, epsilon=0.15)
    assert result.calibration.nodes and result.calibration.knowno
    assert backend.longest / 3 < 4096, "about three characters a token at the most: bounded well below the context"


def test_the_catalogue_command_prints_the_shortlist_of_a_request(capsys):
    from engine.cli import main

    assert main(["catalogue", "--domain", "hotel", "--request", "could I get a foam pillow"]) == 0
    out, err = capsys.readouterr()
    assert out.startswith("Known tasks:\n1. bring a pillow:") and "of 146" in err
    assert out.count("\n") < load_domain("hotel").catalogue().count("\n") / 3
    assert main(["catalogue", "--domain", "kitchen"]) == 0
    assert capsys.readouterr().out.strip() == load_domain("kitchen").catalogue()
