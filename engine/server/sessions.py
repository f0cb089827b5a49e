"""The server's live sessions: one ``Session`` per conversation, built on a worker thread, kept in memory
(least recently used evicted) and in the store, restored after a restart; WebSocket subscribers per session."""

from __future__ import annotations

import asyncio
import logging
import re
import threading
import time
import uuid
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..config.resources import DEFAULT_DOMAIN
from ..llm.base import Backend
from ..llm.replay import MissingRecording
from ..runtime.session import Session, Transcript
from .events import PromptCapture, TickRecorder, plain
from .store import Record, Store
from .treeview import TreeView

log = logging.getLogger("bt_action.server")

SESSION_ID = re.compile(r"[0-9a-f]{32}")
_BUILD_LOCK = threading.Lock()  # py_trees keeps blackboard clients in process-wide registries


class ApiError(Exception):
    """A request the server refuses: becomes ``{"error": {...}}`` with this HTTP status."""

    def __init__(self, status: int, code: str, message: str):
        super().__init__(message)
        self.status, self.code, self.message = status, code, message


@dataclass
class ServerConfig:
    """What ``bt-action serve`` was asked for (``backend`` is shared by every session)."""

    backend: Backend | None = None
    tree: str | Path = "bt_action_plus"
    domain: str | Path = DEFAULT_DOMAIN
    state_dir: Path = Path("transcripts/serve")
    api_key: str | None = None
    budget: int = 12
    turn_timeout: float | None = 300.0
    workers: int = 4
    max_body: int = 64 * 1024  # bytes of one request body
    max_text: int = 4000  # characters of one user message
    max_live: int = 1000  # sessions kept in memory; the least recently used others are re-created on demand
    transcript: Path | None = None  # ``bt-action view``: this saved transcript, read-only


class QuietExecutor:
    """Runs nothing: the robot program executes the plan it gets in the reply; the server only logs it."""

    def execute(self, plan: Any, task: Any, domain: Any) -> None:
        """Log what was executed."""
        log.info("executed %s: %s", task.id if task else plan.title or "plan", "; ".join(plan.steps))


# -- live sessions -----------------------------------------------------------------------------------

class Hub:
    """WebSocket subscribers per session id; ``publish`` runs on the event loop."""

    LIMIT = 2000  # events queued for one slow subscriber before it is dropped

    def __init__(self) -> None:
        self.queues: dict[str, set[asyncio.Queue]] = {}

    def subscribe(self, sid: str) -> asyncio.Queue:
        """A new queue of the session's events."""
        queue: asyncio.Queue = asyncio.Queue(self.LIMIT)
        self.queues.setdefault(sid, set()).add(queue)
        return queue

    def unsubscribe(self, sid: str, queue: asyncio.Queue) -> None:
        """Stop sending the session's events to ``queue``."""
        self.queues.get(sid, set()).discard(queue)
        if not self.queues.get(sid):
            self.queues.pop(sid, None)

    def publish(self, sid: str, event: dict[str, Any]) -> None:
        """Queue the event for each subscriber; one too slow gets None and is dropped."""
        for queue in list(self.queues.get(sid, ())):
            try:
                queue.put_nowait(event)
            except asyncio.QueueFull:  # too slow: it gets a sentinel and is closed
                while not queue.empty():
                    queue.get_nowait()
                queue.put_nowait(None)
                self.unsubscribe(sid, queue)


class Live:
    """A session in memory: the ``Session``, its tick recorder, its turn lock and what the store holds of it."""

    def __init__(self, sid: str, session: Session, recorder: TickRecorder, turns: int, stored: int):
        self.id, self.session, self.recorder = sid, session, recorder
        self.turns, self.stored = turns, stored  # committed turns, messages in the store
        self.lock = asyncio.Lock()
        self.running = False  # a turn is under way: its message is in the store, its reply not yet
        self.used = time.monotonic()


