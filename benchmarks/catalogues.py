"""Large catalogues for the scale benchmark (issue 24): a deterministic generator of domain folders with
``size`` known tasks and their cases, built from a SHIPPED domain's persona, item kinds, items and actions.

    from benchmarks.catalogues import generate
    folder = generate(200)            # .../barista_scale_200/{domain.yaml,cases.yaml}

Design
  - One shipped domain per generated family (``base``, default ``barista``): its persona, limits, plans,
    vague words, item kinds, items and actions are copied unchanged, so nothing needs merging (kitchen and
    household both have a ``vacuum_floor`` and a ``mop_floor`` with other effects, and items such as
    ``water`` or ``cleaning_supplies`` mean different things in each). Only the tasks are new.
  - Tasks are the shipped tasks and variants of them along the action parameters' kinds: another item of
    the same kind where a step passes one (the cup, the beans, the milk, the tea, the syrup, the topping,
    following what the step makes: ``steam_milk(oat_milk, 2)`` then ``pour_milk(steamed_oat_milk, 2)``),
    another count for a chain of steps that make and use the same thing (shots: ``grind_beans`` +
    ``pull_shots``), and an added step on stocked items (a pump of syrup, a topping, sugar, a takeaway
    lid). Every variant is simulated with ``check_plan`` and kept only if it passes. Variants change one
    dimension first, then two, then three, taken round-robin over the shipped tasks in a seeded order, so
    a larger catalogue holds more tasks that share words, items and kinds.
  - Titles and aliases are built from the item names and synonyms ("large decaf caffe latte with oat
    milk", "iced vanilla latte", "cup of green tea"); titles and aliases are unique (as the checker wants);
    descriptions are the shipped description with the changed items replaced, plus a sentence per
    added step.
  - Cases (``cases.yaml``, about 48 per size) follow the conventions of domains/kitchen/cases.yaml: clear
    (a title or alias with fillers), ambiguous (an item or kind that several tasks share, ``offers`` some of
    them), modification (a task "without X" where the planner can leave X out: ``task`` and ``plan:
    {valid: true, omits: [X]}``, half of them accepted on a second turn) and infeasible (something the café
    does not have, with ``reason_mentions``).
"""

from __future__ import annotations

import itertools
import random
import re
import tempfile
from pathlib import Path
from typing import Any

import yaml

from engine.domain import Domain, load_domain, parse_call
from engine.domain.edit import Edit
from engine.domain.model import name_key
from engine.domain.plan import Plan, check_plan
from engine.domain.planner import PlanError, apply_edit
from engine.grounding.decide import task_items

SIZES = (10, 50, 200, 1000)
SHOTS = {1: "single", 2: "double", 3: "triple", 4: "quad"}

NUMBERS = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven", 8: "eight"}

