"""``read_values``: the values a message gives a known task's parameters ("in the large box", "three slices",
"the second"), read with the grounding's own words and parse, without an LLM call."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Protocol

from ..domain import Domain
from ..domain.calls import Arg
from ..domain.model import Param, Task, name_key
from .lexicon import TaskMention
from .words import FILLER, GLUE, NUMBERS, PUNCT, STRONG, similarity, stem


class Grounding(Protocol):
    """What ``read_values`` reads of a message's grounding (``engine.grounding.parse.Grounding``)."""

    @property
    def words(self) -> tuple[str, ...]:
        """The message's words as parsed."""

    @property
    def items(self) -> tuple[str, ...]:
        """The items it names."""

    @property
    def tasks(self) -> tuple[TaskMention, ...]:
        """The tasks it names, with their token spans."""

    @property
    def option(self) -> int | None:
        """The offered option it picks (1-based; -1 the last)."""


@dataclass(frozen=True)
class Values:
    """What a message says of a task's parameters: the values read, by name; the parameters it names more
    than one value of (``several``); and numbers said for a parameter outside its bounds (``beyond``)."""

    values: dict[str, Arg] = field(default_factory=dict)
    several: tuple[str, ...] = ()
    beyond: dict[str, int] = field(default_factory=dict)


def value_words(param: Param, value: Arg, domain: Domain) -> list[str]:
    """The words of a value as people say it: an item's name and synonyms, a choice's name, a number."""
    if param.type == "item" and str(value) in domain.items:
        item = domain.items[str(value)]
        return [name_key(item.name), *map(name_key, item.synonyms)]
    said = name_key(str(value))
    if param.type == "choice" and " " not in said and said.endswith("ed") and len(said) > 5:
        return [said, said[:-1], said[:-2]]  # a state said as its verb: "close the curtains" (closed)
    return [said]


def name_words(task: Task) -> set[str]:
    """The stemmed words of a task's names (its id, title and aliases)."""
    texts = [task.id.replace("_", " "), task.title, *task.aliases]
    return {stem(w) for text in texts for w in name_key(text).replace("-", " ").split()}


def say_value(param: Param, value: Arg) -> str:
    """A value as the robot says it: ``large box``, ``3``."""
    return name_key(str(value))


def read_values(grounding: Grounding, task: Task, domain: Domain, asking: str | None = None) -> Values:
    """The parameter values a message (its ``grounding``) gives ``task``. Every parameter is read from whole
    names (an item's name or synonym, a choice's value, a number before the parameter's name or unit); the
    parameter the robot has just asked about (``asking``) also from a word that only one of its values has
    ("the large one"), from an ordinal among its values in the order they were offered ("the second") and
    from a bare number."""
    toks = list(grounding.words)
    stems = [stem(t) for t in toks]
    numbers = _numbers(toks)
    names = name_words(task)  # a value's word inside the task's span but no word of its names is said apart
    own = {i for m in grounding.tasks if m.task == task.id for i in range(m.start, m.end) if stems[i] in names}
    values: dict[str, Arg] = {}
    several: list[str] = []
    beyond: dict[str, int] = {}
    for param in task.params:
        allowed = task.allowed.get(param.name, ())
        asked = param.name == asking
        if param.type == "number":
            # a bare number answering a question about another parameter picks among its values ("2": the second)
            lone = _lone_count(task) == param.name and asking in (None, param.name)
            found = _number_for(param, numbers, stems, asked, lone=lone)
            if found is not None:
                if found in allowed:
                    values[param.name] = found
                else:
                    beyond[param.name] = found
            continue
        said = _named(param, allowed, toks, grounding.items, domain, own)
        if not said:  # "a european plug adapter": a word just before the task's name that one value alone has
            said = _before_name(param, allowed, stems, grounding.tasks, task, domain)
        if not said and asked:
            said = _in_part(param, allowed, stems, domain) or _ordinal(grounding.option, allowed)
            if not said and len(numbers) == 1 and _only_number(toks):
                said = _ordinal(numbers[0][1], allowed)
        if len(said) == 1:
            values[param.name] = said[0]
        elif len(said) > 1:
            several.append(param.name)
    return Values(values, tuple(several), beyond)


