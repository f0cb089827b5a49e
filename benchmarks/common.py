"""What the benchmarks share: the repository root and one way to print a table of figures."""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from rich import box
from rich.console import Console
from rich.table import Table
from rich.text import Text

ROOT = Path(__file__).resolve().parents[1]
_NUMBER = re.compile(r"^\**[-+]?[\d,.]+(%| ms| s| MB)?\**$")


def table(rows: Iterable[Sequence[Any]], headers: Sequence[str], title: str | None = None,
          markdown: bool = False) -> None:
    """Print ``rows`` under ``headers`` with rich: numbers (and percentages) right-aligned, text left;
    ``markdown=True`` prints a Markdown table (for pasting into docs/results.md)."""
    rows = [[("-" if cell is None else str(cell)) for cell in row] for row in rows]
    grid = Table(box=box.MARKDOWN if markdown else box.SIMPLE_HEAD, show_edge=markdown, pad_edge=markdown)
    for index, header in enumerate(headers):
        numeric = bool(rows) and all(_NUMBER.match(row[index]) or row[index] == "-" for row in rows)
        grid.add_column(header, justify="right" if numeric else "left")
    for row in rows:
        grid.add_row(*(Text(cell) for cell in row))
    if title:
        print(title)
    Console(width=250, highlight=False).print(grid)
