"""Regression guard: the recorded evaluations on the embedded model replay to exactly the same report.

``docs/results/<name>/`` holds the report of ``bt-action eval --model embedded/smollm2 --record
tests/cassettes/eval/<domain>`` (see docs/results.md); replaying its cassettes must reproduce every case,
turn, error type, call count, token count and recorded latency. A changed prompt, tree or grounding rule
shows up here as a missing recording (re-record) or as a changed result (look at why).
"""

import json
from pathlib import Path

import pytest

from engine.cli import main

RESULTS = Path("docs/results")
CASSETTES = Path("tests/cassettes/eval")
RECORDED = sorted(p.name for p in RESULTS.iterdir()
                  if (p / "report.json").is_file() and (CASSETTES / p.name.split("-")[0]).is_dir())


@pytest.mark.parametrize("name", RECORDED)
def test_recorded_evaluation_replays_to_the_same_report(name, tmp_path, capsys):
    recorded = json.loads((RESULTS / name / "report.json").read_text(encoding="utf-8"))
    domain = recorded["domain"]
    trees = [t["summary"]["tree"] for t in recorded["trees"]]
    args = ["eval", "--domain", domain, "--replay", str(CASSETTES / domain), "-o", str(tmp_path)]
    for tree in trees:
        args += ["--tree", tree]
    if recorded.get("tags"):
        for tag in recorded["tags"]:
            args += ["--tag", tag]
    assert main(args) == 0
    replayed = json.loads((tmp_path / "report.json").read_text(encoding="utf-8"))
    for got, want in zip(replayed["trees"], recorded["trees"]):
        assert got["summary"] == want["summary"]
        assert got["cases"] == want["cases"]
    assert (RESULTS / name / "report.md").read_text(encoding="utf-8") == (tmp_path / "report.md").read_text(
        encoding="utf-8")


def test_the_kitchen_evaluations_are_recorded():
    assert {"kitchen-core18", "kitchen-plus"} <= set(RECORDED)
