"""Dialogue leaves: say something, wait for the user, and judge a confirmation."""

from __future__ import annotations

from ..registry import Port
from .base import PROMPT, EngineBehaviour, leaf
from .llm import CATEGORIES

CATEGORY = {"enum": CATEGORIES, "description": "The category this reply settles the turn as."}


@leaf("say", "action", "Say a Jinja2-templated text to the user (appended to the history as the robot's).",
      params={"text": {"type": "string", "description": "Jinja2 template of what to say."},
              "category": CATEGORY},
      required=("text",), template_params=("text",))
class Say(EngineBehaviour):
    pass


@leaf("await_user", "action",
      "End the turn and wait for the user's next message (RUNNING); the next message ticks the tree "
      "again from the root.")
class AwaitUser(EngineBehaviour):
    pass


@leaf("confirm", "condition",
      "Judge with the LLM (yes/no) whether the user's latest message agrees to what the robot proposed.",
      params={"prompt": PROMPT,
              "threshold": {"type": "number", "minimum": 0, "maximum": 1,
                            "description": "Fixed P(yes) threshold; overrides calibration (default 0.5)."}},
      required=("prompt",), prompt_params=("prompt",),
      ports=(Port("output", "out", "Where to store P(agree)."),), llm=True)
class Confirm(EngineBehaviour):
    pass


@leaf("single_prompt", "action",
      "The single-prompt baseline: one LLM call answers the whole conversation. A reply naming a known "
      "task ('I will start the task for: X') or carrying a JSON sequence ends the task; anything else is "
      "said and the robot waits.",
      params={"prompt": PROMPT,
              "validate": {"type": "boolean", "default": False,
                           "description": "Check a JSON plan before executing it (the paper's baseline does not)."}},
      required=("prompt",), prompt_params=("prompt",), llm=True)
class SinglePrompt(EngineBehaviour):
    pass
