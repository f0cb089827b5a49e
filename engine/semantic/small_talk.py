"""Small talk: messages that ask a robot for nothing, in any domain (``small_talk.yaml``).

A domain's own heads are fitted on them beside its calibration examples (category ``fallback``) and they
join the neighbour bank, so a domain with few examples of chatter still tells it from a vague request.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import yaml

PATH = Path(__file__).with_name("small_talk.yaml")
PREFIX = "small-talk-"  # the id of the n-th message is PREFIX + n (never a calibration example's id)
CATEGORY = "fallback"


@lru_cache(maxsize=1)
def small_talk() -> tuple[str, ...]:
    """The shipped small talk."""
    return tuple(str(text) for text in yaml.safe_load(PATH.read_text(encoding="utf-8")))
