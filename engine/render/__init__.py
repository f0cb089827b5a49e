"""Diagrams of a checked tree: Graphviz DOT (and SVG/PNG through ``dot``) and a terminal view.

``view`` walks the tree (subtree uses expanded or collapsed) and labels its nodes, ``dot`` and ``ascii``
draw it, this module writes the files. Everything here works from the ``TreeSpec`` alone, so drawing a tree
needs no LLM, no prompts and no py_trees objects. ``to_dot`` and ``to_ascii`` are pure: the same tree gives
byte-identical text.

Visual vocabulary (py_trees' own, ``py_trees.display``, plus marks for what this engine adds):

==================  ===============================================================================
selector            octagon, cyan; ``(memory)`` under the name when ``memory: true``
sequence            box, orange; ``(memory)`` likewise
parallel            parallelogram, gold; its policy under the name
decorator           ellipse, ghostwhite; its type (and parameters) under the name
condition           ellipse, gray
action              rounded box, gray; ``say`` nodes show a short excerpt of their text in quotes
LLM node            lightskyblue fill (same shape as its kind: ellipse condition, rounded-box action)
                    with ``[type: prompt]`` under the name
subtree use         expanded (default): a dashed cluster ``subtree: NAME`` around a fresh copy of the
                    subtree; collapsed: one ``component`` node, wheat
status (optional)   border colour: SUCCESS green, FAILURE red, RUNNING blue, INVALID grey
==================  ===============================================================================

Siblings are drawn left to right in YAML order (their priority); where a subtree cluster lies below,
invisible clusters keep Graphviz from reordering them.

Node ids are the node paths (the ones errors and traces use). A subtree's nodes get the path of the
subtree node as prefix, exactly as ``engine.config.build`` names their behaviours, so two uses of one subtree
have distinct ids and a trace's ``{path: status}`` colours the right copy.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

from ..config.spec import TreeSpec
from ..errors import EngineError
from ..registry import NodeRegistry
from .ascii import to_ascii
from .dot import STATUS_COLOURS, quote, to_dot
from .view import STATUSES

__all__ = ["FORMATS", "STATUSES", "STATUS_COLOURS", "SUFFIXES", "quote", "render", "to_ascii", "to_dot"]

FORMATS = ("dot", "svg", "png", "ascii")
SUFFIXES = {".dot": "dot", ".gv": "dot", ".svg": "svg", ".png": "png", ".txt": "ascii"}


# --------------------------------------------------------------------------------------------------
# Files

_INSTALL = ("install Graphviz (Debian/Ubuntu: `apt-get install -y graphviz`, macOS: `brew install graphviz`, "
            "conda: `conda install graphviz`), or write a .dot file instead, which needs no Graphviz "
            "(render it later with `dot -Tsvg tree.dot -o tree.svg`)")


def _format(output: Path, fmt: str | None) -> str:
    if fmt is not None:
        name = fmt.lower().lstrip(".")
        name = {"gv": "dot", "txt": "ascii", "text": "ascii"}.get(name, name)
        if name not in FORMATS:
            raise EngineError(f"unknown diagram format '{fmt}'; supported: {', '.join(FORMATS)}")
        return name
    suffix = output.suffix.lower()
    if suffix not in SUFFIXES:
        raise EngineError(f"cannot tell the diagram format from '{output.name}'; use one of the suffixes "
                          f"{', '.join(SUFFIXES)} or pass a format ({', '.join(FORMATS)})")
    return SUFFIXES[suffix]


def render(tree: TreeSpec, registry: NodeRegistry, output: str | Path, fmt: str | None = None, **opts: Any) -> Path:
    """Write a diagram of ``tree`` to ``output`` and return its path.

    The format comes from the suffix (``.dot``/``.gv``, ``.svg``, ``.png``, ``.txt`` for the ASCII view)
    unless ``fmt`` is given. ``.dot`` and ``.txt`` need nothing else; SVG and PNG run Graphviz's ``dot``
    and raise ``EngineError`` (saying how to install it) where it is missing. ``opts`` go to
    ``to_dot`` (``collapse_subtrees``, ``status``, ``legend``) or ``to_ascii``.
    """
    output = Path(output)
    name = _format(output, fmt)
    if name == "ascii":
        opts.pop("legend", None)
        text = to_ascii(tree, registry, **opts)
        output.parent.mkdir(parents=True, exist_ok=True)
        output.write_text(text, encoding="utf-8")
        return output
    source = to_dot(tree, registry, **opts)
    if name == "dot":
        output.parent.mkdir(parents=True, exist_ok=True)
        output.write_text(source, encoding="utf-8")
        return output
    if shutil.which("dot") is None:
        raise EngineError(f"writing {name.upper()} needs Graphviz's `dot` program, which is not on PATH; {_INSTALL}")
    import graphviz

    try:
        data = graphviz.Source(source).pipe(format=name, encoding=None)
    except graphviz.ExecutableNotFound as exc:
        raise EngineError(f"writing {name.upper()} needs Graphviz's `dot` program, which could not be run "
                          f"({exc}); {_INSTALL}") from exc
    except graphviz.CalledProcessError as exc:
        stderr = exc.stderr.decode("utf-8", "replace") if isinstance(exc.stderr, bytes) else str(exc.stderr)
        raise EngineError(f"Graphviz's `dot` failed on tree '{tree.name}': {stderr.strip()}") from exc
    output.parent.mkdir(parents=True, exist_ok=True)
    output.write_bytes(data)
    return output
