"""A conversation: history, blackboard, the tick loop, replies and the transcript.

``Session.send(text)`` appends the user's message with its role and ticks the tree from the root until it
settles: SUCCESS/FAILURE, or RUNNING at an ``await_user`` node (the robot asked and waits). The next
message ticks from the root again. Nothing recurses and nothing lives in module globals.
"""

from __future__ import annotations

import json
import time
import traceback
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import py_trees
from py_trees.common import Status

from ..config.build import BuiltTree, build
from ..config.load import load_tree
from ..config.resources import DEFAULT_DOMAIN, trees_dir
from ..config.spec import TreeSpec
from ..domain import Domain, load_domain
from ..llm.base import Backend, Call, Gateway, LLMError
from ..llm.replay import MissingRecording
from ..registry import NodeRegistry, default_registry
from .calibration_data import Calibration, attach
from .context import LogExecutor, Message, Runtime, Turn
from .scoring import Scorers

ERROR_REPLY = {
    "timeout": "Sorry, I'm thinking too slowly right now. Could you say that again?",
    "provider": "Sorry, I can't reach my language model right now. Could you try again in a moment?",
    "unparseable": "Sorry, I got confused. Could you say that again, maybe in other words?",
    "budget": "Sorry, that took me too long to work out. Could you say it more simply?",
    "context": "Sorry, that is more than I can think about at once. Could you ask for one thing, more simply?",
}
NO_MATCH_REPLY = "Sorry, I didn't understand that. What would you like me to do?"


@dataclass
class Reply:
    """What the robot answers to one user message.

    Attributes:
        text: the robot's words this turn.
        category: clear, ambiguous, modification, infeasible or fallback (None if the tree set none).
        plan: the plan executed this turn, as the paper's JSON (None if nothing ran).
        task: id of the known task executed (None otherwise).
        done: whether the conversation's task is finished.
        trace: (node path, status) for every node ticked, in order.
        notes: what nodes recorded (probabilities, thresholds, prediction sets, plan problems).
        calls: every LLM call of the turn.
        error: the LLM failure that ended the turn, if any.
        proposal: the last plan the tree checked this turn (paper's JSON), executed or not.
        proposal_problems: what the checker found wrong with it (empty when valid).
        wall_seconds: how long the turn took in all.
        params: the executed known task's parameter values (None when it has no parameters or none ran).
    """

    text: str
    category: str | None = None
    plan: dict | None = None
    task: str | None = None
    done: bool = False
    trace: list[tuple[str, str]] = field(default_factory=list)
    notes: list[dict[str, Any]] = field(default_factory=list)
    calls: list[Call] = field(default_factory=list)
    error: str | None = None
    proposal: dict | None = None
    proposal_problems: list[str] = field(default_factory=list)
    wall_seconds: float = 0.0
    params: dict[str, Any] | None = None

    @property
    def llm_calls(self) -> int:
        """The model calls made (cached answers not counted)."""
        return sum(1 for c in self.calls if not c.cached)

    @property
    def tokens(self) -> int:
        """The prompt and completion tokens of every call."""
        return sum(c.prompt_tokens + c.completion_tokens for c in self.calls)

    @property
    def seconds(self) -> float:
        """The time spent in model calls."""
        return sum(c.seconds for c in self.calls)

    def as_dict(self) -> dict[str, Any]:
        """The reply as plain data."""
        return {"text": self.text, "category": self.category, "plan": self.plan, "task": self.task,
                "done": self.done, "error": self.error, "proposal": self.proposal,
                "proposal_problems": self.proposal_problems, "llm_calls": self.llm_calls, "tokens": self.tokens,
                "llm_seconds": round(self.seconds, 3), "trace": self.trace, "notes": self.notes,
                **({"params": self.params} if self.params else {})}


def resolve_tree(tree: str | Path) -> Path:
    """A tree file: a path, or the name of a shipped tree (``bt_action``, ``baseline``...)."""
    path = Path(tree)
    if path.suffix in (".yaml", ".yml") or path.exists():
        return path
    return trees_dir() / f"{tree}.yaml"


