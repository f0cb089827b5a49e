"""Prompt sets: Jinja2 templates (StrictUndefined) with a shared static system prefix.

Every prompt is rendered as ``[system, (example user, example answer)..., user]``; the system part is
the same for every prompt of a set, so providers and llama.cpp reuse the cached prefix across the
several checks of one turn.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache, lru_cache
from typing import Any

import jinja2
from jinja2 import meta, nodes
from jinja2.exceptions import SecurityError
from jinja2.sandbox import ImmutableSandboxedEnvironment

from ..errors import ConfigError, EngineError, brief, shorten
from .source import Document, pointer_join

ANSWERS = ("yes_no", "letter", "text", "json")


MAX_REPEAT = 100_000  # the longest text or list a template's `*` may make
MAX_POWER = 1_000     # the largest exponent a template's `**` may use


class TemplateRefused(EngineError):
    """A template tried something the sandbox forbids (Python internals, a huge repetition); nothing ran."""


class UnsafeTemplate(jinja2.TemplateSyntaxError):
    """A template names a Python internal (an attribute starting with '_'): refused when it is loaded."""


class _Sandbox(ImmutableSandboxedEnvironment):
    """Jinja's immutable sandbox (no attribute starting with '_', no method that mutates a value, ranges of
    at most 100,000), which also bounds `*` and `**`, so an authored template can neither run code nor
    allocate or compute without end."""

    intercepted_binops = frozenset({"*", "**"})

    def call_binop(self, context: Any, operator: str, left: Any, right: Any) -> Any:
        if operator == "**" and isinstance(right, (int, float)) and abs(right) > MAX_POWER:
            raise SecurityError(f"exponent {brief(right)} is over {MAX_POWER}")
        if operator == "*":
            for value, times in ((left, right), (right, left)):
                if isinstance(value, (str, list, tuple)) and isinstance(times, int) \
                        and len(value) * times > MAX_REPEAT:
                    raise SecurityError(f"repetition of {len(value) * times:,} items is over {MAX_REPEAT:,}")
        return super().call_binop(context, operator, left, right)


@cache
def environment() -> jinja2.Environment:
    """The one Jinja2 environment: sandboxed, strict about undefined variables, no HTML escaping."""
    return _Sandbox(undefined=jinja2.StrictUndefined, autoescape=False,
                    keep_trailing_newline=False, trim_blocks=True, lstrip_blocks=True)


def _internal_name(node: nodes.Node) -> str | None:
    """The '_' name an attribute access, a constant subscript or an ``attr`` filter reaches, if any."""
    if isinstance(node, nodes.Getattr):
        name = node.attr
    elif isinstance(node, nodes.Getitem) and isinstance(node.arg, nodes.Const):
        name = node.arg.value
    elif isinstance(node, nodes.Filter) and node.name == "attr" and node.args \
            and isinstance(node.args[0], nodes.Const):
        name = node.args[0].value
    else:
        return None
    return name if isinstance(name, str) and name.startswith("_") else None


@cache
def variables(source: str) -> frozenset[str]:
    """Top-level variables a template reads; raises ``jinja2.TemplateSyntaxError`` for a syntax error and
    ``UnsafeTemplate`` (a subclass) for a reach into Python internals."""
    tree = environment().parse(source)
    for node in tree.find_all((nodes.Getattr, nodes.Getitem, nodes.Filter)):
        name = _internal_name(node)
        if name:
            raise UnsafeTemplate(f"'{shorten(name)}' is not allowed: templates cannot reach Python internals "
                                 "(names starting with '_')", node.lineno)
    return frozenset(meta.find_undeclared_variables(tree))


@lru_cache(maxsize=1024)
def compiled(source: str) -> Any:
    """A template compiled once in the sandbox (a tree's templates render on every turn)."""
    return environment().from_string(source)


def render(source: str, context: dict[str, Any]) -> str:
    """Render a template in the sandbox; ``TemplateRefused`` when it reaches for what the sandbox forbids."""
    try:
        return compiled(source).render(**context).strip()
    except (SecurityError, OverflowError) as exc:  # OverflowError: a range over the sandbox's limit
        raise TemplateRefused(f"template refused by the sandbox: {exc}") from None


@dataclass
class Prompt:
    """One named prompt: the user template, the answer it expects, its examples, and where it was defined."""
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
        """The JSON Pointer of ``parts`` inside the prompt set's document."""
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
        """The Jinja2 syntax errors of the system prompt and every user template, located."""
        errors = []
        sources = [(self.pointer("system"), self.system)]
        sources += [(self.pointer("prompts", p.name, "user"), p.user) for p in self.prompts.values()]
        for pointer, source in sources:
            try:
                variables(source)
            except jinja2.TemplateSyntaxError as exc:
                errors.append(template_error(self.doc, pointer, exc))
        return errors


def template_error(doc: Document, pointer: str, exc: jinja2.TemplateSyntaxError) -> ConfigError:
    """The error for a template that does not parse, or reaches Python internals."""
    if isinstance(exc, UnsafeTemplate):
        return doc.error(pointer, f"template line {exc.lineno}: {exc.message}", "use only the documented variables")
    return doc.error(pointer, f"template syntax error on template line {exc.lineno}: {exc.message}",
                     "see jinja.palletsprojects.com")


def prompt_set(doc: Document, data: dict[str, Any], base: str = "") -> PromptSet:
    """Build a PromptSet from schema-valid data (``data`` may be a part of ``doc``)."""
    prompts = {}
    for name, body in (data.get("prompts") or {}).items():
        prompts[name] = Prompt(name, body["answer"], body["user"], body.get("description", ""),
                               list(body.get("examples") or []), pointer_join(pointer_join(base, "prompts"), name))
    return PromptSet(data.get("system", ""), prompts, doc, base)
