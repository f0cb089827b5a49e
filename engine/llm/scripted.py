"""A scripted LLM for tests (a test double, never used by the product): answers chosen by node path."""

from __future__ import annotations

import fnmatch
from collections.abc import Callable
from typing import Any

from .base import Backend, LLMError, Raw

Answer = str | Raw | LLMError | Callable[[list[dict[str, str]]], Any]


class ScriptedLLM(Backend):
    """Answer each call from the first matching node-path glob; unmatched calls fail loudly.

    An answer is text, a ``Raw``, an ``LLMError`` to raise, or a function of the messages; a list of
    answers is consumed one per call.
    """

    model = "scripted"
    scorers = "llm"  # it scripts every node's answer: heads must not overrule it

    def __init__(self, script: dict[str, Answer | list[Answer]], default: Answer | None = None):
        self.script = {k: (list(v) if isinstance(v, list) else v) for k, v in script.items()}
        self.default = default
        self.seen: list[tuple[str, list[dict[str, str]]]] = []

    def raw(self, node, messages, *, max_tokens, logprobs=False, schema=None) -> Raw:
        """The next scripted answer for ``node`` (a callable is called with the messages; an LLMError is raised)."""
        self.seen.append((node, messages))
        answer = self._lookup(node)
        if isinstance(answer, list):
            if not answer:
                raise AssertionError(f"scripted LLM: no answers left for node '{node}'")
            answer = answer.pop(0)
        if callable(answer) and not isinstance(answer, (str, Raw, LLMError)):
            answer = answer(messages)
        if isinstance(answer, LLMError):
            raise answer
        return answer if isinstance(answer, Raw) else Raw(str(answer))

    def _lookup(self, node: str) -> Answer | list[Answer]:
        for pattern, answer in self.script.items():
            if fnmatch.fnmatchcase(node, pattern):
                return answer
        if self.default is not None:
            return self.default
        raise AssertionError(f"scripted LLM: no answer for node '{node}'")
