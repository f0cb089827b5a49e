"""What the planner reads from an action's parameters: the arguments a new step may pass, a number's
bounds, and where an action places an item (its item and count parameters)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import NamedTuple

from .calls import Arg
from .model import Action, Item, Param, allowed_items


def arg_choices(param: Param, items: Mapping[str, Item]) -> list[Arg]:
    """The arguments a new step may pass for ``param``: the items it allows, a choice's values (passed
    through as they are), or a number's ``min``."""
    if param.type == "item":
        return list(allowed_items(param, items))
    if param.type == "choice":
        return list(param.values)
    return [low(param)]


def low(param: Param) -> int:
    """A number parameter's ``min`` (the domain schema requires it)."""
    assert param.min is not None, param.name
    return param.min


def high(param: Param) -> int:
    """A number parameter's ``max`` (the domain schema requires it)."""
    assert param.max is not None, param.name
    return param.max


class Spot(NamedTuple):
    """Where a placing action's step says what it places: the index of its item parameter (None where the
    action always places the same item, ``fixed``) and the index of its count (``quantity``)."""

    item: int | None
    quantity: int
    fixed: str | None = None

    def placed(self, args: Sequence[Arg]) -> str:
        """The item a step with ``args`` places."""
        return self.fixed if self.item is None else str(args[self.item])  # type: ignore[return-value]


def placer_spot(action: Action) -> Spot:
    """``placing`` of an action known to place an item (one of ``Planner.placers``)."""
    spot = placing(action)
    assert spot is not None, action.name
    return spot


def placing(action: Action) -> Spot | None:
    """Where ``action`` says what it places, when it uses up ``$item: $count`` and makes nothing it did not
    use (it places the item where the result is assembled); or, failing that, uses up a count of one named
    item (``glue: $dabs``, passing the work piece through: it puts dabs of glue on the piece)."""
    names = [p.name for p in action.params]
    if not set(action.produces) <= set(action.consumes):
        return None
    fixed = None
    for key, quantity in action.consumes.items():
        if not (isinstance(quantity, str) and quantity[1:] in names and action.params[names.index(quantity[1:])].is_count):
            continue
        count = names.index(quantity[1:])
        if key.startswith("$") and not key.startswith("${") and key[1:] in names:
            if action.params[names.index(key[1:])].type == "item":
                return Spot(names.index(key[1:]), count)
        elif not key.startswith("$") and key not in action.produces and action.produces and fixed is None:
            fixed = Spot(None, count, key)
    return fixed