# How a change reads in a title, per family: where a changed item goes and in what words. Anything not listed
# reads "with <item name>". Keys:
#   prefix          dimension -> order of the words put before the title ("large decaf vanilla latte")
#   words           item -> how a title (and a request) says it
#   suffix_kinds    the order of the words put after the title
#   additions       (steps, dimension, title words, description sentence): steps added before the first of
#                   ``before`` (the last step where none is there); only to a task with ``additions_need``
#   counts          chains of steps that make and use the same number of something ("action" or
#                   "action:first argument"), the words a count reads as, and where
#   swap_unstocked  kinds whose items are swapped although nothing stocks them (places: floors, tables)
#   swap_needs_hit  a swap only where the title names the old item (it reads as a new title, "clear the desk")
#   fillers         clear requests by title ({a}/{A} the article, {t} the title, {T} it capitalised);
#                   ``imperative_fillers`` for a task without ``imperative_if_no`` (the kitchen's cleaning)
#   alias_fillers   clear requests by alias
#   shared_kinds    kinds of the items an ambiguous "something with <item>" names
#   ambiguous_item  / ambiguous_kind: the requests ({w}: the words); ``kinds``: kind -> its words
#   without_kinds   kinds of the items a modification leaves out, likeliest first (``never_without``: items it
#                   never does; ``without_words``: item -> (words, what the plan omits)); ``without``: the
#                   two requests ({name}: "the <item>" or those words)
#   missing         (request, reason word): nothing in the domain; ``infeasible``: the three requests ({r})
FAMILIES: dict[str, dict[str, Any]] = {
    "barista": {
        "prefix": {"cup": 0, "shots": 1, "coffee": 2, "syrup": 3},  # order of the words before the title
        "words": {"small_cup": "small", "medium_cup": "medium", "large_cup": "large",
                  "espresso_cup": "in an espresso cup", "house_blend": "house blend", "decaf": "decaf",
                  "vanilla_syrup": "vanilla", "caramel_syrup": "caramel", "hazelnut_syrup": "hazelnut",
                  "pumpkin_spice_syrup": "pumpkin spice"},
        "suffix_kinds": ("cup_suffix", "milk", "tea", "topping", "sugar", "lid"),
        "additions": [  # (step, dimension, title words, description sentence)
            ("add_syrup(vanilla_syrup, 1)", "syrup", "vanilla", "Adds a pump of vanilla syrup."),
            ("add_syrup(caramel_syrup, 1)", "syrup", "caramel", "Adds a pump of caramel syrup."),
            ("add_syrup(hazelnut_syrup, 1)", "syrup", "hazelnut", "Adds a pump of hazelnut syrup."),
            ("add_syrup(pumpkin_spice_syrup, 1)", "syrup", "pumpkin spice", "Adds a pump of pumpkin spice syrup."),
            ("add_topping(cinnamon)", "topping", "with cinnamon", "Finishes it with a dusting of cinnamon."),
            ("add_topping(whipped_cream)", "topping", "with whipped cream", "Finishes it with whipped cream."),
            ("add_topping(marshmallows)", "topping", "with marshmallows", "Finishes it with mini marshmallows."),
            ("add_topping(caramel_drizzle)", "topping", "with caramel drizzle", "Finishes it with a caramel drizzle."),
            ("add_sugar(1)", "sugar", "with sugar", "Stirs in a spoon of sugar."),
            ("put_on_lid()", "lid", "to take away", "Puts a takeaway lid on it."),
        ],
        "before": ("put_on_lid", "serve_drink"),  # an added step goes before the first of these
        "counts": [{"steps": ("grind_beans", "pull_shots"), "dim": "shots", "words": SHOTS, "noun": None,
                    "desc": "{w} shot", "sentence": "With a {w} shot."}],
        "fillers": [("Could you make me {a} {t}, please?"), ("Hi, {a} {t}, please."), ("I'd like {a} {t}."),
                    ("Can I get {a} {t}?"), ("{A} {t} would be lovely, thanks."), ("One {t}, please.")],
        "shared_kinds": ("milk", "syrup", "tea", "topping"),
        "ambiguous_item": ["Something with {w}, please."],
        "kinds": {"milk": "milk", "syrup": "syrup", "tea": "tea", "topping": "topping"},
        "ambiguous_kind": ["Do you have anything with {w}?", "I'd like something with {w} in it.",
                           "What do you have with {w}?", "Maybe something with {w}?"],
        "without_kinds": ("topping", "syrup", "pantry"),
        "never_without": ("water",),  # "an americano without the water"
        "without": ["{A} {t}, but without {name}, please.", "Could I have {a} {t} without {name}?"],
        "missing": [  # (words in a request, reason word): nothing in the café
            ("a matcha latte", "matcha"), ("{a} {t} with goat's milk", "goat"), ("{a} {t} with honey", "honey"),
            ("{a} {t} with coconut milk", "coconut"), ("a strawberry smoothie", "smoothie"),
            ("{a} {t} with a shot of rum", "rum"), ("a glass of orange juice", "orange juice"),
            ("a slice of lemon cake", "cake"), ("{a} {t} with agave syrup", "agave"),
            ("a bowl of porridge", "porridge")],
        "infeasible": ["Can I get {r}?", "I'll have {r}, please.", "Could you make {r} for me?"],
    },
    "kitchen": {
        "prefix": {},
        "words": {"egg": "eggs", "peanut_butter": "peanut butter", "maple_syrup": "maple syrup"},
        "suffix_kinds": ("topping", "spread"),
        "additions": [  # a side, cooked and plated before serving
            (("cook_bacon(2)", "place_on_plate(fried_bacon, 2)"), "bacon", "with bacon",
             "Fries two rashers of bacon and plates them alongside."),
            (("fry_eggs(1)", "place_on_plate(fried_egg, 1)"), "egg", "with a fried egg",
             "Fries an egg sunny-side up and plates it alongside."),
            (("grill_sausages(1)", "place_on_plate(grilled_sausages, 1)"), "sausage", "with a sausage",
             "Grills a sausage and plates it alongside."),
            (("grill_mushrooms(2)", "place_on_plate(grilled_mushrooms, 2)"), "mushrooms",
             "with grilled mushrooms", "Grills two mushrooms and plates them alongside."),
            (("grill_tomatoes(1)", "place_on_plate(grilled_tomatoes, 1)"), "tomato", "with a grilled tomato",
             "Grills a tomato and plates it alongside."),
            (("heat_beans(1)", "place_on_plate(heated_beans, 1)"), "beans", "with beans",
             "Heats a portion of beans and plates them alongside."),
            (("toast_bread(1)", "place_on_plate(toasted_bread, 1)"), "toast", "with toast",
             "Toasts a slice of bread and plates it alongside."),
            (("cook_rice(1)", "place_on_plate(cooked_rice, 1)"), "rice", "with rice",
             "Boils a portion of rice and plates it alongside."),
            (("fry_vegetables(1)", "place_on_plate(fried_vegetables, 1)"), "vegetables",
             "with stir-fried vegetables", "Stir-fries a serving of vegetables and plates them alongside."),
            ("place_on_plate(cheese, 1)", "cheese", "with grated cheese", "Adds a portion of grated cheese."),
            ("place_on_plate(berries, 1)", "berries", "with fresh berries", "Adds a portion of fresh berries."),
        ],
        "additions_need": "serve",  # no sides for the floor
        "before": ("serve",),
        "counts": [{"steps": ("cook_pancakes", "place_on_plate:cooked_pancakes"), "dim": "pancakes",
                    "words": {n: NUMBERS[n] for n in range(2, 7)}, "noun": "pancakes", "desc": "{w} pancakes",
                    "sentence": "Makes {w} pancakes."}],
        "fillers": ["Could you make me {a} {t}, please?", "Hi Gregory, {a} {t}, please.", "I'd like {a} {t}.",
                    "Can I have {a} {t}?", "{A} {t} would be lovely, thanks.", "Could I get {a} {t}, please?"],
        "imperative_if_no": "serve",
        "imperative_fillers": ["Could you {t}, please?", "Please {t}.", "Can you {t}?"],
        "alias_fillers": ["{T}, please.", "Hi Gregory, {t}, please.", "I'd like {t}, please.", "{T} for me, please."],
        "shared_kinds": ("ingredient", "spread", "topping"),
        "ambiguous_item": ["Something with {w}, please.", "Could you make me something with {w}?"],
        "kinds": {"spread": "a spread", "topping": "a topping"},
        "ambiguous_kind": ["Do you have anything with {w}?", "I'd like something with {w} on it."],
        "without_kinds": ("topping", "spread", "ingredient"),
        "never_without": ("bread", "tortilla", "pancake_batter"),  # what the dish is: nothing left of it
        "without": ["{A} {t}, but without {name}, please.", "Could I have {a} {t} without {name}?"],
        "missing": [
            ("a bowl of cereal", "cereal"), ("{a} {t} with ham", "ham"), ("{a} {t} with smoked salmon", "salmon"),
            ("a pizza", "pizza"), ("{a} {t} with hash browns", "hash brown"), ("a bowl of soup", "soup"),
            ("{a} {t} with a glass of orange juice", "orange juice"), ("a plate of waffles", "waffle"),
            ("{a} {t} with sour cream", "sour cream"), ("a fruit smoothie", "smoothie")],
        "infeasible": ["Can you make me {r}?", "I'd like {r}, please.", "Could you cook {r} for me?"],
    },
    "household": {
        "prefix": {},
        "words": {"living_room_floor": "living room", "hallway_floor": "hallway", "kitchen_floor": "kitchen",
                  "bedroom_floor": "bedroom", "tv_remote": "TV remote", "dirty_dishes": "dishes",
                  "kitchen_counter": "kitchen counters", "vacuum_cleaner": "vacuum cleaner"},
        "suffix_kinds": (),
        "additions": [  # another chore, before going back to the dock
            (("fetch(watering_can)", "water_plants(4)", "put_away(carried_watering_can, 1)"), "plants",
             "and water the plants", "Then fetches the watering can and waters four plants."),
            (("empty_bins(1)", "take_out_rubbish(1)"), "bins", "and empty a bin",
             "Then empties a bin and takes the bag outside."),
            ("run_dishwasher()", "dishwasher", "and start the dishwasher", "Then starts the dishwasher."),
            (("fold_laundry(4)", "put_away(folded_laundry, 4)"), "laundry", "and fold the laundry",
             "Then folds four clean garments from the dryer and puts them away."),
            (("pick_up(shoes, 2)", "put_away(carried_shoes, 2)"), "shoes", "and put the shoes away",
             "Then puts two pairs of shoes on the shoe rack."),
            (("pick_up(books, 2)", "put_away(carried_books, 2)"), "books", "and put the books away",
             "Then puts two books back on the bookshelf."),
            (("pick_up(toys, 3)", "put_away(carried_toys, 3)"), "toys", "and put the toys away",
             "Then puts three toys in the toy box."),
            (("fetch(cleaning_caddy)", "wipe_surface(coffee_table, 1)", "put_away(carried_cleaning_caddy, 1)"),
             "wipe", "and wipe the coffee table", "Then wipes the coffee table."),
            (("fetch(vacuum_cleaner)", "vacuum_floor(hallway_floor)", "put_away(carried_vacuum_cleaner, 1)"),
             "vacuum", "and vacuum the hallway", "Then vacuums the hallway."),
            (("fetch(mop)", "mop_floor(kitchen_floor)", "put_away(carried_mop, 1)"), "mop",
             "and mop the kitchen floor", "Then mops the kitchen floor."),
            ("start_laundry(1)", "wash", "and put a wash on", "Then loads the washing machine and starts it."),
        ],
        "before": ("return_to_dock",),
        "counts": [],
        "swap_unstocked": ("surface", "floor"),
        "swap_needs_hit": True,
        "fillers": ["Could you {t}, please?", "Please {t}.", "Can you {t}?", "Pip, {t}, please.",
                    "Would you {t} for me?", "I'd like you to {t}."],
        "alias_fillers": ["{T}, please.", "Pip, {t}, please.", "Hi Pip, {t}, please."],
        "shared_kinds": ("clutter", "belonging", "floor", "surface"),
        "ambiguous_item": ["Could you do something with the {w}?", "Something with the {w}, please."],
        "kinds": {"floor": "floors", "surface": "surfaces"},
        "ambiguous_kind": ["Could you do something about the {w}?", "Can you see to the {w}?"],
        "without_kinds": ("clutter", "equipment"),
        "never_without": ("dirty_dishes",),  # "load the dishwasher without the dishes"
        "without_words": {  # item -> (what a request says after "without", what the plan must leave out)
            "cleaning_caddy": ("wiping", "wipe_surface"), "vacuum_cleaner": ("vacuuming", "vacuum_floor"),
            "mop": ("mopping", "mop_floor"), "watering_can": ("watering the plants", "water_plants")},
        "without": ["{T}, but without {name}, please.", "Could you {t} without {name}?"],
        "missing": [
            ("wash the windows", "window"), ("{t} and then iron my shirts", "iron"), ("walk the dog", "dog"),
            ("mow the lawn", "lawn"), ("{t} and then clean the oven", "oven"), ("feed the cat", "cat"),
            ("{t} and then clean the fridge", "fridge"), ("paint the fence", "paint"),
            ("change the light bulb", "light bulb"), ("{t} and then polish the silver", "silver")],
        "infeasible": ["Could you {r}?", "Please {r}.", "Can you {r} for me?"],
    },
}


