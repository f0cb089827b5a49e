"""``ground``: what a message names, in the domain's terms."""

from __future__ import annotations

import json
import re
import weakref
from collections import OrderedDict
from dataclasses import asdict, dataclass, field
from typing import Any

from ..domain import Domain
from ..domain.edit import ALL
from .labels import (FRACTION, ITEM_WORDS, MODIFIERS, NO_NUMBER, Label, label_words, next_label, previous_label,
                     read_chunk, read_slot, unknown_head)
from .lexicon import Lexicon, TaskMention, find_tasks, lexicon
from .values import name_words, param_numbers, value_words
from .words import (HARD_STOPS, ARTICLES, AS_IS, AUX_QUESTION, CHATTER, COUNT_UNITS, DETERMINERS, DOING_VERBS, EXPLICIT_ADD, FACTORS, FILLER,
                    GLUE, LOCATING, NUMBERS, PUNCT, REQUEST_VERBS, SOCIAL, SUBJECTS, SWAP_LINKS, WH, distance, stem, tokenize)


@dataclass(frozen=True)
class Grounding:
    """What a message names, in the domain's terms (``as_dict`` is its plain form for the blackboard).

    Attributes:
        text: the message.
        tasks: known tasks named, in order; two with the same span are equally good readings.
        joined: the word between two named tasks ("or", "and"...), if any.
        heads: tasks whose head word ("juice" of "orange juice") was named without the rest of their name.
        partial: tasks named in part ("the orange one"), for matching against offered options.
        items: items named (outside task names).
        quantities: ``{"value", "of", "ref", "text"}`` for each number attached to a task, item or unknown
            thing (``text``: its words as said).
        changes: edit operations found (remove, add, scale, swap, with items and counts).
        option: 1-based index of an offered option referred to (-1 = the last), if any.
        offered: the task ids offered by the robot's previous message (or given).
        unknown: ``{"text", "slot", "verb"}`` (requests also ``"phrase"``) for each thing asked for that
            the domain lacks.
        doubts: why the parse is unsure (any makes ``decide`` abstain).
        stray: words nothing explains (make ``decide`` abstain, except to decline an unknown thing).
        places: ``(token index, item)`` of each item named, in order (where the composer binds an action).
        words: the message's words as parsed (a name heard apart joined, a compound read as its head), which
            the token indices of ``tasks`` and ``places`` count.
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
    places: tuple[tuple[int, str], ...] = ()
    words: tuple[str, ...] = ()

    def as_dict(self) -> dict[str, Any]:
        """Plain JSON values (lists, dicts, strings, numbers)."""
        return json.loads(json.dumps(asdict(self)))


@dataclass
class _Parse:
    """The message being grounded and what has been found so far."""

    toks: list[str]
    labels: list[Label]
    lex: Lexicon
    limit: int
    changes: list[dict] = field(default_factory=list)
    unknown: list[dict] = field(default_factory=list)
    quantities: list[dict] = field(default_factory=list)
    doubts: list[str] = field(default_factory=list)

    def things(self, chunks: list[list[Label]], asked: bool = False) -> list[dict]:
        """What each chunk names, its words marked as explained (doubts and quantities recorded); ``asked``:
        the chunks are things asked for, so a phrase ending on an unknown word names an unknown thing."""
        out = []
        for chunk in chunks:
            thing = asked_thing(chunk, self.toks, self.lex) if asked else read_chunk(chunk, self.toks)
            for lab in chunk:
                lab.used = True
            if thing and "doubt" in thing:
                self.doubts.append(thing["doubt"])
            elif thing:
                out.append(thing)
                if thing.get("count") is not None and ("item" in thing or "unknown" in thing) and \
                        not any(q["ref"] == (thing.get("item") or thing["unknown"]) for q in self.quantities):
                    self.quantities.append({"value": thing["count"], "of": "item" if "item" in thing else "unknown",
                                            "ref": thing.get("item") or thing["unknown"],
                                            "text": thing.get("text") or thing["unknown"]})
        return out


def asked_thing(chunk: list[Label], toks: list[str], lex: Lexicon) -> dict | None:
    """What a chunk asked for names (see ``read_chunk``), where a phrase ending on an unknown word is that
    unknown thing ("repaint the garden walls") rather than a doubt."""
    thing = read_chunk(chunk, toks)
    return (unknown_head(chunk, toks, lex.item_openers) or thing) if thing and "doubt" in thing else thing


_GROUNDED: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # domain -> recent (inputs -> Grounding)
_REMEMBERED = 256


def ground(text: str, domain: Domain, offered: list[str] | None = None, previous: str | None = None) -> Grounding:
    """Parse ``text`` against ``domain``. ``offered``: task ids the robot just offered, in order (else they
    are read from ``previous``, the robot's previous message, when it names two or more tasks).

    A pure function of its inputs, so the last few hundred results per domain are remembered (one turn
    grounds the same message for the guards, the heads' features and the reply intent), by the text and the
    tasks offered (``previous`` only says which: read once, a message grounded with and without a previous
    message that offers nothing is grounded once)."""
    recent = _GROUNDED.setdefault(domain, OrderedDict())
    if offered is None and previous:
        offered = _offered_in(previous, domain)
    key = (text, tuple(offered or ()))
    if key in recent:
        recent.move_to_end(key)
        return recent[key]
    result = _ground(text, domain, offered)
    recent[key] = result
    if len(recent) > _REMEMBERED:
        recent.popitem(last=False)
    return result


_OFFERED: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # domain -> recent (previous -> offered)


def _offered_in(previous: str, domain: Domain) -> list[str]:
    """The tasks the robot's previous message offers: two or more it names (by exact title first), else none."""
    recent = _OFFERED.setdefault(domain, OrderedDict())
    if previous in recent:
        recent.move_to_end(previous)
        return list(recent[previous])
    named = titles_said(previous, domain)  # the robot offers by exact title: read those first
    if len(named) < 2:
        named = list(dict.fromkeys(m.task for m in ground(previous, domain, offered=[]).tasks))
    offered = named if len(named) >= 2 else []
    recent[previous] = tuple(offered)
    if len(recent) > _REMEMBERED:
        recent.popitem(last=False)
    return offered


def rejoined(toks: list[str], lex: Lexicon) -> list[str]:
    """``toks`` with a long name heard as two to four words joined again ("cap a chino", "amer a car no"): a run
    of words none of which the domain knows (bar short ones inside it), beginning and ending on a word of
    substance, whose letters are within three edits (and 30 %) of one name word of seven letters or more."""
    names = lex.long_names
    if not names:
        return toks
    known = lex.task_words | lex.item_words | lex.vocabulary
    out: list[str] = []
    i = 0
    while i < len(toks):
        for n in (4, 3, 2) if i < ITEM_WORDS and toks[i][:1] in names else ():
            run = toks[i:i + n]
            if len(run) < n or not all(t.isalpha() for t in run) or run[0] in GLUE | FILLER \
                    or run[-1] in GLUE | FILLER or any(stem(t) in known and len(t) > 3 for t in run):
                continue
            joined = "".join(run)
            scored = sorted((distance(joined, w), w) for w in names[joined[0]])
            best = [w for d, w in scored if d == scored[0][0]] if scored else []
            if best and scored[0][0] <= min(3, 0.3 * len(best[0])) and \
                    all(distance(a, b) <= 2 for a in best for b in best):  # spellings of one name
                out.append(scored[0][1])
                i += n
                break
        else:
            out.append(toks[i])
            i += 1
    return out


def compounds(toks: list[str], lex: Lexicon) -> list[str]:
    """``toks`` with a compound heard apart joined ("dish washer": a word of the domain that neither part is
    alone), and a compound the domain does not know read as its head, the last part, where that is a word of
    an action's name and no item's ("houseplants": the plants of ``water_plants``; never an item, so that
    "pineapple" is no apple)."""
    known = lex.task_words | lex.item_words | lex.vocabulary
    out: list[str] = []
    for t in toks:
        joined = out[-1] + t if out and t.isalpha() and out[-1].isalpha() and t not in GLUE | FILLER else ""
        if stem(joined) in known and not {stem(out[-1]), stem(t)} <= known and \
                (out[-1] not in GLUE | FILLER or joined in PARTICLES):  # "a way": away
            out[-1] = joined
            continue
        head = next((t[k:] for k in range(3, len(t) - 3) if stem(t[k:]) in lex.action_nouns), None) \
            if t.isalpha() and stem(t) not in lex.task_words | lex.item_words else None
        out.append(head or t)
    return out


def _ground(text: str, domain: Domain, offered: list[str] | None) -> Grounding:
    lex = lexicon(domain)
    toks = compounds(rejoined(tokenize(text), lex), lex)
    stems = [stem(t) for t in toks]
    mentions, taken, partial = find_tasks(stems, lex)
    if only_greets(toks, lex):  # "Morning <name>!": no task, whatever title has the word of the time of day
        mentions, taken, partial = [], {}, set()
    parse = _Parse(toks, label_words(toks, stems, lex, taken), lex, domain.limits.max_quantity)
    if not mentions:
        mentions = _named_by_value(parse, domain)
    mentions = _said_in_order(mentions, text, domain)
    kept = _items_of_another(mentions, parse.labels, domain)
    if len(kept) < len(mentions):  # the words of a dropped mention are read again, as the item they say
        mentions, dropped = kept, {m.task for m in mentions} - {m.task for m in kept}
        taken = {i: v for i, v in taken.items() if v[1] not in dropped}
        parse = _Parse(toks, label_words(toks, stems, lex, taken), lex, domain.limits.max_quantity)
    if _is_question(toks):
        parse.doubts.append("a question")
    for m in mentions:
        if m.noisy and m.heard < 0.5:  # one word of a three-word name heard, the rest a guess
            parse.doubts.append(f"most of the name of {m.task} was not heard as said")
    _edit_words(parse, mentions)
    _counts(parse, mentions, lex)
    _parameter_numbers(parse, mentions, domain)
    _request_frames(parse)
    heads, stray = _leftovers(parse, mentions)
    own = {str(a) for m in mentions for step in domain.tasks[m.task].steps for a in step.args}
    own |= {item for m in mentions for item in domain.tasks[m.task].param_items}  # "in the large box": a value
    for lab in parse.labels:  # "tidy up the lounge": the room the task itself acts on, not a word left over
        if lab.kind == "item" and lab.value in own and lab.word in stray:
            stray.remove(lab.word)
    _own_values(parse, mentions, domain, stray)
    counts = {n for m in mentions for n in param_numbers(toks, domain.tasks[m.task]).values()}
    stray = [w for w in stray if not (w.isdigit() and int(w) in counts or NUMBERS.get(w) in counts)]  # "three of them"
    when = _when_clauses(parse.labels, mentions)
    stray = [w for w in stray if w not in when]
    if _trails_off(toks):
        parse.doubts.append("the message trails off with 'or'")
    labels = parse.labels
    option = next((lab.value for lab in labels if lab.kind == "ref"), None)
    content = [lab for lab in labels if lab.kind not in ("filler", "punct")]
    if option is None and offered and len(content) == 1 and content[0].kind == "qty" and \
            not set(partial) & set(offered):  # "2" picks option 2; "the quick one" picks the quick one offered
        option, stray = content[0].value, [s for s in stray if s != content[0].word]
    return Grounding(
        text=text, tasks=tuple(mentions), joined=_joined(labels, mentions), heads=tuple(heads),
        partial=tuple(sorted(partial)), items=tuple(dict.fromkeys(lab.value for lab in labels if lab.kind == "item")),
        quantities=tuple(parse.quantities), changes=tuple(parse.changes), option=option,
        offered=tuple(offered or ()), unknown=tuple(parse.unknown), doubts=tuple(dict.fromkeys(parse.doubts)),
        stray=tuple(stray), places=tuple((lab.start, lab.value) for lab in labels if lab.kind == "item"),
        words=tuple(toks))


GREETING_COMPANY = {"good", "there", "all", "everyone", "to", "you", "and", "a", "very", "oh", "well", "um", "uh",
                    "er", "so"}  # "good morning to you", "hi there", "morning all"


def only_greets(toks: list[str], lex: Lexicon) -> bool:
    """Whether a message only greets: greeting words ("morning", "good evening", "hello"), the robot's name and
    punctuation (and the few words that go with a greeting: "hi there", "good morning to you"). It names no
    task, though a title holds one of its words ("a morning call")."""
    said = [t for t in toks if t not in PUNCT]
    return bool(said) and any(t in SOCIAL["greeting"] for t in said) and \
        all(t in SOCIAL["greeting"] | GREETING_COMPANY or stem(t) in lex.names for t in said)


def _said_in_order(mentions: list[TaskMention], text: str, domain: Domain) -> list[TaskMention]:
    """Of mentions that tie (the same words, as well heard), the one whose name is said word for word, where
    just one is: "A, B and C" names the task called that, not the one called "B, A and C"."""
    spans = [(m.start, m.end, m.score) for m in mentions]
    tied = {span for span in spans if spans.count(span) > 1}
    if not tied:
        return mentions
    said = set(titles_said(text, domain))
    out = []
    for m in mentions:
        rivals = [n for n in mentions if (n.start, n.end, n.score) == (m.start, m.end, m.score)]
        in_order = [n for n in rivals if n.task in said]
        if len(rivals) < 2 or len(in_order) != 1 or m is in_order[0]:
            out.append(m)
    return out


def _items_of_another(mentions: list[TaskMention], labels: list[Label], domain: Domain) -> list[TaskMention]:
    """The mentions less those within (or ending) the words of an item named after another task named in full
    that uses items of its kind ("restock the minibar, sparkling water instead of still": the water is the
    minibar's, not a request for the task that brings water of a kind)."""
    full = [m for m in mentions if m.score >= 1 and not m.noisy]
    items = [lab for lab in labels if lab.kind == "item" and lab.value in domain.items]
    kept = []
    for m in mentions:
        words = [lab.word for lab in labels if m.start <= lab.start < m.end]
        inside = [lab.value for lab in items if lab.start <= m.start and m.end <= lab.end and  # within, and
                  (lab.start, lab.end) != (m.start, m.end) or  # more than the mention; or "sparkling" "water"
                  lab.end == m.start and str(lab.value).split("_")[-len(words):] == words]
        others = [n for n in full if n.task != m.task and n.end <= m.start]  # named first: what the item edits
        if inside and any(domain.items[inside[0]].kind in _kinds_used(domain.tasks[n.task], domain) for n in others):
            continue
        kept.append(m)
    return kept


def _kinds_used(task: Any, domain: Domain) -> set[str | None]:
    """The kinds of the items a task's steps name."""
    return {domain.items[str(a)].kind for step in task.steps for a in step.args if str(a) in domain.items}


def _named_by_value(parse: _Parse, domain: Domain) -> list[TaskMention]:
    """The task a message that names none asks for by a value of its item parameter ("two <value>s, please"
    of a task choosing among such values): every item named is a value only that task chooses among, nothing
    else is asked for (no other word of substance), and a count of it is within the task's number parameter;
    the mention spans the first such item (which stays an item, the value ``fill_parameters`` binds)."""
    named = [lab for lab in parse.labels if lab.kind == "item"]
    if not named or any(lab.kind in ("unknown", "vocab", "taskword", "itemword", "op", "neg", "wh", "vague", "talk",
                                     "ref", "conj") for lab in parse.labels):
        return []
    owners = {t.id for t in domain.tasks.values() if all(lab.value in t.param_items for lab in named)}
    if len(owners) != 1 or any(sum(lab.value in t.param_items for t in domain.tasks.values()) != 1 for lab in named):
        return []
    task = domain.tasks[owners.pop()]
    counts = [p for p in task.params if p.type == "number"]
    for k, lab in enumerate(parse.labels):
        if lab.kind != "qty":
            continue
        low, high = counts[0].min if counts else None, counts[0].max if counts else None
        if len(counts) != 1 or not (1 if low is None else low) <= lab.value <= (parse.limit if high is None else high):
            return []  # a count the task cannot take: no clear reading of it
        if k + 1 >= len(parse.labels) or parse.labels[k + 1].kind != "item":
            return []  # a number of something else
    first = named[0]
    return [TaskMention(task.id, 1.0, first.start, first.end)]


def titles_said(text: str, domain: Domain) -> list[str]:
    """The tasks whose whole title (or an alias) ``text`` says word for word, in the order said; a name inside
    a longer one said at the same place is the longer one ("the large X" is not also "X"). How the robot's
    own offers are read back: it names each option by its exact title."""
    said = f" {' '.join(_WORD.findall(text.lower()))} "
    spans = []
    for task in domain.tasks.values():
        for name in (task.title, *task.aliases):
            title = f" {' '.join(_WORD.findall(name.lower()))} "
            start = said.find(title)
            while start >= 0 and title.strip():
                spans.append((start, start + len(title) - 1, task.id))
                start = said.find(title, start + 1)
    out, end = [], -1
    for start, stop, task_id in sorted(spans, key=lambda s: (s[0], s[0] - s[1])):
        if start >= end:
            out.append(task_id)
            end = stop
    return list(dict.fromkeys(out))


_WORD = re.compile(r"[a-z0-9']+")


def values_said(toks: list[str], mentions: list[TaskMention], domain: Domain) -> set[int]:
    """The token indices that say a value of a named task's own parameter: an item's name or synonym or a
    choice's value in full (a word of it outside the task's name: "a foam pillow", "a pepperoni pizza", "at
    seven"), a word just before the task's name that only one of its values has ("a memory foam pillow"), and a
    number with the parameter's unit or name ("22 degrees"). The task's own words: neither a change of it nor
    words left over (``fill_parameters`` binds them)."""
    stems = [stem(t) for t in toks]
    at: set[int] = set()
    for m in mentions:
        task = domain.tasks[m.task]
        names = name_words(task)  # "a pot of green tea": "green" lies inside the name heard, but is none of it
        span = {k for k in range(m.start, m.end) if stems[k] in names}
        for param in task.params:
            if param.type == "number":
                marks = {stem(w) for w in [*param.name.split("_"), *(param.unit or "").split()]} - {""}
                at |= {k for i, t in enumerate(toks) if (t.isdigit() or t in NUMBERS) and i + 1 < len(toks)
                       and stems[i + 1] in marks for k in (i, i + 1)}
                continue
            allowed = task.allowed.get(param.name, ())
            words = {v: [[stem(w) for w in phrase.split()] for phrase in value_words(param, v, domain)]
                     for v in allowed}
            for phrases in words.values():
                for phrase in phrases:
                    n = len(phrase)
                    for i in range(len(stems) - n + 1):
                        if n and stems[i:i + n] == phrase and not set(range(i, i + n)) <= span:
                            at |= set(range(i, i + n))
            every = {v: {w for phrase in words[v] for w in phrase} for v in allowed}
            alone = set().union(*(every[v] - set().union(*(every[o] for o in allowed if o != v)) for v in allowed)) \
                - GLUE - FILLER
            k = m.start - 1
            while k >= 0 and (stems[k] in alone or k in at):  # "a memory foam pillow", "a green pot of tea"
                at.add(k)
                k -= 1
    return at


def _own_values(parse: _Parse, mentions: list[TaskMention], domain: Domain, stray: list[str]) -> None:
    """Words that say a value of a named task's own parameter (``values_said``) are neither left over nor a
    change of the task: out of ``stray``, out of the doubts, and no addition of an item the task chooses
    among."""
    at = values_said(parse.toks, mentions, domain)
    if not at:
        return
    said = {parse.toks[i] for i in at}
    stray[:] = [w for w in stray if w not in said]
    parse.doubts[:] = [d for d in parse.doubts if d not in {f"'{w}' before a task name changes it" for w in said}]
    chosen = {item for m in mentions for item in domain.tasks[m.task].param_items}
    placed = {lab.value for lab in parse.labels if lab.kind == "item" and lab.start in at}
    parse.changes[:] = [c for c in parse.changes if not (c["op"] == "add" and c.get("item") in chosen & placed
                                                        and c.get("count") is None and not c.get("explicit"))]
    numbers = {i for i in at if parse.toks[i].isdigit() or parse.toks[i] in NUMBERS}
    parse.quantities[:] = [q for q in parse.quantities if not (q["of"] == "measure" and any(
        parse.toks[i] in (str(q["value"]),) or NUMBERS.get(parse.toks[i]) == q["value"] for i in numbers))]


TIMES = {"tomorrow", "tonight", "today", "overnight", "later", "morning", "afternoon", "evening", "night",
         "weekend", "midnight", "noon", "midday"}  # when a request is wanted, never a thing asked for


def _trails_off(toks: list[str]) -> bool:
    """Whether the message ends on "or" (past filler and punctuation): "the X um or" hesitates between readings."""
    rest = [t for t in toks if t not in PUNCT and t not in FILLER - {"or"}]
    return bool(rest) and rest[-1] == "or"
WHEN = {"before", "after", "when", "while", "until", "once"}  # "... before the guests come": when, not what


def _parameter_numbers(parse: _Parse, mentions: list[TaskMention], domain: Domain) -> None:
    """A number before a named task's number parameter ("3 slices of it") is that parameter's value
    (``fill_parameters`` reads it), not how many times the task is done: no scale of the task, no doubt."""
    said = {n for m in mentions for n in param_numbers(parse.toks, domain.tasks[m.task]).values()}
    if not said:
        return
    tasks = {m.task for m in mentions}
    parse.quantities[:] = [q for q in parse.quantities if not (q["of"] == "task" and q["ref"] in tasks
                                                              and q["value"] in said)]
    parse.changes[:] = [c for c in parse.changes if not (c["op"] == "scale" and c.get("item") == ALL
                                                        and c.get("factor") in said)]
    if not any(q["of"] == "task" for q in parse.quantities):
        parse.doubts[:] = [d for d in parse.doubts if d != PARSED_BOTH]


def _when_clauses(labels: list[Label], mentions: list[TaskMention]) -> set[str]:
    """The words of a clause after a named task that says when ("tidy up before the guests come"), where it
    names nothing of the domain: circumstance, not a part of the request."""
    out: set[str] = set()
    after = max((m.end for m in mentions), default=None)
    for i, lab in enumerate(labels):
        if after is None or lab.start < after or lab.word not in WHEN:
            continue
        clause = []
        for later in labels[i + 1:]:
            if later.kind == "punct":
                break
            clause.append(later)
        if clause and not any(x.kind in ("task", "item", "qty", "op", "neg", "verb") for x in clause):
            out |= {lab.word, *(x.word for x in clause)}
    return out


CALLING_OFF = {"never", "nevermind", "mind", "no", "nope", "cancel", "forget", "it", "that", "oh", "ok", "okay",
               "well", "actually", "then", "wait", "sorry"}


def _calls_off_before(toks: list[str], at: int, mentions: list[TaskMention]) -> bool:
    """Whether the negation at ``at`` is a sentence of its own that calls off what came before ("Never mind.",
    "No, forget it.") and a task is named after it."""
    start = next((k + 1 for k in range(at - 1, -1, -1) if toks[k] in PUNCT), 0)
    end = next((k for k in range(at, len(toks)) if toks[k] in PUNCT), len(toks))
    return set(toks[start:end]) <= CALLING_OFF and any(m.start > end for m in mentions)


def _is_question(toks: list[str]) -> bool:
    """Starts with a question word, or with "do/is/are..." followed by a subject ("do you have...")."""
    kept = AUX_QUESTION | SUBJECTS | {"can", "could", "would", "will"}
    words = [t for t in toks if t not in FILLER - kept and t != ","]
    if not words:
        return False
    if words[0] in WH:
        return True
    if words[0] in ("do", "did") and len(words) > 1 and words[1] in DETERMINERS:
        return False  # "do the laundry": an imperative, not "does the ... ?"
    return words[0] in AUX_QUESTION and len(words) > 1 and words[1] in SUBJECTS


def _edit_words(parse: _Parse, mentions: list[TaskMention]) -> None:
    """Edit words (without, extra, swap, instead of...) and the items in the slot after each; a "no" that
    calls off what came before ("No, the X instead.", "no wait, ...") is none."""
    labels = parse.labels
    for i, lab in enumerate(labels):
        if lab.used:
            continue
        if lab.word == "no" and _calls_off_before(parse.toks, lab.start, mentions):
            for later in labels[i:]:  # the words of the sentence that calls off ("no wait,")
                if later.kind == "punct":
                    break
                later.used = True
            continue
        op = lab.value if lab.kind == "op" else None
        if lab.kind == "conj" and lab.value == "and" and (p := previous_label(labels, i)) and p.kind == "task" \
                and not ((n := next_label(labels, i)) and n.kind == "verb" and _on_what_was_named(labels, n)):
            op = "add"  # "<task> and <item>", not "<task> and put it on" (another step of what was named)
        if lab.kind == "neg" and lab.word == "not" and (n := next_label(labels, i)) and n.kind in ("item", "verb"):
            op = "remove"
        if op is None:
            continue
        lab.used = True
        if lab.word == "no" and parse.toks[lab.start + 1:lab.start + 3] == ["need", "to"]:
            for later in labels[i + 1:i + 4]:  # "no need to dust": an action left out (``dropped_actions``)
                later.used = True
            continue
        if op == "plain":
            parse.doubts.append(PLAIN_DOUBT)
        elif op == "only":
            if (n := next_label(labels, i)) and n.kind == "item":
                parse.doubts.append(f"'{lab.word}' keeps some items without saying what goes")
                parse.changes.append({"op": "only", "item": n.value})  # a lenient reading may use it
        elif op in ("swap", "substitute"):
            _swap(parse, i, op)
        elif op == "instead":
            _instead(parse, i)
        else:
            before = previous_label(labels, i)
            count = before.value if before and before.kind == "qty" and not before.used else None
            if before is not None and count is not None:
                before.used = True
            chunks, _ = read_slot(labels, i + 1)
            _apply(parse, op, parse.things(chunks), count, i)


PLAIN_DOUBT = "'plain' does not say which items to leave out"
PARSED_BOTH = "a number before a name of both a task and an item"
PARTICLES = {"up", "out", "off", "down", "over", "away", "back"}  # of a phrasal verb: "pick up", "clean out"
PRONOUNS = {"it", "them", "that", "this", "those", "these"}


def _on_what_was_named(labels: list[Label], verb: Label) -> bool:
    """Whether ``verb`` acts on a pronoun ("put it on", "run them"): on what the message already named."""
    k = labels.index(verb) + 1
    return k < len(labels) and labels[k].word in PRONOUNS


def _apply(parse: _Parse, op: str, things: list[dict], count: int | None, at: int) -> None:
    """Record the changes of one edit word over the things in its slot."""
    if not things:
        if op in ("double", "triple", "half", "times"):
            parse.changes.append({"op": "scale", "item": ALL, "factor": _factor(parse, op, at)})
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
        elif how in ("double", "triple", "half", "times"):
            parse.changes.append({"op": "scale", "item": thing["item"], "factor": _factor(parse, how, at),
                                  "text": thing.get("text") or thing["item"]})
        elif how == "more":
            parse.changes.append({"op": "more", "item": thing["item"], "count": amount})
        else:  # "add X", "plus X" say it goes on top; "with X" may also mean instead of what the task has
            word = parse.labels[at].word
            explicit = {"explicit": True} if word in EXPLICIT_ADD or \
                word == "and" and _as_well(parse.toks, parse.labels[at].start) else {}
            parse.changes.append({"op": "add", "item": thing["item"], "count": amount, **explicit})


def _as_well(toks: list[str], at: int) -> bool:
    """Whether "too", "as well" or "also" follows the word at ``at`` in its sentence ("<task> and the X as
    well"): X goes on top of what the task has, never in place of one of its items."""
    after = []
    for t in toks[at + 1:]:
        if t in HARD_STOPS:
            break
        after.append(t)
    return "too" in after or "also" in after or any(a == "as" and b == "well" for a, b in zip(after, after[1:]))


def _factor(parse: _Parse, how: str, at: int) -> float:
    """The factor of a scaling word: double 2, half 0.5, "five times" 5."""
    if how == "times":
        factor = parse.labels[at].factor
        assert factor is not None  # a "times" label carries its factor
        return factor
    return FACTORS[how]


def _swap(parse: _Parse, i: int, op: str) -> None:
    labels = parse.labels
    first, j = read_slot(labels, i + 1, SWAP_LINKS)
    link = labels[j].word if j < len(labels) else None
    second, _ = read_slot(labels, j + 1) if link in SWAP_LINKS else ([], j)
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
    slot, _ = read_slot(labels, i + 1)
    old = parse.things(slot)
    names = {t.get("item") for t in new}
    parse.changes[:] = [c for c in parse.changes if not (c["op"] == "add" and c["item"] in names)]
    counted = [t for t in new if "item" in t and t.get("count") is not None]
    if counted and all(lab.kind in ("qty", "filler") for chunk in slot for lab in chunk):
        parse.changes += [{"op": "add", "item": t["item"], "count": t["count"]} for t in counted]
        return  # "two shots instead of one": how many, not what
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
    fractions = [lab for lab in labels if lab.kind == "filler" and lab.value == FRACTION]
    if fractions:  # "half a cup of X", "one and a half X": no count the catalogue says
        parse.doubts.append("a fraction of a count: " + " ".join(parse.toks[fractions[0].start:fractions[0].end]))
    for i, lab in enumerate(labels):
        if lab.kind != "qty" or lab.used:
            continue
        target = direct = next_label(labels, i)
        item = _counted_in_units(parse, i, target)
        if item is not None and target is not None:  # "two slices of ham": two of the item, not the task twice
            lab.used = True
            text = " ".join(parse.toks[target.start:target.end])
            parse.quantities.append({"value": lab.value, "of": "item", "ref": item, "text": text})
            parse.changes.append({"op": "add", "item": item, "count": lab.value})
            continue
        if i and labels[i - 1].word == "for" and mentions:  # "tea for two"
            target = next(lab for lab in labels if lab.kind == "task")
        if target is None or target.kind not in ("task", "item", "unknown"):
            continue
        lab.used = True
        if target.kind == "task":
            words = tuple(stem(t) for t in parse.toks[target.start:target.end] if t not in GLUE)
            if target is direct and 1 < lab.value <= parse.limit and any(p.content == words for p in lex.item_phrases):
                parse.doubts.append(PARSED_BOTH)
            parse.quantities.append({"value": lab.value, "of": "task", "ref": target.value,
                                     "text": " ".join(parse.toks[target.start:target.end])})
            if lab.value != 1:
                parse.changes.append({"op": "scale", "item": ALL, "factor": float(lab.value)})
        else:
            ref = target.value if target.kind == "item" else target.word
            measure = target.kind == "unknown" and stem(target.word) in lex.units  # "100 bar", "ten minutes"
            target.used = target.used or measure  # the unit is no thing asked for
            parse.quantities.append({"value": lab.value, "of": "measure" if measure else target.kind, "ref": ref,
                                     "text": " ".join(parse.toks[target.start:target.end])})


def _counted_in_units(parse: _Parse, i: int, target: Label | None) -> str | None:
    """The item a count at label ``i`` counts in units ("two slices of ham", "three strips of ham") where
    what follows "of" is a task's name that is also that item's name: that item, not the task so many times."""
    if target is None or target.kind != "task":
        return None
    labels = parse.labels
    t = labels.index(target)
    if not any(stem(labels[k].word) in COUNT_UNITS and labels[k + 1].word == "of" for k in range(i + 1, t - 1)):
        return None
    words = tuple(stem(w) for w in parse.toks[target.start:target.end] if w not in GLUE)
    items = {p.ref for p in parse.lex.item_phrases if p.content == words}
    return items.pop() if len(items) == 1 else None


def _request_frames(parse: _Parse) -> None:
    """Unknown things asked for: "make me a kite", "mow the lawn", "a kite please"."""
    labels = parse.labels
    start = next((k for k, lab in enumerate(labels) if lab.kind != "filler"), None)
    for i, lab in enumerate(labels):
        if lab.used or lab.kind not in ("verb", "unknown", "vocab", "taskword") or lab.kind != "verb" and i != start:
            continue
        nxt = labels[i + 1].word if i + 1 < len(labels) else ""
        if lab.kind == "verb" and _perfect(lab.word, nxt):
            continue  # "we have finished eating": a tense, not a request to have something
        if lab.kind == "verb" and lab.word in ("do", "does", "did") and nxt in ("you", "i", "we", "they", "he", "she"):
            continue  # "what do you think matters most?": asks a question, not to do something
        # verb: the verb the request said, "make" for one that orders or wishes ("I'll take a kite", "I'd like
        # a kite"), None for none ("a kite please"; a word of talk heard as one: "sorry, the ...")
        verb: str | None
        if lab.kind == "verb":
            ordering = any(labels[k].word in ("i", "we") for k in range(max(0, i - 2), i))  # "I'll take a kite"
            verb = lab.word if (lab.word in DOING_VERBS and not ordering) or stem(lab.word) in parse.lex.verbs \
                else "make"
            first = i + 1
        elif nxt in DETERMINERS | {"me", "us"} and parse.toks[0] not in WH | AUX_QUESTION:
            # an imperative: "mow the lawn" (not "is it going to rain this afternoon?")
            verb, first = _said_verb(lab), i + 1
        elif nxt in PARTICLES and i + 2 < len(labels) and labels[i + 2].word in DETERMINERS \
                and parse.toks[0] not in WH | AUX_QUESTION:  # "clean out the shed", "pick up the kite"
            verb, first = _said_verb(lab) and f"{lab.word} {nxt}", i + 2
        elif lab.kind == "unknown" and (nxt == "please" or any(labels[k].word in ARTICLES for k in range(i))):
            verb, first = None, i - (i > 0 and labels[i - 1].word in DETERMINERS)  # "a kite (please)": no verb
        else:
            continue
        while first < len(labels) and labels[first].word in ("me", "us", "you", "myself"):
            first += 1
        if lab.kind == "verb" and first < len(labels) and labels[first].word in ("it", "them"):
            said = _antecedent(parse, i, stem(lab.word) not in parse.lex.verbs and lab.word not in FETCHING)
            # "The shed door is stuck, can you fix it?"
            if said:
                lab.used = True
                parse.unknown.append({"text": said["unknown"], "slot": "request", "verb": verb,
                                      "phrase": said["phrase"]})
            continue
        if first < len(labels) and labels[first].word == "to":
            continue
        if lab.kind == "verb" and i and labels[i - 1].word == "to" and any(x.kind == "task" for x in labels[:i]):
            continue  # "a juice to take away": how the named task is wanted, not another thing asked for
        chunks, end = read_slot(labels, first)
        if chunks and all(x.used or x.kind == "filler" for chunk in chunks for x in chunk):
            continue  # "rinse at 200 bar": what follows is read already (a measure)
        if chunks and end < len(labels) and labels[end].kind == "task" and labels[end].start == chunks[-1][-1].end:
            continue  # "a vegan latte": a modifier of a task, not a thing asked for
        lab.used = True
        asked = []
        for chunk in chunks:
            at = next((k for k, x in enumerate(chunk) if k and x.word in LOCATING and k + 1 < len(chunk)
                       and chunk[k + 1].word in DETERMINERS), len(chunk))
            chunk = chunk[:at]  # "the windows in the living room": the windows, and where they are
            while chunk and chunk[-1].word in TIMES:  # "make me a kite tomorrow": when, not what
                chunk[-1].used = True
                chunk = chunk[:-1]
            if all(x.kind == "filler" for x in chunk):
                continue  # "wake me tomorrow": when, not a thing asked for
            thing = asked_thing(chunk, parse.toks, parse.lex)
            if thing and str(thing.get("doubt", "")).startswith(NO_NUMBER):
                parse.doubts.append(thing["doubt"])  # "a few slices of X": no thing lacking, and no count
            if not (thing and "unknown" in thing):
                break
            asked.append((chunk, thing))
        if len(asked) == 1 and _lone_word(*asked[0]):
            parse.things([asked[0][0]])
            parse.doubts.append(f"a lone word the catalogue does not name: {asked[0][1]['unknown']}")
        elif asked:
            parse.things([chunk for chunk, _ in asked], asked=True)
            parse.unknown.append({"text": " and ".join(t["unknown"] for _, t in asked), "slot": "request",
                                  "verb": verb, "phrase": " and ".join(t["phrase"] for _, t in asked)})


def _said_verb(lab: Label) -> str | None:
    """The word opening an imperative ("mow the lawn", "repaint the walls") as its verb, or None where it is a
    word of talk ("sorry, the ..."): no verb."""
    return None if lab.word in CHATTER else lab.word


# request verbs that may ask for a known thing ("the bins are full, can you do them?"); "fix" asks to mend one
FETCHING = REQUEST_VERBS - {"fix"}


def _antecedent(parse: _Parse, before: int, beyond: bool = False) -> dict | None:
    """The unknown thing a statement before label ``before`` is about ("the shed door is stuck, ... fix it"):
    the last "<determiner> ... <is/are/was/were>" there whose words end on one the domain lacks (``beyond``:
    the verb is no action of the domain, so a word of its texts that names no item is such a thing too)."""
    ends = frozenset({"unknown", "vocab"} if beyond else {"unknown"})
    labels = parse.labels
    found = None
    before = min(before, ITEM_WORDS)  # like item names, looked for in the first 400 words (each is a scan)
    for k in range(before):
        if labels[k].word not in DETERMINERS:
            continue
        j = k + 1
        while j < before and labels[j].kind != "punct" and labels[j].word not in BE:
            j += 1
        if j < before and labels[j].word in BE and j > k + 1:
            found = unknown_head(labels[k:j], parse.toks, parse.lex.item_openers, ends) or found
    return found


def _where_it_is(labels: list[Label], i: int) -> bool:
    """Whether the question word at ``i`` opens a clause saying where something is ("leave the books where
    they are"), not a question."""
    after = [lab.word for lab in labels[i + 1:i + 3]]
    return i > 0 and labels[i].word == "where" and len(after) == 2 and \
        after[0] in ("it", "they", "he", "she", "we", "you", "i") and after[1] in BE


def _lone_word(chunk: list[Label], thing: dict) -> bool:
    """One unknown word with no article, number or other word before it ("can you make <name>?"): maybe a name the
    catalogue calls otherwise, a misheard known name or a kind of thing, as likely as something it lacks."""
    return thing.get("count") is None and thing["phrase"] == thing["unknown"] and " " not in thing["unknown"] \
        and len([lab for lab in chunk if lab.kind != "filler"]) == 1


def _leftovers(parse: _Parse, mentions: list[TaskMention]) -> tuple[list[str], list[str]]:
    """Items inside or after a task name become additions; head words give candidates; the rest is stray."""
    labels, lex = parse.labels, parse.lex
    heads = lex.heads
    stray, named = [], []
    said = _statements(labels)
    if not mentions and not any(lab.kind == "verb" for i, lab in enumerate(labels) if i not in said):
        said = set()  # only a statement ("the floor is filthy"): what it says is all there is to read
    for i, lab in enumerate(labels):
        if lab.used or lab.kind in ("filler", "punct", "conj", "task", "verb", "op", "ref") or i in said:
            continue
        after = labels[i + 1] if i + 1 < len(labels) else None
        if lab.word in CHATTER or lab.word in AS_IS and after is not None and after.kind == "task":
            continue  # "Morning! A latte for me", "the usual one": words around a request, or "as it is"
        if lab.kind in ("wh",):
            if not _where_it_is(labels, i):
                parse.doubts.append("a question")
        elif lab.kind == "neg" and _calls_off_before(parse.toks, lab.start, mentions):
            continue  # "Never mind. A <task> would be great.": what came before is called off
        elif lab.kind in ("neg", "vague", "talk"):
            parse.doubts.append(f"'{lab.word}'")
        elif lab.kind == "item" and any(m.start < lab.start < m.end for m in mentions):
            parse.changes.append({"op": "add", "item": lab.value, "count": None})
        elif lab.kind == "item" and mentions and _listed(labels, i):  # "..., two cups"
            count = labels[i - 1].value if labels[i - 1].kind == "qty" else None
            parse.changes.append({"op": "add", "item": lab.value, "count": count})
        elif lab.kind in ("item", "unknown", "itemword") and after is not None and after.kind == "task":
            parse.doubts.append(f"'{lab.word}' before a task name changes it")
            if lab.kind == "item":  # "a large <task>": the best reading puts it in (or in place of its kind)
                parse.changes.append({"op": "add", "item": lab.value, "count": None})
        elif lab.kind in ("item", "taskword") and not mentions:
            named.append(stem(lab.word) if lab.kind == "taskword" else _head_of(parse, lab))
        else:
            stray.append(lab.word)
    candidates = [tid for word in named for tid in heads.get(word, ())]
    if named and all(word in heads for word in named):
        return list(dict.fromkeys(candidates)), stray
    return [], stray


BE = {"is", "are", "was", "were", "am", "be", "been"}


def _perfect(word: str, after: str) -> bool:
    """ "have finished", "got dropped", "I've got a cold": a tense (a form of have with a past participle) or
    what one has, not a request."""
    return word in ("have", "has", "had", "got") and (after.endswith("ed") or after == "got" and word != "got")


def _statements(labels: list[Label]) -> set[int]:
    """The labels of clauses that only say how things are ("The worktops are sticky, wipe the counters",
    "a latte, it is boiling outside"): a clause between punctuation with a form of "be" (or a perfect tense:
    "we have finished") and no task, item, number, edit or negation word. They give the reason for a request,
    not a part of it."""
    out: set[int] = set()
    clause: list[int] = []
    first_task = next((k for k, lab in enumerate(labels) if lab.kind == "task"), len(labels))
    for i, lab in enumerate([*labels, None]):
        if lab is not None and lab.kind != "punct":
            clause.append(i)
            continue
        kinds = {labels[k].kind for k in clause}
        words = {labels[k].word for k in clause}
        perfect = any(_perfect(labels[k].word, labels[k + 1].word) for k in clause[:-1])
        ruled_out = {"task", "qty", "op", "neg", "ref", "wh", "conj"}
        if not clause or clause[-1] > first_task:
            ruled_out.add("item")  # a thing said after the request may change it ("a latte, the milk is off")
        if (words & BE or perfect) and not kinds & ruled_out:
            out.update(clause)
        clause = []
    return out


def _listed(labels: list[Label], i: int) -> bool:
    """Whether the item at ``i`` follows a comma (past its number and article)."""
    k = i - 1
    while k > 0 and labels[k].kind in ("qty", "filler"):
        k -= 1
    return k >= 0 and labels[k].word == ","


def _head_of(parse: _Parse, lab: Label) -> str:
    return stem(parse.toks[lab.end - 1])


def _joined(labels: list[Label], mentions: list[TaskMention]) -> str | None:
    spans = sorted({(m.start, m.end) for m in mentions})
    if len(spans) < 2:
        return None
    between = [lab.word for lab in labels if spans[0][1] <= lab.start < spans[1][0] and lab.kind in ("conj", "op")]
    return between[-1] if between else ","
