"""``asked_steps``: the steps a message asks for by action rather than by task ("sand the oak plank":
``sand_board(oak_plank)``), for the composer (``engine.domain.compose``) to chain into a plan.

An action is asked for when one of its verbs is said (the first word of its name, or of its description
where that reads as a verb: "Sands a board") and every item parameter it has takes an item the message names
after the verb (or what one step makes of it: carried books from books); an action with no item parameter
is asked for only when every word of its name is said ("run the dishwasher"). Counts come from what the
message says, else from the amount the domain's tasks use, else the parameter's minimum.
"""

from __future__ import annotations

import weakref

from ..domain import Domain
from ..domain.calls import Arg
from ..domain.model import Action, allowed_items
from ..domain.params import low
from ..domain.simulation import makers
from .parse import Grounding
from .words import FILLER, GLUE, LOCATING, NUMBERS, stem, tokenize

PlanStep = tuple[str, tuple[Arg, ...]]


_VERBS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # domain -> {action name: its verbs}


def action_verbs(domain: Domain) -> dict[str, set[str]]:
    """The verbs of each action of the domain (``verbs_of``), worked out once per domain."""
    if domain not in _VERBS:
        _VERBS[domain] = {name: verbs_of(action) for name, action in domain.actions.items()}
    return _VERBS[domain]


def asked_steps(grounding: Grounding, domain: Domain) -> list[PlanStep]:
    """The steps the message asks for by action, in the order said (none when it asks for none)."""
    toks = list(grounding.words)
    stems = [stem(t) for t in toks]
    counts = {q["ref"]: q["value"] for q in grounding.quantities if q["of"] == "item"}
    measures = said_measures(grounding)
    bare = [NUMBERS.get(t, int(t) if t.isdigit() else None) for t in toks if t in NUMBERS or t.isdigit()]
    if len(bare) == 1 and not grounding.quantities and bare[0]:  # "water the plants, there are five of them"
        counts[""] = bare[0]
    said = set(stems)
    out: list[PlanStep] = []
    skipped = {at for at, _ in _negated(toks)}
    verbs = action_verbs(domain)
    heard = [at for at, word in enumerate(stems) if any(verb_forms(word) & v for v in verbs.values())]
    for at, word in enumerate(stems):
        forms = verb_forms(word)
        for name, names in verbs.items():
            if at in skipped or not forms & names:
                continue
            action = domain.actions[name]
            later = [item for start, item in grounding.places if start > at]
            step = _bind(action, later, counts, domain, said, measures)
            if step is None:
                continue
            out += [step] if step not in out else []
            if len([p for p in action.params if p.type == "item"]) == 1:  # "wipe the table and the desk"
                until = next((k for k in heard if k > at), len(toks))
                for start, item in grounding.places:
                    more = _bind(action, [item], counts, domain, said, measures) if at < start < until else None
                    if more is not None and more not in out:
                        out.append(more)
    return out


DROPPING = {"without", "not", "no", "skip", "never"}  # "without sanding it down", "no need to dust", "skip the dusting"


def dropped_actions(grounding: Grounding, steps: list[PlanStep], domain: Domain) -> set[str]:
    """The actions of ``steps`` the message says to leave out ("the table, without wiping it down")."""
    used, verbs = {name for name, _ in steps}, action_verbs(domain)
    return {action for at, word in _negated(list(grounding.words)) for action in used
            if verb_forms(stem(word)) & verbs[action]}


def left_out_items(grounding: Grounding) -> set[str]:
    """Items named only after a dropping word ("no need to dust": the duster is not asked for)."""
    negated = {at for at, _ in _negated(list(grounding.words))}
    kept = {item for at, item in grounding.places if at not in negated}
    return {item for at, item in grounding.places if at in negated} - kept


def _negated(toks: list[str]) -> list[tuple[int, str]]:
    """(position, word) of each word within three words after a dropping word."""
    out = []
    for i, word in enumerate(toks):
        if word in DROPPING:
            out += [(k, toks[k]) for k in range(i + 1, min(len(toks), i + 4)) if toks[k].isalpha()]
    return out


