"""Catalogue-grounding leaves: parse the request against the domain (no LLM call) and guard on the result."""

from __future__ import annotations

from py_trees.common import Status

from ..grounding import decide, ground
from ..registry import Port
from .base import EngineBehaviour, leaf
from .planning import task_dict

DECIDES = ["clear", "modification", "infeasible", "ambiguous"]


@leaf("ground_request", "action",
      "Parse the user's latest message against the domain's catalogue (tasks, items, quantities, edit words, "
      "offered options) without an LLM call, and write the grounding with its decision (null when unsure).",
      ports=(Port("output", "out", "Where to write the grounding (a plain dict with a 'decision').", "grounding"),
           Port("offered", "in", "Key holding the tasks just offered (task dicts or ids); by default the tasks "
                                 "named in the robot's previous message.")))
class GroundRequest(EngineBehaviour):
    def run(self) -> Status:
        session, domain = self.runtime.session, self.runtime.domain
        offered = self.read("offered")
        ids = [o["id"] if isinstance(o, dict) else str(o) for o in offered] if offered else None
        grounding = ground(session.last_user_input, domain, offered=ids, previous=_previous_robot(session.history))
        decision = decide(grounding, domain)
        self.write("output", {**grounding.as_dict(), "decision": decision.as_dict() if decision else None})
        self.runtime.note(self, tasks=[m.task for m in grounding.tasks], items=list(grounding.items),
                          changes=list(grounding.changes), unknown=[u["text"] for u in grounding.unknown],
                          doubts=list(grounding.doubts), stray=list(grounding.stray),
                          decision=decision.category if decision else None)
        return Status.SUCCESS


def _previous_robot(history) -> str | None:
    """The robot's message just before the user's latest one, if that is how the conversation stands."""
    if len(history) >= 2 and history[-1].role == "user" and history[-2].role == "robot":
        return history[-2].content
    return None


@leaf("catalogue_guard", "condition",
      "Succeed when catalogue grounding decided the given category (no LLM call), writing what goes with it; "
      "fail otherwise, also when grounding was unsure.",
      params={"decides": {"enum": DECIDES, "description": "The category this guard lets through."}},
      required=("decides",),
      ports=(Port("grounding", "in", "The grounding written by ground_request.", "grounding"),
             Port("task", "out", "The known task (clear, modification).", "task"),
             Port("edit", "out", "The edit of the task (modification).", "edit"),
             Port("candidates", "out", "The candidate tasks (ambiguous).", "candidates"),
             Port("reason", "out", "Why it cannot be done, in words (infeasible).", "reason")))
class CatalogueGuard(EngineBehaviour):
    def run(self) -> Status:
        wanted = self.params["decides"]
        decision = (self.read("grounding") or {}).get("decision")
        if not decision or decision["category"] != wanted:
            self.runtime.note(self, decides=wanted, decision=decision["category"] if decision else None)
            return Status.FAILURE
        tasks = self.runtime.domain.tasks
        if decision["task"]:
            self.write("task", task_dict(tasks[decision["task"]]))
        if decision["edit"]:
            self.write("edit", decision["edit"])
        if wanted in ("clear", "ambiguous"):
            self.write("candidates", [task_dict(tasks[t]) for t in decision["candidates"]])
        if decision["reason"]:
            self.write("reason", decision["reason"])
        self.runtime.note(self, decides=wanted, decision=wanted, task=decision["task"],
                          candidates=decision["candidates"], reason=decision["reason"] or None)
        return Status.SUCCESS
