"""Loading speed: in-process load+validate+check+build of the paper's tree with the kitchen domain, and the
whole-process wall time of `bt-action validate` (targets: < 50 ms and < 0.5 s).

    .venv/bin/python benchmarks/bench_load.py
"""

import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from engine.config.build import build  # noqa: E402
from engine.config.load import load_tree  # noqa: E402
from engine.domain import load_domain  # noqa: E402
from engine.registry import default_registry  # noqa: E402


def in_process(runs: int = 30) -> list[float]:
    registry = default_registry()
    load_tree(ROOT / "trees/bt_action.yaml", registry)  # warm caches (schemas) once, as a long-lived process would
    times = []
    for _ in range(runs):
        started = time.perf_counter()
        domain = load_domain("kitchen")
        tree = load_tree(ROOT / "trees/bt_action.yaml", registry)
        build(tree, registry)
        times.append(time.perf_counter() - started)
    assert domain.tasks
    return times


def whole_process(runs: int = 7) -> list[float]:
    times = []
    for _ in range(runs):
        started = time.perf_counter()
        subprocess.run([str(ROOT / ".venv/bin/bt-action"), "validate", "-q", "trees/bt_action.yaml",
                        "domains/kitchen/domain.yaml"], cwd=ROOT, check=True)
        times.append(time.perf_counter() - started)
    return times


if __name__ == "__main__":
    a = in_process()
    print(f"load+validate+check+build bt_action.yaml + kitchen: median {statistics.median(a) * 1000:.1f} ms, "
          f"min {min(a) * 1000:.1f} ms over {len(a)} runs (target < 50 ms)")
    b = whole_process()
    print(f"`bt-action validate` whole process: median {statistics.median(b):.3f} s, min {min(b):.3f} s over "
          f"{len(b)} runs (target < 0.5 s)")
