"""Editing leaves: a plan for an intended edit of a known task, written by the planner (engine/domain/planner.py),
and a plan composed from the actions a request names (engine/domain/compose.py)."""

from __future__ import annotations

from py_trees.common import Status

from ..domain.calls import parse_call
from ..domain.compose import compose
from ..domain.edit import Edit
from ..domain.plan import edit_schema
from ..domain.planner import PlanError, apply_edit, text
from ..grounding import ground, tokenize
from ..grounding.actions import asked_steps, context_items, dropped_actions, left_out_items
from ..grounding.words import CHATTER, NUMBERS, stem
from ..llm.base import LLMError
from ..registry import Port
from .base import PROMPT, EngineBehaviour, leaf
from .planning import task_dict


@leaf("plan_edit", "action",
      "Plan an intended edit of a known task (base_task, remove, add, swap, scale, set) from the actions' "
      "effects, so the plan checks by construction; with no edit on the blackboard, ask the LLM for one as "
      "JSON. Succeed with the plan written; fail with why the edit cannot be done.",
      params={"prompt": {**PROMPT, "description": "Prompt asking the LLM for the edit as JSON when no edit is "
                                                  "on the blackboard (leave out to require one)."}},
      prompt_params=("prompt",),
      ports=(Port("edit", "in", "Key holding the edit, e.g. from catalogue grounding.", "edit"),
             Port("output", "out", "Where to write the plan (the paper's JSON sequence).", "plan"),
             Port("errors", "out", "Where to write why the edit cannot be done.", "plan_errors")),
      llm=True, answers="json")
class PlanEdit(EngineBehaviour):
    """``plan_edit``: plan an edit of a known task from the actions' effects."""
    def run(self) -> Status:
        """Plan the edit on the blackboard (or the model's, as JSON); SUCCESS with the plan written, else FAILURE."""
        domain = self.runtime.domain
        value = self.read("edit")
        if value is None and "prompt" in self.params:
            usable, why = self.runtime.scorers.model_writes(self.params["prompt"], checked=True)
            if not usable:
                return self._fail(f"the model is not asked for the edit: {why}")
            try:
                value = self.runtime.llm.json(self.path, self.runtime.messages(self, self.params["prompt"]),
                                              edit_schema(domain))
            except LLMError as exc:
                if exc.kind != "unparseable":
                    raise
                return self._fail(str(exc))
        if value is None:
            return self._fail("there is no edit to plan")
        try:
            edit = value if isinstance(value, Edit) else Edit.from_dict(value)
            if edit.is_empty:  # the known task itself is not a new plan: let the tree try another way
                return self._fail("the edit changes nothing in the known task", edit.as_dict())
            plan = apply_edit(edit, domain)
        except PlanError as exc:
            return self._fail(str(exc), edit.as_dict())
        except (KeyError, TypeError, ValueError) as exc:
            return self._fail(f"not an edit: {exc!r}")
        self.write("output", plan.as_json())
        self.write("errors", [])
        self.runtime.note(self, edit=edit.as_dict(), steps=plan.steps)
        return Status.SUCCESS

    def _fail(self, message: str, edit: dict | None = None) -> Status:
        self.write("errors", [message])
        self.runtime.note(self, edit=edit, error=message)
        return Status.FAILURE


@leaf("compose_plan", "action",
      "Compose a plan from the steps the request asks for by action rather than by task ('sand the oak "
      "plank'), alone or after the one known task it names, chaining what each step needs from what the "
      "actions make (no LLM call). Succeed with the plan written; fail when the request asks for no action, "
      "names something the plan leaves out, or the steps cannot be chained.",
      params={"sure": {"type": "boolean", "default": False,
                       "description": "Compose only a request that names no known task and that grounding read "
                                      "without a doubt or a word it could not place (to propose it before any "
                                      "check is asked); otherwise also after a known task, despite loose words."}},
      ports=(Port("grounding", "in", "The grounding written by ground_request.", "grounding"),
             Port("task", "out", "The known task the plan starts from (none when it starts from nothing).", "task"),
             Port("output", "out", "Where to write the plan (the paper's JSON sequence).", "plan"),
             Port("errors", "out", "Where to write why no plan could be composed.", "compose_errors")))
