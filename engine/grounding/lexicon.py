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
        self.name_words = self.task_words | self.item_words  # a word said as one of these is never a slip of another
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
        self.heads: dict[str, list[str]] = {}  # a task phrase's head word -> the tasks (``parse._leftovers``)
        for p in self.task_phrases:
            self.heads.setdefault(p.head, []).append(p.ref)
        # An index of the task phrases by their content words, so that ``find_tasks`` matches only the phrases
        # a message may name: ``similarity`` is above 0 only for the same word, a word of the same first letter
        # within two letters of its length, or one of the same sound key (``_heard_as``).
        self._using: dict[str, list[int]] = {}  # content word -> indices in task_phrases, in order
        for k, p in enumerate(self.task_phrases):
            for w in dict.fromkeys(p.content):
                self._using.setdefault(w, []).append(k)
        self._by_letter: dict[tuple[str, int], list[str]] = {}  # (first letter, length) -> content words
        self._by_sound: dict[str, list[str]] = {}  # sound key -> content words of 5+ letters
        for w in self._using:
            self._by_letter.setdefault((w[:1], len(w)), []).append(w)
            if len(w) >= 5:
                self._by_sound.setdefault(sound(w), []).append(w)
        item_words: dict[str, set[str]] = {}
        for p in self.item_phrases:
            item_words.setdefault(p.ref, set()).update(p.content)
        # each task's own words: its names' and those of the items it chooses among (the first word of one
        # of its values' names), which tell two equally good slips apart (``find_tasks``)
        self.own_words: dict[str, set[str]] = {task.id: {w for p in _task_phrases(task) for w in p.content} |
                                               {w for i in task.param_items for w in item_words.get(i, ())}
                                               for task in domain.tasks.values()}
        self._heard: dict[str, tuple[str, ...]] = {}  # said word -> the content words it may be (memo)
        self.unknown_words: dict[str, bool] = {}  # word -> ``unknown_word`` (memo)

    def _heard_as(self, said: str) -> tuple[str, ...]:
        """The task phrases' content words that ``similarity(said, word)`` scores above 0 (every score above
        0 is at least 0.8)."""
        found = self._heard.get(said)
        if found is None:
            near = [w for n in range(len(said) - 2, len(said) + 3) for w in self._by_letter.get((said[:1], n), ())]
            if len(said) >= 5:
                near += self._by_sound.get(sound(said), ())
            if said in self._using:
                near.append(said)
            found = tuple(w for w in dict.fromkeys(near) if similarity(said, w))
            if len(self._heard) >= 1 << 14:
                self._heard.clear()
            self._heard[said] = found
        return found

    def words_heard(self, stems: list[str]) -> set[str]:
        """The task phrases' content words a message (its stems) may say: those that a stem, or a stem run
        together with the next one, may be heard as (exactly the words ``_match`` finds hits of)."""
        words: set[str] = set()
        for j, said in enumerate(stems):
            words.update(self._heard_as(said))
            if j + 1 < len(stems) and said not in FILLER:
                words.update(self._heard_as(said + stems[j + 1]))
        return words

    def phrases_using(self, words: set[str]) -> list[Phrase]:
        """The task phrases with one of these content words, in their order."""
        return [self.task_phrases[k] for k in sorted({k for w in words for k in self._using[w]})]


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


_STOPS = OPS_WORDS - GLUE  # edit words, which no name spans unless it has them
_QUIET = GLUE | FILLER