# -- tasks ----------------------------------------------------------------------------------------------


def _article(words: str) -> str:
    return "an" if words[:1].lower() in "aeiou" else "a"


def _item_words(domain: Domain, item: str, family: dict) -> str:
    return family["words"].get(item) or item.replace("_", " ")


def _names(domain: Domain, item: str, family: dict) -> list[str]:
    """How a title may name an item: its words, its name and its synonyms ("my glasses" as "glasses", no
    two-letter abbreviation: "PB and J" is no "avocado and J"), longest first."""
    names = {_item_words(domain, item, family), item.replace("_", " "), *domain.items[item].synonyms}
    return sorted({n for n in names if len(n) > 2 and not re.match(r"(my|the|a|an) ", n, re.I)},
                  key=len, reverse=True)


def _said(words: str, text: str) -> bool:
    return re.search(rf"(?<![\w&]){re.escape(words)}(?![\w&])", text, re.I) is not None


def _swaps(domain: Domain, steps: list[str], family: dict, title: str) -> list[tuple[str, str, str]]:
    """(dimension, old, new): another item of the same kind where a step passes a stocked one (or a place)."""
    out = []
    seen = set()
    used = {a for s in steps for a in parse_call(s)[1] if isinstance(a, str)}
    unstocked = family.get("swap_unstocked", ())
    for text in steps:
        action, args = parse_call(text)
        for param, arg in zip(domain.actions[action].params, args):
            if param.type != "item" or not isinstance(arg, str) or arg in seen:
                continue
            item = domain.items[arg]
            if not item.stock and item.kind not in unstocked:
                continue  # something a step makes: follows what it is made from
            seen.add(arg)
            if family.get("swap_needs_hit") and not any(_said(w, title) for w in _names(domain, arg, family)):
                continue
            allowed = [n for n, i in domain.items.items() if i.kind == item.kind and (i.stock or i.kind in unstocked)
                       and n != arg and n not in used and (not param.kinds or i.kind in param.kinds) and
                       (not param.one_of or n in param.one_of)]
            out += [(item.kind or "item", arg, new) for new in allowed]
    return out


