"""Planning leaves: KNOWNO task mapping, plan validation and execution."""

from __future__ import annotations

from ..registry import Port
from .base import PROMPT, EngineBehaviour, leaf
from .dialogue import CATEGORY


@leaf("knowno", "action",
      "KNOWNO: score every known task (plus 'none of these') by option letter and keep the conformal "
      "prediction set; succeed with one task, fail otherwise (candidates are left for the follow-up).",
      params={"prompt": PROMPT,
              "epsilon": {"type": "number", "exclusiveMinimum": 0, "exclusiveMaximum": 1,
                          "description": "Miscoverage level used when no calibration is loaded."},
              "top_k": {"type": "integer", "minimum": 2, "maximum": 26,
                        "description": "Offer at most this many tasks (pre-selected by word overlap)."}},
      required=("prompt",), prompt_params=("prompt",), template_vars=("options",),
      ports=(Port("task", "out", "The single task chosen.", "task"),
             Port("candidates", "out", "Tasks in the prediction set when it is not a singleton.", "candidates")),
      llm=True)
class KnowNo(EngineBehaviour):
    pass


@leaf("validate_plan", "condition",
      "Check a plan against the domain (actions, arguments, bounds, item flow, how plans end); "
      "succeed when valid, else write the problems.",
      ports=(Port("plan", "in", "The plan to check.", "plan"),
             Port("errors", "out", "Where to write the problems found.", "plan_errors")))
class ValidatePlan(EngineBehaviour):
    pass


@leaf("execute", "action",
      "Hand a known task or a validated plan to the robot's executor; the task is done.",
      params={"category": CATEGORY},
      ports=(Port("task", "in", "Key of a known task id to run.", None),
             Port("plan", "in", "Key of a validated plan to run.", None)))
class Execute(EngineBehaviour):
    pass
