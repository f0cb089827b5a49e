"""Labelling the words of a message outside task names, and the slots that follow edit words and
request verbs."""

from __future__ import annotations

import re
from collections.abc import Mapping
from collections.abc import Set as AbstractSet
from dataclasses import dataclass
from typing import Any

from .lexicon import Lexicon
from .words import (
    COUNT_UNITS, DESCRIPTIVE, DETERMINERS, FILLER, FRACTIONS, GLUE, MEASURES, MULTIPLIERS, NEGATIONS, NUMBERS, OPS,
    ORDINALS, PUNCT, REQUEST_VERBS, TALK, VAGUE_COUNTS, WH, is_vague, similarity, stem, verb_base)


@dataclass
class Label:
    """One word (or a name, number or edit phrase) of the message and what it is."""

    kind: str  # task item qty ref op punct conj verb wh neg vague filler taskword itemword vocab unknown
    value: Any
    start: int
    end: int
    word: str = ""
    used: bool = False
    factor: float | None = None  # of a "times" edit word ("five times the ginger")


def label_words(toks: list[str], stems: list[str], lex: Lexicon, taken: dict[int, tuple]) -> list[Label]:
    """Label every token: task names (``taken``), then item names, edit words, numbers, option references."""
    labels: list[Label] = []
    i = 0
    while i < len(toks):
        if i in taken:
            j = i
            while j < len(toks) and taken.get(j, (None,))[0] == taken[i][0]:
                j += 1
            labels.append(Label("task", taken[i][1], i, j, toks[i]))
            i = j
            continue
        times = _times_at(toks, i)
        if times:
            labels.append(Label("op", "times", i, times[1], toks[i], factor=float(times[0])))
            i = times[1]
            continue
        found = (_imperative_at(toks, stems, i, lex, labels) or _item_at(stems, i, lex, taken)
                 or _fraction_at(toks, stems, i, taken) or _op_at(toks, i) or _number_at(toks, i)
                 or _reference_at(toks, i) or _unit_at(toks, stems, i, labels) or (_word_kind(toks, stems, i, lex), i + 1))
        kind, value, end = found if len(found) == 3 else (found[0], toks[i], found[1])
        labels.append(Label(kind, value, i, end, toks[i]))
        i = end
    return _place_names(labels)


PLACE = "place"  # the value of the labels of a place named by its number ("to room 208")
TOWARDS = {"to", "into", "in", "at", "from", "for", "by", "near", "inside"}


def _place_names(labels: list[Label]) -> list[Label]:
    """``labels`` with a place named by a number after its noun ("to room 208", "at table 4") read as one
    place, filler words of the request: where it goes, neither a count nor a thing asked for. The noun is one
    word after "to", "at", "in"... (and maybe a determiner), the number ends the phrase."""
    for k, lab in enumerate(labels):
        if lab.kind != "qty" or k < 2 or not str(lab.word).isdigit():
            continue
        noun = labels[k - 1]
        before = labels[k - 2]
        if before.word in DETERMINERS and k >= 3:
            before = labels[k - 3]
        after = labels[k + 1] if k + 1 < len(labels) else None
        if noun.kind in ("item", "unknown", "vocab", "itemword", "taskword") and noun.end - noun.start == 1 and \
                before.word in TOWARDS and (after is None or after.kind in ("punct", "filler", "conj")):
            for place in (noun, lab):
                place.kind, place.value = "filler", PLACE
    return labels


def _imperative_at(toks: list[str], stems: list[str], i: int, lex: Lexicon, before: list[Label]) -> tuple | None:
    """A word that is both one of the domain's verbs and an item's name, opening the message before an article
    or a number ("Water the plants", "Only water the ferns"): the verb of a request, not the item."""
    if stems[i] not in lex.verbs or stems[i] not in lex.item_words or i + 1 >= len(toks) \
            or not _counts_or_determines(toks[i + 1]) \
            or any(lab.kind != "filler" and lab.word not in BEFORE_A_VERB for lab in before):
        return None
    return "verb", toks[i], i + 1


BEFORE_A_VERB = {"only", "just", "please", "then", "now", "first"}  # "only water the ferns", "please water the ..."


