"""`bt-action serve`: the API, its errors, the API key, the WebSocket, and sessions that survive a restart (a
graceful one and `kill -9` mid-turn), on real server processes on 127.0.0.1 with a scripted LLM."""

import json
import threading
import time

import jsonschema
import pytest

pytest.importorskip("starlette", reason="the serve extra is not installed (pip install -e '.[serve]')")
pytest.importorskip("uvicorn", reason="the serve extra is not installed (pip install -e '.[serve]')")

from benchmarks.scripted_server import Server  # noqa: E402
from test_session import _modification  # noqa: E402

from engine.config.resources import schemas_dir  # noqa: E402
from engine.llm.scripted import ScriptedLLM  # noqa: E402
from engine.runtime.session import Session  # noqa: E402

TICK = json.loads((schemas_dir() / "tick.schema.json").read_text())
KEY = "s3cret-key"


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    with Server(tmp_path_factory.mktemp("serve") / "state") as running:
        yield running


@pytest.fixture(scope="module")
def keyed(tmp_path_factory):
    with Server(tmp_path_factory.mktemp("keyed") / "state", key=KEY) as running:
        yield running


def new_session(srv) -> str:
    status, body = srv.request("POST", "/sessions", {})
    assert status == 201, body
    return body["id"]


def say(srv, sid, text, message_id=None):
    status, body = srv.request("POST", f"/sessions/{sid}/messages",
                               {"text": text, **({"message_id": message_id} if message_id else {})})
    assert status == 200, body
    return body


def test_a_conversation_over_http_with_schema_valid_ticks(server):
    sid = new_session(server)
    replies = [say(server, sid, f"message {i}", f"m{i}") for i in range(3)]
    assert [r["text"] for r in replies] == [f"You said 'message {i}'. Which dish would you like?" for i in range(3)]
    first = replies[0]
    assert first["category"] == "ambiguous" and first["done"] is False and first["turn"] == 1
    assert {"trace", "notes", "calls", "tokens", "seconds", "plan"} <= set(first)
    assert ["understand_instruction/ambiguous/wait_for_clarification", "RUNNING"] in first["trace"]
    assert any(n.get("threshold_source") for n in first["notes"])

    status, state = server.request("GET", f"/sessions/{sid}")
    assert status == 200 and state["turns"] == 3 and state["interrupted"] is None
    assert [m["role"] for m in state["messages"]] == ["robot"] + ["user", "robot"] * 3
    status, body = server.request("GET", f"/sessions/{sid}/ticks")
    ticks = body["ticks"]
    assert [t["turn"] for t in ticks] == [1, 2, 3]
    for tick in ticks:
        jsonschema.validate(tick, TICK)
    is_ambiguous = "understand_instruction/ambiguous/is_ambiguous"
    assert {"path": is_ambiguous, "status": "SUCCESS"} in ticks[0]["nodes"]
    assert is_ambiguous in ticks[0]["prompts"], "the rendered prompt of each LLM node"
    assert "message 0" in ticks[0]["prompts"][is_ambiguous][-1]["content"]
    assert ticks[0]["writes"].get("reply") == replies[0]["text"], "the blackboard key the follow-up wrote"


def test_the_same_message_id_is_answered_once(server):
    sid = new_session(server)
    first = say(server, sid, "only once", "once-1")
    again = say(server, sid, "only once", "once-1")
    assert again["replayed"] is True and again["text"] == first["text"] and again["turn"] == first["turn"] == 1
    status, state = server.request("GET", f"/sessions/{sid}")
    assert [m["content"] for m in state["messages"] if m["role"] == "user"] == ["only once"]


