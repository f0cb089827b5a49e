"""KNOWNO-style conformal prediction over option letters (Ren et al., 2023)."""

from __future__ import annotations

import math
from collections.abc import Sequence

UNCALIBRATED_QHAT = 0.8  # used only until `bt-action calibrate` has fitted q-hat; the trace says so


def quantile(scores: Sequence[float], epsilon: float) -> float:
    """q-hat: the ceil((n+1)(1-epsilon))/n empirical quantile of the nonconformity scores."""
    n = len(scores)
    if n == 0:
        raise ValueError("no calibration scores")
    rank = math.ceil((n + 1) * (1 - epsilon))
    if rank > n:
        return 1.0  # too few examples for this epsilon: every option is kept
    return sorted(scores)[rank - 1]


def prediction_set(probs: dict[str, float], qhat: float) -> list[str]:
    """Options whose probability is at least 1 - q-hat (never empty: the top option is always kept)."""
    keep = [option for option, p in probs.items() if p >= 1 - qhat]
    return keep or [max(probs, key=probs.get)]
