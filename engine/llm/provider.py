"""The litellm back end: any provider by model string, and the embedded llama.cpp default.

litellm is imported lazily (it takes seconds) and always with its local cost map, so it never reaches
for the network (which also made the process abort at exit).

A call is bounded in time as a whole: ``timeout`` seconds (less where the turn's deadline is nearer) for
every attempt together. Transient failures (connection refused or reset, HTTP 408/409/429/5xx) are retried
with tenacity; the openai client's own retries are off, so nothing multiplies the bound. Every failure is
an ``LLMError`` that says what really happened: connection refused, the HTTP status and the server's
message, an HTML page where an API was expected, a timeout, a malformed answer.
"""

from __future__ import annotations

import math
import os
import re
import time
from functools import cache
from typing import Any

from .base import MAX_SCORED_STEPS, Backend, LLMError, Raw, seconds_left

DEFAULT_MODEL = "embedded/smollm2"
NO_KEY = "sk-no-key-needed"  # what a local OpenAI-compatible server (llama.cpp, vLLM, LM Studio) is given
TRANSIENT_STATUS = {408, 409, 429, 500, 502, 503, 504}
MIN_ATTEMPT_SECONDS = 0.2  # no retry is started with less time than this left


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


class _Transient(LLMError):
    """A failure worth another attempt (the server may answer next time)."""


class LiteLLM(Backend):
    """Any litellm model string: ``gpt-4o-mini``, ``ollama/llama3.2``, ``openai/<name>`` with ``api_base``,
    or ``embedded/smollm2`` / ``embedded/path/to/model.gguf`` (in-process llama.cpp).

    Args:
        api_key: the provider's key; by default litellm reads the provider's usual variable
            (``OPENAI_API_KEY``, ``ANTHROPIC_API_KEY``...). ``openai/...`` with an ``api_base`` and no key
            anywhere gets a dummy key, as local OpenAI-compatible servers need none.
        timeout: seconds for one call, all its attempts together.
        num_retries: extra attempts after a transient failure, within ``timeout``.
    """

    def __init__(self, model: str = DEFAULT_MODEL, *, api_base: str | None = None, api_key: str | None = None,
                 timeout: float = 60.0, temperature: float = 0.0, num_retries: int = 2):
        self.model, self.api_base = model, api_base
        self.api_key = api_key or _default_key(model, api_base)
        self.timeout, self.temperature, self.num_retries = timeout, temperature, num_retries
        self.has_logprobs = model.startswith("embedded/")
        self._window: tuple[int | None, str] | None = None

    def raw(self, node, messages, *, max_tokens, logprobs=False, schema=None) -> Raw:
        """The answer of the litellm model, within the timeout and the turn's deadline."""
        import tenacity

        litellm = import_litellm()
        kwargs: dict[str, Any] = {"model": self.model, "messages": messages, "temperature": self.temperature,
                                  "max_tokens": max_tokens, "num_retries": 0, "max_retries": 0}
        if self.api_base:
            kwargs["api_base"] = self.api_base
        if self.api_key:
            kwargs["api_key"] = self.api_key
        if logprobs:
            kwargs.update(logprobs=True, top_logprobs=20)
        if schema is not None:
            kwargs["response_format"] = {"type": "json_schema",
                                         "json_schema": {"name": "answer", "schema": schema, "strict": False}}
        self._check_fits(node, messages, max_tokens)
        left = seconds_left()
        seconds = self.timeout if left is None else max(0.0, min(self.timeout, left))
        deadline = time.monotonic() + seconds

        def attempt() -> Raw:
            kwargs["timeout"] = max(deadline - time.monotonic(), 0.01)
            try:
                response = litellm.completion(**kwargs)
            except Exception as exc:  # every provider failure becomes one defined error
                raise self._error(exc, seconds) from exc
            return self._parse(response)

        retrying = tenacity.Retrying(
            retry=tenacity.retry_if_exception_type(_Transient), reraise=True,
            stop=lambda state: (state.attempt_number > self.num_retries
                                or deadline - time.monotonic() < MIN_ATTEMPT_SECONDS),
            wait=lambda state: min(0.25 * 2 ** (state.attempt_number - 1),
                                   max(deadline - time.monotonic() - MIN_ATTEMPT_SECONDS, 0.0)))
        return retrying(attempt)

    def context_window(self) -> tuple[int | None, str]:
        """The model's context in tokens (None when unknown) and what sets it, looked up once per back end
        (every call checks its prompt against it)."""
        if self._window is None:
            self._window = self._look_up_window()
        return self._window

    def _look_up_window(self) -> tuple[int | None, str]:
        if self.model.startswith("embedded/"):
            from .embedded import N_CTX

            return N_CTX, "BT_ACTION_N_CTX (default 4096; each doubling costs the embedded model about twice the " \
                          "memory of its KV cache and slower calls)"
        if os.environ.get("BT_ACTION_N_CTX"):
            return int(os.environ["BT_ACTION_N_CTX"]), "BT_ACTION_N_CTX"
        try:
            info = import_litellm().get_model_info(self.model)
        except Exception:  # litellm knows no such model: nothing to check against
            return None, "BT_ACTION_N_CTX"
        tokens = info.get("max_input_tokens") or info.get("max_tokens")
        return (int(tokens) if isinstance(tokens, int) and tokens > 0 else None), \
            "the provider's model card (BT_ACTION_N_CTX overrides it)"

    def count_tokens(self, messages: list[dict[str, str]]) -> int:
        """The prompt's length in the model's tokens (the embedded model's own tokenizer; litellm's counter
        for the others, which falls back to an estimate)."""
        if self.model.startswith("embedded/"):
            from .embedded import load

            llm = load(self.model.split("/", 1)[1])
            text = "".join(f"<|im_start|>{m['role']}\n{m['content']}<|im_end|>\n" for m in messages)
            return len(llm.tokenize(text.encode("utf-8", errors="replace"), add_bos=False, special=True)) + 3
        try:
            return int(import_litellm().token_counter(model=self.model, messages=messages))
        except Exception:  # no tokenizer for this model: about four characters a token
            return sum(len(m.get("content", "")) for m in messages) // 4 + 4 * len(messages)

    def _check_fits(self, node: str, messages: list[dict[str, str]], max_tokens: int) -> None:
        """``LLMError("context")`` before the call when the prompt and the answer cannot fit the context."""
        window, setting = self.context_window()
        if window is None:
            return
        used = self.count_tokens(messages)
        if used + max_tokens > window:
            raise LLMError("context", f"the prompt of {node} is {used} tokens and its answer may take {max_tokens}, "
                                      f"but {self.model} reads at most {window}; set a larger context with "
                                      f"{setting}, or shorten the tree's prompts (the catalogue part is bounded "
                                      f"by the shortlist)")

    def _error(self, exc: Exception, seconds: float) -> LLMError:
        """The failure as an ``LLMError`` naming its real cause."""
        where = f"{self.model}" + (f" at {self.api_base}" if self.api_base else "")
        kind, cause, transient = describe(exc)
        if kind == "timeout":
            return LLMError("timeout", f"{where} did not answer within {seconds:g} s")
        if "HTTP 401" in cause or "HTTP 403" in cause:
            cause += " (check --api-key or the provider's API key variable)"
        return (_Transient if transient else LLMError)("provider", f"{where}: {cause}")

    def _parse(self, response: Any) -> Raw:
        try:
            return _raw(response)
        except Exception as exc:  # a malformed answer is the provider's failure, never an internal error
            why = str(exc)[:120] if isinstance(exc, ValueError) else f"{type(exc).__name__}: {str(exc)[:120]}"
            raise LLMError("provider", f"{self.model}: malformed answer: {why}") from exc