def test_the_page_the_diagram_and_the_openapi_description(server):
    status, page = server.request("GET", "/")
    assert status == 200 and '<script src="/static/app.js">' in page
    status, svg = server.request("GET", "/api/tree.svg")
    assert status == 200 and "<title>understand_instruction/ambiguous/is_ambiguous</title>" in svg
    status, info = server.request("GET", "/api/info")
    node = info["nodes"]["understand_instruction/ambiguous/is_ambiguous"]
    assert node["llm"] and node["prompt"] == "ambiguity" and node["type"] == "llm_check"
    status, api = server.request("GET", "/openapi.json")
    assert api["openapi"].startswith("3.1") and "/sessions/{sid}/messages" in api["paths"]
    assert api["components"]["schemas"]["TickEvent"]["properties"]["nodes"]


def test_the_websocket_streams_each_tick_as_it_happens(server):
    from websockets.sync.client import connect

    sid = new_session(server)
    with connect(f"ws://127.0.0.1:{server.port}/sessions/{sid}/events", open_timeout=10) as ws:
        assert json.loads(ws.recv(timeout=10))["type"] == "hello"
        worker = threading.Thread(target=say, args=(server, sid, "stream this"))
        worker.start()
        events = []
        while not events or events[-1]["type"] != "reply":
            events.append(json.loads(ws.recv(timeout=10)))
        worker.join(10)
    kinds = [e["type"] for e in events]
    assert kinds[0] == "message" and kinds[-1] == "reply" and "tick" in kinds
    for tick in (e for e in events if e["type"] == "tick"):
        jsonschema.validate(tick, TICK)
        assert tick["session"] == sid
    assert events[-1]["reply"]["text"] == "You said 'stream this'. Which dish would you like?"


def _malformed(sid: str) -> list[tuple[str, str, dict]]:
    """(method, path, request options): each must get a 4xx JSON error."""
    url = f"/sessions/{sid}/messages"
    return [
        ("POST", url, {"raw": b"{not json"}),
        ("POST", url, {"raw": b'{"text": "unterminated'}),
        ("POST", url, {"raw": b"\xff\xfe\x00garbage"}),
        ("POST", url, {"raw": b"[" * 20000 + b"]" * 20000}),
        ("POST", url, {"body": []}),
        ("POST", url, {"body": "just a string"}),
        ("POST", url, {"body": 42}),
        ("POST", url, {"body": None}),
        ("POST", url, {"body": {}}),
        ("POST", url, {"body": {"text": 5}}),
        ("POST", url, {"body": {"text": None}}),
        ("POST", url, {"body": {"text": ["a", "list"]}}),
        ("POST", url, {"body": {"text": {"nested": "object"}}}),
        ("POST", url, {"body": {"text": ""}}),
        ("POST", url, {"body": {"text": "   \n\t "}}),
        ("POST", url, {"body": {"text": "x" * 4001}}),
        ("POST", url, {"body": {"text": "nul \x00 inside"}}),
        ("POST", url, {"body": {"text": "hi", "extra": 1}}),
        ("POST", url, {"body": {"text": "hi", "message_id": 7}}),
        ("POST", url, {"body": {"text": "hi", "message_id": "spaces are bad"}}),
        ("POST", url, {"body": {"text": "hi", "message_id": "x" * 101}}),
        ("POST", url, {"raw": b'{"text": "' + b"a" * 100_000 + b'"}'}),
        ("POST", url, {"raw": b'{"text": "hi"}', "headers": {"Content-Type": "text/plain"}}),
        ("POST", url, {"raw": b'{"text": "hi"}', "headers": {"Content-Length": "999999999"}}),
        ("POST", "/sessions/not-a-session/messages", {"body": {"text": "hi"}}),
        ("POST", "/sessions/" + "0" * 32 + "/messages", {"body": {"text": "hi"}}),
        ("GET", "/sessions/" + "f" * 32, {}),
        ("GET", "/sessions/../etc/passwd", {}),
        ("GET", "/sessions/%00", {}),
        ("GET", "/sessions/" + "0" * 32 + "/ticks", {}),
        ("DELETE", "/sessions/" + "a" * 32, {}),
        ("GET", url, {}),
        ("PUT", url, {"body": {"text": "hi"}}),
        ("DELETE", "/sessions", {}),
        ("POST", "/sessions", {"body": {"tree": "other"}}),
        ("POST", "/sessions", {"body": [1, 2]}),
        ("GET", "/no/such/route", {}),
        ("GET", "/static/no-such-file.js", {}),
        ("POST", "/health", {}),
        ("GET", "/api/transcript", {}),
        ("GET", "/health", {"headers": {"Authorization": None}}),
        ("GET", "/health", {"headers": {"Authorization": "Bearer wrong-key"}}),
        ("POST", url, {"body": {"text": "hi"}, "headers": {"Authorization": "Basic czNjcmV0LWtleQ=="}}),
        ("GET", f"/sessions/{sid}", {"headers": {"Authorization": "Bearer " + KEY + "x"}}),
    ]


