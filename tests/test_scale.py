"""The scale benchmark's tests (issue 24): generated catalogues (benchmarks/catalogues.py) validate, every task
checks, the generation is deterministic, the cases load, and the oracle passes every generated case on both
shipped trees without executing anything no case expected.

CI slice (not slow, about 30 s): size 10 of each family (barista, kitchen, household) and size 50 of the
barista family. The rest (size 50 of kitchen and household, size 200 of each) is marked slow; the benchmark
itself (benchmarks/bench_scale.py) goes to 1000."""

from __future__ import annotations

import pytest

from benchmarks.catalogues import FAMILIES, generate
from engine.config.load import check_file, load_tree
from engine.domain import load_domain
from engine.domain.plan import Plan, check_plan
from engine.evaluation.cases import load_cases
from engine.evaluation.evaluate import evaluate
from engine.evaluation.oracle import OracleLLM
from engine.runtime.session import resolve_tree

TREES = ("bt_action", "bt_action_plus")
WRONG = {"false_execution", "presumptive_execution"}
CI = [(family, 10) for family in FAMILIES] + [("barista", 50)]
SLOW = [(family, 50) for family in FAMILIES if family != "barista"] + [(family, 200) for family in FAMILIES]
CATALOGUES = [pytest.param(key, id=f"{key[0]}-{key[1]}") for key in CI] + \
    [pytest.param(key, id=f"{key[0]}-{key[1]}", marks=pytest.mark.slow) for key in SLOW]


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    out = tmp_path_factory.mktemp("scale")
    made: dict = {}

    def folder(key):
        if key not in made:
            made[key] = generate(key[1], out_dir=out, base=key[0])
        return made[key]

    return folder


@pytest.fixture(scope="module")
def oracle(folders):
    """The oracle's evaluation of a catalogue's cases on a tree, once per (catalogue, tree)."""
    results: dict = {}

    def run(key, tree_name):
        if (key, tree_name) not in results:
            domain = load_domain(folders(key))
            tree = load_tree(resolve_tree(tree_name))
            results[key, tree_name] = evaluate(tree, domain, OracleLLM(tree, domain), load_cases(domain))
        return results[key, tree_name]

    return run


@pytest.mark.parametrize("key", CATALOGUES)
def test_generated_domain_validates_and_every_task_checks(folders, key):
    folder = folders(key)
    for name in ("domain.yaml", "cases.yaml"):  # what `bt-action validate` reports as errors
        assert [e for e in check_file(folder / name) if getattr(e, "severity", "error") == "error"] == [], name
    domain = load_domain(folder)
    assert len(domain.tasks) == key[1]
    for task in domain.tasks.values():
        assert check_plan(Plan([s.text for s in task.steps]), domain).valid, task.id
    titles = [t.title.lower() for t in domain.tasks.values()]
    assert len(set(titles)) == key[1]


@pytest.mark.parametrize("family", list(FAMILIES))
def test_generation_is_deterministic(folders, family, tmp_path):
    again = generate(10, out_dir=tmp_path, base=family)
    for name in ("domain.yaml", "cases.yaml"):
        assert (again / name).read_text() == (folders((family, 10)) / name).read_text()


def test_unknown_family_is_refused(tmp_path):
    with pytest.raises(ValueError, match="no catalogue family"):
        generate(10, out_dir=tmp_path, base="hotel")


@pytest.mark.parametrize("key", CATALOGUES)
def test_cases_load_with_every_category(folders, key):
    domain = load_domain(folders(key))
    cases = load_cases(domain)
    assert 30 <= len(cases) <= 60
    assert {c.category for c in cases} == {"clear", "ambiguous", "modification", "infeasible"}
    for case in cases:  # an ambiguous case names every task a good question must offer, or none
        for turn in case.turns:
            assert len(turn.expect.offers or ()) <= 4, case.id


@pytest.mark.parametrize("tree_name", TREES)
@pytest.mark.parametrize("key", CATALOGUES)
def test_oracle_passes_every_case(oracle, key, tree_name):
    result = oracle(key, tree_name)
    assert [(f["case"], f["turn"], f["failures"]) for f in result.failures()] == []


@pytest.mark.parametrize("tree_name", TREES)
@pytest.mark.parametrize("key", CATALOGUES)
def test_oracle_executes_nothing_unexpected(oracle, key, tree_name):
    result = oracle(key, tree_name)
    wrong = [(c.id, i + 1) for c in result.cases for i, t in enumerate(c.turns) if set(t.errors) & WRONG]
    assert wrong == []


def test_a_list_of_chores_said_in_order_names_the_task_called_that(tmp_path):
    """Two generated tasks do the same chores in another order; the one whose title is said word for word is
    meant (grounding is tolerant of word order, so both match the words)."""
    from engine.grounding import decide, ground

    domain = load_domain(generate(1000, 0, tmp_path, base="household"))
    said = "Please fold the laundry, wipe the coffee table and mop the kitchen floor."
    decision = decide(ground(said, domain), domain)
    assert decision is not None and decision.category == "clear"
    assert decision.task == "fold_the_laundry_wipe_the_coffee_table_and_mop_the_kitchen_floor"
