"""The domain model: the robot's persona, items, actions (typed parameters and effects) and known tasks, as
frozen dataclasses; checking one call against them; building them from plain data.

Nothing here knows about any particular domain.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from ..errors import did_you_mean
from .calls import PLACEHOLDER, Arg, CallProblem, parse_call

DEFAULT_MAX_QUANTITY = 10
DEFAULT_MAX_STEPS = 30


# --------------------------------------------------------------------------------------------------
# The model


@dataclass(frozen=True)
class Persona:
    """Who the robot is: its name, role and greeting."""
    name: str
    role: str
    greeting: str


@dataclass(frozen=True)
class Limits:
    """The largest quantity one call may ask for, and the most steps a plan may have."""
    max_quantity: int = DEFAULT_MAX_QUANTITY
    max_steps: int = DEFAULT_MAX_STEPS


@dataclass(frozen=True)
class Item:
    """Something the robot uses or makes: its kind, description, synonyms and starting stock."""
    name: str
    kind: str | None  # None only while checking a file whose item has no (known) kind
    description: str
    synonyms: tuple[str, ...] = ()
    stock: int = 0


@dataclass(frozen=True)
class Param:
    """A typed action parameter: a number in a range (a count, or a measure with a ``unit``), an item (of some
    kinds, or one of some names), or a choice among named ``values``."""
    name: str
    type: str  # "number", "item" or "choice"
    min: int | None = None
    max: int | None = None
    kinds: tuple[str, ...] = ()
    one_of: tuple[str, ...] = ()
    description: str = ""
    unit: str | None = None  # a number parameter with a unit is a measure (seconds, bar), not a count
    values: tuple[str, ...] = ()  # a choice parameter's named values (front, rear)
    default: Arg | None = None  # a task parameter's value when a request names none (actions have none)

    @property
    def is_count(self) -> bool:
        """A number parameter that counts things (no ``unit``): ``limits.max_quantity`` bounds it, effects may
        use it as a quantity, and the planner scales and splits it."""
        return self.type == "number" and self.unit is None

    def describe(self) -> str:
        """The type as shown in signatures: ``number 1..6``, ``number 5..300 seconds``, ``item``,
        ``item of kind a|b``, ``one of x|y``."""
        if self.type == "number":
            return f"number {self.min}..{self.max}" + (f" {self.unit}" if self.unit else "")
        if self.type == "choice":
            return "choice of " + "|".join(self.values)
        if self.one_of:
            return "one of " + "|".join(self.one_of)
        if self.kinds:
            return "item of kind " + "|".join(self.kinds)
        return "item"


Effects = Mapping[str, int | str]


@dataclass(frozen=True)
class Action:
    """What the robot can do: its typed parameters and the items it consumes and produces."""
    name: str
    description: str
    params: tuple[Param, ...]
    consumes: Effects = field(default_factory=dict, hash=False)
    produces: Effects = field(default_factory=dict, hash=False)

    @property
    def signature(self) -> str:
        """E.g. ``make_item(count: number 1..6)``."""
        return f"{self.name}({self.params_text})"

    @property
    def params_text(self) -> str:
        """The parameters as shown in signatures, e.g. ``count: number 1..6``."""
        return ", ".join(f"{p.name}: {p.describe()}" for p in self.params)

    def net(self, args: Iterable[Arg]) -> dict[str, int]:
        """A call's net change of each item it touches (produced minus consumed)."""
        consumes, produces = self.bind(args)
        return {i: produces.get(i, 0) - consumes.get(i, 0) for i in {*consumes, *produces}}

    def bind(self, args: Iterable[Arg]) -> tuple[dict[str, int], dict[str, int]]:
        """What a call with these (already checked) arguments consumes and produces: item -> quantity.

        ``$param`` keys and ``${param}`` templates become item names, ``$param`` quantities numbers;
        keys that end up naming the same item add up.
        """
        values = {p.name: a for p, a in zip(self.params, args)}
        return _bind(self.consumes, values), _bind(self.produces, values)


