"""Domains: the robot's persona, actions (typed parameters and effects), items and known tasks.

A domain is a folder holding ``domain.yaml`` (see ``schemas/domain.schema.json``). Loading runs the usual
phases: ``read`` (positions), ``validate`` (JSON Schema), ``check_domain`` (what a schema cannot check:
references between sections, bounds, every known task's steps) and only then builds the frozen model.

Nothing here knows about any particular domain.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, NamedTuple

from .errors import ConfigError, ConfigErrors, did_you_mean
from .resources import domains_dir
from .schema import validate
from .source import Document, pointer_join, read

DOMAIN_FILE = "domain.yaml"
DEFAULT_MAX_QUANTITY = 10
DEFAULT_MAX_STEPS = 30

_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_INT = re.compile(r"[+-]?\d+")
_DECIMAL = re.compile(r"[+-]?(\d+\.\d*|\.\d+)")
_CALL = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*\((.*)\)\s*", re.DOTALL)
PLACEHOLDER = re.compile(r"\$\{([a-z][a-z0-9_]*)\}")  # `${param}` in an item name such as `${drink}_cup`
_PARAM_REF = re.compile(r"\$([a-z][a-z0-9_]*)")

Arg = int | float | str


# --------------------------------------------------------------------------------------------------
# Calls


def parse_call(text: str) -> tuple[str, list[Arg]]:
    """Parse one call such as ``put_on(cup_of_x, 1)`` into ``(name, args)``.

    Arguments are whole numbers (-> ``int``), decimal numbers (-> ``float``, so that a checker can say
    "must be a whole number") or names (``[A-Za-z_][A-Za-z0-9_]*`` -> ``str``). Anything else -- a missing
    parenthesis, text after the call, an empty argument, quotes, spaces inside a name -- raises
    ``ValueError`` saying what is wrong.
    """
    if not isinstance(text, str):
        raise ValueError(f"expected a call written as text, got {text!r}")
    match = _CALL.fullmatch(text)
    if match is None:
        raise ValueError(_why_not_a_call(text))
    name, inner = match.groups()
    first = min((inner.find(c) for c in "()" if c in inner), default=-1)
    if first >= 0:
        if inner[first] == "(":
            raise ValueError("unexpected '(' inside the arguments")
        rest = text[text.index(")") + 1:].strip()
        raise ValueError(f"unexpected text after ')': {rest!r}")
    if not inner.strip():
        return name, []
    args: list[Arg] = []
    for index, piece in enumerate(inner.split(","), 1):
        piece = piece.strip()
        if not piece:
            raise ValueError(f"argument {index} is empty")
        if _INT.fullmatch(piece):
            args.append(int(piece))
        elif _DECIMAL.fullmatch(piece):
            args.append(float(piece))
        elif _NAME.fullmatch(piece):
            args.append(piece)
        else:
            raise ValueError(f"argument {index} {piece!r} is not a number or a name")
    return name, args


def _why_not_a_call(text: str) -> str:
    stripped = text.strip()
    if not stripped:
        return "the step is empty"
    head = stripped.split("(", 1)[0].strip()
    if not _NAME.fullmatch(head):
        return f"{head!r} is not an action name"
    if "(" not in stripped:
        return f"missing '(' after {head!r}"
    if ")" not in stripped:
        return "missing ')'"
    return f"unexpected text after ')': {stripped[stripped.rindex(')') + 1:].strip()!r}"


class Problem(NamedTuple):
    """One thing wrong with a call: the message and a hint (possibly empty)."""

    message: str
    hint: str = ""


# --------------------------------------------------------------------------------------------------
# The model


@dataclass(frozen=True)
class Persona:
    name: str
    role: str
    greeting: str


@dataclass(frozen=True)
class Limits:
    max_quantity: int = DEFAULT_MAX_QUANTITY
    max_steps: int = DEFAULT_MAX_STEPS


@dataclass(frozen=True)
class Item:
    name: str
    kind: str
    description: str
    synonyms: tuple[str, ...] = ()
    stock: int = 0


@dataclass(frozen=True)
class Param:
    name: str
    type: str  # "number" or "item"
    min: int | None = None
    max: int | None = None
    kinds: tuple[str, ...] = ()
    one_of: tuple[str, ...] = ()
    description: str = ""

    def describe(self) -> str:
        """The type as shown in signatures: ``number 1..6``, ``item``, ``item of kind a|b``, ``one of x|y``."""
        if self.type == "number":
            return f"number {self.min}..{self.max}"
        if self.one_of:
            return "one of " + "|".join(self.one_of)
        if self.kinds:
            return "item of kind " + "|".join(self.kinds)
        return "item"


Effects = Mapping[str, int | str]


@dataclass(frozen=True)
class Action:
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
        return ", ".join(f"{p.name}: {p.describe()}" for p in self.params)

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
    text: str
    action: str
    args: tuple[Arg, ...]
    pointer: str


@dataclass(frozen=True)
class Task:
    id: str
    title: str
    aliases: tuple[str, ...]
    description: str
    steps: tuple[Step, ...]


@dataclass(frozen=True, eq=False)
class Domain:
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

    # -- lookups --------------------------------------------------------------------------------

    def lookup_item(self, word: str) -> Item | None:
        """The item called ``word``: its name, its name with spaces, or one of its synonyms."""
        if word in self.items:
            return self.items[word]
        name = _synonym_index(self.items.values()).get(_norm(word))
        return self.items[name] if name else None

    def find_task(self, text: str) -> Task | None:
        """The task whose id, title or alias is ``text`` (case and spacing ignored)."""
        wanted = _norm(text)
        for task in self.tasks.values():
            if wanted in {_norm(task.id), _norm(task.title), *map(_norm, task.aliases)}:
                return task
        return None

    def check_call(self, text: str) -> list[Problem]:
        """What is wrong with one call (parse, action, argument count, types, bounds, items, kinds)."""
        return _check_call(text, self.actions, self.items)[2]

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
            "tasks": [{"id": t.id, "title": t.title, "description": t.description,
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


def _norm(text: str) -> str:
    return " ".join(str(text).replace("_", " ").lower().split())


def _synonym_index(items: Iterable[Item]) -> dict[str, str]:
    index: dict[str, str] = {}
    for item in items:
        index.setdefault(_norm(item.name), item.name)
        for word in item.synonyms:
            index.setdefault(_norm(word), item.name)
    return index


# --------------------------------------------------------------------------------------------------
# Checking a call against (possibly provisional) actions and items


def _check_call(text: Any, actions: Mapping[str, Action | None], items: Mapping[str, Item]
                ) -> tuple[str | None, list[Arg], list[Problem]]:
    """Parse and check one call. An action mapped to ``None`` is known but malformed: not checked."""
    try:
        name, args = parse_call(text)
    except ValueError as exc:
        return None, [], [Problem(f"cannot parse {text!r}: {exc}",
                                  "write each step as a call: action(arg, arg)")]
    if name not in actions:
        return name, args, [Problem(f"unknown action {name!r}", did_you_mean(name, actions))]
    action = actions[name]
    if action is None:
        return name, args, []
    if len(args) != len(action.params):
        count = len(action.params)
        if count == 0:
            takes = "takes no arguments"
        else:
            takes = f"takes {count} argument{'s' if count != 1 else ''} ({action.params_text})"
        return name, args, [Problem(f"{name} {takes}, got {len(args)}")]
    problems = [p for param, arg in zip(action.params, args)
                if (p := _check_arg(name, param, arg, items)) is not None]
    return name, args, problems


def _check_arg(action: str, param: Param, arg: Arg, items: Mapping[str, Item]) -> Problem | None:
    where = f"{action}: {param.name}"
    if param.type == "number":
        if isinstance(arg, str):
            return Problem(f"{where} must be a number, got {arg!r}")
        if isinstance(arg, float):
            return Problem(f"{where} must be a whole number, got {arg}", _bounds_hint(param))
        if (param.min is not None and arg < param.min) or (param.max is not None and arg > param.max):
            return Problem(f"{where} must be between {param.min} and {param.max}, got {arg}")
        return None
    if not isinstance(arg, str):
        return Problem(f"{where} must be an item, got {arg}")
    if arg not in items:
        named = _synonym_index(items.values()).get(_norm(arg))
        hint = f"did you mean '{named}'?" if named else did_you_mean(arg, items)
        return Problem(f"unknown item {arg!r}", hint)
    if param.one_of and arg not in param.one_of:
        return Problem(f"{where} must be one of {or_list(param.one_of)}, got {arg!r}",
                       _close(arg, param.one_of))
    kind = items[arg].kind
    if param.kinds and kind is not None and kind not in param.kinds:
        allowed = [i.name for i in items.values() if i.kind in param.kinds]
        return Problem(f"{where} must be an item of kind {or_list(param.kinds)}, got {arg!r} ({kind})",
                       _close(arg, allowed))
    return None


def _bounds_hint(param: Param) -> str:
    if param.min is None or param.max is None:
        return ""
    return f"use a whole number from {param.min} to {param.max}"


def _close(word: str, choices: Iterable[str]) -> str:
    hint = did_you_mean(word, choices)
    return hint if hint.startswith("did you mean") else ""


def or_list(words: Iterable[str]) -> str:
    """``a, b or c``: the words as a choice in a message."""
    words = list(words)
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " or " + words[-1]


# --------------------------------------------------------------------------------------------------
# Building the model from plain data (tolerant: malformed parts become None and are not checked)


def _mapping(value: Any) -> dict:
    return value if isinstance(value, dict) else {}


def _strings(value: Any) -> tuple[str, ...]:
    return tuple(v for v in value if isinstance(v, str)) if isinstance(value, list) else ()


def _build_item(name: str, raw: Any) -> Item:
    raw = _mapping(raw)
    kind = raw.get("kind") if isinstance(raw.get("kind"), str) else None
    stock = raw.get("stock", 0)
    return Item(name, kind, str(raw.get("description", "")), _strings(raw.get("synonyms")),
                stock if isinstance(stock, int) and not isinstance(stock, bool) else 0)


def _int_or_none(value: Any) -> int | None:
    return value if isinstance(value, int) and not isinstance(value, bool) else None


def _build_param(raw: Any) -> Param | None:
    if not isinstance(raw, dict) or not isinstance(raw.get("name"), str):
        return None
    if raw.get("type") not in ("number", "item"):
        return None
    return Param(raw["name"], raw["type"], _int_or_none(raw.get("min")), _int_or_none(raw.get("max")),
                 _strings(raw.get("kinds")), _strings(raw.get("one_of")),
                 str(raw.get("description", "")))


def _build_action(name: str, raw: Any) -> Action | None:
    if not isinstance(raw, dict):
        return None
    raw_params = raw.get("params", [])
    if not isinstance(raw_params, list):
        return None
    params = [_build_param(p) for p in raw_params]
    if any(p is None for p in params):
        return None
    return Action(name, str(raw.get("description", "")), tuple(params),
                  dict(_mapping(raw.get("consumes"))), dict(_mapping(raw.get("produces"))))


def _limits(data: dict) -> Limits:
    raw = _mapping(data.get("limits"))
    quantity = _int_or_none(raw.get("max_quantity"))
    steps = _int_or_none(raw.get("max_steps"))
    return Limits(DEFAULT_MAX_QUANTITY if quantity is None else quantity,
                  DEFAULT_MAX_STEPS if steps is None else steps)


# --------------------------------------------------------------------------------------------------
# Semantic checks


def check_domain(doc: Document) -> list[ConfigError]:
    """Everything the schema cannot check, each error positioned and with a hint where one helps.

    Safe to run on data that failed the schema: malformed parts are skipped, not reported twice.
    """
    data = doc.data
    if not isinstance(data, dict):
        return []
    errors: list[ConfigError] = []
    kinds = _mapping(data.get("item_kinds"))
    raw_items = _mapping(data.get("items"))
    items = {name: _build_item(name, raw) for name, raw in raw_items.items()}
    raw_actions = _mapping(data.get("actions"))
    actions = {name: _build_action(name, raw) for name, raw in raw_actions.items()}
    limits = _limits(data)

    errors += _check_items(doc, raw_items, items, kinds)
    unsound = {name for name, raw in raw_items.items() if not _sound_stock(raw)}
    for name, raw in raw_actions.items():
        found = _check_action(doc, pointer_join("/actions", name), raw, items, kinds, limits)
        errors += found
        if found or actions[name] is None or not _sound_effects(actions[name]):
            unsound.add(name)

    end_with: list[str] = []
    raw_end = _mapping(data.get("plans")).get("end_with")
    if isinstance(raw_end, list):
        for index, action in enumerate(raw_end):
            if not isinstance(action, str):
                continue
            if action in actions:
                end_with.append(action)
            else:
                errors.append(doc.error(f"/plans/end_with/{index}", f"unknown action {action!r}",
                                        did_you_mean(action, actions)))
        if len(end_with) != len(raw_end):
            end_with = []  # do not judge tasks' endings against a broken rule
    use_up = _mapping(data.get("plans")).get("use_up")
    for index, kind in enumerate(use_up if isinstance(use_up, list) else []):
        if isinstance(kind, str) and kind not in kinds:
            errors.append(doc.error(f"/plans/use_up/{index}", f"unknown item kind {kind!r}",
                                    did_you_mean(kind, kinds)))

    # Steps are checked against what is left once the errors above are set aside, so that one mistake
    # in an action or an item is not reported again at every step that uses it.
    usable_items = {name: item if item.kind in kinds else replace(item, kind=None)
                    for name, item in items.items()}
    usable_actions = {name: _usable(action, kinds, items) for name, action in actions.items()}
    known_use_up = tuple(kind for kind in _strings(use_up) if kind in kinds)
    simulate = Simulation(usable_actions, usable_items, known_use_up, unsound)
    errors += _check_tasks(doc, _mapping(data.get("tasks")), usable_actions, usable_items, limits,
                           end_with, simulate)
    return errors


@dataclass(frozen=True)
class Simulation:
    """What a known task is simulated against at load time; ``unsound`` names the items and actions whose
    data is wrong (already reported), so that tasks using them are not simulated at all."""

    actions: Mapping[str, Action | None]
    items: Mapping[str, Item]
    use_up: tuple[str, ...]
    unsound: set[str]

    def errors(self, doc: Document, base: str, texts: list[str]) -> list[ConfigError]:
        calls = [parse_call(text) for text in texts]
        if any(name in self.unsound or any(i in self.unsound for i in self._items(name, args))
               for name, args in calls):
            return []
        from .simulation import flow_problems

        problems = flow_problems(texts, [(self.actions[n], a) for n, a in calls], self.actions, self.items,
                                 self.use_up)
        return [doc.error(f"{base}/steps/{p.step - 1}", p.message, p.hint) for p in problems]

    def _items(self, name: str, args: list[Arg]) -> set[str]:
        consumes, produces = self.actions[name].bind(args)
        return set(consumes) | set(produces)


def _sound_stock(raw: Any) -> bool:
    stock = _mapping(raw).get("stock", 0)
    return isinstance(stock, int) and not isinstance(stock, bool) and stock >= 0


def _sound_effects(action: Action) -> bool:
    """Every effect quantity is a whole number of at least 1 or names a number parameter."""
    numbers = {p.name for p in action.params if p.type == "number"}
    return all((isinstance(q, int) and not isinstance(q, bool) and q >= 1)
               or (isinstance(q, str) and q.startswith("$") and q[1:] in numbers)
               for effects in (action.consumes, action.produces) for q in effects.values())


def _usable(action: Action | None, kinds: Mapping[str, str], items: Mapping[str, Item]
            ) -> Action | None:
    """``action`` without the restrictions that are themselves wrong (already reported)."""
    if action is None:
        return None
    params = []
    for param in action.params:
        if any(kind not in kinds for kind in param.kinds):
            param = replace(param, kinds=())
        if any(item not in items for item in param.one_of):
            param = replace(param, one_of=())
        if param.min is not None and param.max is not None and param.min > param.max:
            param = replace(param, min=None, max=None)
        params.append(param)
    return replace(action, params=tuple(params))


def _check_items(doc: Document, raw_items: dict, items: dict[str, Item], kinds: dict
                 ) -> list[ConfigError]:
    errors = []
    owners = {_norm(name): name for name in items}
    for name, item in items.items():
        base = pointer_join("/items", name)
        if item.kind is not None and item.kind not in kinds:
            errors.append(doc.error(f"{base}/kind", f"unknown item kind {item.kind!r}",
                                    did_you_mean(item.kind, kinds)))
        errors += _claim_words(doc, f"{base}/synonyms", _mapping(raw_items.get(name)).get("synonyms"), name, owners,
                               "synonym {word!r} already names item {owner!r}", "a word may name only one item")
    return errors


def _claim_words(doc: Document, pointer: str, words: Any, claimant: str, owners: dict[str, str],
                 message: str, hint: str) -> list[ConfigError]:
    """Claim each word for ``claimant``; a word another owner already has is an error at its position."""
    errors = []
    for index, word in enumerate(words if isinstance(words, list) else []):
        if not isinstance(word, str):
            continue
        owner = owners.setdefault(_norm(word), claimant)
        if owner != claimant:
            errors.append(doc.error(f"{pointer}/{index}", message.format(word=word, owner=owner), hint))
    return errors


def allowed_items(param: Param, items: Mapping[str, Item]) -> list[str]:
    """The items an item parameter accepts: its ``one_of`` list, else the items of its ``kinds``, else every item."""
    if param.one_of:
        return [name for name in param.one_of if name in items]
    if param.kinds:
        return [name for name, item in items.items() if item.kind in param.kinds]
    return list(items)


def _check_action(doc: Document, base: str, raw: Any, items: dict[str, Item], kinds: dict,
                  limits: Limits) -> list[ConfigError]:
    if not isinstance(raw, dict):
        return []
    errors = []
    params: dict[str, Param] = {}
    opaque: set[str] = set()  # parameters too malformed to check (the schema reports them)
    raw_params = raw.get("params", [])
    for index, raw_param in enumerate(raw_params if isinstance(raw_params, list) else []):
        param = _build_param(raw_param)
        if param is None:
            if isinstance(raw_param, dict) and isinstance(raw_param.get("name"), str):
                opaque.add(raw_param["name"])
            continue
        where = f"{base}/params/{index}"
        if param.name in params:
            errors.append(doc.error(f"{where}/name", f"duplicate parameter {param.name!r}",
                                    "give each parameter its own name"))
        params.setdefault(param.name, param)
        errors += _check_param(doc, where, raw_param, param, items, kinds, limits)

    for section in ("consumes", "produces"):
        effects = raw.get(section)
        for key, quantity in (effects.items() if isinstance(effects, dict) else []):
            where = pointer_join(f"{base}/{section}", key)
            errors += _check_effect(doc, where, str(key), quantity, params, opaque, items)
    return errors


def _check_param(doc: Document, where: str, raw: dict, param: Param, items: dict[str, Item],
                 kinds: dict, limits: Limits) -> list[ConfigError]:
    errors = []
    if param.type == "number":
        for key in ("kinds", "one_of"):
            if key in raw:
                errors.append(doc.error(f"{where}/{key}", f"'{key}' applies only to item parameters",
                                        "remove it", key=True))
        if param.min is not None and param.max is not None and param.min > param.max:
            errors.append(doc.error(f"{where}/min", f"min {param.min} is greater than max {param.max}",
                                    "swap them"))
        if param.max is not None and param.max > limits.max_quantity:
            errors.append(doc.error(f"{where}/max",
                                    f"max {param.max} exceeds limits.max_quantity ({limits.max_quantity})",
                                    "lower max or raise limits.max_quantity"))
        return errors
    for key in ("min", "max"):
        if key in raw:
            errors.append(doc.error(f"{where}/{key}", f"'{key}' applies only to number parameters",
                                    "remove it", key=True))
    if "kinds" in raw and "one_of" in raw:
        errors.append(doc.error(f"{where}/one_of", "give either 'kinds' or 'one_of', not both",
                                "one_of lists the items themselves", key=True))
    for key, known, what in (("kinds", kinds, "item kind"), ("one_of", items, "item")):
        values = raw.get(key)
        for index, value in enumerate(values if isinstance(values, list) else []):
            if isinstance(value, str) and value not in known:
                errors.append(doc.error(f"{where}/{key}/{index}", f"unknown {what} {value!r}",
                                        did_you_mean(value, known)))
    return errors


def _check_effect(doc: Document, where: str, key: str, quantity: Any, params: dict[str, Param],
                  opaque: set[str], items: dict[str, Item]) -> list[ConfigError]:
    errors = []
    refs = [key[1:]] if key.startswith("$") and not key.startswith("${") else PLACEHOLDER.findall(key)
    bad = False
    for ref in refs:
        if ref in opaque:
            bad = True
        elif ref not in params:
            hint = did_you_mean(f"${ref}", [f"${p}" for p, v in params.items() if v.type == "item"])
            errors.append(doc.error(where, f"unknown parameter '${ref}'", hint, key=True))
            bad = True
        elif params[ref].type != "item":
            errors.append(doc.error(where, f"'${ref}' is a number parameter; an effect's key must name "
                                           "an item", "use the parameter as the quantity instead",
                                    key=True))
            bad = True
    if not refs:
        if key not in items:
            errors.append(doc.error(where, f"unknown item {key!r}", did_you_mean(key, items), key=True))
    elif not bad and "${" in key:
        choices = [allowed_items(params[ref], items) for ref in refs]
        for combo in itertools.product(*choices):
            values = dict(zip(refs, combo))
            name = resolve_item_ref(key, values)
            if name not in items:
                given = ", ".join(f"{r} is {v!r}" for r, v in values.items())
                errors.append(doc.error(where, f"{key!r} names unknown item {name!r} when {given}",
                                        "restrict the parameter with one_of or kinds, or add the item",
                                        key=True))
                break

    if isinstance(quantity, str) and quantity.startswith("$"):
        ref = quantity[1:]
        if ref in opaque:
            pass
        elif ref not in params:
            hint = did_you_mean(quantity, [f"${p}" for p, v in params.items() if v.type == "number"])
            errors.append(doc.error(where, f"unknown parameter {quantity!r}", hint))
        elif params[ref].type != "number":
            errors.append(doc.error(where, f"{quantity!r} is an item parameter; a quantity must be a "
                                           "number or a number parameter"))
    return errors


def _check_tasks(doc: Document, tasks: dict, actions: dict[str, Action | None],
                 items: dict[str, Item], limits: Limits, end_with: list[str],
                 simulate: Simulation) -> list[ConfigError]:
    errors = []
    owners: dict[str, str] = {}
    for task_id, raw in tasks.items():
        title = _mapping(raw).get("title")
        if isinstance(title, str):
            owner = owners.setdefault(_norm(title), task_id)
            if owner != task_id:
                errors.append(doc.error(pointer_join(pointer_join("/tasks", task_id), "title"),
                                        f"title {title!r} is already used by task {owner!r}",
                                        "each task needs its own title"))
    for task_id, raw in tasks.items():
        if not isinstance(raw, dict):
            continue
        base = pointer_join("/tasks", task_id)
        errors += _claim_words(doc, f"{base}/aliases", raw.get("aliases"), task_id, owners,
                               "alias {word!r} is already used by task {owner!r}", "an alias may name only one task")
        steps = raw.get("steps")
        if not isinstance(steps, list):
            continue
        if not steps:
            errors.append(doc.error(f"{base}/steps", f"task {task_id!r} has no steps",
                                    "add the calls that perform it"))
            continue
        if len(steps) > limits.max_steps:
            errors.append(doc.error(f"{base}/steps",
                                    f"task {task_id!r} has {len(steps)} steps; limits.max_steps is "
                                    f"{limits.max_steps}", "shorten it or raise limits.max_steps"))
        last = None
        clean = True
        for index, text in enumerate(steps):
            if not isinstance(text, str):
                clean = False
                continue
            name, _, problems = _check_call(text, actions, items)
            last = name
            clean = clean and not problems and actions.get(name) is not None
            for problem in problems:
                errors.append(doc.error(f"{base}/steps/{index}", problem.message, problem.hint))
        if end_with and isinstance(steps[-1], str) and last in actions and last not in end_with:
            errors.append(doc.error(f"{base}/steps/{len(steps) - 1}",
                                    f"a task must end with {or_list(end_with)}, not {last!r}",
                                    "add a final step calling " + or_list(end_with)))
        if clean:
            errors += simulate.errors(doc, base, steps)
    return errors


# --------------------------------------------------------------------------------------------------
# Files and loading


def _domain_file(path: str | Path) -> Path:
    path = Path(path)
    return path / DOMAIN_FILE if path.is_dir() else path


def _load(path: str | Path) -> tuple[Document | None, list[ConfigError]]:
    try:
        doc = read(_domain_file(path))
    except ConfigErrors as exc:
        return None, list(exc.errors)
    if not isinstance(doc.data, dict) or "domain" not in doc.data:  # not a domain: show nothing of it
        return doc, [doc.error("", "not a domain file: it has no top-level 'domain' key",
                               "a domain file starts with `domain: NAME`")]
    return doc, check_document(doc)


def check_document(doc: Document) -> list[ConfigError]:
    """Every error in a domain document already read: schema, then semantic checks."""
    errors = validate(doc, "domain") + check_domain(doc)
    return sorted(set(errors), key=ConfigError.sort_key)


def check_file(path: str | Path) -> list[ConfigError]:
    """Every error in a domain file (or folder): read, schema, semantic checks. Never raises for them."""
    return _load(path)[1]


def load_domain(path: str | Path) -> Domain:
    """Load a domain from a ``domain.yaml``, a folder holding one, or a shipped domain's name.

    Raises ``ConfigErrors`` with every problem found.
    """
    doc, errors = _load(resolve_domain(path))
    if errors or doc is None:
        raise ConfigErrors(errors)
    return _build(doc)


def _build(doc: Document) -> Domain:
    data = doc.data
    persona = data["persona"]
    items = {name: _build_item(name, raw) for name, raw in data["items"].items()}
    actions = {name: _build_action(name, raw) for name, raw in data["actions"].items()}
    tasks = {}
    for task_id, raw in data["tasks"].items():
        base = pointer_join("/tasks", task_id)
        steps = []
        for index, text in enumerate(raw["steps"]):
            name, args = parse_call(text)
            steps.append(Step(text, name, tuple(args), f"{base}/steps/{index}"))
        tasks[task_id] = Task(task_id, raw["title"], tuple(raw.get("aliases", ())), raw["description"],
                              tuple(steps))
    return Domain(
        name=data["domain"],
        title=data["title"],
        persona=Persona(persona["name"], persona["role"], persona["greeting"]),
        limits=_limits(data),
        plan_end=tuple(_mapping(data.get("plans")).get("end_with", ())),
        plan_use_up=tuple(_mapping(data.get("plans")).get("use_up", ())),
        vague_words=tuple(data.get("vague_words", ())),
        item_kinds=dict(data["item_kinds"]),
        items=items,
        actions=actions,
        tasks=tasks,
        path=doc.path,
    )


DOMAIN_PATH_VAR = "BT_ACTION_DOMAIN_PATH"
DOMAIN_ENTRY_POINTS = "bt_action.domains"


class FoundDomain(NamedTuple):
    """A domain that a name selects: its ``domain.yaml`` and where it was found."""

    path: Path
    source: str  # "path" ($BT_ACTION_DOMAIN_PATH), "package" (an entry point) or "shipped"


def find_domains() -> dict[str, FoundDomain]:
    """Every domain a name can select, sorted by name. The first place that has a name wins it:

    1. ``path``: the folders listed in ``$BT_ACTION_DOMAIN_PATH`` (separated like ``PATH``: ':' on POSIX),
       in order; each sub-folder holding ``domain.yaml`` is a domain named after the sub-folder;
    2. ``package``: the entry points of group ``bt_action.domains`` of installed distributions, named after
       the entry point. Its value is a module or package whose folder holds ``domain.yaml``
       (``warehouse = "my_robots.warehouse"``), or a callable returning the path of a domain folder or of a
       ``domain.yaml`` (``warehouse = "my_robots:warehouse_path"``). One that fails to load, or names no
       ``domain.yaml``, is skipped with a warning;
    3. ``shipped``: bt-action's own ``domains/``.

    So a folder on the path can stand in for a shipped domain of the same name.
    """
    import os

    found: dict[str, FoundDomain] = {}
    roots = [Path(f) for f in os.environ.get(DOMAIN_PATH_VAR, "").split(os.pathsep) if f]
    for source, domains in [*(("path", _domain_folders(root)) for root in roots),
                            ("package", _entry_point_domains()), ("shipped", _domain_folders(domains_dir()))]:
        for name, path in domains:
            found.setdefault(name, FoundDomain(path, source))
    return dict(sorted(found.items()))


def _domain_folders(root: Path) -> list[tuple[str, Path]]:
    if not root.is_dir():
        return []
    return [(d.name, d / DOMAIN_FILE) for d in sorted(root.iterdir()) if (d / DOMAIN_FILE).is_file()]


def _entry_point_domains() -> list[tuple[str, Path]]:
    import warnings
    from importlib.metadata import entry_points
    from types import ModuleType

    found = []
    for point in entry_points(group=DOMAIN_ENTRY_POINTS):
        where = f"entry point {point.name} = {point.value!r} ({DOMAIN_ENTRY_POINTS})"
        try:
            target = point.load()
            if isinstance(target, ModuleType):
                path = Path(target.__file__).parent if target.__file__ else Path(next(iter(target.__path__)))
            else:
                path = Path(target())
        except Exception as exc:  # a broken plug-in must not hide the other domains
            warnings.warn(f"{where}: skipped, it failed to load: {exc}", stacklevel=2)
            continue
        if _domain_file(path).is_file():
            found.append((point.name, _domain_file(path)))
        else:
            warnings.warn(f"{where}: skipped, {path} holds no {DOMAIN_FILE}", stacklevel=2)
    return found


def available_domains() -> dict[str, Path]:
    """Every domain a name can select (see ``find_domains``): name -> path of its ``domain.yaml``."""
    return {name: found.path for name, found in find_domains().items()}


def resolve_domain(name_or_path: str | Path) -> Path:
    """The ``domain.yaml`` meant by a domain's name (see ``find_domains``), a folder holding one, or a file."""
    text = str(name_or_path)
    if isinstance(name_or_path, str) and _NAME.fullmatch(text) and (known := available_domains().get(text)):
        return known
    path = Path(name_or_path)
    if path.is_file():
        return path
    if path.is_dir():
        if (path / DOMAIN_FILE).is_file():
            return path / DOMAIN_FILE
        raise ConfigErrors([ConfigError(text, 0, 0, "", f"folder has no {DOMAIN_FILE}",
                                        "a domain folder holds domain.yaml")])
    names = available_domains()
    listing = ", ".join(names) or "none"
    close = _close(text, names)
    hint = (close + " " if close else "") + f"known domains: {listing}; or give a path to a domain folder"
    raise ConfigErrors([ConfigError(text, 0, 0, "", f"unknown domain {text!r} (no such known domain, "
                                                    "folder or file)", hint)])