def test_malformed_requests_get_a_4xx_json_error_and_the_server_stays_healthy(keyed):
    sid = new_session(keyed)
    cases = _malformed(sid)
    assert len(cases) >= 30
    for method, path, options in cases:
        status, body = keyed.request(method, path, **options)
        assert 400 <= status < 500, (method, path, status, body)
        assert isinstance(body, dict) and set(body["error"]) == {"status", "code", "message"}, (method, path, body)
        assert body["error"]["status"] == status and "Traceback" not in body["error"]["message"]
    assert keyed.request("GET", "/health")[0] == 200
    assert say(keyed, sid, "still fine")["turn"] == 1


def test_the_api_key_guards_every_request_and_the_websocket(keyed):
    from websockets.exceptions import InvalidStatus
    from websockets.sync.client import connect

    assert keyed.request("GET", "/", headers={"Authorization": None})[0] == 401
    assert keyed.request("GET", "/static/app.js", headers={"Authorization": None})[0] == 401
    sid = new_session(keyed)
    for url in (f"ws://127.0.0.1:{keyed.port}/sessions/{sid}/events",
                f"ws://127.0.0.1:{keyed.port}/sessions/{sid}/events?access_token=wrong"):
        with pytest.raises(InvalidStatus):
            connect(url, open_timeout=10).close()
    with connect(f"ws://127.0.0.1:{keyed.port}/sessions/{sid}/events?access_token={KEY}", open_timeout=10) as ws:
        assert json.loads(ws.recv(timeout=10))["type"] == "hello"
    status, page = keyed.request("GET", f"/?access_token={KEY}", headers={"Authorization": None})
    assert status == 200 and "app.js" in page


def test_binding_beyond_loopback_needs_a_key():
    from engine.errors import EngineError
    from engine.server.app import ServerConfig, serve

    with pytest.raises(EngineError, match="--api-key"):
        serve(ServerConfig(backend=ScriptedLLM({})), host="0.0.0.0", port=1)


def test_a_restored_session_continues_a_pending_proposal():
    first = Session("bt_action", "kitchen", ScriptedLLM(_modification()))
    proposal = first.send("pancakes with syrup but no berries")
    assert proposal.category == "modification" and not proposal.done
    state = json.loads(json.dumps(first.snapshot()))  # as the store keeps it
    first.close()
    second = Session("bt_action", "kitchen", ScriptedLLM(_modification()))
    second.restore(state)
    assert second.snapshot() == state
    accepted = second.send("yes please")
    assert accepted.done and accepted.plan["sequence"][0]["action"] == "cook_pancakes(3)"
    second.close()


def _user_messages(srv, sid):
    status, state = srv.request("GET", f"/sessions/{sid}")
    assert status == 200, state
    return state, [m["content"] for m in state["messages"] if m["role"] == "user"]


def test_sessions_survive_a_restart(tmp_path):
    state_dir = tmp_path / "state"
    with Server(state_dir) as srv:
        sids = [new_session(srv) for _ in range(3)]
        for i, sid in enumerate(sids):
            say(srv, sid, f"first of {i}")
    with Server(state_dir) as srv:
        for i, sid in enumerate(sids):
            assert say(srv, sid, f"second of {i}")["turn"] == 2
            assert _user_messages(srv, sid)[1] == [f"first of {i}", f"second of {i}"]


