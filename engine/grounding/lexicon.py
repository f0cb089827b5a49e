"""The domain's names as phrases, and finding the known tasks a message names (order-free within a
window, tolerant of plurals, typos and speech-to-text slips)."""

from __future__ import annotations

import re
import weakref
from dataclasses import dataclass
from difflib import SequenceMatcher

from ..domain import Domain, Task
from .words import (
    FILLER, GLUE, HARD_STOPS, MEASURE_UNITS, NEGATIONS, NUMBERS, OPS_WORDS, ORDINALS, STRONG, VAGUE, WH, similarity,
    sound, stem, tokenize)


@dataclass(frozen=True)
class Phrase:
    """A name of a task or an item, as stems: all ``words`` in order, and the ``content`` words."""

    ref: str
    words: tuple[str, ...]
    content: tuple[str, ...]
    head: str


def _phrase(text: str, ref: str) -> Phrase | None:
    words = tuple(stem(t) for t in tokenize(text) if t[0].isalnum())
    content = tuple(w for w in words if w not in GLUE)
    if not content:
        return None
    cut = next((i for i, w in enumerate(words) if i and w in ("with", "on", "in")), len(words))
    head = next((w for w in reversed(words[:cut]) if w not in GLUE), content[-1])
    return Phrase(ref, words, content, head)


class Lexicon:
    """Every name in a domain, as phrases, and the words they use."""

    def items_starting(self, word: str) -> list[Phrase]:
        """The item phrases whose first word ``word`` may be (``similarity`` above 0 needs the same first
        letter or, for words of five letters or more, the same sound), longest first."""
        found = self._by_start.get(word[:1], [])
        if len(word) >= 5:
            extra = [p for p in self._by_start.get("~" + sound(word), ()) if p not in found]
            if extra:
                found = sorted([*found, *extra], key=lambda p: -len(p.words))
        return found

    def __init__(self, domain: Domain):
        self.task_phrases = [p for task in domain.tasks.values() for p in _task_phrases(task)]
        names = [(item.name.replace("_", " "), item.name) for item in domain.items.values()]
        names += [(s, item.name) for item in domain.items.values() for s in item.synonyms]
        phrases = {(p.words, p.ref): p for text, ref in names if (p := _phrase(text, ref))}
        self.item_phrases = sorted(phrases.values(), key=lambda p: -len(p.words))
        self.item_words = {w for p in self.item_phrases for w in p.content}
        self.task_words = {w for p in self.task_phrases for w in p.content}
        self._by_start: dict[str, list[Phrase]] = {}  # item phrases by what their first word could be heard as
        for p in self.item_phrases:
            keys = {p.words[0][:1]} | ({"~" + sound(p.words[0])} if len(p.words[0]) >= 5 else set())
            for key in keys:
                self._by_start.setdefault(key, []).append(p)
        self.long_names: dict[str, list[str]] = {}  # name words of 7+ letters, by first letter (``rejoined``)
        for w in sorted(self.task_words | self.item_words):
            if len(w) >= 7 and w.isalpha():
                self.long_names.setdefault(w[0], []).append(w)
        self.item_openers: dict[str, set[str]] = {}  # a word that begins a longer item name -> its next words
        for p in self.item_phrases:
            for w, after in zip(p.words, p.words[1:]):
                self.item_openers.setdefault(w, set()).add(after)
        self.action_nouns = {stem(w) for name in domain.actions for w in name.split("_")[1:]} - self.item_words
        self.units = MEASURE_UNITS | {stem(p.unit) for a in domain.actions.values() for p in a.params
                                      if p.unit}  # "100 bar": a measure, not a count
        self.verbs = {name.split("_")[0] for name in domain.actions}
        self.verbs |= {tid.split("_")[0] for tid in domain.tasks} - self.item_words
        texts = [domain.title, domain.persona.role, domain.persona.name, *domain.item_kinds.values(),
                 *domain.actions, *(a.description for a in domain.actions.values()),
                 *(i.description for i in domain.items.values()), *(t.description for t in domain.tasks.values())]
        self.vocabulary = {stem(t) for text in texts for t in tokenize(text.replace("_", " "))}
        self.names = {stem(t) for t in tokenize(domain.persona.name)}
        # Words for a kind of thing rather than a thing ("snack"): a request naming only these is vague.
        self.vague = {stem(t) for text in domain.vague_words for t in tokenize(text) if t.isalpha()} - GLUE - FILLER
        owners: dict[str, set[str]] = {}
        for p in self.task_phrases:
            for w in p.content:
                owners.setdefault(w, set()).add(p.ref)
        self.distinctive = {w for w, refs in owners.items() if len(refs) == 1}


