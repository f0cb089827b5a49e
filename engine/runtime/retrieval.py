"""Retrieval before decision: the k known tasks a message most likely means.

Every node that shows the catalogue or options to a model, KNOWNO and the offers work on this shortlist, so
a prompt's size and the option letters are bounded whatever the catalogue's size. Tasks are ranked by the
bundled sentence encoder's cosine similarity of the message to each task's text, raised for the tasks
grounding finds named (in full, then in part), the tasks the robot's previous message offered (an answer is
read against them first) and the tasks that use the items named; shared words break ties, and rank alone
where the semantic layer is not installed (the trace says so). ``k`` is fitted by ``bt-action calibrate``
(the smallest k whose recall on the calibration requests is at least :data:`RECALL`) and stored with the
heads; a catalogue of at most :data:`WHOLE` tasks is shown whole, in its own order.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

from ..domain import Domain

LISTED = 12  # the most task titles a reply lists; beyond that it offers the shortlist and says how to see more
WHOLE = LISTED  # a catalogue this small is shown whole: its prompt is short and every task stays an option
DEFAULT_K = 12  # a larger domain with no fitted k (no heads of its own)
MIN_K = 4  # a fitted k is never smaller: an offer of four has them to choose from
MAX_K = 25  # option letters run A..Z: at most 25 tasks and "none of these"
RECALL = 0.99  # the recall k is fitted for
CLOSEST = 4  # the tasks whose steps a plan-writing prompt shows (``domain.closest``) where the shortlist is cut
OPTION_LETTERS = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"

# How much each piece of grounding raises a task above its similarity (a cosine, about 0.2 to 0.9); chosen
# for recall on the shipped domains' calibration requests (recall at 4: 0.98 to 0.99 on each).
NAMED, IN_PART, OFFERED, PER_ITEM, PER_WORD = 2.0, 0.3, 0.3, 0.3, 0.02


def option_labels(count: int) -> list[str]:
    """The letters of ``count`` options, ``A`` onwards: bounded and never two that differ only in case."""
    if not 0 <= count <= len(OPTION_LETTERS):
        raise ValueError(f"{count} options cannot be labelled A..Z: shortlist the tasks first (at most {MAX_K} "
                         f"and 'none of these')")
    return list(OPTION_LETTERS[:count])


@dataclass(frozen=True)
class Retrieved:
    """The shortlist of one message: task ids (likeliest first, or the catalogue's order when it is every
    task), the k asked for, how many tasks the catalogue has, and how they were ranked."""

    tasks: tuple[str, ...]
    k: int
    total: int
    source: str

    @property
    def whole(self) -> bool:
        """Whether the shortlist is the whole catalogue."""
        return len(self.tasks) == self.total


def bounded_k(k: int | None) -> int:
    """``k`` (or the default) within MIN_K..MAX_K."""
    return max(MIN_K, min(MAX_K, k or DEFAULT_K))


def retrieve(domain: Domain, text: str, previous: str | None = None, k: int | None = None) -> Retrieved:
    """The ``k`` tasks ``text`` most likely means (``previous``: the robot's message before it)."""
    k = bounded_k(k)
    if len(domain.tasks) <= max(k, WHOLE):
        return Retrieved(tuple(domain.tasks), k, len(domain.tasks), "every task")
    ranked, source = rank(domain, text, previous)
    return Retrieved(tuple(ranked[:k]), k, len(domain.tasks), source)


def rank(domain: Domain, text: str, previous: str | None = None) -> tuple[list[str], str]:
    """Every task id, likeliest first, and how they were ranked."""
    from ..grounding import ground
    from ..grounding.words import overlap_words

    g = ground(text, domain, previous=previous)
    ids = list(domain.tasks)
    score = dict.fromkeys(ids, 0.0)
    similarity, source = _similarities(domain, text)
    for task, value in similarity.items():
        score[task] += value
    for mention in g.tasks:
        score[mention.task] += NAMED * mention.score
    for task in {*g.partial, *g.heads}:
        if task in score:
            score[task] += IN_PART
    for task in g.offered:
        if task in score:
            score[task] += OFFERED
    named_items = set(g.items)
    said = overlap_words(text)
    for task_id, (names, uses) in _task_words(domain).items():
        score[task_id] += PER_ITEM * min(len(uses & named_items), 3) + PER_WORD * len(said & names)
    order = {t: i for i, t in enumerate(ids)}
    return sorted(ids, key=lambda t: (-score[t], order[t])), source


_WORDS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _task_words(domain: Domain) -> dict[str, tuple[set[str], set[str]]]:
    """Each task's name words (title and aliases) and the items it uses (its steps' arguments and the items its
    parameters allow), computed once per domain."""
    if domain not in _WORDS:
        from ..grounding.words import overlap_words

        _WORDS[domain] = {t.id: (overlap_words(" ".join([t.title, *t.aliases])),
                                 {str(a) for step in t.steps for a in step.args} | set(t.param_items))
                          for t in domain.tasks.values()}
    return _WORDS[domain]


def _similarities(domain: Domain, text: str) -> tuple[dict[str, float], str]:
    """Cosine similarity of the message to each task's text, or nothing where the semantic layer is missing."""
    try:
        from ..semantic.encoder import default_encoder
        from ..semantic.features import domain_texts
    except ImportError:  # pragma: no cover - ./setup.sh installs the semantic extra
        return {}, "shared words and grounding (the semantic layer is not installed)"
    encoder = default_encoder()
    texts = domain_texts(domain, encoder)
    sims = texts.tasks @ encoder.embed([text])[0]
    return {t: float(s) for t, s in zip(texts.task_ids, sims)}, "encoder similarity and grounding"


def fit_k(domain: Domain, requests: list[tuple[str, str | None, str]], recall: float = RECALL
          ) -> tuple[int, float, int]:
    """The smallest k whose recall (the meant task among the first k) on ``requests`` -- (text, robot's
    message before it, the task meant) -- is at least ``recall``: (k, its recall, how many requests). Nothing
    in the ranking is fitted on these requests, so the recall is an out-of-sample figure."""
    ranks = []
    for text, previous, task in requests:
        ranked, _ = rank(domain, text, previous)
        ranks.append(ranked.index(task) + 1 if task in ranked else len(ranked) + 1)
    if not ranks:
        return DEFAULT_K, 0.0, 0
    for k in range(1, len(domain.tasks) + 1):
        share = sum(r <= k for r in ranks) / len(ranks)
        if share >= recall:
            return k, round(share, 4), len(ranks)
    return len(domain.tasks), round(sum(r <= len(domain.tasks) for r in ranks) / len(ranks), 4), len(ranks)
