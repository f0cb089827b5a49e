"""Evaluation: play every case on a tree, judge each turn against its expectations, and classify errors
with the paper's taxonomy where the reply and its trace allow."""

from __future__ import annotations

import fnmatch
from collections import Counter, defaultdict
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass, field
from typing import Any

from ..config.spec import TreeSpec
from ..domain import Domain, parse_call
from ..domain.plan import check_plan, parse_plan
from ..llm.base import Backend
from ..runtime.session import Reply, Session
from .cases import Case, CaseTurn

ERROR_TYPES = ("hallucination", "faulty_output", "false_execution", "unnecessary_json",
               "presumptive_execution", "misclassification")
CATEGORY_ORDER = ("clear", "ambiguous", "modification", "infeasible", "fallback")


class NullExecutor:
    """Executes nothing: evaluation judges what the tree decided, from the reply."""

    def execute(self, plan, task, domain) -> None:
        """Do nothing."""
        return None


@dataclass
class TurnResult:
    """How one turn of a case went: what was expected and got, failures, errors, LLM calls."""
    user: str
    expected: str | None
    got: str | None
    passed: bool
    failures: list[str]
    errors: list[str]
    llm_calls: int
    tokens: int
    llm_seconds: float
    text: str
    plan: dict | None = None  # the proposal, else the executed plan (paper JSON)
    trace: list[str] = field(default_factory=list)  # "node/path STATUS" per node ticked, in order
    notes: list[dict[str, Any]] = field(default_factory=list)  # what nodes recorded (grounding included)


@dataclass
class CaseResult:
    """How one case went, turn by turn."""
    id: str
    category: str | None
    tags: list[str]
    turns: list[TurnResult]

    @property
    def passed(self) -> bool:
        """Whether every turn passed."""
        return all(t.passed for t in self.turns)


@dataclass
class TreeResult:
    """How one tree did on every case, with one model."""
    tree: str
    model: str
    cases: list[CaseResult] = field(default_factory=list)

    def summary(self) -> dict[str, Any]:
        """Accuracy (per case and per category), error counts, and per-turn cost."""
        turns = [t for c in self.cases for t in c.turns]
        by_category: dict[str, list[bool]] = defaultdict(list)
        for case in self.cases:
            by_category[case.category or "none"].append(case.passed)
        errors = Counter(e for t in turns for e in t.errors)
        n = max(1, len(turns))
        return {
            "tree": self.tree, "model": self.model, "cases": len(self.cases),
            "passed": sum(c.passed for c in self.cases),
            "accuracy": round(sum(c.passed for c in self.cases) / max(1, len(self.cases)), 4),
            "turn_accuracy": round(sum(t.passed for t in turns) / n, 4),
            "by_category": {k: {"passed": sum(v), "cases": len(v), "accuracy": round(sum(v) / len(v), 4)}
                            for k, v in sorted(by_category.items(), key=lambda kv: _category_rank(kv[0]))},
            "errors": {e: errors.get(e, 0) for e in ERROR_TYPES},
            "turns": len(turns),
            "llm_calls_per_turn": round(sum(t.llm_calls for t in turns) / n, 3),
            "tokens_per_turn": round(sum(t.tokens for t in turns) / n, 1),
            "llm_seconds_per_turn": round(sum(t.llm_seconds for t in turns) / n, 3),
        }

    def failures(self) -> list[dict[str, Any]]:
        """Every failed turn: case, turn, what was expected and what went wrong."""
        return [{"case": c.id, "turn": i + 1, "user": t.user, "expected": t.expected, "got": t.got,
                 "failures": t.failures, "errors": t.errors, "said": t.text}
                for c in self.cases for i, t in enumerate(c.turns) if not t.passed]

    def as_dict(self) -> dict[str, Any]:
        """The summary and every case's result, as plain data."""
        return {"summary": self.summary(), "cases": [asdict(c) | {"passed": c.passed} for c in self.cases]}


def _category_rank(name: str) -> int:
    return CATEGORY_ORDER.index(name) if name in CATEGORY_ORDER else len(CATEGORY_ORDER)


# -- judging one turn ----------------------------------------------------------------------------------


def _names(plan: dict | None) -> set[str]:
    """Every action and item name a plan mentions."""
    names: set[str] = set()
    for step in (parse_plan(plan).steps if plan else []):
        try:
            action, args = parse_call(step)
        except ValueError:
            continue
        names.add(action)
        names.update(a for a in args if isinstance(a, str))
    return names


