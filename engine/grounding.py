"""Catalogue grounding: parse a request against the domain's own names, with no LLM call.

``ground(text, domain)`` finds the known tasks named (tolerant of word order, plurals, typos and
speech-to-text slips), items, quantities, edit words, references to offered options and requested things
the domain lacks. ``decide(grounding, domain)`` turns that into a decision -- clear, modification (with
its :class:`~engine.edit.Edit`), infeasible (with a reason) or ambiguous (with candidates) -- or ``None``
whenever the parse is unsure, so that the LLM nodes decide instead.

Every content word comes from the domain; only grammatical words (articles, prepositions, numbers...)
are written here.
"""

from __future__ import annotations

import json
import re
import unicodedata
import weakref
from dataclasses import asdict, dataclass, field
from difflib import SequenceMatcher
from functools import lru_cache
from math import ceil
from typing import Any

from .domain import Domain, Task, resolve_item_ref
from .edit import ALL, Edit

# --------------------------------------------------------------------------------------------------
# Grammatical words (no domain words here)

GLUE = {"a", "an", "the", "and", "with", "of", "on", "in", "or", "my", "me", "to", "for", "some", "your"}
DETERMINERS = {"a", "an", "the", "some", "any", "my", "our", "your", "this", "that", "these", "those", "more"}
FILLER = {
    "please", "pls", "plz", "thanks", "thank", "thx", "cheers", "hi", "hello", "hey", "ok", "okay", "so", "well",
    "um", "uhm", "uh", "er", "erm", "hmm", "oh", "ah", "yes", "yeah", "yep", "sure", "right", "now", "today",
    "tonight", "then", "also", "too", "again", "just", "really", "actually", "maybe", "perhaps", "quickly", "soon",
    "kindly", "i", "you", "we", "it", "its", "me", "us", "myself", "can", "could", "would", "will", "shall",
    "should", "may", "might", "do", "does", "be", "is", "am", "are", "was", "been", "have", "has", "had", "get",
    "got", "give", "make", "want", "like", "love", "need", "fancy", "prefer", "wish", "take", "order", "go",
    "going", "let", "think", "great", "good", "nice", "lovely", "perfect", "fine", "wonderful", "awesome",
    "tasty", "delicious", "quick", "mood", "feel", "feeling", "for", "to", "of", "in", "on", "at", "by", "from",
    "there", "here", "one", "ones", "up", "top", "side", "added", "well", "as", "bit", "little", "portion",
    "serving", "piece", "lot", "lots", "time", "kind", "if", "mind", "much", "very", "robot", "exactly",
    "fetch", "bring", "prepare", "grab", "ready", "whenever", "possible", "once",
} | DETERMINERS
REQUEST_VERBS = {"make", "want", "have", "get", "give", "bring", "fetch", "prepare", "do", "fix", "order",
                 "need", "grab", "fancy"}
DOING_VERBS = {"make", "bring", "fetch", "prepare", "do", "fix", "get", "grab"}
WH = {"what", "which", "how", "why", "when", "where", "who", "whose"}
AUX_QUESTION = {"do", "does", "did", "is", "are", "was", "were", "has", "have", "am"}
NEGATIONS = {"not", "never", "nothing", "none", "cancel", "stop", "nevermind", "nope"}
TALK = {"tell", "say", "sing", "explain", "show", "teach", "remind", "ask", "talk", "speak", "describe", "chat",
        "joke", "weather", "story"}
VAGUE = {"something", "anything", "whatever", "everything", "stuff", "thing", "things", "surprise", "usual",
         "recommend", "suggest", "best", "favourite", "favorite", "else", "somewhat", "sort"}
ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7,
            "eighth": 8, "ninth": 9, "tenth": 10, "last": -1, "latter": -1, "former": 1}
UNITS = ["zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven",
         "twelve", "thirteen", "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen", "twenty"]
NUMBERS = {w: n for n, w in enumerate(UNITS)} | {"thirty": 30, "forty": 40, "fifty": 50, "sixty": 60,
                                                 "seventy": 70, "eighty": 80, "ninety": 90, "dozen": 12,
                                                 "couple": 2, "pair": 2}
MULTIPLIERS = {"hundred": 100, "thousand": 1000}
# Edit words, longest first; the value is the operation (see _slot_changes).
OPS = {("hold", "the"): "remove", ("leave", "out"): "remove", ("instead", "of"): "instead",
       ("rather", "than"): "instead", ("twice", "the"): "double", ("half", "the"): "half",
       ("topped", "with"): "add", ("without",): "remove", ("no",): "remove", ("hold",): "remove",
       ("minus",): "remove", ("skip",): "remove", ("except",): "remove", ("with",): "add", ("add",): "add",
       ("plus",): "add", ("extra",): "more", ("more",): "more", ("double",): "double", ("twice",): "double",
       ("triple",): "triple", ("half",): "half", ("swap",): "swap", ("replace",): "swap", ("change",): "swap",
       ("exchange",): "swap", ("substitute",): "substitute", ("plain",): "plain", ("only",): "only"}