def _bind(effects: Effects, values: Mapping[str, Arg]) -> dict[str, int]:
    out: dict[str, int] = {}
    for key, quantity in effects.items():
        item = resolve_item_ref(key, values)
        amount = quantity if isinstance(quantity, int) else int(values[quantity[1:]])
        out[item] = out.get(item, 0) + amount
    return out


def resolve_item_ref(key: str, values: Mapping[str, Arg]) -> str:
    """An effect key (``water``, ``$item``, ``${flavour}_tea``) with parameter values substituted."""
    if key.startswith("$") and not key.startswith("${"):
        return str(values[key[1:]])
    return PLACEHOLDER.sub(lambda m: str(values[m.group(1)]), key)


@dataclass(frozen=True)
class Step:
    """One step of a known task: its text, parsed into the action and its arguments."""
    text: str
    action: str
    args: tuple[Arg, ...]
    pointer: str


@dataclass(frozen=True)
class Task:
    """A known task: its id, title, aliases, description and steps.

    A task with ``params`` writes its steps with ``$name`` (a whole argument) and ``${name}`` (inside an item
    name); ``templates`` keeps them as written, ``allowed`` the values each parameter may take, and ``steps``
    are the steps with every parameter at its ``fallback`` (its default, else its first allowed value), so
    that code which reads ``steps`` sees one concrete plan. ``bind(values)`` gives the steps for others.
    """
    id: str
    title: str
    aliases: tuple[str, ...]
    description: str
    steps: tuple[Step, ...]
    params: tuple[Param, ...] = ()
    templates: tuple[str, ...] = ()  # the steps as written, with `$name`/`${name}` (empty without params)
    allowed: Mapping[str, tuple[Arg, ...]] = field(default_factory=dict, hash=False)

    imperative: bool | None = field(default=None, compare=False)  # decided over the catalogue (mark_doing)

    @property
    def doing(self) -> bool:
        """Whether the title says what to do ("take out the bins") rather than names a thing ("a kite"). Replies
        say "shall I take out the bins?" then, not "would you like the take out the bins?". Decided over the
        domain's catalogue when it is built (``mark_doing``: "bring shampoo" beside "bring a towel"); a task
        outside a domain reads its title alone (``title_says_doing``)."""
        return title_says_doing(self.title) if self.imperative is None else self.imperative

    @property
    def param_items(self) -> tuple[str, ...]:
        """The items the task's item parameters allow: any of them is the task's own, not a change of it."""
        return tuple(dict.fromkeys(str(v) for p in self.params if p.type == "item" for v in self.allowed.get(p.name, ())))

    def param(self, name: str) -> Param | None:
        """The parameter called ``name``, or None."""
        return next((p for p in self.params if p.name == name), None)

    def fallback(self, param: Param) -> Arg | None:
        """The value ``param`` takes when a request names none: its default, else its first allowed value."""
        if param.default is not None:
            return param.default
        values = self.allowed.get(param.name, ())
        return values[0] if values else None

    def open_params(self, values: Mapping[str, Arg]) -> list[Param]:
        """The parameters a request must still name before the task may run: without a value in ``values``,
        without a default, and with more than one allowed value (one is no choice)."""
        return [p for p in self.params if p.name not in values and p.default is None
                and len(self.allowed.get(p.name, ())) > 1]

    def complete(self, values: Mapping[str, Arg] | None = None) -> dict[str, Arg]:
        """Every parameter's value: the one in ``values``, else its ``fallback``."""
        given = dict(values or {})
        out: dict[str, Arg] = {}
        for p in self.params:
            value = given.get(p.name, self.fallback(p))
            if value is not None:
                out[p.name] = value
        return out

    def bound_texts(self, values: Mapping[str, Arg] | None = None) -> list[str]:
        """The step texts with the parameters bound (``values``, the rest at their fallback)."""
        if not self.params:
            return [s.text for s in self.steps]
        full = self.complete(values)
        return [substitute(text, full) for text in self.templates]

    def value_problems(self, values: Mapping[str, Any]) -> list[tuple[str, str, str]]:
        """What is wrong with parameter ``values`` for this task: (parameter, message, hint) for a name it
        does not declare and for a value its parameter does not allow."""
        out = []
        for name, value in values.items():
            if name not in self.allowed:
                out.append((name, f"task {self.id!r} has no parameter {name!r}",
                             did_you_mean(name, self.allowed) if self.allowed else "it has no parameters"))
            elif isinstance(value, bool) or value not in self.allowed[name]:
                shown = [str(v) for v in self.allowed[name]]
                out.append((name, f"{name} of task {self.id!r} must be {or_list(shown[:8])}"
                                  f"{', ...' if len(shown) > 8 else ''}, got {value!r}", close_hint(str(value), shown)))
        return out

    def bind(self, values: Mapping[str, Arg] | None = None) -> tuple[Step, ...]:
        """The concrete steps with the parameters bound (``values``, the rest at their fallback). Raises
        ``ValueError`` naming an unknown parameter or a value that it does not allow."""
        problems = self.value_problems(values or {})
        if problems:
            raise ValueError(problems[0][1])
        if not self.params:
            return self.steps
        steps = []
        for text, step in zip(self.bound_texts(values), self.steps):
            name, args = parse_call(text)
            steps.append(Step(text, name, tuple(args), step.pointer))
        return tuple(steps)


