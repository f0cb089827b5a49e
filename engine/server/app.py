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
from http.cookies import SimpleCookie
from collections.abc import Callable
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

from ..errors import EngineError
from .events import transcript_timeline
from .openapi import openapi
from .sessions import SESSION_ID, ApiError, ServerConfig, Service
from .treeview import TreeView

log = logging.getLogger("bt_action.server")

STATIC = Path(__file__).parent / "static"
MESSAGE_ID = re.compile(r"[A-Za-z0-9._:-]{1,100}")
COOKIE = "bt_action_key"


def error_response(status: int, code: str, message: str, headers: dict[str, str] | None = None) -> JSONResponse:
    """The API's JSON error body with its status."""
    return JSONResponse({"error": {"status": status, "code": code, "message": message}}, status, headers)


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
        """Pass the request on when the bearer token matches; else 401 (HTTP) or close 4401 (WebSocket)."""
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
    timeline: dict[str, Any] | None
    service: Service | None
    if config.transcript is not None:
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
        if timeline is not None:  # viewing
            model, domain = timeline["header"].get("model"), timeline["header"].get("domain")
        else:
            assert service is not None and config.backend is not None  # serving
            model, domain = config.backend.model, service.domain.name
        return JSONResponse({"mode": "view" if viewing else "serve", "tree": view.spec.name if view.spec else None,
                             "domain": domain,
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
        assert service is not None and view.spec is not None and config.backend is not None  # serving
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
        assert service is not None  # routed only when serving
        sid = request.path_params["sid"]
        if request.method == "DELETE":
            await service.delete(sid)
            return JSONResponse({"deleted": sid})
        return JSONResponse(await service.describe(sid))

    async def messages(request: Request) -> Response:
        assert service is not None  # routed only when serving
        sid = request.path_params["sid"]
        service._check_id(sid)
        text, message_id = _message_fields(await read_json(request, config.max_body), config.max_text)
        return JSONResponse(await service.send(sid, text, message_id))

    async def ticks(request: Request) -> Response:
        assert service is not None  # routed only when serving
        sid = request.path_params["sid"]
        service._check_id(sid)
        if not await service.run(service.store.exists, sid):
            raise ApiError(404, "unknown_session", f"no session '{sid}'")
        return JSONResponse({"ticks": await service.run(service.store.ticks, sid)})

    async def events(websocket: WebSocket) -> None:
        assert service is not None  # routed only when serving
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
    # Each handler takes the exception class it is registered for; Starlette's type wants ``Exception``.
    handlers: dict[Any, Callable[..., Any]] = {ApiError: api_error, HTTPException: http_error, Exception: server_error}
    app = Starlette(routes=routes, lifespan=lifespan, exception_handlers=handlers)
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
