"""The LLM interface the nodes use: yes/no, letter choice, text and JSON, all built on one ``raw`` call.

Back ends (litellm, replay cassettes, scripted test doubles) implement only ``raw``; scoring and strict
parsing live here, once. ``Gateway`` adds what a session needs around any back end: a per-turn call
budget and deadline, a cap on answer length, a check of what the back end returned, an in-session cache
of identical calls and a record of every call.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
import time
from contextvars import ContextVar
from dataclasses import dataclass, field
from typing import Any

from ..errors import EngineError

YES = ("yes",)
NO = ("no",)
# The most characters of an answer the engine reads. Every node asks for at most 2,048 tokens (~8,000
# characters); a provider that ignores max_tokens must not make the robot say, store or re-parse megabytes.
# A longer answer is cut here and its Call says how long it was (``truncated``).
MAX_ANSWER_CHARS = 8192
MAX_SCORED_STEPS = 64  # scoring reads the first step's log-probabilities only
_DEADLINE: ContextVar[float | None] = ContextVar("bt_action_turn_deadline", default=None)


def seconds_left() -> float | None:
    """Seconds left before the current turn's deadline (None: no deadline); back ends bound a call by it."""
    deadline = _DEADLINE.get()
    return None if deadline is None else deadline - time.monotonic()


class LLMError(EngineError):
    """An LLM call that gave no usable answer. ``kind``: provider, timeout, unparseable, budget,
    no_logprobs, context (the prompt cannot fit the model's context; found before the call)."""

    def __init__(self, kind: str, message: str):
        self.kind = kind
        super().__init__(f"{kind}: {message}")


@dataclass
class Raw:
    """What a back end returns: the text, and per generated token the top log-probabilities (if any)."""

    text: str
    top_logprobs: list[dict[str, float]] | None = None
    prompt_tokens: int = 0
    completion_tokens: int = 0
    seconds: float | None = None  # set by a replayed recording: how long the real call took


@dataclass
class Call:
    """One LLM call as recorded on the trace and in the transcript."""

    node: str
    kind: str
    prompt_hash: str
    seconds: float
    prompt_tokens: int = 0
    completion_tokens: int = 0
    cached: bool = False
    text: str = ""
    p_yes: float | None = None
    probs: dict[str, float] | None = None
    error: str | None = None
    truncated: int | None = None  # the answer's real length when it was cut to MAX_ANSWER_CHARS

    def as_dict(self) -> dict[str, Any]:
        """The call's fields that are set, as plain data."""
        return {k: v for k, v in self.__dict__.items() if v is not None}


def prompt_hash(messages: list[dict[str, str]], **options: Any) -> str:
    """A short stable hash of the messages and call options."""
    blob = json.dumps({"messages": messages, "options": options}, sort_keys=True, ensure_ascii=False)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


class Backend:
    """A model that answers chat messages. Subclasses implement ``raw``."""

    model: str = "?"
    has_logprobs: bool = False

    def raw(self, node: str, messages: list[dict[str, str]], *, max_tokens: int, logprobs: bool = False,
            schema: dict[str, Any] | None = None) -> Raw:
        """The model's answer to ``messages`` for ``node``: with top logprobs if asked, to ``schema`` if given."""
        raise NotImplementedError


def _first_word(text: str) -> str:
    match = re.match(r"\W*([A-Za-z]+)", text)
    return match.group(1).lower() if match else ""


def _mass(top: dict[str, float], words: tuple[str, ...]) -> float:
    return sum(math.exp(lp) for token, lp in top.items() if token.strip().lower() in words)


def checked(raw: Any) -> Raw:
    """``raw`` if it is a well-formed answer (text; log-probabilities <= 0 by string tokens), its text cut to
    ``MAX_ANSWER_CHARS``; else ``LLMError("unparseable")`` saying what is malformed."""
    if not isinstance(raw, Raw):
        raise LLMError("unparseable", f"malformed answer: expected text, got {type(raw).__name__}")
    if not isinstance(raw.text, str):
        raise LLMError("unparseable", f"malformed answer: the text is {type(raw.text).__name__}, not a string")
    top = raw.top_logprobs
    if top is not None:
        if not isinstance(top, list) or not all(isinstance(step, dict) for step in top[:MAX_SCORED_STEPS]):
            raise LLMError("unparseable", "malformed answer: log-probabilities are not a list of token maps")
        top = [dict(_logprob(token, lp) for token, lp in step.items()) for step in top[:MAX_SCORED_STEPS]]
    text = raw.text[:MAX_ANSWER_CHARS]
    return Raw(text, top, raw.prompt_tokens, raw.completion_tokens, raw.seconds)


