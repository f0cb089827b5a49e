"""LLM leaves: a yes/no check, a choice among options, free text and JSON."""

from __future__ import annotations

from typing import Any

from py_trees.common import Status

from ..domain.plan import edit_schema, plan_schema
from ..llm.base import LLMError
from ..registry import Port
from ..runtime import textguard
from ..runtime.retrieval import option_labels
from .base import PROMPT, EngineBehaviour, leaf

CATEGORIES = ["clear", "ambiguous", "modification", "infeasible", "fallback"]


CATEGORY_LIST = {"anyOf": [{"enum": CATEGORIES}, {"type": "array", "items": {"enum": CATEGORIES}, "minItems": 1}]}
CHECK_PARAMS: dict[str, dict[str, Any]] = {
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


def said_reason(text: str) -> str:
    """A reason in the user's own words, for a decision no model wrote a reason for."""
    words = text.strip().rstrip(".!?").split()
    lead = {"please", "can", "could", "would", "will", "you", "me", "i", "i'd", "like", "want", "to", "make",
            "do", "get", "have", "a", "an", "some", "the", "hi", "hello", "hey", "robot", "kindly", "just"}
    while len(words) > 1 and words[0].lower().strip(",!") in lead:
        words.pop(0)
    phrase = " ".join(words)[:120]
    return f'"{phrase}" is not something I can do here.' if phrase else ""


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
                                   "and store it here.")), llm=True, answers="yes_no")
class LLMCheck(EngineBehaviour):
    """``llm_check``: a yes/no question, decided against the node's threshold."""
    def run(self) -> Status:
        """Decide from the scorer's evidence (head, prior or model), or by policy when it is uninformative."""
        evidence = self.runtime.scorers.yes_no(self, self.runtime)
        if evidence is not None and (evidence.informative or self.params.get("when_uninformative", "decide")
                                     == "decide"):
            if "reason" in self.params:
                self.write("reason", said_reason(self.runtime.conversation().user_input))
            return self._decide(evidence.p_yes, evidence.threshold, f"{evidence.scorer}: {evidence.source}",
                                evidence.informative, scorer=evidence.scorer)
        threshold, source, informative = self.runtime.threshold(self)
        policy = self.params.get("when_uninformative", "decide")
        if evidence is not None:  # neither the head nor the model carries signal here
            informative = False
        if not informative and policy != "decide":
            decision = policy == "succeed"
            self.write("output", decision)
            self.runtime.note(self, skipped="uninformative for this model", decision=decision)
            self.feedback_message = f"uninformative: {policy} without asking"
            return Status.SUCCESS if decision else Status.FAILURE
        messages = self.runtime.messages(self, self.params["prompt"])
        p_yes, reason = self.runtime.llm.yes_no(self.path, messages, reason="reason" in self.params)
        if "reason" in self.params:
            self.write("reason", reason)
        return self._decide(p_yes, threshold, source, informative, scorer="llm")

    def _decide(self, p_yes: float, threshold: float, source: str, informative: bool, scorer: str) -> Status:
        decision = p_yes >= threshold
        self.write("output", decision)
        if not informative:
            source += ", uninformative: a coin flip"
        self.runtime.note(self, p_yes=round(p_yes, 4), threshold=round(threshold, 4), threshold_source=source,
                          scorer=scorer, decision=decision)
        self.feedback_message = f"P(yes)={p_yes:.3f} {'>=' if decision else '<'} {threshold:.3f} ({source})"
        return Status.SUCCESS if decision else Status.FAILURE


@leaf("llm_choice", "action",
      "Ask the LLM to pick one of several options by letter; write the chosen option.",
      params={"prompt": PROMPT,
              "options": {"type": "array", "items": {"type": "string"}, "minItems": 2,
                          "description": "Literal options (or give options_from)."}},
      required=("prompt",), prompt_params=("prompt",), template_vars=("options",),
      ports=(Port("options_from", "in", "Key holding the list of options."),
             Port("output", "out", "Where to write the chosen option.", "choice")), llm=True, answers="letter")
