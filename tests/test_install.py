"""A real (non-editable) install carries the schemas, trees and domains and works from anywhere."""

import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    out = tmp_path_factory.mktemp("wheel")
    result = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(out), str(ROOT)],
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    return next(out.glob("bt_action-*.whl"))


def test_wheel_contains_the_data_files(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for required in ("engine/_data/schemas/tree.schema.json", "engine/_data/schemas/domain.schema.json",
                     "engine/_data/trees/bt_action.yaml", "engine/_data/trees/prompts/bt_action.yaml",
                     "engine/_data/domains/kitchen/domain.yaml", "engine/cli/__init__.py"):
        assert required in names, required
    entry = next(n for n in names if n.endswith("entry_points.txt"))
    assert "bt-action = engine.cli:main" in zipfile.ZipFile(wheel).read(entry).decode()


def test_installed_package_finds_its_data_outside_the_checkout(wheel, tmp_path):
    target = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", str(target), str(wheel)],
                   check=True, timeout=600)
    code = ("import engine.config.resources as r, engine.config.load as l, sys; root = r.data_root(); "
            "assert str(root).startswith(sys.argv[1]), root; "
            "errors = l.check_file(root / 'trees' / 'bt_action_plus.yaml') + l.check_file(root / 'domains/kitchen/domain.yaml'); "
            "errors = [e for e in errors if e.severity == 'error']; assert not errors, errors; print(root)")
    result = subprocess.run([sys.executable, "-c", code, str(target)], cwd=tmp_path, capture_output=True, text=True,
                            env={"PYTHONPATH": str(target), "PATH": "/usr/bin:/bin"}, timeout=120)
    assert result.returncode == 0, result.stderr
    assert "_data" in result.stdout
