"""`bt-action chat` and `run`, driven through stdin and a pseudo-terminal, answering from a recorded cassette."""

import json
import os
import pty
import select
import subprocess
import sys
import time
from pathlib import Path

import pytest

CASSETTE = Path("tests/cassettes/chat_embedded.json")
TURNS = "I'm hungry, what can you make?\nI want the bacon and egg sandwich\n"


def chat(*args, stdin=TURNS):
    return subprocess.run([sys.executable, "-m", "engine", "chat", "--tree", "bt_action", *args], input=stdin,
                          capture_output=True,
                          text=True, timeout=300)


def test_chat_reads_one_turn_per_line_and_replays_the_recorded_model(tmp_path):
    transcript = tmp_path / "chat.jsonl"
    result = chat("--replay", str(CASSETTE), "--transcript", str(transcript), "--trace")
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].startswith("Gregory: Hello!")
    assert sum(1 for line in lines if line.startswith("Gregory: ")) == 3, "greeting + one reply per turn"
    assert [line[5:] for line in lines if line.startswith("you: ")] == TURNS.splitlines(), "piped turns shown"
    assert "LLM calls" in result.stdout and "p_yes=" in result.stdout
    events = [json.loads(line) for line in transcript.read_text().splitlines()]
    users = [e["content"] for e in events if e["event"] == "message" and e["role"] == "user"]
    assert users == TURNS.splitlines()
    turns = [e for e in events if e["event"] == "turn"]
    assert len(turns) == 2 and all(c["prompt_hash"] for t in turns for c in t["calls"])


def test_replay_of_an_unrecorded_prompt_fails_loudly_naming_the_node():
    result = chat("--replay", str(CASSETTE), "--no-transcript", stdin="something never recorded\n")
    assert result.returncode == 2
    assert "no recording for node 'understand_instruction/" in result.stderr


def test_run_plays_a_script_and_saves_replies(tmp_path):
    script = tmp_path / "dialogue.yaml"
    script.write_text("turns:\n" + "".join(f"  - {json.dumps(t)}\n" for t in TURNS.splitlines()))
    out = tmp_path / "replies.json"
    result = subprocess.run([sys.executable, "-m", "engine", "run", "--tree", "bt_action", "--script", str(script),
                             "--replay",
                             str(CASSETTE), "--no-transcript", "-o", str(out)], capture_output=True, text=True,
                            timeout=300)
    assert result.returncode == 0, result.stderr
    replies = json.loads(out.read_text())
    assert [r["user"] for r in replies] == TURNS.splitlines()
    assert replies[0]["llm_calls"] >= 1, "the follow-up question is written by the (replayed) model"
    assert all(r["trace"] for r in replies)


def test_chat_in_a_pseudo_terminal_greets_answers_and_exits():
    pid, fd = pty.fork()
    if pid == 0:
        os.environ["PROMPT_TOOLKIT_NO_CPR"] = "1"
        os.execv(sys.executable, [sys.executable, "-m", "engine", "chat", "--tree", "bt_action", "--replay",
                                  str(CASSETTE), "--no-transcript"])
    output = b""

    def read_until(marker: bytes, since: int, limit: float = 120) -> bool:
        nonlocal output
        deadline = time.time() + limit
        while marker not in output[since:] and time.time() < deadline:
            ready, _, _ = select.select([fd], [], [], 0.5)
            if ready:
                try:
                    output += os.read(fd, 4096)
                except OSError:
                    break
        return marker in output[since:]

    try:
        assert read_until(b"you:", 0), output.decode(errors="replace")
        assert b"Gregory: Hello!" in output
        mark = len(output)
        os.write(fd, TURNS.splitlines()[0].encode() + b"\r")
        assert read_until(b"Gregory: ", mark), output[mark:].decode(errors="replace")
        assert read_until(b"you:", output.index(b"Gregory: ", mark))
        os.write(fd, b"exit\r")
        _, status = os.waitpid(pid, 0)
        assert os.WEXITSTATUS(status) == 0
    finally:
        try:
            os.close(fd)
        except OSError:
            pass


def test_default_chat_is_our_tree_and_needs_no_model_call_for_a_named_task():
    result = subprocess.run([sys.executable, "-m", "engine", "chat", "--replay", str(CASSETTE), "--no-transcript",
                             "--trace"], input="I want the bacon and egg sandwich\n", capture_output=True, text=True,
                            timeout=300)
    assert result.returncode == 0, result.stderr
    assert "Great, I will start on bacon and egg sandwich now." in result.stdout
    assert "[clear] 0 LLM calls" in result.stdout
