"""Catch rate of the plan checker per mutation kind, on random mutations of the kitchen's known tasks.

A mutation is *breaking* when it certainly makes the plan wrong, decided by construction
(benchmarks/plan_mutations.py). For each kind: how many breaking mutations check_plan catches, how many the
reference's kind of check would (names, argument counts and number syntax only: no bounds, no stock, no
ending), and what the checker says of the unclaimed ones (which may well be valid).

    .venv/bin/python benchmarks/bench_checker.py [--per-task 40] [--seed 1]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.common import table  # noqa: E402
from benchmarks.plan_mutations import KINDS, RandomChooser, mutate  # noqa: E402

from engine.domain import Domain, load_domain, parse_call  # noqa: E402
from engine.domain.plan import Plan, check_plan  # noqa: E402


def names_and_counts_only(steps: list[str], domain: Domain) -> bool:
    """True when a plan passes a check of names, argument counts and number syntax (the reference's)."""
    for text in steps:
        try:
            name, args = parse_call(text)
        except ValueError:
            return False
        action = domain.actions.get(name)
        if action is None or len(args) != len(action.params):
            return False
        for param, arg in zip(action.params, args):
            if param.type == "number" and not (isinstance(arg, int) and arg >= 0):
                return False
            if param.type == "item" and arg not in domain.items:
                return False
    return True


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-task", type=int, default=40, help="mutations per kind and task")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    domain = load_domain("kitchen")
    choose = RandomChooser(args.seed)
    rows = []
    totals = [0, 0, 0]
    for kind in KINDS:
        breaking = caught = shallow = unclaimed = rejected = 0
        for task in domain.tasks.values():
            for _ in range(args.per_task):
                mutation = mutate(kind, domain, [s.text for s in task.steps], choose)
                if mutation is None:
                    continue
                valid = check_plan(Plan(list(mutation.steps)), domain).valid
                if mutation.breaks:
                    breaking += 1
                    caught += not valid
                    shallow += not names_and_counts_only(list(mutation.steps), domain)
                else:
                    unclaimed += 1
                    rejected += not valid
        totals = [totals[0] + breaking, totals[1] + caught, totals[2] + shallow]
        rows.append((kind, breaking, caught, _rate(caught, breaking), _rate(shallow, breaking), unclaimed, rejected))
    rows.append(("all", totals[0], totals[1], _rate(totals[1], totals[0]), _rate(totals[2], totals[0]), None, None))
    table(rows, ["mutation", "breaking", "caught", "rate", "shallow", "unclaimed", "rejected"])


def _rate(part: int, whole: int) -> str:
    return f"{100 * part / whole:.1f}%" if whole else "-"


if __name__ == "__main__":
    main()