FACTORS = {"double": 2.0, "triple": 3.0, "half": 0.5, "more": 2.0}
SWAP_LINKS = {"for", "with", "to", "by", "into"}
HARD_STOPS = {".", "?", "!", ";"}
_CONTRACTIONS = ((r"\bcan't\b", "can not"), (r"\bwon't\b", "will not"), (r"n't\b", " not"), (r"'d\b", " would"),
                 (r"'ll\b", " will"), (r"'m\b", " am"), (r"'re\b", " are"), (r"'ve\b", " have"), (r"'s\b", ""))
_TOKEN = re.compile(r"[a-z]+|\d+(?:\.\d+)?(?:st|nd|rd|th)?|[,.;:!?]")
STRONG = 0.8


# --------------------------------------------------------------------------------------------------
# Words


def tokenize(text: str) -> list[str]:
    """Lower-case words, numbers and sentence punctuation; accents, hyphens and ``&`` normalised."""
    text = unicodedata.normalize("NFKD", str(text)).encode("ascii", "ignore").decode().lower()
    text = text.replace("&", " and ").replace("\u2019", "'")
    for pattern, replacement in _CONTRACTIONS:
        text = re.sub(pattern, replacement, text)
    return _TOKEN.findall(text)


def stem(word: str) -> str:
    """A crude singular: ``parties`` -> ``party``, ``boxes`` -> ``box``, ``glasses`` -> ``glass``."""
    if len(word) > 3 and word.isalpha() and word.endswith("s") and not word.endswith(("ss", "us", "is")):
        word = word[:-2] if word.endswith(("oes", "ches", "shes", "xes", "sses", "zes")) else word[:-1]
    return word[:-2] + "y" if word.endswith("ie") and len(word) > 3 else word


_SOUNDS = ((r"ph", "f"), (r"sch", "sk"), (r"[cs]h", "X"), (r"th", "0"), (r"wh", "w"), (r"gh", ""), (r"ck", "k"),
           (r"cc(?=[eiy])", "ks"), (r"c(?=[eiy])", "s"), (r"qu?", "k"), (r"c", "k"), (r"x", "ks"), (r"dg", "j"),
           (r"z", "s"), (r"v", "f"), (r"b", "p"), (r"d", "t"), (r"g", "k"))


@lru_cache(maxsize=None)
def sound(word: str) -> str:
    """A rough phonetic key (consonant skeleton), for speech-to-text slips (``danger`` ~ ``ginger``)."""
    for pattern, replacement in _SOUNDS:
        word = re.sub(pattern, replacement, word)
    if not word:
        return ""
    head = "A" if word[0] in "aeiouy" else word[0]
    body = re.sub(r"[aeiouyhw]", "", word[1:])
    return re.sub(r"(.)\1+", r"\1", (head + body).upper())


def distance(a: str, b: str) -> int:
    """Edit distance with adjacent transpositions (optimal string alignment)."""
    prev2, prev = None, list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        row = [i]
        for j, cb in enumerate(b, 1):
            row.append(min(prev[j] + 1, row[j - 1] + 1, prev[j - 1] + (ca != cb)))
            if prev2 is not None and i > 1 and j > 1 and ca == b[j - 2] and a[i - 2] == cb:
                row[j] = min(row[j], prev2[j - 2] + 1)
        prev2, prev = prev, row
    return prev[-1]


@lru_cache(maxsize=1 << 16)
def similarity(said: str, known: str) -> float:
    """How well a (stemmed) word the user said matches a known word: 1 exact, 0.8-0.9 a likely slip, else 0."""
    if said == known:
        return 1.0
    if not (said.isalpha() and known.isalpha()) or said in FILLER or said in NUMBERS or said in OPS_WORDS:
        return 0.0
    longest = max(len(said), len(known))
    if said[0] == known[0]:
        if longest <= 3:
            return 0.8 if known.startswith(said) and len(said) == longest - 1 >= 2 else 0.0
        steps = distance(said, known)
        if steps <= (1 if longest <= 6 else 2):
            return 1.0 - 0.1 * steps
    if min(len(said), len(known)) >= 5 and len(sound(known)) >= 4 and sound(said) == sound(known):
        return 0.85
    return 0.0


OPS_WORDS = {w for key in OPS for w in key if w not in ("the", "of", "than", "out")}


# --------------------------------------------------------------------------------------------------
# The domain's lexicon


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

    def __init__(self, domain: Domain):
        self.task_phrases = [p for task in domain.tasks.values() for p in _task_phrases(task)]
        names = [(item.name.replace("_", " "), item.name) for item in domain.items.values()]
        names += [(s, item.name) for item in domain.items.values() for s in item.synonyms]
        phrases = {(p.words, p.ref): p for text, ref in names if (p := _phrase(text, ref))}
        self.item_phrases = sorted(phrases.values(), key=lambda p: -len(p.words))
        self.item_words = {w for p in self.item_phrases for w in p.content}
        self.task_words = {w for p in self.task_phrases for w in p.content}
        self.verbs = {name.split("_")[0] for name in domain.actions}
        self.verbs |= {tid.split("_")[0] for tid in domain.tasks} - self.item_words
        texts = [domain.title, domain.persona.role, domain.persona.name, *domain.item_kinds.values(),
                 *domain.actions, *(a.description for a in domain.actions.values()),
                 *(i.description for i in domain.items.values()), *(t.description for t in domain.tasks.values())]
        self.vocabulary = {stem(t) for text in texts for t in tokenize(text.replace("_", " "))}
        self.names = {stem(t) for t in tokenize(domain.persona.name)}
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


