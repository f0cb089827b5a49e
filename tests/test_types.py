"""The engine type-checks: ``mypy engine`` with the ``[tool.mypy]`` settings in pyproject.toml."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.slow
def test_mypy_engine_is_clean():
    # mypy's incremental cache checks each file's hash and its dependencies' interfaces, so a stale
    # .mypy_cache cannot hide an error; it only makes a repeated run faster.
    result = subprocess.run([sys.executable, "-m", "mypy", "engine"], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, f"mypy engine failed:\n{result.stdout}{result.stderr}"
