"""Fuzzing the loaders at length: every hostile special (the near-limit ones included) and N seeded
mutations of every shipped YAML file (benchmarks/file_mutations.py), each loaded as `bt-action validate` does.
Prints the counts; tracebacks and runs over the bounds must both be 0 (exit 1 otherwise).

    .venv/bin/python benchmarks/bench_fuzz.py [--mutations 10000] [--seed 0] [--jobs 2]
"""

import argparse
import resource
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.common import table  # noqa: E402
from benchmarks.file_mutations import MEGABYTES, SECONDS, check, mutations, specials  # noqa: E402


def run(job: tuple[int, object, bool]) -> tuple[str, bool, str, float, float | None]:
    index, case, trace = job
    with tempfile.TemporaryDirectory() as folder:
        outcome = check(case, Path(folder), trace_memory=trace)
    return case.name, bool(outcome.errors), outcome.problem, outcome.seconds, outcome.megabytes


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mutations", type=int, default=10_000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    started = time.perf_counter()
    jobs = [(i, c, True) for i, c in enumerate(specials(big=True))]
    jobs += [(len(jobs) + i, c, False) for i, c in enumerate(mutations(args.mutations, args.seed))]
    counts = {"ok": 0, "located errors": 0, "tracebacks": 0, "over the bound": 0}
    slowest, most_memory, shown = (0.0, ""), (0.0, ""), 0
    with ProcessPoolExecutor(args.jobs) as pool:
        for name, refused, problem, seconds, megabytes in pool.map(run, jobs, chunksize=16):
            if problem:
                counts["tracebacks"] += 1
                if shown < 5:
                    shown += 1
                    print(f"--- {name}\n{problem}", flush=True)
            else:
                counts["located errors" if refused else "ok"] += 1
            if seconds > SECONDS or (megabytes or 0) > MEGABYTES:
                counts["over the bound"] += 1
                print(f"over the bound: {name}: {seconds:.1f} s, {megabytes or 0:.0f} MB", flush=True)
            slowest = max(slowest, (seconds, name))
            most_memory = max(most_memory, (megabytes or 0.0, name))
    rss = max(resource.getrusage(who).ru_maxrss for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
    table([*counts.items(),
           ("max seconds", f"{slowest[0]:.2f} ({slowest[1]}); bound {SECONDS:g} s"),
           ("max traced memory of a special", f"{most_memory[0]:.0f} MB ({most_memory[1]}); bound {MEGABYTES} MB"),
           ("peak RSS of a process", f"{rss / 1024:.0f} MB"), ("wall", f"{time.perf_counter() - started:.0f} s")],
          ["figure", "value"], title=f"inputs: {len(jobs)} ({len(jobs) - args.mutations} hostile specials, "
                                     f"{args.mutations} mutations, seed {args.seed})")
    return 1 if counts["tracebacks"] or counts["over the bound"] else 0


if __name__ == "__main__":
    sys.exit(main())