class _Said:
    """A message's stems with what ``_match`` reads of them worked out once for every phrase: where a window
    must end (a hard stop; an edit word, unless the phrase has it; "<number> times"), which words are of
    substance, which are unknown, and each content word's hits."""

    def __init__(self, stems: list[str], lex: Lexicon):
        self.stems = stems
        self.hard = [w in HARD_STOPS or _times(stems, j) for j, w in enumerate(stems)]
        self.edit = [w in _STOPS for w in stems]
        self.substance = [w not in _QUIET and w != "," for w in stems]
        self.unknown = [unknown_word(w, lex) for w in stems]
        self.exact = lex.name_words
        self._hits: dict[str, list[tuple[float, int, int]]] = {}
        self._unknown_before = [0]  # how many unknown words come before each position
        for flag in self.unknown:
            self._unknown_before.append(self._unknown_before[-1] + flag)
        self._part: list[int | None] = []  # which run of words between blocks each position is in (None: a block)
        for j in range(len(stems)):
            self._part.append(None if self.hard[j] or self.edit[j] else j if j == 0 or self._part[-1] is None
                              else self._part[-1])

    def noise_near(self, phrase: Phrase) -> bool:
        """Whether a match of ``phrase`` may have an unknown word inside it or next to it through glue words
        (what ``_noise_run`` looks for). A match lies between two words no window spans (a hard stop, an edit
        word): the unknown word would be between the first and the last position a word of the phrase is
        heard at there, or the first word past either end that is no glue word."""
        if any(self.edit[j] and w in phrase.words for j, w in enumerate(self.stems)):
            return True  # an edit word the phrase has: windows may span it
        spans: dict[int, tuple[int, int]] = {}  # part of the message between blocks -> first, last position
        for w in phrase.content:
            for _, lo, hi in self.hits(w):
                part = self._part[lo]
                if part is not None and part == self._part[hi]:
                    first, last = spans.get(part, (lo, hi))
                    spans[part] = (min(first, lo), max(last, hi))
        stems = self.stems
        for first, last in spans.values():
            if self._unknown_before[last + 1] - self._unknown_before[first]:
                return True
            for j, step in ((last + 1, 1), (first - 1, -1)):
                while 0 <= j < len(stems) and stems[j] in GLUE:
                    j += step
                if 0 <= j < len(stems) and self.unknown[j]:
                    return True
        return False

    def hits(self, word: str) -> list[tuple[float, int, int]]:
        """Where the message may say ``word``: (score, first, last position), a word run together with the
        next one scoring 0.9."""
        found = self._hits.get(word)
        if found is None:
            found = []
            stems = self.stems
            for j, said in enumerate(stems):
                # a word of a task's or an item's name said as it is names that, not another it sounds like
                # ("bathroom" is no "bathrobe" where "bathroom" is a word of the catalogue too)
                score = similarity(said, word) if said == word or said not in self.exact else 0.0
                if not score and j + 1 < len(stems) and said not in FILLER:
                    score = 0.9 * (similarity(said + stems[j + 1], word) >= 0.8)
                    if score:
                        found.append((score, j, j + 1))
                        continue
                if score:
                    found.append((score, j, j))
            self._hits[word] = found
        return found


def _match(phrase: Phrase, stems: list[str], lex: Lexicon, said: _Said | None = None) -> _Match | None:
    """The best window of the message for one task phrase (order-free inside the window)."""
    said = said if said is not None and said.stems is stems else _Said(stems, lex)
    hits: dict[int, list[tuple[float, int, int]]] = {}
    for k, word in enumerate(phrase.content):
        heard = said.hits(word)
        if heard:
            hits[k] = heard
    anchors = sorted({j for found in hits.values() for _, lo, hi in found for j in (lo, hi)})
    allowed = set(phrase.words)
    blocked = [hard or edit and stems[j] not in allowed for j, (hard, edit) in enumerate(zip(said.hard, said.edit))]
    substance, unknown = said.substance, said.unknown
    ranked = _ranked(hits)
    best: _Match | None = None
    for a, s in enumerate(anchors):
        checked = s  # every position in [s, checked) is no block
        for e in anchors[a:]:
            if e - s >= len(phrase.words) + 3:
                break
            if any(blocked[j] for j in range(checked, e + 1)):
                break
            checked = e + 1
            found = _assign(hits, s, e, ranked)
            used = {j for _, lo, hi in found.values() for j in range(lo, hi + 1)}
            if not found:
                continue
            extras = [j for j in range(s, e + 1) if j not in used and substance[j]]
            missing = len(phrase.content) - len(found)
            total = sum(f[0] for f in found.values()) - 0.15 * len(extras)
            candidate = _Match(total / len(phrase.content), tuple(sorted(used)), min(used), max(used) + 1,
                               missing=missing, weight=total)
            if missing:
                candidate = _noisy(phrase, found, stems, lex, candidate, unknown)
            elif any(unknown[j] for j in extras):
                continue  # "tea with mint and milk" is not "tea with milk"
            if best is None or candidate.key() > best.key():
                best = candidate
    return best