def _task_phrases(task: Task) -> list[Phrase]:
    texts = [task.id.replace("_", " "), *re.split(r"[()]", task.title), *task.aliases]
    unique = {p.words: p for text in texts if (p := _phrase(text, task.id))}
    return list(unique.values())


_LEXICONS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def lexicon(domain: Domain) -> Lexicon:
    """The (cached) lexicon of a domain."""
    if domain not in _LEXICONS:
        _LEXICONS[domain] = Lexicon(domain)
    return _LEXICONS[domain]


@dataclass(frozen=True)
class TaskMention:
    """A known task named in the message: which, how well (1 exact), and the token span."""

    task: str
    score: float
    start: int
    end: int
    noisy: bool = False
    heard: float = 1.0  # the share of the name's words heard as said (a noisy mention guessed the rest)


@dataclass
class _Match:
    score: float
    positions: tuple[int, ...]
    start: int
    end: int
    noisy: bool = False
    missing: int = 0
    weight: float = 0.0  # how many of the message's words it explains (slips count less)
    heard: float = 1.0  # the share of the name's words heard as said

    def key(self) -> tuple:
        return self.score >= STRONG - 1e-9, round(self.weight, 6), self.score, -(self.end - self.start)


def _match(phrase: Phrase, stems: list[str], lex: Lexicon) -> _Match | None:
    """The best window of the message for one task phrase (order-free inside the window)."""
    hits: dict[int, list[tuple[float, int, int]]] = {}
    for k, word in enumerate(phrase.content):
        for j, said in enumerate(stems):
            score = similarity(said, word)
            if not score and j + 1 < len(stems) and said not in FILLER:
                score = 0.9 * (similarity(said + stems[j + 1], word) >= 0.8)
                if score:
                    hits.setdefault(k, []).append((score, j, j + 1))
                    continue
            if score:
                hits.setdefault(k, []).append((score, j, j))
    anchors = sorted({j for found in hits.values() for _, lo, hi in found for j in (lo, hi)})
    allowed = set(phrase.words)
    best: _Match | None = None
    for a, s in enumerate(anchors):
        for e in anchors[a:]:
            if e - s >= len(phrase.words) + 3 or any(stems[j] in HARD_STOPS for j in range(s, e + 1)):
                break
            if any(stems[j] in OPS_WORDS - GLUE and stems[j] not in allowed or _times(stems, j)
                   for j in range(s, e + 1)):
                break
            found = _assign(hits, s, e)
            used = {j for _, lo, hi in found.values() for j in range(lo, hi + 1)}
            if not found:
                continue
            extras = [j for j in range(s, e + 1) if j not in used and stems[j] not in GLUE | FILLER
                      and stems[j] != ","]
            missing = len(phrase.content) - len(found)
            total = sum(f[0] for f in found.values()) - 0.15 * len(extras)
            candidate = _Match(total / len(phrase.content), tuple(sorted(used)), min(used), max(used) + 1,
                               missing=missing, weight=total)
            if missing:
                candidate = _noisy(phrase, found, stems, lex, candidate)
            elif any(unknown_word(stems[j], lex) for j in extras):
                continue  # "tea with mint and milk" is not "tea with milk"
            if best is None or candidate.key() > best.key():
                best = candidate
    return best


def _times(stems: list[str], j: int) -> bool:
    """ "<number> times": an edit word ("three times the ginger"), which no name spans."""
    return stems[j] == "time" and j > 0 and (stems[j - 1].isdigit() or stems[j - 1] in NUMBERS)


def _assign(hits, s: int, e: int) -> dict[int, tuple[float, int, int]]:
    """Give each phrase word its best free position inside the window [s, e]."""
    options = sorted(((score, k, lo, hi) for k, found in hits.items() for score, lo, hi in found
                      if s <= lo and hi <= e), key=lambda o: (-o[0], o[2]))
    taken: set[int] = set()
    out: dict[int, tuple[float, int, int]] = {}
    for score, k, lo, hi in options:
        if k not in out and not taken & set(range(lo, hi + 1)):
            out[k] = (score, lo, hi)
            taken |= set(range(lo, hi + 1))
    return out


