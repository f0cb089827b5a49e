"""Every YAML example in docs/ and the README is a valid bt-action file (with the built-in node types; a tree
that needs a plugin's starts ``# plugin tree: FILE`` and is checked with the plugin by test_writing_nodes)."""

import re
from pathlib import Path

import pytest

from engine.config.load import check_file

DOCS = [Path("README.md"), *sorted(Path("docs").glob("*.md"))]
BLOCKS = [(doc, i, block) for doc in DOCS for i, block in
          enumerate(re.findall(r"```yaml\n(.*?)```", doc.read_text(encoding="utf-8"), re.DOTALL))
          if not block.startswith("# plugin tree: ")]


@pytest.mark.parametrize("doc, index, block", BLOCKS, ids=[f"{d.name}-{i}" for d, i, _ in BLOCKS])
def test_yaml_example_is_valid(doc, index, block, tmp_path):
    (tmp_path / "prompts").symlink_to(Path("trees/prompts").resolve())  # examples may use the shipped prompts
    path = tmp_path / "example.yaml"
    path.write_text(block, encoding="utf-8")
    errors = check_file(path)
    unused = [e for e in errors if "unused prompt" in e.message]  # README shows only part of the tree
    assert [str(e) for e in errors if e not in unused] == []