def _times(stems: list[str], j: int) -> bool:
    """ "<number> times": an edit word ("three times the ginger"), which no name spans."""
    return stems[j] == "time" and j > 0 and (stems[j - 1].isdigit() or stems[j - 1] in NUMBERS)


def _assign(hits, s: int, e: int, ranked: list[tuple[float, int, int, int]] | None = None
            ) -> dict[int, tuple[float, int, int]]:
    """Give each phrase word its best free position inside the window [s, e] (``ranked``: every hit as
    ``_ranked`` orders them, where worked out already)."""
    options = [o for o in (ranked if ranked is not None else _ranked(hits)) if s <= o[2] and o[3] <= e]
    taken: set[int] = set()
    out: dict[int, tuple[float, int, int]] = {}
    for score, k, lo, hi in options:
        if k not in out and not taken & set(range(lo, hi + 1)):
            out[k] = (score, lo, hi)
            taken |= set(range(lo, hi + 1))
    return out


def _ranked(hits) -> list[tuple[float, int, int, int]]:
    """Every hit as (score, phrase word, first, last position), best first, then leftmost (a stable sort: a
    window's hits keep this order)."""
    return sorted(((score, k, lo, hi) for k, found in hits.items() for score, lo, hi in found),
                  key=lambda o: (-o[0], o[2]))


def _noisy(phrase: Phrase, found: dict, stems: list[str], lex: Lexicon, match: _Match,
           flags: list[bool] | None = None) -> _Match:
    """Accept a name with one or two words garbled by speech-to-text ("pear and danger juice").

    The missing words must be consecutive in the name, and the unknown words next to the match must sound
    like them (or like them followed by the next word). A single surviving word must be distinctive.
    """
    gone = [k for k in range(len(phrase.content)) if k not in found]
    if len(gone) > 2 or gone != list(range(gone[0], gone[-1] + 1)) or not found:
        return match
    if len(found) == 1 and phrase.content[next(iter(found))] not in lex.distinctive:
        return match
    noise = _noise_run(stems, match, lex, flags)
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


def _noise_run(stems: list[str], match: _Match, lex: Lexicon, flags: list[bool] | None = None) -> list[int]:
    """Unknown words inside the match or right next to it (through glue words); ``flags``: which stems are
    unknown, where worked out already."""
    marks = flags if flags is not None else [unknown_word(w, lex) for w in stems]

    def unknown(j: int) -> bool:
        return marks[j]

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
    known = lex.unknown_words
    found = known.get(word)
    if found is None:
        if len(known) >= 1 << 14:
            known.clear()
        found = known[word] = _unknown_word(word, lex)
    return found


def _unknown_word(word: str, lex: Lexicon) -> bool:
    return word.isalpha() and word not in FILLER and word not in OPS_WORDS and word not in lex.item_words \
        and word not in lex.task_words and word not in lex.vocabulary and word not in NUMBERS \
        and word not in WH | NEGATIONS | VAGUE | lex.verbs | lex.names and word not in ORDINALS