# --------------------------------------------------------------------------------------------------
# The result


@dataclass(frozen=True)
class TaskMention:
    """A known task named in the message: which, how well (1 exact), and the token span."""

    task: str
    score: float
    start: int
    end: int
    noisy: bool = False


@dataclass(frozen=True)
class Grounding:
    """What a message names, in the domain's terms (``as_dict`` is its plain form for the blackboard).

    Attributes:
        text: the message.
        tasks: known tasks named, best first; two with the same span are equally good readings.
        joined: the word between two named tasks ("or", "and"...), if any.
        heads: tasks whose head word ("juice" of "orange juice") was named without the rest of their name.
        partial: tasks named in part ("the orange one"), for matching against offered options.
        items: items named (outside task names).
        quantities: ``{"value", "of", "ref"}`` for each number attached to a task, item or unknown thing.
        changes: edit operations found (remove, add, scale, swap, with items and counts).
        option: 1-based index of an offered option referred to (-1 = the last), if any.
        offered: the task ids offered by the robot's previous message (or given).
        unknown: ``{"text", "slot", "verb"}`` for each requested thing the domain lacks.
        doubts: why the parse is unsure (any makes ``decide`` abstain).
        stray: words nothing explains (make ``decide`` abstain, except to decline an unknown thing).
    """

    text: str
    tasks: tuple[TaskMention, ...] = ()
    joined: str | None = None
    heads: tuple[str, ...] = ()
    partial: tuple[str, ...] = ()
    items: tuple[str, ...] = ()
    quantities: tuple[dict, ...] = ()
    changes: tuple[dict, ...] = ()
    option: int | None = None
    offered: tuple[str, ...] = ()
    unknown: tuple[dict, ...] = ()
    doubts: tuple[str, ...] = ()
    stray: tuple[str, ...] = ()

    def as_dict(self) -> dict[str, Any]:
        """Plain JSON values (lists, dicts, strings, numbers)."""
        return json.loads(json.dumps(asdict(self)))


@dataclass(frozen=True)
class Decision:
    """What grounding decided: the category and what goes with it."""

    category: str
    task: str | None = None
    edit: Edit | None = None
    candidates: tuple[str, ...] = ()
    reason: str = ""

    def as_dict(self) -> dict[str, Any]:
        return {"category": self.category, "task": self.task, "edit": self.edit.as_dict() if self.edit else None,
                "candidates": list(self.candidates), "reason": self.reason}


# --------------------------------------------------------------------------------------------------
# Finding task names


@dataclass
class _Match:
    score: float
    positions: tuple[int, ...]
    start: int
    end: int
    noisy: bool = False
    missing: int = 0
    weight: float = 0.0  # how many of the message's words it explains (slips count less)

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
            if any(stems[j] in OPS_WORDS - GLUE and stems[j] not in allowed for j in range(s, e + 1)):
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
            elif any(_unknown_word(stems[j], lex) for j in extras):
                continue  # "tea with mint and milk" is not "tea with milk"
            if best is None or candidate.key() > best.key():
                best = candidate
    return best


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
    return _Match(STRONG, used, used[0], used[-1] + 1, noisy=True, missing=len(gone), weight=len(found) + 0.5)


def _noise_run(stems: list[str], match: _Match, lex: Lexicon) -> list[int]:
    """Unknown words inside the match or right next to it (through glue words)."""
    def unknown(j: int) -> bool:
        return _unknown_word(stems[j], lex)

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


def _unknown_word(word: str, lex: Lexicon) -> bool:
    return word.isalpha() and word not in FILLER and word not in OPS_WORDS and word not in lex.item_words \
        and word not in lex.task_words and word not in lex.vocabulary and word not in NUMBERS \
        and word not in WH | NEGATIONS | VAGUE | lex.verbs | lex.names and word not in ORDINALS


def _task_mentions(stems: list[str], lex: Lexicon) -> tuple[list[TaskMention], dict[int, tuple], set[str]]:
    """Strong task mentions (non-overlapping, ties kept), their positions, and partly named tasks."""
    best: dict[str, tuple[_Match, Phrase]] = {}
    partial: set[str] = set()
    for phrase in lex.task_phrases:
        m = _match(phrase, stems, lex)
        if m is None:
            continue
        if m.missing and not m.noisy:
            if any(stems[j] not in FILLER for j in m.positions):
                partial.add(phrase.ref)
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
    mentions = [TaskMention(p.ref, round(m.score, 3), m.start, m.end, m.noisy) for m, p in chosen]
    positions = {j: (i, p.ref) for i, (m, p) in enumerate(chosen) for j in _span(m, stems)}
    return mentions, positions, partial - {m.task for m in mentions}


def _span(m: _Match, stems: list[str]) -> list[int]:
    """The positions a mention explains: its words and the glue between them."""
    return [j for j in range(m.start, m.end) if j in m.positions or stems[j] in GLUE | FILLER or stems[j] == ","]


