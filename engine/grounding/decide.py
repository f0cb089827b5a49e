"""``decide``: the category grounding is sure of (with its task, edit, candidates or reason), or None."""

from __future__ import annotations

import weakref
from collections.abc import Sequence
from dataclasses import dataclass
from math import ceil
from typing import Any

from ..domain import Action, Arg, Domain, Task, resolve_item_ref
from ..domain.edit import ALL, Edit
from ..domain.params import placing
from ..domain.simulation import item_limit
from .actions import asked_steps, said_measures
from .lexicon import Lexicon, lexicon, unknown_word
from .parse import PARSED_BOTH, PLAIN_DOUBT, Grounding
from .values import read_values
from .words import (AUX_QUESTION, CHATTER, DETERMINERS, FILLER, GLUE, NUMBERS, PUNCT, REQUEST_VERBS, SOCIAL,
                    SOCIAL_COMPANY, SUBJECTS, VAGUE, WH, stem, tokenize)

COMBINING = ("and", "then", "plus", "also", ",")  # "X and then Y", "an X and a Y": both, one after the other


@dataclass(frozen=True)
class Decision:
    """What grounding decided: the category and what goes with it."""

    category: str
    task: str | None = None
    edit: Edit | None = None
    candidates: tuple[str, ...] = ()
    reason: str = ""

    def as_dict(self) -> dict[str, Any]:
        """The decision as plain data."""
        return {"category": self.category, "task": self.task, "edit": self.edit.as_dict() if self.edit else None,
                "candidates": list(self.candidates), "reason": self.reason}


def decide(grounding: Grounding, domain: Domain, lenient: bool = False) -> Decision | None:
    """The category grounding is sure of, or None (the LLM nodes decide).

    ``lenient``: the best reading even where the parse has doubts or words it cannot place -- never a
    decision on its own, but the edit to propose once another scorer has decided the request is a change.
    """
    g = grounding
    if 1 < len(g.offered) <= 4 and not (g.tasks or g.items or g.changes or g.quantities or g.unknown) and \
            g.option is None and _asks_for_a_pick(g):
        return Decision("ambiguous", candidates=tuple(g.offered))  # "which one would you have?"
    named = list(dict.fromkeys(m.task for m in g.tasks))
    if len(named) > 1 and g.joined in ("or", "either") and not (g.changes or g.quantities or g.unknown):
        return Decision("ambiguous", candidates=tuple(named))  # "X or Y? I can't decide": whatever else it says
    described = _described_by_items(g, domain)
    if len(described) == 1:
        return Decision("clear", described[0])  # "one with X, Y and Z": what one task has
    if described:
        return Decision("ambiguous", candidates=described)
    if g.doubts and not lenient and not _plain_as_it_is(g, domain):
        return None
    over = _over_limit(g, domain)
    if over:
        return Decision("infeasible", reason=over)
    if g.unknown:
        return Decision("infeasible", named[0] if len(named) == 1 else None, reason=declined(g.unknown[0]))
    if g.stray and not lenient:
        return None
    tasks = named
    if g.option is not None:
        index = g.option - 1 if g.option > 0 else len(g.offered) + g.option
        if not 0 <= index < len(g.offered) or (tasks and tasks != [g.offered[index]]):
            return None
        tasks = [g.offered[index]]
    elif g.offered and not tasks:
        tasks = [t for t in g.offered if t in set(g.partial) | set(g.heads) and not _asks_another_action(g, t, domain)]
        if len(tasks) > 1:
            return None if g.changes else Decision("ambiguous", candidates=tuple(tasks))
    if len(tasks) > 1:
        same = len({(m.start, m.end) for m in g.tasks}) == 1
        if (same or g.joined in ("or", "either")) and not g.changes:
            return Decision("ambiguous", candidates=tuple(tasks))
        if (g.joined in COMBINING or lenient and _on_the_side(g)) and not g.changes and not g.quantities \
                and len(tasks) <= 4:
            return Decision("modification", tasks[0], _with_values(Edit(tasks[0], then=tuple(tasks[1:])), g, domain))
        return None
    if lenient and not tasks:
        tasks, changes = _by_analogy(g, domain)
        if tasks:
            g = Grounding(**{**g.__dict__, "changes": changes})
    if tasks and lenient:
        g = Grounding(**{**g.__dict__, "changes": (*_so_many_of_its_item(g, tasks[0], domain),
                                                  *_unplaced(g, tasks[0], domain),
                                                  *_just_so_many(g, tasks[0], domain), *_plain(g, tasks[0], domain))})
    if tasks:
        edit = _edit(tasks[0], g.changes, domain, lenient)
        if edit is None:
            return None
        if lenient and not _accounts_for_items(edit, g, domain):
            return None  # a best reading that leaves a named item out is no reading
        if edit.is_empty:
            return Decision("clear", tasks[0])
        bound = _edit_over_bounds(edit, domain, {c["item"]: c["text"] for c in g.changes if "text" in c})
        if bound:
            return Decision("infeasible", tasks[0], edit, reason=bound)
        return Decision("modification", tasks[0], _with_values(edit, g, domain))
    if len(g.heads) > 1 and not g.changes and not g.quantities:
        return Decision("ambiguous", candidates=tuple(g.heads))
    return None


