"""Finding domains (shipped, $BT_ACTION_DOMAIN_PATH, installed packages) and ``bt-action domains``."""

from __future__ import annotations

import json
import os
import textwrap
from pathlib import Path

import pytest

from engine.cli import main
from engine.config.load import check_file
from engine.domain import DOMAIN_PATH_VAR, available_domains, find_domains, load_domain, resolve_domain
from engine.errors import ConfigErrors

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = sorted(p.name for p in (ROOT / "domains").iterdir() if (p / "domain.yaml").is_file())

TEA = """\
domain: {name}
title: {title}
persona: {{name: Ada, role: a robot that makes tea, greeting: "Hello, I am Ada. Tea?"}}
item_kinds: {{ingredient: stocked raw material, prepared: made by an action}}
items:
  water: {{kind: ingredient, description: Fresh water., stock: 10}}
  tea: {{kind: prepared, description: A cup of tea.}}
actions:
  brew:
    description: Brew cups of tea.
    params: [{{name: cups, type: number, min: 1, max: 4}}]
    consumes: {{water: $cups}}
    produces: {{tea: $cups}}
tasks:
  cup_of_tea: {{title: cup of tea, description: Brew one cup., steps: ["brew(1)"]}}
"""


def write_domain(folder: Path, name: str, title: str = "Tea robot") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "domain.yaml").write_text(TEA.format(name=name, title=title), encoding="utf-8")
    return folder / "domain.yaml"


@pytest.fixture(autouse=True)
def _no_domain_path(monkeypatch):
    monkeypatch.delenv(DOMAIN_PATH_VAR, raising=False)


def listed(capsys, *flags: str) -> tuple[int, dict[str, dict]]:
    code = main(["domains", "--json", *flags])
    return code, {row["name"]: row for row in json.loads(capsys.readouterr().out)}


# --------------------------------------------------------------------------------------------------
# Shipped domains


@pytest.mark.parametrize("name", SHIPPED)
def test_every_shipped_domain_and_its_data_validate(name):
    folder = ROOT / "domains" / name
    for path in [folder / "domain.yaml", *(folder / f for f in ("cases.yaml", "calibration.yaml")
                                           if (folder / f).is_file())]:
        assert check_file(path) == [], path


def test_every_shipped_domain_lists_with_its_counts(capsys):
    assert {"kitchen", "barista", "household"} <= set(SHIPPED)
    code, rows = listed(capsys)
    assert code == 0
    assert set(rows) == set(SHIPPED)
    for name in SHIPPED:
        domain = load_domain(name)
        assert rows[name] == {"name": name, "title": domain.title, "source": "shipped",
                              "path": str(ROOT / "domains" / name / "domain.yaml"),
                              "actions": len(domain.actions), "items": len(domain.items),
                              "tasks": len(domain.tasks)}


