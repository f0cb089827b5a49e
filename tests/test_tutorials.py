"""The tutorials work end to end: the files they build load together, the oracle passes every case of the
tutorial domain on the tutorial tree and a shipped tree, and the command output they show is what the
commands print.

``tests/test_docs.py`` checks each YAML block on its own. Here the blocks that make the tutorials' files
are marked in the Markdown with ``<!-- file: NAME -->`` just before the block; a deliberately broken
version is a ``diff`` block marked ``<!-- broken: NAME -->``, followed by the ``text`` block that shows
what ``bt-action`` prints for it.
"""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path

import pytest

from engine.cli import main
from engine.config.load import load_tree
from engine.domain import load_domain
from engine.evaluation.cases import load_cases
from engine.evaluation.fit_llm import load_examples

ROOT = Path(__file__).resolve().parent.parent
DOMAINS_DOC = ROOT / "docs" / "authoring-domains.md"
TREES_DOC = ROOT / "docs" / "authoring-trees.md"

# Where each marked file lives in the workspace the tutorials assume (the root of a checkout).
PLACES = {
    "domain.yaml": "my_domains/library/domain.yaml",
    "cases.yaml": "my_domains/library/cases.yaml",
    "calibration.yaml": "my_domains/library/calibration.yaml",
    "plan.txt": "plan.txt",
    "catalogue_only.yaml": "trees/catalogue_only.yaml",
    "first_checks.yaml": "trees/first_checks.yaml",
    "compact.yaml": "trees/compact.yaml",
}
MARKED = re.compile(r"<!-- (file|broken): ([\w.\-]+) -->\n```(\w+)\n(.*?)```\n", re.DOTALL)
TEXT_BLOCK = re.compile(r"```text\n(.*?)```", re.DOTALL)
CHECKED_COMMANDS = ("validate", "check-plan", "render-diagram", "nodes")  # fast, offline, no model


def marked(kind: str) -> list[tuple[str, str, str, int]]:
    """(name, language, body, end offset in its document) of every block marked as ``kind``."""
    return [(m.group(2), m.group(3), m.group(4), m.end()) for doc in (DOMAINS_DOC, TREES_DOC)
            for m in MARKED.finditer(doc.read_text(encoding="utf-8")) if m.group(1) == kind]


def files() -> dict[str, str]:
    return {name: body for name, _, body, _ in marked("file")}


def broken_cases() -> list[tuple[str, str, str]]:
    """(file name, diff, the output shown after it) of every broken example."""
    cases = []
    for doc in (DOMAINS_DOC, TREES_DOC):
        text = doc.read_text(encoding="utf-8")
        for m in MARKED.finditer(text):
            if m.group(1) == "broken":
                shown = TEXT_BLOCK.search(text, m.end())
                cases.append((m.group(2), m.group(4), shown.group(1)))
    return cases


def shown_outputs() -> list[tuple[str, str]]:
    """(command, output) of every ``text`` block that shows one checkable command in full, outside the
    broken examples (whose output belongs to the broken file)."""
    found = []
    for doc in (DOMAINS_DOC, TREES_DOC):
        text = doc.read_text(encoding="utf-8")
        after_broken = {TEXT_BLOCK.search(text, m.end()).start() for m in MARKED.finditer(text)
                        if m.group(1) == "broken"}
        for m in TEXT_BLOCK.finditer(text):
            lines = m.group(1).splitlines()
            commands = [line for line in lines if line.startswith("$ ")]
            if (m.start() in after_broken or len(commands) != 1 or lines[0] != commands[0]
                    or any(line.strip() == "..." for line in lines)):
                continue
            argv = shlex.split(commands[0][2:])
            if argv[0] == "bt-action" and argv[1] in CHECKED_COMMANDS:
                found.append((commands[0][2:], "\n".join(lines[1:]) + "\n"))
    return found


def apply_diff(text: str, diff: str) -> str:
    """``text`` with each hunk of ``diff`` (context ' ', removed '-', added '+' lines; '@@' separates
    hunks) applied once; the old lines of a hunk must occur exactly once."""
    hunks, current = [], []
    for line in diff.splitlines():
        if line.startswith("@@"):
            hunks.append(current)
            current = []
        else:
            current.append(line)
    hunks.append(current)
    for hunk in filter(None, hunks):
        old = "".join(line[1:] + "\n" for line in hunk if line[0] in " -")
        new = "".join(line[1:] + "\n" for line in hunk if line[0] in " +")
        assert text.count(old) == 1, f"the diff's lines must occur once in the file:\n{old}"
        text = text.replace(old, new)
    return text


@pytest.fixture
def workspace(tmp_path: Path) -> Path:
    """The tutorials' files where the tutorials put them, with the shipped prompts next to the trees."""
    for name, body in files().items():
        path = tmp_path / PLACES[name]
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(body, encoding="utf-8")
    (tmp_path / "trees" / "prompts").symlink_to(ROOT / "trees" / "prompts")
    (tmp_path / "schemas").symlink_to(ROOT / "schemas")
    return tmp_path


def test_every_tutorial_file_is_marked_once():
    names = [name for name, *_ in marked("file")]
    assert sorted(names) == sorted(PLACES)
    assert {name for name, *_ in marked("broken")} <= set(PLACES)
    assert broken_cases() and shown_outputs()


