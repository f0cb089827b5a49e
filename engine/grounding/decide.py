"""``decide``: the category grounding is sure of (with its task, edit, candidates or reason), or None."""

from __future__ import annotations

from dataclasses import dataclass
from math import ceil
from typing import Any

from ..domain import Domain, Task, resolve_item_ref
from ..edit import ALL, Edit
from .parse import Grounding


@dataclass(frozen=True)
class Decision:
    """What grounding decided: the category and what goes with it."""

    category: str
    task: str | None = None
    edit: Edit | None = None
    candidates: tuple[str, ...] = ()
    reason: str = ""

    def as_dict(self) -> dict[str, Any]:
        return {"category": self.category, "task": self.task, "edit": self.edit.as_dict() if self.edit else None,
                "candidates": list(self.candidates), "reason": self.reason}


def decide(grounding: Grounding, domain: Domain) -> Decision | None:
    """The category grounding is sure of, or None (the LLM nodes decide)."""
    g = grounding
    if g.doubts:
        return None
    over = _over_limit(g, domain)
    if over:
        return Decision("infeasible", reason=over)
    named = list(dict.fromkeys(m.task for m in g.tasks))
    if g.unknown:
        u = g.unknown[0]
        reason = (f"I don't have {u['text']}" if u["slot"] == "edit"
                  else f"I don't know how to {u['verb']} {u.get('phrase') or u['text']}")
        return Decision("infeasible", named[0] if len(named) == 1 else None, reason=reason)
    if g.stray:
        return None
    tasks = named
    if g.option is not None:
        index = g.option - 1 if g.option > 0 else len(g.offered) + g.option
        if not 0 <= index < len(g.offered) or (tasks and tasks != [g.offered[index]]):
            return None
        tasks = [g.offered[index]]
    elif g.offered and not tasks:
        tasks = [t for t in g.offered if t in set(g.partial) | set(g.heads)]
        if len(tasks) > 1:
            return None if g.changes else Decision("ambiguous", candidates=tuple(tasks))
    if len(tasks) > 1:
        same = len({(m.start, m.end) for m in g.tasks}) == 1
        if (same or g.joined in ("or", "either")) and not g.changes:
            return Decision("ambiguous", candidates=tuple(tasks))
        return None
    if tasks:
        edit = _edit(tasks[0], g.changes, domain)
        if edit is None:
            return None
        if edit.is_empty:
            return Decision("clear", tasks[0])
        bound = _edit_over_bounds(edit, domain)
        if bound:
            return Decision("infeasible", tasks[0], edit, reason=bound)
        return Decision("modification", tasks[0], edit)
    if len(g.heads) > 1 and not g.changes and not g.quantities:
        return Decision("ambiguous", candidates=tuple(g.heads))
    return None


def _too_many(value: float, limit: int) -> str:
    return f"{value:g} is more than the {limit} I can make at once"


def _over_limit(g: Grounding, domain: Domain) -> str | None:
    for q in g.quantities:
        if q["value"] > domain.limits.max_quantity:
            return _too_many(q["value"], domain.limits.max_quantity)
        if q["of"] == "item" and q["value"] > (bound := _item_bound(q["ref"], domain)):
            return _too_many(q["value"], bound)
    return None


def _item_bound(item: str, domain: Domain) -> int:
    """The most of ``item`` one call of any action makes or uses (``limits.max_quantity`` if none says)."""
    bounds = []
    for action in domain.actions.values():
        params = {p.name: p for p in action.params}
        for key, quantity in (*action.consumes.items(), *action.produces.items()):
            param = params.get(quantity[1:]) if isinstance(quantity, str) else None
            if param is None or param.max is None:
                continue
            ref = params.get(key[1:]) if key.startswith("$") and not key.startswith("${") else None
            if key == item or (ref is not None and _allows(ref, domain.items[item].kind, item)):
                bounds.append(param.max)
    return max(bounds, default=domain.limits.max_quantity)


def _allows(param, kind: str | None, item: str) -> bool:
    return (item in param.one_of) if param.one_of else (not param.kinds or kind in param.kinds)


def _task_amounts(task: Task, domain: Domain) -> dict[str, int]:
    """How much of each item the task's steps use or make (the largest single amount)."""
    amounts: dict[str, int] = {}
    for step in task.steps:
        consumes, produces = domain.actions[step.action].bind(step.args)
        for item, amount in (*consumes.items(), *produces.items()):
            amounts[item] = max(amounts.get(item, 0), amount)
    return amounts


def _edit(task_id: str, changes: tuple[dict, ...], domain: Domain) -> Edit | None:
    """The edit of ``task_id`` the changes ask for, or None when one makes no sense for that task."""
    present = _task_amounts(domain.tasks[task_id], domain)
    remove, add, swap, scale, counts = [], [], [], {}, {}
    for c in changes:
        op, item = c["op"], c.get("item")
        if op == "remove" and item in present:
            remove.append(item)
        elif op == "swap" and c["old"] in present and c["new"] != c["old"]:
            swap.append((c["old"], c["new"]))
        elif op == "scale" and (item == ALL or item in present):
            scale[item] = c["factor"]
        elif op in ("add", "more") and item in present:
            if c["count"] is not None:
                counts[item] = c["count"] + (present[item] if op == "more" else 0)
            elif op == "more":
                scale[item] = 2.0
        elif op in ("add", "more") and item in domain.items:
            add.append(item)
            if c["count"] and c["count"] > 1:
                counts[item] = c["count"]
        else:
            return None
    return Edit(task_id, tuple(dict.fromkeys(remove)), tuple(dict.fromkeys(add)), tuple(swap), scale, counts)


def _edit_over_bounds(edit: Edit, domain: Domain) -> str | None:
    """A step of the edited task whose number would pass its parameter's bound ("triple ginger")."""
    for step in domain.tasks[edit.base_task].steps:
        action = domain.actions[step.action]
        values = {p.name: a for p, a in zip(action.params, step.args)}
        params = {p.name: p for p in action.params}
        for key, quantity in (*action.consumes.items(), *action.produces.items()):
            if not (isinstance(quantity, str) and params[quantity[1:]].max is not None):
                continue
            item, param = resolve_item_ref(key, values), params[quantity[1:]]
            wanted = edit.set.get(item)
            if wanted is None and item in edit.scale:
                wanted = ceil(values[param.name] * edit.scale[item])
            if wanted is not None and wanted > param.max:
                return _too_many(wanted, param.max)
    return None
