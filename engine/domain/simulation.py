"""Stock simulation over action effects: what a sequence of calls uses and makes, step by step.

``run`` replays calls against the items' starting stock and records every shortage (an item used before
enough of it was made or is in stock) and every leftover (units of a ``plans.use_up`` kind made but never
used). ``flow_problems`` turns a run into per-step messages a user and an LLM can act on; ``makers`` and
``users`` say which calls make or use an item (for those messages and for the planner).

Used by ``engine.domain.plan.check_plan``, the planner, and the domain loader for every known task.

``item_limit`` is the one definition of how much of an item one plan may hold at once (made and present,
or taken from the stock): grounding refuses a request beyond it, the planner an edit beyond it, and
``flow_problems`` (so ``check_plan``, so the executor's last check) a plan beyond it.
"""

from __future__ import annotations

import difflib
import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from .calls import PLACEHOLDER, Arg, parse_call
from .model import Action, Item, allowed_items, or_list, resolve_item_ref

Call = tuple[Action, Sequence[Arg]]  # an action and its (already checked) arguments


@dataclass(frozen=True)
class PlanProblem:
    """One thing wrong with a plan: at a step (1-based; 0 for the plan as a whole), with a hint."""

    step: int
    message: str
    hint: str = ""

    def __str__(self) -> str:
        text = self.message + (f" ({self.hint})" if self.hint else "")
        return f"step {self.step}: {text}" if self.step else text


@dataclass(frozen=True)
class Shortage:
    """A step needed more of an item than was there."""
    step: int
    item: str
    needed: int
    available: int


@dataclass(frozen=True)
class Leftover:
    """An item made and left over at the end, beyond the stock."""
    step: int  # the last step that made the item
    item: str
    amount: int
    made: int


@dataclass
class Run:
    """The outcome of replaying calls: per-step effects (None for a skipped step), what went wrong, the end."""

    effects: list[tuple[dict[str, int], dict[str, int]] | None]
    shortages: list[Shortage] = field(default_factory=list)
    leftovers: list[Leftover] = field(default_factory=list)
    stock: dict[str, int] = field(default_factory=dict)
    peaks: dict[str, tuple[int, int]] = field(default_factory=dict)  # item: (most in play at once, first step)

    @property
    def ok(self) -> bool:
        """Whether nothing was short and nothing was left over."""
        return not (self.shortages or self.leftovers)


def run(calls: Sequence[Call | None], items: Mapping[str, Item], use_up: Sequence[str] = ()) -> Run:
    """Replay ``calls`` (None: a step whose effects are unknown, skipped) against the starting stock.

    A short step is recorded and then treated as done (the stock goes below zero), so one missing step
    is reported once, not again at every later step.
    """
    stock = {name: item.stock for name, item in items.items()}
    made: dict[str, int] = {}
    last_maker: dict[str, int] = {}
    out = Run([])
    for number, call in enumerate(calls, 1):
        if call is None:
            out.effects.append(None)
            continue
        consumes, produces = call[0].bind(call[1])
        out.effects.append((consumes, produces))
        for item, amount in consumes.items():
            have = stock.get(item, 0)
            if have < amount:
                out.shortages.append(Shortage(number, item, amount, max(have, 0)))
            stock[item] = have - amount
        for item, amount in produces.items():
            stock[item] = stock.get(item, 0) + amount
        for item in {*consumes, *produces}:  # in play: made and present, or taken from the stock
            in_play = abs(stock[item] - (items[item].stock if item in items else 0))
            if in_play > out.peaks.get(item, (0, 0))[0]:
                out.peaks[item] = (in_play, number)
        for item in produces:  # a tool used and given back is not made
            net = produces[item] - consumes.get(item, 0)
            if net > 0:
                made[item] = made.get(item, 0) + net
                last_maker[item] = number
    kinds = set(use_up)
    for item, step in sorted(last_maker.items(), key=lambda pair: pair[1]):
        extra = stock[item] - items[item].stock
        if extra > 0 and items[item].kind in kinds:
            out.leftovers.append(Leftover(step, item, extra, made[item]))
    out.stock = stock
    return out


# --------------------------------------------------------------------------------------------------
# Limits


