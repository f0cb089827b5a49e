"""The ASGI app of ``bt-action serve`` (live sessions) and ``bt-action view`` (a saved transcript, read-only).

Starlette on uvicorn. One ``Session`` per session id, kept in memory while used and re-created from the
SQLite store (``store.py``) after a restart; a turn's tree ticks in a thread pool, never on the event loop,
and one turn at a time per session. Every error is JSON ``{"error": {"status", "code", "message"}}``.
"""

from __future__ import annotations

import asyncio
import contextlib
import hmac
import json
import logging
import re
import tempfile
import threading
import time
import uuid
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from http.cookies import SimpleCookie
from pathlib import Path
from typing import Any
from urllib.parse import parse_qs

from starlette.applications import Starlette
from starlette.exceptions import HTTPException
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse, Response
from starlette.routing import Mount, Route, WebSocketRoute
from starlette.staticfiles import StaticFiles
from starlette.websockets import WebSocket, WebSocketDisconnect

from ..config.resources import DEFAULT_DOMAIN
from ..errors import EngineError
from ..llm.base import Backend
from ..llm.replay import MissingRecording
from ..runtime.session import Session, Transcript
from .events import PromptCapture, TickRecorder, plain, transcript_timeline
from .openapi import openapi
from .store import Record, Store

log = logging.getLogger("bt_action.server")

STATIC = Path(__file__).parent / "static"
SESSION_ID = re.compile(r"[0-9a-f]{32}")
MESSAGE_ID = re.compile(r"[A-Za-z0-9._:-]{1,100}")
COOKIE = "bt_action_key"
_BUILD_LOCK = threading.Lock()  # py_trees keeps blackboard clients in process-wide registries


class ApiError(Exception):
    """A request the server refuses: becomes ``{"error": {...}}`` with this HTTP status."""

    def __init__(self, status: int, code: str, message: str):
        super().__init__(message)
        self.status, self.code, self.message = status, code, message


def error_response(status: int, code: str, message: str, headers: dict[str, str] | None = None) -> JSONResponse:
    return JSONResponse({"error": {"status": status, "code": code, "message": message}}, status, headers)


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
        log.info("executed %s: %s", task.id if task else plan.title or "plan", "; ".join(plan.steps))


# -- the tree as the page shows it -------------------------------------------------------------------

def node_catalogue(tree: Any, registry: Any) -> dict[str, dict[str, Any]]:
    """Every node of the built tree by path (subtree uses expanded as ``engine.config.build`` names them): type,
    kind, parameters, prompt and the blackboard keys it reads and writes."""
    from ..config.spec import expand

    out: dict[str, dict[str, Any]] = {}

    def walk(spec: Any, subtree: str | None = None) -> None:
        manifest = registry.get(spec.type)
        instance = expand(tree, spec) if manifest and manifest.kind == "subtree" else None
        if instance is not None:
            walk(instance, subtree=spec.params["ref"])
            return
        ports = manifest.ports if manifest else ()
        keys = {p.name: spec.params.get(p.name, p.default) for p in ports}
        out[spec.path] = {
            "path": spec.path, "name": spec.name, "type": spec.type, "kind": manifest.kind if manifest else None,
            "llm": bool(manifest and manifest.llm), "description": spec.description, "subtree": subtree,
            "params": plain({k: v for k, v in spec.params.items()}),
            "prompt": next((spec.params[p] for p in (manifest.prompt_params if manifest else ()) if p in spec.params),
                           None),
            "reads": sorted({keys[p.name] for p in ports if p.direction == "in" and keys[p.name]}),
            "writes": sorted({keys[p.name] for p in ports if p.direction == "out" and keys[p.name]}),
            "children": [c.path for c in spec.children]}
        for child in spec.children:
            walk(child)

    walk(tree.root)
    return out


def tree_svg(tree: Any, registry: Any) -> str | None:
    """The tree's diagram as SVG (``engine.render``; node ``<title>``s are node paths), None without graphviz."""
    from ..render import render

    with tempfile.TemporaryDirectory() as folder:
        try:
            return render(tree, registry, Path(folder) / "tree.svg", legend=False).read_text(encoding="utf-8")
        except EngineError as exc:
            log.warning("no diagram: %s", exc)
            return None


class TreeView:
    """A tree loaded once for the page: its spec, node catalogue and SVG."""

    def __init__(self, tree: str | Path | None):
        from ..config.load import load_tree
        from ..registry import default_registry
        from ..runtime.session import resolve_tree

        self.registry = default_registry()
        self.spec = load_tree(resolve_tree(tree), self.registry) if tree is not None else None
        self.nodes = node_catalogue(self.spec, self.registry) if self.spec else {}
        self.svg = tree_svg(self.spec, self.registry) if self.spec else None


# -- live sessions -----------------------------------------------------------------------------------

