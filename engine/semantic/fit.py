"""Fitting heads from calibration data (``bt-action calibrate``; no LLM involved).

Every yes/no prompt and KNOWNO prompt of the tree gets a head, trained on the examples that say something
about it (the labels ``calibrate`` derives from ``yes_means``/``no_means``, ``labels`` and ``task``).
Cross-fitted: thresholds, AUCs and q-hat come from out-of-fold scores. Deterministic for a seed.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import date
from collections.abc import Set as AbstractSet
from pathlib import Path
from typing import Any

import numpy as np

from ..domain import Domain
from ..evaluation import stats
from ..evaluation.fit_llm import NONE, Example, Scorer, load_examples, targets, true_option
from ..llm.base import Backend, LLMError
from ..runtime import conformal
from ..runtime.calibration_data import Calibration, NodeFit, data_hash
from .encoder import CachedEncoder, Encoder, default_encoder
from .features import Situation, domain_texts, embeddings, feature_names, featurize, neighbours
from .heads import DEFAULT_C, FOLDS, cross_fit, fit, folds, softmax
from .knowno import TaskModel, fit_beta, prototypes
from .small_talk import CATEGORY as SMALL_TALK_CATEGORY
from .small_talk import PATH as SMALL_TALK
from .small_talk import PREFIX as SMALL_TALK_ID
from .small_talk import small_talk
from .store import HeadSet, KnownoHead, NodeHead

HELD_OUT = 0.4
# Heads are class-balanced, so 0.5 is their natural threshold; a fitted one far from it follows a handful of
# out-of-fold scores (measured: 0.14 for `ambiguity` on one shipped domain, which made most requests ambiguous).
THRESHOLD_RANGE = (0.3, 0.7)  # share of the out-of-fold scores kept apart to report KNOWNO's coverage


class NoLLM(Backend):
    """Fitting heads asks no model: any call is a bug."""

    model = "none"

    def raw(self, node, messages, **kwargs):
        """Raise: fitting heads must not ask a model."""
        raise LLMError("provider", f"fitting heads asked the LLM at {node}")


def situation(example: Example) -> Situation:
    """An example as the node sees it: the message and the robot's message just before it."""
    previous = example.history[-1][1] if example.history and example.history[-1][0] == "robot" else None
    return Situation(example.user, previous)


@dataclass
class Sample:
    """One calibration example as the heads see it: its features, neighbours and embedding."""
    domain: Domain
    example: Example
    scalars: np.ndarray
    near: np.ndarray  # NEIGHBOURS, leaving the example itself out
    embedding: np.ndarray
    features: np.ndarray | None = None  # what the heads get: scalars, plus near for a domain's own heads


@dataclass
class FitReport:
    """What ``fit_heads`` measured, per node (out-of-fold) and for KNOWNO (held-out part of the OOF scores)."""

    heads: HeadSet
    nodes: dict[str, dict[str, Any]] = field(default_factory=dict)
    knowno: dict[str, dict[str, Any]] = field(default_factory=dict)
    oof: dict[str, dict[str, float]] = field(default_factory=dict)  # prompt -> example id -> OOF P(yes)
    warnings: list[str] = field(default_factory=list)  # kinds of example the data lacks, and what was done

    def text(self) -> str:
        """The report as a table for the terminal."""
        h = self.heads
        lines = [f"warning: {w}" for w in self.warnings]
        lines += [f"heads for {', '.join(h.trained_on)} (encoder {h.encoder}, {len(h.features)} features, "
                 f"seed {h.seed}; out-of-fold figures)",
                 "  yes/no node             n    tau    acc@tau  AUC   95% CI        signal"]
        for prompt, node in h.nodes.items():
            ci = f"[{node.auc_ci[0]:.2f}, {node.auc_ci[1]:.2f}]" if node.auc_ci else "-"
            auc = f"{node.auc:.2f}" if node.auc is not None else "-"
            lines.append(f"  {prompt:<22} {node.n:>4}  {node.threshold:.3f}  {node.accuracy or 0:>7.2f}  {auc:>4}  "
                         f"{ci:<12}  {'informative' if node.informative else 'UNINFORMATIVE'}")
        if h.shortlist:
            lines.append(f"  shortlist: k {h.shortlist['k']} (recall {h.shortlist['recall']:.2f} on {h.shortlist['n']} "
                         f"requests naming their task; a catalogue of at most 12 tasks is shown whole)")
        for prompt, k in h.knowno.items():
            lines.append(f"  KNOWNO {prompt}: q-hat {k.qhat:.3f}, held-out coverage {k.coverage:.2f}, set size "
                         f"{k.set_size:.2f} (clear requests {k.clear_set_size:.2f}), help rate {k.help_rate:.2f}, "
                         f"n {k.n}")
        return "\n".join(lines)