def find_tasks(stems: list[str], lex: Lexicon) -> tuple[list[TaskMention], dict[int, tuple], set[str]]:
    """Strong task mentions (non-overlapping, ties kept), their positions, and partly named tasks."""
    best: dict[str, tuple[_Match, Phrase]] = {}
    partial: dict[str, list[set[int]]] = {}
    message = _Said(stems, lex)
    # Phrases that differ only in words the message does not say match alike: matched once. Those words
    # matter only to hear a garbled name (``_noisy``: one or two consecutive words of the name, next to a word
    # the domain does not know), so a phrase that could be so heard is matched on its own.
    hearing_noise = any(message.unknown)
    matched: dict[tuple, tuple[_Match | None, set[int]]] = {}
    spoken = lex.words_heard(stems)
    for phrase in lex.phrases_using(spoken):  # no other phrase has a word heard: ``_match`` finds none of them
        # what ``_match`` reads of a phrase whose words are not heard: how many there are (in all, and of
        # content), and the words heard, in order
        shape: tuple = (len(phrase.words), len(phrase.content), *(w for w in phrase.content if w in spoken))
        if hearing_noise:
            unsaid = [k for k, w in enumerate(phrase.content) if w not in spoken]
            if unsaid and (len(unsaid) == 1 or len(unsaid) == 2 and unsaid[1] == unsaid[0] + 1) and \
                    message.noise_near(phrase):
                shape = phrase.words
        found = matched.get(shape)
        if found is None:
            m = _match(phrase, stems, lex, message)
            found = matched[shape] = (m, {j for j in m.positions if stems[j] not in FILLER} if m else set())
        m, said = found
        if m is None:
            continue
        if m.missing and not m.noisy:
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
    kept = _told_apart(chosen, stems, lex)
    set_aside = {p.ref for _, p in chosen} - {p.ref for _, p in kept}  # a reading the words next to it rule out
    chosen = sorted(kept, key=lambda mp: mp[0].start)
    mentions = [TaskMention(p.ref, round(m.score, 3), m.start, m.end, m.noisy, round(m.heard, 3)) for m, p in chosen]
    positions = {j: (i, p.ref) for i, (m, p) in enumerate(chosen) for j in _span(m, stems)}
    return mentions, positions, _undominated(partial) - {m.task for m in mentions} - set_aside


def _told_apart(chosen: list[tuple[_Match, Phrase]], stems: list[str], lex: Lexicon) -> list[tuple[_Match, Phrase]]:
    """Equally good readings of the same words where a slip was heard (a word one edit from a word of each) told
    apart by the words next to them: those whose task's own words (``Lexicon.own_words``) hold the nearest word of
    substance on either side win, where some but not all do."""
    spans: dict[tuple[int, int], list[int]] = {}
    for k, (m, _) in enumerate(chosen):
        spans.setdefault((m.start, m.end), []).append(k)
    dropped: set[int] = set()
    for (start, end), ks in spans.items():
        if len(ks) < 2 or all(chosen[k][0].score >= 1 for k in ks):
            continue
        near = set()
        for j, step in ((start - 1, -1), (end, 1)):
            while 0 <= j < len(stems) and (stems[j] in GLUE | FILLER or stems[j] == ","):
                j += step
            if 0 <= j < len(stems) and stems[j] not in HARD_STOPS:
                near.add(stems[j])
        fits = [k for k in ks if near & lex.own_words.get(chosen[k][1].ref, set())]
        if fits and len(fits) < len(ks):
            dropped |= set(ks) - set(fits)
    return [c for k, c in enumerate(chosen) if k not in dropped]


def _undominated(partial: dict[str, list[set[int]]]) -> set[str]:
    """The tasks named in part, less those whose every match is only words that another task's match says
    with more ("a chai latte" of the drinks "chai tea latte" and "caffe latte": the chai one, not every
    latte)."""
    owners: dict[frozenset[int], set[str]] = {}  # each set of positions matched -> the tasks that match it
    for task, sets in partial.items():
        for said in sets:
            owners.setdefault(frozenset(said), set()).add(task)
    wider: dict[frozenset[int], set[str]] = {}  # -> the tasks with a match that says more (a proper superset)
    for positions in owners:
        wider[positions] = {t for more, tasks in owners.items() if positions < more for t in tasks}
    return {task for task, sets in partial.items()
            if not all(wider[frozenset(said)] - {task} for said in sets)}


def _span(m: _Match, stems: list[str]) -> list[int]:
    """The positions a mention explains: its words and the glue between them."""
    return [j for j in range(m.start, m.end) if j in m.positions or stems[j] in GLUE | FILLER or stems[j] == ","]
