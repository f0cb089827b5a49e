"""Tick events (``schemas/tick.schema.json``): what one tick of a session's tree did.

A live session records them exactly with ``TickRecorder`` (py_trees pre/post tick handlers: the nodes in the
order they finished, the notes, LLM calls and prompts of the tick, and the blackboard keys it changed). A saved
transcript that carries no ``ticks`` event (``bt-action chat``, ``run``, ``eval``) has them derived from its
``turn`` events by ``ticks_from_turn``: every tick ends with the root, so the trace splits exactly; notes and
calls go to the first remaining tick that ran their node; blackboard writes are not known there.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from typing import Any

from ..llm.base import Backend, Raw

SCHEMA_NAME = "tick"


def plain(value: Any) -> Any:
    """``value`` as JSON data, or its ``repr`` when it is not plain data."""
    try:
        return json.loads(json.dumps(value))
    except (TypeError, ValueError):
        return repr(value)


def tick_event(turn: int, tick: int, nodes: list[tuple[str, str]], notes: list[dict], calls: list[dict],
               writes: dict[str, Any] | None = None, prompts: dict[str, Any] | None = None,
               at: float | None = None) -> dict[str, Any]:
    """One tick event as the schema describes it (``writes`` and ``prompts`` only where known)."""
    event: dict[str, Any] = {"type": "tick", "turn": turn, "tick": tick, "time": at if at is not None else time.time(),
                             "nodes": [{"path": path, "status": status} for path, status in nodes],
                             "notes": [plain(n) for n in notes], "calls": [plain(c) for c in calls]}
    if writes is not None:
        event["writes"] = writes
    if prompts is not None:
        event["prompts"] = prompts
    return event


class PromptCapture(Backend):
    """A session's view of a shared back end that keeps the last messages each node sent (the rendered prompt)."""

    def __init__(self, inner: Backend):
        self.inner = inner
        self.model = inner.model
        self.has_logprobs = inner.has_logprobs
        self.scorers = getattr(inner, "scorers", "auto")
        self.prompts: dict[str, list[dict[str, str]]] = {}

    def raw(self, node: str, messages: list[dict[str, str]], **options: Any) -> Raw:
        """The inner back end's answer, keeping the messages by node."""
        self.prompts[node] = messages
        return self.inner.raw(node, messages, **options)


class TickRecorder:
    """Records a tick event after every tick of ``session``'s tree and hands it to ``listener``.

    ``turn`` numbers the user turn (set it before ``send``); ``events`` holds the ticks of the current turn.
    """

    def __init__(self, session: Any, listener: Callable[[dict[str, Any]], object] | None = None):
        self.session, self.listener = session, listener
        self.turn = 0
        self.events: list[dict[str, Any]] = []
        backend = session.gateway.backend
        self.capture = backend if isinstance(backend, PromptCapture) else None
        self._before: dict[str, Any] = {}
        self._notes = self._calls = 0
        self._turn_object = None
        tree = session.built.tree
        tree.add_pre_tick_handler(self._pre)
        tree.add_post_tick_handler(self._post)

    def start(self, turn: int) -> None:
        """Start recording the ticks of turn ``turn``."""
        self.turn, self.events = turn, []

    def _values(self) -> dict[str, Any]:
        return {k: plain(v) for k, v in self.session.blackboard_values().items()}

    def _pre(self, _tree: Any) -> None:
        runtime = self.session.runtime
        if runtime.turn is not self._turn_object:  # a new turn: its notes and calls start empty
            self._turn_object, self._notes, self._calls = runtime.turn, 0, 0
        self._before = self._values()

    def _post(self, _tree: Any) -> None:
        session = self.session
        paths = session._paths
        nodes = [(paths.get(i, "?"), s.name) for i, s in session._snapshot.visited.items()]
        notes = session.runtime.turn.notes[self._notes:]
        calls = session.gateway.calls[self._calls:]
        self._notes, self._calls = self._notes + len(notes), self._calls + len(calls)
        after = self._values()
        writes = {k: v for k, v in after.items() if self._before.get(k) != v}
        prompts = None
        if self.capture is not None:
            prompts = {c.node: self.capture.prompts[c.node] for c in calls if c.node in self.capture.prompts}
        event = tick_event(self.turn, len(self.events), nodes, notes, [c.as_dict() for c in calls], writes, prompts)
        self.events.append(event)
        if self.listener:
            self.listener(event)


def ticks_from_turn(turn: int, reply: dict[str, Any], calls: list[dict[str, Any]], at: float) -> list[dict]:
    """Tick events derived from a transcript's ``turn`` event (see the module's docstring)."""
    trace = [tuple(step) for step in reply.get("trace") or []]
    root = trace[-1][0] if trace else None
    groups: list[list[tuple[str, str]]] = [[]]
    for path, status in trace:
        groups[-1].append((path, status))
        if path == root:
            groups.append([])
    groups = [g for g in groups if g] or [[]]
    ran = [{path for path, _ in g} for g in groups]

    def assign(items: list[dict], key: str) -> list[list[dict]]:
        out: list[list[dict]] = [[] for _ in groups]
        at_tick = 0
        for item in items:
            found = next((i for i in range(at_tick, len(groups)) if item.get(key) in ran[i]), None)
            at_tick = found if found is not None else at_tick
            out[at_tick].append(item)
        return out

    notes, per_calls = assign(list(reply.get("notes") or []), "node"), assign(list(calls or []), "node")
    return [tick_event(turn, i, g, notes[i], per_calls[i], at=at) for i, g in enumerate(groups)]


def transcript_timeline(lines: list[dict[str, Any]]) -> dict[str, Any]:
    """A saved transcript as the viewer shows it: its session header, messages (each with its turn, 0 for the
    greeting) and tick events. ``ticks`` events written by the server are used as they are; the ticks of
    turns without them are derived from the ``turn`` events."""
    header: dict[str, Any] = {}
    messages, recorded, derived = [], {}, {}
    turns = current = 0
    for event in lines:
        kind = event.get("event")
        if kind == "session" and not header:
            header = {k: event.get(k) for k in ("tree", "domain", "model", "warnings")}
        elif kind == "message":
            current = turns + 1 if event.get("role") == "user" else current
            messages.append({"role": event.get("role"), "content": event.get("content"), "time": event.get("time"),
                             "turn": current})
        elif kind == "ticks" and isinstance(event.get("ticks"), list) and isinstance(event.get("turn"), int):
            recorded[event["turn"]] = event["ticks"]
        elif kind == "turn" and isinstance(event.get("reply"), dict):
            turns += 1
            derived[turns] = ticks_from_turn(turns, event["reply"], event.get("calls") or [], event.get("time") or 0.0)
    ticks = [tick for n in range(1, turns + 1) for tick in recorded.get(n) or derived[n]]
    return {"header": header, "messages": messages, "ticks": ticks, "turns": turns}
