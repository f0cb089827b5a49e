"""The oracle: a perfect model built from a case's labels, to measure a tree's logic apart from any model.

Every yes/no check is answered from the turn's labels or from the expected category through the node's
``yes_means``/``no_means``; KNOWNO and choices pick the expected task (or spread over the offered ones);
text nodes say what a good robot would (offering the expected tasks, naming the reason); plans are the
expected edit applied by the planner. With ``noise`` p, each yes/no answer is flipped and each letter
replaced by a wrong one with probability p (seeded), to ask how accurate a model's nodes must be.

An evaluation test double in the sense that it needs the labels, which a conversation does not have:
use it with ``bt-action eval --model oracle``, never in a conversation.
"""

from __future__ import annotations

import json
import math
import random
import re
from typing import Any

from ..config.build import build
from ..domain import parse_call
from ..domain.edit import Edit
from ..domain.plan import Plan, check_plan
from ..domain.planner import PlanError, apply_edit
from ..llm.base import Backend, Raw
from ..nodes.llm import expected_answer
from ..registry import NodeRegistry, default_registry

_OPTION = re.compile(r"^\s*([A-Z])\) (.+?)\s*$", re.MULTILINE)
NONE_TITLE = "none of these"


class OracleLLM(Backend):
    """Answers from the current case turn (set by ``begin_turn``); ``unlabelled`` lists nodes it had to guess."""

    has_logprobs = False
    scorers = "llm"  # the oracle measures the tree's logic: it answers every node itself

    def __init__(self, tree, domain, *, noise: float = 0.0, seed: int = 0, registry: NodeRegistry | None = None):
        self.model = "oracle" if not noise else f"oracle+noise{noise:g}"
        self.domain, self.noise = domain, noise
        self.rng = random.Random(seed)
        self.registry = registry or default_registry()  # the node types, whose manifests say what each asks
        built = build(tree, self.registry)
        # the nodes that carry their spec (and, the leaves, their params)
        self.nodes: dict[str, Any] = {path: b for path, b in built.behaviours.items() if hasattr(b, "spec")}
        self.case: Any = None  # the case and turn being played: begin_turn sets them before any answer
        self.turn: Any = None
        self.unlabelled: list[tuple[str, str, str]] = []  # (case, node, user text)

    def begin_turn(self, case, turn) -> None:
        """Answer from ``turn`` of ``case`` from now on."""
        self.case, self.turn = case, turn

    # -- answers -----------------------------------------------------------------------------------

    def raw(self, node, messages, *, max_tokens, logprobs=False, schema=None) -> Raw:
        """The answer the labels give for ``node`` (yes/no, a letter, JSON or text, by its type)."""
        behaviour: Any = self.nodes.get(node)
        node_type = behaviour.spec.type if behaviour else ""
        manifest = self.registry.get(node_type)
        answers = manifest.answers if manifest else None
        if answers == "yes_no":
            return Raw(self._yes_no(node, behaviour.params))
        if answers in ("options", "letter"):
            return self._letter(messages[-1]["content"])
        if schema is not None:
            return Raw(json.dumps(self._json(schema)))
        return Raw(self._text(node_type, messages[-1]["content"]))

    def _yes_no(self, node: str, params: dict) -> str:
        expect = self.turn.expect
        # a turn that must ask about a task's parameter is a clear request of that task: the asking is the tree's
        answer = expected_answer(params, "clear" if getattr(expect, "asks", None) else expect.category, self.turn.labels)
        if answer is None:
            self.unlabelled.append((self.case.id, node, self.turn.user))
            answer = False
        if self.noise and self.rng.random() < self.noise:
            answer = not answer
        reason = f" I can't do that because of: {', '.join(expect.reason_mentions)}." if expect.reason_mentions else ""
        return ("yes." if answer else "no.") + reason

    def _expected_titles(self, prompt: str = "") -> list[str]:
        e = self.turn.expect
        ids = [e.executes or e.task] if (e.executes or e.task) else list(e.offers or []) or self._asked_about()
        titles = [self.domain.tasks[i].title for i in ids if i in self.domain.tasks]
        if not titles and e.category == "clear":  # "option 2": the n-th task the robot just offered
            offered = self._offered(prompt)
            n = _ordinal(self.turn.user)
            if n is not None and 0 < n <= len(offered):
                titles = [offered[n - 1]]
        return titles

    def _asked_about(self) -> list[str]:
        """The task whose parameter an ``asks`` turn must ask about: the one task with a parameter of that name,
        or the one of several that the message names."""
        asks = getattr(self.turn.expect, "asks", None)
        having = [t.id for t in self.domain.tasks.values() if asks and t.param(asks)]
        if len(having) > 1:  # several tasks have it: the one the message names
            from ..grounding import ground

            named = {m.task for m in ground(self.turn.user, self.domain).tasks}
            having = [t for t in having if t in named]
        return having if len(having) == 1 else []

    def _offered(self, prompt: str) -> list[str]:
        """Task titles in the robot's last message of the conversation shown in the prompt, in order."""
        robot = [line for line in prompt.splitlines() if line.startswith("Robot:")]
        last = robot[-1].lower() if robot else ""
        found = [(last.find(t.title.lower()), t.title) for t in self.domain.tasks.values() if t.title.lower() in last]
        return [title for _, title in sorted(found)]

    def _letter(self, prompt: str) -> Raw:
        options = {title: letter for letter, title in _OPTION.findall(prompt)}
        wanted = [options[t] for t in self._expected_titles(prompt) if t in options] or \
            [options.get(NONE_TITLE, next(iter(options.values()), "A"))]
        if self.noise and self.rng.random() < self.noise:
            wrong = [letter for letter in options.values() if letter not in wanted]
            wanted = [self.rng.choice(wrong)] if wrong else wanted
        share = 1.0 / len(wanted)
        return Raw(wanted[0], [{letter: math.log(share) for letter in wanted}])

    def _text(self, node_type: str, prompt: str) -> str:
        e = self.turn.expect
        titles = self._expected_titles(prompt)
        if node_type == "single_prompt":
            return self._baseline(prompt)
        if e.category == "ambiguous":
            return self._offer(titles)
        if e.reason_mentions:
            return "Sorry, I can't do that because of: " + ", ".join(e.reason_mentions) + "."
        return "Here is what I will do. Does that sound good?"

    def _offer(self, titles: list[str]) -> str:
        """A follow-up offering the expected tasks, else the first three known ones."""
        titles = titles or [t.title for t in list(self.domain.tasks.values())[:3]]
        return "Would you like " + " or ".join(titles) + "?"

    def _baseline(self, prompt: str) -> str:
        e = self.turn.expect
        titles = self._expected_titles(prompt)
        if e.category == "clear" and titles:
            return f"I will start the task for: {titles[0]}"
        if e.category == "modification" and e.plan is not None:
            return "Here is the new sequence: " + json.dumps(self._plan())
        if e.category == "ambiguous":
            return self._offer(titles)
        return "Sorry, I can't do that" + (f" because of: {', '.join(e.reason_mentions)}" if e.reason_mentions
                                           else "") + "."

    def _edit(self) -> Edit | None:
        e = self.turn.expect
        base = e.task or e.executes
        if base not in self.domain.tasks:
            return None
        plan = e.plan or {}
        in_base = {a for s in self.domain.tasks[base].steps for a in s.args if isinstance(a, str)}
        omits = [n for n in plan.get("omits", []) if n in self.domain.items]
        for name in plan.get("omits", []):  # an action to leave out: leave out what it makes
            action = self.domain.actions.get(name)
            omits += [k for k in action.produces if k in self.domain.items] if action else []
        remove = tuple(dict.fromkeys(n for n in omits if n in in_base))
        base_actions = {s.action for s in self.domain.tasks[base].steps}
        wanted = [n for n in plan.get("contains", []) if n in self.domain.items]
        for name in plan.get("contains", []):  # an action the base lacks: add what it makes
            action = self.domain.actions.get(name)
            if action and name not in base_actions:
                wanted += [k for k in action.produces if k in self.domain.items][:1]
        add = tuple(dict.fromkeys(n for n in wanted if n not in in_base))
        kind = {n: self.domain.items[n].kind for n in (*remove, *add)}
        swap: list[tuple[str, str]] = []  # an item left out and one of the same kind added: one swapped for the other
        for old in remove:
            new = next((n for n in add if kind[n] == kind[old] and n not in {b for _, b in swap}), None)
            if new:
                swap.append((old, new))
        swapped = {x for pair in swap for x in pair}
        return Edit(base, remove=tuple(n for n in remove if n not in swapped),
                    add=tuple(n for n in add if n not in swapped), swap=tuple(swap))

    def _plan(self) -> dict[str, Any]:
        example = (self.turn.expect.plan or {}).get("example")
        if example:
            return Plan(list(example)).as_json()
        edit = self._edit()
        if edit is None:
            return {"sequence": []}
        try:
            plan = apply_edit(edit, self.domain)
        except PlanError:  # the planner refused the expected edit: the base task's steps
            plan = Plan([s.text for s in self.domain.tasks[edit.base_task].steps])
        omitted = set((self.turn.expect.plan or {}).get("omits", [])) & set(self.domain.actions)
        trimmed = Plan([s for s in plan.steps if parse_call(s)[0] not in omitted])
        if omitted and check_plan(trimmed, self.domain).valid:  # "just do X": leave out whole actions
            plan = trimmed
        return {**plan.as_json(), **({"title": plan.title[:80]} if plan.title else {})}

    def _json(self, schema: dict[str, Any]) -> dict[str, Any]:
        if "base_task" in schema.get("properties", {}):
            edit = self._edit()
            return edit.as_dict() if edit else {"base_task": next(iter(self.domain.tasks))}
        return self._plan()


_ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "one": 1, "two": 2, "three": 3,
             "four": 4, "five": 5}


def _ordinal(text: str) -> int | None:
    """Which offered option a reply picks: "option 2", "the second one", "number 3", "the first 1"."""
    words = re.findall(r"[a-z]+|\d+", text.lower())
    letter = re.search(r"\boption ([a-e])\b", text.lower())
    if letter:
        return ord(letter.group(1)) - ord("a") + 1
    for word in words:
        if word.isdigit():
            return int(word)
        if word in ("first", "second", "third", "fourth", "fifth"):
            return _ORDINALS[word]
    if "last" in words:
        return -1
    return next((_ORDINALS[w] for w in words if w in _ORDINALS), None)
