"""Prompt sets: Jinja2 templates (StrictUndefined) with a shared static system prefix.

Every prompt is rendered as ``[system, (example user, example answer)..., user]``; the system part is
the same for every prompt of a set, so providers and llama.cpp reuse the cached prefix across the
several checks of one turn.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache
from typing import Any

import jinja2
from jinja2 import meta

from .errors import ConfigError
from .source import Document, pointer_join

ANSWERS = ("yes_no", "letter", "text", "json")


@cache
def environment() -> jinja2.Environment:
    """The one Jinja2 environment: strict about undefined variables, no HTML escaping."""
    return jinja2.Environment(undefined=jinja2.StrictUndefined, autoescape=False,
                              keep_trailing_newline=False, trim_blocks=True, lstrip_blocks=True)


@cache
def variables(source: str) -> frozenset[str]:
    """Top-level variables a template reads (raises ``jinja2.TemplateSyntaxError``)."""
    return frozenset(meta.find_undeclared_variables(environment().parse(source)))


def render(source: str, context: dict[str, Any]) -> str:
    return environment().from_string(source).render(**context).strip()


@dataclass
class Prompt:
    name: str
    answer: str
    user: str
    description: str = ""
    examples: list[dict[str, str]] = field(default_factory=list)
    pointer: str = ""


@dataclass
class PromptSet:
    """The prompts of one tree, with the document they came from (for error positions)."""

    system: str
    prompts: dict[str, Prompt]
    doc: Document
    base: str = ""  # pointer of the prompt set inside doc ("" for its own file, "/prompts" inline)

    def pointer(self, *parts: str | int) -> str:
        pointer = self.base
        for part in parts:
            pointer = pointer_join(pointer, part)
        return pointer

    def messages(self, name: str, context: dict[str, Any]) -> list[dict[str, str]]:
        """Render a prompt to chat messages; the system message is identical for every prompt."""
        prompt = self.prompts[name]
        out = [{"role": "system", "content": render(self.system, context)}]
        for example in prompt.examples:
            out.append({"role": "user", "content": example["user"]})
            out.append({"role": "assistant", "content": example["answer"]})
        out.append({"role": "user", "content": render(prompt.user, context)})
        return out

    def syntax_errors(self) -> list[ConfigError]:
        errors = []
        sources = [(self.pointer("system"), self.system)]
        sources += [(self.pointer("prompts", p.name, "user"), p.user) for p in self.prompts.values()]
        for pointer, source in sources:
            try:
                variables(source)
            except jinja2.TemplateSyntaxError as exc:
                errors.append(self.doc.error(pointer, f"template syntax error on template line {exc.lineno}: "
                                                      f"{exc.message}", "see jinja.palletsprojects.com"))
        return errors


def prompt_set(doc: Document, data: dict[str, Any], base: str = "") -> PromptSet:
    """Build a PromptSet from schema-valid data (``data`` may be a part of ``doc``)."""
    prompts = {}
    for name, body in (data.get("prompts") or {}).items():
        prompts[name] = Prompt(name, body["answer"], body["user"], body.get("description", ""),
                               list(body.get("examples") or []), pointer_join(pointer_join(base, "prompts"), name))
    return PromptSet(data.get("system", ""), prompts, doc, base)