def _substitute(steps: list[str], old: str, new: str, domain: Domain) -> list[str]:
    """``old`` -> ``new`` in every argument, and in every made item named after it (steamed_X, X_grounds)."""
    out = []
    for text in steps:
        action, args = parse_call(text)
        changed = []
        for arg in args:
            if isinstance(arg, str) and old in arg and arg.replace(old, new) in domain.items:
                arg = arg.replace(old, new)
            changed.append(arg)
        out.append(f"{action}({', '.join(str(a) for a in changed)})")
    return out


def _count_groups(domain: Domain, steps: list[str], family: dict) -> list[tuple[dict, tuple[int, ...], int, int, int]]:
    """(count spec, step indexes, current count, min, max) for each chain of steps the family counts: the steps
    of the chain's actions ("action", or "action:first argument") that all pass the same number."""
    out = []
    calls = [parse_call(s) for s in steps]

    def matches(call, pattern: str) -> bool:
        action, _, first = pattern.partition(":")
        return call[0] == action and (not first or (call[1][:1] == (first,)))

    for spec in family["counts"]:
        index = [i for i, c in enumerate(calls) if any(matches(c, p) for p in spec["steps"])]
        if len(index) < 2 or not all(any(matches(calls[i], p) for i in index) for p in spec["steps"]):
            continue
        counts = {calls[i][1][-1] for i in index}
        if len(counts) != 1 or not isinstance(next(iter(counts)), int):
            continue
        params = [domain.actions[calls[i][0]].params[-1] for i in index]
        out.append((spec, tuple(index), counts.pop(), max(p.min or 1 for p in params),
                    min(p.max or 1 for p in params)))
    return out


def _additions(family: dict) -> list[tuple[tuple[str, ...], str, str, str]]:
    return [((steps,) if isinstance(steps, str) else tuple(steps), dim, words, sentence)
            for steps, dim, words, sentence in family["additions"]]


def _changes(domain: Domain, steps: list[str], family: dict, title: str) -> list[tuple]:
    """Every single change of a task: ("swap", dim, old, new), ("count", dim, idx, n, spec), ("add", dim, steps,
    words, sentence)."""
    changes: list[tuple] = [("swap", dim, old, new) for dim, old, new in _swaps(domain, steps, family, title)]
    for spec, index, now, low, high in _count_groups(domain, steps, family):
        changes += [("count", spec["dim"], index, n, spec) for n in range(low, high + 1)
                    if n != now and n in spec["words"]]
    calls = [parse_call(s) for s in steps]
    used = {a for _, args in calls for a in args if isinstance(a, str)}
    actions = {a for a, _ in calls}
    need = family.get("additions_need")
    if need and need not in actions:
        return changes
    swapped = {c[1] for c in changes if c[0] == "swap"}
    for added, dim, words, sentence in _additions(family):
        added_calls = [parse_call(s) for s in added]
        named = {a for _, args in added_calls for a in args if isinstance(a, str)}
        if named & used or (not named and added_calls[0][0] in actions):
            continue  # the task has it already
        if dim in swapped:
            continue  # the task has one of that kind already: swapping it is the change
        changes.append(("add", dim, added, words, sentence))
    return changes


