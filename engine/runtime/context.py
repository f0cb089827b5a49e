"""What a node sees while it ticks: the session's LLM gateway, domain, prompts, history and the turn."""

from __future__ import annotations

import logging
import re
import sys
from dataclasses import dataclass, field
from typing import Any, Protocol

from ..config.prompts import PromptSet, render
from ..config.spec import TreeSpec
from ..domain import Domain, Task
from ..domain.catalogue import template_view
from ..domain.plan import Plan, check_plan
from ..llm.base import Gateway
from .calibration_data import Attached
from .retrieval import CLOSEST, LISTED, Retrieved, retrieve
from .scoring import Scorers

log = logging.getLogger("bt_action")


@dataclass
class Message:
    """One message of the conversation: who said it, what, and when."""
    role: str  # "robot" or "user"
    content: str
    time: float


@dataclass(frozen=True)
class Conversation:
    """What a node may know of the conversation."""

    history: tuple[Message, ...]
    user_input: str
    previous_robot: str | None  # the robot's message just before the user's latest one


@dataclass
class Turn:
    """What happened during one user turn; becomes the ``Reply``."""

    said: list[str] = field(default_factory=list)
    category: str | None = None
    plan: Plan | None = None
    task: Task | None = None
    params: dict[str, Any] | None = None  # the executed task's parameter values (a task with parameters)
    proposal: Plan | None = None  # the last plan checked this turn (proposed, or refused by the checker)
    proposal_problems: list[str] = field(default_factory=list)
    proposal_said_from: int = 0  # how many messages were said before the proposal was checked
    done: bool = False
    waiting: bool = False
    notes: list[dict[str, Any]] = field(default_factory=list)


class Executor(Protocol):
    """Runs what the tree decided: a known task or a validated plan (the robot program's side)."""

    def execute(self, plan: Plan, task: Task | None, domain: Domain) -> None:
        """Run the plan, which checks against the domain (the known task's steps when ``task`` is given)."""
        ...


class LogExecutor:
    """The default executor: prints the steps (to stderr) and logs them; a real robot plugs in its own."""

    def __init__(self, stream=None):
        self.stream = stream

    def execute(self, plan: Plan, task: Task | None, domain: Domain) -> None:
        """Log the steps and print them to the stream."""
        title = task.title if task else (plan.title or "new plan")
        log.info("executing %s: %s", title, "; ".join(plan.steps))
        stream = self.stream or sys.stderr
        print(f"[executor] {title}: " + " -> ".join(plan.steps), file=stream, flush=True)


_ROLE_PREFIX = re.compile(r"\b(robot|user|assistant|system|human)\s*:", re.IGNORECASE)


def history_text(history: list[Message]) -> str:
    """The conversation as prompt text, one line per message labelled by its real role: line breaks inside
    a message become spaces and a role label in it loses its colon, so no message reads as another line."""
    label = {"robot": "Robot", "user": "User"}
    return "\n".join(f"{label.get(m.role, m.role)}: {_one_line(m.content)}" for m in history)


def _one_line(text: str) -> str:
    return _ROLE_PREFIX.sub(lambda m: f"{m.group(1)} -", " ".join(str(text).split()))


class Owner(Protocol):
    """What a ``Runtime`` needs of the session that owns it. Nodes never see the owner: they read the
    conversation, the calibration and the services through the ``Runtime``'s own members."""

    domain: Domain
    domain_context: Any
    tree_spec: TreeSpec
    gateway: Gateway
    executor: Any
    scorers: Scorers
    history: list[Message]

    @property
    def last_user_input(self) -> str:
        """The user's latest message ("" before the first)."""
        ...

    def blackboard_values(self) -> dict[str, Any]:
        """Every blackboard key the tree knows, with its value (None when unset)."""
        ...

    def add_message(self, role: str, content: str) -> None:
        """Append a message to the conversation (and its transcript)."""
        ...


