"""What the planner reads from an action's parameters: the arguments a new step may pass, a number's
bounds, and where an action places an item (its item and count parameters)."""

from __future__ import annotations

from collections.abc import Mapping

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


def placer_spot(action: Action) -> tuple[int, int]:
    """``placing`` of an action known to place an item (one of ``Planner.placers``)."""
    spot = placing(action)
    assert spot is not None, action.name
    return spot


def placing(action: Action) -> tuple[int, int] | None:
    """(index of the item parameter, index of the count) when ``action`` uses up ``$item: $count`` and
    makes nothing it did not use (it places the item where the result is assembled)."""
    names = [p.name for p in action.params]
    if not set(action.produces) <= set(action.consumes):
        return None
    for key, quantity in action.consumes.items():
        if (key.startswith("$") and not key.startswith("${") and isinstance(quantity, str)
                and key[1:] in names and quantity[1:] in names):
            item, count = names.index(key[1:]), names.index(quantity[1:])
            if action.params[item].type == "item" and action.params[count].is_count:
                return item, count
    return None