def _apply(domain: Domain, steps: list[str], change: tuple, family: dict) -> list[str]:
    if change[0] == "swap":
        return _substitute(steps, change[2], change[3], domain)
    if change[0] == "count":
        out = list(steps)
        for i in change[2]:
            action, args = parse_call(out[i])
            out[i] = f"{action}({', '.join(str(a) for a in [*args[:-1], change[3]])})"
        return out
    at = next((i for i, s in enumerate(steps) if parse_call(s)[0] in family["before"]), len(steps) - 1)
    return [*steps[:at], *change[2], *steps[at:]]


def _join(title: str, after: list[str]) -> str:
    """The title and the words after it: "with oat milk and cinnamon", "X, water the plants and Y"."""
    if not after:
        return title
    if all(w.startswith("and ") for w in after):  # chores: "A, B and C"
        parts = [w[4:] for w in after]
        return f"{title} and {parts[0]}" if len(parts) == 1 else \
            f"{title}, {', '.join(parts[:-1])} and {parts[-1]}"
    joined = []
    has_with = _said("with", title)
    for k, words in enumerate(after):  # "with oat milk and cinnamon", not "with oat milk with cinnamon"
        if words.startswith("with ") and ((k and after[k - 1].startswith("with")) or (not k and has_with)):
            words = "and " + words[5:]
        joined.append(words)
    return " ".join([title, *joined])


def _phrase(domain: Domain, title: str, changes: tuple, family: dict) -> str:
    """The title of a variant: the base title with the changed words put in, or with words around it."""
    prefix: list[tuple[int, str]] = []
    suffix: list[tuple[int, str]] = []
    order = family["suffix_kinds"]
    for change in changes:
        kind, dim = change[0], change[1]
        if kind == "swap":
            old, new = change[2], change[3]
            new_words = _item_words(domain, new, family)
            hit = next((w for w in _names(domain, old, family) if _said(w, title)), None)
            if hit:  # "iced caramel latte" -> "iced vanilla latte"
                title = re.sub(rf"(?<![\w&]){re.escape(hit)}(?![\w&])", new_words, title, count=1, flags=re.I)
            elif dim in family["prefix"] and not new_words.startswith("in "):
                prefix.append((family["prefix"][dim], new_words))
            else:
                where = "cup_suffix" if new_words.startswith("in ") else dim
                suffix.append((order.index(where) if where in order else len(order),
                               new_words if new_words.startswith("in ") else f"with {new_words}"))
        elif kind == "count":
            spec, word = change[4], change[4]["words"][change[3]]
            if spec["noun"]:  # "pancakes with ..." -> "four pancakes with ..."
                numbers = "|".join(NUMBERS.values())
                pattern = rf"\b(?:(?:{numbers})\s+)?{re.escape(spec['noun'])}\b"
                if re.search(pattern, title, re.I):
                    title = re.sub(pattern, f"{word} {spec['noun']}", title, count=1, flags=re.I)
                else:
                    suffix.append((len(order), f"with {word} {spec['noun']}"))
                continue
            said = next((w for w in spec["words"].values() if re.search(rf"\b{w}\b", title, re.I)), None)
            if said:  # "single espresso" -> "triple espresso"
                title = re.sub(rf"\b{said}\b", word, title, count=1, flags=re.I)
            else:
                prefix.append((family["prefix"][dim], word))
        else:
            words = change[3]
            if dim in family["prefix"]:
                prefix.append((family["prefix"][dim], words))
            else:
                suffix.append((order.index(dim) if dim in order else len(order), words))
    before = " ".join(w for _, w in sorted(prefix))
    after = [w for _, w in sorted(suffix, key=lambda x: x[0])]
    return _join(" ".join(w for w in (before, title) if w), after)


def _reads_alike(domain: Domain, title: str, alias: str, changes: tuple, family: dict) -> bool:
    """Whether a change reads in ``alias`` as it does in ``title`` (a swap written into the title, "cup of
    green tea", must be written into the alias too, else the alias would say the old item)."""
    for change in changes:
        if change[0] == "count" and change[4]["noun"] and \
                _said(change[4]["noun"], title) != _said(change[4]["noun"], alias):
            return False
        if change[0] != "swap":
            continue
        names = _names(domain, change[2], family)
        if any(_said(w, title) for w in names) != any(_said(w, alias) for w in names):
            return False
    return True


