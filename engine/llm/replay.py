"""Cassettes: record a real model's raw answers once, replay them in tests (deterministic, no model).

A recording is keyed by the node path and a hash of the prompt and call options, so a changed prompt is a
missing recording, which fails loudly and names the node, instead of silently answering something else.
"""

from __future__ import annotations

import json
import os
import re
import time
import warnings
from dataclasses import asdict, fields
from pathlib import Path
from typing import Any

from ..config.source import read_bytes
from ..errors import ConfigErrors, EngineError, shorten
from .base import Backend, Raw, prompt_hash

MAX_CASSETTE_BYTES = 256 << 20  # 256 MiB; the largest shipped cassette is 0.8 MB
_RAW_FIELDS = {f.name for f in fields(Raw)}


class MissingRecording(EngineError):
    """A replayed call that was never recorded (the prompt or the tree changed): re-record the cassette."""


class CassetteError(EngineError):
    """A cassette file that cannot be used: unreadable, not JSON, cut short, or not shaped like a cassette."""


class CassetteWarning(UserWarning):
    """A cassette was repaired on load (``--record`` resuming onto one cut short)."""


def _key(node: str, messages, max_tokens: int, logprobs: bool, schema) -> str:
    return f"{node}#{prompt_hash(messages, max_tokens=max_tokens, logprobs=logprobs, schema=schema)}"


_GAP = re.compile(r"[\s,:]*")


def _salvage(text: str) -> dict:
    """What parses of a cassette cut short: its header and every complete recording before the cut.

    Relies on the layout ``_save`` writes (keys sorted, so ``recordings`` comes last)."""
    decoder = json.JSONDecoder()
    data: dict[str, Any] = {"recordings": {}}

    def value_at(at: int) -> tuple[Any, int]:
        gap = _GAP.match(text, at)
        assert gap is not None  # the pattern matches the empty string
        return decoder.raw_decode(text, gap.end())

    for key in ("has_logprobs", "model"):
        if (at := text.find(f'"{key}":')) >= 0:
            try:
                data[key] = value_at(at + len(key) + 2)[0]
            except json.JSONDecodeError:
                pass
    at = text.find("{", text.find('"recordings":')) + 1 if '"recordings":' in text else 0
    while at:
        try:
            key, at = value_at(at)
            value, at = value_at(at)
        except json.JSONDecodeError:
            break
        data["recordings"][key] = value
    return data


def _checked(data: object, path: Path) -> dict:
    """A cassette's data, or ``CassetteError`` saying what is wrong with its shape."""
    if not isinstance(data, dict) or not isinstance(data.get("recordings"), dict):
        raise CassetteError(f"cassette {path} is not a cassette: expected a JSON object with a 'recordings' "
                            "object (record one with --record)")
    for key, recording in data["recordings"].items():
        if not isinstance(recording, dict) or not isinstance(recording.get("text"), str) \
                or not set(recording) <= _RAW_FIELDS:
            raise CassetteError(f"cassette {path}: recording '{shorten(key)}' is not an answer (expected an "
                                f"object with 'text' and only {', '.join(sorted(_RAW_FIELDS))}); record it again")
    return data


def load_cassette(path: Path, resume: bool = False) -> dict:
    """A cassette's data, checked; a missing file is an empty cassette.

    A damaged cassette is a one-line ``CassetteError``, except that with ``resume`` (``--record``) one cut
    short keeps every recording that parses, with a ``CassetteWarning``: the rest are recorded again.
    """
    if not os.path.lexists(path):
        return {"model": None, "recordings": {}}
    try:
        text = read_bytes(path, MAX_CASSETTE_BYTES).decode("utf-8")
    except ConfigErrors as exc:
        raise CassetteError(f"cassette {path}: {exc.errors[0].message}") from None
    except UnicodeDecodeError:
        raise CassetteError(f"cassette {path} is not UTF-8 text: record it again") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        if not resume:
            raise CassetteError(f"cassette {path} is not valid JSON ({exc.msg} at line {exc.lineno}, column "
                                f"{exc.colno}): cut short? --record resumes onto it and keeps what parses") from None
        data = _salvage(text)
        warnings.warn(f"cassette {path} was cut short ({exc.msg} at line {exc.lineno}): kept "
                      f"{len(data['recordings'])} recordings; the rest are recorded again", CassetteWarning,
                      stacklevel=3)
    return _checked(data, path)


class ReplayLLM(Backend):
    """Answers from a cassette file; ``has_logprobs`` as the recorded model had."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        if not os.path.lexists(self.path):
            raise MissingRecording(f"cassette {self.path} is missing; record it with --record")
        data = load_cassette(self.path)
        self.recordings = data["recordings"]
        self.model = f"replay:{data.get('model')}"
        self.has_logprobs = bool(data.get("has_logprobs"))

    def raw(self, node, messages, *, max_tokens, logprobs=False, schema=None) -> Raw:
        """The recorded answer; MissingRecording when the prompt was not recorded."""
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
        self.data = load_cassette(self.path, resume=True)
        self.data.update(model=backend.model, has_logprobs=backend.has_logprobs)
        self._save()  # a run that needs no call still leaves its (empty) cassette

    def _save(self) -> None:
        """Write the whole cassette to a temporary file and rename it over the old one: a run killed
        mid-write leaves the previous cassette, never half of one."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        partial = self.path.with_name(self.path.name + ".partial")
        partial.write_text(json.dumps(self.data, indent=1, sort_keys=True, ensure_ascii=False) + "\n",
                           encoding="utf-8")
        os.replace(partial, self.path)

    def raw(self, node, messages, *, max_tokens, logprobs=False, schema=None) -> Raw:
        """The recorded answer if any, else the back end's, recorded and saved."""
        key = _key(node, messages, max_tokens, logprobs, schema)
        if key in self.data["recordings"]:
            return Raw(**self.data["recordings"][key])
        started = time.perf_counter()
        raw = self.backend.raw(node, messages, max_tokens=max_tokens, logprobs=logprobs, schema=schema)
        raw.seconds = round(time.perf_counter() - started, 3)
        self.data["recordings"][key] = asdict(raw)
        self._save()
        return raw
