"""A domain document's semantic checks: what its JSON Schema cannot check (references between sections,
bounds, words claimed twice, every known task's steps, simulated), each error positioned, with a hint."""

from __future__ import annotations

import itertools
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, replace
from typing import Any

from ..config.schema import validate
from ..config.source import Document, pointer_join
from ..errors import ConfigError, brief, did_you_mean
from .calls import PLACEHOLDER, Arg, parse_call
from .model import (Action, Item, Limits, Param, allowed_items, build_action, build_item, build_param,
                    build_task_param, check_call, close_hint, limits_of, mapping, name_key, or_list, param_values,
                    resolve_item_ref, step_refs, strings, substitute)


def check_domain(doc: Document) -> list[ConfigError]:
    """Everything the schema cannot check, each error positioned and with a hint where one helps.

    Safe to run on data that failed the schema: malformed parts are skipped, not reported twice.
    """
    data = doc.data
    if not isinstance(data, dict):
        return []
    errors: list[ConfigError] = []
    kinds = mapping(data.get("item_kinds"))
    raw_items = mapping(data.get("items"))
    items = {name: build_item(name, raw) for name, raw in raw_items.items()}
    raw_actions = mapping(data.get("actions"))
    actions = {name: build_action(name, raw) for name, raw in raw_actions.items()}
    limits = limits_of(data)

    errors += _check_items(doc, raw_items, items, kinds)
    unsound = {name for name, raw in raw_items.items() if not _sound_stock(raw)}
    for name, raw in raw_actions.items():
        found = _check_action(doc, pointer_join("/actions", name), raw, items, kinds, limits)
        errors += found
        action = actions[name]
        if found or action is None or not _sound_effects(action):
            unsound.add(name)

    end_with: list[str] = []
    raw_end = mapping(data.get("plans")).get("end_with")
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
    use_up = mapping(data.get("plans")).get("use_up")
    for index, kind in enumerate(use_up if isinstance(use_up, list) else []):
        if isinstance(kind, str) and kind not in kinds:
            errors.append(doc.error(f"/plans/use_up/{index}", f"unknown item kind {kind!r}",
                                    did_you_mean(kind, kinds)))

    # Steps are checked against what is left once the errors above are set aside, so that one mistake
    # in an action or an item is not reported again at every step that uses it.
    usable_items = {name: item if item.kind in kinds else replace(item, kind=None)
                    for name, item in items.items()}
    usable_actions = {name: _usable(action, kinds, items) for name, action in actions.items()}
    known_use_up = tuple(kind for kind in strings(use_up) if kind in kinds)
    simulate = Simulation(usable_actions, usable_items, known_use_up, unsound)
    errors += _check_tasks(doc, mapping(data.get("tasks")), usable_actions, usable_items, limits,
                           end_with, simulate, kinds)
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
        """The flow problems of a task's steps, each at its step; none when a step uses an unsound name."""
        calls = [parse_call(text) for text in texts]
        if any(name in self.unsound or any(i in self.unsound for i in self._items(name, args))
               for name, args in calls):
            return []
        from .simulation import flow_problems

        problems = flow_problems(texts, [(self._action(n), a) for n, a in calls], self.actions, self.items,
                                 self.use_up)
        return [doc.error(f"{base}/steps/{p.step - 1}", p.message, p.hint) for p in problems]

    def _action(self, name: str) -> Action:
        action = self.actions[name]
        assert action is not None, name  # a malformed action (None) is unsound: never simulated
        return action

    def _items(self, name: str, args: list[Arg]) -> set[str]:
        consumes, produces = self._action(name).bind(args)
        return set(consumes) | set(produces)


def _sound_stock(raw: Any) -> bool:
    stock = mapping(raw).get("stock", 0)
    return isinstance(stock, int) and not isinstance(stock, bool) and stock >= 0


