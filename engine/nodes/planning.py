"""Planning leaves: KNOWNO task mapping, plan validation and execution."""

from __future__ import annotations

import random
import zlib

from py_trees.common import Status

from ..conformal import UNCALIBRATED_QHAT, prediction_set
from ..plan import check_plan, parse_plan
from ..registry import Port
from .base import PROMPT, EngineBehaviour, leaf
from .dialogue import CATEGORY

NONE_OF_THESE = "none of these"


def task_dict(task) -> dict:
    return {"id": task.id, "title": task.title, "description": task.description}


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
    def run(self) -> Status:
        runtime = self.runtime
        tasks = list(runtime.domain.tasks.values())
        order = random.Random(zlib.crc32(runtime.session.last_user_input.encode())).sample(tasks, len(tasks))
        top_k = self.params.get("top_k")
        if top_k and len(order) > top_k:
            order = order[:top_k]
        options = [task_dict(t) for t in order] + [{"id": None, "title": NONE_OF_THESE, "description": ""}]
        letters = [chr(ord("A") + i) for i in range(len(options))]
        listed = [{"letter": letter, **option} for letter, option in zip(letters, options)]
        probs = runtime.llm.choice(self.path, runtime.messages(self, self.params["prompt"], {"options": listed}),
                                   letters)
        qhat, source = runtime.session.qhat(self)
        chosen = prediction_set(probs, qhat)
        by_letter = dict(zip(letters, options))
        in_set = [by_letter[letter] for letter in chosen]
        real = [o for o in in_set if o["id"] is not None]
        runtime.note(self, probs={by_letter[k]["title"]: round(v, 4) for k, v in probs.items()}, qhat=qhat,
                     qhat_source=source, prediction_set=[o["title"] for o in in_set])
        if len(in_set) == 1 and real:
            self.write("task", real[0])
            self.write("candidates", [])
            return Status.SUCCESS
        self.write("candidates", real)
        return Status.FAILURE


@leaf("validate_plan", "condition",
      "Check a plan against the domain (actions, arguments, bounds, item flow, how plans end); "
      "succeed when valid, else write the problems.",
      ports=(Port("plan", "in", "The plan to check.", "plan"),
             Port("errors", "out", "Where to write the problems found.", "plan_errors")))
class ValidatePlan(EngineBehaviour):
    def run(self) -> Status:
        value = self.read("plan")
        try:
            report = check_plan(parse_plan(value), self.runtime.domain)
            problems = report.messages()
        except ValueError as exc:
            problems = [str(exc)]
        self.write("errors", problems)
        self.runtime.note(self, valid=not problems, problems=problems)
        return Status.FAILURE if problems else Status.SUCCESS


@leaf("execute", "action",
      "Hand a known task or a validated plan to the robot's executor; the task is done.",
      params={"category": CATEGORY},
      ports=(Port("task", "in", "Key of a known task id to run.", None),
             Port("plan", "in", "Key of a validated plan to run.", None)))
class Execute(EngineBehaviour):
    def run(self) -> Status:
        domain = self.runtime.domain
        task_value = self.read("task") if "task" in self.params else None
        plan_value = self.read("plan") if "plan" in self.params else None
        task = domain.tasks.get(task_value["id"] if isinstance(task_value, dict) else task_value) \
            if task_value else None
        plan = parse_plan(plan_value) if plan_value else None
        if task is None and plan is None:
            self.runtime.note(self, error="nothing to execute")
            return Status.FAILURE
        self.runtime.execute(self, plan, task, self.params.get("category"))
        what = task.title if task else (plan.title or "the new plan")
        self.runtime.say(f"Great, I will start on {what} now.")
        return Status.SUCCESS
