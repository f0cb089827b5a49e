"""The call grammar: one step of a task or a plan, such as ``put_on(cup_of_x, 1)``, parsed into its name and
arguments, and what is wrong with one call."""

from __future__ import annotations

import re
from functools import lru_cache
from typing import NamedTuple

NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_INT = re.compile(r"[+-]?\d+")
_DECIMAL = re.compile(r"[+-]?(\d+\.\d*|\.\d+)")
_CALL = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*\((.*)\)\s*", re.DOTALL)
PLACEHOLDER = re.compile(r"\$\{([a-z][a-z0-9_]*)\}")  # `${param}` in an item name such as `${drink}_cup`

Arg = int | float | str


def parse_call(text: str) -> tuple[str, list[Arg]]:
    """Parse one call such as ``put_on(cup_of_x, 1)`` into ``(name, args)`` (see :func:`_parse`; a domain's
    steps are parsed by several checks, so parses are cached, and each caller gets its own list)."""
    if not isinstance(text, str):
        raise ValueError(f"expected a call written as text, got {text!r}")
    name, args = _parsed(text)
    return name, list(args)


@lru_cache(maxsize=65536)
def _parsed(text: str) -> tuple[str, tuple[Arg, ...]]:
    name, args = _parse(text)
    return name, tuple(args)


def _parse(text: str) -> tuple[str, list[Arg]]:
    """Parse one call such as ``put_on(cup_of_x, 1)`` into ``(name, args)``.

    Arguments are whole numbers (-> ``int``), decimal numbers (-> ``float``, so that a checker can say
    "must be a whole number") or names (``[A-Za-z_][A-Za-z0-9_]*`` -> ``str``). Anything else -- a missing
    parenthesis, text after the call, an empty argument, quotes, spaces inside a name -- raises
    ``ValueError`` saying what is wrong.
    """
    if not isinstance(text, str):
        raise ValueError(f"expected a call written as text, got {text!r}")
    match = _CALL.fullmatch(text)
    if match is None:
        raise ValueError(_why_not_a_call(text))
    name, inner = match.groups()
    first = min((inner.find(c) for c in "()" if c in inner), default=-1)
    if first >= 0:
        if inner[first] == "(":
            raise ValueError("unexpected '(' inside the arguments")
        rest = text[text.index(")") + 1:].strip()
        raise ValueError(f"unexpected text after ')': {rest!r}")
    if not inner.strip():
        return name, []
    args: list[Arg] = []
    for index, piece in enumerate(inner.split(","), 1):
        piece = piece.strip()
        if not piece:
            raise ValueError(f"argument {index} is empty")
        if _INT.fullmatch(piece):
            args.append(int(piece))
        elif _DECIMAL.fullmatch(piece):
            args.append(float(piece))
        elif NAME.fullmatch(piece):
            args.append(piece)
        else:
            raise ValueError(f"argument {index} {piece!r} is not a number or a name")
    return name, args


def _why_not_a_call(text: str) -> str:
    stripped = text.strip()
    if not stripped:
        return "the step is empty"
    head = stripped.split("(", 1)[0].strip()
    if not NAME.fullmatch(head):
        return f"{head!r} is not an action name"
    if "(" not in stripped:
        return f"missing '(' after {head!r}"
    if ")" not in stripped:
        return "missing ')'"
    return f"unexpected text after ')': {stripped[stripped.rindex(')') + 1:].strip()!r}"


class CallProblem(NamedTuple):
    """One thing wrong with a call: the message and a hint (possibly empty)."""

    message: str
    hint: str = ""


