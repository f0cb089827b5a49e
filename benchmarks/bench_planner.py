"""Edits of the kitchen's known tasks: the share of plans that pass check_plan and do what was asked.

Five typical requests per task (without X, extra X, add X, double, swap X for Y), each with the edit it
means. By default the planner writes each plan from the edit; with --llm the embedded model writes it
from the request instead, with the tree's generate_plan prompt (grammar-constrained to plan_schema), as
BT-ACTION's generate step does. A few requests cannot be done in this domain (marked "impossible"): the
planner is right to refuse them, and a plan written for them cannot do what was asked.

    .venv/bin/python benchmarks/bench_planner.py
    nice -n 10 .venv/bin/python benchmarks/bench_planner.py --llm      # ~10 minutes on 2 cores
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.common import table  # noqa: E402
from engine.domain import load_domain  # noqa: E402
from engine.domain.edit import ALL, Edit  # noqa: E402
from engine.domain.edit_check import edit_problems  # noqa: E402
from engine.domain.plan import check_plan, parse_plan  # noqa: E402
from engine.domain.planner import PlanError, apply_edit  # noqa: E402

KINDS = ("without", "extra", "add", "double", "swap")
IMPOSSIBLE = "impossible"

# task -> kind -> (request, edit fields, "impossible" when the domain cannot do it)
REQUESTS = {
    "bacon_and_egg_sandwich": {
        "without": ("Can I have the bacon and egg sandwich without bacon?", {"remove": ("bacon",)}),
        "extra": ("A bacon and egg sandwich with extra bacon, please.", {"scale": {"bacon": 2}}),
        "add": ("Make me a bacon and egg sandwich and add cheese.", {"add": ("cheese",)}),
        "double": ("A double portion of the bacon and egg sandwich, please.", {"scale": {ALL: 2}}),
        "swap": ("A bacon and egg sandwich with sausage instead of bacon.", {"swap": (("bacon", "sausages"),)}),
    },
    "avocado_toast_with_sausage_on_the_side": {
        "without": ("Avocado toast, but without the sausage.", {"remove": ("sausages",)}),
        "extra": ("Avocado toast with an extra sausage on the side.", {"scale": {"sausages": 2}}),
        "add": ("Avocado toast with sausage, and add a fried egg.", {"add": ("egg",)}),
        "double": ("Double the avocado toast with sausage, please.", {"scale": {ALL: 2}}),
        "swap": ("Avocado toast with bacon instead of the sausage.", {"swap": (("sausages", "bacon"),)}),
    },
    "peanut_butter_and_jelly_sandwich": {
        "without": ("A peanut butter and jelly sandwich without the jelly.", {"remove": ("jelly",)}),
        "extra": ("A PB&J with extra peanut butter.", {"scale": {"peanut_butter": 2}}, IMPOSSIBLE),
        "add": ("A PB&J with some berries on the side.", {"add": ("berries",)}),
        "double": ("Two peanut butter and jelly sandwiches, please.", {"scale": {ALL: 2}}),
        "swap": ("A peanut butter sandwich with avocado instead of jelly.", {"swap": (("jelly", "avocado"),)}),
    },
    "vegetable_stir_fry_with_rice": {
        "without": ("The vegetable stir fry, but no rice.", {"remove": ("rice",)}),
        "extra": ("Vegetable stir fry with extra vegetables.", {"scale": {"vegetables": 2}}),
        "add": ("Vegetable stir fry with rice, and add a fried egg.", {"add": ("egg",)}),
        "double": ("A double portion of the vegetable stir fry with rice.", {"scale": {ALL: 2}}),
        "swap": ("Stir-fried vegetables with toast instead of rice.", {"swap": (("cooked_rice", "toasted_bread"),)}),
    },
    "pancakes_with_maple_syrup_and_berries": {
        "without": ("Pancakes with maple syrup but without berries.", {"remove": ("berries",)}),
        "extra": ("Pancakes with extra maple syrup.", {"scale": {"maple_syrup": 2}}),
        "add": ("Pancakes with syrup and berries, and add bacon.", {"add": ("bacon",)}),
        "double": ("A double portion of pancakes with maple syrup and berries.", {"scale": {ALL: 2}}),
        "swap": ("Pancakes with maple syrup and a fried egg instead of berries.", {"swap": (("berries", "egg"),)}),
    },
    "full_english_breakfast": {
        "without": ("A full English breakfast without beans.", {"remove": ("beans",)}),
        "extra": ("A full English with extra bacon.", {"scale": {"bacon": 2}}),
        "add": ("A full English breakfast, and add some cheese.", {"add": ("cheese",)}),
        "double": ("A double full English breakfast, please.", {"scale": {ALL: 2}}),
        "swap": ("A full English with fried vegetables instead of tomatoes.",
                 {"swap": (("tomatoes", "vegetables"),)}),
    },
    "tortilla_with_tomatoes_beans_and_egg_huevos_rancheros": {
        "without": ("Huevos rancheros without the beans.", {"remove": ("beans",)}),
        "extra": ("Huevos rancheros with an extra egg.", {"scale": {"egg": 2}}),
        "add": ("Huevos rancheros, and add cheese.", {"add": ("cheese",)}),
        "double": ("Two portions of huevos rancheros, please.", {"scale": {ALL: 2}}),
        "swap": ("Huevos rancheros with sausage instead of egg.", {"swap": (("egg", "sausages"),)}),
    },
    "bean_and_cheese_quesadilla": {
        "without": ("A bean and cheese quesadilla without the cheese.", {"remove": ("cheese",)}, IMPOSSIBLE),
        "extra": ("A bean and cheese quesadilla, and an extra quesadilla.", {"scale": {"cooked_quesadilla": 2}}),
        "add": ("A quesadilla with grilled tomatoes on the side.", {"add": ("tomatoes",)}),
        "double": ("A double portion of the bean and cheese quesadilla.", {"scale": {ALL: 2}}),
        "swap": ("A quesadilla with vegetables instead of beans.", {"swap": (("beans", "vegetables"),)}, IMPOSSIBLE),
    },
    "grilled_tomato_and_mushroom_bruschetta": {
        "without": ("The bruschetta without mushrooms.", {"remove": ("mushrooms",)}),
        "extra": ("Bruschetta with extra tomatoes.", {"scale": {"tomatoes": 2}}),
        "add": ("The tomato and mushroom bruschetta, and add cheese.", {"add": ("cheese",)}),
        "double": ("A double portion of the bruschetta.", {"scale": {ALL: 2}}),
        "swap": ("Bruschetta with bacon instead of mushrooms.", {"swap": (("mushrooms", "bacon"),)}),
    },
    "clean_living_room_floor": {
        "without": ("Clean the floor without the cleaning supplies.", {"remove": ("cleaning_supplies",)},
                    IMPOSSIBLE),
        "extra": ("Clean the floor with extra cleaning supplies.", {"scale": {"cleaning_supplies": 2}}, IMPOSSIBLE),
        "add": ("Clean the living room floor, and then put out some berries.", {"add": ("berries",)}),
        "double": ("Clean the living room floor twice.", {"scale": {ALL: 2}}, IMPOSSIBLE),
        "swap": ("Clean the floor with berries instead of the cleaning supplies.",
                 {"swap": (("cleaning_supplies", "berries"),)}, IMPOSSIBLE),
    },
}


def cases(tasks=None):
    """(task, kind, request, edit, possible) for every request (of ``tasks``, default all)."""
    for task, by_kind in REQUESTS.items():
        if tasks and task not in tasks:
            continue
        for kind in KINDS:
            request, fields, *flag = by_kind[kind]
            yield task, kind, request, Edit(task, **fields), not flag


def judge(plan, edit, domain) -> str:
    """ok, or what is wrong: the plan's first problem, or how it misses the edit."""
    report = check_plan(plan, domain)
    if not report.valid:
        return f"invalid: {report.messages()[0]}"
    missed = edit_problems(plan, edit, domain)
    return f"misses the edit: {missed[0]}" if missed else "ok"


