"""The catalogue as prompts see it (``{{ domain.catalogue }}``, ``domain.tasks``...), bounded whatever its size.

Given the shortlist of one message, the prompt lists those tasks (each by its title and the first sentence
of its description), the actions they use or that use the items named, and the items they use or the
message names, up to :data:`MAX_ACTIONS` and :data:`MAX_ITEMS` lines, saying how many it leaves out. A whole
catalogue within the bounds reads exactly as :meth:`Domain.catalogue` writes it.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

from .model import Domain

MAX_ACTIONS = 40
MAX_ITEMS = 60
DESCRIPTION_WORDS = 24  # a cut shortlist shows each task's first sentence, at most this long


def shown(domain: Domain, task_ids: Sequence[str], named_items: Iterable[str] = ()) -> tuple[list, list]:
    """The actions and items a prompt shows for these tasks, in the domain's order: every one where the tasks
    are the whole catalogue and it is within bounds; else those the tasks use (the items their parameters
    allow and the items named too) and the actions that use or make those items, each cut to its bound."""
    named = {i for i in named_items if i in domain.items}
    if len(task_ids) == len(domain.tasks) and len(domain.actions) <= MAX_ACTIONS and len(domain.items) <= MAX_ITEMS:
        return list(domain.actions.values()), list(domain.items.values())
    used_actions: set[str] = set()
    used_items = set(named)
    for task_id in task_ids:
        task = domain.tasks[task_id]
        used_items.update(task.param_items)
        for step in task.steps:
            used_actions.add(step.action)
            used_items.update(str(a) for a in step.args if str(a) in domain.items)
    for name, action in domain.actions.items():  # what could add or take out an item named
        if named & {*map(str, action.consumes), *map(str, action.produces)} or any(
                p.type == "item" and (named & set(p.one_of) or {domain.items[i].kind for i in named} & set(p.kinds))
                for p in action.params):
            used_actions.add(name)
    actions = [a for a in domain.actions.values() if a.name in used_actions][:MAX_ACTIONS]
    items = [i for i in domain.items.values() if i.name in used_items][:MAX_ITEMS]
    return actions, items


def catalogue_text(domain: Domain, task_ids: Sequence[str], named_items: Iterable[str] = ()) -> str:
    """The catalogue listing of these tasks (numbered in this order) with the actions and items shown."""
    actions, items = shown(domain, task_ids, named_items)
    lines = ["Known tasks:"]
    lines += [f"{n}. {domain.tasks[t].title}: {brief(domain.tasks[t].description)}" for n, t in enumerate(task_ids, 1)]
    if len(task_ids) < len(domain.tasks):
        lines.append(f"(These are the {len(task_ids)} known tasks closest to the request, of "
                     f"{len(domain.tasks)}.)")
    lines += ["", "Actions:"]
    lines += [f"- {a.signature}: {a.description}" for a in actions]
    if len(actions) < len(domain.actions):
        lines.append(f"(and {len(domain.actions) - len(actions)} more actions not needed here)")
    lines += ["", "Items:"]
    lines += [f"- {i.name} ({i.kind})" for i in items]
    if len(items) < len(domain.items):
        lines.append(f"(and {len(domain.items) - len(items)} more items not needed here)")
    return "\n".join(lines)


def brief(text: str, words: int = DESCRIPTION_WORDS) -> str:
    """A task's description as a shortlist shows it: its first sentence, at most ``words`` words."""
    first = text.strip().split(". ")[0].rstrip(".")
    cut = first.split()
    return " ".join(cut[:words]) + (" ..." if len(cut) > words else ".")


def template_view(domain: Domain, base: dict[str, Any], task_ids: Sequence[str], named_items: Iterable[str] = (),
                  listed: int = 12, closest: int = 4) -> dict[str, Any]:
    """``domain`` as templates see it for one message: ``base`` (the whole domain's context) with ``tasks``,
    ``actions``, ``items`` and ``catalogue`` cut to the shortlist, ``closest`` (the tasks whose steps a
    plan-writing prompt lists: every task of a whole catalogue, else the shortlist's first few), ``listed``
    (the titles a reply may list), ``listing`` (them as a reply says them), ``overview`` (the catalogue's
    first titles, in its own order, for "what can you do?") and ``more`` (how many tasks a listing leaves
    out). The whole catalogue within bounds is ``base`` itself."""
    named_items = list(named_items)
    whole = len(task_ids) == len(domain.tasks)
    actions, items = shown(domain, task_ids, named_items)
    if whole and len(actions) == len(domain.actions) and len(items) == len(domain.items):
        view = dict(base)
    else:
        by_id = {t["id"]: t for t in base["tasks"]}
        action_names = {a.name for a in actions}
        item_names = {i.name for i in items}
        view = {**base, "tasks": [by_id[t] for t in task_ids],
                "actions": [a for a in base["actions"] if a["name"] in action_names],
                "items": [i for i in base["items"] if i["name"] in item_names],
                "catalogue": catalogue_text(domain, task_ids, named_items)}
    view["closest"] = view["tasks"] if whole else view["tasks"][:closest]
    view["titles"] = {t.id: t.title for t in domain.tasks.values()}  # every task's, by id (edit.then names any)
    view["listed"] = view["tasks"][:listed]
    view["more"] = len(domain.tasks) - len(view["listed"])
    view["listing"] = listing([t["title"] for t in view["listed"]], view["more"])
    first = list(domain.tasks.values())[:listed]  # what the robot can do, not what this message is like
    view["overview"] = listing([t.title for t in first], len(domain.tasks) - len(first))
    return view


def listing(titles: Sequence[str], more: int) -> str:
    """Task titles as a reply lists them: ``a, b, c``, and how many it leaves out and how to find them."""
    text = ", ".join(titles)
    return text + (f", and {more} more (tell me roughly what you would like and I will find it)" if more else "")