_WHOLE_REF = re.compile(r"\$([a-z][a-z0-9_]*)")


def step_refs(text: str) -> list[str]:
    """The task parameters a step names, as ``$name`` or ``${name}``, in order."""
    return [m.group(1) or m.group(2) for m in re.finditer(r"\$\{([a-z][a-z0-9_]*)\}|\$([a-z][a-z0-9_]*)", text)]


def substitute(text: str, values: Mapping[str, Arg]) -> str:
    """A step written with ``${name}`` and ``$name`` with the values put in (unknown names are left as written)."""
    text = PLACEHOLDER.sub(lambda m: str(values[m.group(1)]) if m.group(1) in values else m.group(0), text)
    return _WHOLE_REF.sub(lambda m: str(values[m.group(1)]) if m.group(1) in values else m.group(0), text)


def param_values(param: Param, items: Mapping[str, Item]) -> tuple[Arg, ...]:
    """Every value a parameter allows: an item parameter's items, a choice's values, a number's range."""
    if param.type == "item":
        return tuple(allowed_items(param, items))
    if param.type == "choice":
        return param.values
    if param.min is None or param.max is None or param.max - param.min > 1000:
        return ()
    return tuple(range(param.min, param.max + 1))


TITLE_VERB_NEXT = {"the", "a", "an", "my", "your", "our", "his", "her", "their", "some", "all", "out", "up", "away",
                   "down", "off", "downstairs", "upstairs", "outside", "inside", "everywhere"}


def title_says_doing(title: str) -> bool:
    """Whether a title alone reads as an imperative: its second word begins the object or ends the verb
    ("take out the bins", "bring a towel"), or it joins two verbs before one ("load and run the dishwasher",
    "open or close the curtains")."""
    words = title.lower().split()
    return len(words) > 1 and words[1] in TITLE_VERB_NEXT or \
        len(words) > 3 and words[1] in ("and", "or") and words[3] in TITLE_VERB_NEXT


def mark_doing(tasks: Mapping[str, Task], actions: Iterable[str]) -> dict[str, Task]:
    """The tasks with ``doing`` decided over the catalogue: a title of several words is an imperative when
    it reads as one alone, or when its first word begins another title that does ("bring shampoo" beside
    "bring a towel") or is the first word of an action's name ("polish_shoes": "polish boots")."""
    verbs = {t.title.lower().split()[0] for t in tasks.values() if title_says_doing(t.title)}
    verbs |= {name.split("_")[0] for name in actions}
    out = {}
    for key, task in tasks.items():
        words = task.title.lower().split()
        doing = title_says_doing(task.title) or len(words) > 1 and words[0] in verbs
        out[key] = task if task.imperative == doing else replace(task, imperative=doing)
    return out