# --------------------------------------------------------------------------------------------------
# Labelling the rest of the message


@dataclass
class _Label:
    kind: str  # task item qty ref op punct conj verb wh neg vague filler taskword itemword vocab unknown
    value: Any
    start: int
    end: int
    word: str = ""
    used: bool = False


def _label(toks: list[str], stems: list[str], lex: Lexicon, taken: dict[int, tuple]) -> list[_Label]:
    labels: list[_Label] = []
    i = 0
    while i < len(toks):
        if i in taken:
            j = i
            while j < len(toks) and taken.get(j, (None,))[0] == taken[i][0]:
                j += 1
            labels.append(_Label("task", taken[i][1], i, j, toks[i]))
            i = j
            continue
        found = (_item_at(stems, i, lex, taken) or _op_at(toks, i) or _number_at(toks, i)
                 or _reference_at(toks, i) or (_word_kind(toks, stems, i, lex), i + 1))
        kind, value, end = found if len(found) == 3 else (found[0], toks[i], found[1])
        labels.append(_Label(kind, value, i, end, toks[i]))
        i = end
    return labels


def _item_at(stems: list[str], i: int, lex: Lexicon, taken: dict) -> tuple | None:
    best = None
    for p in lex.item_phrases:
        end = i + len(p.words)
        if end > len(stems) or any(j in taken for j in range(i, end)):
            continue
        scores = [similarity(stems[i + k], w) for k, w in enumerate(p.words)]
        if min(scores) >= 0.8 and (best is None or (len(p.words), sum(scores)) > best[0]):
            best = ((len(p.words), sum(scores)), p.ref, end)
    return ("item", best[1], best[2]) if best else None


def _op_at(toks: list[str], i: int) -> tuple | None:
    for key, op in OPS.items():
        if tuple(toks[i:i + len(key)]) == key:
            return "op", op, i + len(key)
    return None


def _number_at(toks: list[str], i: int) -> tuple | None:
    j, value, seen = i, 0, False
    if toks[i] in ("a", "an") and i + 1 < len(toks) and toks[i + 1] in ("dozen", "couple", "pair", *MULTIPLIERS):
        j, value = i + 1, 1
    while j < len(toks):
        word = toks[j]
        if word.isdigit() and not seen:
            value, seen = int(word), True
        elif word in NUMBERS and word not in ("dozen", "couple", "pair"):
            value, seen = value + NUMBERS[word], True
        elif word in ("dozen", "couple", "pair", *MULTIPLIERS) and (seen or value):
            value, seen = max(value, 1) * (NUMBERS.get(word) or MULTIPLIERS[word]), True
        else:
            break
        j += 1
    if not seen:
        return None
    if j < len(toks) and toks[j] == "of" and toks[j - 1] in ("dozen", "couple", "pair"):
        j += 1
    return "qty", value, j


def _reference_at(toks: list[str], i: int) -> tuple | None:
    word, after = toks[i], toks[i + 1] if i + 1 < len(toks) else ""
    if word in ("option", "number", "choice") and (after.isdigit() or after in NUMBERS):
        return "ref", int(after) if after.isdigit() else NUMBERS[after], i + 2
    ordinal = ORDINALS.get(word) or (int(word[:-2]) if re.fullmatch(r"\d+(st|nd|rd|th)", word) else None)
    if ordinal and (i == 0 or toks[i - 1] == "the" or after in ("one", "option", "choice")):
        return "ref", ordinal, i + 2 if after in ("one", "option", "choice") else i + 1
    return None


def _word_kind(toks: list[str], stems: list[str], i: int, lex: Lexicon) -> str:
    word, s = toks[i], stems[i]
    if word in (",", ".", "?", "!", ";", ":"):
        return "punct"
    if word in ("and", "or", "but", "either", "nor"):
        return "conj"
    for kind, words in (("wh", WH), ("neg", NEGATIONS), ("vague", VAGUE), ("talk", TALK)):
        if word in words:
            return kind
    if word in REQUEST_VERBS or s in lex.verbs or (word == "like" and i and toks[i - 1] == "would"):
        return "verb"
    if word in FILLER or word in GLUE or s in lex.names:
        return "filler"
    for kind, words in (("taskword", lex.task_words), ("itemword", lex.item_words), ("vocab", lex.vocabulary)):
        if s in words:
            return kind
    return "unknown"


# --------------------------------------------------------------------------------------------------
# Slots: what follows an edit word or a request verb


MODIFIERS = {"more", "double", "triple", "half"}
CONTENT = {"item", "unknown", "itemword", "taskword", "vocab"}


def _slot(labels: list[_Label], i: int, stop_at: set[str] = frozenset()) -> tuple[list[list[_Label]], int]:
    """The chunks (split at and/or) of the slot starting at label ``i``, and where it ends."""
    chunks: list[list[_Label]] = [[]]
    while i < len(labels):
        lab = labels[i]
        if lab.kind in ("punct", "task", "wh", "neg", "ref") or (lab.kind == "conj" and lab.value == "but") \
                or (lab.kind == "op" and lab.value not in MODIFIERS) or lab.word in stop_at:
            break
        if lab.kind == "conj":
            chunks.append([])
        else:
            chunks[-1].append(lab)
        i += 1
    return [c for c in chunks if c], i


