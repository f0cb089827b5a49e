"""`bt-action check-plan`: plan files in every format, stdin, --domain by name or path, --json, exit codes."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from engine.cli import main

ROOT = Path(__file__).resolve().parents[1]

# The reference's avocado toast as it ships (grills 2 sausages, plates 1, never plates the toast).
REFERENCE = {"sequence": [{"step": "1", "action": "toast_bread(1)"}, {"step": "2", "action": "grill_sausages(2)"},
                          {"step": "3", "action": "spread_on_bread(avocado)"},
                          {"step": "4", "action": "place_on_plate(grilled_sausages, 1)"},
                          {"step": "5", "action": "serve()"}]}
VALID = ["cook_pancakes(3)", "place_on_plate(cooked_pancakes, 3)", "place_on_plate(maple_syrup, 1)", "serve()"]


def check(tmp_path, capsys, content: str, *options: str, suffix: str = ".json") -> tuple[int, str]:
    path = tmp_path / f"plan{suffix}"
    path.write_text(content, encoding="utf-8")
    code = main(["check-plan", *options, str(path)])
    return code, capsys.readouterr().out


def test_paper_format_with_problems_per_step(tmp_path, capsys):
    code, out = check(tmp_path, capsys, json.dumps(REFERENCE), "--domain", "kitchen")
    lines = out.splitlines()
    assert code == 1
    assert lines[0].endswith("plan.json: step 2: grill_sausages(2) makes grilled_sausages, but 1 of the 2 made is "
                             "left over at the end (use it up with place_on_plate(grilled_sausages, count) or "
                             "place_on_sandwich(grilled_sausages, count), or make fewer)")
    assert lines[1].endswith("plan.json: step 3: spread_on_bread(avocado) makes avocado_toast, but it is left over "
                             "at the end (use it up with combine_breads(avocado_toast, second), "
                             "place_on_plate(avocado_toast, count) or place_on_sandwich(avocado_toast, count), or "
                             "remove this step)")
    assert lines[2] == "2 problems"


@pytest.mark.parametrize("content, suffix", [
    (json.dumps({"sequence": [{"step": str(i), "action": a} for i, a in enumerate(VALID, 1)]}), ".json"),
    (json.dumps({"steps": VALID}), ".json"),
    (json.dumps(VALID), ".json"),
    ("".join(f"- {a}\n" for a in VALID), ".yaml"),
    ("sequence:\n" + "".join(f"  - {{step: '{i}', action: '{a}'}}\n" for i, a in enumerate(VALID, 1)), ".yaml"),
    ("\n".join(VALID) + "\n", ".txt"),
])
def test_every_format_is_read(tmp_path, capsys, content, suffix):
    code, out = check(tmp_path, capsys, content, suffix=suffix)
    assert (code, out.split(": ", 1)[1]) == (0, "valid plan of 4 steps for kitchen\n")


def test_json_output(tmp_path, capsys):
    code, out = check(tmp_path, capsys, json.dumps(["cook_bacon(500)", "serve()"]), "--json")
    assert code == 1
    assert json.loads(out) == {"valid": False, "steps": ["cook_bacon(500)", "serve()"], "problems": [
        {"step": 1, "action": "cook_bacon(500)", "message": "cook_bacon(500): cook_bacon: count must be between 1 "
         "and 8, got 500", "hint": ""}]}
    code, out = check(tmp_path, capsys, json.dumps(VALID), "--json")
    assert code == 0 and json.loads(out) == {"valid": True, "steps": VALID, "problems": []}


def test_a_plan_of_the_wrong_shape_is_invalid(tmp_path, capsys):
    code, out = check(tmp_path, capsys, '{"sequence": "serve()"}')
    assert code == 1 and out.endswith("plan.json: a plan needs a 'sequence' list of steps\n")
    code, out = check(tmp_path, capsys, '{"sequence": "serve()"}', "--json")
    assert json.loads(out)["problems"][0]["message"] == "a plan needs a 'sequence' list of steps"
    code, out = check(tmp_path, capsys, "[]")
    assert code == 1 and "the plan has no steps" in out


def test_domain_by_path_and_unknown_domain(tmp_path, capsys):
    code, out = check(tmp_path, capsys, json.dumps(VALID), "--domain", str(ROOT / "domains" / "kitchen"))
    assert code == 0
    assert main(["check-plan", "--domain", "kichen", str(tmp_path / "plan.json")]) == 1
    assert "unknown domain 'kichen'" in capsys.readouterr().err


def test_unreadable_file(capsys):
    assert main(["check-plan", "no/such/plan.json"]) == 2
    assert "no/such/plan.json: cannot read" in capsys.readouterr().err


def test_stdin_and_exit_code_in_a_real_process():
    done = subprocess.run([sys.executable, "-m", "engine", "check-plan", "--domain", "kitchen", "-"], cwd=ROOT,
                          input="cook_bacon(2)\nplace_on_plate(fried_bacon, 3)\nserve()\n", capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 1
    assert done.stdout.splitlines() == [
        "<stdin>: step 2: place_on_plate(fried_bacon, 3) needs 3 fried_bacon but only 2 are available by then "
        "(cook_bacon(count) makes more fried_bacon: add it before this step, or use fewer)", "1 problem"]
