"""LLM leaves: a yes/no check, a choice among options, free text and JSON."""

from __future__ import annotations

from py_trees.common import Status

from ..llm.base import LLMError
from ..plan import edit_schema, plan_schema
from ..registry import Port
from .base import PROMPT, EngineBehaviour, leaf

CATEGORIES = ["clear", "ambiguous", "modification", "infeasible", "fallback"]


CATEGORY_LIST = {"anyOf": [{"enum": CATEGORIES}, {"type": "array", "items": {"enum": CATEGORIES}, "minItems": 1}]}
CHECK_PARAMS = {
    "prompt": PROMPT,
    "yes_means": {**CATEGORY_LIST,
                  "description": "The request categories for which the right answer is yes; labels calibration "
                                 "examples and cases, and drives the oracle."},
    "no_means": {**CATEGORY_LIST,
                 "description": "The categories for which the right answer is no (default: every other "
                                "category); examples of other categories are not used for this node."},
    "threshold": {"type": "number", "minimum": 0, "maximum": 1,
                  "description": "Fixed P(yes) threshold; overrides calibration (default 0.5 when uncalibrated)."},
    "when_uninformative": {
        "enum": ["decide", "fail", "succeed"], "default": "decide",
        "description": "What to do when calibration found no signal for the model in use (AUC interval "
                       "includes 0.5): decide anyway (the trace says it is a coin flip), or fail / succeed "
                       "without asking the LLM, so the tree moves on to a deterministic guard or asks the user."},
}


def categories(value) -> list[str]:
    """``yes_means``/``no_means`` as a list."""
    return [value] if isinstance(value, str) else list(value or [])


def expected_answer(params: dict, category: str | None, labels: dict[str, bool]) -> bool | None:
    """The right yes/no answer of a check for a request of ``category``: an explicit label for its prompt,
    else what ``yes_means``/``no_means`` imply; None when neither says anything about it."""
    if params.get("prompt") in labels:
        return labels[params["prompt"]]
    yes, no = categories(params.get("yes_means")), categories(params.get("no_means"))
    if category is None or not yes:
        return None
    if category in yes:
        return True
    return False if not no or category in no else None


@leaf("llm_check", "condition",
      "Ask the LLM a yes/no question; succeed when P(yes) reaches the node's (calibrated) threshold.",
      params=CHECK_PARAMS, required=("prompt",), prompt_params=("prompt",),
      ports=(Port("output", "out", "Where to store the decision (true/false)."),
             Port("reason", "out", "Also generate a one-sentence reason after the answer, in the same call, "
                                   "and store it here.")), llm=True)
class LLMCheck(EngineBehaviour):
    def run(self) -> Status:
        threshold, source, informative = self.runtime.threshold(self)
        policy = self.params.get("when_uninformative", "decide")
        if not informative and policy != "decide":
            decision = policy == "succeed"
            self.write("output", decision)
            self.runtime.note(self, skipped="uninformative for this model", decision=decision)
            self.feedback_message = f"uninformative: {policy} without asking"
            return Status.SUCCESS if decision else Status.FAILURE
        messages = self.runtime.messages(self, self.params["prompt"])
        p_yes, reason = self.runtime.llm.yes_no(self.path, messages, reason="reason" in self.params)
        decision = p_yes >= threshold
        self.write("output", decision)
        if "reason" in self.params:
            self.write("reason", reason)
        if not informative:
            source += ", uninformative: a coin flip for this model"
        self.runtime.note(self, p_yes=round(p_yes, 4), threshold=round(threshold, 4), threshold_source=source,
                          decision=decision)
        self.feedback_message = f"P(yes)={p_yes:.3f} {'>=' if decision else '<'} {threshold:.3f} ({source})"
        return Status.SUCCESS if decision else Status.FAILURE


@leaf("llm_choice", "action",
      "Ask the LLM to pick one of several options by letter; write the chosen option.",
      params={"prompt": PROMPT,
              "options": {"type": "array", "items": {"type": "string"}, "minItems": 2,
                          "description": "Literal options (or give options_from)."}},
      required=("prompt",), prompt_params=("prompt",), template_vars=("options",),
      ports=(Port("options_from", "in", "Key holding the list of options."),
             Port("output", "out", "Where to write the chosen option.", "choice")), llm=True)
class LLMChoice(EngineBehaviour):
    def run(self) -> Status:
        options = self.params.get("options") or self.read("options_from") or []
        letters = [chr(ord("A") + i) for i in range(len(options))]
        listed = [{"letter": letter, "title": str(option)} for letter, option in zip(letters, options)]
        messages = self.runtime.messages(self, self.params["prompt"], {"options": listed})
        probs = self.runtime.llm.choice(self.path, messages, letters)
        best = max(letters, key=lambda letter: probs[letter])
        self.write("output", options[letters.index(best)])
        self.runtime.note(self, probs=probs, choice=best)
        return Status.SUCCESS


@leaf("llm_text", "action", "Let the LLM write text (a question, an explanation) and store it.",
      params={"prompt": PROMPT,
              "max_tokens": {"type": "integer", "minimum": 1, "maximum": 2048, "default": 160,
                             "description": "Upper bound on the length of the text."}},
      required=("prompt",), prompt_params=("prompt",),
      ports=(Port("output", "out", "Where to store the text.", "reply"),), llm=True)
class LLMText(EngineBehaviour):
    def run(self) -> Status:
        messages = self.runtime.messages(self, self.params["prompt"])
        self.write("output", self.runtime.llm.text(self.path, messages, self.params.get("max_tokens", 160)))
        return Status.SUCCESS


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
    def run(self) -> Status:
        domain = self.runtime.domain
        schema = plan_schema(domain) if self.params["schema"] == "plan" else edit_schema(domain)
        errors = self.read("feedback") or []
        messages = self.runtime.messages(self, self.params["prompt"], {"errors": errors})
        try:
            value = self.runtime.llm.json(self.path, messages, schema)
        except LLMError as exc:
            if exc.kind != "unparseable":
                raise
            self.write("feedback", [str(exc)])
            self.runtime.note(self, error=str(exc))
            return Status.FAILURE
        self.write("output", value)
        return Status.SUCCESS
