"""Mutations of valid plans, each knowing by construction whether it certainly makes the plan wrong.

Shared by tests/test_plan_properties.py (choices drawn by hypothesis) and benchmarks/bench_checker.py
(choices drawn by a seeded ``random.Random``). A mutation's ``breaks`` is decided from the mutation
itself, never by running the checker:

* an unknown action or item, a malformed call, a wrong argument count, an item of a kind the parameter
  does not take, a number outside the parameter's bounds: always wrong;
* dropping or duplicating a step, or changing a quantity: wrong when it changes the net amount of a
  *tracked* item (a ``plans.use_up`` kind with no stock: a valid plan ends with none of it, so the plan
  now ends with some left over or uses some it never made), or when it removes the final step;
* swapping steps i < j: wrong when a step from i to j - 1 of the new order uses an item with no stock
  that no step before it makes, or when the last step is no longer an end action.

Everything else is left unclaimed (``breaks=False``): it may leave the plan valid (dropping the berries
from the pancakes) and is not asserted either way.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol, TypeVar

from engine.domain import Domain, allowed_items, parse_call

T = TypeVar("T")
KINDS = ("drop_step", "swap_steps", "duplicate_step", "number_out_of_bounds", "unknown_action",
         "unknown_item", "wrong_arg_count", "wrong_item_kind", "remove_end", "quantity_mismatch",
         "malformed_call")


class Chooser(Protocol):
    def pick(self, options: Sequence[T]) -> T: ...

    def integer(self, low: int, high: int) -> int: ...


class RandomChooser:
    def __init__(self, seed: int):
        self.rng = random.Random(seed)

    def pick(self, options):
        return self.rng.choice(list(options))

    def integer(self, low, high):
        return self.rng.randint(low, high)


@dataclass(frozen=True)
class Mutation:
    kind: str
    steps: tuple[str, ...]
    breaks: bool
    how: str


def mutate(kind: str, domain: Domain, steps: Sequence[str], choose: Chooser) -> Mutation | None:
    """One mutation of ``kind`` of the valid plan ``steps`` (None when the plan offers no place for it)."""
    return _MUTATORS[kind](domain, list(steps), choose)


def _call(name: str, args: Sequence) -> str:
    return f"{name}({', '.join(map(str, args))})"


def _net(domain: Domain, text: str) -> dict[str, int]:
    name, args = parse_call(text)
    consumes, produces = domain.actions[name].bind(args)
    return {i: produces.get(i, 0) - consumes.get(i, 0) for i in {*consumes, *produces}}


def _tracked(domain: Domain) -> set[str]:
    return {n for n, i in domain.items.items() if i.kind in domain.plan_use_up and i.stock == 0}


def _touches_tracked(domain: Domain, text: str) -> bool:
    return any(v and i in _tracked(domain) for i, v in _net(domain, text).items())


def _ends_right(domain: Domain, steps: list[str]) -> bool:
    return bool(steps) and (not domain.plan_end or parse_call(steps[-1])[0] in domain.plan_end)


def _positions(steps: list[str], domain: Domain, wanted: str) -> list[tuple[int, int]]:
    """(step index, argument index) of every argument whose parameter has type ``wanted``."""
    out = []
    for i, text in enumerate(steps):
        name, args = parse_call(text)
        out += [(i, k) for k, p in enumerate(domain.actions[name].params) if p.type == wanted]
    return out


def _replace_arg(steps: list[str], i: int, k: int, value) -> list[str]:
    name, args = parse_call(steps[i])
    args[k] = value
    return steps[:i] + [_call(name, args)] + steps[i + 1:]


def _fresh(choose: Chooser, word: str, taken) -> str:
    candidates = [word + "s", word[:-1], word.replace("_", ""), word + "_x", "x" + word]
    return choose.pick([c for c in candidates if c and c not in taken])


def drop_step(domain, steps, choose):
    i = choose.pick(range(len(steps)))
    rest = steps[:i] + steps[i + 1:]
    breaks = not _ends_right(domain, rest) or _touches_tracked(domain, steps[i])
    return Mutation("drop_step", tuple(rest), breaks, f"dropped step {i + 1} {steps[i]}")


def swap_steps(domain, steps, choose):
    pairs = [(i, j) for i in range(len(steps)) for j in range(i + 1, len(steps)) if steps[i] != steps[j]]
    if not pairs:
        return None
    i, j = choose.pick(pairs)
    out = list(steps)
    out[i], out[j] = out[j], out[i]
    breaks = not _ends_right(domain, out) or any(
        _first_use_unmade(domain, out, k) for k in range(i, j))
    return Mutation("swap_steps", tuple(out), breaks, f"swapped steps {i + 1} and {j + 1}")


def _first_use_unmade(domain: Domain, steps: list[str], k: int) -> bool:
    """Whether step k uses an item with no stock that no earlier step makes."""
    made = {item for text in steps[:k] for item in _gross(domain, text)[1]}
    return any(domain.items[item].stock == 0 and item not in made for item in _gross(domain, steps[k])[0])


def _gross(domain: Domain, text: str):
    name, args = parse_call(text)
    return domain.actions[name].bind(args)


def duplicate_step(domain, steps, choose):
    i = choose.pick(range(len(steps)))
    out = steps[:i + 1] + [steps[i]] + steps[i + 1:]
    breaks = _touches_tracked(domain, steps[i]) or len(out) > domain.limits.max_steps
    return Mutation("duplicate_step", tuple(out), breaks, f"duplicated step {i + 1} {steps[i]}")


def number_out_of_bounds(domain, steps, choose):
    places = _positions(steps, domain, "number")
    if not places:
        return None
    i, k = choose.pick(places)
    param = domain.actions[parse_call(steps[i])[0]].params[k]
    value = choose.pick([choose.integer(param.min - 50, param.min - 1),
                         choose.integer(param.max + 1, param.max + 500)])
    return Mutation("number_out_of_bounds", tuple(_replace_arg(steps, i, k, value)), True,
                    f"step {i + 1} {param.name}={value}")


def unknown_action(domain, steps, choose):
    i = choose.pick(range(len(steps)))
    name, args = parse_call(steps[i])
    new = _fresh(choose, name, domain.actions)
    return Mutation("unknown_action", tuple(steps[:i] + [_call(new, args)] + steps[i + 1:]), True,
                    f"step {i + 1} calls {new}")


def unknown_item(domain, steps, choose):
    places = _positions(steps, domain, "item")
    if not places:
        return None
    i, k = choose.pick(places)
    new = _fresh(choose, parse_call(steps[i])[1][k], domain.items)
    return Mutation("unknown_item", tuple(_replace_arg(steps, i, k, new)), True, f"step {i + 1} names {new}")


def wrong_arg_count(domain, steps, choose):
    i = choose.pick(range(len(steps)))
    name, args = parse_call(steps[i])
    fewer = [args[:k] + args[k + 1:] for k in range(len(args))]
    more = [args + [extra] for extra in (1, *args[:1])]
    new = choose.pick(fewer + more)
    return Mutation("wrong_arg_count", tuple(steps[:i] + [_call(name, new)] + steps[i + 1:]), True,
                    f"step {i + 1} with {len(new)} arguments")


def wrong_item_kind(domain, steps, choose):
    options = []
    for i, k in _positions(steps, domain, "item"):
        param = domain.actions[parse_call(steps[i])[0]].params[k]
        allowed = set(allowed_items(param, domain.items))
        options += [(i, k, item) for item in domain.items if item not in allowed]
    if not options:
        return None
    i, k, item = choose.pick(options)
    return Mutation("wrong_item_kind", tuple(_replace_arg(steps, i, k, item)), True,
                    f"step {i + 1} takes {item}")


def remove_end(domain, steps, choose):
    rest = steps[:-1]
    return Mutation("remove_end", tuple(rest), not _ends_right(domain, rest), f"dropped {steps[-1]}")


def quantity_mismatch(domain, steps, choose):
    options = []
    for i, k in _positions(steps, domain, "number"):
        name, args = parse_call(steps[i])
        param = domain.actions[name].params[k]
        for value in range(param.min, param.max + 1):
            changed = _replace_arg(steps, i, k, value)[i]
            old, new = _net(domain, steps[i]), _net(domain, changed)
            if any(old.get(t, 0) != new.get(t, 0) for t in _tracked(domain)):
                options.append((i, k, value))
    if not options:
        return None
    i, k, value = choose.pick(options)
    return Mutation("quantity_mismatch", tuple(_replace_arg(steps, i, k, value)), True,
                    f"step {i + 1} quantity {value}")


def malformed_call(domain, steps, choose):
    i = choose.pick(range(len(steps)))
    text = steps[i]
    broken = choose.pick([text.replace(")", ""), text.replace("(", " ", 1), text + ";", "", text + " serve()",
                          text.replace(")", ",)")])
    return Mutation("malformed_call", tuple(steps[:i] + [broken] + steps[i + 1:]), True,
                    f"step {i + 1} written {broken!r}")


_MUTATORS = {kind: globals()[kind] for kind in KINDS}