def item_limit(item: str, items: Mapping[str, Item], actions: Mapping[str, Action | None],
               max_quantity: int) -> tuple[int, bool]:
    """The most of ``item`` one plan may hold at once, and whether that is its stock: ``limits.max_quantity``,
    or the stock where it is smaller and no action makes the item. (A step's own bound is no limit: the
    planner splits a step beyond it.)"""
    stock = items[item].stock if item in items else 0
    if 0 < stock < max_quantity and not makers(item, actions, items):
        return stock, True
    return max_quantity, False


def over_limits(result: Run, items: Mapping[str, Item], actions: Mapping[str, Action | None],
                max_quantity: int) -> list[tuple[str, int, int, int]]:
    """(item, most in play, its limit, the step reaching it) for every item a run holds beyond its
    ``item_limit``, by step, what is made before what it is made from. An item that runs short is left to
    its shortage, which already says that there is not that much of it."""
    found = []
    short = {s.item for s in result.shortages}
    in_stock = {name: item.stock > 0 for name, item in items.items()}
    for item, (amount, step) in sorted(result.peaks.items(), key=lambda p: (p[1][1], in_stock.get(p[0], False))):
        bound = item_limit(item, items, actions, max_quantity)[0]
        if amount > bound and item not in short:
            found.append((item, amount, bound, step))
    return found


# --------------------------------------------------------------------------------------------------
# Who makes and who uses an item


def _binding(action: Action, key: str, item: str, items: Mapping[str, Item]) -> dict[str, str] | None:
    """Item-parameter values under which the effect key ``key`` of ``action`` names ``item`` (None: never)."""
    params = {p.name: p for p in action.params}
    if key.startswith("$") and not key.startswith("${"):
        param = params.get(key[1:])
        ok = param is not None and param.type == "item" and item in allowed_items(param, items)
        return {key[1:]: item} if ok else None
    refs = PLACEHOLDER.findall(key)
    if not refs:
        return {} if key == item else None
    if any(ref not in params for ref in refs):
        return None
    for combo in itertools.product(*(allowed_items(params[ref], items) for ref in refs)):
        values = dict(zip(refs, combo))
        if resolve_item_ref(key, values) == item:
            return values
    return None


def _net(action: Action, section: str, item: str, items: Mapping[str, Item]) -> dict[str, str] | None:
    """A binding under which ``action`` has ``item`` in ``section`` but not in the other section."""
    mine, other = (action.produces, action.consumes) if section == "produces" else (action.consumes,
                                                                                      action.produces)
    for key in mine:
        values = _binding(action, key, item, items)
        if values is None:
            continue
        if not any(item_named(other_key, values) == item for other_key in other):
            return values
    return None


def item_named(key: str, values: Mapping[str, str]) -> str | None:
    """The item an effect key names under ``values`` (None where it names a parameter left open)."""
    try:
        return resolve_item_ref(key, values)
    except KeyError:  # names an unbound parameter
        return None


def makers(item: str, actions: Mapping[str, Action | None], items: Mapping[str, Item]
           ) -> list[tuple[Action, dict[str, str]]]:
    """The actions that make ``item`` (more than they use of it), each with the item arguments it takes."""
    return [(a, values) for a in actions.values() if a is not None
            and (values := _net(a, "produces", item, items)) is not None]


def users(item: str, actions: Mapping[str, Action | None], items: Mapping[str, Item]
          ) -> list[tuple[Action, dict[str, str]]]:
    """The actions that use ``item`` up (more than they give back), each with the item arguments it takes."""
    return [(a, values) for a in actions.values() if a is not None
            and (values := _net(a, "consumes", item, items)) is not None]


def template(action: Action, values: Mapping[str, Arg]) -> str:
    """A call with the given arguments and parameter names for the others: ``pack(item, count)``."""
    return f"{action.name}({', '.join(str(values.get(p.name, p.name)) for p in action.params)})"


# --------------------------------------------------------------------------------------------------
# Messages


def flow_problems(texts: Sequence[str], calls: Sequence[Call | None], actions: Mapping[str, Action | None],
                  items: Mapping[str, Item], use_up: Sequence[str] = (), max_quantity: int | None = None
                  ) -> list[PlanProblem]:
    """Every order and quantity problem of a plan whose steps are ``texts`` (``calls``: their checked
    form, None for a step that failed its own checks), by step; with ``max_quantity``, also every item
    held beyond its ``item_limit``."""
    result = run(calls, items, use_up)
    problems = []
    for short in result.shortages:
        problems.append(_shortage(short, texts, result, actions, items))
    for left in result.leftovers:
        problems.append(_leftover(left, texts, result, actions, items))
    for item, amount, bound, step in over_limits(result, items, actions, max_quantity) if max_quantity else ():
        problems.append(PlanProblem(step, f"{texts[step - 1]} brings {item} to {amount}, more than the {bound} of "
                                      "one thing a plan may hold", "ask for fewer"))
    return sorted(problems, key=lambda p: p.step)