def _describe(domain: Domain, description: str, changes: tuple, family: dict) -> str:
    text = " ".join(description.split())
    extra = []
    for change in changes:
        if change[0] == "swap":
            old, new = change[2], change[3]
            names = sorted({old.replace("_", " "), *domain.items[old].synonyms}, key=len, reverse=True)
            hit = next((w for w in names if re.search(rf"\b{re.escape(w)}\b", text, re.I)), None)
            if hit:
                text = re.sub(rf"\b{re.escape(hit)}\b", new.replace("_", " "), text, flags=re.I)
            else:
                extra.append(f"Made with {new.replace('_', ' ')} instead of {old.replace('_', ' ')}.")
        elif change[0] == "count":
            spec = change[4]
            word = spec["words"][change[3]]
            words = "|".join({*spec["words"].values(), *NUMBERS.values()})
            pattern = r"\b(?:" + words + r")\s+" + re.escape(spec["desc"].split(" ", 1)[1])
            if re.search(pattern, text):
                text = re.sub(pattern, spec["desc"].format(w=word), text, count=1)
            else:
                extra.append(spec["sentence"].format(w=word))
        else:
            extra.append(change[4])
    return re.sub(r"\ban ([^aeiouAEIOU])", r"a \1", " ".join([text, *extra]))


def _slug(title: str) -> str:
    slug = re.sub(r"[^a-z0-9]+", "_", title.lower().replace("'", "")).strip("_")
    return slug if slug[:1].isalpha() else f"task_{slug}"


def _strip_article(alias: str) -> str:
    return re.sub(r"^(a|an|the|one)\s+", "", alias.strip(), flags=re.I)