def with_small_talk(examples: list[Example]) -> list[Example]:
    """A domain's calibration examples followed by the shipped small talk (training only, never measured)."""
    return [*examples, *(Example(f"{SMALL_TALK_ID}{i}", text, category=SMALL_TALK_CATEGORY)
                         for i, text in enumerate(small_talk(), 1))]


def samples(domains: list[Domain], encoder: Encoder) -> list[Sample]:
    """Every calibration example of ``domains`` as a sample."""
    out = []
    for domain in domains:
        examples = with_small_talk(load_examples(domain)[0])
        sits = [situation(e) for e in examples]
        feats, embs = featurize(sits, domain, encoder), embeddings(sits, encoder)
        near = neighbours(embs, embs, [e.category for e in examples], list(range(len(examples))))
        out += [Sample(domain, e, f, n, v) for e, f, n, v in zip(examples, feats, near, embs)]
    return out


def fit_heads(tree: Any, domains: list[Domain], *, epsilon: float = 0.15, seed: int = 0,
              encoder: Encoder | None = None, own_prototypes: bool | None = None,
              exclude: AbstractSet[str] = frozenset(), threshold_range: tuple[float, float] | None = None) -> FitReport:
    """Fit every head of ``tree``'s prompts on the calibration data of ``domains`` (one: the domain's own
    heads; several: a cross-domain prior, whose KNOWNO uses each domain's task texts only)."""
    from ..runtime.session import Session

    encoder = CachedEncoder(encoder or default_encoder())
    data = [s for s in samples(domains, encoder) if s.example.id not in exclude]
    own = len(domains) == 1  # a domain's own heads also see its labelled neighbours; the prior cannot
    for s in data:
        s.features = np.concatenate([s.scalars, s.near]) if own else s.scalars
    session = Session(tree, domains[0], NoLLM(), calibration=None)
    scorer = Scorer(session)
    hashes = "+".join([*(data_hash(_folder(d) / "calibration.yaml") for d in domains), data_hash(SMALL_TALK)])
    heads = HeadSet(encoder.name, [d.name for d in domains], hashes, date.today().isoformat(),
                    feature_names(own), seed=seed)
    report = FitReport(heads)
    for target in targets(session):
        if target.kind == "yes_no":
            rows = [s for s in data if scorer.usable(target, s.example) and target.label(s.example) is not None]
            y = np.array([bool(target.label(s.example)) for s in rows])
            if len(rows) < 6 or len(set(y)) < 2:
                report.warnings.append(_missing(target.prompt, rows, y))
                continue
            x = _features(rows)
            oof = cross_fit(x, y, "scalars", seed=seed)
            heads.nodes[target.prompt] = _node_head(x, y, oof, threshold_range or THRESHOLD_RANGE)
            report.oof[target.prompt] = {s.example.id: float(p) for s, p in zip(rows, oof)}
        else:
            fitted = _knowno(data, encoder, epsilon, seed, own if own_prototypes is None else own_prototypes,
                             report.warnings)
            if fitted:
                heads.knowno[target.prompt] = fitted
    if own:
        heads.shortlist = shortlist_size(domains[0], [s for s in data if not s.example.id.startswith(SMALL_TALK_ID)])
    return report


def shortlist_size(domain: Domain, data: list[Sample]) -> dict[str, Any]:
    """The retrieval's k for ``domain``: the smallest whose recall on the calibration requests that name their
    task is at least :data:`~engine.runtime.retrieval.RECALL` (the ranking fits nothing on them)."""
    from ..runtime.retrieval import fit_k

    requests = [(s.example.user, situation(s.example).previous, str(true_option(s.example))) for s in data
                if true_option(s.example) not in (None, NONE) and true_option(s.example) in domain.tasks]
    k, recall, n = fit_k(domain, requests)
    return {"k": k, "recall": recall, "n": n}


def _missing(prompt: str, rows: list[Sample], y: np.ndarray) -> str:
    """Why the yes/no node ``prompt`` got no head: too few examples, or examples of one answer only."""
    if len(rows) < 6:
        return f"{prompt}: only {len(rows)} calibration examples say its answer (6 needed): no head fitted, " \
               f"the cross-domain prior or the model decides it"
    answer = "yes" if bool(y[0]) else "no"
    return f"{prompt}: every one of its {len(rows)} calibration examples answers {answer}: no head fitted " \
           f"(add examples whose answer is {'no' if answer == 'yes' else 'yes'}); the cross-domain prior or " \
           f"the model decides it"


def _folder(domain: Domain) -> Path:
    """The folder of a domain loaded from a file (a domain's calibration data lives beside it)."""
    assert domain.path is not None, f"domain {domain.name} was not loaded from a file"
    return domain.path.parent


