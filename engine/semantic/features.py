"""Features of a message in its situation: domain-free numbers from grounding and a sentence encoder.

Each feature means the same in every domain (how similar the message is to the best-matching task text,
how many known items it names, whether it reads as a "yes"...), so a head fitted on one domain's data can
serve another (the cross-domain prior). Measured on the shipped calibration data, these ~30 numbers beat
the raw 256-dimensional embedding as head inputs (held-out AUC, docs/results.md): with tens of examples
per node, the embedding's dimensions overfit, while its similarities to the task texts generalise.
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass

import numpy as np

from ..domain import Domain, Task
from ..grounding import decide, ground, lexicon, stem, tokenize
from ..grounding.decide import lacking
from ..grounding.lexicon import unknown_word
from ..grounding.words import AUX_QUESTION, DETERMINERS, FILLER, GLUE, TALK, WH, is_vague
from .encoder import Encoder
from .intent import read_intent

DECISIONS = ("clear", "modification", "infeasible", "ambiguous")
# Words of conversation rather than of a request (greetings, thanks, apologies): domain-free grammar.
SOCIAL = {"thanks", "thank", "hello", "hi", "hey", "sorry", "bye", "goodbye", "cheers", "morning", "evening",
          "night", "how", "doing", "nice", "meet", "like", "love", "time", "built", "made", "name", "who"}
NEIGHBOURS = ("near_clear", "near_ambiguous", "near_modification", "near_infeasible", "near_fallback")
SCALARS = ("sim_best", "sim_margin", "sim_top3", "sim_previous", "tasks_named", "task_heads", "task_partial",
           "items_named", "changes", "quantities", "unknown", "stray", "doubts", "option", "offered",
           *(f"decides_{d}" for d in DECISIONS), "abstains", "question", "vague", "catalogue_share", "length",
           "intent_accept", "intent_reject", "intent_change", "accept_words", "reject_words", "change_words",
           "accept_share", "items_outside_task", "talk", "social", "about_you",
           *(f"reads_as_{d}" for d in DECISIONS), "unknown_nouns", "lacking")


def task_text(task: Task) -> str:
    """What a task is called and does, as one sentence for the encoder."""
    return " ".join([task.title, task.description, *task.aliases, *task.param_items]).replace("_", " ")


class DomainTexts:
    """A domain's task embeddings and catalogue words, computed once per domain and encoder."""

    def __init__(self, domain: Domain, encoder: Encoder):
        self.task_ids = list(domain.tasks)
        self.tasks = encoder.embed([task_text(t) for t in domain.tasks.values()])
        self.task_items = {t.id: _task_items(t, domain) for t in domain.tasks.values()}
        lex = lexicon(domain)
        self.catalogue = (lex.item_words | lex.task_words | lex.vocabulary) - GLUE - FILLER


def _task_items(task: Task, domain: Domain) -> set[str]:
    """Every item a task's steps name."""
    return {str(a) for step in task.steps for a in step.args if str(a) in domain.items}


_TEXTS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def domain_texts(domain: Domain, encoder: Encoder) -> DomainTexts:
    """The domain's texts for ``encoder``, computed on first use."""
    key = _TEXTS.setdefault(domain, {})
    if encoder.name not in key:
        key[encoder.name] = DomainTexts(domain, encoder)
    return key[encoder.name]


@dataclass(frozen=True)
class Situation:
    """A user's message and the robot's message just before it (None at the start)."""

    text: str
    previous: str | None = None