def _default_key(model: str, api_base: str | None) -> str | None:
    if model.startswith("openai/") and api_base and not os.environ.get("OPENAI_API_KEY"):
        return NO_KEY
    return None


_PREFIX = re.compile(r"^(litellm\.\w+:\s*)?(\w+Error:\s*)?(\w+Exception\s*-\s*)?")
_NETWORK = {"ConnectionRefusedError": "connection refused", "ConnectionResetError": "connection reset by the server",
            "ConnectionAbortedError": "connection aborted", "RemoteProtocolError": "the server closed the connection",
            "gaierror": "unknown host", "SSLError": "TLS error"}


def _chain(exc: BaseException | None) -> list[BaseException]:
    seen: list[BaseException] = []
    while exc is not None and exc not in seen and len(seen) < 12:
        seen.append(exc)
        exc = exc.__cause__ or exc.__context__
    return seen


def describe(exc: BaseException) -> tuple[str, str, bool]:
    """(kind, the real cause in words, whether another attempt may succeed) of a litellm failure."""
    chain = _chain(exc)
    names = [type(e).__name__ for e in chain]
    if any("Timeout" in n or n == "TimeoutError" for n in names):
        return "timeout", "timed out", False
    for e, name in zip(chain, names):
        if name in _NETWORK:
            return "provider", f"cannot connect: {_NETWORK[name]}", name != "gaierror"
    text = " ".join(_PREFIX.sub("", str(exc)).split())
    if re.search(r"<!doctype html|<html", text, re.IGNORECASE):
        return "provider", ("the server answered with an HTML page, not a chat completion (is the API base "
                            f"right, e.g. ending in /v1?): {text[:160]}"), False
    status = getattr(exc, "status_code", None)
    if isinstance(status, int) and "HTTPStatusError" in names:  # litellm sets a status on failures of its own
        return "provider", f"HTTP {status}: {text[:200] or type(exc).__name__}", status in TRANSIENT_STATUS
    return "provider", f"{type(exc).__name__}: {text[:200]}", False


def _raw(response: Any) -> Raw:
    """The text and log-probabilities of a chat completion; ``ValueError`` when it has no answer in it."""
    choices = _get(response, "choices")
    if not isinstance(choices, (list, tuple)) or not choices:
        raise ValueError("no choices in the response")
    message = _get(choices[0], "message")
    if message is None:
        raise ValueError("the first choice has no message")
    text = _get(message, "content") or ""
    if not isinstance(text, str):
        raise ValueError(f"the message content is {type(text).__name__}, not text")
    top = None
    logprobs = _get(choices[0], "logprobs")
    content = _get(logprobs, "content") if logprobs is not None else None
    if content:
        top = []
        for token in content[:MAX_SCORED_STEPS]:
            alternatives = _get(token, "top_logprobs") or []
            entry = {_get(alt, "token"): _get(alt, "logprob") for alt in alternatives}
            entry.setdefault(_get(token, "token"), _get(token, "logprob"))
            top.append(entry)
    usage = _get(response, "usage")
    return Raw(text, top, _count(_get(usage, "prompt_tokens")), _count(_get(usage, "completion_tokens")))


def _count(value: Any) -> int:
    return int(value) if isinstance(value, (int, float)) and math.isfinite(value) and value >= 0 else 0


def _get(obj: Any, name: str) -> Any:
    return obj.get(name) if isinstance(obj, dict) else getattr(obj, name, None)