def test_the_table(capsys):
    assert main(["domains"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].split() == ["NAME", "TITLE", "SOURCE", "ACTIONS", "ITEMS", "TASKS", "PATH"]
    kitchen = next(line for line in lines if line.startswith("kitchen "))
    assert "Kitchen assistant" in kitchen and " shipped " in kitchen and kitchen.endswith("domain.yaml")
    assert len({line.index(" shipped ") for line in lines[1:]}) == 1  # columns line up


# --------------------------------------------------------------------------------------------------
# $BT_ACTION_DOMAIN_PATH


def test_domain_path_folders_in_order_and_shadowing(tmp_path, monkeypatch, capsys):
    first, second = tmp_path / "first", tmp_path / "second"
    tea = write_domain(first / "tea", "tea")
    write_domain(second / "tea", "tea", "Second tea robot")        # shadowed by the first folder
    own_kitchen = write_domain(second / "kitchen", "kitchen", "My kitchen")  # shadows the shipped one
    (second / "notes").mkdir()                                      # no domain.yaml: not a domain
    monkeypatch.setenv(DOMAIN_PATH_VAR, os.pathsep.join([str(first), "", str(tmp_path / "missing"),
                                                         str(second)]))
    found = find_domains()
    assert found["tea"].path == tea and found["tea"].source == "path"
    assert found["kitchen"].path == own_kitchen and found["kitchen"].source == "path"
    assert found["barista"].source == "shipped" and "notes" not in found
    assert list(found) == sorted(found)
    assert resolve_domain("tea") == tea and load_domain("tea").title == "Tea robot"
    code, rows = listed(capsys)
    assert code == 0
    assert rows["tea"]["source"] == "path" and rows["tea"]["tasks"] == 1
    assert rows["kitchen"]["title"] == "My kitchen"


def test_a_broken_domain_is_listed_and_fails_the_command(tmp_path, monkeypatch, capsys):
    (tmp_path / "broken").mkdir()
    (tmp_path / "broken" / "domain.yaml").write_text("domain: broken\ntitle: Broken\n", encoding="utf-8")
    monkeypatch.setenv(DOMAIN_PATH_VAR, str(tmp_path))
    code, rows = listed(capsys)
    assert code == 1
    assert rows["broken"]["title"] is None and rows["broken"]["actions"] is None
    assert any("persona" in error for error in rows["broken"]["errors"])
    assert rows["kitchen"]["actions"] == 24
    assert main(["domains"]) == 1
    assert "(invalid: " in capsys.readouterr().out


# --------------------------------------------------------------------------------------------------
# Installed packages (entry points)


def install(site: Path, entry_points: str) -> None:
    """A distribution on ``site`` (put on sys.path) as an installer would leave it: its .dist-info."""
    info = site / "tea_robots-1.0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: tea-robots\nVersion: 1.0\n", encoding="utf-8")
    (info / "entry_points.txt").write_text(textwrap.dedent(entry_points), encoding="utf-8")


def test_entry_points_name_a_package_or_a_callable(tmp_path, monkeypatch, capsys):
    package = tmp_path / "tea_robots"
    package_domain = write_domain(package, "green_tea", "Green tea robot")
    (package / "__init__.py").write_text(
        "from pathlib import Path\n\ndef black_tea():\n    return Path(__file__).parent / 'black'\n",
        encoding="utf-8")
    black = write_domain(package / "black", "black_tea", "Black tea robot")
    install(tmp_path, """\
        [bt_action.domains]
        green_tea = tea_robots
        black_tea = tea_robots:black_tea
        """)
    monkeypatch.syspath_prepend(str(tmp_path))
    found = find_domains()
    assert found["green_tea"].path == package_domain and found["green_tea"].source == "package"
    assert found["black_tea"].path == black and found["black_tea"].source == "package"
    assert load_domain("black_tea").title == "Black tea robot"
    code, rows = listed(capsys)
    assert code == 0 and rows["green_tea"]["source"] == "package" and rows["green_tea"]["actions"] == 1


def test_a_broken_entry_point_is_skipped_with_a_warning(tmp_path, monkeypatch):
    (tmp_path / "empty_robots").mkdir()
    (tmp_path / "empty_robots" / "__init__.py").write_text("", encoding="utf-8")
    install(tmp_path, """\
        [bt_action.domains]
        missing = no_such_module_for_bt_action
        empty = empty_robots
        """)
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.warns(UserWarning) as caught:
        names = available_domains()
    messages = [str(w.message) for w in caught]
    assert any("missing = 'no_such_module_for_bt_action'" in m and "failed to load" in m for m in messages)
    assert any("empty = 'empty_robots'" in m and "holds no domain.yaml" in m for m in messages)
    assert "missing" not in names and "empty" not in names and "kitchen" in names


# --------------------------------------------------------------------------------------------------
# --domain: a name or a path


def test_a_name_or_a_path(tmp_path, monkeypatch):
    tea = write_domain(tmp_path / "tea", "tea")
    assert resolve_domain(str(tmp_path / "tea")) == tea     # a folder, though no name selects it
    assert resolve_domain(tea) == tea
    with pytest.raises(ConfigErrors, match="unknown domain 'tea'"):
        resolve_domain("tea")
    monkeypatch.setenv(DOMAIN_PATH_VAR, str(tmp_path))
    assert resolve_domain("tea") == tea
    with pytest.raises(ConfigErrors) as info:
        resolve_domain("tee")
    assert "did you mean 'tea'?" in str(info.value) and "known domains: barista, hotel, household, kitchen, tea;" \
        in str(info.value)