def scalars(situation: Situation, domain: Domain, embedding: np.ndarray, previous: np.ndarray | None,
            texts: DomainTexts) -> list[float]:
    """The domain-free numbers of :data:`SCALARS`, in that order."""
    g = ground(situation.text, domain, previous=situation.previous)
    decision = decide(g, domain)
    reading = decision or decide(g, domain, lenient=True)
    sims = np.sort(texts.tasks @ embedding)[::-1] if len(texts.task_ids) else np.zeros(1)
    second = sims[1] if len(sims) > 1 else 0.0
    toks = tokenize(situation.text)
    words = [t for t in toks if t.isalpha()]
    content = [stem(t) for t in words if t not in GLUE and t not in FILLER]
    names = bool(g.tasks or g.items or g.changes)
    intent = read_intent(situation.text, names)

    def count(n: int) -> float:
        return min(n, 3) / 3

    best = texts.task_ids[int(np.argmax(texts.tasks @ embedding))] if texts.task_ids else None
    outside = [i for i in g.items if best and i not in texts.task_items[best]]
    question = situation.text.strip().endswith("?") or bool(toks and (toks[0] in WH or toks[0] in AUX_QUESTION))
    return [float(sims[0]), float(sims[0] - second), float(sims[:3].mean()),
            float(previous @ embedding) if previous is not None else 0.0,
            count(len({m.task for m in g.tasks})), count(len(g.heads)), count(len(g.partial)), count(len(g.items)),
            count(len(g.changes)), count(len(g.quantities)), count(len(g.unknown)), count(len(g.stray)),
            count(len(g.doubts)), float(g.option is not None), float(bool(g.offered)),
            *(float(decision is not None and decision.category == d) for d in DECISIONS), float(decision is None),
            float(question), count(sum(is_vague(toks, k) for k in range(len(toks)))),
            (sum(c in texts.catalogue for c in content) / len(content)) if content else 0.0,
            math.log1p(len(words)) / 3, *intent.features(), count(len(outside)),
            count(sum(t in TALK for t in words)), count(sum(t in SOCIAL for t in words)),
            count(sum(t in ("you", "your", "yourself") for t in words)),
            *(float(reading is not None and reading.category == d) for d in DECISIONS),
            count(len(unknown_nouns(toks, domain))), count(len(lacking(g, domain)))]


def unknown_nouns(toks: list[str], domain: Domain) -> list[str]:
    """Words the domain cannot place right after a determiner ("the dog", "my work shirts", "this croissant",
    one known or unknown word between): things named that the catalogue lacks, or words of a need ("my
    stomach"). Evidence for the heads, never a decision on its own."""
    lex = lexicon(domain)
    out = []
    for i, word in enumerate(toks):
        if word not in DETERMINERS:
            continue
        for k in (i + 1, i + 2):
            if k < len(toks) and toks[k].isalpha() and unknown_word(stem(toks[k]), lex):
                out.append(toks[k])
                break
    return out


def featurize(situations: list[Situation], domain: Domain, encoder: Encoder) -> np.ndarray:
    """The :data:`SCALARS` of each situation, one row each."""
    texts = domain_texts(domain, encoder)
    emb = encoder.embed([s.text for s in situations])
    prev_texts = [s.previous for s in situations if s.previous]
    prev = dict(zip(prev_texts, encoder.embed(prev_texts))) if prev_texts else {}
    rows = [scalars(s, domain, e, prev.get(s.previous) if s.previous else None, texts)
            for s, e in zip(situations, emb)]
    return np.array(rows, dtype=np.float64).reshape(len(situations), len(SCALARS))


def embeddings(situations: list[Situation], encoder: Encoder) -> np.ndarray:
    """The messages' sentence embeddings (for KNOWNO by similarity)."""
    return encoder.embed([s.text for s in situations])


def neighbours(embedded: np.ndarray, bank: np.ndarray, bank_categories: list[str | None],
               exclude: list[int | None] | None = None) -> np.ndarray:
    """For each message, its highest cosine similarity to the labelled examples of each category in
    :data:`NEIGHBOURS` (``exclude[i]``: a bank row to leave out, the message itself when it is in the bank)."""
    out = np.zeros((len(embedded), len(NEIGHBOURS)))
    if not len(bank) or not len(embedded):
        return out
    sims = embedded @ bank.T
    for i, skip in enumerate(exclude or [None] * len(embedded)):
        if skip is not None:
            sims[i, skip] = -1.0
    for k, name in enumerate(NEIGHBOURS):
        cols = [j for j, c in enumerate(bank_categories) if c == name.removeprefix("near_")]
        if cols:
            out[:, k] = sims[:, cols].max(axis=1)
    return out


def feature_names(with_neighbours: bool) -> list[str]:
    """The inputs of a head: the scalars, and for a domain's own heads its labelled neighbours."""
    return [*SCALARS, *(NEIGHBOURS if with_neighbours else ())]