def _with_values(edit: Edit, g: Grounding, domain: Domain) -> Edit:
    """A composed or changed task that keeps the values the message gives its own item parameters ("a foam
    pillow and a blanket too"): each said value other than the one its steps use (the default, else the first)
    swapped in for it."""
    task = domain.tasks[edit.base_task]
    said = read_values(g, task, domain).values
    swaps = []
    for param in task.params:
        allowed = task.allowed.get(param.name, ())
        value = said.get(param.name)
        used = param.default if param.default is not None else (allowed[0] if allowed else None)
        if param.type == "item" and value is not None and used is not None and value != used and \
                str(used) not in edit.remove and str(used) not in dict(edit.swap):
            swaps.append((str(used), str(value)))
    return Edit(edit.base_task, edit.remove, edit.add, (*edit.swap, *swaps), edit.scale, edit.set, edit.then) \
        if swaps else edit


def declined(unknown: dict) -> str:
    """Why a thing the domain lacks is declined, as a sentence that always has its verb: "I don't know how to
    <verb> <phrase>" where the request said a verb (or ordered: "make"), else "I don't have <phrase>" (a thing
    asked for with no verb, "a kite please", or one an edit names: "I don't have goat milk")."""
    verb = unknown.get("verb")
    if unknown["slot"] == "edit" or not verb:
        what = unknown["text"] if unknown["slot"] == "edit" else unknown.get("phrase") or unknown["text"]
        return f"I don't have {what}"
    return f"I don't know how to {verb} {unknown.get('phrase') or unknown['text']}"


def _asks_another_action(g: Grounding, task_id: str, domain: Domain) -> bool:
    """Whether the message says a verb of the domain's actions that the task neither names nor does ("rinse
    the car" after an offer of "park my car": not a pick of it)."""
    task = domain.tasks[task_id]
    own = {stem(w) for w in tokenize(task.title)} | {stem(s.action.split("_")[0]) for s in task.steps}
    return bool({stem(t) for t in g.words} & {stem(v) for v in lexicon(domain).verbs} - own)


def _too_many(value: float, what: str, limit: int, stocked: bool = False) -> str:
    """ "500 kites is more than the 10 I can make at once" (what is asked, in the user's words)."""
    return f"{value:g} {what} is more than the {limit} I {'have' if stocked else 'can make at once'}"


def _over_limit(g: Grounding, domain: Domain) -> str | None:
    """What the message counts beyond the domain's limits or stock, in words (a measure, "100 bar", is no
    count: its action's own bounds hold it)."""
    beyond = _measure_beyond_bounds(g, domain)
    if beyond:
        return beyond
    for q in g.quantities:
        if q["of"] == "measure":
            continue
        what = q.get("text") or str(q["ref"]).replace("_", " ")
        if q["value"] > domain.limits.max_quantity:
            return _too_many(q["value"], what, domain.limits.max_quantity)
        if q["of"] == "item":
            bound, stocked = _item_bound(q["ref"], domain)
            if q["value"] > bound:
                return _too_many(q["value"], what, bound, stocked)
    return None


def _measure_beyond_bounds(g: Grounding, domain: Domain) -> str | None:
    """A measure the message gives an action it names beyond that parameter's bounds ("rinse it at 200 bar"
    of pressures up to 150 bar), in words."""
    if not said_measures(g):
        return None
    for name, args in asked_steps(g, domain):  # the steps asked for, with the measures said set in them
        for param, value in zip(domain.actions[name].params, args):
            if param.unit and param.min is not None and param.max is not None and \
                    isinstance(value, int | float) and not param.min <= value <= param.max:
                return (f"{value:g} {param.unit} is outside what I can {name.replace('_', ' ')} with "
                        f"({param.min:g} to {param.max:g} {param.unit})")
    return None


def _item_bound(item: str, domain: Domain) -> tuple[int, bool]:
    """The most of ``item`` one plan may hold, and whether that is its stock (``simulation.item_limit``, the
    definition the planner and the checker use too)."""
    return item_limit(item, domain.items, domain.actions, domain.limits.max_quantity)


@dataclass(frozen=True)
class _Facts:
    """What a task's steps pass, use and make, worked out once per task (``_facts``)."""

    args: tuple[str, ...]  # the items passed as arguments, in order (``_task_args``)
    amounts: dict[str, int]  # the largest single amount of each item used or made (``_task_amounts``)
    items: frozenset[str]  # both (``task_items``)
    used: frozenset[str]  # the items some step uses up (``_flows``)
    made: frozenset[str]  # the items some step makes