def _logprob(token: Any, lp: Any) -> tuple[str, float]:
    """A (token, log-probability) pair of an answer, checked: a string token and a finite value <= 0 (a
    rounding error above 0 is taken as 0)."""
    if not isinstance(token, str):
        raise LLMError("unparseable", f"malformed answer: a log-probability's token is {token!r}")
    if isinstance(lp, bool) or not isinstance(lp, (int, float)) or not math.isfinite(lp) or lp > 1e-3:
        raise LLMError("unparseable", f"malformed answer: log-probability {lp!r} of token {token[:20]!r}")
    return token, min(float(lp), 0.0)


def score_yes_no(raw: Raw) -> float:
    """P(yes) from the first token's distribution, or 1/0 from a strictly parsed 'yes'/'no'."""
    if raw.top_logprobs:
        first = raw.top_logprobs[0]
        yes, no = _mass(first, YES), _mass(first, NO)
        if yes + no > 0:
            return yes / (yes + no)
    word = _first_word(raw.text)
    if word in YES:
        return 1.0
    if word in NO:
        return 0.0
    raise LLMError("unparseable", f"expected 'yes' or 'no', got {raw.text[:60]!r}")


def score_letters(raw: Raw, letters: list[str]) -> dict[str, float]:
    """Normalised probability of each option letter, from the first token or a strictly parsed letter."""
    if raw.top_logprobs:
        first = raw.top_logprobs[0]
        mass = {letter: _mass(first, (letter.lower(),)) for letter in letters}
        total = sum(mass.values())
        if total > 0:
            return {letter: p / total for letter, p in mass.items()}
    match = re.match(r"\W*([A-Za-z])\b", raw.text)
    letter = match.group(1).upper() if match else ""
    if letter in letters:
        return {x: float(x == letter) for x in letters}
    raise LLMError("unparseable", f"expected one of the letters {', '.join(letters)}, got {raw.text[:60]!r}")


def parse_json(raw: Raw, schema: dict[str, Any]) -> Any:
    """The JSON object in the answer, validated against ``schema``."""
    from jsonschema import Draft202012Validator

    text = raw.text.strip()
    text = re.sub(r"^```(?:json)?\s*|\s*```$", "", text)
    try:
        value = json.loads(text)
    except json.JSONDecodeError as exc:
        raise LLMError("unparseable", f"not valid JSON ({exc.msg} at char {exc.pos})") from None
    problems = sorted(Draft202012Validator(schema).iter_errors(value), key=lambda e: list(e.path))
    if problems:
        where = "/".join(map(str, problems[0].path)) or "top level"
        raise LLMError("unparseable", f"JSON does not match the schema at {where}: {problems[0].message}")
    return value


