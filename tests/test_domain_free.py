"""The engine, the trees and their prompts know no domain: no kitchen word appears in them.

The words are every part of the kitchen domain's item, action and task names (``fried_egg`` -> fried,
egg), their plurals, and a few hand-picked ones, minus the generic English words such names also
contain. A domain-free engine runs the barista or the household robot as well as the kitchen.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from engine.config.source import read

ROOT = Path(__file__).resolve().parent.parent
KITCHEN = ROOT / "domains" / "kitchen" / "domain.yaml"
SCANNED = ("engine", "trees")  # trees/ holds the prompts too (trees/prompts/)
TEXT_SUFFIXES = {".py", ".yaml", ".yml", ".json", ".j2", ".jinja", ".md", ".txt"}

HAND_PICKED = {"kitchen", "gregory", "meal", "recipe", "ingredient", "pantry", "cooking", "frying",
               "berry", "jam"}

# Parts of the kitchen's names that any engine, tree or prompt may use in their ordinary sense.
GENERIC = {
    # joining words of task names ("avocado toast with sausage on the side")
    "and", "on", "the", "with", "side", "full", "living", "room", "english",
    # what every robot does, or what code and prompts say about themselves: "return" a value, "report" an
    # evaluation, "place" a node, "serve" a request, "prepare" a prompt, "inspect" a trace, "combine" tasks,
    # "initiate", "retrieve", "supplies", "completion" (an LLM completion)
    "return", "report", "place", "serve", "prepare", "prepared", "inspect", "combine", "initiate",
    "retrieve", "supplies", "completion",
    # ordinary words in code: "clean" data, "heat" of a sampler, "spread" over options, math.floor
    "clean", "cleaning", "cleanliness", "heat", "heated", "spread", "floor",
}


def kitchen_words() -> set[str]:
    data = read(KITCHEN).data
    parts = {part for section in ("items", "actions", "tasks") for name in data[section]
             for part in name.split("_")}
    words = (parts - GENERIC) | HAND_PICKED
    return words | {w + "s" for w in words} | {w + "es" for w in words}


def scanned_files() -> list[Path]:
    return sorted(path for top in SCANNED for path in (ROOT / top).rglob("*")
                  if path.suffix in TEXT_SUFFIXES and path.is_file() and "_data" not in path.parts)


def hits() -> list[str]:
    """``file:line: words: text`` for every line that uses a kitchen word (identifiers split at '_')."""
    words = kitchen_words()
    found = []
    for path in scanned_files():
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if line.startswith("DEFAULT_DOMAIN = ") and path.name == "resources.py":
                continue  # the one place the engine names a domain: the shipped default for `--domain`
            used = sorted({t.lower() for t in re.findall(r"[A-Za-z]+", line)} & words)
            if used:
                found.append(f"{path.relative_to(ROOT)}:{number}: {', '.join(used)}: {line.strip()}")
    return found


def test_the_word_list_is_built_from_the_kitchen():
    words = kitchen_words()
    assert {"bacon", "egg", "eggs", "toast", "sandwich", "pancake", "avocado", "sausage", "bread",
            "plate", "fry", "kitchen", "gregory"} <= words
    assert not words & {"and", "the", "return", "report", "floor"}
    assert any(p.parts[-2:] == ("prompts", "bt_action.yaml") for p in scanned_files())


def test_engine_trees_and_prompts_name_no_kitchen_word():
    found = hits()
    assert not found, "kitchen words in the engine, trees or prompts:\n" + "\n".join(found)