def _work_out(task: Task, domain: Domain) -> _Facts:
    args = tuple(dict.fromkeys([*(str(a) for step in task.steps for a in step.args if str(a) in domain.items),
                                *task.param_items]))
    amounts: dict[str, int] = {}
    used: set[str] = set()
    made: set[str] = set()
    for step in task.steps:
        consumes, produces = domain.actions[step.action].bind(step.args)
        for item, amount in (*consumes.items(), *produces.items()):
            amounts[item] = max(amounts.get(item, 0), amount)
        used |= {i for i, v in consumes.items() if v > 0}
        made |= {i for i, v in produces.items() if v > 0}
    return _Facts(args, amounts, frozenset(args) | frozenset(amounts), frozenset(used), frozenset(made))


_FACTS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # domain -> task id -> _Facts


def _facts(task: Task, domain: Domain) -> _Facts:
    """The (cached, per domain) facts of one of the domain's tasks; a task not the domain's own is worked out
    each time."""
    if domain.tasks.get(task.id) is not task:
        return _work_out(task, domain)
    known = _FACTS.get(domain)
    if known is None:
        known = _FACTS[domain] = {}
    found = known.get(task.id)
    if found is None:
        found = known[task.id] = _work_out(task, domain)
    return found


def _task_args(task: Task, domain: Domain) -> list[str]:
    """The items a task's steps pass as arguments, in order."""
    return list(_facts(task, domain).args)


def _task_amounts(task: Task, domain: Domain) -> dict[str, int]:
    """How much of each item the task's steps use or make (the largest single amount)."""
    return dict(_facts(task, domain).amounts)


def tasks_using(items: Sequence[str], domain: Domain, tasks: Sequence[str] | None = None,
                without: Sequence[str] = ()) -> list[str]:
    """Of ``tasks`` (default: all, in the domain's order), those whose steps use or make every one of
    ``items`` and none of ``without``."""
    found = []
    wanted, unwanted = set(items), set(without)
    for task_id in domain.tasks if tasks is None else tasks:
        used = _facts(domain.tasks[task_id], domain).items
        if wanted <= used and not used & unwanted:
            found.append(task_id)
    return found


def task_items(task_id: str, domain: Domain) -> set[str]:
    """The items a task's steps take as arguments, use or make."""
    return set(_facts(domain.tasks[task_id], domain).items)


REFERRING = {"one", "ones", "thing", "things", "thingy", "stuff", "something", "anything"}


def _described_by_items(g: Grounding, domain: Domain) -> tuple[str, ...]:
    """The tasks a request naming no task describes by what they have: the tasks using every item after
    "<one/thing> with" ("the one with the lid", "something with ice in it"), or every item a request that
    asks for nothing but items names ("I feel like X today", "a dish with X, Y and Z"). Two to four tasks
    are ambiguous; one task is the reading only where three or more of its items, and half of what it is
    made from, are listed."""
    toks = list(g.words)
    if g.tasks or g.unknown or g.quantities or any(c.get("op") != "add" or c.get("explicit") for c in g.changes):
        return ()
    described = any(w == "with" and k and toks[k - 1] in REFERRING for k, w in enumerate(toks))
    lex = lexicon(domain)
    verbs = lex.verbs - REQUEST_VERBS - lex.item_words  # a verb that names a thing too is no verb here
    first = g.places[0][0] if g.places else 0
    only_items = not g.offered and not g.doubts and \
        not any(stem(t) in verbs and not (k and toks[k - 1] in DETERMINERS) for k, t in enumerate(toks)) and \
        not (first and toks[first - 1] in DETERMINERS | set(NUMBERS))  # "some X": X itself
    if not (described or only_items):
        return ()
    items = list(dict.fromkeys([c["item"] for c in g.changes] + list(g.items))) if only_items else \
        [c["item"] for c in g.changes] or list(g.items)
    found = tasks_using(items, domain) if items else []
    said = {stem(t) for t in toks} - GLUE
    titled = [t for t in found if t in g.partial and
              len(said & {stem(w) for w in tokenize(domain.tasks[t].title)}) > 1]
    if not described and (g.heads or len(titled) == 1):
        return ()  # "a <head word of tasks>", "<X and Y of one title> to set up": a task named in part
    listed = len(found) == 1 and only_items and len(items) >= max(3, ceil(len(_inputs(found[0], domain)) / 2))
    return tuple(found) if 2 <= len(found) <= 4 or listed else ()


def _inputs(task_id: str, domain: Domain) -> set[str]:
    """The items a task uses that none of its steps makes (what it is made from)."""
    used, made = _flows(domain.tasks[task_id], domain)
    return used - made


def _flows(task: Task, domain: Domain) -> tuple[set[str], set[str]]:
    """The items a task's steps use up and the items they make."""
    facts = _facts(task, domain)
    return set(facts.used), set(facts.made)