def _chunk(chunk: list[_Label], toks: list[str]) -> dict | None:
    """One thing in a slot: ``{"item"|"unknown", "count", "modifier"}``, or None (or a doubt string)."""
    count = next((lab.value for lab in chunk if lab.kind == "qty"), None)
    modifier = next((lab.value for lab in chunk if lab.kind == "op"), None)
    items = [k for k, lab in enumerate(chunk) if lab.kind == "item"]
    unknown = [k for k, lab in enumerate(chunk) if lab.kind == "unknown"]
    other = [lab for lab in chunk if lab.kind in ("itemword", "taskword", "vocab", "vague", "verb")]
    if unknown:
        first, last = unknown[0], unknown[-1]
        if any(k < last for k in items) or other:
            return {"doubt": "a phrase mixing known and unknown words: " + _text(chunk, toks)}
        last += (last + 1) in items  # an unknown modifier makes the item it modifies unknown
        det = first - 1 if first and chunk[first - 1].word in DETERMINERS else first
        return {"unknown": _text(chunk[first:last + 1], toks), "phrase": _text(chunk[det:last + 1], toks),
                "count": count}
    if other:
        return {"doubt": "a phrase the catalogue does not name: " + _text(chunk, toks)}
    if len(items) > 1:
        return {"doubt": "several items in one phrase: " + _text(chunk, toks)}
    if items:
        return {"item": chunk[items[0]].value, "count": count, "modifier": modifier}
    return {"count": count, "modifier": modifier} if count is not None or modifier else None


def _text(labels: list[_Label], toks: list[str]) -> str:
    return " ".join(toks[labels[0].start:labels[-1].end]) if labels else ""


def _previous(labels: list[_Label], i: int) -> _Label | None:
    return next((labels[k] for k in range(i - 1, -1, -1) if labels[k].kind != "filler"), None)


def _next(labels: list[_Label], i: int) -> _Label | None:
    return next((labels[k] for k in range(i + 1, len(labels)) if labels[k].kind != "filler"), None)


# --------------------------------------------------------------------------------------------------
# Grounding a message


@dataclass
class _Parse:
    toks: list[str]
    labels: list[_Label]
    lex: Lexicon
    limit: int
    changes: list[dict] = field(default_factory=list)
    unknown: list[dict] = field(default_factory=list)
    quantities: list[dict] = field(default_factory=list)
    doubts: list[str] = field(default_factory=list)

    def things(self, chunks: list[list[_Label]]) -> list[dict]:
        """What each chunk names, its words marked as explained (doubts and quantities recorded)."""
        out = []
        for chunk in chunks:
            thing = _chunk(chunk, self.toks)
            for lab in chunk:
                lab.used = True
            if thing and "doubt" in thing:
                self.doubts.append(thing["doubt"])
            elif thing:
                out.append(thing)
                if thing.get("count") is not None and ("item" in thing or "unknown" in thing):
                    self.quantities.append({"value": thing["count"], "of": "item" if "item" in thing else "unknown",
                                            "ref": thing.get("item") or thing["unknown"]})
        return out


def ground(text: str, domain: Domain, offered: list[str] | None = None, previous: str | None = None) -> Grounding:
    """Parse ``text`` against ``domain``. ``offered``: task ids the robot just offered, in order (else they
    are read from ``previous``, the robot's previous message, when it names two or more tasks)."""
    lex = lexicon(domain)
    toks = tokenize(text)
    stems = [stem(t) for t in toks]
    mentions, taken, partial = _task_mentions(stems, lex)
    parse = _Parse(toks, _label(toks, stems, lex, taken), lex, domain.limits.max_quantity)
    if _is_question(toks):
        parse.doubts.append("a question")
    _edit_words(parse)
    _counts(parse, mentions, lex)
    _request_frames(parse)
    heads, stray = _leftovers(parse, mentions)
    labels = parse.labels
    if offered is None and previous:
        named = list(dict.fromkeys(m.task for m in ground(previous, domain, offered=[]).tasks))
        offered = named if len(named) >= 2 else []
    option = next((lab.value for lab in labels if lab.kind == "ref"), None)
    content = [lab for lab in labels if lab.kind not in ("filler", "punct")]
    if option is None and offered and len(content) == 1 and content[0].kind == "qty":
        option, stray = content[0].value, [s for s in stray if s != content[0].word]
    return Grounding(
        text=text, tasks=tuple(mentions), joined=_joined(labels, mentions), heads=tuple(heads),
        partial=tuple(sorted(partial)), items=tuple(dict.fromkeys(lab.value for lab in labels if lab.kind == "item")),
        quantities=tuple(parse.quantities), changes=tuple(parse.changes), option=option,
        offered=tuple(offered or ()), unknown=tuple(parse.unknown), doubts=tuple(dict.fromkeys(parse.doubts)),
        stray=tuple(stray))


