"""``bt-action calibrate``: score a domain's labelled examples with a model, fit every yes/no threshold and
KNOWNO's q-hat on one part, and report on the held-out rest.

Each example is put in front of the very node that asks the question (same prompt, same rendering), in a
real ``Session`` whose history is the example's dialogue. Labels come from the example's ``labels`` or,
through the node's ``yes_means``/``no_means``, from its category.
"""

from __future__ import annotations

import random
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from datetime import date
from pathlib import Path
from typing import Any

from ..config.pipeline import load_document
from ..config.prompts import variables
from ..domain import Domain
from ..llm.base import Backend
from ..nodes.llm import categories, expected_answer
from ..nodes.planning import option_runs, shortlisted, task_dict
from ..runtime import conformal
from ..runtime.calibration_data import (DATA_FILE, Calibration, KnownoFit, NodeFit, check_examples, data_hash,
                                        prompt_fingerprint)
from ..runtime.session import Session
from . import stats

KINDS = {"yes_no": "yes_no", "options": "knowno"}  # a node's manifest ``answers`` -> the target's kind
NONE = "none"  # a KNOWNO label: the request means none of the known tasks
MEASURED_PERMUTATIONS = (1, 3)


@dataclass(frozen=True)
class Example:
    """One calibration example: the user message, the history before it, and its labels."""
    id: str
    user: str
    history: tuple[tuple[str, str], ...] = ()
    category: str | None = None
    task: str | None = None
    labels: dict[str, bool] = field(default_factory=dict, hash=False)
    fits: tuple[str, ...] = ()  # an ambiguous request's tasks, each to be offered
    params: dict[str, int | str] = field(default_factory=dict, hash=False)  # the task's parameter values said


def load_examples(domain: Domain, path: Path | None = None) -> tuple[list[Example], Path]:
    """The domain's ``calibration.yaml`` (or ``path``), schema-checked, task ids checked against the domain."""
    if not path:
        assert domain.path is not None, "a domain built in memory has no calibration file"
        path = domain.path.parent / DATA_FILE
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no calibration data; write labelled examples there "
                                f"(schema: schemas/calibration.schema.json)")
    examples = load_document(path, "calibration", lambda doc: [
        Example(raw["id"], raw["user"], tuple(next(iter(m.items())) for m in raw.get("history", [])),
                raw.get("category"), raw.get("task"), dict(raw.get("labels", {})), tuple(raw.get("fits", ())),
                dict(raw.get("params", {})))
        for raw in doc.data["examples"]],
        check=lambda doc: check_examples(doc, domain))
    return examples, path


@dataclass(frozen=True)
class Target:
    """A prompt to calibrate, and the first node that asks it."""

    prompt: str
    kind: str  # "yes_no" or "knowno"
    path: str
    yes_means: tuple[str, ...] = ()
    no_means: tuple[str, ...] = ()

    def label(self, example: Example) -> bool | None:
        """The right yes/no answer for ``example``, or None when it says nothing about this question."""
        params = {"prompt": self.prompt, "yes_means": list(self.yes_means), "no_means": list(self.no_means)}
        return expected_answer(params, example.category, example.labels)


def targets(session: Session) -> list[Target]:
    """Every yes/no and KNOWNO prompt of the session's tree (first node per prompt)."""
    found: dict[str, Target] = {}
    for path, behaviour in session.nodes().items():
        manifest = session.registry.get(getattr(getattr(behaviour, "spec", None), "type", None) or "")
        kind = KINDS.get(manifest.answers or "") if manifest else None
        prompt = behaviour.params.get("prompt") if kind else None
        if prompt and kind and prompt not in found and behaviour.params.get("threshold") is None:
            found[prompt] = Target(prompt, kind, path, tuple(categories(behaviour.params.get("yes_means"))),
                                   tuple(categories(behaviour.params.get("no_means"))))
    return list(found.values())


def true_option(example: Example) -> str | None:
    """KNOWNO's right option: the example's task, NONE for requests no known task serves, else None (unused)."""
    if example.task:
        return example.task
    return NONE if example.category in ("infeasible", "fallback") else None


