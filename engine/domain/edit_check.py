"""Whether a plan does what an edit asks of its base task (the planner's judge, for tests and benchmarks
of plans written by the planner or a model)."""

from __future__ import annotations

from collections.abc import Sequence

from .calls import parse_call
from .edit import ALL, Edit
from .model import Domain
from .plan import Plan
from .planner import Planner, PlanStep, round_count


def edit_problems(plan: Plan, edit: Edit, domain: Domain) -> list[str]:
    """How a (valid) plan fails to do what ``edit`` asks of its base task: a removed item still used, an
    added one missing, a quantity not as asked. Empty when it does what was asked."""
    planner = Planner(domain, edit.base_task)
    base, mine = planner.base, [(n, tuple(a)) for n, a in map(parse_call, plan.steps)]
    problems = []

    def gone(item: str) -> None:
        for name in dict.fromkeys([item, planner.form(base, item) or item]):
            if planner.mentions(mine, name):
                problems.append(f"{name} is still in the plan")

    def amount(item: str, expected: int) -> None:
        form = planner.form(base, item) or planner.form(mine, item) or planner.placeable_form(item) or item
        if planner.amount(mine, form) != expected:
            problems.append(f"{planner.amount(mine, form)} {form} instead of {expected}")

    for item in edit.remove:
        gone(item)
    for old, new in edit.swap:
        if planner.delivers(mine, old, planner.form(base, old)):
            problems.append(f"{old} is still in the plan")
        if not planner.mentions(mine, new) and not planner.mentions(mine, planner.placeable_form(new) or new):
            problems.append(f"{new} is not in the plan")
    for item in edit.add:
        form = planner.form(base, item)
        amount(item, edit.set.get(item) or (planner.amount(base, form) if form else 0) + 1)
    for item, count in edit.set.items():
        if item not in edit.add:
            amount(item, count)
    for item, factor in edit.scale.items():
        targets = [item] if item != ALL else sorted({i for s in base for i, v in planner.net(s).items() if v > 0}
                                                    | {p[0] for s in base if (p := planner.placement(s))})
        for target in targets:
            form = planner.form(base, target) or target
            expected = planner.amount(base, form) or _made(planner, base, form)
            got = planner.amount(mine, form) or _made(planner, mine, form)
            if got != round_count(expected * factor):
                problems.append(f"{got} {form} instead of {round_count(expected * factor)}")
    return problems


def _made(planner: Planner, steps: Sequence[PlanStep], item: str) -> int:
    return sum(max(planner.net(s).get(item, 0), 0) for s in steps)
