"""What a model wrote, checked before the robot says it: empty, too long, or looping text is refused.

Small models loop ("The user's request is outside your capabilities." fifteen times in one reply); a robot
must not say that. ``problem(text)`` names what is wrong, or returns None.
"""

from __future__ import annotations

import re
from collections import Counter

MAX_WORDS = 120
_SENTENCE = re.compile(r"(?<=[.!?])\s+")
_WORD = re.compile(r"[a-z0-9']+")


def problem(text: str, max_words: int = MAX_WORDS) -> str | None:
    """Why ``text`` should not be said, or None."""
    words = _WORD.findall(text.lower())
    if not words:
        return "empty"
    if len(words) > max_words:
        return f"too long ({len(words)} words)"
    sentences = [s.strip().lower() for s in _SENTENCE.split(text.strip()) if s.strip()]
    repeated = [s for s, n in Counter(sentences).items() if n > 1 and len(s) > 3]
    if repeated:
        return f"repeats a sentence: {repeated[0][:60]!r}"
    grams = Counter(tuple(words[i:i + 4]) for i in range(len(words) - 3))
    if grams and max(grams.values()) > 2:
        return "repeats itself"
    return None


def mentions_any(text: str, phrases: list[str]) -> bool:
    """Whether ``text`` names one of ``phrases`` (case and spacing ignored)."""
    flat = " ".join(_WORD.findall(text.lower()))
    return any(" ".join(_WORD.findall(p.lower())) in flat for p in phrases if p.strip())