class Hub:
    """WebSocket subscribers per session id; ``publish`` runs on the event loop."""

    LIMIT = 2000  # events queued for one slow subscriber before it is dropped

    def __init__(self) -> None:
        self.queues: dict[str, set[asyncio.Queue]] = {}

    def subscribe(self, sid: str) -> asyncio.Queue:
        queue: asyncio.Queue = asyncio.Queue(self.LIMIT)
        self.queues.setdefault(sid, set()).add(queue)
        return queue

    def unsubscribe(self, sid: str, queue: asyncio.Queue) -> None:
        self.queues.get(sid, set()).discard(queue)
        if not self.queues.get(sid):
            self.queues.pop(sid, None)

    def publish(self, sid: str, event: dict[str, Any]) -> None:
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
        return await asyncio.get_running_loop().run_in_executor(self.pool, fn, *args)

    def close(self) -> None:
        self.pool.shutdown(wait=True)
        for live in self.live.values():
            with _BUILD_LOCK:
                live.session.close()
        self.live.clear()
        self.store.close()

    # ---- building (in the pool) ----

    def _session(self, sid: str, transcript: Path | None) -> tuple[Session, TickRecorder]:
        with _BUILD_LOCK:
            session = Session(self.view.spec, self.domain, PromptCapture(self.config.backend),
                              executor=QuietExecutor(), transcript=transcript, budget=self.config.budget,
                              turn_timeout=self.config.turn_timeout, registry=self.view.registry)
        loop = self.loop
        recorder = TickRecorder(session, lambda event: loop.call_soon_threadsafe(
            self.hub.publish, sid, {**event, "session": sid}))
        return session, recorder

    def _create(self) -> Live:
        sid = uuid.uuid4().hex
        path = self.state_dir / "transcripts" / f"{sid}.jsonl"
        session, recorder = self._session(sid, path)
        snapshot = session.snapshot()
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
        self._check_id(sid)
        record = await self.run(self.store.load, sid)
        if record is None:
            raise ApiError(404, "unknown_session", f"no session '{sid}'")
        live = self.live.get(sid)
        return {"id": sid, "created": record.created, "tree": record.tree, "domain": record.domain,
                "model": self.config.backend.model, "turns": record.turns,
                "messages": await self.run(self.store.messages, sid),
                "blackboard": record.state.get("blackboard", {}), "pending_proposal": record.state.get("shown"),
                "interrupted": record.pending if not (live and live.lock.locked()) else None,
                "busy": bool(live and live.running), "transcript": record.transcript}

    async def delete(self, sid: str) -> None:
        live = await self.get(sid)
        async with live.lock:
            await self.run(self._drop, live)
            await self.run(self.store.delete, sid)


# -- HTTP ----------------------------------------------------------------------------------------------

async def read_json(request: Request, limit: int) -> Any:
    """The request's JSON body (None when empty), read at most ``limit`` bytes far."""
    media = request.headers.get("content-type", "").split(";")[0].strip().lower()
    if media and media != "application/json":
        raise ApiError(415, "unsupported_media_type", f"send JSON (Content-Type: application/json), not '{media[:60]}'")
    declared = request.headers.get("content-length")
    if declared is not None and (not declared.isdigit() or int(declared) > limit):
        raise ApiError(413, "body_too_large", f"a request body is at most {limit} bytes") if declared.isdigit() \
            else ApiError(400, "bad_content_length", "Content-Length is not a number")
    body = bytearray()
    async for chunk in request.stream():
        body += chunk
        if len(body) > limit:
            raise ApiError(413, "body_too_large", f"a request body is at most {limit} bytes")
    if not body.strip():
        return None
    try:
        return json.loads(body.decode("utf-8"))
    except (UnicodeDecodeError, ValueError, RecursionError) as exc:
        raise ApiError(400, "bad_json", f"the body is not JSON: {str(exc)[:120]}") from None


def _message_fields(body: Any, max_text: int) -> tuple[str, str | None]:
    if not isinstance(body, dict):
        raise ApiError(422, "bad_message", 'send a JSON object {"text": "...", "message_id": "..."}')
    unknown = sorted(set(body) - {"text", "message_id"})
    if unknown:
        raise ApiError(422, "bad_message", f"unknown field '{str(unknown[0])[:40]}' (fields: text, message_id)")
    text, message_id = body.get("text"), body.get("message_id")
    if not isinstance(text, str):
        raise ApiError(422, "bad_message", "'text' must be a string: what the user said")
    if not text.strip():
        raise ApiError(422, "empty_message", "'text' is empty")
    if len(text) > max_text:
        raise ApiError(413, "message_too_long", f"'text' is at most {max_text} characters")
    if "\x00" in text:
        raise ApiError(422, "bad_message", "'text' contains a NUL character")
    if message_id is not None and (not isinstance(message_id, str) or not MESSAGE_ID.fullmatch(message_id)):
        raise ApiError(422, "bad_message_id", "'message_id' must be 1 to 100 of A-Z a-z 0-9 . _ : -")
    return text, message_id