def param_numbers(toks: Sequence[str], task: Task) -> dict[str, int]:
    """The numbers a message says for the task's number parameters, each just before the parameter's name
    or unit ("3 slices"): how much of the task, not how many times it is done."""
    stems = [stem(t) for t in toks]
    numbers = _numbers(list(toks))
    return {p.name: n for p in task.params if p.type == "number"
            if (n := _number_for(p, numbers, stems, False, lone=_lone_count(task) == p.name)) is not None}


def _named(param: Param, allowed: tuple[Arg, ...], toks: list[str], items: tuple[str, ...],
           domain: Domain, own: set[int]) -> list[Arg]:
    """The allowed values the message names in full, in the domain's order: an item grounding found (outside
    task names), or one whose name or synonym the words say ("a foam pillow", where "pillow" also names the
    task) with a word outside the task's own name (``own``: "order a burger" names none); a value whose
    words lie inside a longer one's said is not named ("six thirty" names six_thirty, not also six)."""
    phrases = {v: [w for w in value_words(param, v, domain) if _said_apart(w.split(), toks, own)] for v in allowed}
    named = [v for v in allowed if phrases[v] or (param.type == "item" and v in items)]
    longest = {v: max(phrases[v], key=len, default=name_key(str(v))) for v in named}
    return [v for v in named if not any(w != v and longest[v] != longest[w] and f" {longest[v]} " in f" {longest[w]} "
                                        for w in named)]


def _said_apart(words: list[str], toks: list[str], own: set[int]) -> bool:
    """Whether ``words`` are said in a row somewhere, one of them outside the token indices ``own``."""
    n = len(words)
    return any(toks[i:i + n] == words and not set(range(i, i + n)) <= own for i in range(len(toks) - n + 1))


def _before_name(param: Param, allowed: tuple[Arg, ...], stems: list[str], mentions: tuple[TaskMention, ...],
                 task: Task, domain: Domain) -> list[Arg]:
    """The one allowed value that the words just before the task's name belong to alone ("a european plug
    adapter": the eu adapter), as a modifier of the name."""
    words = {v: {stem(w) for name in value_words(param, v, domain) for w in name.split()} for v in allowed}
    alone = {v: words[v] - set().union(*(words[o] for o in allowed if o != v)) - {stem(w) for w in FILLER | GLUE}
             for v in allowed}
    found: list[Arg] = []
    for m in mentions:
        k = m.start - 1
        while m.task == task.id and k >= 0 and stems[k] not in PUNCT:
            hit = [v for v in allowed if stems[k] in alone[v]]
            if len(hit) != 1:
                break
            found.append(hit[0])
            k -= 1
    return list(dict.fromkeys(found)) if len(set(found)) == 1 else []


def _in_part(param: Param, allowed: tuple[Arg, ...], stems: list[str], domain: Domain) -> list[Arg]:
    """The one allowed value that a word of the message belongs to alone ("large" of large_box, not "box"),
    the word said as it is or as a likely slip or form of it ("close them": closed)."""
    said = {s for s in stems if s not in {stem(w) for w in FILLER | GLUE} and s not in PUNCT}
    words = {v: {stem(w) for name in value_words(param, v, domain) for w in name.split()} for v in allowed}
    own = {v: words[v] - set().union(*(words[o] for o in allowed if o != v)) for v in allowed}
    exact = [v for v in allowed if said & own[v]]
    if exact:
        return exact
    common = set.intersection(*words.values()) if words else set()
    whole = [v for v in allowed if said and any(said == {stem(w) for w in name.split()} - common
                                                for name in value_words(param, v, domain))]  # "the foam"
    if len(whole) == 1:
        return whole
    return [v for v in allowed if any(similarity(s, w) >= STRONG for s in said for w in own[v])]


def _ordinal(option: int | None, allowed: tuple[Arg, ...]) -> list[Arg]:
    """The value an ordinal picks among the values offered ("the second"; -1: the last)."""
    if option is None or not allowed:
        return []
    index = option - 1 if option > 0 else len(allowed) + option
    return [allowed[index]] if 0 <= index < len(allowed) else []


def _numbers(toks: list[str]) -> list[tuple[int, int]]:
    """(token index, value) of each number said as digits or a number word."""
    return [(i, int(t) if t.isdigit() else NUMBERS[t]) for i, t in enumerate(toks) if t.isdigit() or t in NUMBERS]