def lacking(g: Grounding, domain: Domain) -> list[str]:
    """What a request asks for that the domain lacks, in the user's words: each unknown thing it names, and a
    word the domain does not know right before a task's name ("a <word> <task>": another kind of it)."""
    lex = lexicon(domain)
    found = [str(u["text"]) for u in g.unknown]
    found += [g.words[m.start - 1] for m in g.tasks if m.start and unknown_word(stem(g.words[m.start - 1]), lex)]
    return list(dict.fromkeys(found))


def _accounts_for_items(edit: Edit, g: Grounding, domain: Domain) -> bool:
    """Whether every item the message names is in the edited task (its own, or added or swapped in), or one
    it asks to leave out."""
    present = set(_task_amounts(domain.tasks[edit.base_task], domain)) | edit.items() | \
        set(domain.tasks[edit.base_task].param_items)
    for task_id in edit.then:
        present |= set(_task_amounts(domain.tasks[task_id], domain))
    left_out = {c.get("item") for c in g.changes if c["op"] == "remove"}
    return all(item in present | left_out for item in g.items)


def _so_many_of_its_item(g: Grounding, task_id: str, domain: Domain) -> tuple[dict, ...]:
    """The message's changes, where a number before a name of both the task and an item ("five <X>" of the
    task "<verb> the <X>") counts that item when the task uses more than one of it (how many, not how many
    times the task), else how many times the task."""
    if PARSED_BOTH not in g.doubts:
        return g.changes
    amounts = _task_amounts(domain.tasks[task_id], domain)
    counted: dict[float, str] = {}
    for q in g.quantities:
        said = {stem(w) for w in tokenize(q.get("text") or "")}
        for item, amount in amounts.items():
            names = [item.replace("_", " "), *domain.items[item].synonyms] if item in domain.items else []
            if q["of"] == "task" and q["ref"] == task_id and amount > 1 and \
                    any({stem(w) for w in tokenize(name)} == said for name in names):
                counted[float(q["value"])] = item
    return tuple({"op": "add", "item": counted[c["factor"]], "count": int(c["factor"])}
                 if c["op"] == "scale" and c["item"] == ALL and c["factor"] in counted else c for c in g.changes)


def _just_so_many(g: Grounding, task_id: str, domain: Domain) -> list[dict]:
    """ "Fold the laundry, just four things", "only the one bag": a number after "just"/"only" that names no
    item sets how much of the task's main thing it does (what its first counted step acts on or makes)."""
    toks = list(g.words)
    for i, word in enumerate(toks[:-1]):
        if word not in ("just", "only"):
            continue
        k = i + 1 + (toks[i + 1] == "the")
        number = NUMBERS.get(toks[k]) if k < len(toks) else None
        if number is None and k < len(toks) and toks[k].isdigit():
            number = int(toks[k])
        if number and not any(q["of"] == "item" and q["value"] == number for q in g.quantities):
            main = _main_item(domain.tasks[task_id], domain)
            return [{"op": "add", "item": main, "count": number}] if main else []
    return []


def _plain(g: Grounding, task_id: str, domain: Domain) -> list[dict]:
    """ "Plain X": the task without what it only puts on or beside its result: the items its placing steps
    (those told which item to place) place as they are, made by no step of the task, and not named in the
    message ("plain X with Y" keeps Y)."""
    if "plain" not in g.words or g.items or g.changes:
        return []
    task = domain.tasks[task_id]
    made = _flows(task, domain)[1]
    placed = [item for step in task.steps if (item := _put_on(domain.actions[step.action], step.args))]
    said = {stem(t) for t in g.words}
    kept = {item for item in placed if {stem(w) for w in item.split("_")} <= said}  # "plain X with Y"
    return [{"op": "remove", "item": item} for item in dict.fromkeys(placed) if item not in made | kept]


def _put_on(action: Action, args: Sequence[Arg]) -> str | None:
    """The item a step puts on or beside the result as it is: what a placing step told its item places, or
    the item a step that passes the result through adds to it (``consumes: {$topping: 1, drink: 1}``)."""
    spot = placing(action)
    if spot and spot.item is not None:
        return spot.placed(args)
    if not action.produces or not set(action.produces) <= set(action.consumes):
        return None
    names = [p.name for p in action.params]
    for key in action.consumes:
        if key.startswith("$") and key[1:] in names and action.params[names.index(key[1:])].type == "item":
            return str(args[names.index(key[1:])])
    return None


def _plain_as_it_is(g: Grounding, domain: Domain) -> bool:
    """Whether "plain" is the only doubt and means the task as it is: one task named, nothing else, and the
    task puts nothing on as it is ("a plain <task>" of a task that adds no topping)."""
    named = {m.task for m in g.tasks}
    return g.doubts == (PLAIN_DOUBT,) and len(named) == 1 and not g.items and not g.changes and not g.stray \
        and not _plain(g, named.pop(), domain)


