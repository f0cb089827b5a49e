"""Catalogue grounding accuracy: decided correctly / abstained / wrong, by expected category.

Four sets: the phrases of benchmarks/grounding_cases.py (each a test in tests/test_grounding.py; written with the
parser, so they show what it is built to
do); 62 kitchen requests written earlier by the narrow-question study (shared/research/narrow-questions.md,
appendix A, its few-shot pool and held-out six) against which the parser was never tuned; 40 fresh kitchen
phrases; and the first turn of every case in the shipped domains' cases.yaml (kitchen, barista, household),
judged as the evaluation judges it (category, and the task, offers and reason words the case names; a
fallback case is right to abstain). The study's and fresh phrases' labels are by category only; "wrong" there
is a decided category that differs from its label.

    .venv/bin/python benchmarks/bench_grounding.py
"""

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.common import table  # noqa: E402
from benchmarks.grounding_cases import CASES, JUICE, JUICE_CASES, KITCHEN, OFFERED, OPTIONS, check  # noqa: E402

from engine.domain import load_domain  # noqa: E402
from engine.evaluation.cases import load_cases  # noqa: E402
from engine.grounding import decide, ground  # noqa: E402

STUDY = {
    "clear": ["Can I get a peanut butter and jelly sandwich?", "I'd like the avocado toast with sausage on the side.",
              "Vegetable stir fry with rice, thanks.", "Pancakes with maple syrup and berries, please.",
              "I'll have the grilled tomato and mushroom bruschetta.",
              "Could you make me the bean and cheese quesadilla?", "The living room floor is dirty, please clean it.",
              "I'm in the mood for huevos rancheros.", "A bacon and egg sandwich would be great.",
              "Full English, please.", "Make me the pancakes from the menu.", "Could I have the bruschetta?",
              "bacon and egg sandwich please", "huevos rancheros please", "One full English breakfast, please.",
              "Could you clean the living room floor?"],
    "ambiguous": ["I'm starving, feed me.", "Make me a sandwich.", "What's good today?", "Surprise me.",
                  "I'd like something savoury for lunch.", "Cook me breakfast.", "Something with bread, please.",
                  "Can you make me something vegetarian?", "Anything with cheese?",
                  "Just make whatever you think is best.", "I need a quick snack.",
                  "One of the tortilla dishes, please.", "something light", "I want something with eggs.",
                  "What do you recommend?"],
    "modification": ["Bacon and egg sandwich, but hold the butter.", "Pancakes with double maple syrup, please.",
                     "Can I get the quesadilla without beans?", "Avocado toast, but swap the sausage for bacon.",
                     "Vegetable stir fry with rice, no mushrooms.", "Full English breakfast with two extra sausages.",
                     "Peanut butter and jelly sandwich with double peanut butter.",
                     "Huevos rancheros with extra cheese, please.", "Bruschetta without the mushrooms.",
                     "Can you add an egg to the vegetable stir fry?", "Pancakes with bacon instead of berries.",
                     "Bacon and egg sandwich with twice the bacon.", "the quesadilla with mushrooms added",
                     "Full English breakfast without the beans, please.",
                     "Peanut butter and jelly sandwich with extra jelly."],
    "infeasible": ["Could you make some sushi?", "Please do my laundry.", "I want a chicken curry.",
                   "Bake me a chocolate cake.", "Can you clean the bathroom?", "Fix my car, please.",
                   "A bowl of ramen, please.", "Mow the lawn.", "I'd like a steak, medium rare.",
                   "Water the plants in the garden.", "Pancakes with chocolate chips, please.",
                   "Can I get the quesadilla with chicken in it?", "make me a lasagna", "walk my dog",
                   "Make me a beef burger.", "Please fix the dishwasher."],
}
# Written after the parser, before their first run, and never tuned on (label: what a person would decide;
# "none" = not a request, where abstaining is right).
FRESH = {
    "clear": ["Hi there! Could I please get the full English breakfast?", "yeah the peanut butter jelly sandwich",
              "bruschetta", "I'll go for the huevos rancheros today", "the veggie stir fry would be perfect",
              "can you clean the living room floor for me please", "pancakes please!", "egg and bacon sarnie",
              "quesadilla, please, thank you", "avocado toast and sausage please", "fry-up please",
              "I'd really like a bean quesadilla"],
    "modification": ["bacon and egg sandwich without the bacon please", "can I have the full english with no tomatoes",
                     "pancakes with extra berries", "stir fry with rice but add an egg",
                     "the quesadilla with double cheese", "full english breakfast but swap the sausages for bacon",
                     "huevos rancheros with mushrooms", "bruschetta with cheese on top",
                     "a pb&j with extra peanut butter", "avocado toast with sausage on the side but no sausage"],
    "infeasible": ["could you make me a cheeseburger", "I want fish and chips", "pancakes with nutella please",
                   "a full english with black pudding", "can you wash the car", "make me 50 pancakes",
                   "bring me a cup of coffee", "iron my shirts please"],
    "ambiguous": ["a sandwich please", "I'd like breakfast", "something to eat", "what do you suggest?",
                  "pancakes or a bacon and egg sandwich, I can't decide",
                  "either the quesadilla or the huevos rancheros"],
    "none": ["thank you so much", "who made you?", "lol", "hmm let me think"],
}
ROWS = ["clear", "modification", "infeasible", "ambiguous", "none"]