@dataclass(frozen=True, eq=False)
class Domain:
    """A whole domain: persona, limits, item kinds, items, actions and known tasks."""
    name: str
    title: str
    persona: Persona
    limits: Limits
    plan_end: tuple[str, ...]
    item_kinds: Mapping[str, str]
    items: Mapping[str, Item]
    actions: Mapping[str, Action]
    tasks: Mapping[str, Task]
    path: Path | None = None
    plan_use_up: tuple[str, ...] = ()  # item kinds a plan must not leave over (plans.use_up)
    vague_words: tuple[str, ...] = ()  # words for a kind of thing ("snack"): a request naming one is vague

    def __post_init__(self) -> None:
        # each title's ``doing`` is decided once, over the whole catalogue
        object.__setattr__(self, "tasks", mark_doing(self.tasks, self.actions))

    # -- lookups --------------------------------------------------------------------------------

    def lookup_item(self, word: str) -> Item | None:
        """The item called ``word``: its name, its name with spaces, or one of its synonyms."""
        if word in self.items:
            return self.items[word]
        name = synonym_index(self.items.values()).get(name_key(word))
        return self.items[name] if name else None

    def find_task(self, text: str) -> Task | None:
        """The task whose id, title or alias is ``text`` (case and spacing ignored)."""
        wanted = name_key(text)
        for task in self.tasks.values():
            if wanted in {name_key(task.id), name_key(task.title), *map(name_key, task.aliases)}:
                return task
        return None

    def check_call(self, text: str) -> list[CallProblem]:
        """What is wrong with one call (parse, action, argument count, types, bounds, items, kinds)."""
        return check_call(text, self.actions, self.items)[2]

    # -- prompts --------------------------------------------------------------------------------

    def template_context(self) -> dict[str, Any]:
        """What prompt templates see as ``domain``."""
        return {
            "name": self.name,
            "title": self.title,
            "persona": {"name": self.persona.name, "role": self.persona.role,
                        "greeting": self.persona.greeting},
            "limits": {"max_quantity": self.limits.max_quantity, "max_steps": self.limits.max_steps},
            "end_with": list(self.plan_end),
            "item_kinds": dict(self.item_kinds),
            "tasks": [{"id": t.id, "title": t.title, "description": t.description, "doing": t.doing,
                       "aliases": list(t.aliases), "steps": [s.text for s in t.steps]}
                      for t in self.tasks.values()],
            "actions": [{"name": a.name, "signature": a.signature, "description": a.description}
                        for a in self.actions.values()],
            "items": [{"name": i.name, "kind": i.kind, "description": i.description}
                      for i in self.items.values()],
            "catalogue": self.catalogue(),
        }

    def catalogue(self) -> str:
        """A compact, deterministic listing of the tasks, actions and items (a prompt's static prefix)."""
        lines = ["Known tasks:"]
        lines += [f"{n}. {t.title}: {t.description}" for n, t in enumerate(self.tasks.values(), 1)]
        lines += ["", "Actions:"]
        lines += [f"- {a.signature}: {a.description}" for a in self.actions.values()]
        lines += ["", "Items:"]
        lines += [f"- {i.name} ({i.kind})" for i in self.items.values()]
        return "\n".join(lines)


def name_key(text: str) -> str:
    """How the domain compares names (item names and synonyms, task ids, titles and aliases): case,
    underscores and spacing ignored. Grounding tokenises requests with ``engine.grounding.words``."""
    return " ".join(str(text).replace("_", " ").lower().split())


def synonym_index(items: Iterable[Item]) -> dict[str, str]:
    """Normalised name or synonym -> item name, over ``items`` (the first item to claim a word keeps it)."""
    index: dict[str, str] = {}
    for item in items:
        index.setdefault(name_key(item.name), item.name)
        for word in item.synonyms:
            index.setdefault(name_key(word), item.name)
    return index