class Transcript:
    """One JSON line per event, flushed at once, so a crash loses nothing already said."""

    def __init__(self, path: Path | None):
        self.path = path
        self._file = None
        if path:
            path.parent.mkdir(parents=True, exist_ok=True)
            self._file = path.open("a", encoding="utf-8")

    def write(self, event: str, **data: Any) -> None:
        """Append one event with its time."""
        if self._file:
            self._file.write(json.dumps({"event": event, "time": time.time(), **data}, default=str) + "\n")
            self._file.flush()

    def close(self) -> None:
        """Close the file (further writes are dropped)."""
        if self._file:
            self._file.close()
            self._file = None


class Session:
    """One conversation with the robot.

    Args:
        tree: a tree file or shipped tree name.
        domain: a domain name, folder, file, or loaded ``Domain``.
        llm: a ``Backend`` (e.g. ``LiteLLM("gpt-4o-mini")``, a replay cassette) or a litellm model string.
        executor: runs executed tasks/plans (default: print and log).
        transcript: JSONL file to append every event to.
        budget: most LLM calls per turn.
        turn_timeout: most seconds of LLM calls per turn (None: no bound); a turn past it ends as a
            "timeout" error (the robot says it is too slow).
        calibration: a ``Calibration`` or its file; by default the domain's file for the model in use
            (``domains/<d>/calibrated/<model>.yaml``). What is missing or stale is in ``warnings``.
        scorers: ``auto`` (heads fitted on the domain's data, or the cross-domain prior, decide where they
            carry more signal than the LLM) or ``llm`` (the LLM decides every node, as in the paper); by
            default the backend's own choice (test doubles that script every node say ``llm``).
        heads: a ``HeadSet`` to decide with instead of the domain's (calibration's out-of-fold runs).
    """

    def __init__(self, tree: str | Path | TreeSpec = "bt_action_plus", domain: str | Path | Domain = DEFAULT_DOMAIN,
                 llm: Backend | str | None = None, *, api_base: str | None = None, api_key: str | None = None,
                 turn_timeout: float | None = 300.0, executor: Any = None,
                 transcript: str | Path | None = None, budget: int = 12, registry: NodeRegistry | None = None,
                 calibration: Calibration | str | Path | None = None, max_ticks: int = 25,
                 scorers: str | None = None, heads: Any = None):
        self.registry = registry or default_registry()
        self.tree_spec = tree if isinstance(tree, TreeSpec) else load_tree(resolve_tree(tree), self.registry)
        self.domain = domain if isinstance(domain, Domain) else load_domain(domain)
        self.domain_context = self.domain.template_context()
        if llm is None or isinstance(llm, str):
            from ..llm.provider import DEFAULT_MODEL, LiteLLM

            llm = LiteLLM(llm or DEFAULT_MODEL, api_base=api_base, api_key=api_key)
        self.gateway = Gateway(llm, budget=budget, turn_seconds=turn_timeout)
        self.executor = executor or LogExecutor()
        self.calibration = attach(self.domain.path, llm.model, self.tree_spec.prompts, calibration)
        mode: str = scorers or getattr(llm, "scorers", None) or "auto"
        self.scorers = Scorers(self.domain, self.calibration, mode, heads)
        self.max_ticks = max_ticks
        self.history: list[Message] = []
        self.transcript = Transcript(Path(transcript) if transcript else None)
        self.built: BuiltTree = build(self.tree_spec, self.registry)
        self.runtime = Runtime(self)
        self.built.tree.setup(runtime=self.runtime)
        self._snapshot = py_trees.visitors.SnapshotVisitor()
        self.built.tree.visitors.append(self._snapshot)
        self._keys = py_trees.blackboard.Client(name="session", namespace=self.built.namespace)
        self._key_names = self._known_keys()
        for key in self._key_names:
            self._keys.register_key(key, access=py_trees.common.Access.WRITE)
        self._paths = {b.id: path for path, b in self.built.behaviours.items()}
        # an ``execute`` node is an EngineBehaviour, which has params
        self._plan_keys = sorted({b.params["plan"] for b in self.built.behaviours.values()  # type: ignore[attr-defined]
                                  if getattr(getattr(b, "manifest", None), "type", None) == "execute"
                                  and "plan" in b.params})  # type: ignore[attr-defined]
        for key in set(self._plan_keys) - set(self._key_names):
            self._keys.register_key(key, access=py_trees.common.Access.WRITE)
        self.transcript.write("session", tree=self.tree_spec.name, domain=self.domain.name, model=llm.model,
                              warnings=self.warnings)
        self.greeting = self.domain.persona.greeting
        self.add_message("robot", self.greeting)

    # -- what nodes use --------------------------------------------------------------------------

    @property
    def last_user_input(self) -> str:
        """The latest user message, or ""."""
        return next((m.content for m in reversed(self.history) if m.role == "user"), "")

    def add_message(self, role: str, content: str) -> None:
        """Append a message to the history and the transcript."""
        message = Message(role, content, time.time())
        self.history.append(message)
        self.transcript.write("message", role=role, content=content)

    def blackboard_values(self) -> dict[str, Any]:
        """Each key the tree writes and its value (None when unset)."""
        return {key: self._keys.get(key) if self._keys.exists(key) else None for key in self._key_names}

    @property
    def warnings(self) -> list[str]:
        """What the calibration for this model lacks (missing, stale, uninformative nodes) and what the heads
        decide on."""
        return [*self.calibration.warnings, *self.scorers.warnings]

    def set_value(self, key: str, value: Any) -> None:
        """Set a blackboard key of this session (calibration and tests set up a situation this way)."""
        self._keys.set(key, value)

    def nodes(self) -> dict[str, Any]:
        """The tree's nodes by path (calibration finds the nodes that ask each question here)."""
        return dict(self.built.behaviours)

    def situate(self, history: Sequence[tuple[str, str]], user: str | None = None) -> None:
        """Start the conversation over from the greeting, then ``history`` ((role, text) pairs) and, given
        ``user``, the user's latest message (the transcript is not touched)."""
        self.history = [Message("robot", self.greeting, 0.0), *(Message(r, t, 0.0) for r, t in history),
                        *([Message("user", user, 0.0)] if user is not None else [])]

    @contextmanager
    def probe(self, node_path: str, user: str, history: Sequence[tuple[str, str]] = ()) -> Iterator[Any]:
        """Put one question to the node at ``node_path`` as it would meet it after ``history`` and ``user``:
        yields the node; inside, the LLM has no call budget and scored answers must carry log-probabilities
        (calibration needs them). The history, budget and log-probability requirement are restored after."""
        gateway = self.gateway
        saved = self.history, gateway.budget, gateway.require_logprobs
        self.situate(history, user)
        gateway.budget, gateway.require_logprobs = 10 ** 9, True
        try:
            yield self.built.behaviours[node_path]
        finally:
            self.history, gateway.budget, gateway.require_logprobs = saved

    def snapshot(self) -> dict[str, Any]:
        """The conversation as plain JSON data, for ``restore``: history, the blackboard values that are
        plain data (others are left out) and the plan the user was shown (the pending proposal)."""
        values = {}
        for key, value in self.blackboard_values().items():
            try:
                values[key] = json.loads(json.dumps(value))
            except (TypeError, ValueError):
                continue
        return {"history": [[m.role, m.content, m.time] for m in self.history], "blackboard": values,
                "shown": list(self.runtime.shown) if self.runtime.shown is not None else None}

    def restore(self, state: dict[str, Any]) -> None:
        """Continue a conversation from ``snapshot()``'s data (the transcript is not touched)."""
        self.history = [Message(str(role), str(content), float(at)) for role, content, at in state["history"]]
        for key, value in state.get("blackboard", {}).items():
            if key not in self._key_names:
                continue
            if value is not None:
                self._keys.set(key, value)
            elif self._keys.exists(key):
                self._keys.unset(key)
        self.runtime.shown = state.get("shown")

    def _known_keys(self) -> list[str]:
        from ..config.check import written_keys

        return sorted(written_keys(self.tree_spec.all_nodes(), self.registry) | set(self.tree_spec.blackboard))

    # -- the tick loop ---------------------------------------------------------------------------

    def send(self, text: str) -> Reply:
        """The user says ``text``; tick until the tree settles and return the robot's reply."""
        started = time.perf_counter()
        self.add_message("user", text)
        self.runtime.turn = turn = Turn()
        self.gateway.start_turn()
        trace: list[tuple[str, str]] = []
        error = None
        try:
            for _ in range(self.max_ticks):
                self.built.tree.tick()
                trace += [(self._paths.get(i, "?"), s.name) for i, s in self._snapshot.visited.items()]
                if turn.waiting or self.built.root.status != Status.RUNNING:
                    break
        except LLMError as exc:
            error = self._abort(exc.kind, exc)
        except MissingRecording:
            raise  # a test cassette is out of date: fail loudly, never answer something else
        except Exception as exc:  # a bug must not end the conversation or lose its history
            error = self._abort("internal", exc)
        if not turn.said:
            self.runtime.say(NO_MATCH_REPLY, turn.category or "fallback")
        self.runtime.end_turn(failed=error is not None)
        self._forget_unshown()
        reply = Reply(" ".join(turn.said), turn.category, turn.plan.as_json() if turn.plan else None,
                      turn.task.id if turn.task else None, turn.done, trace, turn.notes,
                      list(self.gateway.calls), error, turn.proposal.as_json() if turn.proposal else None,
                      turn.proposal_problems, time.perf_counter() - started, turn.params)
        self.transcript.write("turn", reply=reply.as_dict(), calls=[c.as_dict() for c in reply.calls])
        return reply

    def _abort(self, kind: str, exc: BaseException) -> str:
        self.built.root.stop(Status.INVALID)
        self.transcript.write("error", kind=kind, message=str(exc),
                              traceback=traceback.format_exc() if kind == "internal" else None)
        template = self.tree_spec.doc.data.get("on_error") if isinstance(self.tree_spec.doc.data, dict) else None
        self.runtime.say(template or ERROR_REPLY.get(kind, "Sorry, something went wrong on my side. "
                                                           "Could you say that again?"), "fallback")
        return f"{kind}: {exc}"

    def _forget_unshown(self) -> None:
        """Unset every blackboard plan an ``execute`` node could run that is not the plan the user was shown
        (one checked but never said because the turn failed, or left over): after a turn, nothing waits
        for a confirmation that the user has not seen."""
        from ..domain.plan import parse_plan

        for key in self._plan_keys:
            if not self._keys.exists(key):
                continue
            try:
                steps = parse_plan(self._keys.get(key)).steps
            except ValueError:
                steps = None
            if steps is None or steps != self.runtime.shown:
                self._keys.unset(key)

    def close(self) -> None:
        """End the session: close the transcript and release its blackboard (clients, keys and values),
        which py_trees keeps in process-wide registries."""
        self.transcript.close()
        blackboard = py_trees.blackboard.Blackboard
        for client in [c for b in self.built.root.iterate() for c in b.blackboards] + [self._keys]:
            # Client.unregister fails on a key registered for both reading and writing: each key once
            for key in {*client.read, *client.write, *client.exclusive}:
                client.unregister_key(key, clear=True, update_namespace_cache=False)
            blackboard.clients.pop(client.id(), None)
        prefix = self.built.namespace + "/"
        for registry in (blackboard.storage, blackboard.metadata):
            for key in [k for k in list(registry) if k.startswith(prefix)]:
                registry.pop(key, None)

    def __enter__(self) -> Session:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()