def _main_item(task: Task, domain: Domain) -> str | None:
    """What the task's first step with a count acts on (its item argument) or makes."""
    for step in task.steps:
        action = domain.actions[step.action]
        if not any(p.is_count for p in action.params):
            continue
        items = [str(a) for p, a in zip(action.params, step.args) if p.type == "item" and str(a) in domain.items]
        if items:
            return items[0]
        made = [i for i, v in action.bind(step.args)[1].items() if v > 0 and i in domain.items]
        return made[0] if made else None
    return None


def _on_the_side(g: Grounding) -> bool:
    """ "X with a side of Y", "X and Y on the side": the second task said to come beside the first."""
    spans = sorted({(m.start, m.end) for m in g.tasks})
    return "side" in g.words[spans[0][1]:] and g.joined not in ("or", "either")


def _unplaced(g: Grounding, task_id: str, domain: Domain) -> list[dict]:
    """Additions for the items the message names that neither the task nor any change has ("the usual,
    and throw a biscuit on top"): the best reading of an item said beside a task is that it goes in as well."""
    if "or" in g.words:
        return []  # "the X or the um Y": a choice, not an addition
    present = set(_task_amounts(domain.tasks[task_id], domain)) | set(_task_args(domain.tasks[task_id], domain))
    changed = {c.get(key) for c in g.changes for key in ("item", "old", "new")}
    counts = {q["ref"]: q["value"] for q in g.quantities if q["of"] == "item"}
    # "with X", "X instead": X may go in the place of the task's own of its kind
    explicit = {} if {"with", "instead"} & set(g.words) else {"explicit": True}
    return [{"op": "add", "item": item, "count": counts.get(item), **explicit} for item in g.items
            if item in domain.items and item not in present and item not in changed]


def _by_analogy(g: Grounding, domain: Domain) -> tuple[list[str], tuple[dict, ...]]:
    """A request naming no task, but part of one (its verb, say) and an item that can take the place of one
    of that task's items (another surface for the one the task wipes): that task, with the item swapped in. The first such task in the order grounding found them; none when there is none."""
    named = [i for i in g.items if i in domain.items]
    covering = tasks_using(named, domain, list(dict.fromkeys([*g.partial, *g.heads]))) if named else []
    if len(covering) == 1:  # the one task named in part that has what the message names: no swap needed
        return covering, g.changes
    fits = {}
    for task_id in dict.fromkeys([*g.partial, *g.heads] or domain.tasks):
        swaps = [(old, new) for new in named if (old := _placeholder(new, task_id, domain))]
        if swaps:
            fits[task_id] = swaps
    if len(fits) != 1:  # no swap, or several tasks it could be: no reading
        return [], g.changes
    task_id, swaps = next(iter(fits.items()))
    return [task_id], (*g.changes, *({"op": "swap", "old": o, "new": n} for o, n in swaps))


def _placeholder(item: str, task_id: str, domain: Domain) -> str | None:
    """The item of ``item``'s kind that ``task_id`` passes where a parameter takes that kind, if one (and
    ``item`` is not in the task already)."""
    kind = domain.items[item].kind
    if item in _task_args(domain.tasks[task_id], domain):
        return None  # the task has it already: nothing for it to replace
    for step in domain.tasks[task_id].steps:
        for param, arg in zip(domain.actions[step.action].params, step.args):
            if param.type == "item" and arg in domain.items and (not param.kinds or kind in param.kinds) and \
                    domain.items[str(arg)].kind == kind:
                return str(arg)
    return None


def _edit(task_id: str, changes: tuple[dict, ...], domain: Domain, lenient: bool = False) -> Edit | None:
    """The edit of ``task_id`` the changes ask for, or None when one makes no sense for that task. An item
    "with" the task that may replace the task's own of its kind replaces it ("a tea with oat milk"), unless
    the title names the task's own (then only the ``lenient`` reading swaps them)."""
    present = _task_amounts(domain.tasks[task_id], domain)
    named = _task_args(domain.tasks[task_id], domain)
    remove, add, swap, scale, counts = [], [], [], {}, {}
    for c in changes:
        op = c["op"]
        item: str = c.get("item") or ""  # a swap names none ("" is no item's name)
        if op == "remove" and item in present:
            remove.append(item)
        elif op == "remove" and lenient and item in domain.items:
            continue  # "a latte, no sugar": there is none to leave out
        elif op == "swap" and (c["old"] in present or c["old"] in named) and c["new"] != c["old"]:
            swap.append((c["old"], c["new"]))
        elif op == "only" and lenient and item in named:
            kind = domain.items[item].kind
            remove += [other for other in named if other != item and domain.items[other].kind == kind]
        elif op == "scale" and (item == ALL or item in present):
            scale[item] = c["factor"]
        elif op in ("add", "more") and item in present:
            if c["count"] is not None:
                counts[item] = c["count"] + (present[item] if op == "more" else 0)
            elif op == "more":
                scale[item] = 2.0
        elif op in ("add", "more") and item in domain.items:
            if op == "add" and not c.get("explicit") and (old := _placeholder(item, task_id, domain)) \
                    and _takes_the_place(item, task_id, domain):
                if not lenient and _in_title(old, task_id, domain):
                    return None  # "ginger juice with ice": instead of what gives it its name, or as well?
                swap.append((old, item))  # "a tea with oat milk": the one milk it has is the oat milk
                continue
            add.append(item)
            if c["count"] and c["count"] > 1:
                counts[item] = c["count"]
        else:
            return None
    return Edit(task_id, tuple(dict.fromkeys(remove)), tuple(dict.fromkeys(add)), tuple(dict.fromkeys(swap)), scale,
                counts)


