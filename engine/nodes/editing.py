"""Editing leaves: a plan for an intended edit of a known task, written by the planner (engine/domain/planner.py)."""

from __future__ import annotations

from py_trees.common import Status

from ..domain.edit import Edit
from ..domain.plan import edit_schema
from ..domain.planner import PlanError, apply_edit
from ..llm.base import LLMError
from ..registry import Port
from .base import PROMPT, EngineBehaviour, leaf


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
            usable, why = self.runtime.scorers.model_writes(self.params["prompt"])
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