def _features(rows: list[Sample]) -> np.ndarray:
    """The heads' inputs of ``rows``, one row each (``fit_heads`` sets them before any fitting)."""
    assert all(s.features is not None for s in rows)
    return np.stack([s.features for s in rows])  # type: ignore[misc]  # narrowed by the assert above


def _node_head(x: np.ndarray, y: np.ndarray, oof: np.ndarray, bounds: tuple[float, float]) -> NodeHead:
    scored = list(zip(oof.tolist(), y.tolist()))
    tau = min(bounds[1], max(bounds[0], stats.fit_threshold(scored)))
    area, interval = stats.auc(scored), stats.bootstrap_auc(scored)
    return NodeHead(fit(x, y, "scalars", DEFAULT_C), round(tau, 6), len(y),
                    None if area is None else round(area, 4),
                    None if interval is None else (round(interval[0], 4), round(interval[1], 4)),
                    interval is not None and interval[0] > 0.5, round(stats.accuracy(scored, tau), 4))


def _task_model(train: list[Sample], encoder: Encoder, own: bool) -> TaskModel:
    """The none-head, beta and (for a domain's own model) the prototypes, from ``train`` only."""
    y_none = np.array([true_option(s.example) == NONE for s in train])
    none = fit(_features(train), y_none, "scalars", DEFAULT_C)
    protos: dict[str, np.ndarray] = {}
    if own:
        d = train[0].domain
        texts = domain_texts(d, encoder)
        tasked = [s for s in train if true_option(s.example) not in (None, NONE)]
        protos = prototypes(texts.task_ids, texts.tasks, [str(true_option(s.example)) for s in tasked],
                            np.stack([s.embedding for s in tasked]) if tasked else np.zeros((0, encoder.dim)))
    model = TaskModel(none, 20.0, protos)
    sims, truth = [], []
    for s in train:
        task = true_option(s.example)
        if task in (None, NONE):
            continue
        texts = domain_texts(s.domain, encoder)
        p = np.stack([model.prototypes.get(t, texts.tasks[i]) for i, t in enumerate(texts.task_ids)])
        sims.append(p @ s.embedding)
        truth.append(texts.task_ids.index(task))
    model.beta = _beta(sims, truth)
    return model


def _beta(sims: list[np.ndarray], truth: list[int]) -> float:
    """fit_beta over requests of possibly different domains (task lists of different lengths)."""
    by_size: dict[int, list[int]] = {}
    for i, row in enumerate(sims):
        by_size.setdefault(len(row), []).append(i)
    if len(by_size) <= 1:
        return fit_beta(np.array(sims), np.array(truth)) if sims else 20.0
    from .knowno import BETAS

    def total(beta: float) -> float:
        return sum(float(np.log(max(1e-12, softmax(beta * sims[i])[truth[i]]))) for i in range(len(sims)))

    return max(BETAS, key=total)


def _knowno(data: list[Sample], encoder: Encoder, epsilon: float, seed: int, own: bool,
            warnings: list[str]) -> KnownoHead | None:
    # KNOWNO's coverage and q-hat are the domain's own requests' (small talk would make both look better)
    rows = [s for s in data if true_option(s.example) is not None and not s.example.id.startswith(SMALL_TALK_ID)]
    if not any(true_option(s.example) == NONE for s in rows):
        # no request of the domain means none of its tasks: its 'none of these' learns from the small talk
        rows += [s for s in data if s.example.id.startswith(SMALL_TALK_ID) and true_option(s.example) == NONE]
        warnings.append("no calibration example's answer is 'none of these' (an infeasible or fallback request "
                        "without a task): KNOWNO's 'none of these' is fitted on the shipped small talk only, and "
                        "its coverage counts those messages too; add infeasible examples")
    if not any(true_option(s.example) not in (None, NONE) for s in rows) or len(rows) < 10:
        warnings.append(f"KNOWNO: only {sum(true_option(s.example) not in (None, NONE) for s in rows)} calibration "
                        f"examples name their task ({len(rows)} usable, 10 needed): no KNOWNO model fitted, "
                        f"the cross-domain prior decides")
        return None
    is_none = np.array([true_option(s.example) == NONE for s in rows])
    oof: list[tuple[dict, str | None, str | None]] = []  # (probs, true option, category)
    for test in folds(is_none, 5, seed):
        held = set(test.tolist())
        train = [rows[i] for i in range(len(rows)) if i not in held]
        if len({true_option(s.example) == NONE for s in train}) < 2:
            continue
        models: dict[str, TaskModel] = {}
        for i in test:
            s = rows[i]
            same = [t for t in train if t.domain is s.domain] if own else train
            key = s.domain.name
            if key not in models:
                models[key] = _task_model(same or train, encoder, own)
            texts = domain_texts(s.domain, encoder)
            probs = models[key].probs(s.features, s.embedding, texts.task_ids, texts.tasks)
            truth = true_option(s.example)
            oof.append((probs, None if truth == NONE else truth, s.example.category))
    scores = [conformal.nonconformity(p, t) for p, t, _ in oof]
    qhat = conformal.quantile(scores, epsilon)
    order = np.random.default_rng(seed).permutation(len(oof))
    cut = len(oof) - round(len(oof) * HELD_OUT)
    fit_part, test_part = [oof[i] for i in order[:cut]], [oof[i] for i in order[cut:]]
    held_qhat = conformal.quantile([conformal.nonconformity(p, t) for p, t, _ in fit_part], epsilon)
    sets = [(conformal.prediction_set(p, held_qhat), t, c) for p, t, c in test_part]
    n = max(1, len(sets))
    clear = [s for s, _, c in sets if c == "clear"]
    final = _task_model(rows if not own else [r for r in rows if r.domain is rows[0].domain], encoder, own)
    return KnownoHead(final, round(qhat, 6), len(rows),
                      coverage=round(sum(t in s for s, t, _ in sets) / n, 4),
                      set_size=round(sum(len(s) for s, _, _ in sets) / n, 4),
                      clear_set_size=round(sum(len(s) for s in clear) / max(1, len(clear)), 4),
                      help_rate=round(sum(len(s) > 1 for s, _, _ in sets) / n, 4))