def _shortage(short: Shortage, texts: Sequence[str], result: Run, actions, items) -> PlanProblem:
    step, item, have = short.step, short.item, short.available
    stock = items[item].stock
    message = f"{texts[step - 1]} needs {short.needed} {item} but "
    if have:
        message += f"only {have} {'is' if have == 1 else 'are'} available by then"
    elif stock:
        message += f"all {stock} in stock are used up by then"
    elif any(_makes(effects, item) for effects in result.effects[:step - 1]):
        message += "what was made of it is used up by then"
    else:
        message += "none has been made yet"
    later = next((n for n in range(step + 1, len(texts) + 1) if _makes(result.effects[n - 1], item)), None)
    broken = next((n for n in range(step - 1, 0, -1)
                   if result.effects[n - 1] is None and _may(texts[n - 1], item, "produces", actions, items)),
                  None)
    found = [template(a, v) for a, v in makers(item, actions, items)]
    if broken:
        hint = f"step {broken}, {texts[broken - 1]}, is wrong and may be meant to make it: fix step {broken}"
    elif later:
        hint = f"step {later}, {texts[later - 1]}, makes {item} only later: move it before this step"
    elif found and (have or stock):
        hint = f"{or_list(found)} makes more {item}: add it before this step, or use fewer"
    elif found:
        hint = f"{or_list(found)} makes {item}: add it before this step"
    elif have:
        hint = f"nothing makes more {item}: use at most {have}"
    elif stock:
        hint = f"nothing makes more {item}: use less of it in the steps before"
    else:
        hint = f"no action makes {item} and none is in stock: remove this step"
    return PlanProblem(step, message, hint)


def _makes(effects: tuple[dict[str, int], dict[str, int]] | None, item: str) -> bool:
    return effects is not None and effects[1].get(item, 0) > effects[0].get(item, 0)


def _leftover(left: Leftover, texts: Sequence[str], result: Run, actions, items) -> PlanProblem:
    message = f"{texts[left.step - 1]} makes {left.item}, but "
    if left.amount == left.made:
        message += "it is left over at the end" if left.made == 1 else f"all {left.made} are left over at the end"
    else:
        message += f"{left.amount} of the {left.made} made {'is' if left.amount == 1 else 'are'} left over at the end"
    broken = next((n for n in range(len(texts), left.step, -1) if result.effects[n - 1] is None
                   and _may(texts[n - 1], left.item, "consumes", actions, items)), None)
    found = [template(a, v) for a, v in users(left.item, actions, items)]
    effects = result.effects[left.step - 1]
    assert effects is not None  # the step that made the leftover ran
    made_here = effects[1].get(left.item, 0)
    fewer = "make fewer" if made_here > left.amount else "remove this step"
    if broken:
        hint = f"step {broken}, {texts[broken - 1]}, is wrong and may be meant to use it: fix step {broken}"
    elif found:
        hint = f"use {'it' if left.amount == 1 else 'them'} up with {or_list(found)}, or {fewer}"
    else:
        hint = fewer
    return PlanProblem(left.step, message, hint)


def _may(text: str, item: str, section: str, actions: Mapping[str, Action | None],
         items: Mapping[str, Item]) -> bool:
    """Whether a step that failed its checks looks meant to make (``section`` "produces") or use up
    ("consumes") ``item``: its action (or the closest one) does so with arguments like the step's."""
    try:
        name, args = parse_call(text)
    except ValueError:
        return False
    known = [a for a in actions if actions[a] is not None]
    if name not in known:
        close = difflib.get_close_matches(name, known, n=1, cutoff=0.75)
        name = close[0] if close else ""
    action = actions.get(name)
    values = _net(action, section, item, items) if action else None
    words = [a for a in args if isinstance(a, str)]
    return values is not None and all(difflib.get_close_matches(v, words, n=1, cutoff=0.75)
                                      for v in values.values())