def _sound_effects(action: Action) -> bool:
    """Every effect quantity is a whole number of at least 1 or names a number parameter."""
    numbers = {p.name for p in action.params if p.is_count}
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
    owners = {name_key(name): name for name in items}
    for name, item in items.items():
        base = pointer_join("/items", name)
        if item.kind is not None and item.kind not in kinds:
            errors.append(doc.error(f"{base}/kind", f"unknown item kind {item.kind!r}",
                                    did_you_mean(item.kind, kinds)))
        errors += _claim_words(doc, f"{base}/synonyms", mapping(raw_items.get(name)).get("synonyms"), name, owners,
                               "synonym {word!r} already names item {owner!r}", "a word may name only one item")
    return errors


def _claim_words(doc: Document, pointer: str, words: Any, claimant: str, owners: dict[str, str],
                 message: str, hint: str) -> list[ConfigError]:
    """Claim each word for ``claimant``; a word another owner already has is an error at its position."""
    errors = []
    for index, word in enumerate(words if isinstance(words, list) else []):
        if not isinstance(word, str):
            continue
        owner = owners.setdefault(name_key(word), claimant)
        if owner != claimant:
            errors.append(doc.error(f"{pointer}/{index}", message.format(word=word, owner=owner), hint))
    return errors


def _declared(doc: Document, base: str, raw_params: Any, build: Any, params: dict[str, Param],
              errors: list[ConfigError]) -> Iterator[tuple[str, Any, Param | None]]:
    """Each parameter of a ``params:`` list as (its pointer, its raw data, the parameter ``build`` makes of it,
    None when malformed), recording it by name in ``params`` and a duplicate name in ``errors``."""
    for index, raw in enumerate(raw_params if isinstance(raw_params, list) else []):
        param = build(raw)
        where = f"{base}/params/{index}"
        if param is not None:
            if param.name in params:
                errors.append(doc.error(f"{where}/name", f"duplicate parameter {param.name!r}",
                                        "give each parameter its own name"))
            params.setdefault(param.name, param)
        yield where, raw, param


def _check_action(doc: Document, base: str, raw: Any, items: dict[str, Item], kinds: dict,
                  limits: Limits) -> list[ConfigError]:
    if not isinstance(raw, dict):
        return []
    errors: list[ConfigError] = []
    params: dict[str, Param] = {}
    opaque: set[str] = set()  # parameters too malformed to check (the schema reports them)
    for where, raw_param, param in _declared(doc, base, raw.get("params", []), build_param, params, errors):
        if param is None:
            if isinstance(raw_param, dict) and isinstance(raw_param.get("name"), str):
                opaque.add(raw_param["name"])
            continue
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
    if param.type == "choice":
        for key in ("min", "max", "unit", "kinds", "one_of"):
            if key in raw:
                errors.append(doc.error(f"{where}/{key}", f"'{key}' does not apply to a choice parameter",
                                        "remove it; a choice lists its `values:`", key=True))
        return errors
    if "values" in raw:
        errors.append(doc.error(f"{where}/values", "'values' applies only to choice parameters",
                                "give the parameter `type: choice`, or remove it", key=True))
    if param.type == "number":
        for key in ("kinds", "one_of"):
            if key in raw:
                errors.append(doc.error(f"{where}/{key}", f"'{key}' applies only to item parameters",
                                        "remove it", key=True))
        if param.min is not None and param.max is not None and param.min > param.max:
            errors.append(doc.error(f"{where}/min", f"min {param.min} is greater than max {param.max}",
                                    "swap them"))
        if param.max is not None and param.max > limits.max_quantity and param.is_count:
            errors.append(doc.error(f"{where}/max",
                                    f"max {param.max} exceeds limits.max_quantity ({limits.max_quantity})",
                                    "lower max or raise limits.max_quantity"))
        return errors
    for key in ("min", "max", "unit"):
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
            errors.append(doc.error(where, f"'${ref}' is a {params[ref].type} parameter; an effect's key must "
                                           "name an item",
                                    "use the parameter as the quantity instead" if params[ref].type == "number"
                                    else "name the item, or use an item parameter", key=True))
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
            errors.append(doc.error(where, f"{quantity!r} is {'an' if params[ref].type == 'item' else 'a'} "
                                           f"{params[ref].type} parameter; a quantity must be a number or a "
                                           "number parameter"))
        elif not params[ref].is_count:
            errors.append(doc.error(where, f"{quantity!r} is a measure (in {params[ref].unit}), not a count; "
                                           "a quantity of items must be a count",
                                    "use a number parameter without `unit:`"))
    return errors