def _counts_or_determines(word: str) -> bool:
    """Whether ``word`` is a determiner or a number: what comes before a noun ("the can", "six spoons")."""
    return word in DETERMINERS or word in NUMBERS or word.isdigit()


ITEM_WORDS = 400  # item names are looked for in a message's first 400 words (each word costs every item name)


def _item_at(stems: list[str], i: int, lex: Lexicon, taken: dict) -> tuple | None:
    if i >= ITEM_WORDS:
        return None
    best = None
    after_determiner = i > 0 and _counts_or_determines(stems[i - 1])
    exact = lex.name_words
    for p in lex.items_starting(stems[i]):
        end = i + len(p.words)
        if end > len(stems) or any(j in taken for j in range(i, end)):
            continue
        if len(p.words) == 1 and p.words[0] in FILLER and not after_determiner:
            continue  # a name that is also a word of talk ("can") names the item only as a noun ("the can")
        # a word of a task's or an item's name said as it is is no slip of another ("bathroom" no "bathrobe")
        scores = [similarity(stems[i + k], w) if stems[i + k] == w or stems[i + k] not in exact else 0.0
                  for k, w in enumerate(p.words)]
        if min(scores) >= 0.8 and (best is None or (len(p.words), sum(scores)) > best[0]):
            best = ((len(p.words), sum(scores)), p.ref, end)
    if best is None and i + 1 < len(stems) and not {stems[i], stems[i + 1]} & lex.item_words:
        joined = stems[i] + stems[i + 1]  # a name heard as two words ("mush rooms")
        best = next((((1, 0.0), p.ref, i + 2) for p in lex.item_phrases if len(p.words) == 1 and len(joined) >= 6
                     and p.words[0][0] == joined[0] and similarity(joined, p.words[0]) >= 0.9), None)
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


def _fraction_at(toks: list[str], stems: list[str], i: int, taken: dict) -> tuple | None:
    """A fraction of a count ("half a cup of", "a quarter cup of", "one and a half", "two and a half scoops of"):
    a ``fraction`` label over its words, the unit and its "of" included (what follows is the thing measured)."""
    k = i
    if toks[k] in FRACTIONS and k + 1 < len(toks) and toks[k + 1] in ("a", "an"):
        k += 2  # "half a cup of"
    elif toks[k] in ("a", "an") and k + 1 < len(toks) and toks[k + 1] in FRACTIONS:
        k += 2  # "a half cup of"
    else:
        number = _number_at(toks, i)
        if not (number and toks[number[2]:number[2] + 2] in (["and", "a"], ["and", "an"])
                and number[2] + 2 < len(toks) and toks[number[2] + 2] in FRACTIONS):
            return None
        k = number[2] + 3  # "one and a half": whatever follows it is counted in parts
        if k < len(toks) and stems[k] in COUNT_UNITS and k + 1 < len(toks) and toks[k + 1] == "of":
            k += 2
        return None if any(j in taken for j in range(i, k)) else ("filler", FRACTION, k)
    if not (k + 1 < len(toks) and stems[k] in COUNT_UNITS and toks[k + 1] == "of") or \
            any(j in taken for j in range(i, k + 2)):
        return None  # "half a kite": half of it (a scaling), not a measure
    return "filler", FRACTION, k + 2


FRACTION = "fraction"  # the value of a fraction's label


def _unit_at(toks: list[str], stems: list[str], i: int, labels: list[Label]) -> tuple | None:
    """A unit after a count and before "of" ("two slices of", "three glasses of", "a couple of shots of"): a
    filler word, so that the count counts what follows "of"."""
    if stems[i] in COUNT_UNITS and i + 1 < len(toks) and toks[i + 1] == "of" and labels and labels[-1].kind == "qty":
        return "filler", toks[i], i + 1
    return None


def _times_at(toks: list[str], i: int) -> tuple[int, int] | None:
    """A number followed by "times" ("five times the ginger"): (the factor, where it ends)."""
    number = _number_at(toks, i)
    if number and number[1] > 1 and number[2] < len(toks) and toks[number[2]] == "times":
        return number[1], number[2] + 1
    return None