class LLMChoice(EngineBehaviour):
    """``llm_choice``: the model picks one of several options by letter."""
    def run(self) -> Status:
        """Write the option with the highest letter probability; SUCCESS."""
        options = self.params.get("options") or self.read("options_from") or []
        letters = option_labels(len(options))
        listed = [{"letter": letter, "title": str(option)} for letter, option in zip(letters, options)]
        messages = self.runtime.messages(self, self.params["prompt"], {"options": listed})
        probs = self.runtime.llm.choice(self.path, messages, letters)
        best = max(letters, key=lambda letter: probs[letter])
        self.write("output", options[letters.index(best)])
        self.runtime.note(self, probs=probs, choice=best)
        return Status.SUCCESS


@leaf("llm_text", "action",
      "Let the LLM write text (a question, an explanation) and store it; text that fails the guard (empty, "
      "too long, looping), or a model whose calibration found its text unusable here, gets `fallback`.",
      params={"prompt": PROMPT,
              "max_tokens": {"type": "integer", "minimum": 1, "maximum": 2048, "default": 160,
                             "description": "Upper bound on the length of the text."},
              "fallback": {"type": "string",
                           "description": "Jinja2 template said instead when the model's text is refused or "
                                          "the model cannot write this text well (calibrated)."}},
      required=("prompt",), prompt_params=("prompt",), template_params=("fallback",),
      ports=(Port("output", "out", "Where to store the text.", "reply"),), llm=True, answers="text")
class LLMText(EngineBehaviour):
    """``llm_text``: the model writes a text, guarded, with a fallback."""
    def run(self) -> Status:
        """Write the model's text, or the fallback when the model may not write or its text fails the guard."""
        fallback = self.params.get("fallback")
        usable, why = self.runtime.scorers.model_writes(self.params["prompt"])
        if fallback and not usable:
            return self._fallback(why)
        messages = self.runtime.messages(self, self.params["prompt"])
        try:
            text = self.runtime.llm.text(self.path, messages, self.params.get("max_tokens", 160))
        except LLMError as exc:
            if not fallback or exc.kind == "budget":
                raise
            return self._fallback(f"the model gave no text ({exc})")
        problem = textguard.problem(text)
        if problem and fallback:
            return self._fallback(f"the model's text {problem}")
        if problem:
            self.runtime.note(self, text_problem=problem)
        self.write("output", text)
        return Status.SUCCESS

    def _fallback(self, why: str) -> Status:
        self.write("output", self.runtime.render(self, self.params["fallback"]))
        self.runtime.note(self, text="template", why=why)
        return Status.SUCCESS


@leaf("llm_json", "action",
      "Let the LLM produce JSON that must match a schema (a plan or an edit), grammar-constrained where possible.",
      params={"prompt": PROMPT,
              "schema": {"enum": ["plan", "edit"],
                         "description": "Which output schema: a plan (action sequence) or an edit of a known task."}},
      required=("prompt", "schema"), prompt_params=("prompt",), template_vars=("errors",),
      ports=(Port("output", "out", "Where to store the parsed JSON.", "plan"),
             Port("feedback", "in", "Key with the checker's messages from the last attempt.", "plan_errors")),
      llm=True, answers="json")
class LLMJson(EngineBehaviour):
    """``llm_json``: the model writes a plan or an edit as JSON."""
    def run(self) -> Status:
        """Write the model's JSON; FAILURE when the model may not write or its answer does not parse (fed back)."""
        domain = self.runtime.domain
        schema = plan_schema(domain) if self.params["schema"] == "plan" else edit_schema(domain)
        errors = self.read("feedback") or []
        usable, why = self.runtime.scorers.model_writes(self.params["prompt"], checked=True)
        if not usable:
            self.runtime.note(self, skipped=why)
            return Status.FAILURE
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
