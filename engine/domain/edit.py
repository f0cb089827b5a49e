"""The intended edit of a known task: what catalogue grounding extracts, the LLM may propose, and the
planner applies. One shape for all three, so each can be tested against the others."""

from __future__ import annotations

import builtins
from dataclasses import dataclass, field
from typing import Any

ALL = "*"  # the key of ``scale`` that scales the whole task ("double it", "half portion")


@dataclass(frozen=True)
class Edit:
    """Change a known task.

    Attributes:
        base_task: id of the known task to start from.
        remove: items to leave out ("without X", "no X", "plain").
        add: items to add, one unit each unless ``set`` says how many ("add X", "with an X").
        swap: (old, new) pairs ("swap X for Y", "Y instead of X").
        scale: item -> factor (2 = double/extra, 0.5 = half); ``"*"`` scales every quantity of the task.
        set: item -> exact quantity ("three X").
        then: known tasks to do after it, as they are ("X and then Y", "an X and a Y").
    """

    base_task: str
    remove: tuple[str, ...] = ()
    add: tuple[str, ...] = ()
    swap: tuple[tuple[str, str], ...] = ()
    scale: dict[str, float] = field(default_factory=dict, hash=False)
    set: dict[str, int] = field(default_factory=dict, hash=False)
    then: tuple[str, ...] = ()

    @property
    def is_empty(self) -> bool:
        """Whether the edit asks for no change at all."""
        return not (self.remove or self.add or self.swap or self.scale or self.set or self.then)

    def items(self) -> builtins.set[str]:  # the field ``set`` shadows the builtin in the class body
        """Every item the edit names (``*`` excluded)."""
        named = {*self.remove, *self.add, *self.scale, *self.set}
        for old, new in self.swap:
            named |= {old, new}
        return named - {ALL}

    def revised_by(self, later: Edit) -> Edit:
        """This edit with a later one of the same task on top ("yes, but without the X too"): what the later
        one adds back is no longer left out, its swaps, scales and counts replace this one's for the same
        item, and what it leaves out is dropped from this one's additions."""
        remove = [i for i in self.remove if i not in later.add and i not in dict(later.swap).values()]
        add = [i for i in self.add if i not in later.remove] + [i for i in later.add if i not in self.remove]
        swap = [(o, n) for o, n in self.swap if o not in dict(later.swap) and n not in later.remove]
        return Edit(self.base_task, tuple(dict.fromkeys([*remove, *later.remove])), tuple(dict.fromkeys(add)),
                    (*swap, *later.swap), {**{k: v for k, v in self.scale.items() if k not in later.remove},
                                           **later.scale},
                    {**{k: v for k, v in self.set.items() if k not in later.remove}, **later.set},
                    tuple(dict.fromkeys([*self.then, *later.then])))

    def as_dict(self) -> dict[str, Any]:
        """The JSON shape (``edit_schema``): empty fields left out."""
        out: dict[str, Any] = {"base_task": self.base_task}
        if self.remove:
            out["remove"] = list(self.remove)
        if self.add:
            out["add"] = list(self.add)
        if self.swap:
            out["swap"] = [{"old": old, "new": new} for old, new in self.swap]
        if self.scale:
            out["scale"] = dict(self.scale)
        if self.set:
            out["set"] = dict(self.set)
        if self.then:
            out["then"] = list(self.then)
        return out

    @classmethod
    def from_dict(cls, value: dict[str, Any]) -> Edit:
        """From the JSON shape (already validated against ``edit_schema``)."""
        return cls(str(value["base_task"]), tuple(value.get("remove", ())), tuple(value.get("add", ())),
                   tuple((s["old"], s["new"]) for s in value.get("swap", ())),
                   {k: float(v) for k, v in value.get("scale", {}).items()},
                   {k: int(v) for k, v in value.get("set", {}).items()}, tuple(value.get("then", ())))

    def describe(self, title: str | None = None) -> str:
        """In words, for explanations and traces: ``<task> without X, with Y instead of Z`` (``title``: the
        task's, else its id in words)."""

        def words(name: str) -> str:
            return name.replace("_", " ")

        parts = []
        if self.remove:
            parts.append("without " + ", ".join(map(words, self.remove)))
        for old, new in self.swap:
            parts.append(f"with {words(new)} instead of {words(old)}")
        if self.add:
            parts.append("with added " + ", ".join(map(words, self.add)))
        for item, factor in self.scale.items():
            what = "everything" if item == ALL else words(item)
            parts.append(f"with {'double' if factor == 2 else f'{factor:g} times the'} {what}")
        for item, count in self.set.items():
            parts.append(f"with {count} {words(item)}")
        parts += [f"and then {words(task)}" for task in self.then]
        return (title or words(self.base_task)) + (" " + ", ".join(parts) if parts else "")