def _is_question(toks: list[str]) -> bool:
    words = [t for t in toks if t not in FILLER - AUX_QUESTION - {"can", "could", "would", "will"} and t != ","]
    if not words:
        return False
    if words[0] in WH:
        return True
    return words[0] in AUX_QUESTION and len(words) > 1 and words[1] in {"you", "we", "i", "it", "there", "the", "a",
                                                                        "an", "any", "this", "that", "they"}


def _edit_words(parse: _Parse) -> None:
    labels = parse.labels
    for i, lab in enumerate(labels):
        if lab.used:
            continue
        op = lab.value if lab.kind == "op" else None
        if lab.kind == "conj" and lab.value in ("and", "plus") and (p := _previous(labels, i)) and p.kind == "task":
            op = "add"
        if lab.kind == "neg" and lab.word == "not" and (n := _next(labels, i)) and n.kind in ("item", "verb"):
            op = "remove"
        if op is None:
            continue
        lab.used = True
        if op == "plain":
            parse.doubts.append("'plain' does not say which items to leave out")
        elif op == "only":
            if not ((n := _next(labels, i)) and n.kind == "task"):
                parse.doubts.append("'only' keeps some items without saying what goes")
        elif op in ("swap", "substitute"):
            _swap(parse, i, op)
        elif op == "instead":
            _instead(parse, i)
        else:
            before = _previous(labels, i)
            count = before.value if before and before.kind == "qty" and not before.used else None
            if count is not None:
                before.used = True
            chunks, _ = _slot(labels, i + 1)
            _apply(parse, op, parse.things(chunks), count, i)


def _apply(parse: _Parse, op: str, things: list[dict], count: int | None, at: int) -> None:
    """Record the changes of one edit word over the things in its slot."""
    if not things:
        if op in ("double", "triple", "half"):
            parse.changes.append({"op": "scale", "item": ALL, "factor": FACTORS[op]})
        elif op in ("remove", "more") and parse.labels[at].word in ("no", "without", "more", "extra"):
            parse.doubts.append(f"'{parse.labels[at].word}' without a known item after it")
        return
    for thing in things:
        if "unknown" in thing:
            if op == "remove":
                parse.doubts.append(f"leaving out something not in the catalogue: {thing['unknown']}")
            else:
                parse.unknown.append({"text": thing["unknown"], "slot": "edit", "verb": None})
            continue
        if "item" not in thing:
            continue
        how = thing.get("modifier") or op
        amount = thing.get("count") if thing.get("count") is not None else count
        if how == "remove":
            parse.changes.append({"op": "remove", "item": thing["item"]})
        elif how in ("double", "triple", "half"):
            parse.changes.append({"op": "scale", "item": thing["item"], "factor": FACTORS[how]})
        else:
            parse.changes.append({"op": "more" if how == "more" else "add", "item": thing["item"], "count": amount})


def _swap(parse: _Parse, i: int, op: str) -> None:
    labels = parse.labels
    first, j = _slot(labels, i + 1, SWAP_LINKS)
    link = labels[j].word if j < len(labels) else None
    second, _ = _slot(labels, j + 1) if link in SWAP_LINKS else ([], j)
    if j < len(labels) and link in SWAP_LINKS:
        labels[j].used = True
    if not second and len(first) == 2:
        first, second = first[:1], first[1:]
    old, new = parse.things(first), parse.things(second)
    if op == "substitute" and link == "for":
        old, new = new, old
    _pair(parse, old, new)


def _instead(parse: _Parse, i: int) -> None:
    labels = parse.labels
    k = i - 1
    while k >= 0 and labels[k].kind not in ("punct", "task", "conj") and \
            not (labels[k].kind == "op" and labels[k].value not in MODIFIERS):
        k -= 1
    new = parse.things([[lab for lab in labels[k + 1:i] if lab.kind != "filler"]])
    old = parse.things(_slot(labels, i + 1)[0])
    names = {t.get("item") for t in new}
    parse.changes[:] = [c for c in parse.changes if not (c["op"] == "add" and c["item"] in names)]
    _pair(parse, old, new)


def _pair(parse: _Parse, old: list[dict], new: list[dict]) -> None:
    if len(old) != 1 or len(new) != 1 or "item" not in old[0]:
        parse.doubts.append("a swap without one known item on each side")
        return
    if "unknown" in new[0]:
        parse.unknown.append({"text": new[0]["unknown"], "slot": "edit", "verb": None})
    elif "item" in new[0]:
        parse.changes.append({"op": "swap", "old": old[0]["item"], "new": new[0]["item"]})


def _counts(parse: _Parse, mentions: list[TaskMention], lex: Lexicon) -> None:
    """Numbers before a task ("two juices"), an item or an unknown thing, and "for two"."""
    labels = parse.labels
    for i, lab in enumerate(labels):
        if lab.kind != "qty" or lab.used:
            continue
        target = direct = _next(labels, i)
        if i and labels[i - 1].word == "for" and mentions:  # "tea for two"
            target = next(lab for lab in labels if lab.kind == "task")
        if target is None or target.kind not in ("task", "item", "unknown"):
            continue
        lab.used = True
        if target.kind == "task":
            words = tuple(stem(t) for t in parse.toks[target.start:target.end] if t not in GLUE)
            if target is direct and 1 < lab.value <= parse.limit and any(p.content == words for p in lex.item_phrases):
                parse.doubts.append("a number before a name of both a task and an item")
            parse.quantities.append({"value": lab.value, "of": "task", "ref": target.value})
            if lab.value != 1:
                parse.changes.append({"op": "scale", "item": ALL, "factor": float(lab.value)})
        else:
            ref = target.value if target.kind == "item" else target.word
            parse.quantities.append({"value": lab.value, "of": target.kind, "ref": ref})


