"""The litellm back end: any provider by model string, and the embedded llama.cpp default.

litellm is imported lazily (it takes seconds) and always with its local cost map, so it never reaches
for the network (which also made the process abort at exit).
"""

from __future__ import annotations

import os
from functools import cache
from typing import Any

from .base import Backend, LLMError, Raw

DEFAULT_MODEL = "embedded/smollm2"


@cache
def import_litellm():
    """litellm, imported once, offline, with the ``embedded`` provider registered."""
    os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")
    import litellm

    from .embedded import EmbeddedLlama

    litellm.suppress_debug_info = True
    litellm.drop_params = True  # providers without logprobs/response_format: we fall back to strict parsing
    litellm.custom_provider_map = [p for p in litellm.custom_provider_map if p.get("provider") != "embedded"] + [
        {"provider": "embedded", "custom_handler": EmbeddedLlama()}]
    return litellm


class LiteLLM(Backend):
    """Any litellm model string: ``gpt-4o-mini``, ``ollama/llama3.2``, ``openai/<name>`` with ``api_base``,
    or ``embedded/smollm2`` / ``embedded/path/to/model.gguf`` (in-process llama.cpp)."""

    def __init__(self, model: str = DEFAULT_MODEL, *, api_base: str | None = None, api_key: str | None = None,
                 timeout: float = 60.0, temperature: float = 0.0, num_retries: int = 2):
        self.model, self.api_base, self.api_key = model, api_base, api_key
        self.timeout, self.temperature, self.num_retries = timeout, temperature, num_retries
        self.has_logprobs = model.startswith("embedded/")

    def raw(self, node, messages, *, max_tokens, logprobs=False, schema=None) -> Raw:
        litellm = import_litellm()
        kwargs: dict[str, Any] = {"model": self.model, "messages": messages, "temperature": self.temperature,
                                  "max_tokens": max_tokens, "timeout": self.timeout,
                                  "num_retries": self.num_retries}
        if self.api_base:
            kwargs["api_base"] = self.api_base
        if self.api_key:
            kwargs["api_key"] = self.api_key
        if logprobs:
            kwargs.update(logprobs=True, top_logprobs=20)
        if schema is not None:
            kwargs["response_format"] = {"type": "json_schema",
                                         "json_schema": {"name": "answer", "schema": schema, "strict": False}}
        try:
            response = litellm.completion(**kwargs)
        except litellm.Timeout as exc:
            raise LLMError("timeout", f"{self.model} did not answer within {self.timeout:g} s") from exc
        except Exception as exc:  # every provider failure becomes one defined error
            raise LLMError("provider", f"{self.model}: {type(exc).__name__}: {str(exc)[:200]}") from exc
        return _raw(response)


def _raw(response: Any) -> Raw:
    choice = response.choices[0]
    text = choice.message.content or ""
    top = None
    logprobs = getattr(choice, "logprobs", None)
    content = getattr(logprobs, "content", None) if logprobs is not None else None
    if content is None and isinstance(logprobs, dict):
        content = logprobs.get("content")
    if content:
        top = []
        for token in content:
            alternatives = _get(token, "top_logprobs") or []
            entry = {_get(alt, "token"): _get(alt, "logprob") for alt in alternatives}
            entry.setdefault(_get(token, "token"), _get(token, "logprob"))
            top.append(entry)
    usage = getattr(response, "usage", None)
    return Raw(text, top, getattr(usage, "prompt_tokens", 0) or 0, getattr(usage, "completion_tokens", 0) or 0)


def _get(obj: Any, name: str) -> Any:
    return obj.get(name) if isinstance(obj, dict) else getattr(obj, name, None)
