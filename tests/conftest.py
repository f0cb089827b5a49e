import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:  # tests import the helpers they share with the benchmarks from benchmarks/
    sys.path.insert(0, str(ROOT))


@pytest.fixture(autouse=True, scope="session")
def _run_from_repo_root():
    """Error messages name files relative to the repository root, as a user running from there sees them."""
    os.chdir(ROOT)


@pytest.fixture
def registry():
    from engine.registry import default_registry

    return default_registry(plugins=False)