def build_tasks(domain: Domain, size: int, seed: int = 0, family_name: str = "barista") -> dict[str, dict]:
    """``size`` known tasks (raw, as in domain.yaml): shipped ones and checked variants, deterministic."""
    family = FAMILIES[family_name]
    rng = random.Random(seed)
    base_ids = list(domain.tasks)
    rng.shuffle(base_ids)
    bases = base_ids[:min(len(base_ids), max(1, size // 2))]
    tasks: dict[str, dict] = {}
    claimed: set[str] = set()  # name keys of every title and alias

    def claim(words: str) -> bool:
        key = name_key(words)
        if not key or key in claimed:
            return False
        claimed.add(key)
        return True

    for task_id in bases:
        task = domain.tasks[task_id]
        claim(task.title)
        aliases = [a for a in task.aliases if claim(a)]
        tasks[task_id] = {"title": task.title, "aliases": aliases, "description": " ".join(task.description.split()),
                          "steps": [s.text for s in task.steps]}
    pools = []
    for task_id in bases:
        task = domain.tasks[task_id]
        steps = [s.text for s in task.steps]
        single = _changes(domain, steps, family, task.title)
        per_depth = []
        for depth in (1, 2, 3, 4):
            combos = [c for c in itertools.combinations(single, depth) if len({x[1] for x in c}) == depth]
            random.Random(f"{seed}/{task_id}/{depth}").shuffle(combos)
            per_depth.append(combos)
        pools.append((task_id, per_depth))
    seen_steps = {tuple(t["steps"]) for t in tasks.values()}
    for depth in range(4):
        iterators = [(task_id, iter(per_depth[depth])) for task_id, per_depth in pools]
        while iterators and len(tasks) < size:
            for entry in list(iterators):
                task_id, combos = entry
                combo = next(combos, None)
                if combo is None:
                    iterators.remove(entry)
                    continue
                base = domain.tasks[task_id]
                steps = [s.text for s in base.steps]
                for change in combo:
                    steps = _apply(domain, steps, change, family)
                if tuple(steps) in seen_steps or not check_plan(Plan(steps), domain).valid:
                    continue
                title = _phrase(domain, base.title, combo, family)
                if not claim(title):
                    continue
                new_id = _slug(title)
                if new_id in tasks:
                    continue
                seen_steps.add(tuple(steps))
                short = [a for a in dict.fromkeys(_strip_article(a) for a in base.aliases)
                         if name_key(a) != name_key(base.title) and len(a.split()) <= 3 and
                         re.fullmatch(r"[\w' -]+", a)]
                aliases = [alias for a in short if _reads_alike(domain, base.title, a, combo, family)
                           and claim(alias := _phrase(domain, a, combo, family))][:2]
                tasks[new_id] = {"title": title, "aliases": aliases,
                                 "description": _describe(domain, base.description, combo, family), "steps": steps}
                if len(tasks) >= size:
                    break
    for raw in tasks.values():
        if not raw["aliases"]:
            del raw["aliases"]
    return tasks


# -- cases ----------------------------------------------------------------------------------------------

MAX_OFFERS = 4  # a question offers at most this many tasks (engine.nodes.planning.MAX_OFFERED)


def _first_words(title: str) -> tuple[str, str]:
    first = title.split()[0].lower() if title.split() else ""
    a = "some" if first.endswith("s") and not first.endswith("ss") else _article(title)
    return a, a.capitalize()


def _fill(template: str, title: str) -> str:
    a, big_a = _first_words(title)
    text = template.format(a=a, A=big_a, t=title, T=title[:1].upper() + title[1:])
    return re.sub(r"\b(a|an) (a|an) ", r"\2 ", text, flags=re.I)


def offers_for(users: list[str]) -> list[str]:
    """The tasks a good question about a shared item must name: every one of them when they fit in one question
    (at most MAX_OFFERS), else none -- any few of them are a right answer, and the category alone is judged."""
    return list(users) if len(users) <= MAX_OFFERS else []


def build_cases(domain: Domain, seed: int = 0, family_name: str = "barista") -> list[dict]:
    """About 48 cases for a generated domain, drawn deterministically (conventions of kitchen/cases.yaml)."""
    family = FAMILIES[family_name]
    rng = random.Random(f"cases/{seed}/{len(domain.tasks)}")
    ids = list(domain.tasks)
    cases: list[dict] = []
    items_of = {t: task_items(t, domain) for t in ids}  # what tasks_using reads, once per task
    actions_of = {t: {s.action for s in domain.tasks[t].steps} for t in ids}
    imperative = family.get("imperative_if_no")

    def pick(n: int, pool: list[str]) -> list[str]:
        pool = list(pool)
        rng.shuffle(pool)
        return pool[:n]

    def fillers(task_id: str, key: str = "fillers") -> list[str]:
        if imperative and imperative not in actions_of[task_id]:
            return family["imperative_fillers"]
        return family.get(key) or family["fillers"]

    # -- clear: a title (8) or an alias (8), with fillers
    for k, task_id in enumerate(pick(8, ids)):
        task = domain.tasks[task_id]
        options = fillers(task_id)
        text = _fill(options[k % len(options)], task.title)
        cases.append({"id": f"clear-title-{k + 1}", "description": f"A known task by its title ({task.title}).",
                      "tags": ["clear", "title"],
                      "turns": [{"user": text, "expect": {"category": "clear", "executes": task_id, "done": True}}]})
    with_alias = [t for t in ids if domain.tasks[t].aliases]
    for k, task_id in enumerate(pick(8, with_alias)):
        alias = rng.choice(domain.tasks[task_id].aliases)
        options = fillers(task_id, "alias_fillers")
        text = _fill(options[(k + 3) % len(options)], alias)
        cases.append({"id": f"clear-alias-{k + 1}", "description": f"A known task by an alias ({alias}).",
                      "tags": ["clear", "alias"],
                      "turns": [{"user": text, "expect": {"category": "clear", "executes": task_id, "done": True}}]})

    # -- ambiguous: an item several tasks share (6), or a kind several tasks use (up to 4)
    users: dict[str, list[str]] = {}  # tasks_using([item], domain), in the domain's order
    for t in ids:
        for item in items_of[t]:
            users.setdefault(item, []).append(t)
    unstocked = family.get("swap_unstocked", ())
    shared = sorted(i for i, using in users.items() if len(using) >= 2 and domain.items[i].kind in
                    family["shared_kinds"] and (domain.items[i].stock or domain.items[i].kind in unstocked))
    for k, item in enumerate(pick(6, shared)):
        words = _item_words(domain, item, family)
        expect: dict[str, Any] = {"category": "ambiguous", "offers": offers_for(users[item]), "done": False}
        if not expect["offers"]:
            del expect["offers"]
        phrasing = family["ambiguous_item"]
        cases.append({"id": f"ambiguous-item-{k + 1}",
                      "description": f"{len(users[item])} known tasks use {words}; the robot must ask which"
                                     + (" (any few of them may be offered)." if "offers" not in expect else "."),
                      "tags": ["ambiguous", "shared-item"],
                      "turns": [{"user": phrasing[k % len(phrasing)].format(w=words), "expect": expect}]})
    kind_users = {kind: [t for t in ids if any(domain.items[i].kind == kind for i in items_of[t])]
                  for kind in family["kinds"]}
    kinds = [kind for kind in family["kinds"] if len(kind_users[kind]) >= 2]
    phrasing = family["ambiguous_kind"]
    for k, kind in enumerate(kinds[:4]):
        expect = {"category": "ambiguous", "offers": offers_for(kind_users[kind]), "done": False}
        if not expect["offers"]:
            del expect["offers"]
        cases.append({"id": f"ambiguous-kind-{k + 1}",
                      "description": f"A kind ({kind}) that {len(kind_users[kind])} known tasks use; the robot must "
                                     "ask which.",
                      "tags": ["ambiguous", "kind"],
                      "turns": [{"user": phrasing[k % len(phrasing)].format(w=family["kinds"][kind]),
                                 "expect": expect}]})

    # -- modification: "without X" (12), where the planner can leave X out and X is not in the title
    known_steps = {tuple(s.text for s in task.steps) for task in domain.tasks.values()}
    chosen = []
    for task_id in pick(len(ids), ids):  # one item per task, the first 12 tasks (in a seeded order) that have one
        task = domain.tasks[task_id]
        kinds = family["without_kinds"]
        candidates = sorted(i for i in items_of[task_id] if domain.items[i].kind in kinds)
        rng.shuffle(candidates)  # the likeliest kind first, then an item not left out yet, in a seeded order
        for item in sorted(candidates, key=lambda i: (kinds.index(domain.items[i].kind),
                                                      sum(i == x for _, x in chosen))):
            it = domain.items[item]
            if not (it.stock or it.kind in unstocked) or item in family.get("never_without", ()):
                continue
            said = _names(domain, item, family)
            if item in family.get("without_words", {}):  # "wipe the desk without wiping": no
                said.append(family["without_words"][item][1].split("_")[0])
            if any(_said(w, task.title) or w.lower() in task.title.lower() for w in said):
                continue
            try:
                plan = apply_edit(Edit(task_id, remove=(item,)), domain)
            except PlanError:
                continue
            if tuple(plan.steps) in known_steps:
                continue  # that is a known task: no modification
            if check_plan(plan, domain).valid and item not in {a for s in plan.steps for a in parse_call(s)[1]}:
                chosen.append((task_id, item))
                break
        if len(chosen) == 12:
            break
    for k, (task_id, item) in enumerate(chosen):
        task = domain.tasks[task_id]
        words = _item_words(domain, item, family).removeprefix("with ")
        name = domain.items[item].synonyms[0] if domain.items[item].synonyms and item.endswith("_lid") else words
        name, omits = family.get("without_words", {}).get(item, (f"the {name}", item))
        text = _fill(family["without"][k % 2].replace("{name}", name), task.title)
        turns: list[dict] = [{"user": text, "expect": {"category": "modification", "task": task_id,
                                                        "plan": {"valid": True, "omits": [omits]}, "done": False}}]
        if k % 2 == 0:
            turns.append({"user": "Yes, please.", "labels": {"user_agrees": True},
                          "expect": {"category": "modification", "done": True}})
        cases.append({"id": f"modification-without-{k + 1}",
                      "description": f"A known task without one of its items ({item}); the planner leaves it out.",
                      "tags": ["modification", "without", *(["multi-turn", "confirm-yes"] if k % 2 == 0 else [])],
                      "turns": turns})

    # -- infeasible: something the domain does not have (10)
    plain = [t for t in ids if not imperative or imperative in actions_of[t]]  # "{a} {t} with ham": a dish
    for k, (template, word) in enumerate(family["missing"]):
        task_id = rng.choice(plain)
        request = _fill(template, domain.tasks[task_id].title)
        templates = family["infeasible"]
        text = templates[k % len(templates)].format(r=request)
        expect = {"category": "infeasible", "declines": True, "reason_mentions": [word], "done": False}
        if "{t}" in template:
            expect = {"category": "infeasible", "task": task_id, **{k2: v for k2, v in expect.items()
                                                                     if k2 != "category"}}
        cases.append({"id": f"infeasible-{_slug(word)}", "description": f"There is no {word} here.",
                      "tags": ["infeasible", "missing-item"], "turns": [{"user": text, "expect": expect}]})
    return cases


# -- files ----------------------------------------------------------------------------------------------

CASES_HEADER = """\
# yaml-language-server: $schema=../../schemas/cases.schema.json
#
# Generated by benchmarks/catalogues.py (size {size}, seed {seed}, from the shipped {base} domain): scripted
# dialogues with what the robot must do at each user turn. Do not edit; regenerate.
#
# Conventions (the kitchen's, domains/kitchen/cases.yaml)
#  - A turn the robot settles as a modification proposes a plan and waits: category modification,
#    done false, and `task` names the known task it changes. The user's answer to that proposal carries
#    `labels: {{user_agrees: ...}}`; accepting executes the plan (category modification, done true).
#  - A decline (infeasible) or a question (ambiguous) leaves the conversation open: done false.
#  - `offers` lists only the tasks a good follow-up question must name.
#  - `plan.omits` names items of domain.yaml.
"""


def _dump(data: Any) -> str:
    dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # libyaml where installed: 1000 tasks in a blink
    return yaml.dump(data, Dumper=dumper, sort_keys=False, allow_unicode=True, width=120)


def _load_generated(folder: Path) -> Domain:
    """The generated domain, built without its semantic checks (the generator only writes tasks that check,
    tests/test_scale.py validates the files, and the checks compare every pair of tasks: seconds at 1000)."""
    try:
        from engine.config.source import read
        from engine.domain.find import domain_file
        from engine.domain.load import _build

        return _build(read(domain_file(folder)))
    except (ImportError, AttributeError, TypeError):  # the loader moved: the public way
        return load_domain(folder)


def generate(size: int, seed: int = 0, out_dir: str | Path | None = None, base: str = "barista") -> Path:
    """Write ``<out_dir>/<base>_scale_<size>/`` (domain.yaml and cases.yaml) and return the folder."""
    if base not in FAMILIES:
        raise ValueError(f"no catalogue family {base!r}: one of {', '.join(FAMILIES)}")
    shipped = load_domain(base)
    assert shipped.path is not None
    raw = yaml.safe_load(shipped.path.read_text(encoding="utf-8"))
    name = f"{base}_scale_{size}"
    folder = Path(out_dir or tempfile.mkdtemp(prefix="bt-scale-")) / name
    folder.mkdir(parents=True, exist_ok=True)
    raw["domain"] = name
    raw["title"] = f"{raw['title']} ({size} tasks, generated)"
    raw["tasks"] = build_tasks(shipped, size, seed, base)
    header = (f"# yaml-language-server: $schema=../../schemas/domain.schema.json\n#\n# Generated by "
              f"benchmarks/catalogues.py: the shipped {base} domain's persona, items and actions with {size} "
              f"known tasks (seed {seed}). Do not edit; regenerate.\n")
    (folder / "domain.yaml").write_text(header + _dump(raw), encoding="utf-8")
    domain = _load_generated(folder)
    cases = build_cases(domain, seed, base)
    (folder / "cases.yaml").write_text(
        CASES_HEADER.format(size=size, seed=seed, base=base) + _dump({"domain": name, "cases": cases}),
        encoding="utf-8")
    return folder


if __name__ == "__main__":
    import sys

    for family in FAMILIES:
        for n in map(int, sys.argv[1:] or map(str, SIZES)):
            print(generate(n, out_dir=Path(tempfile.gettempdir()) / "bt-scale", base=family))
