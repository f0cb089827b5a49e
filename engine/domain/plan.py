"""Plans: parsing the paper's JSON sequence format (and ours) and checking them against a domain."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from typing import Any

import yaml

from ..errors import brief
from .calls import parse_call
from .edit import ALL
from .model import Domain
from .simulation import Call, PlanProblem, flow_problems


@dataclass
class Plan:
    """An ordered list of call strings such as ``pack_box(2)``, with an optional title."""

    steps: list[str]
    title: str = ""

    def as_json(self) -> dict[str, Any]:
        """The paper's format: ``{"sequence": [{"step": "1", "action": "pack_box(2)"}, ...]}``."""
        out: dict[str, Any] = {"sequence": [{"step": str(i), "action": a} for i, a in enumerate(self.steps, 1)]}
        if self.title:
            out["title"] = self.title
        return out


@dataclass
class Report:
    """What checking a plan found: the plan and its problems."""
    plan: Plan
    problems: list[PlanProblem] = field(default_factory=list)

    @property
    def valid(self) -> bool:
        """Whether the plan has no problem."""
        return not self.problems

    def messages(self) -> list[str]:
        """Each problem as text."""
        return [str(p) for p in self.problems]

    def as_dict(self) -> dict[str, Any]:
        """Plain data: validity, the steps, and each problem with its step, that step's text and a hint."""
        return {"valid": self.valid, "steps": list(self.plan.steps),
                "problems": [{"step": p.step, "action": self.plan.steps[p.step - 1] if p.step else None,
                              "message": p.message, "hint": p.hint} for p in self.problems]}


def parse_plan(value: Any) -> Plan:
    """A plan from the paper's JSON format, ``{"steps": [...]}``, a list of calls, or JSON text.

    Raises ``ValueError`` saying what is wrong with the shape.
    """
    if isinstance(value, str):
        try:
            value = json.loads(value)
        except json.JSONDecodeError as exc:
            raise ValueError(f"not valid JSON: {exc.msg}") from None
    if isinstance(value, list):
        return Plan([_action_text(v, i) for i, v in enumerate(value, 1)])
    if not isinstance(value, dict):
        raise ValueError("a plan is an object with a 'sequence' (or 'steps') list")
    steps = value.get("sequence", value.get("steps"))
    if not isinstance(steps, list):
        raise ValueError("a plan needs a 'sequence' list of steps")
    return Plan([_action_text(v, i) for i, v in enumerate(steps, 1)], str(value.get("title", "")))


def read_plan(text: str) -> Plan:
    """A plan from a file's text: JSON or YAML in any shape ``parse_plan`` takes, or one call per line.

    Raises ``ValueError`` saying what is wrong with it.
    """
    try:
        value = json.loads(text)
    except json.JSONDecodeError:
        try:
            value = yaml.safe_load(text)
        except yaml.YAMLError as exc:
            raise ValueError(f"neither JSON nor YAML: {str(exc).splitlines()[0]}") from None
    if isinstance(value, str) or value is None:
        return Plan([line.strip() for line in text.splitlines() if line.strip()])
    return parse_plan(value)


def _action_text(entry: Any, index: int) -> str:
    if isinstance(entry, str):
        return entry
    if isinstance(entry, dict) and isinstance(entry.get("action"), str):
        return entry["action"]
    raise ValueError(f"step {index}: expected {{'step': '{index}', 'action': 'name(args)'}}, got {brief(entry)}")