@dataclass
class Gateway:
    """A session's access to its back end: budget and deadline per turn, cache, retries on unparseable
    answers, records.

    Args:
        backend: the model.
        budget: most calls in one turn (cache hits are free; an unparseable answer is cached too, so a
            re-ticked node does not ask the same question again).
        retries: extra attempts after an unparseable answer.
        require_logprobs: refuse scored answers without log-probabilities (calibration needs them) instead
            of falling back to 1/0 from the parsed word.
        turn_seconds: the most seconds of LLM calls in one turn (None: no bound); a turn past it ends with
            ``LLMError("timeout")``, and a back end that can bound a call is told what is left
            (``seconds_left``).
    """

    backend: Backend
    budget: int = 12
    retries: int = 1
    require_logprobs: bool = False
    turn_seconds: float | None = None
    calls: list[Call] = field(default_factory=list)
    _cache: dict[str, tuple[Raw | None, Any]] = field(default_factory=dict)  # (None, LLMError): no answer
    _turn_calls: int = 0
    _deadline: float | None = None

    def start_turn(self) -> None:
        """Start a turn: reset its call count, its calls and its deadline."""
        self._turn_calls = 0
        self.calls = []
        self._deadline = None if self.turn_seconds is None else time.monotonic() + self.turn_seconds

    def _check_deadline(self) -> None:
        if self._deadline is not None and time.monotonic() >= self._deadline:
            raise LLMError("timeout", f"the turn took more than {self.turn_seconds:g} s of LLM calls")

    def _call(self, node: str, messages, **options) -> tuple[Raw, int]:
        """One back-end call, told the turn's deadline: its answer checked and capped, and its real length."""
        token = _DEADLINE.set(self._deadline)
        try:
            raw = self.backend.raw(node, messages, **options)
        finally:
            _DEADLINE.reset(token)
        self._check_deadline()
        answer = checked(raw)
        return answer, len(raw.text)

    def _ask(self, node: str, kind: str, messages, parse, *, max_tokens: int, logprobs: bool = False,
             schema: dict | None = None):
        key = prompt_hash(messages, kind=kind, max_tokens=max_tokens, schema=schema, model=self.backend.model)
        if key in self._cache:
            raw, value = self._cache[key]
            if isinstance(value, LLMError):  # the same prompt gave no usable answer before: it will not now
                self.calls.append(Call(node, kind, key, 0.0, cached=True, error=str(value)))
                raise value
            assert raw is not None  # a cached answer has its reply
            self.calls.append(self._record(node, kind, key, 0.0, raw, value, cached=True))
            return value, raw
        last_error: LLMError | None = None
        for _ in range(1 + self.retries):
            if self._turn_calls >= self.budget:
                raise LLMError("budget", f"more than {self.budget} LLM calls in one turn")
            self._check_deadline()
            self._turn_calls += 1
            started = time.perf_counter()
            try:
                raw, length = self._call(node, messages, max_tokens=max_tokens, logprobs=logprobs, schema=schema)
                if logprobs and self.require_logprobs and not raw.top_logprobs:
                    raise LLMError("no_logprobs", f"{self.backend.model} returned no log-probabilities; "
                                                  f"calibration needs a model that reports them (llama.cpp, "
                                                  f"OpenAI, vLLM...)")
                value = parse(raw)
            except LLMError as exc:
                self.calls.append(Call(node, kind, key, time.perf_counter() - started, error=str(exc)))
                last_error = exc
                if exc.kind != "unparseable":
                    raise
                continue
            seconds = raw.seconds if raw.seconds is not None else time.perf_counter() - started
            call = self._record(node, kind, key, seconds, raw, value)
            call.truncated = length if length > MAX_ANSWER_CHARS else None
            self.calls.append(call)
            self._cache[key] = (raw, value)
            return value, raw
        self._cache[key] = (None, last_error)
        raise last_error  # type: ignore[misc]

    @staticmethod
    def _record(node, kind, key, seconds, raw: Raw, value, cached=False) -> Call:
        call = Call(node, kind, key, seconds, raw.prompt_tokens, raw.completion_tokens, cached, raw.text)
        if kind == "yes_no":
            call.p_yes = round(value, 4)
        elif kind == "letter":
            call.probs = {k: round(v, 4) for k, v in value.items()}
        return call

    def yes_no(self, node: str, messages, reason: bool = False) -> tuple[float, str]:
        """P(yes), and (when ``reason``) the text after the answer word from the same call."""
        p, raw = self._ask(node, "yes_no", messages, score_yes_no, max_tokens=48 if reason else 1,
                           logprobs=True)
        rest = re.sub(r"^\W*[A-Za-z]+[\s.,:;!-]*", "", raw.text.strip(), count=1) if reason else ""
        return p, rest.strip()

    def choice(self, node: str, messages, letters: list[str]) -> dict[str, float]:
        """The probability of each option letter, from one one-token call."""
        value, _ = self._ask(node, "letter", messages, lambda raw: score_letters(raw, letters), max_tokens=1,
                             logprobs=True)
        return value

    def text(self, node: str, messages, max_tokens: int = 160) -> str:
        """The model's free-text answer (an empty one is retried as unparseable)."""
        def parse(raw: Raw) -> str:
            if not raw.text.strip():
                raise LLMError("unparseable", "empty answer")
            return raw.text.strip()

        value, _ = self._ask(node, "text", messages, parse, max_tokens=max_tokens)
        return value

    def json(self, node: str, messages, schema: dict[str, Any], max_tokens: int = 400) -> Any:
        """The model's answer as JSON, validated against ``schema``."""
        value, _ = self._ask(node, "json", messages, lambda raw: parse_json(raw, schema), max_tokens=max_tokens,
                             schema=schema)
        return value