def verb_forms(word: str) -> set[str]:
    """``word`` and, for an -ing or -ed form, the verbs it may come from ("sanding": sand, "taping": tape, "hemming": hem)."""
    forms = {word}
    for ending in ("ing", "ed"):
        if word.endswith(ending) and len(word) > len(ending) + 2:
            root = word[:-len(ending)]
            forms |= {root, root + "e"} | ({root[:-1]} if len(root) > 2 and root[-1] == root[-2] else set())
    return forms


def context_items(grounding: Grounding, domain: Domain) -> set[str]:
    """Items the message names only to say where ("the shoes in the hall"): after a locating word."""
    toks = list(grounding.words)
    out = set()
    for start, item in grounding.places:
        k = start - 1
        while k >= 0 and toks[k] in FILLER and toks[k] not in LOCATING:
            k -= 1
        if k >= 0 and toks[k] in LOCATING:
            out.add(item)
    return out


def verbs_of(action: Action) -> set[str]:
    """The verbs that name ``action``: the first word of its name, and of its description where a verb."""
    verbs = {stem(action.name.split("_")[0])}
    first = tokenize(action.description)[:1]
    if first and first[0].endswith("s") and first[0].isalpha():  # "Sands a board...": a verb, third person
        verbs |= {stem(first[0][:-1])} | ({stem(first[0][:-2])} if first[0].endswith("es") else set())  # places, pushes
    return verbs


IN_UNITS = {("minute", "second"): 60, ("hour", "second"): 3600, ("hour", "minute"): 60, ("min", "second"): 60}


def said_measures(grounding: Grounding) -> dict[str, float]:
    """The measures a message gives, by the stem of their unit ("100 bar": {"bar": 100})."""
    return {stem(q["ref"]): q["value"] for q in grounding.quantities if q["of"] == "measure"}


def measured(param, measures: dict[str, float]) -> float | None:
    """The value the message gives a measure parameter, in its unit ("100 bar"; "two minutes" of seconds)."""
    unit = stem(param.unit or "")
    if unit in measures:
        return measures[unit]
    return next((value * IN_UNITS[(said, unit)] for said, value in measures.items() if (said, unit) in IN_UNITS),
                None)


def _bind(action: Action, named: list[str], counts: dict[str, int], domain: Domain, said: set[str],
          measures: dict[str, float] | None = None) -> PlanStep | None:
    """A step of ``action`` over the items named after its verb, or None when it does not fit them; a
    measure the message gives in a parameter's unit sets it (the checker holds it to its bounds)."""
    item_params = [p for p in action.params if p.type == "item"]
    if not item_params and not {stem(w) for w in action.name.split("_")} - GLUE <= said:
        return None
    values: dict[str, str] = {}
    source: dict[str, str] = {}
    for param in item_params:
        allowed = allowed_items(param, domain.items)
        pick = next(((item, item) for item in named if item in allowed and item not in source.values()), None)
        if pick is None:  # what one step makes of a named item ("carried books")
            pick = next(((made, item) for item in named if item not in source.values() for made in allowed
                         if any(item in a.consumes or item in {str(v) for v in vals.values()}
                                for a, vals in makers(made, domain.actions, domain.items))), None)
        if pick is None:
            return None
        values[param.name], source[param.name] = pick
    args: list[Arg] = []
    for param in action.params:
        if param.type == "item":
            args.append(values[param.name])
        elif param.type == "number" and param.unit:
            value = measured(param, measures or {})
            args.append(_whole(value) if value is not None else
                        _usual(action, param.name, values, domain) or low(param))
        elif param.type == "number":
            item = next((source[k] for k in source if source[k] in counts), None)
            if item is None and not source and "" in counts and sum(p.type == "number" for p in action.params) == 1:
                item = ""  # the one number said counts what an action on no item does
            args.append(counts[item] if item is not None else
                        _usual(action, param.name, values, domain) or low(param))
        else:
            args.append(param.values[0])
    return action.name, tuple(args)


def _whole(value: float) -> int | float:
    return int(value) if float(value).is_integer() else value


def _usual(action: Action, param: str, values: dict[str, str], domain: Domain) -> int | None:
    """The largest count the domain's tasks pass to ``param`` of ``action`` with the same items."""
    names = [p.name for p in action.params]
    found = [int(step.args[names.index(param)]) for task in domain.tasks.values() for step in task.steps
             if step.action == action.name and all(str(step.args[names.index(k)]) == v for k, v in values.items())]
    return max(found) if found else None