def revision(edit: Edit, g: Grounding, domain: Domain) -> Edit | None:
    """The proposed ``edit`` revised by an answer that asks a change of it and names no other task ("yes, but
    without the X too", "no, make it plain", "with Y instead", "make it Y": an item named alone goes in, in
    the place of the task's own of its kind where it has one); None when the answer asks no change of it, or
    one that makes no sense for its task. "Plain" starts again from the task as it is, less what it only
    puts on."""
    task = edit.base_task
    if {m.task for m in g.tasks} - {task} or g.unknown or g.option is not None or task not in domain.tasks:
        return None
    plain = "plain" in g.words and not g.items and not g.changes
    changed = {c.get("item") for c in g.changes}
    counted = tuple({"op": "add", "item": q["ref"], "count": int(q["value"])} for q in g.quantities
                    if q["of"] == "item" and q["ref"] not in changed)  # "three shots actually"
    bare = () if g.changes or counted else tuple({"op": "add", "item": i, "count": None} for i in g.items)
    changes = (*g.changes, *counted, *bare, *_plain(g, task, domain))  # bare: "make it soy"
    if not changes and not plain:
        return None
    later = _edit(task, tuple(changes), domain, lenient=True)
    if later is None:
        return None
    return (Edit(task, then=edit.then) if plain else edit).revised_by(later)


def _in_title(item: str, task_id: str, domain: Domain) -> bool:
    """Whether the task's title names ``item`` (by its name or a synonym)."""
    title = {stem(w) for w in tokenize(domain.tasks[task_id].title)}
    names = [item.replace("_", " "), *domain.items[item].synonyms]
    return any({stem(w) for w in tokenize(name)} <= title for name in names)


def _takes_the_place(item: str, task_id: str, domain: Domain) -> bool:
    """Whether the task passes another item of ``item``'s kind where a parameter takes only that kind (the
    one milk of a tea), so that "with <item>" may as well mean instead of it."""
    kind = domain.items[item].kind
    for step in domain.tasks[task_id].steps:
        for param, arg in zip(domain.actions[step.action].params, step.args):
            if param.type != "item" or arg == item or arg not in domain.items:
                continue
            if tuple(param.kinds) == (kind,) and domain.items[str(arg)].kind == kind:
                return True
    return False


def _edit_over_bounds(edit: Edit, domain: Domain, said: dict[str, str]) -> str | None:
    """A quantity of the edited task beyond what one plan may hold ("ten times the ginger"); ``said``: the
    user's words for items."""
    for step in domain.tasks[edit.base_task].steps:
        action = domain.actions[step.action]
        values = {p.name: a for p, a in zip(action.params, step.args)}
        params = {p.name: p for p in action.params}
        for key, quantity in (*action.consumes.items(), *action.produces.items()):
            if not (isinstance(quantity, str) and quantity[1:] in params):
                continue
            item = resolve_item_ref(key, values)
            wanted = edit.set.get(item)
            if wanted is None and item in edit.scale:
                wanted = ceil(float(values[quantity[1:]]) * edit.scale[item])
            if wanted is None or item not in domain.items:
                continue
            bound, stocked = _item_bound(item, domain)
            if wanted > bound:
                return _too_many(wanted, said.get(item) or item.replace("_", " "), bound, stocked)
    return None


PICK_WORDS = {"which", "whichever", "decide", "choose", "pick", "recommend", "suggest"}
OTHERS = {"neither", "none", "nothing", "else", "other", "others", "different", "instead"}


def _asks_for_a_pick(grounding: Grounding) -> bool:
    """Whether an answer to the robot's offers leaves the pick among them to the robot ("which one would you
    have?", "you decide", "what do you think?"), not asking for other tasks ("neither, what else is there?")."""
    said = set(grounding.words)
    return not said & OTHERS and bool(said & PICK_WORDS or {"you", "think"} <= said)