class Scorer:
    """Asks each example the question of a node, as the node itself would in a conversation (through
    ``Session.probe``)."""

    def __init__(self, session: Session):
        self.session = session

    @contextmanager
    def situate(self, target: Target, example: Example) -> Iterator[Any]:
        """The node of ``target`` facing ``example``: its dialogue, and the blackboard's ``task``."""
        session = self.session
        task = session.domain.tasks.get(example.task) if example.task else None
        session.set_value("task", task_dict(task) if task else None)
        with session.probe(target.path, example.user, example.history) as node:
            yield node

    def usable(self, target: Target, example: Example) -> bool:
        """A prompt that reads the blackboard's ``task`` can only be asked of examples that name one."""
        prompt = self.session.tree_spec.prompts.prompts[target.prompt]
        return example.task is not None or "task" not in variables(prompt.user)

    def p_yes(self, target: Target, example: Example) -> float:
        """The model's probability of "yes" to the target's question on ``example``."""
        with self.situate(target, example) as node:
            p, _ = node.runtime.llm.yes_no(target.path, node.runtime.messages(node, target.prompt))
        return p

    def option_runs(self, target: Target, example: Example, permutations: int) -> list[dict[str | None, float]]:
        """KNOWNO's option probabilities on ``example``, one run per option order."""
        with self.situate(target, example) as node:
            return option_runs(node, shortlisted(node, node.params.get("top_k")), permutations)


def split(examples: list[Example], holdout: float, seed: int) -> tuple[list[Example], list[Example]]:
    """(calibration part, held-out part), by a seeded shuffle of the examples."""
    order = random.Random(seed).sample(examples, len(examples))
    cut = len(order) - round(len(order) * holdout)
    return order[:cut], order[cut:]


@dataclass
class NodeReport:
    """The fit of one yes/no prompt, and how many examples fitted and tested it."""
    prompt: str
    n_fit: int
    n_test: int
    fit: NodeFit


@dataclass
class KnownoReport:
    """The fit of one KNOWNO prompt, and its held-out measures by number of permutations."""
    prompt: str
    by_permutations: dict[int, dict[str, float]]  # permutations -> coverage, set_size, help_rate, qhat
    fit: KnownoFit


@dataclass
class Result:
    """What ``calibrate`` fitted: the calibration, and a report of each node and of what was skipped."""
    calibration: Calibration
    nodes: list[NodeReport]
    knowno: list[KnownoReport]
    skipped: list[str]

    def text(self) -> str:
        """The report as a table for the terminal."""
        c = self.calibration
        lines = [f"calibration of {c.domain} for {c.model} (epsilon {c.epsilon}, objective {c.objective}, "
                 f"data {c.data_hash})", ""]
        if self.knowno:
            lines.append("KNOWNO (held-out)        perms  q-hat  coverage  set size  help rate")
            for report in self.knowno:
                for perms, m in report.by_permutations.items():
                    chosen = " <- used" if perms == report.fit.permutations else ""
                    lines.append(f"  {report.prompt:<22} {perms:>5}  {m['qhat']:.3f}  {m['coverage']:>8.2f}  "
                                 f"{m['set_size']:>8.2f}  {m['help_rate']:>9.2f}{chosen}")
            lines.append(f"  target coverage >= {1 - c.epsilon:.2f}; n calibration = {self.knowno[0].fit.n}")
            lines.append("")
        lines.append("yes/no node              n fit/test  tau    acc@0.5  acc@tau  AUC   95% CI        signal")
        for r in self.nodes:
            f = r.fit
            ci = f"[{f.auc_ci[0]:.2f}, {f.auc_ci[1]:.2f}]" if f.auc_ci else "-"
            auc = f"{f.auc:.2f}" if f.auc is not None else "-"
            lines.append(f"  {r.prompt:<22} {r.n_fit:>4}/{r.n_test:<4}  {f.threshold:.3f}  "
                         f"{_pct(f.accuracy_at_half):>7}  {_pct(f.accuracy_calibrated):>7}  {auc:>4}  {ci:<12}  "
                         f"{'informative' if f.informative else 'UNINFORMATIVE'}")
        lines += [f"  skipped: {s}" for s in self.skipped]
        return "\n".join(lines)