def _check_tasks(doc: Document, tasks: dict, actions: dict[str, Action | None],
                 items: dict[str, Item], limits: Limits, end_with: list[str],
                 simulate: Simulation, kinds: Mapping[str, str] | None = None) -> list[ConfigError]:
    errors = []
    owners: dict[str, str] = {}
    budget = MAX_FILE_BINDINGS
    for task_id, raw in tasks.items():
        title = mapping(raw).get("title")
        if isinstance(title, str):
            owner = owners.setdefault(name_key(title), task_id)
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
        params, sound, found = _task_params(doc, base, raw.get("params"), items, kinds or {}, limits)
        errors += found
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
        used: set[str] = set()
        for index, text in enumerate(steps):
            for ref in step_refs(text) if isinstance(text, str) else []:
                used.add(ref)
                if ref not in params:
                    sound = False
                    errors.append(doc.error(f"{base}/steps/{index}", f"unknown parameter '${ref}'",
                                            did_you_mean(f"${ref}", [f"${p}" for p in params]) if params else
                                            "declare it under the task's `params:`"))
        for index, name in enumerate(params):
            if name not in used:
                errors.append(doc.error(f"{base}/params/{index}/name", f"parameter {name!r} is not used by any step",
                                        f"write ${name} in a step, or remove the parameter", severity="warning"))
        if not sound:
            continue
        seen: set[tuple[str, str]] = set()
        fallback = _fallbacks(params, items)
        bindings = _bindings(params, items)
        bindings, budget = bindings[:max(1, budget)], budget - len(bindings)  # a file's checks stay bounded
        for values in bindings:
            texts = [substitute(t, values) if isinstance(t, str) else t for t in steps]
            changed = [f"{k} is {v}" for k, v in values.items() if v != fallback[k]]
            when = " (when " + ", ".join(changed) + ")" if changed else ""
            for error in _check_steps(doc, base, texts, actions, items, end_with, simulate):
                if (error.pointer, error.message) not in seen:
                    seen.add((error.pointer, error.message))
                    errors.append(replace(error, message=error.message + when) if when else error)
    return errors + _similar_tasks(doc, tasks)


def _check_steps(doc: Document, base: str, steps: list, actions: dict[str, Action | None],
                 items: dict[str, Item], end_with: list[str], simulate: Simulation) -> list[ConfigError]:
    """The errors of one task's concrete steps: each call, how the task ends, and the simulated flow."""
    errors = []
    last = None
    clean = True
    for index, text in enumerate(steps):
        if not isinstance(text, str):
            clean = False
            continue
        name, _, problems = check_call(text, actions, items)
        last = name
        clean = clean and not problems and name is not None and actions.get(name) is not None
        for problem in problems:
            errors.append(doc.error(f"{base}/steps/{index}", problem.message, problem.hint))
    if end_with and isinstance(steps[-1], str) and last in actions and last not in end_with:
        errors.append(doc.error(f"{base}/steps/{len(steps) - 1}",
                                f"a task must end with {or_list(end_with)}, not {last!r}",
                                "add a final step calling " + or_list(end_with)))
    if clean:
        errors += simulate.errors(doc, base, steps)
    return errors


MAX_BINDINGS = 64  # a task's parameter values checked in every combination up to this many, else one at a time
MAX_FILE_BINDINGS = 4000  # parameter bindings simulated in one file at most (then each task's defaults only)


def _task_params(doc: Document, base: str, raw_params: Any, items: dict[str, Item], kinds: Mapping[str, str],
                 limits: Limits) -> tuple[dict[str, Param], bool, list[ConfigError]]:
    """A task's parameters by name, whether they are sound enough to bind, and their errors (the action
    parameter's checks, plus a default that must be one of the allowed values)."""
    params: dict[str, Param] = {}
    errors: list[ConfigError] = []
    sound = True
    for where, raw, param in _declared(doc, base, raw_params, build_task_param, params, errors):
        if param is None:
            sound = False
            continue
        found = _check_param(doc, where, raw, param, items, dict(kinds), limits)
        errors += found
        sound = sound and not found
        allowed = param_values(param, items)
        if "default" in raw and not found and raw["default"] not in allowed:
            errors.append(doc.error(f"{where}/default", f"default {brief(raw['default'])} is not a value "
                                    f"{param.name!r} allows", close_hint(str(raw["default"]), map(str, allowed))
                                    or "use " + or_list([str(v) for v in allowed[:6]]) if allowed else ""))
            sound = False
        if not allowed and not found:
            errors.append(doc.error(where, f"parameter {param.name!r} allows no value",
                                    "give it items (one_of or kinds), values, or a min..max range"))
            sound = False
    return params, sound, errors