def by_planner(task, request, edit, domain):
    try:
        return apply_edit(edit, domain)
    except PlanError as exc:
        return exc


class LLMWriter:
    """Plans written by the embedded model from the request, as the tree's generate_plan node asks."""

    def __init__(self, domain):
        from engine.llm.provider import DEFAULT_MODEL, LiteLLM
        from engine.runtime.session import Session

        self.backend = LiteLLM(DEFAULT_MODEL, timeout=300)
        self.domain, self.session_class = domain, Session

    def __call__(self, task, request, edit, domain):
        from engine.domain.plan import plan_schema
        from engine.llm.base import LLMError

        session = self.session_class("bt_action", domain, self.backend)
        node = next(b for b in session.built.behaviours.values()
                    if getattr(b, "params", {}).get("prompt") == "generate_plan")
        session.add_message("user", request)
        session.gateway.start_turn()
        messages = session.runtime.messages(node, "generate_plan", {"errors": []})
        try:
            return parse_plan(session.gateway.json(node.path, messages, plan_schema(domain)))
        except (LLMError, ValueError) as exc:
            return exc


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--llm", action="store_true", help="let the embedded model write the plans")
    parser.add_argument("-v", "--verbose", action="store_true", help="print every request and outcome")
    parser.add_argument("--tasks", nargs="+", choices=list(REQUESTS), help="only these tasks' requests")
    args = parser.parse_args()
    domain = load_domain("kitchen")
    writer = LLMWriter(domain) if args.llm else by_planner
    rows = {kind: [0, 0, 0, 0] for kind in KINDS}  # possible: right, of; impossible: right, of
    started = time.perf_counter()
    for task, kind, request, edit, possible in cases(args.tasks):
        result = writer(task, request, edit, domain)
        if isinstance(result, Exception):
            verdict = f"no plan: {result}"
            right = not possible and isinstance(result, PlanError)
        else:
            verdict = judge(result, edit, domain)
            right = possible and verdict == "ok"
        row = rows[kind]
        row[0 if possible else 2] += right
        row[1 if possible else 3] += 1
        if args.verbose:
            print(f"{'+' if right else '-'} [{kind}] {request} -> {verdict}"
                  + (f"\n      {list(result.steps)}" if not isinstance(result, Exception) else ""), flush=True)
    who = "embedded LLM (generate_plan)" if args.llm else "planner"
    totals = [0, 0, 0, 0]
    shown = []
    for kind, row in rows.items():
        totals = [t + r for t, r in zip(totals, row)]
        shown.append((kind, _share(row[0], row[1]), _share(row[2], row[3])))
    shown.append(("all", _share(totals[0], totals[1]), _share(totals[2], totals[3])))
    table(shown, ["kind", "possible", "impossible refused"],
          title=f"{who}: share of requests done right, per kind ({time.perf_counter() - started:.0f} s); "
                f"overall {_share(totals[0] + totals[2], totals[1] + totals[3])}")


def _share(part: int, whole: int) -> str:
    return f"{part}/{whole} {100 * part / whole:.0f}%" if whole else "-"


if __name__ == "__main__":
    main()
