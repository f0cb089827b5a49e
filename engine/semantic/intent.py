"""Reply intent: what an answer to a proposal or an offer says (accept, reject, accept with a change).

Only grammatical and conversational words live here (no domain words): "yes please", "sure, go ahead",
"yep" accept; "no", "nah, forget it" reject; "yes, but without the X" accepts with a change, which is not
an acceptance of the plan as proposed.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

_WORD = re.compile(r"[a-z']+")
ACCEPT = {"yes", "yeah", "yep", "yup", "yea", "ya", "sure", "ok", "okay", "alright", "fine", "perfect", "great",
          "good", "lovely", "excellent", "absolutely", "definitely", "certainly", "correct", "right", "exactly",
          "please", "thanks", "cool", "brilliant", "awesome", "wonderful", "nice", "agreed", "aye", "deal",
          "indeed", "course", "go", "ahead", "proceed", "do", "it", "that", "sounds", "works", "looks", "fab"}
ACCEPT_PHRASES = ("go ahead", "do it", "sounds good", "sounds great", "sounds perfect", "that works", "of course",
                  "please do", "let's do", "lets do", "go for it", "make it so", "that's fine", "that's right",
                  "looks good", "all good", "yes please", "why not", "carry on", "start")
REJECT = {"no", "nope", "nah", "not", "don't", "dont", "cancel", "stop", "never", "forget", "wrong", "wait",
          "hold", "rather", "instead", "actually", "hmm", "hm", "nevermind", "neither", "none", "other",
          "different", "else", "prefer", "changed"}
CHANGE = {"but", "without", "except", "add", "more", "less", "extra", "change", "also", "too", "remove", "swap",
          "replace", "instead", "double", "half", "only", "just", "minus", "plus", "skip", "leave", "out",
          "with", "no"}


@dataclass(frozen=True)
class Intent:
    """How a message answers a proposal: ``kind`` is accept, reject, change or None (unsure)."""

    kind: str | None
    accept_words: int
    reject_words: int
    change_words: int
    words: int

    def features(self) -> list[float]:
        """Domain-free numbers for a head."""
        n = max(1, self.words)
        return [float(self.kind == "accept"), float(self.kind == "reject"), float(self.kind == "change"),
                min(self.accept_words, 3) / 3, min(self.reject_words, 3) / 3, min(self.change_words, 3) / 3,
                self.accept_words / n]


def read_intent(text: str, names_something: bool = False) -> Intent:
    """Read an answer. ``names_something``: grounding found a task, an item or a change in it (then a "yes"
    comes with a change, or the message is a new request)."""
    lowered = text.lower().replace("’", "'")
    words = _WORD.findall(lowered)
    accept = sum(w in ACCEPT for w in words) + sum(2 for p in ACCEPT_PHRASES if p in lowered)
    first = words[0] if words else ""
    reject = sum(w in REJECT for w in words) + (2 if first in {"no", "nope", "nah"} else 0)
    change = sum(w in CHANGE for w in words)
    kind = None
    if words:
        opens_yes = first in {"yes", "yeah", "yep", "yup", "sure", "ok", "okay", "alright", "perfect", "great",
                              "absolutely", "definitely", "certainly", "fine", "go", "please", "sounds", "lovely"}
        if first in {"no", "nope", "nah"} or (reject and not accept):
            kind = "reject"
        elif (opens_yes or accept >= 2) and not reject and (change or names_something):
            kind = "change"
        elif (opens_yes or accept >= 2) and not reject and not change and not names_something:
            kind = "accept"
    return Intent(kind, accept, reject, change, len(words))


HEDGES = {"maybe", "perhaps", "guess", "suppose", "unsure", "dunno", "hmm", "hm", "um", "uh", "er", "erm",
          "wonder", "might"}


def hesitates(intent: Intent, text: str) -> bool:
    """Whether an answer that reads as neither yes nor no hedges ("Hmm, I'm not so sure about that..."): it
    has a word against, or hedges, so that it is no acceptance whatever else scores it."""
    words = set(_WORD.findall(text.lower()))
    return intent.kind is None and (intent.reject_words > 0 or bool(words & HEDGES))


def referent(text: str, previous: str | None, domain) -> str | None | bool:
    """What a message that only answers ("yes please", "that one") refers to: the one task the robot's
    previous message (a question) named, or None (it names none, or several); False when the message says more than an
    answer (it names something, or does not read as a plain yes or no)."""
    from ..grounding import ground

    g = ground(text, domain)
    kind = read_intent(text).kind
    if g.tasks or g.items or g.changes or g.quantities or g.heads or g.partial or kind not in ("accept", "reject"):
        return False
    questions = [q for q in re.split(r"(?<=[.!?])\s+", previous or "") if q.rstrip().endswith("?")]
    if kind == "reject" or not questions:
        return None  # a "yes" answers a question; after a statement it refers to nothing
    # the task the question itself names ("Just to be sure: would you like the X?"), not one a statement
    # before it named ("X always uses ...; would you like something else?")
    named = {m.task for m in ground(" ".join(questions), domain, offered=[]).tasks}
    return next(iter(named)) if len(named) == 1 else None