def _reference_at(toks: list[str], i: int) -> tuple | None:
    word, after = toks[i], toks[i + 1] if i + 1 < len(toks) else ""
    if word in ("option", "number", "choice") and (after.isdigit() or after in NUMBERS):
        return "ref", int(after) if after.isdigit() else NUMBERS[after], i + 2
    if word in ("option", "choice") and _letter(toks, i + 1):  # "option A", as options are lettered
        return "ref", ord(after) - ord("a") + 1, i + 2
    ordinal = ORDINALS.get(word) or (int(word[:-2]) if re.fullmatch(r"\d+(st|nd|rd|th)", word) else None)
    after_ordinal = ("one", "1", "option", "choice")  # "the first one", "the first 1"
    if ordinal and (i == 0 or toks[i - 1] == "the" or after in after_ordinal):
        return "ref", ordinal, i + 2 if after in after_ordinal else i + 1
    return None


def _letter(toks: list[str], i: int) -> bool:
    """A lone letter naming an option: the message ends after it, or only punctuation or fillers follow."""
    if i >= len(toks) or not re.fullmatch(r"[a-h]", toks[i]):
        return False
    return i + 1 == len(toks) or toks[i + 1] in PUNCT or toks[i + 1] in FILLER - DETERMINERS


def _word_kind(toks: list[str], stems: list[str], i: int, lex: Lexicon) -> str:
    word, s = toks[i], stems[i]
    if word in (",", ".", "?", "!", ";", ":"):
        return "punct"
    if word in ("and", "or", "but", "either", "nor"):
        return "conj"
    for kind, words in (("wh", WH), ("neg", NEGATIONS), ("talk", TALK)):
        if word in words:
            return kind
    if is_vague(toks, i):
        return "vague"
    after_determiner = i > 0 and _counts_or_determines(toks[i - 1])
    # "this place", "the order", "six spoons": a noun
    verb = verb_base(word, REQUEST_VERBS | lex.verbs) or s in lex.verbs
    if (verb or (word == "like" and i and toks[i - 1] == "would")) and not after_determiner:
        return "verb"
    if word in FILLER or word in GLUE or s in MEASURES or s in lex.names:
        return "filler"
    if s in lex.vague:
        return "vague"
    for kind, words in (("taskword", lex.task_words), ("itemword", lex.item_words), ("vocab", lex.vocabulary)):
        if s in words:
            return kind
    return "unknown"

MODIFIERS = {"more", "double", "triple", "half"}
NO_NUMBER = "a count with no number: "  # the doubt of "a few X" (``VAGUE_COUNTS``)
CONTENT = {"item", "unknown", "itemword", "taskword", "vocab"}


def read_slot(labels: list[Label], i: int, stop_at: AbstractSet[str] = frozenset()) -> tuple[list[list[Label]], int]:
    """The chunks (split at and/or) of the slot starting at label ``i``, and where it ends."""
    chunks: list[list[Label]] = [[]]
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