def _pct(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


def calibrate(tree: Any, domain: Domain, backend: Backend, *, epsilon: float = 0.15, holdout: float = 0.4,
              seed: int = 0, max_false_yes: float | None = None, data: Path | None = None,
              progress: Any = None) -> Result:
    """Score, fit and report. ``progress(done, total)`` is called after each example of each prompt."""
    examples, data_path = load_examples(domain, data)
    session = Session(tree, domain, backend, calibration=None)
    scorer = Scorer(session)
    fit_part, test_part = split(examples, holdout, seed)
    in_fit = {e.id for e in fit_part}
    objective = "balanced_accuracy" if max_false_yes is None else f"false_yes<={max_false_yes}"
    calibration = Calibration(backend.model.removeprefix("replay:"), domain.name, epsilon, date.today().isoformat(),
                              data_hash(data_path), objective=objective)
    jobs = _jobs(targets(session), examples, scorer)
    total, done = sum(len(j[1]) for j in jobs), 0
    result = Result(calibration, [], [], [])
    prompts = session.tree_spec.prompts
    for target, labelled in jobs:
        scored: list[tuple[Example, Any, Any]] = []
        for example, label in labelled:
            if target.kind == "yes_no":
                scored.append((example, scorer.p_yes(target, example), label))
            else:
                scored.append((example, scorer.option_runs(target, example, max(MEASURED_PERMUTATIONS)), label))
            done += 1
            if progress:
                progress(done, total)
        fit = [(s, y) for e, s, y in scored if e.id in in_fit]
        test = [(s, y) for e, s, y in scored if e.id not in in_fit]
        fingerprint = prompt_fingerprint(prompts, target.prompt)
        if target.kind == "yes_no":
            report = _fit_yes_no(target, fit, test, [(s, y) for _, s, y in scored], fingerprint, max_false_yes)
            if report is None:
                result.skipped.append(f"{target.prompt}: needs yes and no examples in the calibration part")
                continue
            calibration.nodes[target.prompt] = report.fit
            result.nodes.append(report)
        else:
            knowno = _fit_knowno(target, fit, test, epsilon, fingerprint)
            calibration.knowno[target.prompt] = knowno.fit
            result.knowno.append(knowno)
    return result


def _jobs(found: list[Target], examples: list[Example], scorer: Scorer):
    """Per target, the examples it can be asked of, with their labels; KNOWNO prompts go last."""
    jobs = []
    for target in sorted(found, key=lambda t: t.kind == "knowno"):
        if target.kind == "yes_no":
            labelled: list[tuple[Example, Any]] = [(e, target.label(e)) for e in examples if scorer.usable(target, e)]
            labelled = [(e, y) for e, y in labelled if y is not None]
        else:
            labelled = [(e, true_option(e)) for e in examples if true_option(e) is not None]
        jobs.append((target, labelled))
    return jobs


def _fit_yes_no(target: Target, fit, test, every, fingerprint: str,
                max_false_yes: float | None) -> NodeReport | None:
    if len({y for _, y in fit}) < 2:
        return None
    tau = stats.fit_threshold(fit, max_false_yes)
    area = stats.auc(every)
    interval = stats.bootstrap_auc(every)
    informative = interval is not None and interval[0] > 0.5
    node_fit = NodeFit(round(tau, 6), len(fit), None if area is None else round(area, 4),
                       None if interval is None else (round(interval[0], 4), round(interval[1], 4)),
                       informative, fingerprint,
                       round(stats.accuracy(test, 0.5), 4) if test else None,
                       round(stats.accuracy(test, tau), 4) if test else None)
    return NodeReport(target.prompt, len(fit), len(test), node_fit)


def _option_key(label: str) -> str | None:
    return None if label == NONE else label


def _fit_knowno(target: Target, fit, test, epsilon: float, fingerprint: str) -> KnownoReport:
    measured: dict[int, dict[str, float]] = {}
    for perms in MEASURED_PERMUTATIONS:
        scores = [conformal.nonconformity(conformal.average(runs[:perms]), _option_key(y)) for runs, y in fit]
        qhat = conformal.quantile(scores, epsilon)
        sets = [(conformal.prediction_set(conformal.average(runs[:perms]), qhat), _option_key(y)) for runs, y in test]
        n = max(1, len(sets))
        measured[perms] = {"qhat": round(qhat, 4),
                           "coverage": round(sum(y in s for s, y in sets) / n, 4),
                           "set_size": round(sum(len(s) for s, _ in sets) / n, 4),
                           "help_rate": round(sum(len(s) > 1 for s, _ in sets) / n, 4)}
    # more option orders cost one call each: use them only if they keep coverage and shrink the sets
    target_coverage = 1 - epsilon
    best = min(measured, key=lambda p: (measured[p]["coverage"] < target_coverage, measured[p]["set_size"], p))
    m = measured[best]
    return KnownoReport(target.prompt, measured,
                        KnownoFit(m["qhat"], len(fit), fingerprint, best, m["coverage"], m["set_size"],
                                  m["help_rate"]))
