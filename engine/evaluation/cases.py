"""Case datasets: scripted dialogues with what the robot must do at each user turn (``cases.yaml``)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..config.pipeline import load_document
from ..config.source import Document
from ..domain import Domain
from ..errors import ConfigError, did_you_mean

CASES_FILE = "cases.yaml"


@dataclass(frozen=True)
class Expect:
    """What one turn must show; every field is optional (None: not checked)."""

    category: str | None = None
    executes: str | None = None
    offers: tuple[str, ...] | None = None
    plan: dict[str, Any] | None = None  # valid, contains, omits
    declines: bool | None = None
    reason_mentions: tuple[str, ...] = ()
    done: bool | None = None
    reaches: tuple[str, ...] = ()
    max_llm_calls: int | None = None
    task: str | None = None  # the known task a modification changes (the oracle's KNOWNO answer)
    params: dict[str, Any] | None = None  # the executed task's parameter values that must be bound
    asks: str | None = None  # the task parameter the reply must ask about


@dataclass(frozen=True)
class CaseTurn:
    """One user message of a case, what the reply is expected to be, and the node labels."""
    user: str
    expect: Expect
    labels: dict[str, bool] = field(default_factory=dict, hash=False)


@dataclass(frozen=True)
class Case:
    """A dialogue case: its id, turns, description, source and tags."""
    id: str
    turns: tuple[CaseTurn, ...]
    description: str = ""
    source: str = ""
    tags: tuple[str, ...] = ()

    @property
    def category(self) -> str | None:
        """The case's category: what its last turn with an expected category is."""
        return next((t.expect.category for t in reversed(self.turns) if t.expect.category), None)


def cases_path(domain: Domain) -> Path:
    """The domain's cases file (next to its domain file)."""
    assert domain.path is not None, "a domain built in memory has no cases file"
    return domain.path.parent / CASES_FILE


def load_cases(domain: Domain, path: str | Path | None = None) -> list[Case]:
    """A domain's cases (or the file at ``path``), schema-checked and checked against the domain."""
    path = Path(path) if path else cases_path(domain)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no cases; write them there (schema: schemas/cases.schema.json)")
    return load_document(path, "cases", lambda doc: [_case(raw) for raw in doc.data["cases"]],
                         check=lambda doc: check_cases(doc, domain))


def check_cases(doc: Document, domain: Domain) -> list[ConfigError]:
    """Unique ids; task, action and item names that exist in the domain."""
    errors, seen = [], set()
    names = set(domain.items) | set(domain.actions)
    for i, raw in enumerate(doc.data["cases"]):
        if raw["id"] in seen:
            errors.append(doc.error(f"/cases/{i}/id", f"duplicate case id '{raw['id']}'", "make ids unique"))
        seen.add(raw["id"])
        for j, turn in enumerate(raw["turns"]):
            where = f"/cases/{i}/turns/{j}/expect"
            expect = turn.get("expect") or {}
            tasks = [(key, expect[key]) for key in ("executes", "task") if key in expect]
            tasks += [(f"offers/{k}", t) for k, t in enumerate(expect.get("offers", []))]
            for pointer, task in tasks:
                if task not in domain.tasks:
                    errors.append(doc.error(f"{where}/{pointer}", f"unknown task '{task}'",
                                            did_you_mean(task, domain.tasks)))
            example = (expect.get("plan") or {}).get("example")
            if example:
                from ..domain.plan import Plan, check_plan

                errors += [doc.error(f"{where}/plan/example", f"the example plan is wrong: {problem}",
                                     "fix the example (see `bt-action check-plan`)")
                           for problem in check_plan(Plan(list(example)), domain).messages()]
            errors += _check_params(doc, where, expect, domain)
            for key in ("contains", "omits"):
                for k, name in enumerate((expect.get("plan") or {}).get(key, [])):
                    if name not in names:
                        errors.append(doc.error(f"{where}/plan/{key}/{k}", f"'{name}' is neither an action nor "
                                                f"an item of the domain", did_you_mean(name, names)))
    return errors


def _check_params(doc: Document, where: str, expect: dict[str, Any], domain: Domain) -> list[ConfigError]:
    """``params`` and ``asks`` name parameters (and values) of the turn's task (``executes`` or ``task``), or,
    without one, of some task of the domain."""
    errors: list[ConfigError] = []
    named = str(expect.get("executes") or expect.get("task") or "")
    tasks = [domain.tasks[named]] if named in domain.tasks else [] if named else \
        [t for t in domain.tasks.values() if t.params]
    if not tasks:
        if not named and ("params" in expect or "asks" in expect):
            errors.append(doc.error(f"{where}/{'params' if 'params' in expect else 'asks'}",
                                    "no task of the domain has parameters", "remove it", key=True))
        return errors
    for name, value in (expect.get("params") or {}).items():
        problems = [t.value_problems({name: value}) for t in tasks]
        if all(problems):
            _, message, hint = problems[0][0]
            errors.append(doc.error(f"{where}/params/{name}", message, hint))
    asks = expect.get("asks")
    if asks is not None and not any(t.param(asks) for t in tasks):
        known = {p.name for t in tasks for p in t.params}
        errors.append(doc.error(f"{where}/asks", f"no parameter '{asks}' in "
                                f"{'task ' + repr(named) if named else 'any task'}", did_you_mean(asks, known)))
    return errors


def _case(raw: dict[str, Any]) -> Case:
    turns = []
    for turn in raw["turns"]:
        e = turn.get("expect") or {}
        expect = Expect(e.get("category"), e.get("executes"),
                        tuple(e["offers"]) if "offers" in e else None, e.get("plan"), e.get("declines"),
                        tuple(e.get("reason_mentions", ())), e.get("done"), tuple(e.get("reaches", ())),
                        e.get("max_llm_calls"), e.get("task"), e.get("params"), e.get("asks"))
        turns.append(CaseTurn(turn["user"], expect, dict(turn.get("labels", {}))))
    return Case(raw["id"], tuple(turns), raw.get("description", ""), raw.get("source", ""),
                tuple(raw.get("tags", ())))


def script_case(name: str, turns: list[Any]) -> Case:
    """A ``bt-action run`` script as a case: each turn a user message, or ``{user, expect, labels}`` as a turn
    of ``cases.yaml`` (what the oracle answers from). Raises ``ValueError`` naming a malformed turn."""
    raws = []
    for i, turn in enumerate(turns, 1):
        if isinstance(turn, str):
            turn = {"user": turn}
        if not (isinstance(turn, dict) and isinstance(turn.get("user"), str)
                and isinstance(turn.get("expect") or {}, dict) and isinstance(turn.get("labels") or {}, dict)):
            raise ValueError(f"turn {i}: expected a user message or `user:` with optional `expect:` and `labels:` "
                             f"(as a turn of cases.yaml)")
        raws.append(turn)
    return _case({"id": name, "turns": raws})