class Service:
    """The sessions of one server: create, restore from the store, run turns, stream their ticks."""

    def __init__(self, config: ServerConfig, view: TreeView):
        self.config, self.view = config, view
        from ..domain import load_domain

        self.domain = load_domain(config.domain)
        self.state_dir = Path(config.state_dir).resolve()
        self.store = Store(self.state_dir / "sessions.sqlite3")
        self.pool = ThreadPoolExecutor(config.workers, thread_name_prefix="bt-turn")
        self.live: dict[str, Live] = {}
        self.hub = Hub()
        self._loading: dict[str, asyncio.Future] = {}
        self.loop: asyncio.AbstractEventLoop | None = None

    async def run(self, fn: Any, *args: Any) -> Any:
        """Run ``fn(*args)`` in the worker pool."""
        return await asyncio.get_running_loop().run_in_executor(self.pool, fn, *args)

    def close(self) -> None:
        """Stop the pool, close every live session and the store."""
        self.pool.shutdown(wait=True)
        for live in self.live.values():
            with _BUILD_LOCK:
                live.session.close()
        self.live.clear()
        self.store.close()

    # ---- building (in the pool) ----

    def _session(self, sid: str, transcript: Path | None) -> tuple[Session, TickRecorder]:
        spec, backend = self.view.spec, self.config.backend
        assert spec is not None and backend is not None  # serving: ServerConfig.tree and .backend are set
        with _BUILD_LOCK:
            session = Session(spec, self.domain, PromptCapture(backend),
                              executor=QuietExecutor(), transcript=transcript, budget=self.config.budget,
                              turn_timeout=self.config.turn_timeout, registry=self.view.registry)
        loop = self.loop

        def publish(event: dict[str, Any]) -> None:
            assert loop is not None  # set by the app's lifespan before any session is made
            loop.call_soon_threadsafe(self.hub.publish, sid, {**event, "session": sid})

        recorder = TickRecorder(session, publish)
        return session, recorder

    def _create(self) -> Live:
        sid = uuid.uuid4().hex
        path = self.state_dir / "transcripts" / f"{sid}.jsonl"
        session, recorder = self._session(sid, path)
        snapshot = session.snapshot()
        assert self.view.spec is not None  # serving: ServerConfig.tree is set
        self.store.create(sid, self.view.spec.name, self.domain.name, snapshot, str(path), path.stat().st_size)
        return Live(sid, session, recorder, 0, len(snapshot["history"]))

    def _restore(self, record: Record) -> Live:
        """Re-create a stored session; its transcript loses what a crash left after the last committed turn."""
        session, recorder = self._session(record.id, None)
        session.restore({"history": record.history, **record.state})
        if record.transcript:
            path = Path(record.transcript)
            if path.exists() and path.stat().st_size > record.transcript_pos:
                with path.open("r+b") as file:
                    file.truncate(record.transcript_pos)
            session.transcript = Transcript(path)
            session.transcript.write("resume", turns=record.turns, messages=len(record.history))
        return Live(record.id, session, recorder, record.turns, len(record.history))

    def _turn(self, live: Live, turn: int, message_id: str, text: str) -> dict[str, Any]:
        session = live.session
        live.recorder.start(turn)
        reply = session.send(text)
        data = plain({**reply.as_dict(), "session": live.id, "turn": turn, "message_id": message_id,
                      "calls": [c.as_dict() for c in reply.calls], "seconds": round(reply.seconds, 3),
                      "wall_seconds": round(reply.wall_seconds, 3)})
        ticks = [{**t, "session": live.id} for t in live.recorder.events]
        session.transcript.write("ticks", turn=turn, ticks=ticks)
        path = session.transcript.path
        snapshot = session.snapshot()
        self.store.commit_turn(live.id, turn, data, ticks, snapshot, live.stored,
                               path.stat().st_size if path else 0)
        live.stored, live.turns = len(snapshot["history"]), turn
        return data

    def _drop(self, live: Live) -> None:
        self.live.pop(live.id, None)
        with _BUILD_LOCK:
            live.session.close()

    # ---- on the event loop ----

    def _check_id(self, sid: str) -> None:
        if not SESSION_ID.fullmatch(sid):
            raise ApiError(404, "unknown_session", f"no session '{sid[:40]}': session ids are 32 hex digits")

    async def create(self) -> Live:
        """A new live session."""
        live = await self.run(self._create)
        self.live[live.id] = live
        await self._evict()
        return live

    async def get(self, sid: str) -> Live:
        """The live session, restored from the store if needed (once, however many requests ask at once)."""
        self._check_id(sid)
        if sid in self.live:
            self.live[sid].used = time.monotonic()
            return self.live[sid]
        if sid in self._loading:
            return await asyncio.shield(self._loading[sid])
        future = asyncio.get_running_loop().create_future()
        self._loading[sid] = future
        try:
            record = await self.run(self.store.load, sid)
            if record is None:
                raise ApiError(404, "unknown_session", f"no session '{sid}'")
            live = await self.run(self._restore, record)
            self.live[sid] = live
            future.set_result(live)
        except BaseException as exc:
            future.set_exception(exc)
            future.exception()  # retrieved: only the waiters care
            raise
        finally:
            self._loading.pop(sid, None)
        await self._evict()
        return live

    async def _evict(self) -> None:
        while len(self.live) > self.config.max_live:
            idle = [live for live in self.live.values() if not live.lock.locked()]
            if not idle:
                return
            oldest = min(idle, key=lambda live: live.used)
            self.live.pop(oldest.id, None)
            await self.run(self._drop, oldest)

    async def send(self, sid: str, text: str, message_id: str | None) -> dict[str, Any]:
        """Run one turn (or answer a finished one with this ``message_id`` from the store). The turn is a task
        of its own: a client that goes away mid-turn does not cut it short."""
        live = await self.get(sid)
        return await asyncio.shield(asyncio.ensure_future(self._send(live, text, message_id)))

    async def _send(self, live: Live, text: str, message_id: str | None) -> dict[str, Any]:
        sid = live.id
        async with live.lock:
            if message_id is not None:
                done = await self.run(self.store.done_turn, sid, message_id)
                if done is not None:
                    return {**done, "replayed": True}
            message_id = message_id or uuid.uuid4().hex
            turn = live.turns + 1
            await self.run(self.store.begin_turn, sid, turn, message_id, text)
            live.running = True
            self.hub.publish(sid, {"type": "message", "session": sid, "turn": turn, "role": "user", "content": text})
            try:
                data = await self.run(self._turn, live, turn, message_id, text)
            except MissingRecording as exc:  # the cassette lacks this conversation: the turn did not happen
                await self.run(self._drop, live)
                raise ApiError(502, "missing_recording", str(exc)) from None
            except Exception:
                await self.run(self._drop, live)  # the store has the session as it was before the turn
                raise
            finally:
                live.running = False
        self.hub.publish(sid, {"type": "reply", "session": sid, "turn": turn, "reply": data})
        return data

    async def describe(self, sid: str) -> dict[str, Any]:
        """The session's record, messages and state as the API returns them; 404 when unknown."""
        self._check_id(sid)
        record = await self.run(self.store.load, sid)
        if record is None:
            raise ApiError(404, "unknown_session", f"no session '{sid}'")
        live = self.live.get(sid)
        return {"id": sid, "created": record.created, "tree": record.tree, "domain": record.domain,
                "model": self.config.backend.model if self.config.backend else None, "turns": record.turns,
                "messages": await self.run(self.store.messages, sid),
                "blackboard": record.state.get("blackboard", {}), "pending_proposal": record.state.get("shown"),
                "interrupted": record.pending if not (live and live.lock.locked()) else None,
                "busy": bool(live and live.running), "transcript": record.transcript}

    async def delete(self, sid: str) -> None:
        """Drop the session, live and stored."""
        live = await self.get(sid)
        async with live.lock:
            await self.run(self._drop, live)
            await self.run(self.store.delete, sid)
