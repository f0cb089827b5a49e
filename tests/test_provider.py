"""The provider layer against a real HTTP server on 127.0.0.1 (stdlib, in a thread): retries, the real cause in
every error, API keys, timeouts; and what the Gateway does with malformed, endless or slow answers."""

import http.server
import json
import socket
import threading
import time

import pytest

from engine.llm.base import MAX_ANSWER_CHARS, Gateway, LLMError, Raw
from engine.llm.scripted import ScriptedLLM

pytest.importorskip("litellm")
pytest.importorskip("tenacity")

OK = {"id": "x", "object": "chat.completion", "created": 1, "model": "m",
      "choices": [{"index": 0, "message": {"role": "assistant", "content": "yes"}, "finish_reason": "stop"}]}
MESSAGES = [{"role": "user", "content": "hi"}]


class Server:
    """A chat-completions endpoint answering from a list of behaviours, one per request (the last repeats)."""

    def __init__(self):
        self.plan, self.requests, self.release = ["ok"], [], threading.Event()
        server = self

        class Handler(http.server.BaseHTTPRequestHandler):
            def log_message(self, *args):
                pass

            def do_POST(self):
                self.rfile.read(int(self.headers.get("content-length", 0)))
                server.requests.append(dict(self.headers))
                what = server.plan[min(len(server.requests), len(server.plan)) - 1]
                if what == "hang":
                    server.release.wait(10)
                    return
                status, kind, body = 200, "application/json", json.dumps(OK)
                if what == "html":
                    kind, body = "text/html", "<html><body>502 Bad Gateway from the proxy</body></html>"
                elif what.isdigit():
                    status, body = int(what), json.dumps({"error": {"message": f"the server says {what}"}})
                elif what == "no choices":
                    body = json.dumps({**OK, "choices": []})
                data = body.encode()
                self.send_response(status)
                self.send_header("content-type", kind)
                self.send_header("content-length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

        self.http = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.http.daemon_threads = True
        self.base = f"http://127.0.0.1:{self.http.server_address[1]}/v1"
        threading.Thread(target=self.http.serve_forever, daemon=True).start()

    def close(self):
        self.release.set()
        self.http.shutdown()
        self.http.server_close()


@pytest.fixture
def server(monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    s = Server()
    yield s
    s.close()


def backend(base, **kw):
    from engine.llm.provider import LiteLLM

    return LiteLLM("openai/test", api_base=base, **kw)


def fails(llm, kind):
    with pytest.raises(LLMError) as info:
        llm.raw("node", MESSAGES, max_tokens=4)
    assert info.value.kind == kind, str(info.value)
    assert "tenacity" not in str(info.value)
    return str(info.value)


def test_transient_failures_are_retried_until_an_answer(server):
    server.plan = ["500", "429", "ok"]
    assert backend(server.base, timeout=10).raw("node", MESSAGES, max_tokens=4).text == "yes"
    assert len(server.requests) == 3


@pytest.mark.parametrize("status", ["500", "503", "429"])
def test_a_persistent_server_error_names_the_status_and_message_after_the_retries(server, status):
    server.plan = [status]
    message = fails(backend(server.base, timeout=10, num_retries=2), "provider")
    assert f"HTTP {status}" in message and f"the server says {status}" in message
    assert len(server.requests) == 3


def test_401_is_not_retried_and_points_at_the_key(server):
    server.plan = ["401"]
    message = fails(backend(server.base, timeout=10), "provider")
    assert "HTTP 401" in message and "--api-key" in message and len(server.requests) == 1


def test_an_html_page_is_named_as_such(server):
    server.plan = ["html"]
    message = fails(backend(server.base, timeout=10), "provider")
    assert "HTML page" in message and "502 Bad Gateway" in message and len(server.requests) == 1


def test_connection_refused_is_named():
    with socket.socket() as s:  # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    message = fails(backend(f"http://127.0.0.1:{port}/v1", timeout=5), "provider")
    assert "connection refused" in message


def test_a_hung_server_costs_one_timeout_not_one_per_retry(server):
    server.plan = ["hang"]
    started = time.monotonic()
    message = fails(backend(server.base, timeout=1.0), "timeout")
    assert "within 1 s" in message and time.monotonic() - started < 2.5


def test_the_turn_deadline_bounds_a_call_below_its_own_timeout(server):
    server.plan = ["hang"]
    gateway = Gateway(backend(server.base, timeout=30), turn_seconds=1.0)
    gateway.start_turn()
    started = time.monotonic()
    with pytest.raises(LLMError) as info:
        gateway.yes_no("node", MESSAGES)
    assert info.value.kind == "timeout" and time.monotonic() - started < 2.5


def test_a_response_without_choices_is_a_provider_error(server):
    server.plan = ["no choices"]
    assert "no choices" in fails(backend(server.base, timeout=5), "provider")


def test_api_keys_local_servers_get_a_dummy_and_an_explicit_one_is_sent(server, monkeypatch):
    from engine.llm.provider import NO_KEY

    backend(server.base, timeout=5).raw("node", MESSAGES, max_tokens=4)
    backend(server.base, timeout=5, api_key="sk-mine").raw("node", MESSAGES, max_tokens=4)
    monkeypatch.setenv("OPENAI_API_KEY", "sk-from-env")
    backend(server.base, timeout=5).raw("node", MESSAGES, max_tokens=4)
    sent = [{k.lower(): v for k, v in r.items()}["authorization"] for r in server.requests]
    assert sent == [f"Bearer {NO_KEY}", "Bearer sk-mine", "Bearer sk-from-env"]


def test_cli_passes_api_key_and_timeouts(monkeypatch):
    from engine import cli
    from engine.cli import chat

    args = cli.parser().parse_args(["chat", "--model", "openai/x", "--api-base", "http://127.0.0.1:1/v1",
                                    "--api-key", "sk-1", "--timeout", "3", "--turn-timeout", "9"])
    llm = chat.backend_for(args)
    assert (llm.api_key, llm.timeout, args.turn_timeout) == ("sk-1", 3.0, 9.0)
    for command in (["run", "--script", "x.yaml"], ["eval"], ["calibrate"]):
        assert cli.parser().parse_args([*command, "--api-key", "k"]).api_key == "k"


# -- what the Gateway accepts from any back end ----------------------------------------------------------


@pytest.mark.parametrize("answer", [
    Raw("yes", [{"yes": 1e6}]),  # math.exp overflow
    Raw("yes", [{None: -0.1}]),
    Raw("yes", [{"yes": float("nan")}]),
    Raw("yes", [{"yes": "high"}]),
    Raw("yes", ["yes"]),
    Raw(None),
    "yes",  # a back end returning a bare string, not a Raw
])
def test_malformed_answers_are_unparseable_errors(answer):
    class Bare(ScriptedLLM):
        def raw(self, node, messages, **kw):
            return answer

    gateway = Gateway(Bare({}), retries=0)
    gateway.start_turn()
    with pytest.raises(LLMError) as info:
        gateway.yes_no("node", MESSAGES)
    assert info.value.kind == "unparseable" and "malformed" in str(info.value)


def test_an_endless_answer_is_cut_and_the_call_says_so():
    gateway = Gateway(ScriptedLLM({"*": "word " * 2_000_000}))
    gateway.start_turn()
    text = gateway.text("node", MESSAGES)
    assert len(text) <= MAX_ANSWER_CHARS
    assert gateway.calls[-1].truncated == 10_000_000


def test_a_slow_back_end_ends_the_turn_at_the_deadline():
    def slow(messages):
        time.sleep(0.3)
        return "no"

    gateway = Gateway(ScriptedLLM({"*": slow}), turn_seconds=0.5)
    gateway.start_turn()
    ask = [[{"role": "user", "content": f"question {i}"}] for i in range(4)]  # distinct: no cache hits
    gateway.yes_no("a", ask[0])
    with pytest.raises(LLMError) as info:
        gateway.yes_no("b", ask[1])
    assert info.value.kind == "timeout"
    with pytest.raises(LLMError):  # the deadline holds for the rest of the turn
        gateway.yes_no("c", ask[2])
    gateway.start_turn()
    assert gateway.yes_no("d", ask[3])[0] == 0.0, "a new turn has a new deadline"