# --------------------------------------------------------------------------------------------------
# Checking a call against (possibly provisional) actions and items


def check_call(text: Any, actions: Mapping[str, Action | None], items: Mapping[str, Item]
                ) -> tuple[str | None, list[Arg], list[CallProblem]]:
    """Parse and check one call. An action mapped to ``None`` is known but malformed: not checked."""
    try:
        name, args = parse_call(text)
    except ValueError as exc:
        return None, [], [CallProblem(f"cannot parse {text!r}: {exc}",
                                  "write each step as a call: action(arg, arg)")]
    if name not in actions:
        return name, args, [CallProblem(f"unknown action {name!r}", did_you_mean(name, actions))]
    action = actions[name]
    if action is None:
        return name, args, []
    if len(args) != len(action.params):
        count = len(action.params)
        if count == 0:
            takes = "takes no arguments"
        else:
            takes = f"takes {count} argument{'s' if count != 1 else ''} ({action.params_text})"
        return name, args, [CallProblem(f"{name} {takes}, got {len(args)}")]
    problems = [p for param, arg in zip(action.params, args)
                if (p := _check_arg(name, param, arg, items)) is not None]
    return name, args, problems


def _check_arg(action: str, param: Param, arg: Arg, items: Mapping[str, Item]) -> CallProblem | None:
    where = f"{action}: {param.name}"
    if param.type == "number":
        if isinstance(arg, str):
            return CallProblem(f"{where} must be a number, got {arg!r}")
        if isinstance(arg, float):
            return CallProblem(f"{where} must be a whole number, got {arg}", _bounds_hint(param))
        if (param.min is not None and arg < param.min) or (param.max is not None and arg > param.max):
            return CallProblem(f"{where} must be between {param.min} and {param.max}, got {arg}")
        return None
    if param.type == "choice":
        if isinstance(arg, str) and arg in param.values:
            return None
        return CallProblem(f"{where} must be {or_list(param.values)}, got {arg!r}",
                           close_hint(str(arg), param.values))
    if not isinstance(arg, str):
        return CallProblem(f"{where} must be an item, got {arg}")
    if arg not in items:
        named = synonym_index(items.values()).get(name_key(arg))
        hint = f"did you mean '{named}'?" if named else did_you_mean(arg, items)
        return CallProblem(f"unknown item {arg!r}", hint)
    if param.one_of and arg not in param.one_of:
        return CallProblem(f"{where} must be one of {or_list(param.one_of)}, got {arg!r}",
                       close_hint(arg, param.one_of))
    kind = items[arg].kind
    if param.kinds and kind is not None and kind not in param.kinds:
        allowed = [i.name for i in items.values() if i.kind in param.kinds]
        return CallProblem(f"{where} must be an item of kind {or_list(param.kinds)}, got {arg!r} ({kind})",
                       close_hint(arg, allowed))
    return None


def _bounds_hint(param: Param) -> str:
    if param.min is None or param.max is None:
        return ""
    return f"use a whole number from {param.min} to {param.max}"


def close_hint(word: str, choices: Iterable[str]) -> str:
    """A "did you mean" hint for ``word`` among ``choices``, or "" when none is close."""
    hint = did_you_mean(word, choices)
    return hint if hint.startswith("did you mean") else ""


def or_list(words: Iterable[str]) -> str:
    """``a, b or c``: the words as a choice in a message."""
    words = list(words)
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " or " + words[-1]


def allowed_items(param: Param, items: Mapping[str, Item]) -> list[str]:
    """The items an item parameter accepts: its ``one_of`` list, else the items of its ``kinds``, else every item."""
    if param.one_of:
        return [name for name in param.one_of if name in items]
    if param.kinds:
        return [name for name, item in items.items() if item.kind in param.kinds]
    return list(items)



