"""Cassettes: record a real model's raw answers once, replay them in tests (deterministic, no model).

A recording is keyed by the node path and a hash of the prompt and call options, so a changed prompt is a
missing recording, which fails loudly and names the node, instead of silently answering something else.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict
from pathlib import Path

from ..errors import EngineError
from .base import Backend, Raw, prompt_hash


class MissingRecording(EngineError):
    """A replayed call that was never recorded (the prompt or the tree changed): re-record the cassette."""


def _key(node: str, messages, max_tokens: int, logprobs: bool, schema) -> str:
    return f"{node}#{prompt_hash(messages, max_tokens=max_tokens, logprobs=logprobs, schema=schema)}"


def load_cassette(path: Path) -> dict:
    if not path.is_file():
        return {"model": None, "recordings": {}}
    return json.loads(path.read_text(encoding="utf-8"))


class ReplayLLM(Backend):
    """Answers from a cassette file; ``has_logprobs`` as the recorded model had."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        if not self.path.is_file():
            raise MissingRecording(f"cassette {self.path} is missing; record it with --record")
        data = load_cassette(self.path)
        self.recordings = data["recordings"]
        self.model = f"replay:{data.get('model')}"
        self.has_logprobs = bool(data.get("has_logprobs"))

    def raw(self, node, messages, *, max_tokens, logprobs=False, schema=None) -> Raw:
        key = _key(node, messages, max_tokens, logprobs, schema)
        if key not in self.recordings:
            raise MissingRecording(
                f"no recording for node '{node}' (prompt {key.split('#')[1]}) in {self.path}; the prompt or "
                f"the conversation changed: re-record with --record")
        return Raw(**self.recordings[key])


class RecordingLLM(Backend):
    """Passes calls to a real back end and writes every answer to a cassette (saved after each call).

    A call already in the cassette (same node, same prompt) is answered from it: at temperature 0 the model
    would say the same, so an interrupted recording resumes where it stopped.
    """

    def __init__(self, backend: Backend, path: str | Path):
        self.backend, self.path = backend, Path(path)
        self.model, self.has_logprobs = backend.model, backend.has_logprobs
        self.data = load_cassette(self.path)
        self.data.update(model=backend.model, has_logprobs=backend.has_logprobs)
        self._save()  # a run that needs no call still leaves its (empty) cassette

    def _save(self) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.path.write_text(json.dumps(self.data, indent=1, sort_keys=True, ensure_ascii=False) + "\n",
                             encoding="utf-8")

    def raw(self, node, messages, *, max_tokens, logprobs=False, schema=None) -> Raw:
        key = _key(node, messages, max_tokens, logprobs, schema)
        if key in self.data["recordings"]:
            return Raw(**self.data["recordings"][key])
        started = time.perf_counter()
        raw = self.backend.raw(node, messages, max_tokens=max_tokens, logprobs=logprobs, schema=schema)
        raw.seconds = round(time.perf_counter() - started, 3)
        self.data["recordings"][key] = asdict(raw)
        self._save()
        return raw