class Runtime:
    """The services one session gives its nodes (``setup(runtime=...)``): the domain, prompts, LLM gateway,
    executor, the conversation (``conversation()``) and the calibration (``calibration``, ``scorers``).
    The session itself stays private to it."""

    def __init__(self, owner: Owner):
        self._owner = owner
        self.domain: Domain = owner.domain
        self.prompts: PromptSet | None = owner.tree_spec.prompts
        self.llm: Gateway = owner.gateway
        self.executor: Executor = owner.executor
        self.turn = Turn()
        self.shown: list[str] | None = None  # the steps of the plan the user was shown and may now accept
        self._retrieved: tuple[tuple, Retrieved] | None = None  # (message, robot's message before) -> shortlist
        self._view: dict[str, Any] | None = None

    def variables(self, node: Any, extra: dict[str, Any] | None = None) -> dict[str, Any]:
        """Template variables: history, user_input, previous_robot, domain, every blackboard key, and the node's
        extras."""
        owner = self._owner
        values = {"history": history_text(owner.history), "user_input": owner.last_user_input,
                  "previous_robot": self.conversation().previous_robot or "",
                  "domain": self.domain_view(), **owner.blackboard_values()}
        values.update({name: None for name in node.manifest.template_vars})
        values.update(extra or {})
        return values

    def retrieved(self) -> Retrieved:
        """The shortlist of the user's latest message: the tasks prompts, KNOWNO and offers work on (once per
        message)."""
        conversation = self.conversation()
        key = (conversation.user_input, conversation.previous_robot)
        if self._retrieved is None or self._retrieved[0] != key:
            heads = self.scorers.heads
            k = heads.shortlist.get("k") if heads is not None and heads.shortlist and not heads.is_prior else None
            self._retrieved = (key, retrieve(self.domain, conversation.user_input, conversation.previous_robot, k))
            self._view = None
        return self._retrieved[1]

    def domain_view(self) -> dict[str, Any]:
        """``domain`` as templates see it for this message: the catalogue cut to its shortlist (see
        :func:`engine.domain.catalogue.template_view`)."""
        retrieved = self.retrieved()
        if self._view is None:
            self._view = template_view(self.domain, self._owner.domain_context, retrieved.tasks, listed=LISTED,
                                       closest=CLOSEST)
        return self._view

    def messages(self, node: Any, prompt: str, extra: dict[str, Any] | None = None) -> list[dict[str, str]]:
        """The chat messages of ``prompt``, rendered with the node's variables."""
        assert self.prompts is not None, "the tree has no prompt set"  # the checks require one for prompt nodes
        return self.prompts.messages(prompt, self.variables(node, extra))

    def render(self, node: Any, template: str, extra: dict[str, Any] | None = None) -> str:
        """``template`` rendered with the node's variables."""
        return render(template, self.variables(node, extra))

    def say(self, text: str, category: str | None = None) -> None:
        """Add the robot's line (whitespace collapsed) to the turn and the history; set the turn's category if given."""
        text = " ".join(text.split())
        if text:
            self.turn.said.append(text)
            self._owner.add_message("robot", text)
        if category:
            self.turn.category = category

    def execute(self, node: Any, plan: Plan | None, task: Task | None, category: str | None, *,
                confirmed: bool = True, params: dict[str, Any] | None = None) -> bool:
        """Hand a known task or a plan to the executor (the conversation's task is then done); return whether
        it ran. The last line of defence: whatever a tree or a model did, the executor gets only what
        passes ``check_plan`` against the domain, and a plan (not a known task) only if it is the one the
        user was shown in an earlier turn (``confirmed=False``: the paper's baseline, which runs the plan
        in its own reply). Anything else is refused: the robot says so and the turn's notes record why.
        A known task runs its steps bound to ``params`` (each parameter not given at its default)."""
        problems = [] if plan is None or not confirmed or list(plan.steps) == self.shown else \
            ["it is not the plan the user was shown"]
        values = None
        if plan is None:
            assert task is not None, "execute needs a plan or a task"
            try:
                values = task.complete(params) if task.params else None
                plan = Plan([s.text for s in task.bind(params)], task.title)
            except ValueError as exc:
                problems.append(str(exc))
                plan = Plan([s.text for s in task.steps], task.title)
        problems += check_plan(plan, self.domain).messages()
        if problems:
            self.say("I checked those steps again before starting, and I will not do them: " + problems[0] + ".")
            self.note(node, refused=task.id if task else plan.title or "plan", problems=problems)
            return False
        self.executor.execute(plan, task, self.domain)
        self.shown = None
        self.turn.plan, self.turn.task, self.turn.done = plan, task, True
        self.turn.params = values
        if category:
            self.turn.category = category
        self.note(node, executed=task.id if task else plan.title or "plan", **({"params": values} if values else {}))
        return True

    def propose(self, plan: Plan | None, problems: list[str]) -> None:
        """Record the plan a node checked this turn (evaluation judges what was proposed, not only run)."""
        self.turn.proposal, self.turn.proposal_problems = plan, list(problems)
        self.turn.proposal_said_from = len(self.turn.said)

    def end_turn(self, failed: bool) -> None:
        """After a turn: the plan the user has been shown is the valid proposal said this turn while the
        robot now waits for the answer. A failed turn changes nothing (the robot only apologised)."""
        turn = self.turn
        if failed:
            return
        said = turn.proposal is not None and not turn.proposal_problems and turn.waiting and not turn.done \
            and len(turn.said) > turn.proposal_said_from
        self.shown = list(turn.proposal.steps) if said and turn.proposal is not None else None

    def note(self, node: Any, **details: Any) -> None:
        """Add the node's details to the turn's trace."""
        self.turn.notes.append({"node": node.path, **details})

    def conversation(self) -> Conversation:
        """The conversation as nodes see it (history, the user's latest message, the robot's message before)."""
        history = self._owner.history
        previous = history[-2].content if len(history) >= 2 and history[-1].role == "user" and \
            history[-2].role == "robot" else None
        return Conversation(tuple(history), self._owner.last_user_input, previous)

    @property
    def scorers(self) -> Scorers:
        """Which evidence decides each yes/no and KNOWNO node (LLM, heads, grounding)."""
        return self._owner.scorers

    @property
    def calibration(self) -> Attached:
        """The calibration the session runs with (fitted thresholds and q-hats, or none), as its scorers read it."""
        return self.scorers.calibration

    def threshold(self, node: Any) -> tuple[float, str, bool]:
        """The LLM's threshold for a yes/no node, its source and whether the model is informative on it.

        A fixed ``threshold`` in the YAML wins; else the calibration fitted for this model; else 0.5.
        """
        return self.scorers.llm_rule(node)

    def qhat(self, node: Any) -> tuple[float, str, int]:
        """KNOWNO's q-hat for the LLM (fixed, calibrated, or the uncalibrated default) and the option orders."""
        return self.scorers.llm_qhat(node)