# --------------------------------------------------------------------------------------------------
# Building the model from plain data (tolerant: malformed parts become None and are not checked)


def mapping(value: Any) -> dict:
    """``value`` if it is a dict, else an empty one."""
    return value if isinstance(value, dict) else {}


def strings(value: Any) -> tuple[str, ...]:
    """The strings of ``value`` if it is a list, else none."""
    return tuple(v for v in value if isinstance(v, str)) if isinstance(value, list) else ()


def build_item(name: str, raw: Any) -> Item:
    """The item ``name`` from its raw data, taking defaults for what is missing or mistyped."""
    raw = mapping(raw)
    kind = raw.get("kind") if isinstance(raw.get("kind"), str) else None
    stock = raw.get("stock", 0)
    return Item(name, kind, str(raw.get("description", "")), strings(raw.get("synonyms")),
                stock if isinstance(stock, int) and not isinstance(stock, bool) else 0)


def _int_or_none(value: Any) -> int | None:
    return value if isinstance(value, int) and not isinstance(value, bool) else None


def build_param(raw: Any) -> Param | None:
    """The parameter from its raw data, or None when it has no name or no known type."""
    if not isinstance(raw, dict) or not isinstance(raw.get("name"), str):
        return None
    if raw.get("type") not in ("number", "item", "choice"):
        return None
    return Param(raw["name"], raw["type"], _int_or_none(raw.get("min")), _int_or_none(raw.get("max")),
                 strings(raw.get("kinds")), strings(raw.get("one_of")),
                 str(raw.get("description", "")),
                 raw["unit"] if raw["type"] == "number" and isinstance(raw.get("unit"), str) else None,
                 strings(raw.get("values")) if raw["type"] == "choice" else ())


def build_task_param(raw: Any) -> Param | None:
    """A task parameter from its raw data: an action parameter's shape plus an optional ``default``."""
    param = build_param(raw)
    if param is None:
        return None
    default = raw.get("default")
    if isinstance(default, bool) or not isinstance(default, (int, str)):
        default = None
    return replace(param, default=default)


def build_action(name: str, raw: Any) -> Action | None:
    """The action ``name`` from its raw data, or None when it or a parameter is malformed."""
    if not isinstance(raw, dict):
        return None
    raw_params = raw.get("params", [])
    if not isinstance(raw_params, list):
        return None
    params = [build_param(p) for p in raw_params]
    built = [p for p in params if p is not None]
    if len(built) != len(params):
        return None
    return Action(name, str(raw.get("description", "")), tuple(built),
                  dict(mapping(raw.get("consumes"))), dict(mapping(raw.get("produces"))))


def build_task(task_id: str, raw: dict, items: Mapping[str, Item], base: str) -> Task:
    """The task ``task_id`` from its (checked) raw data: its parameters and allowed values, and its steps
    bound to each parameter's fallback; ``base`` is the task's JSON Pointer (the steps' pointers start there)."""
    params = tuple(p for p in map(build_task_param, raw.get("params") or ()) if p is not None)
    allowed = {p.name: param_values(p, items) for p in params}
    templates = tuple(raw["steps"]) if params else ()
    task = Task(task_id, raw["title"], tuple(raw.get("aliases", ())), raw["description"], (), params, templates,
                allowed)
    steps = []
    for index, text in enumerate(task.bound_texts() if params else raw["steps"]):
        name, args = parse_call(text)
        steps.append(Step(text, name, tuple(args), f"{base}/steps/{index}"))
    return replace(task, steps=tuple(steps))


def limits_of(data: dict) -> Limits:
    """The domain's limits from its raw data, the defaults for what is missing."""
    raw = mapping(data.get("limits"))
    quantity = _int_or_none(raw.get("max_quantity"))
    steps = _int_or_none(raw.get("max_steps"))
    return Limits(DEFAULT_MAX_QUANTITY if quantity is None else quantity,
                  DEFAULT_MAX_STEPS if steps is None else steps)


# --------------------------------------------------------------------------------------------------
# Semantic checks
