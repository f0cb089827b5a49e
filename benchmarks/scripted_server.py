"""A real ``bt-action serve`` process on a scripted LLM (a test double), for the server tests, the browser test
and the benchmark: loopback only, a free port, stopped (or killed) by its owner.

The robot asks a follow-up that quotes the user's message, so every reply names the message it answers; a
message containing "slowly" makes the model take SLOW seconds (a turn to kill the server in).

Run as a script: ``python benchmarks/scripted_server.py STATE_DIR PORT [API_KEY]``.
"""

from __future__ import annotations

import http.client
import json
import os
import re
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SLOW = 20.0


def follow_up(messages: list[dict[str, str]]) -> str:
    users = re.findall(r"^User: (.*)$", messages[-1]["content"], re.M)
    said = users[-1] if users else "?"
    if "slowly" in said and not os.environ.get("BT_ACTION_FAST"):
        time.sleep(SLOW)
    return f"You said '{said}'. Which dish would you like?"


def backend():
    from engine.llm.scripted import ScriptedLLM

    return ScriptedLLM({"*is_ambiguous": "yes", "*follow_up*": follow_up}, default="no")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Server:
    """``python benchmarks/scripted_server.py`` in a subprocess; ``request`` talks to it."""

    def __init__(self, state_dir: Path, key: str | None = None, port: int | None = None):
        self.state_dir, self.key, self.port = Path(state_dir), key, port or free_port()
        self.process: subprocess.Popen | None = None

    def start(self, timeout: float = 30.0) -> Server:
        self.log = (self.state_dir.parent / f"server-{self.port}.log").open("ab")
        self.process = subprocess.Popen([sys.executable, __file__, str(self.state_dir), str(self.port), self.key or ""],
                                        cwd=ROOT, stdout=self.log, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"the server exited with {self.process.returncode}; see {self.log.name}")
            try:
                if self.request("GET", "/health")[0] == 200:
                    return self
            except OSError:
                time.sleep(0.1)
        raise RuntimeError(f"the server did not answer within {timeout} s")

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def request(self, method: str, path: str, body: object = None, headers: dict | None = None, raw: bytes | None = None,
                timeout: float = 30.0) -> tuple[int, object]:
        """(status, parsed JSON body or the text) of one request; the key is sent unless headers override it."""
        connection = http.client.HTTPConnection("127.0.0.1", self.port, timeout=timeout)
        sent = {"Content-Type": "application/json"}
        if self.key:
            sent["Authorization"] = f"Bearer {self.key}"
        sent.update(headers or {})
        sent = {k: v for k, v in sent.items() if v is not None}
        data = raw if raw is not None else (json.dumps(body).encode() if body is not None else None)
        try:
            connection.request(method, path, body=data, headers=sent)
            response = connection.getresponse()
            payload = response.read()
        finally:
            connection.close()
        try:
            return response.status, json.loads(payload)
        except ValueError:
            return response.status, payload.decode("utf-8", "replace")

    def kill(self) -> None:
        """``kill -9``: no cleanup of any kind."""
        if self.process and self.process.poll() is None:
            os.kill(self.process.pid, signal.SIGKILL)
            self.process.wait(10)

    def stop(self) -> None:
        if self.process and self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(15)
            except subprocess.TimeoutExpired:
                self.kill()
        if getattr(self, "log", None):
            self.log.close()

    def __enter__(self) -> Server:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    from engine.server.app import ServerConfig, serve

    state, port, key = sys.argv[1], int(sys.argv[2]), (sys.argv[3] if len(sys.argv) > 3 else "") or None
    serve(ServerConfig(backend=backend(), tree="bt_action", domain="kitchen", state_dir=Path(state), api_key=key,
                       workers=int(os.environ.get("BT_ACTION_WORKERS", "4"))), "127.0.0.1", port)
