"""The embedded model in a real conversation turn: load time, resident memory, LLM calls, prompt tokens and
wall seconds per turn, with and without llama.cpp's prefix (KV cache) reuse.

    .venv/bin/python benchmarks/bench_embedded.py            # takes a few minutes on 2 cores
"""

import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TURNS = ["I want the bacon and egg sandwich", "Can I get pancakes without berries?", "I'm hungry"]


def measure(no_reuse: bool) -> None:
    sys.path.insert(0, str(ROOT))
    if no_reuse:
        os.environ["BT_ACTION_NO_PREFIX_REUSE"] = "1"
    from engine.llm import embedded
    from engine.runtime.session import Session

    started = time.perf_counter()
    embedded.load("smollm2")
    load = time.perf_counter() - started
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    rows = []
    for text in TURNS:
        session = Session("bt_action", "kitchen", "embedded/smollm2", executor=_Quiet())
        started = time.perf_counter()
        reply = session.send(text)
        rows.append((text, reply.category, reply.llm_calls, sum(c.prompt_tokens for c in reply.calls),
                     time.perf_counter() - started))
    label = "without prefix reuse" if no_reuse else "with prefix reuse"
    print(f"[{label}] model load {load:.2f} s, peak RSS after load {rss:.0f} MB, "
          f"peak RSS after turns {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")
    for text, category, calls, tokens, seconds in rows:
        print(f"  {text!r:42} -> {category:12} {calls} calls, {tokens:5d} prompt tokens, {seconds:5.1f} s")
    print(f"  median {statistics.median(r[4] for r in rows):.1f} s per turn, "
          f"{statistics.median(r[4] / r[2] for r in rows):.2f} s per call")


class _Quiet:
    def execute(self, plan, task, domain):
        pass


if __name__ == "__main__":
    if len(sys.argv) > 1:
        measure(sys.argv[1] == "no-reuse")
    else:
        for mode in ("reuse", "no-reuse"):  # separate processes: a fresh model and KV cache each
            subprocess.run([sys.executable, __file__, mode], check=True)