def test_domain_cases_and_calibration_load_together(workspace: Path):
    domain = load_domain(workspace / "my_domains" / "library")
    assert domain.name == "library"
    assert (len(domain.actions), len(domain.items), len(domain.tasks)) == (5, 8, 3)
    assert domain.plan_end and domain.plan_use_up
    assert all(p.min is not None and p.max is not None for a in domain.actions.values() for p in a.params
               if p.type == "number")
    assert all(a.consumes or a.produces for a in domain.actions.values() if a.name not in domain.plan_end)

    cases = load_cases(domain)  # checked against the domain: tasks, names, example plans
    categories = {t.expect.category for c in cases for t in c.turns}
    assert {"clear", "ambiguous", "modification", "infeasible", "fallback"} <= categories
    assert any(len(c.turns) > 1 for c in cases)
    modifications = [t for c in cases for t in c.turns if t.expect.category == "modification" and t.expect.plan]
    assert modifications and all(t.expect.task and t.expect.plan.get("example") for t in modifications)

    examples, _ = load_examples(domain)
    assert {"clear", "ambiguous", "modification", "infeasible", "fallback"} <= {e.category for e in examples}
    assert {e.labels["user_agrees"] for e in examples if "user_agrees" in e.labels} == {True, False}


def test_the_trees_load_and_name_no_word_of_the_domain(workspace: Path):
    data = (workspace / PLACES["domain.yaml"]).read_text(encoding="utf-8")
    domain = load_domain(workspace / "my_domains" / "library")
    generic = {"in", "to", "check", "return"}  # ordinary words in node names ("check plan")
    words = {part for names in (domain.items, domain.actions, domain.tasks) for name in names
             for part in name.split("_")} - generic
    assert "shelve" in words and "novels" in words and "novels" in data
    for name in ("catalogue_only.yaml", "first_checks.yaml", "compact.yaml"):
        path = workspace / PLACES[name]
        assert [str(e) for e in load_tree(path).warnings if e.severity == "error"] == []
        used = set(re.findall(r"[a-z]+", path.read_text(encoding="utf-8").lower())) & words
        assert not used, f"{name} names words of the library domain: {sorted(used)}"


def test_the_oracle_passes_every_case_on_the_tutorial_tree_and_the_shipped_trees(workspace: Path, capsys):
    out = workspace / "report"
    code = main(["eval", "--tree", str(workspace / PLACES["compact.yaml"]), "--tree", "bt_action",
                 "--tree", "bt_action_plus", "--domain", str(workspace / "my_domains" / "library"),
                 "--model", "oracle", "-o", str(out)])
    printed = capsys.readouterr().out
    assert code == 0
    assert "oracle miss" not in printed and "has no label" not in printed, printed
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    summaries = {tree["summary"]["tree"]: tree["summary"] for tree in report["trees"]}
    assert set(summaries) == {"compact", "bt_action", "bt_action_plus"}
    for name, summary in summaries.items():
        assert summary["cases"] == 10 and summary["accuracy"] == 1.0, (name, summary)
    assert summaries["compact"]["llm_calls_per_turn"] < summaries["bt_action"]["llm_calls_per_turn"]


@pytest.mark.parametrize("name, diff, shown", broken_cases(),
                         ids=[f"{name}-{i}" for i, (name, _, _) in enumerate(broken_cases())])
def test_the_errors_shown_for_a_broken_file_are_the_real_ones(name, diff, shown, workspace, monkeypatch, capsys):
    path = workspace / PLACES[name]
    path.write_text(apply_diff(path.read_text(encoding="utf-8"), diff), encoding="utf-8")
    command, *expected = shown.splitlines()
    monkeypatch.chdir(workspace)
    assert main(shlex.split(command.removeprefix("$ "))[1:]) == 1
    captured = capsys.readouterr()
    assert (captured.out + captured.err).splitlines() == expected


@pytest.mark.parametrize("command, expected", shown_outputs(), ids=[c for c, _ in shown_outputs()])
def test_the_output_shown_is_what_the_command_prints(command, expected, workspace, monkeypatch, capsys):
    monkeypatch.chdir(workspace)
    main(shlex.split(command)[1:])
    captured = capsys.readouterr()
    assert captured.out + captured.err == expected


def test_the_tutorial_domain_is_read_as_its_author_would_expect(workspace: Path):
    """Generic grounding and planning on a domain the engine was not written for: a number before the name
    of the task's own books counts the books; a dropped step keeps what the task is for; "X instead" puts
    the shelf said in the place of the task's own; a plan of closing steps alone does nothing."""
    from engine.domain.compose import compose
    from engine.domain.plan import Plan, check_plan
    from engine.grounding import decide, ground

    library = load_domain(workspace / "my_domains" / "library")
    five = decide(ground("Shelve five novels.", library), library, lenient=True)
    assert five.edit.set == {"novels": 5} and not five.edit.scale
    base = [(s.action, tuple(s.args)) for s in library.tasks["shelve_novels"].steps]
    unsorted = compose([], library, base, drop=["sort_books"]).steps
    assert unsorted == ["check_in(novels, 4)", "shelve(carried_novels, fiction_shelves, 4)", "return_to_desk()"]
    moved = decide(ground("Shelve the novels on the reference shelves instead.", library), library, lenient=True)
    assert moved.edit.swap == (("fiction_shelves", "reference_shelves"),)
    idle = check_plan(Plan(["return_to_desk()", "return_to_desk()"]), library)
    assert not idle.valid and "does nothing but end" in " ".join(idle.messages())