def _only_number(toks: list[str]) -> bool:
    """Whether a number is all the message says besides filler ("2", "number 2 please")."""
    rest = [t for t in toks if not (t.isdigit() or t in NUMBERS) and t not in FILLER | GLUE | PUNCT | {"number"}]
    return not rest


def _number_for(param: Param, numbers: list[tuple[int, int]], stems: list[str], asked: bool,
                lone: bool = False) -> int | None:
    """The number said for a number parameter: one just before its name or unit ("3 slices", "ten minutes");
    when the robot asked for it, the only number said; and, for the task's only count (``lone``), the only
    number said other than "one" ("there's three of them")."""
    marks = {stem(w) for w in [param.name.replace("_", " "), param.unit or ""] for w in w.split()} - {""}
    for index, value in numbers:
        if index + 1 < len(stems) and stems[index + 1] in marks:
            return value
    if asked and len(numbers) == 1:
        return numbers[0][1]
    if lone and len(numbers) == 1 and stems[numbers[0][0]] != "one":
        return numbers[0][1]
    return None


def _lone_count(task: Task) -> str | None:
    """The task's number parameter when it is its only one and a count (no unit)."""
    numbers = [p for p in task.params if p.type == "number"]
    return numbers[0].name if len(numbers) == 1 and numbers[0].is_count else None


def with_values(task: Task, values: Mapping[str, Arg]) -> str:
    """The bound values as the robot names them after the task ("large box, 3 slices"): each said value or
    default that is not the only one allowed; a number with what it counts or its unit ("2 hangers",
    "19 degrees")."""
    parts = []
    for param in task.params:
        if param.name not in values:
            continue
        value = values[param.name]
        shown = say_value(param, value)
        parts.append(f"{shown} {counted(task, param, value)}" if param.type == "number" else shown)
    return ", ".join(parts)


COUNT_NAMES = {"count", "number", "quantity", "amount", "n", "how_many"}  # a count's name that is no thing


def counted(task: Task, param: Param, value: Arg | None = None) -> str:
    """What a number parameter counts or measures, as the robot says it: its unit ("degrees"), its name when
    that names a thing ("slices"), what its description counts ("suitcases"), else the thing the task's title
    names ("bring hangers": hangers; "bring a pillow": pillows); one of it (``value`` 1) in the singular."""
    if param.unit:
        return param.unit
    if param.name not in COUNT_NAMES:
        plural = param.name.replace("_", " ")
    else:
        described = param.description.lower().split()
        described = described[2:] if described[:2] == ["how", "many"] else described
        plural = " ".join(described) or _title_thing(task) or "of them"
    return _singular(plural) if value == 1 else plural


_PARTICLES = {"up", "down", "out", "away", "off", "back", "in", "here", "there", "please"}
_QUANTIFIERS = {"a", "an", "the", "some", "my", "your", "our", "extra", "more", "another", "any", "few"}


def _title_thing(task: Task) -> str:
    """The thing a task's title names, in the plural: its words after the verb (of a title that is an
    imperative), without determiners or a trailing particle ("bring a jug of milk": jugs of milk)."""
    words = name_key(task.title).split()
    if task.doing:
        words = words[3:] if len(words) > 3 and words[1] in ("and", "or") else words[1:]
    while words and words[-1] in _PARTICLES:
        words.pop()
    one = bool(words) and words[0] in ("a", "an", "another")
    while words and words[0] in _QUANTIFIERS:
        words.pop(0)
    if one and words:
        head = words.index("of") - 1 if "of" in words[1:] else len(words) - 1
        words[head] = _plural(words[head])
    return " ".join(words)


def _plural(word: str) -> str:
    if word.endswith(("s", "x", "ch", "sh")):
        return word + "es"
    if word.endswith("y") and len(word) > 2 and word[-2] not in "aeiou":
        return word[:-1] + "ies"
    return word + "s"


def _singular(phrase: str) -> str:
    """The phrase with its head word (before "of", else the last) in the singular ("jugs of milk")."""
    words = phrase.split()
    if not words:
        return phrase
    head = words.index("of") - 1 if "of" in words[1:] else len(words) - 1
    word = words[head]
    if word.endswith("ies") and len(word) > 4:
        word = word[:-3] + "y"
    elif word.endswith(("ches", "shes", "sses", "xes")):
        word = word[:-2]
    elif word.endswith("s") and not word.endswith(("ss", "us", "'s")):
        word = word[:-1]
    words[head] = word
    return " ".join(words)
