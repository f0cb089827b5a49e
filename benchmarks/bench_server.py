"""Load on `bt-action serve`: many concurrent sessions, each a conversation of several turns, on a scripted LLM
(a test double answering in microseconds, so this measures the server: HTTP, the tree, SQLite, threads).

Loopback only (a server subprocess on 127.0.0.1 and a free port), bounded (every request has a timeout, the
whole run a deadline) and self-stopping. Checks that no message is lost or duplicated: every reply quotes the
message it answers, turns count 1..N in order, and each session's stored history holds exactly its messages.

    .venv/bin/python benchmarks/bench_server.py [--sessions 100] [--turns 10] [--workers 4] [--deadline 600]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.common import table  # noqa: E402
from benchmarks.scripted_server import Server  # noqa: E402


def conversation(server: Server, sid: str, turns: int, start: threading.Barrier, deadline: float) -> dict:
    """One client: ``turns`` messages in order; its latencies and what went wrong."""
    latencies, problems = [], []
    start.wait(60)
    for turn in range(1, turns + 1):
        if time.monotonic() > deadline:
            problems.append(f"{sid}: deadline passed before turn {turn}")
            break
        text = f"session {sid[:8]} message {turn}"
        began = time.perf_counter()
        try:
            status, reply = server.request("POST", f"/sessions/{sid}/messages",
                                           {"text": text, "message_id": f"{sid[:8]}-{turn}"}, timeout=120)
        except OSError as exc:
            problems.append(f"{sid} turn {turn}: {exc}")
            continue
        latencies.append(time.perf_counter() - began)
        if status != 200:
            problems.append(f"{sid} turn {turn}: HTTP {status} {reply}")
        elif reply["turn"] != turn or f"'{text}'" not in reply["text"] or reply.get("session") != sid:
            problems.append(f"{sid} turn {turn}: a reply to another message: {reply.get('turn')} {reply['text']!r}")
    return {"sid": sid, "latencies": latencies, "problems": problems}


def percentile(values: list[float], q: float) -> float:
    return statistics.quantiles(values, n=100, method="inclusive")[q - 1] if len(values) > 1 else values[0]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sessions", type=int, default=100)
    parser.add_argument("--turns", type=int, default=10)
    parser.add_argument("--workers", type=int, default=4, help="the server's turn threads")
    parser.add_argument("--deadline", type=float, default=600.0, help="seconds the whole run may take")
    args = parser.parse_args()
    deadline = time.monotonic() + args.deadline
    import os

    os.environ["BT_ACTION_WORKERS"] = str(args.workers)
    with tempfile.TemporaryDirectory() as folder, Server(Path(folder) / "state") as server:
        began = time.perf_counter()
        sids = [server.request("POST", "/sessions", {})[1]["id"] for _ in range(args.sessions)]
        created = time.perf_counter() - began
        start = threading.Barrier(args.sessions)
        began = time.perf_counter()
        with ThreadPoolExecutor(args.sessions) as pool:
            results = list(pool.map(lambda sid: conversation(server, sid, args.turns, start, deadline), sids))
        elapsed = time.perf_counter() - began
        problems = [p for r in results for p in r["problems"]]
        lost = duplicated = 0
        for sid in sids:  # what the server kept: exactly each session's messages, once, in order
            status, state = server.request("GET", f"/sessions/{sid}")
            users = [m["content"] for m in state["messages"] if m["role"] == "user"]
            expected = [f"session {sid[:8]} message {t}" for t in range(1, args.turns + 1)]
            lost += len(set(expected) - set(users))
            duplicated += len(users) - len(set(users)) + len(set(users) - set(expected))
            if state["turns"] != args.turns:
                problems.append(f"{sid}: {state['turns']} turns stored")
    latencies = [x for r in results for x in r["latencies"]]
    total = args.sessions * args.turns
    figures = [("sessions created in", f"{created:.2f} s"), ("turns ran in", f"{elapsed:.2f} s"),
               ("turns per second", f"{len(latencies) / elapsed:.0f}")]
    if latencies:
        figures += [(f"turn latency {name}", f"{value * 1000:.0f} ms") for name, value in
                    (("p50", percentile(latencies, 50)), ("p95", percentile(latencies, 95)), ("max", max(latencies)))]
    figures += [("messages lost", lost), ("messages duplicated", duplicated), ("other problems", len(problems))]
    table(figures, ["figure", "value"], title=f"{args.sessions} concurrent sessions x {args.turns} turns = {total} "
                                              f"turns on 127.0.0.1 (scripted LLM, {args.workers} server threads)")
    for problem in problems[:10]:
        print("  " + problem)
    return 0 if not (lost or duplicated or problems) and len(latencies) == total else 1


if __name__ == "__main__":
    sys.exit(main())