class ComposePlan(EngineBehaviour):
    """``compose_plan``: a plan from the actions a request names, chained by their effects."""
    def run(self) -> Status:
        """Compose and write the plan; SUCCESS, else FAILURE with why."""
        domain = self.runtime.domain
        g = self.read("grounding") or {}
        if not g.get("text") or g.get("unknown"):
            return self._fail("the request names something the domain lacks" if g.get("unknown") else
                              "there is no request to compose")
        grounding = ground(g["text"], domain)
        named = list(dict.fromkeys(m.task for m in grounding.tasks))
        if len(named) > 1:
            return self._fail("the request names several tasks")
        task = domain.tasks[named[0]] if named else None
        base = [(s.action, tuple(s.args)) for s in task.steps] if task else []
        wanted = [s for s in asked_steps(grounding, domain) if s not in base]
        said = {stem(w) for name, _ in wanted for w in name.split("_")} | \
            {w for w, n in NUMBERS.items() if any(n in args for _, args in wanted)}  # "water plants (5)"
        loose = [w for w in grounding.stray if w.lower() not in CHATTER and stem(w) not in said and w not in said]
        if self.params.get("sure") and (named or grounding.doubts or loose or g.get("decision")):
            return self._fail("grounding is not sure of the request")
        drop = sorted(dropped_actions(grounding, base, domain))
        try:
            plan = compose(wanted, domain, base, title=_title(task, wanted, drop), drop=drop)
        except PlanError as exc:
            return self._fail(str(exc))
        known = _the_known_task(plan, g["text"], domain) if not task else None
        if known:
            return self._fail(f"the steps asked for are those of {known.title}")
        mentioned = {str(a) for s in plan.steps for a in parse_call(s)[1]}
        where = context_items(grounding, domain) | left_out_items(grounding)
        missing = [i for i in grounding.items if i not in mentioned | where and not _made_from(i, plan, domain)]
        if missing:
            return self._fail(f"the plan would leave out {missing[0].replace('_', ' ')}")
        self.write("task", task_dict(task) if task else None)
        self.write("output", plan.as_json())
        self.write("errors", [])
        self.runtime.note(self, base=task.id if task else None, asked=[text(s) for s in wanted], dropped=drop,
                         steps=plan.steps)
        return Status.SUCCESS

    def _fail(self, message: str) -> Status:
        self.write("errors", [message])
        self.runtime.note(self, error=message)
        return Status.FAILURE


def _title(task, wanted: list, drop: list[str]) -> str:
    """ "tidy the shed, then sand board (oak plank)": what the plan does, in the catalogue's words."""
    def words(name: str, args: tuple) -> str:
        things = [str(a).replace("_", " ") for a in args if isinstance(a, str)]
        return name.replace("_", " ") + (f" ({', '.join(things)})" if things else "")

    asked = ", ".join(words(*step) for step in wanted)
    if not task:
        return asked
    without = f" without {' or '.join(name.replace('_', ' ') for name in drop)}" if drop else ""
    return f"{task.title}{without}" + (f", then {asked}" if asked else "")


def _the_known_task(plan, text: str, domain):
    """The known task the composed plan is, but for steps that change nothing ("sand and paint the board": the
    task that does just that and inspects it), unless the message says "just" or "only" (a part of it)."""
    if {"just", "only"} & set(tokenize(text)):
        return None
    steps = set(plan.steps)
    for task in domain.tasks.values():
        rest = [s for s in task.steps if s.text not in steps]
        if steps <= {s.text for s in task.steps} and not any(any(domain.actions[s.action].bind(s.args)) for s in rest):
            return task
    return None


def _made_from(item: str, plan, domain) -> bool:
    """Whether a step of the plan uses ``item`` up (by its effects, not as an argument)."""
    return any(item in domain.actions[name].bind(args)[0] for name, args in map(parse_call, plan.steps))