def _noisy(phrase: Phrase, found: dict, stems: list[str], lex: Lexicon, match: _Match) -> _Match:
    """Accept a name with one or two words garbled by speech-to-text ("pear and danger juice").

    The missing words must be consecutive in the name, and the unknown words next to the match must sound
    like them (or like them followed by the next word). A single surviving word must be distinctive.
    """
    gone = [k for k in range(len(phrase.content)) if k not in found]
    if len(gone) > 2 or gone != list(range(gone[0], gone[-1] + 1)) or not found:
        return match
    if len(found) == 1 and phrase.content[next(iter(found))] not in lex.distinctive:
        return match
    noise = _noise_run(stems, match, lex)
    if not noise:
        return match
    said = sound("".join(stems[j] for j in noise))
    targets = ["".join(phrase.content[k] for k in gone)]
    if gone[-1] + 1 < len(phrase.content):
        targets.append(targets[0] + phrase.content[gone[-1] + 1])
    if max(SequenceMatcher(None, said, sound(t)).ratio() for t in targets) < 0.75:
        return match
    used = tuple(sorted(set(match.positions) | set(noise)))
    return _Match(STRONG, used, used[0], used[-1] + 1, noisy=True, missing=len(gone), weight=len(found) + 0.5,
                  heard=len(found) / len(phrase.content))


def _noise_run(stems: list[str], match: _Match, lex: Lexicon) -> list[int]:
    """Unknown words inside the match or right next to it (through glue words)."""
    def unknown(j: int) -> bool:
        return unknown_word(stems[j], lex)

    inside = [j for j in range(match.start, match.end) if j not in match.positions and unknown(j)]
    if inside:
        return inside
    for step, edge in ((1, match.end), (-1, match.start - 1)):
        j = edge
        while 0 <= j < len(stems) and stems[j] in GLUE:
            j += step
        run = []
        while 0 <= j < len(stems) and unknown(j):
            run.append(j)
            j += step
        if run:
            return sorted(run)
    return []


def unknown_word(word: str, lex: Lexicon) -> bool:
    """Whether a (stemmed) word is none of the domain's words nor a grammatical one."""
    return word.isalpha() and word not in FILLER and word not in OPS_WORDS and word not in lex.item_words \
        and word not in lex.task_words and word not in lex.vocabulary and word not in NUMBERS \
        and word not in WH | NEGATIONS | VAGUE | lex.verbs | lex.names and word not in ORDINALS


def find_tasks(stems: list[str], lex: Lexicon) -> tuple[list[TaskMention], dict[int, tuple], set[str]]:
    """Strong task mentions (non-overlapping, ties kept), their positions, and partly named tasks."""
    best: dict[str, tuple[_Match, Phrase]] = {}
    partial: dict[str, list[set[int]]] = {}
    for phrase in lex.task_phrases:
        m = _match(phrase, stems, lex)
        if m is None:
            continue
        if m.missing and not m.noisy:
            said = {j for j in m.positions if stems[j] not in FILLER}
            if said:
                partial.setdefault(phrase.ref, []).append(said)
            continue
        old = best.get(phrase.ref)
        if old is None or m.key() > old[0].key():
            best[phrase.ref] = (m, phrase)
    ranked = sorted(((m, p) for m, p in best.values() if m.key()[0]), key=lambda mp: mp[0].key(), reverse=True)
    chosen: list[tuple[_Match, Phrase]] = []
    for m, p in ranked:
        clash = [c for c in chosen if set(c[0].positions) & set(m.positions)]
        if not clash:
            chosen.append((m, p))
        elif all(c[0].key() == m.key() and (c[0].start, c[0].end) == (m.start, m.end) for c in clash):
            chosen.append((m, p))  # an equally good reading of the same words
    chosen.sort(key=lambda mp: mp[0].start)
    mentions = [TaskMention(p.ref, round(m.score, 3), m.start, m.end, m.noisy, round(m.heard, 3)) for m, p in chosen]
    positions = {j: (i, p.ref) for i, (m, p) in enumerate(chosen) for j in _span(m, stems)}
    return mentions, positions, _undominated(partial) - {m.task for m in mentions}


def _undominated(partial: dict[str, list[set[int]]]) -> set[str]:
    """The tasks named in part, less those whose every match is only words that another task's match says
    with more ("a chai latte" of the drinks "chai tea latte" and "caffe latte": the chai one, not every
    latte)."""
    matches = [(task, said) for task, sets in partial.items() for said in sets]
    return {task for task, sets in partial.items()
            if not all(any(other != task and said < more for other, more in matches) for said in sets)}


def _span(m: _Match, stems: list[str]) -> list[int]:
    """The positions a mention explains: its words and the glue between them."""
    return [j for j in range(m.start, m.end) if j in m.positions or stems[j] in GLUE | FILLER or stems[j] == ","]