def _token(scope: dict[str, Any]) -> str | None:
    """The bearer token of a request: the Authorization header, the page's cookie, or ``access_token=``."""
    headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope.get("headers", [])}
    auth = headers.get("authorization", "")
    if auth[:7].lower() == "bearer ":
        return auth[7:].strip()
    if "cookie" in headers:
        cookie = SimpleCookie()
        with contextlib.suppress(Exception):
            cookie.load(headers["cookie"])
            if COOKIE in cookie:
                return cookie[COOKIE].value
    query = parse_qs(scope.get("query_string", b"").decode("latin-1"))
    return query.get("access_token", [None])[0]


class BearerAuth:
    """ASGI middleware: with a key set, every HTTP request and WebSocket must carry it (constant-time check)."""

    def __init__(self, app: Any, key: str | None):
        self.app, self.key = app, key

    async def __call__(self, scope: dict, receive: Any, send: Any) -> None:
        if self.key is None or scope["type"] not in ("http", "websocket"):
            return await self.app(scope, receive, send)
        token = _token(scope)
        if token is not None and hmac.compare_digest(token.encode(), self.key.encode()):
            return await self.app(scope, receive, send)
        if scope["type"] == "websocket":
            await receive()  # websocket.connect
            await send({"type": "websocket.close", "code": 4401, "reason": "missing or wrong API key"})
            return
        message = "missing API key: send 'Authorization: Bearer KEY'" if token is None else "wrong API key"
        response = error_response(401, "unauthorized", message, {"WWW-Authenticate": "Bearer"})
        await response(scope, receive, send)


