"""Property tests: every mutation of a known task that certainly makes it wrong is caught by check_plan.

Which mutations certainly break a plan is decided by construction (benchmarks/plan_mutations.py), not by the
checker; the rest are only required not to crash it.
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from benchmarks.plan_mutations import KINDS, mutate

from engine.domain import load_domain
from engine.domain.plan import Plan, check_plan

KITCHEN = load_domain("kitchen")
TASKS = sorted(KITCHEN.tasks)


class DrawChooser:
    def __init__(self, data):
        self.data = data

    def pick(self, options):
        return self.data.draw(st.sampled_from(list(options)))

    def integer(self, low, high):
        return self.data.draw(st.integers(low, high))


def _steps(task_id: str) -> list[str]:
    return [s.text for s in KITCHEN.tasks[task_id].steps]


def test_the_claims_rest_on_valid_tight_tasks():
    """Mutations' claims assume valid plans and tracked items (use-up kinds) with no stock."""
    assert KITCHEN.plan_use_up
    for task_id in TASKS:
        assert check_plan(Plan(_steps(task_id)), KITCHEN).valid, task_id


@pytest.mark.parametrize("kind", KINDS)
@settings(max_examples=60, deadline=None)
@given(task_id=st.sampled_from(TASKS), data=st.data())
def test_every_breaking_mutation_is_caught(kind, task_id, data):
    mutation = mutate(kind, KITCHEN, _steps(task_id), DrawChooser(data))
    if mutation is None:
        return
    report = check_plan(Plan(list(mutation.steps)), KITCHEN)  # never raises, whatever the mutation
    if mutation.breaks:
        assert not report.valid, f"{task_id}: {mutation.how} was not caught: {list(mutation.steps)}"
        assert all(str(p).strip() for p in report.problems)


@pytest.mark.parametrize("kind", ["unknown_action", "number_out_of_bounds", "wrong_item_kind", "unknown_item"])
@settings(max_examples=30, deadline=None)
@given(task_id=st.sampled_from(TASKS), data=st.data())
def test_a_bad_call_is_reported_at_its_step(kind, task_id, data):
    steps = _steps(task_id)
    mutation = mutate(kind, KITCHEN, steps, DrawChooser(data))
    if mutation is None:
        return
    changed = next(n for n, (a, b) in enumerate(zip(steps, mutation.steps), 1) if a != b)
    assert changed in {p.step for p in check_plan(Plan(list(mutation.steps)), KITCHEN).problems}


@pytest.mark.parametrize("task_id, dropped", [
    ("pancakes_with_maple_syrup_and_berries", "place_on_plate(berries, 1)"),   # pancakes without berries
    ("clean_living_room_floor", "inspect_cleanliness()"),
    ("clean_living_room_floor", "vacuum_floor()"),                             # mop only
])
def test_some_unclaimed_mutations_leave_a_valid_plan(task_id, dropped):
    steps = _steps(task_id)
    steps.remove(dropped)
    assert check_plan(Plan(steps), KITCHEN).valid
