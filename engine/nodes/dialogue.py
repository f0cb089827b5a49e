"""Dialogue leaves: say something, wait for the user, and judge a confirmation."""

from __future__ import annotations

import re

from py_trees.common import Status

from ..domain.plan import check_plan, parse_plan
from ..registry import Port
from .base import PROMPT, EngineBehaviour, leaf
from .llm import CATEGORIES, CHECK_PARAMS, LLMCheck

CATEGORY = {"enum": CATEGORIES, "description": "The category this reply settles the turn as."}


@leaf("say", "action", "Say a Jinja2-templated text to the user (appended to the history as the robot's).",
      params={"text": {"type": "string", "description": "Jinja2 template of what to say."},
              "category": CATEGORY},
      required=("text",), template_params=("text",))
class Say(EngineBehaviour):
    """``say``: the robot says a templated text."""
    def run(self) -> Status:
        """Say the rendered text (setting the turn's category if given); SUCCESS."""
        self.runtime.say(self.runtime.render(self, self.params["text"]), self.params.get("category"))
        return Status.SUCCESS


@leaf("await_user", "action",
      "End the turn and wait for the user's next message (RUNNING); the next message ticks the tree "
      "again from the root.")
class AwaitUser(EngineBehaviour):
    """``await_user``: the turn ends here."""
    def run(self) -> Status:
        """Mark the turn as waiting for the user; RUNNING."""
        self.runtime.turn.waiting = True
        return Status.RUNNING


@leaf("confirm", "condition",
      "Judge with the LLM (yes/no) whether the user's latest message agrees to what the robot proposed.",
      params=CHECK_PARAMS, required=("prompt",), prompt_params=("prompt",),
      ports=(Port("output", "out", "Where to store the decision (true/false)."),), llm=True, answers="yes_no")
class Confirm(LLMCheck):
    """A yes/no check about the user's answer to a proposal (same scoring as ``llm_check``)."""


@leaf("single_prompt", "action",
      "The single-prompt baseline: one LLM call answers the whole conversation. A reply naming a known "
      "task ('I will start the task for: X') or carrying a JSON sequence ends the task; anything else is "
      "said and the robot waits.",
      params={"prompt": PROMPT,
              "validate": {"type": "boolean", "default": False,
                           "description": "Check a JSON plan before executing it (the paper's baseline does not)."}},
      required=("prompt",), prompt_params=("prompt",), llm=True)
class SinglePrompt(EngineBehaviour):
    """``single_prompt``: the baseline where one LLM call answers the whole conversation."""
    START = re.compile(r"start the task for:?\s*['\"]?([^'\".!\n]+)", re.IGNORECASE)

    def run(self) -> Status:
        """Ask the model, say its answer, and run the task it names or the plan it carries."""
        runtime = self.runtime
        reply = runtime.llm.text(self.path, runtime.messages(self, self.params["prompt"]), 600)
        spoken, plan = self._split(reply)
        task = None
        match = self.START.search(spoken)
        if plan is None and match:
            task = runtime.domain.find_task(match.group(1).strip())
        if plan is not None:
            if self.params.get("validate") and not check_plan(plan, runtime.domain).valid:
                runtime.say(spoken + " But I found a problem with those steps, so I will not do them.",
                            "modification")
                return self._wait()
            runtime.say(spoken + " I will now follow the steps to do this.", "modification")
            # as in the paper, unconfirmed; the runtime still refuses a plan that fails the domain's checks
            ran = runtime.execute(self, plan, None, "modification", confirmed=False)
            return Status.SUCCESS if ran else self._wait()
        if task is not None:
            runtime.say(spoken, "clear")
            runtime.execute(self, None, task, "clear")
            return Status.SUCCESS
        runtime.say(spoken, "ambiguous" if "?" in spoken else "infeasible")
        return self._wait()

    def _wait(self) -> Status:
        self.runtime.turn.waiting = True
        return Status.RUNNING

    @staticmethod
    def _split(reply: str):
        """The spoken part and the JSON plan (if the reply carries one), as the paper's baseline does."""
        start, end = reply.find("{"), reply.rfind("}")
        if start < 0 or end < start:
            return reply, None
        try:
            plan = parse_plan(reply[start:end + 1])
        except ValueError:
            return reply[:start].strip() or reply, None
        spoken = re.split(r"here(?:'|’)?s? is the new sequence|here(?:'|’)s the new sequence", reply[:start],
                          flags=re.IGNORECASE)[0].strip()
        return spoken, plan
