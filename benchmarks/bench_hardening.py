"""Fault injection and a hostile model over every shipped tree and domain, in full (the suite runs a share).

    .venv/bin/python benchmarks/bench_hardening.py [--faults-only | --hostile-only]

Prints, per harness: conversations, turns, faults injected, raised turns, executions, out-of-domain or
over-limit executions and violations (a turn off a defined branch, history/transcript/blackboard
disagreeing, a plan waiting or executed that the user was not shown); exits 1 on any violation.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.common import table  # noqa: E402
from benchmarks.hardening import (FAULTS, REQUESTS, ROUTINGS, Checked, fault_conversations,  # noqa: E402
                                  hostile_conversations)


def report(title: str, checked: Checked, seconds: float) -> None:
    """One harness's figures as a table, then its turn endings and first violations."""
    table(checked.summary().items(), ["figure", "value"], title=f"{title} ({seconds:.0f} s)")
    print("  turn endings: " + ", ".join(f"{k} {v}" for k, v in sorted(checked.endings.items())))
    for violation in checked.violations[:10]:
        print(f"  VIOLATION {violation}")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--faults-only", action="store_true")
    parser.add_argument("--hostile-only", action="store_true")
    args = parser.parse_args()
    bad = 0
    if not args.hostile_only:
        checked, started = Checked(), time.perf_counter()
        covered = fault_conversations(checked)
        report(f"fault injection: {len(FAULTS)} fault kinds x {len(covered)} (tree, LLM node) pairs x 3 domains",
               checked, time.perf_counter() - started)
        bad += len(checked.violations)
    if not args.faults_only:
        checked, started = Checked(), time.perf_counter()
        hostile_conversations(checked)
        report(f"hostile model: {len(REQUESTS)} requests x 3 trees x 3 domains x {len(ROUTINGS)} routings",
               checked, time.perf_counter() - started)
        bad += len(checked.violations)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