def test_kill_9_during_a_turn_then_the_conversation_goes_on(tmp_path, monkeypatch):
    state_dir = tmp_path / "state"
    srv = Server(state_dir).start()
    try:
        sid = new_session(srv)
        say(srv, sid, "one", "t1")
        say(srv, sid, "two", "t2")
        failed = []
        worker = threading.Thread(target=lambda: failed.append(_try(srv, sid, "three, slowly", "t3")))
        worker.start()
        deadline = time.monotonic() + 10
        while not srv.request("GET", f"/sessions/{sid}")[1]["busy"]:
            assert time.monotonic() < deadline, "the slow turn never started"
            time.sleep(0.05)
        killed = time.monotonic()
        srv.kill()
        worker.join(10)
        assert failed == [True], "the client saw the connection die"
    finally:
        srv.stop()
    monkeypatch.setenv("BT_ACTION_FAST", "1")  # the retried turn need not be slow
    try:
        srv = Server(state_dir).start()
        restarted = time.monotonic()
        state, users = _user_messages(srv, sid)
        assert users == ["one", "two"] and state["turns"] == 2, "nothing of the killed turn was kept"
        assert state["interrupted"] == {"message_id": "t3", "text": "three, slowly"}
        reply = say(srv, sid, "three, slowly", "t3")  # the client retries with the same id
        recovered = time.monotonic()
        assert reply["turn"] == 3 and "three, slowly" in reply["text"] and "replayed" not in reply
        assert say(srv, sid, "three, slowly", "t3")["replayed"] is True
        say(srv, sid, "four", "t4")
        state, users = _user_messages(srv, sid)
        assert users == ["one", "two", "three, slowly", "four"] and state["interrupted"] is None
        lines = [json.loads(line) for line in open(state["transcript"], encoding="utf-8")]
        assert [e["content"] for e in lines if e["event"] == "message" and e["role"] == "user"] == users
        assert [e["turn"] for e in lines if e["event"] == "ticks"] == [1, 2, 3, 4]
        print(f"\nkill -9 mid-turn: restart ready in {restarted - killed:.2f} s, the retried turn answered "
              f"{recovered - killed:.2f} s after the kill")
    finally:
        srv.stop()


def _try(srv, sid, text, message_id) -> bool:
    """True when the request failed at the connection (the server died under it)."""
    try:
        srv.request("POST", f"/sessions/{sid}/messages", {"text": text, "message_id": message_id}, timeout=60)
    except OSError:
        return True
    return False


def test_ticks_derived_from_a_transcript_split_at_the_root():
    from engine.server.events import ticks_from_turn, transcript_timeline

    reply = {"trace": [["r/a", "FAILURE"], ["r", "RUNNING"], ["r/a", "SUCCESS"], ["r/b", "RUNNING"], ["r", "RUNNING"]],
             "notes": [{"node": "r/a", "p_yes": 0.2}, {"node": "r/b", "p_yes": 0.9}]}
    ticks = ticks_from_turn(1, reply, [{"node": "r/b", "kind": "yes_no", "text": "yes"}], 5.0)
    assert [[n["path"] for n in t["nodes"]] for t in ticks] == [["r/a", "r"], ["r/a", "r/b", "r"]]
    assert [[n["node"] for n in t["notes"]] for t in ticks] == [["r/a"], ["r/b"]]
    assert ticks[1]["calls"][0]["text"] == "yes" and "writes" not in ticks[0]
    for tick in ticks:
        jsonschema.validate(tick, TICK)
    lines = [{"event": "session", "tree": "t"}, {"event": "message", "role": "robot", "content": "hi"},
             {"event": "message", "role": "user", "content": "go"}, {"event": "turn", "reply": reply, "calls": []}]
    timeline = transcript_timeline(lines)
    assert [m["turn"] for m in timeline["messages"]] == [0, 1] and len(timeline["ticks"]) == 2