class _Refuse(NoLLM):
    """Measuring the tree with heads only: the LLM is never asked (a call ends the turn as an error)."""

    scorers = "auto"


def heads_alone(domain: str) -> Calibration:
    """A model calibration that found no signal on any check, so that a session decides with the heads and
    templates alone and asks the model to write nothing: what the offline default does with SmolLM2."""
    node = NodeFit(0.5, 10, 0.5, (0.3, 0.7), False, "-")
    return Calibration("heads alone", domain, 0.15, "-", "-", {"ambiguity": node, "known_task": node})


def tree_accuracy(tree: Any, domain: Domain, *, k: int = FOLDS, seed: int = 0,
                  threshold_range: tuple[float, float] | None = None,
                  encoder: Encoder | None = None, misses: list | None = None) -> dict[str, Any]:
    """The tree itself on the domain's calibration examples, each decided by heads fitted without its fold
    (and without the LLM, which writes nothing either, as on the offline default): the share whose reply has
    the example's category (and, for a clear request, runs its task; for a change, proposes a plan that
    checks; for an ambiguous one, offers the tasks it ``fits``). Answers to a proposal are left out (their
    plan is not in the example)."""
    from ..evaluation.evaluate import not_offered
    from ..evaluation.fit_llm import load_examples as _load
    from ..runtime.session import Session

    encoder = CachedEncoder(encoder or default_encoder())
    examples = with_small_talk(_load(domain)[0])  # the small talk always trains, never is measured
    usable = [e for e in examples if e.category and "user_agrees" not in e.labels and
              not e.id.startswith(SMALL_TALK_ID)]
    rng = np.random.default_rng(seed)
    order = rng.permutation(len(usable))
    parts = [order[i::k] for i in range(k)]
    embedded = encoder.embed([e.user for e in examples])
    hits: dict[str, list[bool]] = {}
    for part in parts:
        held = {usable[i].id for i in part}
        heads = fit_heads(tree, [domain], seed=seed, encoder=encoder, exclude=held,
                          threshold_range=threshold_range).heads
        keep = [j for j, e in enumerate(examples) if e.id not in held]
        bank = (embedded[keep], [examples[j].category for j in keep])
        for i in part:
            example = usable[i]
            with Session(tree, domain, _Refuse(), calibration=heads_alone(domain.name), heads=heads) as session:
                session.scorers.use_bank(*bank)
                session.situate(example.history)
                reply = session.send(example.user)
            right = reply.category == example.category and (example.category != "clear" or
                                                            reply.task == example.task) and \
                (example.category != "modification" or bool(reply.proposal) and not reply.proposal_problems) \
                and not not_offered(reply.text, example.fits, domain)
            hits.setdefault(example.category, []).append(right)
            if not right and misses is not None:
                misses.append((example.id, example.user, example.category, reply.category, reply.text[:90]))
    every = [h for v in hits.values() for h in v]
    return {"accuracy": round(sum(every) / max(1, len(every)), 4), "n": len(every),
            "by_category": {c: f"{sum(v)}/{len(v)}" for c, v in sorted(hits.items())}}