def read_chunk(chunk: list[Label], toks: list[str]) -> dict | None:
    """One thing in a slot: ``{"item"|"unknown", "count", "modifier"}``, or None (or a doubt string)."""
    count = next((lab.value for lab in chunk if lab.kind == "qty"), None)
    modifier = next((lab.value for lab in chunk if lab.kind == "op"), None)
    items = [k for k, lab in enumerate(chunk) if lab.kind == "item"]
    if len(items) == 2 and chunk[items[0]].value == chunk[items[1]].value and \
            all(lab.word == "of" or lab.kind == "filler" for lab in chunk[items[0] + 1:items[1]]):
        items = items[1:]  # "scoops of ice cream" where both name the item
    unknown = [k for k, lab in enumerate(chunk) if lab.kind == "unknown"]
    other = [lab for lab in chunk if lab.kind in ("itemword", "taskword", "vocab", "vague", "verb")]
    if unknown:
        first, last = unknown[0], unknown[-1]
        if any(chunk[k].word in VAGUE_COUNTS for k in unknown):  # "a few kites": how many is not said
            return {"doubt": NO_NUMBER + _text(chunk, toks)}
        if any(k < last for k in items) or other:
            return {"doubt": "a phrase mixing known and unknown words: " + _text(chunk, toks)}
        if (last + 1) in items and all(chunk[k].word in DESCRIPTIVE for k in unknown):
            # "green pears": the domain's pears, or a kind of them it lacks
            return {"doubt": "a description of a known item: " + _text(chunk[first:last + 2], toks)}
        last += (last + 1) in items  # "soy yoghurt": an unknown (noun) modifier names another thing
        measured = _measured(chunk, first, last, items)
        if measured is not None:  # "a drop of milk": the item, by some measure
            if count is not None:
                return {"doubt": "a number of an unknown measure: " + _text(chunk, toks)}
            return {"item": chunk[measured].value, "count": None, "modifier": modifier,
                    "text": _text(chunk[measured:measured + 1], toks)}
        return _unknown_thing(chunk, first, last, toks, count)
    if other:
        return {"doubt": "a phrase the catalogue does not name: " + _text(chunk, toks)}
    if len(items) > 1:
        return {"doubt": "several items in one phrase: " + _text(chunk, toks)}
    if items:
        return {"item": chunk[items[0]].value, "count": count, "modifier": modifier,
                "text": _text(chunk[items[0]:items[0] + 1], toks)}
    return {"count": count, "modifier": modifier} if count is not None or modifier else None


def unknown_head(chunk: list[Label], toks: list[str], openers: Mapping[str, AbstractSet[str]],
                 ends: AbstractSet[str] = frozenset({"unknown"})) -> dict | None:
    """The thing asked for when a phrase ends on a word the domain does not know ("the garden walls", "my car
    keys", "a paper kite box"): its last word says what the thing is, the words before only which one.
    Not where the word before it begins a longer item name whose next word begins with the same letter
    (``openers``: "paper" -> "towel"), as a misheard end of that name ("paper tower") is as likely.
    ``ends``: the kinds of last word that make it a thing the domain lacks (also "vocab": a word of its texts
    that names none of its items, where no action of the domain is asked for)."""
    content = [k for k, lab in enumerate(chunk) if lab.kind != "filler"]
    if not content or chunk[content[-1]].kind not in ends or \
            any(chunk[k].kind not in ("unknown", "vocab", "taskword", "itemword", "item") for k in content):
        return None
    head = chunk[content[-1]].word
    if len(content) > 1 and any(w[:1] == head[:1] for w in openers.get(stem(chunk[content[-2]].word), ())):
        return None
    return _unknown_thing(chunk, content[0], content[-1], toks, None)


def _unknown_thing(chunk: list[Label], first: int, last: int, toks: list[str], count: int | None) -> dict:
    """The unknown thing of ``chunk[first:last + 1]``, its phrase from the determiner before it ("a (quick) kite")."""
    det = next((k for k in range(first) if chunk[k].word in DETERMINERS), first)
    return {"unknown": _text(chunk[first:last + 1], toks), "phrase": _text(chunk[det:last + 1], toks),
            "count": count}


def _measured(chunk: list[Label], first: int, last: int, items: list[int]) -> int | None:
    """The item of "<one unknown word> of (the) <item>" ending the chunk ("a drop of milk"), if that is it."""
    if first != last or len(items) != 1 or items[0] <= last + 1 or chunk[last + 1].word != "of":
        return None
    k = items[0]
    if any(lab.kind != "filler" for lab in (*chunk[last + 2:k], *chunk[k + 1:])):
        return None
    return k


def _text(labels: list[Label], toks: list[str]) -> str:
    return " ".join(toks[labels[0].start:labels[-1].end]) if labels else ""


def previous_label(labels: list[Label], i: int) -> Label | None:
    """The nearest label before ``i`` that is not a filler word."""
    return next((labels[k] for k in range(i - 1, -1, -1) if labels[k].kind != "filler"), None)


def next_label(labels: list[Label], i: int) -> Label | None:
    """The nearest label after ``i`` that is not a filler word."""
    return next((labels[k] for k in range(i + 1, len(labels)) if labels[k].kind != "filler"), None)
