"""Data-driven: every file under tests/cases/invalid/ yields exactly the error lines in its .expected file.

Regenerate an .expected file only after reading the new output: BT_ACTION_UPDATE_EXPECTED=1.
"""

import os
from pathlib import Path

import pytest

from engine.config.load import check_file

CASES = sorted(Path("tests/cases/invalid").glob("*.yaml")) if Path("tests/cases/invalid").is_dir() else sorted(
    (Path(__file__).parent / "cases" / "invalid").glob("*.yaml"))


def _relative(path: Path) -> Path:
    root = Path(__file__).resolve().parents[1]
    return path.resolve().relative_to(root)


@pytest.mark.parametrize("case", CASES, ids=[c.stem for c in CASES])
def test_invalid_file_reports_exactly_the_expected_errors(case):
    case = _relative(case)
    expected_file = case.with_suffix(".expected")
    lines = [str(e) for e in check_file(case)]
    if os.environ.get("BT_ACTION_UPDATE_EXPECTED"):
        expected_file.write_text("\n".join(lines) + "\n", encoding="utf-8")
    expected = expected_file.read_text(encoding="utf-8").splitlines()
    assert lines == expected
    assert lines, "an invalid case must produce at least one error"


def test_there_are_at_least_25_failure_modes():
    assert len(CASES) >= 25
    assert all(c.with_suffix(".expected").is_file() for c in CASES)


def test_every_error_is_positioned_and_formatted():
    for case in CASES:
        for error in check_file(_relative(case)):
            assert error.line >= 1 and error.column >= 1, str(error)
            assert str(error).startswith(f"{_relative(case)}:{error.line}:{error.column}: error: ")