def _request_frames(parse: _Parse) -> None:
    """Unknown things asked for: "make me a kite", "mow the lawn", "a kite please"."""
    labels = parse.labels
    start = next((k for k, lab in enumerate(labels) if lab.kind != "filler"), None)
    for i, lab in enumerate(labels):
        if lab.used or lab.kind not in ("verb", "unknown"):
            continue
        nxt = labels[i + 1] if i + 1 < len(labels) else None
        if lab.kind == "unknown":
            opening = i == start and nxt is not None and nxt.word in DETERMINERS | {"me", "us"}
            bare = i == start and any(labels[k].word in DETERMINERS for k in range(i)) or \
                i == start and nxt is not None and nxt.word == "please"
            if not (opening or bare):
                continue
            verb, first = (lab.word, i + 1) if opening else ("make", i - (i > 0 and labels[i - 1].word in DETERMINERS))
        else:
            verb, first = (lab.word if lab.word in DOING_VERBS or stem(lab.word) in parse.lex.verbs else "make"), i + 1
        while first < len(labels) and labels[first].word in ("me", "us", "you", "myself"):
            first += 1
        if first < len(labels) and labels[first].word == "to":
            continue
        chunks, end = _slot(labels, first)
        if chunks and end < len(labels) and labels[end].kind == "task" and labels[end].start == chunks[0][-1].end:
            continue  # "a vegan latte": a modifier of a task, not a thing asked for
        lab.used = True
        chunk = chunks[:1]
        thing = _chunk(chunk[0], parse.toks) if chunk else None
        if thing and "unknown" in thing:
            parse.things(chunk)
            parse.unknown.append({"text": thing["unknown"], "slot": "request", "verb": verb,
                                  "phrase": thing["phrase"]})


def _leftovers(parse: _Parse, mentions: list[TaskMention]) -> tuple[list[str], list[str]]:
    """Items inside or after a task name become additions; head words give candidates; the rest is stray."""
    labels, lex = parse.labels, parse.lex
    heads: dict[str, list[str]] = {}
    for p in lex.task_phrases:
        heads.setdefault(p.head, []).append(p.ref)
    stray, named = [], []
    for i, lab in enumerate(labels):
        if lab.used or lab.kind in ("filler", "punct", "conj", "task", "verb", "op", "ref"):
            continue
        after = labels[i + 1] if i + 1 < len(labels) else None
        if lab.kind in ("wh",):
            parse.doubts.append("a question")
        elif lab.kind in ("neg", "vague", "talk"):
            parse.doubts.append(f"'{lab.word}'")
        elif lab.kind == "item" and any(m.start < lab.start < m.end for m in mentions):
            parse.changes.append({"op": "add", "item": lab.value, "count": None})
        elif lab.kind == "item" and mentions and _listed(labels, i):  # "..., two cups"
            count = labels[i - 1].value if labels[i - 1].kind == "qty" else None
            parse.changes.append({"op": "add", "item": lab.value, "count": count})
        elif lab.kind in ("item", "unknown", "itemword") and after is not None and after.kind == "task":
            parse.doubts.append(f"'{lab.word}' before a task name changes it")
        elif lab.kind in ("item", "taskword") and not mentions:
            named.append(stem(lab.word) if lab.kind == "taskword" else _head_of(parse, lab))
        else:
            stray.append(lab.word)
    candidates = [tid for word in named for tid in heads.get(word, ())]
    if named and all(word in heads for word in named):
        return list(dict.fromkeys(candidates)), stray
    return [], stray


def _listed(labels: list[_Label], i: int) -> bool:
    """Whether the item at ``i`` follows a comma (past its number and article)."""
    k = i - 1
    while k > 0 and labels[k].kind in ("qty", "filler"):
        k -= 1
    return k >= 0 and labels[k].word == ","


def _head_of(parse: _Parse, lab: _Label) -> str:
    return stem(parse.toks[lab.end - 1])


def _joined(labels: list[_Label], mentions: list[TaskMention]) -> str | None:
    spans = sorted({(m.start, m.end) for m in mentions})
    if len(spans) < 2:
        return None
    between = [lab.word for lab in labels if spans[0][1] <= lab.start < spans[1][0] and lab.kind in ("conj", "op")]
    return between[-1] if between else ","


# --------------------------------------------------------------------------------------------------
# Deciding