def social(grounding: Grounding, domain: Domain) -> tuple[str, ...]:
    """The kinds of small talk (``thanks``, ``bye``, ``greeting``, ``wellbeing``: "how are you?") of a message
    that asks for nothing else: grounding found no task, item, change or unknown thing, and every word is
    social, filler or the robot's name ("Thanks, bye!", "Good morning, Pip!"). Empty when the message says
    anything more."""
    g = grounding
    if g.tasks or g.items or g.changes or g.heads or g.partial or g.quantities:
        return ()  # an unknown thing made of social words only ("have a good day") is still small talk
    said = [t for t in g.words if t not in PUNCT]
    names = lexicon(domain).names
    allowed = FILLER | SOCIAL_COMPANY | set().union(*SOCIAL.values())
    asking = any(p in " ".join(said) for p in WELLBEING)  # "how are you today?": a greeting
    if asking:
        allowed = allowed | {w for p in WELLBEING for w in p.split()} | {"doing", "today"}
    if not said or any(t not in allowed and stem(t) not in names for t in said):
        return ()
    kinds = tuple(kind for kind, words in SOCIAL.items() if any(t in words for t in said)) + \
        (("wellbeing",) if asking else ())
    if "have" in said and "day" in said and "bye" not in kinds:  # "have a good day": a goodbye
        kinds = tuple(k for k in (*kinds, "bye") if k != "okay")
    return kinds


WELLBEING = ("how are you", "how is it going", "how are things", "how you doing", "how do you do")

# Words that ask for the choices there are, and for a pick among them ("your favourite colour" is small talk)
CHOICES = {"option", "options", "choice", "choices", "alternative", "alternatives", "menu"}
PICKING = {"something", "anything", "whatever", "surprise", "recommend", "suggest"}
OFFERING = {"do", "make", "offer", "have", "serve", "got"}  # "what can you do?", "what have you got?"


def asks_for_options(grounding: Grounding, domain: Domain | None = None) -> str | None:
    """What a message that names no task asks for, when it asks what there is rather than for a thing:
    ``"catalogue"`` for the choices themselves ("what can you do?", "what are my options?"), ``"pick"`` for
    one of them ("anything sweet?", "surprise me", "what would you recommend?", or, given the ``domain``, a
    message whose only word of it is one of its ``vague_words``: "this place is a real <vague word>");
    else None. Nothing it names is unknown or changed, so the answer is to offer known tasks."""
    g = grounding
    if g.tasks or g.heads or g.partial or g.unknown or g.changes or g.option is not None:
        return None
    toks = [t for t in g.words if t not in PUNCT]
    if _asks_after_a_fact(toks):  # "what time do you close?" asks for no choice
        return None
    after = toks[toks.index("what"):] if "what" in toks else []
    if any(t in CHOICES for t in toks) or "you" in after and any(t in OFFERING for t in after):
        return "catalogue"
    if "you" in after or any(t in PICKING for t in toks):
        return "pick"
    vague = lexicon(domain).vague if domain is not None else set()
    return "pick" if not g.items and any(stem(t) in vague for t in toks) and not _praises(toks) else None


RECOMMENDING = {"good", "best", "popular", "most", "favourite", "favorite", "nice", "tasty", "special"}


def asks_about_something_else(grounding: Grounding, domain: Domain) -> bool:
    """A message that asks for nothing the robot does: praise for it ("lovely music you're playing"), a
    question after a time, place, person, reason or amount ("what time does the café close?", "how long have
    you worked here?"), whatever it names, or another question that names nothing of the domain ("do you take
    card?"): it opens with a question word or "do/is/are ..." (not "can you ..."), and grounding found no
    task, item, change or thing asked for, nor a word of the domain's vocabulary or a word that asks what
    there is."""
    g = grounding
    toks = [t for t in g.words if t not in PUNCT]
    if _asks_how_it_is_done(toks):
        return True
    if g.changes or g.quantities or asks_for_options(g, domain):
        return False
    if g.tasks and not (_asks_after_a_fact(toks) and all(m.score < 1 for m in g.tasks)):
        return False  # a task it names, unless only as a slip in a question after a fact ("a good place")
    if _asks_after_a_fact(toks) or _praises(toks):
        return True
    if g.heads or g.items or g.unknown:
        return False
    if _asks_whether(toks, lexicon(domain)):  # "is the pool busy?", whatever title has its words
        return True
    if g.partial:
        return False
    asking = WH - {"which", "whose"} | AUX_QUESTION - {"has", "have", "am"}  # "which one ...?" asks for a pick
    words = [t for t in toks if t not in FILLER or t in asking]
    if not words or words[0] not in asking:
        return False
    lex = lexicon(domain)
    if any(t in RECOMMENDING and not _of_something_else(toks, k, lex) for k, t in enumerate(toks)):
        return False  # "what's good here?", "what do most people order?": asking for a pick after all
    known = lex.item_words | lex.task_words | lex.vocabulary | lex.verbs
    return not any(stem(t) in known for t in toks if t not in FILLER and t not in GLUE)