def check_plan(plan: Plan, domain: Domain) -> Report:
    """Every problem of a plan, by step: each call (action, argument count, types, bounds), then a
    simulation of the stock (nothing used before it is made or beyond what is in stock; nothing of a
    ``plans.use_up`` kind left over), the length, and how it ends (a plan of closing steps alone does
    nothing)."""
    report = Report(plan)
    problems = report.problems
    if not plan.steps:
        ends = f": it ends with {' or '.join(f'{a}()' for a in domain.plan_end)}" if domain.plan_end else ""
        problems.append(PlanProblem(0, "the plan has no steps", "write the calls that perform the task" + ends))
        return report
    if len(plan.steps) > domain.limits.max_steps:
        problems.append(PlanProblem(0, f"the plan has {len(plan.steps)} steps; at most "
                                   f"{domain.limits.max_steps} are allowed"))
    calls: list[Call | None] = []  # None: a step that does not parse or check
    for index, text in enumerate(plan.steps, 1):
        found = domain.check_call(text)
        problems += [PlanProblem(index, f"{text}: {p.message}", p.hint) for p in found]
        if found:
            calls.append(None)
        else:
            name, args = parse_call(text)
            calls.append((domain.actions[name], args))
    problems += flow_problems(plan.steps, calls, domain.actions, domain.items, domain.plan_use_up,
                              domain.limits.max_quantity)
    if domain.plan_end:
        try:
            last = parse_call(plan.steps[-1])[0]
        except ValueError:
            last = None
        if last not in domain.plan_end:
            problems.append(PlanProblem(len(plan.steps), "the plan must end with "
                                    + " or ".join(f"{a}()" for a in domain.plan_end)))
        if all(c is not None and c[0].name in domain.plan_end for c in calls):
            problems.append(PlanProblem(1, "the plan does nothing but end", "write the calls that perform the "
                                                                           "task before the closing one"))
    problems.sort(key=lambda p: p.step)
    return report


def plan_schema(domain: Domain, max_steps: int | None = None) -> dict[str, Any]:
    """JSON Schema for a generated plan; its pattern admits only the domain's action and item names, the
    values of its choice parameters, and whole numbers as long as the largest ``max``, so a
    grammar-constrained model cannot invent an action or an item."""
    names = "|".join(re.escape(a) for a in sorted(domain.actions))
    choices = sorted({v for a in domain.actions.values() for p in a.params for v in p.values} - set(domain.items))
    digits = max([3, *(len(str(p.max)) for a in domain.actions.values() for p in a.params if p.max is not None)])
    arg = "(" + "|".join([*(re.escape(i) for i in sorted(domain.items)), *map(re.escape, choices),
                          f"[0-9]{{1,{digits}}}"]) + ")"
    return {
        "type": "object",
        "required": ["sequence"],
        "additionalProperties": False,
        "properties": {
            "title": {"type": "string", "maxLength": 80},
            "sequence": {
                "type": "array", "minItems": 1, "maxItems": max_steps or domain.limits.max_steps,
                "items": {"type": "object", "required": ["step", "action"], "additionalProperties": False,
                          "properties": {"step": {"type": "string", "pattern": "^[0-9]{1,2}$"},
                                         "action": {"type": "string",
                                                    "pattern": rf"^({names})\(({arg}(, ?{arg})*)?\)$"}}}},
        },
    }


def edit_schema(domain: Domain) -> dict[str, Any]:
    """JSON Schema of an intended edit of a known task (``Edit.as_dict``), constrained to the domain's
    task and item names; ``scale`` also takes ``"*"`` (the whole task)."""
    items = {"enum": sorted(domain.items)}
    change = {"type": "array", "items": items, "maxItems": 6, "uniqueItems": True}
    most = domain.limits.max_quantity
    return {
        "type": "object", "required": ["base_task"], "additionalProperties": False,
        "properties": {
            "base_task": {"enum": sorted(domain.tasks)},
            "remove": change, "add": change,
            "swap": {"type": "array", "maxItems": 6,
                     "items": {"type": "object", "required": ["old", "new"], "additionalProperties": False,
                               "properties": {"old": items, "new": items}}},
            "scale": {"type": "object", "propertyNames": {"enum": [ALL, *sorted(domain.items)]},
                      "additionalProperties": {"type": "number", "exclusiveMinimum": 0, "maximum": most}},
            "set": {"type": "object", "propertyNames": items,
                    "additionalProperties": {"type": "integer", "minimum": 1, "maximum": most}},
            "then": {"type": "array", "items": {"enum": sorted(domain.tasks)}, "maxItems": 3},
        },
    }