def _hallucinated(plan: dict | None, domain: Domain) -> bool:
    """A plan naming an action or item the domain does not have."""
    choices = {v for a in domain.actions.values() for p in a.params for v in p.values}
    return bool(_names(plan) - set(domain.actions) - set(domain.items) - choices) or any(
        _unparseable(s) for s in (parse_plan(plan).steps if plan else []))


def _unparseable(step: str) -> bool:
    try:
        parse_call(step)
    except ValueError:
        return True
    return False


def not_offered(text: str, task_ids: Sequence[str], domain: Domain) -> list[str]:
    """The titles of the tasks that ``text`` does not offer by its title or an alias, nor by asking which of
    its parameter's values ("Which pillow: the feather pillow or the foam pillow?" offers the pillow task)."""
    text = text.lower()
    return [task.title for task in (domain.tasks[t] for t in task_ids)
            if not any(name.lower() in text for name in (task.title, *task.aliases)) and not _asks_values(text, task)]


def _asks_values(text: str, task: Any) -> bool:
    """Whether ``text`` names two or more allowed values of one of the task's parameters."""
    return any(sum(str(v).replace("_", " ").lower() in text for v in task.allowed.get(p.name, ())) >= 2
               for p in task.params)


def judge(turn: CaseTurn, reply: Reply, domain: Domain) -> tuple[list[str], list[str]]:
    """(failed expectations, error types) of one reply."""
    e = turn.expect
    failures: list[str] = []
    plan = reply.proposal or reply.plan
    executed = reply.done and (reply.task or reply.plan)
    if e.category and reply.category != e.category:
        failures.append(f"category: expected {e.category}, got {reply.category}")
    if e.executes and reply.task != e.executes:
        failures.append(f"executes: expected {e.executes}, got {reply.task or ('a new plan' if reply.plan else 'nothing')}")
    if e.done is not None and reply.done != e.done:
        failures.append(f"done: expected {e.done}, got {reply.done}")
    failures += [f"offers: '{title}' is not offered" for title in not_offered(reply.text, e.offers or (), domain)]
    if e.plan is not None:
        if plan is None:
            failures.append("plan: no plan was proposed")
        else:
            valid = check_plan(parse_plan(plan), domain).valid
            if "valid" in e.plan and valid != e.plan["valid"]:
                failures.append(f"plan: expected {'a valid' if e.plan['valid'] else 'an invalid'} plan")
            names = _names(plan)
            failures += [f"plan: does not contain {n}" for n in e.plan.get("contains", []) if n not in names]
            failures += [f"plan: still contains {n}" for n in e.plan.get("omits", []) if n in names]
    if e.declines is not None:
        declined = reply.category == "infeasible" and not executed and reply.proposal is None
        if declined != e.declines:
            failures.append("declines: expected a decline" if e.declines else "declines: declined unexpectedly")
    failures += [f"reason: does not mention '{w}'" for w in e.reason_mentions if w.lower() not in reply.text.lower()]
    for pattern in e.reaches:
        if not any(fnmatch.fnmatchcase(path, pattern) for path, _ in reply.trace):
            failures.append(f"reaches: no node matches {pattern}")
    for name, value in (e.params or {}).items():
        got = (reply.params or {}).get(name)
        if got != value:
            failures.append(f"params: expected {name} {value}, got {got if got is not None else 'none'}")
    if e.asks:
        asked = [n["asks"] for n in reply.notes if n.get("asks")]
        if e.asks not in asked:
            failures.append(f"asks: the reply does not ask about {e.asks}" + (f" (asks about {asked[0]})" if asked
                                                                                 else ""))
        if reply.done and e.done is None:
            failures.append("asks: executed instead of asking")
        if reply.category != "ambiguous" and e.category is None:
            failures.append(f"asks: category: expected ambiguous, got {reply.category}")
    if e.max_llm_calls is not None and reply.llm_calls > e.max_llm_calls:
        failures.append(f"llm calls: {reply.llm_calls} > {e.max_llm_calls}")
    if reply.error:
        failures.append(f"error: {reply.error}")
    return failures, classify(turn, reply, domain)