def decide(grounding: Grounding, domain: Domain) -> Decision | None:
    """The category grounding is sure of, or None (the LLM nodes decide)."""
    g = grounding
    if g.doubts:
        return None
    over = _over_limit(g, domain)
    if over:
        return Decision("infeasible", reason=over)
    if g.unknown:
        u = g.unknown[0]
        reason = (f"I don't have {u['text']}" if u["slot"] == "edit"
                  else f"I don't know how to {u['verb']} {u.get('phrase') or u['text']}")
        return Decision("infeasible", reason=reason)
    if g.stray:
        return None
    tasks = list(dict.fromkeys(m.task for m in g.tasks))
    if g.option is not None:
        index = g.option - 1 if g.option > 0 else len(g.offered) + g.option
        if not 0 <= index < len(g.offered) or (tasks and tasks != [g.offered[index]]):
            return None
        tasks = [g.offered[index]]
    elif g.offered and not tasks:
        tasks = [t for t in g.offered if t in set(g.partial) | set(g.heads)]
        if len(tasks) > 1:
            return None if g.changes else Decision("ambiguous", candidates=tuple(tasks))
    if len(tasks) > 1:
        same = len({(m.start, m.end) for m in g.tasks}) == 1
        if (same or g.joined in ("or", "either")) and not g.changes:
            return Decision("ambiguous", candidates=tuple(tasks))
        return None
    if tasks:
        edit = _edit(tasks[0], g.changes, domain)
        if edit is None:
            return None
        if edit.is_empty:
            return Decision("clear", tasks[0])
        bound = _edit_over_bounds(edit, domain)
        if bound:
            return Decision("infeasible", tasks[0], edit, reason=bound)
        return Decision("modification", tasks[0], edit)
    if len(g.heads) > 1 and not g.changes and not g.quantities:
        return Decision("ambiguous", candidates=tuple(g.heads))
    return None


def _too_many(value: float, limit: int) -> str:
    return f"{value:g} is more than the {limit} I can make at once"


def _over_limit(g: Grounding, domain: Domain) -> str | None:
    for q in g.quantities:
        if q["value"] > domain.limits.max_quantity:
            return _too_many(q["value"], domain.limits.max_quantity)
        if q["of"] == "item" and q["value"] > (bound := _item_bound(q["ref"], domain)):
            return _too_many(q["value"], bound)
    return None


def _item_bound(item: str, domain: Domain) -> int:
    """The most of ``item`` one call of any action makes or uses (``limits.max_quantity`` if none says)."""
    bounds = []
    for action in domain.actions.values():
        params = {p.name: p for p in action.params}
        for key, quantity in (*action.consumes.items(), *action.produces.items()):
            param = params.get(quantity[1:]) if isinstance(quantity, str) else None
            if param is None or param.max is None:
                continue
            ref = params.get(key[1:]) if key.startswith("$") and not key.startswith("${") else None
            if key == item or (ref is not None and _allows(ref, domain.items[item].kind, item)):
                bounds.append(param.max)
    return max(bounds, default=domain.limits.max_quantity)


def _allows(param, kind: str | None, item: str) -> bool:
    return (item in param.one_of) if param.one_of else (not param.kinds or kind in param.kinds)


def _task_amounts(task: Task, domain: Domain) -> dict[str, int]:
    """How much of each item the task's steps use or make (the largest single amount)."""
    amounts: dict[str, int] = {}
    for step in task.steps:
        consumes, produces = domain.actions[step.action].bind(step.args)
        for item, amount in (*consumes.items(), *produces.items()):
            amounts[item] = max(amounts.get(item, 0), amount)
    return amounts


def _edit(task_id: str, changes: tuple[dict, ...], domain: Domain) -> Edit | None:
    """The edit of ``task_id`` the changes ask for, or None when one makes no sense for that task."""
    present = _task_amounts(domain.tasks[task_id], domain)
    remove, add, swap, scale, counts = [], [], [], {}, {}
    for c in changes:
        op, item = c["op"], c.get("item")
        if op == "remove" and item in present:
            remove.append(item)
        elif op == "swap" and c["old"] in present and c["new"] != c["old"]:
            swap.append((c["old"], c["new"]))
        elif op == "scale" and (item == ALL or item in present):
            scale[item] = c["factor"]
        elif op in ("add", "more") and item in present:
            if c["count"] is not None:
                counts[item] = c["count"] + (present[item] if op == "more" else 0)
            elif op == "more":
                scale[item] = 2.0
        elif op in ("add", "more") and item in domain.items:
            add.append(item)
            if c["count"] and c["count"] > 1:
                counts[item] = c["count"]
        else:
            return None
    return Edit(task_id, tuple(dict.fromkeys(remove)), tuple(dict.fromkeys(add)), tuple(swap), scale, counts)


def _edit_over_bounds(edit: Edit, domain: Domain) -> str | None:
    """A step of the edited task whose number would pass its parameter's bound ("triple ginger")."""
    for step in domain.tasks[edit.base_task].steps:
        action = domain.actions[step.action]
        values = {p.name: a for p, a in zip(action.params, step.args)}
        params = {p.name: p for p in action.params}
        for key, quantity in (*action.consumes.items(), *action.produces.items()):
            if not (isinstance(quantity, str) and params[quantity[1:]].max is not None):
                continue
            item, param = resolve_item_ref(key, values), params[quantity[1:]]
            wanted = edit.set.get(item)
            if wanted is None and item in edit.scale:
                wanted = ceil(values[param.name] * edit.scale[item])
            if wanted is not None and wanted > param.max:
                return _too_many(wanted, param.max)
    return None
