"""``ruff check engine`` is clean: pyflakes, pycodestyle's E4/E7/E9, and a docstring on every public definition.

The rules are pyproject.toml's ``[tool.ruff.lint]``; ruff is a ``dev`` dependency, pinned there.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def ruff(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess[str]:
    """Run the venv's ruff from the repository root (so it reads pyproject.toml)."""
    return subprocess.run(
        [sys.executable, "-m", "ruff", *args], cwd=ROOT, input=stdin, capture_output=True, text=True, timeout=120
    )


def test_ruff_finds_nothing_in_engine():
    result = ruff("check", "engine", "--no-cache", "--output-format", "concise")
    assert result.returncode == 0, f"ruff check engine:\n{result.stdout}{result.stderr}"


def test_ruff_reports_an_undocumented_public_function_and_an_unused_import():
    """The configuration is the one in force: a (virtual) file in engine/ with both faults fails the check."""
    probe = '"""A probe."""\n\nimport os\n\n\ndef public():\n    return 1\n\n\ndef _private():\n    return 2\n'
    result = ruff("check", "--no-cache", "--output-format", "concise", "--stdin-filename", "engine/lint_probe.py", "-",
                  stdin=probe)
    assert result.returncode == 1, result.stdout + result.stderr
    assert "D103" in result.stdout and "F401" in result.stdout, result.stdout
    assert result.stdout.count("D103") == 1, result.stdout  # the private function needs none