def create_app(config: ServerConfig) -> Starlette:
    """The app: live sessions, or with ``config.transcript`` a read-only view of that transcript."""
    viewing = config.transcript is not None
    if viewing:
        timeline = _read_transcript(config.transcript)
        tree = config.tree if config.tree is not None else timeline["header"].get("tree")
        try:
            view = TreeView(tree)
        except (EngineError, OSError) as exc:
            log.warning("no diagram for tree %r: %s", tree, exc)
            view = TreeView(None)
        service = None
    else:
        view, timeline = TreeView(config.tree), None
        service = Service(config, view)

    async def index(request: Request) -> Response:
        response = FileResponse(STATIC / "index.html", headers={"Cache-Control": "no-store"})
        token = request.query_params.get("access_token")
        if config.api_key and token:  # the middleware checked it; the page's later requests send the cookie
            response.set_cookie(COOKIE, token, httponly=True, samesite="strict")
        return response

    async def health(request: Request) -> Response:
        return JSONResponse({"ok": True, "mode": "view" if viewing else "serve",
                             "live_sessions": len(service.live) if service else 0})

    async def info(request: Request) -> Response:
        model = timeline["header"].get("model") if viewing else config.backend.model
        return JSONResponse({"mode": "view" if viewing else "serve", "tree": view.spec.name if view.spec else None,
                             "domain": timeline["header"].get("domain") if viewing else service.domain.name,
                             "model": model, "nodes": view.nodes, "diagram": view.svg is not None,
                             "transcript": str(config.transcript) if viewing else None})

    async def diagram(request: Request) -> Response:
        if view.svg is None:
            raise ApiError(404, "no_diagram", "no diagram: the tree is unknown or Graphviz's `dot` is missing")
        return Response(view.svg, media_type="image/svg+xml")

    async def schema(request: Request) -> Response:
        return JSONResponse(openapi())

    async def transcript(request: Request) -> Response:
        return JSONResponse(timeline)

    async def sessions(request: Request) -> Response:
        if request.method == "GET":
            return JSONResponse({"sessions": await service.run(service.store.ids)})
        body = await read_json(request, config.max_body)
        if body not in (None, {}):
            raise ApiError(422, "bad_session_request", "POST /sessions takes no fields: send {} or nothing")
        live = await service.create()
        return JSONResponse({"id": live.id, "greeting": live.session.greeting, "tree": view.spec.name,
                             "domain": service.domain.name, "model": config.backend.model,
                             "warnings": live.session.warnings}, 201)

    async def session(request: Request) -> Response:
        sid = request.path_params["sid"]
        if request.method == "DELETE":
            await service.delete(sid)
            return JSONResponse({"deleted": sid})
        return JSONResponse(await service.describe(sid))

    async def messages(request: Request) -> Response:
        sid = request.path_params["sid"]
        service._check_id(sid)
        text, message_id = _message_fields(await read_json(request, config.max_body), config.max_text)
        return JSONResponse(await service.send(sid, text, message_id))

    async def ticks(request: Request) -> Response:
        sid = request.path_params["sid"]
        service._check_id(sid)
        if not await service.run(service.store.exists, sid):
            raise ApiError(404, "unknown_session", f"no session '{sid}'")
        return JSONResponse({"ticks": await service.run(service.store.ticks, sid)})

    async def events(websocket: WebSocket) -> None:
        sid = websocket.path_params["sid"]
        if not SESSION_ID.fullmatch(sid) or not await service.run(service.store.exists, sid):
            await websocket.close(code=4404, reason="unknown session")
            return
        await websocket.accept()
        queue = service.hub.subscribe(sid)
        closed = asyncio.ensure_future(_until_closed(websocket))
        try:
            await websocket.send_json({"type": "hello", "session": sid})
            while True:
                getter = asyncio.ensure_future(queue.get())
                done, _ = await asyncio.wait({getter, closed}, return_when=asyncio.FIRST_COMPLETED)
                if closed in done:
                    getter.cancel()
                    return
                event = getter.result()
                if event is None:
                    await websocket.close(code=1013, reason="too slow: reconnect and GET the ticks")
                    return
                await websocket.send_json(event)
        except (WebSocketDisconnect, RuntimeError):
            return
        finally:
            closed.cancel()
            service.hub.unsubscribe(sid, queue)

    async def api_error(request: Request, exc: ApiError) -> Response:
        return error_response(exc.status, exc.code, exc.message)

    async def http_error(request: Request, exc: HTTPException) -> Response:
        codes = {404: "not_found", 405: "method_not_allowed"}
        message = {404: f"no such route: {request.method} {request.url.path[:80]} (see /openapi.json)",
                   405: f"{request.method} is not allowed on {request.url.path[:80]}"}
        return error_response(exc.status_code, codes.get(exc.status_code, "http_error"),
                              message.get(exc.status_code, str(exc.detail)), getattr(exc, "headers", None))

    async def server_error(request: Request, exc: Exception) -> Response:
        log.exception("internal error on %s %s", request.method, request.url.path)
        return error_response(500, "internal", "internal server error (logged on the server)")

    @contextlib.asynccontextmanager
    async def lifespan(app: Starlette):
        if service:
            service.loop = asyncio.get_running_loop()
        yield
        if service:
            service.close()

    routes = [Route("/", index), Route("/health", health), Route("/openapi.json", schema),
              Route("/api/info", info), Route("/api/tree.svg", diagram),
              Mount("/static", StaticFiles(directory=STATIC), name="static")]
    if viewing:
        routes.append(Route("/api/transcript", transcript))
    else:
        routes += [Route("/sessions", sessions, methods=["GET", "POST"]),
                   Route("/sessions/{sid}", session, methods=["GET", "DELETE"]),
                   Route("/sessions/{sid}/messages", messages, methods=["POST"]),
                   Route("/sessions/{sid}/ticks", ticks),
                   WebSocketRoute("/sessions/{sid}/events", events)]
    app = Starlette(routes=routes, lifespan=lifespan, exception_handlers={
        ApiError: api_error, HTTPException: http_error, Exception: server_error})
    app.state.service = service
    app.add_middleware(BearerAuth, key=config.api_key)
    return app


async def _until_closed(websocket: WebSocket) -> None:
    """Read (and ignore) what the client sends until it closes."""
    while True:
        message = await websocket.receive()
        if message["type"] == "websocket.disconnect":
            return


def _read_transcript(path: Path) -> dict[str, Any]:
    """A JSONL transcript as the viewer's timeline; a line that is not a JSON object is an error."""
    lines = []
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise EngineError(f"{path}: cannot read the transcript: {exc}") from None
    for number, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            event = json.loads(line)
        except ValueError:
            raise EngineError(f"{path}:{number}: not a JSON line (a transcript has one JSON object per line)") \
                from None
        if not isinstance(event, dict):
            raise EngineError(f"{path}:{number}: not a JSON object")
        lines.append(event)
    return transcript_timeline(lines)


LOOPBACK = ("127.", "localhost", "::1")


def serve(config: ServerConfig, host: str = "127.0.0.1", port: int = 8000, announce: bool = True) -> None:
    """Run the app on uvicorn until interrupted. Binding beyond loopback requires ``config.api_key``."""
    import uvicorn

    if not host.startswith(LOOPBACK) and not config.api_key:
        raise EngineError(f"binding to {host} exposes the robot beyond this machine: pass --api-key KEY "
                          "(or set BT_ACTION_API_KEY); clients then send 'Authorization: Bearer KEY'")
    app = create_app(config)
    if announce:
        print(f"bt-action: http://{host}:{port}/  (openapi: /openapi.json)", flush=True)
    uvicorn.run(app, host=host, port=port, log_level="warning", ws_max_size=64 * 1024, timeout_graceful_shutdown=5)