FACTS = {"when", "where", "who", "why"}  # question words that ask after a fact, not for a thing
MEASURING = {"long", "old", "much", "many", "far", "often", "late", "early"}  # "how long ...", "how old ..."
MODALS = {"can", "could", "would", "will", "may"}
PRAISE = {"lovely", "great", "nice", "wonderful", "brilliant", "fantastic", "amazing", "beautiful", "excellent",
          "awesome", "superb", "marvellous", "gorgeous"}
WISHES = {"like", "love", "want", "need", "fancy", "prefer", "wish", "let"}


def _asks_after_a_fact(toks: list[str]) -> bool:
    """A question after a time, place, person, reason or amount ("where are the toilets?", "how long does
    your battery last?", "what time is it?"), not one asking what to do ("where should I start?"), a
    suggestion ("why not ...?") or a request inside it ("when you can, could you ...")."""
    at = next((k for k, t in enumerate(toks) if t not in FILLER and t not in CHATTER), len(toks))
    first, second = (toks + ["", ""])[at:at + 2]
    if not (first in FACTS or first == "how" and second in MEASURING or first == "what" and second == "time"):
        return False
    if first == "why" and "not" in toks[at:at + 4]:
        return False
    return not _requests(toks) and not {"should", "shall"} & set(toks)


WHETHER = {"is", "are", "was", "were", "does", "do", "did"}  # a yes/no question's first word
ABOUT_THE_WORLD = {"the", "there", "this", "that", "these", "those", "it", "your", "any"}  # its subject: no "you"


def _asks_whether(toks: list[str], lex: Lexicon) -> bool:
    """A yes/no question about how the world is ("is the pool busy?", "are there shops nearby?",
    "does the bar serve food?"): it opens with "is/are/does ..." and a subject other than the robot or the
    user ("do you have X?" asks for X; "do it", "do the laundry" are imperatives), and says no request verb, no verb of the domain's actions and no
    request frame ("can you ...")."""
    at = next((k for k, t in enumerate(toks) if t not in FILLER - WHETHER and t not in CHATTER), len(toks))
    first, second = (toks + ["", ""])[at:at + 2]
    if first not in WHETHER or second not in ABOUT_THE_WORLD:
        return False
    if first in ("do", "did") and (second == "it" or "?" not in toks):
        return False  # "do it", "do the laundry": an imperative
    verbs = REQUEST_VERBS | lex.verbs
    return not _requests(toks) and not any(t in verbs or stem(t) in verbs for t in toks[at + 1:]) and \
        not {"should", "shall", "please"} & set(toks)


TELLING = {"tell", "explain", "describe", "teach"}
ASKERS = (SUBJECTS - {"the", "a", "an", "any", "this", "that", "it", "there"}) | {"one", "people"}


def _asks_how_it_is_done(toks: list[str]) -> bool:
    """A question how a thing is done, to be told, not to have it done ("how do you make X?", "can you tell
    me how to make X?", "explain how X is made"), whatever it names; not "how about X?", "how would you like
    it?" nor "how do I get X?"."""
    at = next((k for k, t in enumerate(toks) if t not in FILLER and t not in CHATTER), len(toks))
    first, second, third, fourth = (toks + ["", "", "", ""])[at:at + 4]
    if first == "how" and second in {"do", "does", "did"} and third in ASKERS:
        return fourth not in {"get", "order", "have", "ask"}  # "how do I get X?" asks for X
    return any(t in TELLING and "how" in toks[k + 1:k + 4] for k, t in enumerate(toks))


def _praises(toks: list[str]) -> bool:
    """Praise for the robot that asks for nothing ("lovely music you're playing", "you did a great job"): a
    word of praise, "you", and no question, request or vague wish."""
    said = set(toks)
    if not (said & PRAISE or {"well", "done"} <= said) or not said & {"you", "your", "yours"}:
        return False
    first = next((t for t in toks if t not in FILLER - {"you"} and t not in CHATTER), "")
    return first not in WH | AUX_QUESTION and not _requests(toks) and not said & (REQUEST_VERBS | VAGUE | WISHES)


def _requests(toks: list[str]) -> bool:
    """Whether a request frame sits in the message ("can you ...", "could I ...", "would you ...")."""
    return any(a in MODALS and b in ("you", "i", "we") for a, b in zip(toks, toks[1:]))


def _of_something_else(toks: list[str], k: int, lex: Lexicon) -> bool:
    """Whether the word of praise at ``k`` asks about the robot's own taste in a thing the domain does not know
    ("your favourite colour"), so it asks for no pick ("your favourite drink" does)."""
    after = toks[k + 1] if k + 1 < len(toks) else ""
    return k > 0 and toks[k - 1] == "your" and after.isalpha() and unknown_word(stem(after), lex)