def tally(results) -> dict[str, list[int]]:
    """expected category -> [cases, decided correctly, abstained, wrong] from (expected, decision, ok)."""
    counted = {row: [0, 0, 0, 0] for row in ROWS}
    for expected, decision, ok in results:
        row = counted[expected or "none"]
        row[0] += 1
        row[1 if ok else 2 if decision is None else 3] += 1
    return counted


def show(title: str, counted: dict[str, list[int]]) -> None:
    print()
    total = [0, 0, 0, 0]
    rows = []
    for row, counts in counted.items():
        if counts[0]:
            rows.append([row, *counts])
            total = [a + b for a, b in zip(total, counts)]
    rows.append(["**all**", *(f"**{n}**" for n in total)])
    table(rows, ["expected", "cases", "decided correctly", "abstained", "wrong"], title=title + "\n", markdown=True)
    print(f"\ncorrect {total[1] / total[0]:.1%}, abstained {total[2] / total[0]:.1%}, wrong {total[3] / total[0]:.1%}"
          " ('none' rows: abstaining is the correct answer)")


def main() -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        (Path(folder) / "domain.yaml").write_text(JUICE)
        juice = load_domain(folder)
    started = time.perf_counter()
    results = []
    for domain, cases, offered in ((KITCHEN, CASES, None), (KITCHEN, OPTIONS, OFFERED), (juice, JUICE_CASES, None)):
        for text, expected in cases:
            decision = decide(ground(text, domain, offered=offered), domain)
            results.append((expected and expected[0], decision, check(decision, expected)))
    per = (time.perf_counter() - started) / len(results)
    show(f"Test phrases ({len(results)}: kitchen, kitchen with offered options, inline juice domain)",
         tally(results))
    for title, labelled in ((f"Narrow-question study requests ({sum(map(len, STUDY.values()))}, kitchen)", STUDY),
                            (f"Fresh phrases ({sum(map(len, FRESH.values()))}, kitchen)", FRESH)):
        results = []
        for label, texts in labelled.items():
            for text in texts:
                decision = decide(ground(text, KITCHEN), KITCHEN)
                ok = decision.category == label if decision else label == "none"
                results.append((None if label == "none" else label, decision, ok))
                if decision and not ok:
                    print(f"  wrong: {text!r} (labelled {label}) -> {decision.category} "
                          f"{decision.task or list(decision.candidates) or decision.reason}")
        show(title + ", never tuned on", tally(results))
    results = []
    for name in ("kitchen", "barista", "household"):
        domain = load_domain(name)
        for case in load_cases(domain):
            turn = case.turns[0]
            decision = decide(ground(turn.user, domain), domain)
            ok = _as_case_expects(decision, turn.expect, domain)
            label = None if turn.expect.category in (None, "fallback") else turn.expect.category
            results.append((label, decision, ok))
            if decision and not ok:
                print(f"  wrong: {name} {case.id}: {turn.user!r} (expects {turn.expect.category}) -> "
                      f"{decision.category} {decision.task or list(decision.candidates) or decision.reason}")
    show(f"First turns of the shipped domains' cases ({len(results)}: kitchen, barista, household)", tally(results))
    print(f"\n{per * 1000:.2f} ms per message (ground + decide, warm caches)")


def _as_case_expects(decision, expect, domain) -> bool:
    """Whether a decision passes a case turn's expectations that grounding decides (None: abstaining is
    right only where the case expects a fallback)."""
    if decision is None:
        return expect.category in (None, "fallback")
    if decision.category != expect.category:
        return False
    if (expect.executes or expect.task) and decision.task != (expect.executes or expect.task):
        return False
    offered = " ".join(domain.tasks[t].title.lower() for t in decision.candidates)
    if expect.offers and not all(domain.tasks[t].title.lower() in offered for t in expect.offers):
        return False
    return all(w.lower() in decision.reason.lower() for w in expect.reason_mentions)


if __name__ == "__main__":
    load_domain("kitchen")
    main()