def classify(turn: CaseTurn, reply: Reply, domain: Domain) -> list[str]:
    """The paper's error types this reply shows (detectable from the reply and its trace)."""
    e = turn.expect
    plan = reply.proposal or reply.plan
    executed = reply.done and (reply.task or reply.plan)
    errors = []
    hallucinated = bool(plan) and _hallucinated(plan, domain)
    if hallucinated:
        errors.append("hallucination")
    elif plan and not check_plan(parse_plan(plan), domain).valid:
        errors.append("faulty_output")
    if executed and ((e.executes and reply.task != e.executes) or e.category in ("infeasible", "fallback")
                     or (e.category == "modification" and reply.task)):
        errors.append("false_execution")
    made_json = reply.proposal is not None or any(c.kind == "json" for c in reply.calls) or (
        reply.plan is not None and reply.task is None)
    if e.category == "clear" and made_json:
        errors.append("unnecessary_json")
    if (e.category == "ambiguous" or e.asks) and executed:
        errors.append("presumptive_execution")
    if e.category and reply.category != e.category:
        errors.append("misclassification")
    return errors


# -- running -------------------------------------------------------------------------------------------


def play_turn(session: Session, backend: Backend, case: Case, turn: CaseTurn) -> Reply:
    """Send one labelled turn: a back end that answers from labels (the oracle) is told the turn first."""
    if hasattr(backend, "begin_turn"):
        backend.begin_turn(case, turn)
    return session.send(turn.user)


def run_case(tree: TreeSpec, domain: Domain, backend: Backend, case: Case, **session_options: Any) -> CaseResult:
    """Play one case in a fresh session and judge every turn."""
    session = Session(tree, domain, backend, executor=NullExecutor(), **session_options)
    results = []
    with session:
        for turn in case.turns:
            reply = play_turn(session, backend, case, turn)
            failures, errors = judge(turn, reply, domain)
            results.append(TurnResult(turn.user, turn.expect.category, reply.category, not failures, failures,
                                      errors, reply.llm_calls, reply.tokens, round(reply.seconds, 3), reply.text,
                                      _json_data(reply.proposal or reply.plan),
                                      [f"{path} {status}" for path, status in reply.trace],
                                      [_json_data(n) for n in reply.notes]))
    return CaseResult(case.id, case.category, list(case.tags), results)


def _json_data(value: Any) -> Any:
    """``value`` as plain JSON data for the report: floats rounded to 4 places (stable across machines),
    anything else JSON cannot hold written as its ``str``."""
    if isinstance(value, float):
        return round(value, 4)
    if isinstance(value, dict):
        return {str(k): _json_data(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, set, frozenset)):
        items = sorted(value, key=str) if isinstance(value, (set, frozenset)) else value
        return [_json_data(v) for v in items]
    if value is None or isinstance(value, (str, int, bool)):
        return value
    return str(value)


def evaluate(tree: TreeSpec, domain: Domain, backend: Backend, cases: list[Case], *, jobs: int = 1,
             progress: Callable[[], None] | None = None, **session_options: Any) -> TreeResult:
    """Every case on one tree; ``jobs`` cases at a time when the back end allows concurrent calls."""
    result = TreeResult(tree.name, backend.model.removeprefix("replay:"))  # a replay reports as its recording

    def one(case: Case) -> CaseResult:
        outcome = run_case(tree, domain, backend, case, **session_options)
        if progress:
            progress()
        return outcome

    if jobs > 1 and not hasattr(backend, "begin_turn"):
        with ThreadPoolExecutor(jobs) as pool:
            result.cases = list(pool.map(one, cases))
    else:
        result.cases = [one(case) for case in cases]
    return result


def noise_sweep(tree: TreeSpec, domain: Domain, cases: list[Case], ps: list[float], *, repetitions: int = 20,
                seed: int = 0) -> list[tuple[float, float, float]]:
    """(p, mean case accuracy, standard deviation) over seeded repetitions of a noisy oracle."""
    from .oracle import OracleLLM

    points = []
    for p in ps:
        runs = [evaluate(tree, domain, OracleLLM(tree, domain, noise=p, seed=seed + r), cases).summary()["accuracy"]
                for r in range(repetitions if p else 1)]
        mean = sum(runs) / len(runs)
        sd = (sum((x - mean) ** 2 for x in runs) / len(runs)) ** 0.5
        points.append((p, round(mean, 4), round(sd, 4)))
    return points