def _fallbacks(params: Mapping[str, Param], items: Mapping[str, Item]) -> dict[str, Arg]:
    return {name: p.default if p.default is not None else param_values(p, items)[0] for name, p in params.items()}


def _bindings(params: Mapping[str, Param], items: Mapping[str, Item]) -> list[dict[str, Arg]]:
    """The parameter values a task's steps are checked with: the fallbacks first, then every combination of
    the allowed values (or, past ``MAX_BINDINGS``, each value of each parameter with the others at their
    fallback)."""
    fallback = _fallbacks(params, items)
    choices = {name: param_values(p, items) for name, p in params.items()}
    total = 1
    for values in choices.values():
        total *= len(values)
    if total <= MAX_BINDINGS:
        combos = [dict(zip(choices, combo)) for combo in itertools.product(*choices.values())]
    else:
        combos = [{**fallback, name: value} for name, values in choices.items() for value in values]
    combos.sort(key=lambda c: sum(c[k] != fallback[k] for k in c))  # the fewest values changed first
    return [fallback] + [c for c in combos if c != fallback]


def _similar_tasks(doc: Document, tasks: dict) -> list[ConfigError]:
    """A warning for each pair of tasks without parameters whose steps differ only by one item swapped for
    another (the same actions, the same other arguments): one task with a parameter says it once."""
    parsed: dict[str, list[tuple[str, list[Arg]]]] = {}
    for task_id, raw in tasks.items():
        steps = mapping(raw).get("steps")
        if mapping(raw).get("params") or not isinstance(steps, list) or not steps:
            continue
        try:
            parsed[task_id] = [parse_call(text) for text in steps]
        except ValueError:
            continue
    warnings = []
    order = {task_id: i for i, task_id in enumerate(parsed)}
    for first, second, pair in sorted(_one_item_apart(parsed), key=lambda p: (order[p[0]], order[p[1]])):
        warnings.append(doc.error(pointer_join("/tasks", second),
                                  f"tasks {first!r} and {second!r} differ only by {pair[0]}/{pair[1]}: "
                                  "declare one task with a parameter",
                                  "give one task `params:` (type: item, one_of: the two items) and write "
                                  "`$name` in its steps", key=True, severity="warning"))
    return warnings


def _one_item_apart(parsed: dict[str, list[tuple[str, list[Arg]]]]) -> set[tuple[str, str, tuple[str, str]]]:
    """Each pair of tasks (in ``parsed``'s order) whose step lists are the same but for one name swapped for
    another wherever it occurs, with the two names: found by grouping the tasks on their steps with one name
    blanked, so a catalogue of n tasks costs n times its names, not n squared."""
    groups: dict[tuple, list[tuple[str, str]]] = {}
    for task_id, steps in parsed.items():
        names = {a for _, args in steps for a in args if isinstance(a, str)}
        for name in names:
            key = tuple((action, tuple(None if a == name else a for a in args)) for action, args in steps)
            groups.setdefault(key, []).append((task_id, name))
    pairs = set()
    for members in groups.values():
        for i, (first, name_a) in enumerate(members):
            for second, name_b in members[i + 1:]:
                if name_a != name_b:
                    pairs.add((first, second, (name_a, name_b)))
    return pairs


# --------------------------------------------------------------------------------------------------
# Files and loading


def check_document(doc: Document) -> list[ConfigError]:
    """Every error in a domain document already read: schema, then semantic checks."""
    errors = validate(doc, "domain") + check_domain(doc)
    return sorted(set(errors), key=ConfigError.sort_key)
