"""LLM leaves: a yes/no check, a choice among options, free text and JSON."""

from __future__ import annotations

from ..registry import Port
from .base import PROMPT, EngineBehaviour, leaf

CATEGORIES = ["clear", "ambiguous", "modification", "infeasible", "fallback"]


@leaf("llm_check", "condition",
      "Ask the LLM a yes/no question; succeed when P(yes) reaches the node's (calibrated) threshold.",
      params={"prompt": PROMPT,
              "yes_means": {"type": "string",
                            "description": "What a 'yes' stands for (e.g. a category such as 'ambiguous'); "
                                           "used to derive calibration labels and by the oracle."},
              "threshold": {"type": "number", "minimum": 0, "maximum": 1,
                            "description": "Fixed P(yes) threshold; overrides calibration (default 0.5)."}},
      required=("prompt",), prompt_params=("prompt",),
      ports=(Port("output", "out", "Where to store the decision (true/false)."),
             Port("reason", "out", "Also generate a one-sentence reason after the answer, in the same call, "
                                   "and store it here.")), llm=True)
class LLMCheck(EngineBehaviour):
    pass


@leaf("llm_choice", "action",
      "Ask the LLM to pick one of several options by letter; write the chosen option.",
      params={"prompt": PROMPT,
              "options": {"type": "array", "items": {"type": "string"}, "minItems": 2,
                          "description": "Literal options (or give options_from)."}},
      required=("prompt",), prompt_params=("prompt",), template_vars=("options",),
      ports=(Port("options_from", "in", "Key holding the list of options."),
             Port("output", "out", "Where to write the chosen option.", "choice")), llm=True)
class LLMChoice(EngineBehaviour):
    pass


@leaf("llm_text", "action", "Let the LLM write text (a question, an explanation) and store it.",
      params={"prompt": PROMPT,
              "max_tokens": {"type": "integer", "minimum": 1, "maximum": 2048, "default": 160,
                             "description": "Upper bound on the length of the text."}},
      required=("prompt",), prompt_params=("prompt",),
      ports=(Port("output", "out", "Where to store the text.", "reply"),), llm=True)
class LLMText(EngineBehaviour):
    pass


@leaf("llm_json", "action",
      "Let the LLM produce JSON that must match a schema (a plan or an edit), grammar-constrained where possible.",
      params={"prompt": PROMPT,
              "schema": {"enum": ["plan", "edit"],
                         "description": "Which output schema: a plan (action sequence) or an edit of a known task."}},
      required=("prompt", "schema"), prompt_params=("prompt",), template_vars=("errors",),
      ports=(Port("output", "out", "Where to store the parsed JSON.", "plan"),
             Port("feedback", "in", "Key with the checker's messages from the last attempt.", "plan_errors")),
      llm=True)
class LLMJson(EngineBehaviour):
    pass
